#include "orienteer/kernel/prune.hpp"

#include "orienteer/kernel/eval_interval.hpp"

#include "interval_clause.hpp"
#include "tape_builder.hpp"

#include <stdexcept>
#include <vector>

namespace orienteer::kernel {

namespace {
// What pruning does with a clause (libfive's KEEP_A / KEEP_B, and §3.2.10's constants).
// ConstBand: PruneMode::Band's fold to the constant fold_[k], beyond ±τ.
enum Choice : std::uint8_t { Keep, KeepA, KeepB, ConstSolid, ConstAir, ConstBand };

bool solid(const Interval& i) {
    return !i.isEmpty() && i.hi() < 0;
}
bool air(const Interval& i) {
    return !i.isEmpty() && i.lo() > 0;
}
} // namespace

std::pair<Interval, Tape> IntervalEvaluator::evalAndPrune(const Tape& t, const Box& b,
                                                          PruneMode mode, double tolerance) {
    const bool band = mode == PruneMode::Band;
    if (band && !(tolerance >= 0.0))
        throw std::invalid_argument("PruneMode::Band: the tolerance must be >= 0");
    std::span<const Dimension> in = t.inputs();
    inputs_.resize(in.size());
    for (std::size_t r = 0; r < in.size(); ++r)
        inputs_[r] = b[in[r]];
    slots_.resize(t.slotCount());
    std::span<const Tape::Clause> clauses = t.clauses();
    const std::size_t n = clauses.size();
    choice_.assign(n, Keep);
    Interval* s = slots_.data();
    const Tape::Term* terms = t.terms().data();
    const bool membership = mode == PruneMode::Membership;
    if (band) fold_.resize(n);
    bool changed = false;

    // Forward: ranges and choices. In Membership mode a sign-only clause's slot holds the range
    // of its replacement, so the choices above it are consistent with the replaced values.
    for (std::size_t k = 0; k < n; ++k) {
        const Tape::Clause& c = clauses[k];
        std::uint8_t ch = Keep;
        // Only the sign-aware modes ask (Exact never reads the flags).
        const bool sign = (membership || band) && t.signOnly(k);
        Interval v = detail::visitOp(c.op, [&](auto tag) -> Interval {
            constexpr Op op = decltype(tag)::value;
            if constexpr (op == Op::Min || op == Op::Max) {
                constexpr bool isMin = op == Op::Min;
                const Interval &x = s[c.sa], &y = s[c.sb];
                if (!x.isEmpty() && !y.isEmpty()) {
                    if (membership && sign) {
                        // §3.2.10: anything ∩ SOLID and anything ∪ AIR is itself.
                        if (isMin ? air(x) : solid(x))
                            ch = KeepB;
                        else if (isMin ? air(y) : solid(y))
                            ch = KeepA;
                    } else if (band && sign) {
                        // prune.hpp's Band: min(a,b) with a > τ is b wherever b ≤ τ, and both
                        // are > τ elsewhere (max with a < −τ mirrors it). When both operands
                        // are beyond, the clause folds below, to the bound of its own range.
                        const bool xOut = isMin ? x.lo() > tolerance : x.hi() < -tolerance;
                        const bool yOut = isMin ? y.lo() > tolerance : y.hi() < -tolerance;
                        if (xOut != yOut) ch = xOut ? KeepB : KeepA;
                    }
                    if (ch == Keep) {
                        // libfive KEEP_A / KEEP_B: one operand wins everywhere in the box.
                        if (isMin ? x.hi() <= y.lo() : x.lo() >= y.hi())
                            ch = KeepA;
                        else if (isMin ? y.hi() <= x.lo() : y.lo() >= x.hi())
                            ch = KeepB;
                    }
                }
                return ch == KeepA ? x : ch == KeepB ? y : detail::binary<op>(x, y);
            } else {
                return detail::clauseRange<op>(c, terms, inputs_.data(), s);
            }
        });
        if (membership && sign && c.op != Op::Constant) {
            if (solid(v)) {
                ch = ConstSolid;
                v = Interval(-1.0);
            } else if (air(v)) {
                ch = ConstAir;
                v = Interval(1.0);
            }
        }
        if (band && sign && c.op != Op::Constant && !v.isEmpty()) {
            // Wholly beyond the band: the bound itself is a constant of the same class.
            if (v.lo() > tolerance) {
                ch = ConstBand;
                fold_[k] = v.lo();
                v = Interval(fold_[k]);
            } else if (v.hi() < -tolerance) {
                ch = ConstBand;
                fold_[k] = v.hi();
                v = Interval(fold_[k]);
            }
        }
        choice_[k] = ch;
        changed |= ch != Keep;
        s[c.out] = v;
    }
    Interval result = s[t.resultSlot()];
    if (!changed) return {result, t};

    // Backward: liveness from the root through the chosen operands.
    std::vector<std::uint8_t> live(n, 0);
    live[n - 1] = 1;
    std::size_t liveCount = 0;
    for (std::size_t k = n; k-- > 0;) {
        if (!live[k]) continue;
        ++liveCount;
        const Tape::Clause& c = clauses[k];
        switch (choice_[k]) {
        case KeepA:
            live[c.a] = 1;
            break;
        case KeepB:
            live[c.b] = 1;
            break;
        case ConstSolid:
        case ConstAir:
        case ConstBand:
            break;
        default:
            if (detail::arity(c.op) >= 1) live[c.a] = 1;
            if (detail::arity(c.op) >= 2) live[c.b] = 1;
        }
    }

    // Rebuild the live clauses, aliasing chosen operands and folding constant operands.
    TapeBuilder builder;
    builder.clauses.reserve(liveCount + 1); // at most one clause a live one, and the root's copy
    std::vector<std::uint32_t> map(n, detail::kNone);
    const std::span<const Dimension> inputs = t.inputs();
    for (std::size_t k = 0; k < n; ++k) {
        if (!live[k]) continue;
        const Tape::Clause& c = clauses[k];
        switch (choice_[k]) {
        case KeepA:
            map[k] = map[c.a];
            continue;
        case KeepB:
            map[k] = map[c.b];
            continue;
        case ConstSolid:
            map[k] = builder.constant(-1.0);
            continue;
        case ConstAir:
            map[k] = builder.constant(1.0);
            continue;
        case ConstBand:
            map[k] = builder.constant(fold_[k]);
            continue;
        default:
            break;
        }
        Tape::Clause nc{};
        nc.op = c.op;
        nc.imm = c.imm;
        switch (c.op) {
        case Op::Constant:
            map[k] = builder.constant(c.imm);
            continue;
        case Op::Var:
            nc.a = builder.rowFromOld(c.a, inputs);
            break;
        case Op::Flat:
            nc.a = static_cast<std::uint32_t>(builder.terms.size());
            nc.b = c.b;
            for (std::uint32_t i = c.a; i < c.a + c.b; ++i)
                builder.terms.push_back(
                    {builder.rowFromOld(terms[i].row, inputs), terms[i].coefficient});
            break;
        default: {
            nc.a = map[c.a];
            int ar = detail::arity(c.op);
            nc.b = ar == 2 ? map[c.b] : c.b;
            if ((c.op == Op::Min || c.op == Op::Max) && nc.a == nc.b) {
                map[k] = nc.a;
                continue;
            }
            if (builder.isConst(nc.a) && (ar == 1 || builder.isConst(nc.b))) {
                double bv = ar == 2 ? builder.clauses[nc.b].imm : 0.0;
                map[k] = builder.constant(
                    detail::applyRuntime(c.op, builder.clauses[nc.a].imm, bv, ar == 1 ? c.b : 0u));
                continue;
            }
        }
        }
        map[k] = builder.push(nc);
    }
    std::uint32_t root = map[n - 1];
    if (root != builder.clauses.size() - 1) {
        Tape::Clause c = builder.clauses[root];
        builder.push(c);
    }
    return {result, builder.finish()};
}

Tape prune(const Tape& t, const Box& b, PruneMode mode, double tolerance) {
    IntervalEvaluator e;
    return e.evalAndPrune(t, b, mode, tolerance).second;
}

} // namespace orienteer::kernel
