#pragma once
// The range of one tape clause over a box (internal), shared by IntervalEvaluator::eval
// (eval_interval.cpp) and the forward pass of pruning (prune.cpp), so both compute the same
// interval for every clause.
#include "orienteer/kernel/interval.hpp"
#include "orienteer/kernel/tape.hpp"

#include "ops.hpp"
#include "rounding.hpp"

namespace orienteer::kernel::detail {

/// Σ coefficient·x + offset over a box, bit-identical to acc + Interval(c) * x term by term
/// (operator* with a point factor reduces to these two products; evaluate.cpp's tree walk), without
/// the general cases.
inline Interval flatRange(const Tape::Clause& c, const Tape::Term* terms, const Interval* x) {
    double lo = c.imm, hi = c.imm;
    for (std::uint32_t i = c.a, e = c.a + c.b; i < e; ++i) {
        const double w = terms[i].coefficient;
        const Interval& v = x[terms[i].row];
        if (v.isEmpty()) return Interval::empty();
        double pl = w >= 0 ? w * v.lo() : w * v.hi(), ph = w >= 0 ? w * v.hi() : w * v.lo();
        if (pl != pl) pl = 0; // 0 · inf, as in operator*
        if (ph != ph) ph = 0;
        lo = roundDown(lo + roundDown(pl));
        hi = roundUp(hi + roundUp(ph));
    }
    return Interval(lo, hi);
}

/// The range of clause c, whose opcode is `op`: leaves from the input ranges x (by row),
/// operators from the operand slots s.
template <Op op>
inline Interval clauseRange(const Tape::Clause& c, const Tape::Term* terms, const Interval* x,
                            const Interval* s) {
    if constexpr (op == Op::Constant)
        return Interval(c.imm);
    else if constexpr (op == Op::Var)
        return x[c.a];
    else if constexpr (op == Op::Flat)
        return flatRange(c, terms, x);
    else
        return apply<op>(s[c.sa], s[c.sb], c.b);
}

} // namespace orienteer::kernel::detail
