#include "orienteer/kernel/query_tape.hpp"

#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/point.hpp"

#include "ops.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace orienteer::kernel {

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
    kVar, // the configuration value of a term (0 for a dimension that is not a DOF)
};
// append() maps an operator to its code by offset from Neg (unary) and from Add (binary).
static_assert(kPow - kNeg == static_cast<int>(Op::Pow) - static_cast<int>(Op::Neg));
static_assert(kMax - kAdd == static_cast<int>(Op::Max) - static_cast<int>(Op::Add));

using detail::binary;
using detail::isBinary;
using detail::unary;
} // namespace

QueryTape::QueryTape(const Tape& tape, std::span<const Dimension> dofs)
    : QueryTape(tape, dofs, {}, {}, 0) {}

QueryTape::QueryTape(const Tape& tape, std::span<const Dimension> dofs,
                     std::span<const std::uint32_t> order, std::span<const std::uint32_t> slotOf,
                     std::uint32_t slotCount)
    : tape_(tape), dofs_(dofs.begin(), dofs.end()) {
    const auto clauses = tape.clauses();
    const bool own = !order.empty();
    slotCount_ = own ? slotCount : static_cast<std::uint32_t>(tape.slotCount());
    result_ = own ? slotOf[clauses.size() - 1] : tape.resultSlot();
    // Code addresses 16-bit slots and 24-bit term indices (Flat terms and one a Var).
    if (slotCount_ >= 0xffff || tape.terms().size() + clauses.size() >= (1u << 24)) {
        generic_ = true;
        return;
    }
    for (Dimension d : tape.inputs()) {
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
    // Exactly what is emitted (a map keeps its query tape for its life: no slack).
    std::size_t emitted = 0, termCount = 0;
    auto count = [&](std::size_t k) {
        const Op op = clauses[k].op;
        emitted += op != Op::Constant || needed_[k];
        termCount += op == Op::Var ? 1 : op == Op::Flat ? clauses[k].b : 0;
    };
    if (own)
        for (std::uint32_t k : order)
            count(k);
    else
        for (std::size_t k = 0; k < clauses.size(); ++k)
            count(k);
    code_.reserve(emitted);
    terms_.reserve(termCount);
    if (own) {
        for (std::uint32_t k : order)
            append(tape, k, slotOf.data());
    } else {
        for (std::size_t k = 0; k < clauses.size(); ++k)
            append(tape, k, nullptr);
    }
}

void QueryTape::append(const Tape& tape, std::size_t k, const std::uint32_t* slotOf) {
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
        q.spare = static_cast<std::uint8_t>(start >> 16);
    };
    switch (c.op) {
    case Op::Constant:
        if (!needed_[k]) return;
        q.op = kConst;
        q.imm = c.imm;
        break;
    case Op::Var: // one term, not a flat: 0 + 1·x would turn x = −0 into +0
        q.op = kVar;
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
        Point p;
        for (std::size_t i = 0; i < dofs_.size(); ++i)
            p.set(dofs_[i], q[i]);
        thread_local PointEvaluator e;
        return e.eval(tape_, p);
    }
    if (slots.size() < slotCount_) slots.resize(slotCount_);
    run(q, slots.data(), 0, code_.size());
    return slots[result_];
}

void QueryTape::run(const double* q, double* s, std::size_t begin, std::size_t end) const {
    // Every case applies the kernel's operator (ops.hpp) to the operands in the tape's order:
    // the immediate forms only say where an operand is read from.
    const Term* terms = terms_.data();
    for (const Code *cp = code_.data() + begin, *ce = code_.data() + end; cp != ce; ++cp) {
        const Code& c = *cp;
        double v;
        switch (c.op) {
        case kConst:
            v = c.imm;
            break;
        case kFlat: { // offset first, then the terms in order, as PointEvaluator
            v = c.imm;
            const Term* t = terms + (c.b | (std::uint32_t(c.spare) << 16));
            for (const Term* e = t + c.a; t != e; ++t)
                v += t->coefficient * (t->dof == kNoDof ? 0.0 : q[t->dof]);
            break;
        }
        case kVar: {
            const Term& t = terms[c.b | (std::uint32_t(c.spare) << 16)];
            v = t.dof == kNoDof ? 0.0 : q[t.dof];
            break;
        }
        case kNeg:
            v = unary<Op::Neg>(s[c.a]);
            break;
        case kAbs:
            v = unary<Op::Abs>(s[c.a]);
            break;
        case kSin:
            v = unary<Op::Sin>(s[c.a]);
            break;
        case kCos:
            v = unary<Op::Cos>(s[c.a]);
            break;
        case kSqrt:
            v = unary<Op::Sqrt>(s[c.a]);
            break;
        case kSsqrt:
            v = unary<Op::Ssqrt>(s[c.a]);
            break;
        case kPow:
            v = unary<Op::Pow>(s[c.a], static_cast<unsigned>(c.imm));
            break;
        case kAdd:
            v = binary<Op::Add>(s[c.a], s[c.b]);
            break;
        case kSub:
            v = binary<Op::Sub>(s[c.a], s[c.b]);
            break;
        case kMul:
            v = binary<Op::Mul>(s[c.a], s[c.b]);
            break;
        case kDiv:
            v = binary<Op::Div>(s[c.a], s[c.b]);
            break;
        case kMin:
            v = binary<Op::Min>(s[c.a], s[c.b]);
            break;
        case kMax:
            v = binary<Op::Max>(s[c.a], s[c.b]);
            break;
        case kAddC:
            v = binary<Op::Add>(s[c.a], c.imm);
            break;
        case kMulC:
            v = binary<Op::Mul>(s[c.a], c.imm);
            break;
        case kSubC:
            v = binary<Op::Sub>(s[c.a], c.imm);
            break;
        case kCSub:
            v = binary<Op::Sub>(c.imm, s[c.a]);
            break;
        case kDivC:
            v = binary<Op::Div>(s[c.a], c.imm);
            break;
        case kCDiv:
            v = binary<Op::Div>(c.imm, s[c.a]);
            break;
        case kMinC:
            v = binary<Op::Min>(s[c.a], c.imm);
            break;
        case kCMin:
            v = binary<Op::Min>(c.imm, s[c.a]);
            break;
        case kMaxC:
            v = binary<Op::Max>(s[c.a], c.imm);
            break;
        case kCMax:
            v = binary<Op::Max>(c.imm, s[c.a]);
            break;
        default:
            throw std::logic_error("QueryTape: code " + std::to_string(int(c.op)) +
                                   " is not one of its opcodes");
        }
        s[c.out] = v;
    }
}

bool QueryTape::emits(std::size_t k) const {
    return tape_.clauses()[k].op != Op::Constant || needed_[k];
}

} // namespace orienteer::kernel
