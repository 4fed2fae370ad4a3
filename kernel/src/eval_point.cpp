#include "orienteer/kernel/eval_point.hpp"

#include "ops.hpp"

namespace orienteer::kernel {

double PointEvaluator::eval(const Tape& t, const Point& p) {
    std::span<const Dimension> in = t.inputs();
    inputs_.resize(in.size());
    for (std::size_t r = 0; r < in.size(); ++r)
        inputs_[r] = p[in[r]];
    slots_.resize(t.slotCount());
    double* s = slots_.data();
    const double* x = inputs_.data();
    const Tape::Term* terms = t.terms().data();
    const std::uint32_t result = t.resultSlot(); // read before the loop: one register less in it
    for (const Tape::Clause& c : t.clauses()) {
        const double v = detail::visitOp(c.op, [&](auto tag) -> double {
            constexpr Op op = decltype(tag)::value;
            if constexpr (op == Op::Constant) {
                return c.imm;
            } else if constexpr (op == Op::Var) {
                return x[c.a];
            } else if constexpr (op == Op::Flat) {
                double v = c.imm; // offset first, then the terms in order (QueryTape agrees)
                for (std::uint32_t i = c.a, e = c.a + c.b; i < e; ++i)
                    v += terms[i].coefficient * x[terms[i].row];
                return v;
            } else {
                return detail::apply<op>(s[c.sa], s[c.sb], c.b);
            }
        });
        s[c.out] = v; // after the operands are read: out may be the slot of a dead operand
    }
    return s[result];
}

} // namespace orienteer::kernel
