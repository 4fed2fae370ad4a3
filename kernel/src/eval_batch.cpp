#include "orienteer/kernel/eval_batch.hpp"

#include "ops.hpp"

#include <algorithm>

namespace orienteer::kernel {

namespace {
constexpr std::size_t B = BatchEvaluator::kBlock;

template <class F> inline void map1(double* __restrict o, const double* __restrict x, F f) {
    for (std::size_t i = 0; i < B; ++i)
        o[i] = f(x[i]);
}
template <class F>
inline void map2(double* __restrict o, const double* __restrict x, const double* __restrict y,
                 F f) {
    for (std::size_t i = 0; i < B; ++i)
        o[i] = f(x[i], y[i]);
}
} // namespace

void BatchEvaluator::eval(const Tape& t, std::span<const double* const> coords, std::size_t n,
                          double* out) {
    std::span<const Dimension> in = t.inputs();
    inputs_.resize(in.size() * B);
    slots_.resize(t.slotCount() * B);
    double* s = slots_.data();
    const double* inputs = inputs_.data();
    const Tape::Term* terms = t.terms().data();
    for (std::size_t base = 0; base < n; base += B) {
        std::size_t m = std::min(B, n - base);
        for (std::size_t r = 0; r < in.size(); ++r) {
            double* dst = inputs_.data() + r * B;
            std::uint32_t d = in[r].index();
            const double* src = d < coords.size() ? coords[d] : nullptr;
            if (src) std::copy(src + base, src + base + m, dst);
            std::fill(dst + (src ? m : 0), dst + B, 0.0);
        }
        for (const Tape::Clause& c : t.clauses()) {
            double* __restrict o = s + std::size_t(c.out) * B;
            const double* x = s + std::size_t(c.sa) * B;
            const double* y = s + std::size_t(c.sb) * B;
            // The opcode is dispatched once per clause; the loops over the block are per opcode.
            detail::visitOp(c.op, [&](auto tag) {
                constexpr Op op = decltype(tag)::value;
                if constexpr (op == Op::Constant) {
                    std::fill(o, o + B, c.imm);
                } else if constexpr (op == Op::Var) {
                    std::copy(inputs + c.a * B, inputs + (c.a + 1) * B, o);
                } else if constexpr (op == Op::Flat) {
                    std::fill(o, o + B, c.imm);
                    for (std::uint32_t k = c.a, e = c.a + c.b; k < e; ++k) {
                        const double* __restrict xi = inputs + terms[k].row * B;
                        const double w = terms[k].coefficient;
                        for (std::size_t i = 0; i < B; ++i)
                            o[i] += w * xi[i];
                    }
                } else if constexpr (detail::isUnary(op)) {
                    const unsigned e = c.b;
                    map1(o, x, [e](double a) { return detail::unary<op>(a, e); });
                } else {
                    map2(o, x, y, [](double a, double b) { return detail::binary<op>(a, b); });
                }
            });
        }
        const double* result = s + std::size_t(t.resultSlot()) * B;
        std::copy(result, result + m, out + base);
    }
}

std::vector<double> BatchEvaluator::eval(const Tape& t, std::span<const Point> points) {
    std::span<const Dimension> in = t.inputs();
    std::uint32_t maxIndex = 0;
    for (Dimension d : in)
        maxIndex = std::max(maxIndex, d.index() + 1);
    std::vector<std::vector<double>> columns(in.size(), std::vector<double>(points.size()));
    std::vector<const double*> coords(maxIndex, nullptr);
    for (std::size_t r = 0; r < in.size(); ++r) {
        for (std::size_t i = 0; i < points.size(); ++i)
            columns[r][i] = points[i][in[r]];
        coords[in[r].index()] = columns[r].data();
    }
    std::vector<double> out(points.size());
    eval(t, coords, points.size(), out.data());
    return out;
}

} // namespace orienteer::kernel
