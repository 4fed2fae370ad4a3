#include "orienteer/kernel/eval_interval.hpp"

#include "interval_clause.hpp"

namespace orienteer::kernel {

Interval IntervalEvaluator::eval(const Tape& t, const Box& b) {
    std::span<const Dimension> in = t.inputs();
    inputs_.resize(in.size());
    for (std::size_t r = 0; r < in.size(); ++r)
        inputs_[r] = b[in[r]];
    slots_.resize(t.slotCount());
    Interval* s = slots_.data();
    const Interval* x = inputs_.data();
    const Tape::Term* terms = t.terms().data();
    for (const Tape::Clause& c : t.clauses())
        s[c.out] = detail::visitOp(c.op, [&](auto tag) {
            return detail::clauseRange<decltype(tag)::value>(c, terms, x, s);
        });
    return s[t.resultSlot()];
}

} // namespace orienteer::kernel
