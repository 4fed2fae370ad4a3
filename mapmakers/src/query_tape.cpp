#include "query_tape.hpp"

#include "orienteer/kernel/point.hpp"

#include <algorithm>
#include <cmath>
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

Set rebuild(Op op, const Set& a, const Set& b, unsigned exponent) {
    switch (op) {
    case Op::Neg:
        return -a;
    case Op::Abs:
        return abs(a);
    case Op::Sin:
        return sin(a);
    case Op::Cos:
        return cos(a);
    case Op::Sqrt:
        return sqrt(a);
    case Op::Ssqrt:
        return ssqrt(a);
    case Op::Pow:
        return pow(a, exponent);
    case Op::Add:
        return a + b;
    case Op::Sub:
        return a - b;
    case Op::Mul:
        return a * b;
    case Op::Div:
        return a / b;
    case Op::Min:
        return a | b;
    default:
        return a & b;
    }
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
                r = rebuild(n->op(), a, b, n->exponent());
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

// Same as the kernel's (kernel/src/dag.hpp), so Pow and Ssqrt give the same bits.
inline double powInt(double x, unsigned n) {
    double result = 1;
    bool negative = x < 0 && (n & 1u);
    double base = x < 0 ? -x : x;
    while (n) {
        if (n & 1u) result *= base;
        n >>= 1u;
        if (n) base *= base;
    }
    return negative ? -result : result;
}
inline double ssqrtValue(double x) {
    return x < 0 ? -std::sqrt(-x) : std::sqrt(x);
}

bool isBinary(Op op) {
    return op >= Op::Add;
}
} // namespace

QueryTape::QueryTape(const kernel::Tape& tape, std::span<const kernel::Dimension> dofs)
    : tape_(tape), dofs_(dofs.begin(), dofs.end()) {
    const auto clauses = tape.clauses();
    slotCount_ = static_cast<std::uint32_t>(tape.slotCount());
    result_ = tape.resultSlot();
    if (tape.slotCount() >= 0xffff) {
        generic_ = true;
        return;
    }
    std::vector<std::uint32_t> dofOfRow;
    for (kernel::Dimension d : tape.inputs()) {
        auto it = std::find(dofs.begin(), dofs.end(), d);
        dofOfRow.push_back(it == dofs.end() ? kNoDof
                                            : static_cast<std::uint32_t>(it - dofs.begin()));
    }
    // A constant clause is emitted only when some use cannot take it as an immediate.
    std::vector<std::uint8_t> needed(clauses.size(), 0);
    needed.back() = 1;
    for (const auto& c : clauses) {
        if (c.op <= Op::Flat) continue;
        const bool bin = isBinary(c.op);
        const bool ca = clauses[c.a].op == Op::Constant;
        const bool cb = bin && clauses[c.b].op == Op::Constant;
        if (!bin || (ca && cb)) {
            needed[c.a] = 1;
            if (bin) needed[c.b] = 1;
        }
    }
    code_.reserve(clauses.size());
    for (std::size_t k = 0; k < clauses.size(); ++k) {
        const auto& c = clauses[k];
        Code q{};
        q.out = static_cast<std::uint16_t>(c.out);
        switch (c.op) {
        case Op::Constant:
            if (!needed[k]) continue;
            q.op = kConst;
            q.imm = c.imm;
            break;
        case Op::Var: // as a one-term flat: 0 + 1·x is x exactly
            q.op = kFlat;
            q.a = 1;
            terms_.push_back({dofOfRow[c.a], 1.0});
            break;
        case Op::Flat:
            q.op = kFlat;
            q.a = static_cast<std::uint16_t>(c.b);
            q.imm = c.imm;
            if (c.b > 0xffff) {
                generic_ = true;
                return;
            }
            for (std::uint32_t i = c.a; i < c.a + c.b; ++i)
                terms_.push_back({dofOfRow[tape.terms()[i].row], tape.terms()[i].coefficient});
            break;
        default: {
            q.a = static_cast<std::uint16_t>(c.sa);
            q.b = static_cast<std::uint16_t>(c.sb);
            if (!isBinary(c.op)) {
                q.op = static_cast<std::uint8_t>(
                    kNeg + (static_cast<int>(c.op) - static_cast<int>(Op::Neg)));
                if (c.op == Op::Pow) q.imm = c.b;
                break;
            }
            const bool ca = clauses[c.a].op == Op::Constant;
            const bool cb = clauses[c.b].op == Op::Constant;
            q.op = static_cast<std::uint8_t>(kAdd +
                                             (static_cast<int>(c.op) - static_cast<int>(Op::Add)));
            if (ca == cb) break;
            q.imm = ca ? clauses[c.a].imm : clauses[c.b].imm;
            q.a = static_cast<std::uint16_t>(ca ? c.sb : c.sa);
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
    double* s = slots.data();
    const Term* t = terms_.data();
    for (const Code& c : code_) {
        double v;
        switch (c.op) {
        case kConst:
            v = c.imm;
            break;
        case kFlat:
            v = c.imm;
            for (const Term* e = t + c.a; t != e; ++t)
                v += t->coefficient * (t->dof == kNoDof ? 0.0 : q[t->dof]);
            break;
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
            v = ssqrtValue(s[c.a]);
            break;
        case kPow:
            v = powInt(s[c.a], static_cast<unsigned>(c.imm));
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
    return s[result_];
}

} // namespace orienteer::mapmakers::detail
