#include "orienteer/kernel/short_circuit.hpp"

#include "ops.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

namespace orienteer::kernel {

ShortCircuit::ShortCircuit(const Tape& tape, std::span<const Dimension> dofs, double tolerance)
    : tolerance_(tolerance) {
    const auto cl = tape.clauses();
    const std::size_t n = cl.size();
    auto isBool = [&](std::size_t k) { return cl[k].op == Op::Min || cl[k].op == Op::Max; };
    if (n == 0 || !isBool(n - 1)) return;
    // Skeleton: min/max clauses used only by skeleton clauses, from the root down.
    std::vector<std::uint8_t> skel(n, 0), usedOutside(n, 0), used(n, 0);
    for (std::size_t k = n; k-- > 0;) {
        skel[k] = isBool(k) && (k == n - 1 || (used[k] && !usedOutside[k]));
        const int ar = detail::arity(cl[k].op);
        for (int i = 0; i < ar; ++i) {
            const std::uint32_t x = i == 0 ? cl[k].a : cl[k].b;
            used[x] = 1;
            if (!skel[k]) usedOutside[x] = 1;
        }
    }
    std::vector<std::int32_t> nodeOf(n, -1), leafOf(n, -1);
    std::vector<std::uint32_t> leafClause;
    std::vector<std::vector<std::uint32_t>> childNodes, childLeaves;
    for (std::size_t k = 0; k < n; ++k)
        if (skel[k]) {
            nodeOf[k] = static_cast<std::int32_t>(nodes_.size());
            Node node;
            node.isMax = cl[k].op == Op::Max;
            nodes_.push_back(std::move(node));
            childNodes.emplace_back();
            childLeaves.emplace_back();
        }
    std::vector<Leaf> leaves;
    for (std::size_t k = 0; k < n; ++k) {
        if (!skel[k]) continue;
        const auto self = static_cast<std::uint32_t>(nodeOf[k]);
        for (std::uint32_t x : {cl[k].a, cl[k].b}) {
            ++nodes_[self].children;
            if (skel[x]) {
                nodes_[static_cast<std::size_t>(nodeOf[x])].parents.push_back(self);
                childNodes[self].push_back(static_cast<std::uint32_t>(nodeOf[x]));
            } else {
                if (leafOf[x] < 0) {
                    leafOf[x] = static_cast<std::int32_t>(leaves.size());
                    leaves.emplace_back();
                    leafClause.push_back(x);
                }
                leaves[static_cast<std::size_t>(leafOf[x])].parents.push_back(self);
                childLeaves[self].push_back(static_cast<std::uint32_t>(leafOf[x]));
            }
        }
    }
    // Owner of each arithmetic clause: the one leaf whose value needs it, or shared.
    constexpr std::int32_t kNone = -1, kShared = -2;
    std::vector<std::int32_t> owner(n, kNone);
    auto merge = [](std::int32_t& dst, std::int32_t v) {
        if (v == kNone) return;
        dst = dst == kNone ? v : dst == v ? dst : kShared;
    };
    for (std::size_t k = n; k-- > 0;) {
        if (skel[k]) continue;
        if (leafOf[k] >= 0) merge(owner[k], leafOf[k]);
        const int ar = detail::arity(cl[k].op);
        for (int i = 0; i < ar; ++i)
            merge(owner[i == 0 ? cl[k].a : cl[k].b], owner[k]);
    }
    std::vector<std::uint32_t> prefix;
    std::vector<std::vector<std::uint32_t>> segment(leaves.size());
    for (std::uint32_t k = 0; k < n; ++k) {
        if (skel[k] || owner[k] == kNone) continue;
        (owner[k] == kShared ? prefix : segment[static_cast<std::size_t>(owner[k])]).push_back(k);
    }
    // Leaf order: depth first from the root, cheaper subtrees first.
    std::vector<double> nodeCost(nodes_.size(), -1);
    std::function<double(std::uint32_t)> cost = [&](std::uint32_t node) {
        if (nodeCost[node] >= 0) return nodeCost[node];
        double c = 0;
        for (std::uint32_t l : childLeaves[node])
            c += static_cast<double>(segment[l].size());
        for (std::uint32_t m : childNodes[node])
            c += cost(m);
        return nodeCost[node] = c;
    };
    std::vector<std::uint32_t> order;
    std::vector<std::uint8_t> leafSeen(leaves.size(), 0), nodeSeen(nodes_.size(), 0);
    std::vector<std::uint32_t> rangeEnd(nodes_.size(), 0);
    std::function<void(std::uint32_t)> visit = [&](std::uint32_t node) {
        nodeSeen[node] = 1;
        std::vector<std::pair<double, std::int64_t>> kids; // leaf ≥ 0, node: −1 − id
        for (std::uint32_t l : childLeaves[node])
            kids.emplace_back(static_cast<double>(segment[l].size()), l);
        for (std::uint32_t m : childNodes[node])
            kids.emplace_back(cost(m), -1 - static_cast<std::int64_t>(m));
        std::stable_sort(kids.begin(), kids.end(),
                         [](const auto& x, const auto& y) { return x.first < y.first; });
        for (const auto& [c, id] : kids) {
            if (id >= 0) {
                if (!leafSeen[static_cast<std::size_t>(id)]) {
                    leafSeen[static_cast<std::size_t>(id)] = 1;
                    order.push_back(static_cast<std::uint32_t>(id));
                }
            } else if (!nodeSeen[static_cast<std::size_t>(-1 - id)]) {
                visit(static_cast<std::uint32_t>(-1 - id));
            }
        }
        rangeEnd[node] = static_cast<std::uint32_t>(order.size());
    };
    root_ = nodeOf[n - 1];
    visit(static_cast<std::uint32_t>(root_));
    // The new clause order, and slots by linear scan over it.
    std::vector<std::uint32_t> sequence = prefix;
    std::vector<std::pair<std::size_t, std::size_t>> ranges; // per ordered leaf, in sequence
    for (std::uint32_t l : order) {
        const std::size_t begin = sequence.size();
        sequence.insert(sequence.end(), segment[l].begin(), segment[l].end());
        ranges.emplace_back(begin, sequence.size());
    }
    const std::size_t m = sequence.size();
    if (m == 0) {
        root_ = -1;
        return;
    }
    std::vector<std::size_t> position(n, 0), lastUse(n, 0);
    for (std::size_t p = 0; p < m; ++p)
        position[sequence[p]] = p;
    for (std::size_t p = 0; p < m; ++p) {
        const auto& c = cl[sequence[p]];
        const int ar = detail::arity(c.op);
        for (int i = 0; i < ar; ++i) {
            const std::uint32_t x = i == 0 ? c.a : c.b;
            lastUse[x] = std::max(lastUse[x], p);
        }
    }
    for (std::size_t i = 0; i < leaves.size(); ++i) {
        const std::uint32_t k = leafClause[i];
        // A leaf of the prefix is read after later segments ran: it keeps its slot.
        lastUse[k] = owner[k] == kShared ? m : std::max(lastUse[k], position[k]);
    }
    std::vector<std::uint32_t> slotOf(n, 0), freeSlots;
    std::uint32_t slots = 0;
    for (std::size_t p = 0; p < m; ++p) {
        const std::uint32_t k = sequence[p];
        if (!freeSlots.empty()) {
            slotOf[k] = freeSlots.back();
            freeSlots.pop_back();
        } else {
            slotOf[k] = slots++;
        }
        const auto& c = cl[k];
        const int ar = detail::arity(c.op);
        for (int i = 0; i < ar; ++i) {
            const std::uint32_t x = i == 0 ? c.a : c.b;
            if (lastUse[x] == p && !(i == 1 && c.b == c.a)) freeSlots.push_back(slotOf[x]);
        }
        if (lastUse[k] == p) freeSlots.push_back(slotOf[k]); // a leaf read right after
    }
    code_ = QueryTape(tape, dofs, sequence, slotOf, std::max(slots, 1u));
    if (code_.generic()) {
        root_ = -1;
        return;
    }
    // Code indices of the ranges (constants folded into immediates emit no code).
    std::vector<std::uint32_t> codeAt(m + 1, 0);
    std::uint32_t at = 0;
    for (std::size_t p = 0; p < m; ++p) {
        codeAt[p] = at;
        if (code_.emits(sequence[p])) ++at;
    }
    codeAt[m] = at;
    prefixEnd_ = codeAt[prefix.size()];
    for (std::size_t j = 0; j < order.size(); ++j) {
        Leaf l = leaves[order[j]];
        l.begin = codeAt[ranges[j].first];
        l.end = codeAt[ranges[j].second];
        l.slot = slotOf[leafClause[order[j]]];
        leaves_.push_back(std::move(l));
    }
    for (std::size_t i = 0; i < nodes_.size(); ++i)
        nodes_[i].rangeEnd = rangeEnd[i];
    agg0_.resize(nodes_.size());
    pending0_.resize(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        agg0_[i] = nodes_[i].isMax ? 0 : 2;
        pending0_[i] = nodes_[i].children;
    }
}

int ShortCircuit::classify(const double* q, std::vector<double>& slots,
                           std::size_t* executed) const {
    if (root_ < 0) return -1;
    if (slots.size() < code_.slotCount()) slots.resize(code_.slotCount());
    double* s = slots.data();
    code_.run(q, s, 0, prefixEnd_);
    std::size_t work = prefixEnd_;
    thread_local std::vector<std::int8_t> cls, agg;
    thread_local std::vector<std::uint32_t> pending;
    cls.assign(nodes_.size(), -1);
    agg = agg0_;
    pending = pending0_;
    // Classes: 0 prohibited < 1 contact < 2 safe; max/min of values ↔ max/min of classes.
    // Returns the outermost node decided by this offer (or −1).
    std::int64_t top = -1;
    std::function<void(std::uint32_t, int)> offer = [&](std::uint32_t node, int c) {
        for (;;) {
            if (cls[node] >= 0) return;
            const Node& nd = nodes_[node];
            int decided = -1;
            if (nd.isMax ? c == 2 : c == 0) {
                decided = c;
            } else {
                agg[node] = static_cast<std::int8_t>(nd.isMax ? std::max<int>(agg[node], c)
                                                              : std::min<int>(agg[node], c));
                if (--pending[node] == 0) decided = agg[node];
            }
            if (decided < 0) return;
            cls[node] = static_cast<std::int8_t>(decided);
            top = node;
            if (nd.parents.size() != 1) {
                for (std::uint32_t p : nd.parents)
                    offer(p, decided);
                return;
            }
            node = nd.parents.front();
            c = decided;
        }
    };
    const auto root = static_cast<std::uint32_t>(root_);
    for (std::size_t i = 0; i < leaves_.size();) {
        const Leaf& l = leaves_[i];
        bool needed = false;
        for (std::uint32_t p : l.parents)
            needed = needed || cls[p] < 0;
        if (!needed) {
            ++i;
            continue;
        }
        code_.run(q, s, l.begin, l.end);
        work += l.end - l.begin;
        const double v = s[l.slot];
        const int c = std::abs(v) <= tolerance_ ? 1 : v < 0 ? 0 : 2;
        top = -1;
        for (std::uint32_t p : l.parents)
            offer(p, c);
        if (cls[root] >= 0) break;
        // A decided node's remaining leaves follow it in the order (depth first): skip them.
        // A leaf it shares with a node still open is then never offered there, that node
        // stays undecided and the caller evaluates the whole tape instead.
        i = top >= 0 ? std::max<std::size_t>(i + 1, nodes_[static_cast<std::size_t>(top)].rangeEnd)
                     : i + 1;
    }
    if (executed) *executed = work;
    return cls[root] >= 0 ? cls[root] : -1;
}

} // namespace orienteer::kernel
