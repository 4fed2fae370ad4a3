#include "query_tape.hpp"

#include "orienteer/kernel/point.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <unordered_map>

namespace orienteer::mapmakers::detail {

using kernel::NodePtr;
using kernel::Op;
using kernel::Set;

namespace {

// X when n is 0.5 · (X + |X|) (isMax) or 0.5 · (X − |X|), else null.
const NodePtr* halfPattern(const NodePtr& n, bool& isMax) {
    if (n->op() != Op::Mul) return nullptr;
    auto isHalf = [](const NodePtr& c) { return c->op() == Op::Constant && c->value() == 0.5; };
    const NodePtr* e = isHalf(n->a()) ? &n->b() : isHalf(n->b()) ? &n->a() : nullptr;
    if (!e) return nullptr;
    const NodePtr& s = *e;
    if (s->op() == Op::Add) {
        isMax = true;
        if (s->a()->op() == Op::Abs && s->a()->a() == s->b()) return &s->b();
        if (s->b()->op() == Op::Abs && s->b()->a() == s->a()) return &s->a();
    }
    if (s->op() == Op::Sub && s->b()->op() == Op::Abs && s->b()->a() == s->a()) {
        isMax = false;
        return &s->a();
    }
    return nullptr;
}

} // namespace

kernel::Set prunableForm(const kernel::Set& s) {
    // Post-order over the DAG without recursion (sets can be deep); nodes above no pattern are
    // kept as they are, so the rewrite only re-interns the ancestors of rewritten nodes. The
    // factories' simplifications cannot fire on a rebuilt parent: they test for constant, flat,
    // Neg or Abs operands, and a rewritten operand is a Min/Max node where the original was a Mul.
    std::unordered_map<const kernel::Node*, Set> done;
    std::vector<std::pair<NodePtr, bool>> stack{{s.node(), false}};
    while (!stack.empty()) {
        auto [n, expanded] = stack.back();
        stack.pop_back();
        if (done.count(n.get())) continue;
        bool isMax = false;
        const NodePtr* x = halfPattern(n, isMax);
        if (!expanded) {
            stack.emplace_back(n, true);
            if (x)
                stack.emplace_back(*x, false);
            else if (n->a()) {
                stack.emplace_back(n->a(), false);
                if (n->b()) stack.emplace_back(n->b(), false);
            }
            continue;
        }
        Set r(n);
        if (x) {
            const Set& xs = done.at(x->get());
            r = isMax ? (xs & Set::constant(0.0)) : (xs | Set::constant(0.0));
        } else if (n->a()) {
            const Set& a = done.at(n->a().get());
            const Set b = n->b() ? done.at(n->b().get()) : Set();
            if (a.node() != n->a() || (n->b() && b.node() != n->b()))
                r = kernel::applyOp(n->op(), a, b, n->exponent());
        }
        done.emplace(n.get(), r);
    }
    return done.at(s.node().get());
}

namespace {
constexpr std::uint32_t kNoDof = std::numeric_limits<std::uint32_t>::max();

// Opcodes of QueryTape: the kernel's, plus binary ops with a constant operand on either side.
enum Code : std::uint8_t {
    kConst,
    kFlat,
    kNeg,
    kAbs,
    kSin,
    kCos,
    kSqrt,
    kSsqrt,
    kPow,
    kAdd,
    kSub,
    kMul,
    kDiv,
    kMin,
    kMax,
    kAddC, // s[a] + imm (also imm + s[a]: IEEE addition commutes)
    kMulC, // s[a] * imm
    kSubC, // s[a] - imm
    kCSub, // imm - s[a]
    kDivC, // s[a] / imm
    kCDiv, // imm / s[a]
    kMinC, // std::min(s[a], imm)
    kCMin, // std::min(imm, s[a])
    kMaxC,
    kCMax,
};

bool isBinary(Op op) {
    return op >= Op::Add;
}
} // namespace

QueryTape::QueryTape(const kernel::Tape& tape, std::span<const kernel::Dimension> dofs)
    : QueryTape(tape, dofs, {}, {}, 0) {}

QueryTape::QueryTape(const kernel::Tape& tape, std::span<const kernel::Dimension> dofs,
                     std::span<const std::uint32_t> order, std::span<const std::uint32_t> slotOf,
                     std::uint32_t slotCount)
    : tape_(tape), dofs_(dofs.begin(), dofs.end()) {
    const auto clauses = tape.clauses();
    const bool own = !order.empty();
    slotCount_ = own ? slotCount : static_cast<std::uint32_t>(tape.slotCount());
    result_ = own ? slotOf[clauses.size() - 1] : tape.resultSlot();
    if (slotCount_ >= 0xffff || tape.terms().size() >= 0xffffffffu) {
        generic_ = true;
        return;
    }
    for (kernel::Dimension d : tape.inputs()) {
        auto it = std::find(dofs.begin(), dofs.end(), d);
        dofOfRow_.push_back(it == dofs.end() ? kNoDof
                                             : static_cast<std::uint32_t>(it - dofs.begin()));
    }
    // A constant clause is emitted only when some use cannot take it as an immediate.
    needed_.assign(clauses.size(), 0);
    needed_.back() = 1;
    for (const auto& c : clauses) {
        if (c.op <= Op::Flat) continue;
        const bool bin = isBinary(c.op);
        const bool ca = clauses[c.a].op == Op::Constant;
        const bool cb = bin && clauses[c.b].op == Op::Constant;
        if (!bin || (ca && cb)) {
            needed_[c.a] = 1;
            if (bin) needed_[c.b] = 1;
        }
    }
    code_.reserve(clauses.size());
    if (own) {
        for (std::uint32_t k : order)
            append(tape, k, slotOf.data());
    } else {
        for (std::size_t k = 0; k < clauses.size(); ++k)
            append(tape, k, nullptr);
    }
}

void QueryTape::append(const kernel::Tape& tape, std::size_t k, const std::uint32_t* slotOf) {
    const auto clauses = tape.clauses();
    const auto& c = clauses[k];
    auto slot = [&](std::uint32_t clause, std::uint32_t kernelSlot) {
        return static_cast<std::uint16_t>(slotOf ? slotOf[clause] : kernelSlot);
    };
    Code q{};
    q.out = slot(static_cast<std::uint32_t>(k), c.out);
    auto termStart = [&] {
        const auto start = static_cast<std::uint32_t>(terms_.size());
        q.b = static_cast<std::uint16_t>(start & 0xffff);
        q.spare = static_cast<std::uint16_t>(start >> 16);
    };
    switch (c.op) {
    case Op::Constant:
        if (!needed_[k]) return;
        q.op = kConst;
        q.imm = c.imm;
        break;
    case Op::Var: // as a one-term flat: 0 + 1·x is x exactly
        q.op = kFlat;
        q.a = 1;
        termStart();
        terms_.push_back({dofOfRow_[c.a], 1.0});
        break;
    case Op::Flat:
        if (c.b > 0xffff) {
            generic_ = true;
            return;
        }
        q.op = kFlat;
        q.a = static_cast<std::uint16_t>(c.b);
        q.imm = c.imm;
        termStart();
        for (std::uint32_t i = c.a; i < c.a + c.b; ++i)
            terms_.push_back({dofOfRow_[tape.terms()[i].row], tape.terms()[i].coefficient});
        break;
    default: {
        q.a = slot(c.a, c.sa);
        q.b = isBinary(c.op) ? slot(c.b, c.sb) : 0;
        if (!isBinary(c.op)) {
            q.op = static_cast<std::uint8_t>(kNeg +
                                             (static_cast<int>(c.op) - static_cast<int>(Op::Neg)));
            if (c.op == Op::Pow) q.imm = c.b;
            break;
        }
        const bool ca = clauses[c.a].op == Op::Constant;
        const bool cb = clauses[c.b].op == Op::Constant;
        q.op =
            static_cast<std::uint8_t>(kAdd + (static_cast<int>(c.op) - static_cast<int>(Op::Add)));
        if (ca == cb) break;
        q.imm = ca ? clauses[c.a].imm : clauses[c.b].imm;
        q.a = ca ? slot(c.b, c.sb) : slot(c.a, c.sa);
        switch (c.op) {
        case Op::Add:
            q.op = kAddC;
            break;
        case Op::Mul:
            q.op = kMulC;
            break;
        case Op::Sub:
            q.op = ca ? kCSub : kSubC;
            break;
        case Op::Div:
            q.op = ca ? kCDiv : kDivC;
            break;
        case Op::Min:
            q.op = ca ? kCMin : kMinC;
            break;
        default:
            q.op = ca ? kCMax : kMaxC;
            break;
        }
    }
    }
    code_.push_back(q);
}

double QueryTape::eval(const double* q, std::vector<double>& slots) const {
    if (generic_) {
        kernel::Point p;
        for (std::size_t i = 0; i < dofs_.size(); ++i)
            p.set(dofs_[i], q[i]);
        thread_local kernel::PointEvaluator e;
        return e.eval(tape_, p);
    }
    if (slots.size() < slotCount_) slots.resize(slotCount_);
    run(q, slots.data(), 0, code_.size());
    return slots[result_];
}

void QueryTape::run(const double* q, double* s, std::size_t begin, std::size_t end) const {
    const Term* terms = terms_.data();
    for (const Code *cp = code_.data() + begin, *ce = code_.data() + end; cp != ce; ++cp) {
        const Code& c = *cp;
        double v;
        switch (c.op) {
        case kConst:
            v = c.imm;
            break;
        case kFlat: {
            v = c.imm;
            const Term* t = terms + (c.b | (std::uint32_t(c.spare) << 16));
            for (const Term* e = t + c.a; t != e; ++t)
                v += t->coefficient * (t->dof == kNoDof ? 0.0 : q[t->dof]);
            break;
        }
        case kNeg:
            v = -s[c.a];
            break;
        case kAbs:
            v = std::abs(s[c.a]);
            break;
        case kSin:
            v = std::sin(s[c.a]);
            break;
        case kCos:
            v = std::cos(s[c.a]);
            break;
        case kSqrt:
            v = std::sqrt(s[c.a]);
            break;
        case kSsqrt:
            v = kernel::ssqrtValue(s[c.a]); // same bits as the kernel
            break;
        case kPow:
            v = kernel::powInt(s[c.a], static_cast<unsigned>(c.imm));
            break;
        case kAdd:
            v = s[c.a] + s[c.b];
            break;
        case kSub:
            v = s[c.a] - s[c.b];
            break;
        case kMul:
            v = s[c.a] * s[c.b];
            break;
        case kDiv:
            v = s[c.a] / s[c.b];
            break;
        case kMin:
            v = std::min(s[c.a], s[c.b]);
            break;
        case kMax:
            v = std::max(s[c.a], s[c.b]);
            break;
        case kAddC:
            v = s[c.a] + c.imm;
            break;
        case kMulC:
            v = s[c.a] * c.imm;
            break;
        case kSubC:
            v = s[c.a] - c.imm;
            break;
        case kCSub:
            v = c.imm - s[c.a];
            break;
        case kDivC:
            v = s[c.a] / c.imm;
            break;
        case kCDiv:
            v = c.imm / s[c.a];
            break;
        case kMinC:
            v = std::min(s[c.a], c.imm);
            break;
        case kCMin:
            v = std::min(c.imm, s[c.a]);
            break;
        case kMaxC:
            v = std::max(s[c.a], c.imm);
            break;
        default: // kCMax
            v = std::max(c.imm, s[c.a]);
            break;
        }
        s[c.out] = v;
    }
}

} // namespace orienteer::mapmakers::detail

namespace orienteer::mapmakers::detail {

namespace {
int arityOf(Op op) {
    return op <= Op::Flat ? 0 : isBinary(op) ? 2 : 1;
}
} // namespace

ShortCircuit::ShortCircuit(const kernel::Tape& tape, std::span<const kernel::Dimension> dofs,
                           double tolerance)
    : tolerance_(tolerance) {
    const auto cl = tape.clauses();
    const std::size_t n = cl.size();
    auto isBool = [&](std::size_t k) { return cl[k].op == Op::Min || cl[k].op == Op::Max; };
    if (n == 0 || !isBool(n - 1)) return;
    // Skeleton: min/max clauses used only by skeleton clauses, from the root down.
    std::vector<std::uint8_t> skel(n, 0), usedOutside(n, 0), used(n, 0);
    for (std::size_t k = n; k-- > 0;) {
        skel[k] = isBool(k) && (k == n - 1 || (used[k] && !usedOutside[k]));
        const int ar = arityOf(cl[k].op);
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
        const int ar = arityOf(cl[k].op);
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
        const int ar = arityOf(c.op);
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
        const int ar = arityOf(c.op);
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
    {
        // Re-derive: a clause emits code unless it is a folded constant.
        std::vector<std::uint8_t> needed(n, 0);
        needed[n - 1] = 1;
        for (const auto& c : cl) {
            if (c.op <= Op::Flat) continue;
            const bool bin = isBinary(c.op);
            const bool ca = cl[c.a].op == Op::Constant;
            const bool cb = bin && cl[c.b].op == Op::Constant;
            if (!bin || (ca && cb)) {
                needed[c.a] = 1;
                if (bin) needed[c.b] = 1;
            }
        }
        std::uint32_t at = 0;
        for (std::size_t p = 0; p < m; ++p) {
            codeAt[p] = at;
            const std::uint32_t k = sequence[p];
            if (cl[k].op != Op::Constant || needed[k]) ++at;
        }
        codeAt[m] = at;
        if (at != code_.size()) { // the encoding and this count must agree
            root_ = -1;
            return;
        }
    }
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

} // namespace orienteer::mapmakers::detail
