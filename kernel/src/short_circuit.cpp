#include "orienteer/kernel/short_circuit.hpp"

#include "ops.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>
#include <utility>

namespace orienteer::kernel {

ShortCircuit::ShortCircuit(const Tape& tape, std::span<const Dimension> dofs, double tolerance)
    : tolerance_(tolerance) {
    build(tape, dofs, nullptr);
}

ShortCircuit::ShortCircuit(const Tape& tape, std::span<const Dimension> dofs, double tolerance,
                           std::span<const double> samples)
    : ShortCircuit(tape, dofs, tolerance) {
    const std::size_t d = dofs.size();
    if (!usable() || d == 0 || samples.size() < d) return;
    const auto cl = tape.clauses();
    const std::size_t n = cl.size(), count = samples.size() / d;
    Priority pr;
    pr.cost.assign(n, 0);
    pr.safe.assign(n, 0);
    pr.prohibited.assign(n, 0);
    // A leaf's work: its own code, and its share of each group it needs (a group runs once a
    // query, for whichever of its leaves comes first).
    std::vector<double> users(groups_.size(), 0);
    for (const Leaf& l : leaves_)
        for (std::uint32_t j = l.groupsBegin; j < l.groupsEnd; ++j)
            ++users[groupOrder_[j]];
    for (const Leaf& l : leaves_) {
        double c = 1.0 + (l.end - l.begin);
        for (std::uint32_t j = l.groupsBegin; j < l.groupsEnd; ++j) {
            const Group& g = groups_[groupOrder_[j]];
            c += (g.end - g.begin) / users[groupOrder_[j]];
        }
        pr.cost[l.clause] = c;
    }
    std::vector<std::int8_t> cls(n, -1);
    std::vector<double> slots;
    for (std::size_t i = 0; i < count; ++i) {
        leafClasses(samples.data() + i * d, slots, cls);
        for (const Node& nd : nodes_) { // ascending clause order: operands first
            const auto& c = cl[nd.clause];
            cls[nd.clause] = nd.isMax ? std::max(cls[c.a], cls[c.b]) : std::min(cls[c.a], cls[c.b]);
        }
        for (const Leaf& l : leaves_) {
            pr.safe[l.clause] += cls[l.clause] == 2;
            pr.prohibited[l.clause] += cls[l.clause] == 0;
        }
        for (const Node& nd : nodes_) {
            pr.safe[nd.clause] += cls[nd.clause] == 2;
            pr.prohibited[nd.clause] += cls[nd.clause] == 0;
        }
    }
    for (std::size_t k = 0; k < n; ++k) {
        pr.safe[k] /= static_cast<double>(count);
        pr.prohibited[k] /= static_cast<double>(count);
    }
    // A node's expected work: its first operand's, then the second's unless the first decided.
    for (const Node& nd : nodes_) {
        const auto& c = cl[nd.clause];
        auto decides = [&](std::uint32_t x) { return nd.isMax ? pr.safe[x] : pr.prohibited[x]; };
        auto key = [&](std::uint32_t x) { return pr.cost[x] / std::max(decides(x), 1e-3); };
        const std::uint32_t a = key(c.a) <= key(c.b) ? c.a : c.b, b = a == c.a ? c.b : c.a;
        pr.cost[nd.clause] = pr.cost[a] + (1 - decides(a)) * pr.cost[b];
    }
    *this = ShortCircuit();
    tolerance_ = tolerance;
    build(tape, dofs, &pr);
}

void ShortCircuit::leafClasses(const double* q, std::vector<double>& slots,
                               std::vector<std::int8_t>& classOf) const {
    if (slots.size() < code_.slotCount()) slots.resize(code_.slotCount());
    double* s = slots.data();
    for (std::size_t r = 0; r < leaves_.size(); ++r) {
        const Leaf& l = leaves_[r];
        code_.run(q, s, groups_[r].begin, groups_[r].end);
        code_.run(q, s, l.begin, l.end);
        const double v = l.constant ? l.value : s[l.slot];
        classOf[l.clause] = std::abs(v) <= tolerance_ ? 1 : v < 0 ? 0 : 2;
    }
}

void ShortCircuit::build(const Tape& tape, std::span<const Dimension> dofs,
                         const Priority* priority) {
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
            node.clause = static_cast<std::uint32_t>(k);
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
    std::vector<std::uint32_t> rangeBegin(nodes_.size(), 0), rangeEnd(nodes_.size(), 0);
    std::function<void(std::uint32_t)> visit = [&](std::uint32_t node) {
        nodeSeen[node] = 1;
        rangeBegin[node] = static_cast<std::uint32_t>(order.size());
        std::vector<std::pair<double, std::int64_t>> kids; // leaf ≥ 0, node: −1 − id
        // Learned: expected work per chance of deciding this node alone; else cheapest first.
        auto learned = [&](std::uint32_t clause) {
            const double p =
                nodes_[node].isMax ? priority->safe[clause] : priority->prohibited[clause];
            return priority->cost[clause] / std::max(p, 1e-3);
        };
        for (std::uint32_t l : childLeaves[node])
            kids.emplace_back(
                priority ? learned(leafClause[l]) : static_cast<double>(segment[l].size()), l);
        for (std::uint32_t m : childNodes[node])
            kids.emplace_back(priority ? learned(nodes_[m].clause) : cost(m),
                              -1 - static_cast<std::int64_t>(m));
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
    const std::size_t L = order.size();
    std::vector<std::uint32_t> rank(leaves.size(), 0);
    for (std::size_t r = 0; r < L; ++r)
        rank[order[r]] = static_cast<std::uint32_t>(r);
    // Closed nodes: every leaf and node in the subtree has all its parents in the subtree (or is
    // the node itself), so once the node is decided nothing below it can matter.
    {
        std::vector<std::uint32_t> mark(nodes_.size(), 0);
        std::vector<std::uint32_t> stack;
        for (std::size_t v = 0; v < nodes_.size(); ++v) {
            const auto tag = static_cast<std::uint32_t>(v + 1);
            stack.assign(1, static_cast<std::uint32_t>(v));
            mark[v] = tag;
            std::vector<std::uint32_t> inside(1, static_cast<std::uint32_t>(v));
            while (!stack.empty()) {
                const std::uint32_t u = stack.back();
                stack.pop_back();
                for (std::uint32_t m : childNodes[u])
                    if (mark[m] != tag) {
                        mark[m] = tag;
                        stack.push_back(m);
                        inside.push_back(m);
                    }
            }
            bool closed = true;
            for (std::uint32_t u : inside) {
                if (u != v)
                    for (std::uint32_t p : nodes_[u].parents)
                        closed = closed && mark[p] == tag;
                for (std::uint32_t l : childLeaves[u])
                    for (std::uint32_t p : leaves[l].parents)
                        closed = closed && mark[p] == tag;
                if (!closed) break;
            }
            nodes_[v].closed = closed;
        }
    }
    // Lazy shared clauses: each belongs to the group of the first leaf in `order` that needs it,
    // and runs only when a leaf needing it runs (a query decided early skips most of them).
    constexpr std::uint32_t kNever = 0xffffffffu;
    std::vector<std::uint32_t> first(n, kNever);
    for (std::size_t k = n; k-- > 0;) {
        if (skel[k] || owner[k] == kNone) continue;
        if (leafOf[k] >= 0)
            first[k] = std::min(first[k], rank[static_cast<std::size_t>(leafOf[k])]);
        const int ar = detail::arity(cl[k].op);
        for (int i = 0; i < ar; ++i) {
            const std::uint32_t x = i == 0 ? cl[k].a : cl[k].b;
            first[x] = std::min(first[x], first[k]);
        }
    }
    std::vector<std::vector<std::uint32_t>> groupClauses(L);
    for (std::uint32_t k : prefix)
        groupClauses[first[k]].push_back(k); // ascending clause index: topological
    // Direct group dependencies of each group and each leaf's own clauses.
    auto groupsRead = [&](const std::vector<std::uint32_t>& clauses, std::uint32_t self,
                          std::vector<std::uint32_t>& out) {
        for (std::uint32_t k : clauses) {
            const int ar = detail::arity(cl[k].op);
            for (int i = 0; i < ar; ++i) {
                const std::uint32_t x = i == 0 ? cl[k].a : cl[k].b;
                if (owner[x] == kShared && first[x] != self) out.push_back(first[x]);
            }
        }
    };
    std::vector<std::vector<std::uint32_t>> groupDeps(L);
    for (std::uint32_t g = 0; g < L; ++g) {
        groupsRead(groupClauses[g], g, groupDeps[g]);
        std::sort(groupDeps[g].begin(), groupDeps[g].end());
        groupDeps[g].erase(std::unique(groupDeps[g].begin(), groupDeps[g].end()),
                           groupDeps[g].end());
    }
    // The new clause order: per leaf in order, its group then its own clauses.
    std::vector<std::uint32_t> sequence;
    std::vector<std::pair<std::size_t, std::size_t>> groupRange(L), leafRange(L);
    for (std::size_t r = 0; r < L; ++r) {
        std::size_t begin = sequence.size();
        sequence.insert(sequence.end(), groupClauses[r].begin(), groupClauses[r].end());
        groupRange[r] = {begin, sequence.size()};
        begin = sequence.size();
        const auto& seg = segment[order[r]];
        sequence.insert(sequence.end(), seg.begin(), seg.end());
        leafRange[r] = {begin, sequence.size()};
    }
    const std::size_t m = sequence.size();
    if (m == 0) {
        root_ = -1;
        return;
    }
    // Slots: a shared clause keeps its own slot for the whole query (a later leaf may read it);
    // a leaf's own clauses reuse slots within its segment (they run together, nothing else
    // reads them), the leaf's value being read right after.
    std::vector<std::uint32_t> slotOf(n, 0), freeSlots;
    std::uint32_t slots = 0;
    for (std::uint32_t k : prefix)
        slotOf[k] = slots++;
    std::vector<std::size_t> lastUse(n, 0);
    for (std::size_t p = 0; p < m; ++p) {
        const auto& c = cl[sequence[p]];
        const int ar = detail::arity(c.op);
        for (int i = 0; i < ar; ++i) {
            const std::uint32_t x = i == 0 ? c.a : c.b;
            lastUse[x] = std::max(lastUse[x], p);
        }
    }
    for (std::size_t r = 0; r < L; ++r)
        for (std::size_t p = leafRange[r].first; p < leafRange[r].second; ++p) {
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
                if (owner[x] != kShared && lastUse[x] == p && !(i == 1 && c.b == c.a))
                    freeSlots.push_back(slotOf[x]);
            }
            if (p + 1 == leafRange[r].second) // the leaf, read right after its segment
                freeSlots.push_back(slotOf[k]);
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
    prefixEnd_ = 0;
    for (std::size_t r = 0; r < L; ++r) {
        Group g;
        g.begin = codeAt[groupRange[r].first];
        g.end = codeAt[groupRange[r].second];
        g.depBegin = static_cast<std::uint32_t>(deps_.size());
        deps_.insert(deps_.end(), groupDeps[r].begin(), groupDeps[r].end());
        g.depEnd = static_cast<std::uint32_t>(deps_.size());
        groups_.push_back(g);
        prefixEnd_ += g.end - g.begin;
    }
    // Per leaf: the groups it needs, closed under the groups' own dependencies, ascending (a
    // group depends only on groups of smaller index: its clauses' operands are needed by its
    // leaf, so first needed no later).
    std::vector<std::uint32_t> seen(L, 0), stack, need;
    for (std::size_t r = 0; r < L; ++r) {
        const std::uint32_t leafClause0 = leafClause[order[r]];
        Leaf l = leaves[order[r]];
        l.begin = codeAt[leafRange[r].first];
        l.end = codeAt[leafRange[r].second];
        l.slot = slotOf[leafClause0];
        l.clause = leafClause0;
        l.constant = cl[leafClause0].op == Op::Constant;
        l.value = cl[leafClause0].imm;
        const auto tag = static_cast<std::uint32_t>(r + 1);
        stack.clear();
        need.clear();
        std::vector<std::uint32_t> direct;
        const auto& seg = segment[order[r]];
        groupsRead(seg, kNever, direct);
        if (owner[leafClause0] == kShared) direct.push_back(first[leafClause0]);
        std::sort(direct.begin(), direct.end());
        direct.erase(std::unique(direct.begin(), direct.end()), direct.end());
        l.directBegin = static_cast<std::uint32_t>(deps_.size());
        deps_.insert(deps_.end(), direct.begin(), direct.end());
        l.directEnd = static_cast<std::uint32_t>(deps_.size());
        for (std::uint32_t g : direct)
            if (seen[g] != tag) {
                seen[g] = tag;
                stack.push_back(g);
            }
        while (!stack.empty()) {
            const std::uint32_t g = stack.back();
            stack.pop_back();
            need.push_back(g);
            for (std::uint32_t h : groupDeps[g])
                if (seen[h] != tag) {
                    seen[h] = tag;
                    stack.push_back(h);
                }
        }
        std::sort(need.begin(), need.end());
        l.groupsBegin = static_cast<std::uint32_t>(groupOrder_.size());
        for (std::uint32_t g : need)
            if (groups_[g].end > groups_[g].begin) groupOrder_.push_back(g);
        l.groupsEnd = static_cast<std::uint32_t>(groupOrder_.size());
        leaves_.push_back(std::move(l));
    }
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        nodes_[i].rangeBegin = rangeBegin[i];
        nodes_[i].rangeEnd = rangeEnd[i];
    }
    auto flatten = [&](auto& x) {
        x.pBegin = static_cast<std::uint32_t>(parents_.size());
        parents_.insert(parents_.end(), x.parents.begin(), x.parents.end());
        x.pEnd = static_cast<std::uint32_t>(parents_.size());
        x.parents = {};
    };
    for (Node& x : nodes_)
        flatten(x);
    for (Leaf& x : leaves_)
        flatten(x);
}

namespace {
// Per-thread query state, valid for the query whose epoch it carries (no reset per query).
struct NodeState {
    std::uint32_t epoch = 0;
    std::int8_t cls = -1, agg = 0, pending = 0;
};
struct QueryState {
    std::uint32_t epoch = 0;
    std::vector<NodeState> nodes;
    std::vector<std::uint32_t> groupDone;
    std::vector<std::pair<std::uint32_t, int>> stack;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> groupStack; ///< group, next dependency
};
thread_local QueryState state;
} // namespace

int ShortCircuit::classify(const double* q, std::vector<double>& slots, std::size_t* executed,
                           std::size_t* leavesRun) const {
    if (root_ < 0) return -1;
    if (slots.size() < code_.slotCount()) slots.resize(code_.slotCount());
    double* s = slots.data();
    QueryState& st = state;
    if (st.nodes.size() < nodes_.size()) st.nodes.resize(nodes_.size());
    if (st.groupDone.size() < groups_.size()) st.groupDone.resize(groups_.size(), 0);
    if (++st.epoch == 0) { // wrapped: forget every older epoch
        std::fill(st.nodes.begin(), st.nodes.end(), NodeState{});
        std::fill(st.groupDone.begin(), st.groupDone.end(), 0);
        st.epoch = 1;
    }
    const std::uint32_t epoch = st.epoch;
    NodeState* ns = st.nodes.data();
    std::uint32_t* done = st.groupDone.data();
    auto node = [&](std::uint32_t i) -> NodeState& {
        NodeState& x = ns[i];
        if (x.epoch != epoch) {
            x.epoch = epoch;
            x.cls = -1;
            x.agg = nodes_[i].isMax ? 0 : 2;
            x.pending = static_cast<std::int8_t>(nodes_[i].children);
        }
        return x;
    };
    auto decidedAt = [&](std::uint32_t i) { return ns[i].epoch == epoch && ns[i].cls >= 0; };
    const std::uint32_t* parents = parents_.data();
    const std::uint32_t* deps = deps_.data();
    auto& gstack = st.groupStack;
    std::size_t work = 0, run = 0;
    // Classes: 0 prohibited < 1 contact < 2 safe; max/min of values ↔ max/min of classes.
    // offer() returns the outermost node decided by the offer of class c to `start` (or −1).
    auto& stack = st.stack;
    auto offer = [&](std::uint32_t i, int k) {
        std::int64_t top = -1;
        stack.clear();
        for (;;) {
            NodeState& x = node(i);
            const Node& nd = nodes_[i];
            int decided = -1;
            if (x.cls < 0) {
                if (nd.isMax ? k == 2 : k == 0) {
                    decided = k;
                } else {
                    x.agg = static_cast<std::int8_t>(nd.isMax ? std::max<int>(x.agg, k)
                                                              : std::min<int>(x.agg, k));
                    if (--x.pending == 0) decided = x.agg;
                }
            }
            if (decided >= 0) {
                x.cls = static_cast<std::int8_t>(decided);
                top = i;
                if (nd.pEnd - nd.pBegin == 1) { // the common case: one parent, no stack
                    i = parents[nd.pBegin];
                    k = decided;
                    continue;
                }
                for (std::uint32_t p = nd.pBegin; p < nd.pEnd; ++p)
                    stack.emplace_back(parents[p], decided);
            }
            if (stack.empty()) return top;
            std::tie(i, k) = stack.back();
            stack.pop_back();
        }
    };
    const auto root = static_cast<std::uint32_t>(root_);
    const std::size_t count = leaves_.size();
    for (std::size_t i = 0; i < count;) {
        const Leaf& l = leaves_[i];
        bool needed = false;
        for (std::uint32_t p = l.pBegin; p < l.pEnd && !needed; ++p)
            needed = !decidedAt(parents[p]);
        if (!needed) {
            ++i;
            continue;
        }
        // Its groups, each after the groups it reads (depth first; a group done this query
        // ends the descent).
        for (std::uint32_t j = l.directBegin; j < l.directEnd; ++j) {
            if (done[deps[j]] == epoch) continue;
            gstack.clear();
            gstack.emplace_back(deps[j], groups_[deps[j]].depBegin);
            while (!gstack.empty()) {
                const std::uint32_t g = gstack.back().first;
                const std::uint32_t next = gstack.back().second;
                if (next < groups_[g].depEnd) {
                    gstack.back().second = next + 1;
                    const std::uint32_t h = deps[next];
                    if (done[h] != epoch) gstack.emplace_back(h, groups_[h].depBegin);
                    continue;
                }
                gstack.pop_back();
                done[g] = epoch;
                code_.run(q, s, groups_[g].begin, groups_[g].end);
                work += groups_[g].end - groups_[g].begin;
            }
        }
        code_.run(q, s, l.begin, l.end);
        work += l.end - l.begin;
        ++run;
        const double v = l.constant ? l.value : s[l.slot];
        const int c = std::abs(v) <= tolerance_ ? 1 : v < 0 ? 0 : 2;
        std::int64_t top = -1;
        for (std::uint32_t p = l.pBegin; p < l.pEnd; ++p) {
            const std::int64_t t = offer(parents[p], c);
            if (t >= 0) top = t;
        }
        if (decidedAt(root)) break;
        // A decided closed node's remaining leaves (those first visited through it follow it
        // in the order, depth first) cannot matter: skip them. Below a node that is not
        // closed, the needed test above skips only leaves whose parents are all decided.
        const Node* t = top >= 0 ? &nodes_[static_cast<std::size_t>(top)] : nullptr;
        i = t && t->closed && i >= t->rangeBegin ? std::max<std::size_t>(i + 1, t->rangeEnd)
                                                 : i + 1;
    }
    if (executed) *executed = work;
    if (leavesRun) *leavesRun = run;
    return decidedAt(root) ? ns[root].cls : -1;
}

} // namespace orienteer::kernel
