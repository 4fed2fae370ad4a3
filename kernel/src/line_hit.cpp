#include "orienteer/kernel/line_hit.hpp"

#include "first_hit_rules.hpp"
#include "ops.hpp"
#include "rounding.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace orienteer::kernel {
using detail::kFirstHitConfirmWindow;
using detail::kFirstHitPruneAbove;

void LineTracer::prepare(const Tape& tape, std::span<const double> origin,
                         std::span<const double> direction, double offset) {
    const std::size_t rows = tape.inputs().size();
    if (origin.size() != rows || direction.size() != rows)
        throw std::invalid_argument("LineTracer: origin and direction need one value per tape "
                                    "input (" +
                                    std::to_string(rows) + ")");
    for (std::size_t r = 0; r < rows; ++r)
        if (!std::isfinite(origin[r]) || !std::isfinite(direction[r]))
            throw std::invalid_argument("LineTracer: non-finite coordinate in dimension '" +
                                        tape.inputs()[r].name() + "'");
    inputs_.assign(tape.inputs().begin(), tape.inputs().end());
    offset_ = offset;
    origin_.assign(origin.begin(), origin.end());
    direction_.assign(direction.begin(), direction.end());
    const auto clauses = tape.clauses();
    const auto terms = tape.terms();
    if (code_.empty()) code_.resize(1);
    std::vector<Step>& code = code_[0];
    code.assign(clauses.size(), Step{});
    for (std::size_t i = 0; i < clauses.size(); ++i) {
        const Tape::Clause& c = clauses[i];
        Step& st = code[i];
        st.op = c.op;
        if (c.op == Op::Constant) {
            st.A = c.imm;
        } else if (c.op == Op::Var) {
            st.A = origin_[c.a];
            st.B = direction_[c.a];
        } else if (c.op == Op::Flat) {
            // Offset first, then the terms in order, as the point evaluator sums a Flat clause.
            double a = c.imm, b = 0;
            for (std::uint32_t j = c.a; j < c.a + c.b; ++j) {
                a += terms[j].coefficient * origin_[terms[j].row];
                b += terms[j].coefficient * direction_[terms[j].row];
            }
            st.A = a;
            st.B = b;
        } else {
            st.a = c.a; // tape operands are clause indices: positions here
            st.b = c.b;
            fold(code, st);
        }
    }
    // Drop what folding left unread (with ranges that decide no min/max).
    ranges_.assign(code.size(), Interval::entire());
    std::vector<Step> live;
    pruneInto(code, live);
    code.swap(live);
}

// Along the line many clauses are constants (those of DOFs the line does not move: a fixed
// rotation's sines and cosines) or affine in u (sums and scalings of leaves). Each becomes one
// leaf, its value computed in double as Set's factories fold constants (set.cpp); an affine sum
// is then one term, so interval arithmetic does not widen it by the dependence of its parts on u
// (a term the line slides along stays a constant however it is built).
void LineTracer::fold(const std::vector<Step>& code, Step& st) {
    const bool unary = detail::isUnary(st.op);
    const Step& x = code[st.a];
    const Step& y = unary ? x : code[st.b];
    if (!detail::isLeaf(x.op) || !detail::isLeaf(y.op)) return;
    const bool constant = x.B == 0 && y.B == 0;
    double A = 0, B = 0;
    if (constant) {
        A = detail::applyRuntime(st.op, x.A, y.A, unary ? st.b : 0);
    } else if (st.op == Op::Neg) {
        A = -x.A, B = -x.B;
    } else if (st.op == Op::Add) {
        A = x.A + y.A, B = x.B + y.B;
    } else if (st.op == Op::Sub) {
        A = x.A - y.A, B = x.B - y.B;
    } else if (st.op == Op::Mul && (x.B == 0 || y.B == 0)) {
        const Step& k = x.B == 0 ? x : y;
        const Step& line = x.B == 0 ? y : x;
        A = k.A * line.A, B = k.A * line.B;
    } else if (st.op == Op::Div && y.B == 0) {
        A = x.A / y.A, B = x.B / y.A;
    } else {
        return;
    }
    if (!std::isfinite(A) || !std::isfinite(B)) return; // left to interval arithmetic
    st = Step{Op::Flat, 0, 0, A, B};
}

Interval LineTracer::rangeOf(const std::vector<Step>& code, double u0, double u1) {
    ranges_.resize(code.size());
    Interval* r = ranges_.data();
    for (std::size_t j = 0; j < code.size(); ++j) {
        const Step& st = code[j];
        r[j] = detail::visitOp(st.op, [&](auto tag) -> Interval {
            constexpr Op op = decltype(tag)::value;
            if constexpr (detail::isLeaf(op)) {
                // A + B·[u0, u1], rounded outward as a one-term Flat clause (interval_clause.hpp).
                if (st.B == 0) return Interval(st.A);
                const double pl = st.B >= 0 ? st.B * u0 : st.B * u1;
                const double ph = st.B >= 0 ? st.B * u1 : st.B * u0;
                return Interval(detail::roundDown(st.A + detail::roundDown(pl)),
                                detail::roundUp(st.A + detail::roundUp(ph)));
            } else if constexpr (detail::isUnary(op)) {
                return detail::apply<op>(r[st.a], r[st.a], st.b);
            } else {
                return detail::apply<op>(r[st.a], r[st.b], 0);
            }
        });
    }
    const Interval v = r[code.size() - 1];
    return offset_ == 0 ? v : v + Interval(offset_);
}

double LineTracer::valueOf(const std::vector<Step>& code, double u) {
    values_.resize(code.size());
    double* s = values_.data();
    for (std::size_t j = 0; j < code.size(); ++j) {
        const Step& st = code[j];
        s[j] = detail::visitOp(st.op, [&](auto tag) -> double {
            constexpr Op op = decltype(tag)::value;
            if constexpr (detail::isLeaf(op))
                return st.B == 0 ? st.A : st.A + st.B * u;
            else if constexpr (detail::isUnary(op))
                return detail::apply<op>(s[st.a], s[st.a], st.b);
            else
                return detail::apply<op>(s[st.a], s[st.b], 0);
        });
    }
    const double v = s[code.size() - 1];
    return offset_ == 0 ? v : v + offset_;
}

// PruneMode::Exact's rule (prune.cpp, libfive's KEEP_A / KEEP_B): a min (max) one operand of which
// is below (above) the other over the whole piece is that operand; what no kept step reads is
// dropped. The root is the last step of both codes.
void LineTracer::pruneInto(const std::vector<Step>& code, std::vector<Step>& out) {
    enum : std::uint8_t { Unused, Keep, KeepA, KeepB };
    const std::size_t n = code.size();
    needed_.assign(n, Unused);
    needed_[n - 1] = Keep;
    for (std::size_t j = n; j-- > 0;) {
        if (needed_[j] == Unused) continue;
        const Step& st = code[j];
        if (detail::isLeaf(st.op)) continue;
        if (st.op == Op::Min || st.op == Op::Max) {
            const Interval &x = ranges_[st.a], &y = ranges_[st.b];
            const bool isMin = st.op == Op::Min;
            if (!x.isEmpty() && !y.isEmpty()) {
                if (isMin ? x.hi() <= y.lo() : x.lo() >= y.hi()) {
                    needed_[j] = KeepA;
                    needed_[st.a] = std::max<std::uint8_t>(needed_[st.a], Keep);
                    continue;
                }
                if (isMin ? y.hi() <= x.lo() : y.lo() >= x.hi()) {
                    needed_[j] = KeepB;
                    needed_[st.b] = std::max<std::uint8_t>(needed_[st.b], Keep);
                    continue;
                }
            }
        }
        if (needed_[st.a] == Unused) needed_[st.a] = Keep;
        if (!detail::isUnary(st.op) && needed_[st.b] == Unused) needed_[st.b] = Keep;
    }
    position_.resize(n);
    out.clear();
    for (std::size_t j = 0; j < n; ++j) {
        const Step& st = code[j];
        switch (needed_[j]) {
        case Unused:
            break;
        case KeepA:
            position_[j] = position_[st.a];
            break;
        case KeepB:
            position_[j] = position_[st.b];
            break;
        default: {
            Step copy = st;
            if (!detail::isLeaf(st.op)) {
                copy.a = position_[st.a];
                if (!detail::isUnary(st.op)) copy.b = position_[st.b];
            }
            position_[j] = static_cast<std::uint32_t>(out.size());
            out.push_back(copy);
        }
        }
    }
}

Interval LineTracer::range(double u0, double u1) {
    return rangeOf(code_[0], u0, u1);
}

double LineTracer::value(double u) {
    return valueOf(code_[0], u);
}

FirstHit LineTracer::hitAt(const std::vector<Step>& code, double tLower, double t) {
    FirstHit hit;
    hit.tLower = tLower;
    hit.t = t;
    for (std::size_t r = 0; r < inputs_.size(); ++r)
        hit.point.set(inputs_[r], origin_[r] + t * direction_[r]);
    const double v = valueOf(code, t);
    hit.confirmed = v <= surface_;
    hit.membership = (v < 0 && std::abs(v) > surface_) ? Membership::Solid : Membership::Surface;
    return hit;
}

// first_hit.cpp's HitSearch::divide, over u-intervals: AIR is done, all SOLID/SURFACE is the
// hit, undecided is halved, earlier half first, down to the tolerance; a leaf whose range
// reaches the surface while none of its three samples does is a candidate, and the search goes
// on for a confirmed hit within the window past it. code_[depth] is valid over [t0, t1].
bool LineTracer::descend(std::size_t depth, double t0, double t1) {
    if (candidate_ && t0 > *candidate_ + kFirstHitConfirmWindow * tolerance_) return true;
    const std::vector<Step>& code = code_[depth];
    const Interval r = rangeOf(code, t0, t1);
    if (r.lo() > surface_) return false;
    if (r.hi() <= surface_) {
        hit_ = hitAt(code, candidate_.value_or(t0), t0);
        return true;
    }
    if (t1 - t0 <= tolerance_) {
        for (double t : {t0, 0.5 * (t0 + t1), t1})
            if (valueOf(code, t) <= surface_) {
                hit_ = hitAt(code, candidate_.value_or(t0), t);
                return true;
            }
        if (!candidate_) candidate_ = t0;
        return false;
    }
    std::size_t child = depth;
    if (code.size() > kFirstHitPruneAbove && depth + 1 < code_.size()) {
        pruneInto(code, code_[depth + 1]); // from this piece's ranges, before the halves' own
        child = depth + 1;
    }
    const double mid = 0.5 * (t0 + t1);
    return descend(child, t0, mid) || descend(child, mid, t1);
}

void LineTracer::begin(const FirstHitOptions& options) {
    detail::checkFirstHitOptions(options);
    surface_ = options.surfaceTolerance;
    tolerance_ = options.tolerance;
    // One code per halving down to the tolerance (sized before descending: descend() holds
    // references into it; a double's least positive value is 2^-1074).
    const double halvings = tolerance_ >= 1 ? 0.0 : std::ceil(std::log2(1.0 / tolerance_));
    const std::size_t depth = static_cast<std::size_t>(std::min(halvings, 1100.0)) + 3;
    if (code_.size() < depth) code_.resize(depth);
    candidate_.reset();
    hit_.reset();
}

std::optional<FirstHit> LineTracer::firstHit(const Tape& tape, std::span<const double> origin,
                                             std::span<const double> direction,
                                             const FirstHitOptions& options, double offset) {
    detail::checkFirstHitOptions(options);
    prepare(tape, origin, direction, offset);
    begin(options);
    descend(0, 0.0, 1.0);
    if (hit_) return hit_;
    if (candidate_) return hitAt(code_[0], *candidate_, *candidate_);
    return std::nullopt;
}

std::optional<FirstHit> LineTracer::firstHit(std::span<const LinePiece> pieces,
                                             const FirstHitOptions& options, double offset) {
    begin(options);
    // The whole search's nodes are dyadic: a piece is one of them, its ends exact. A node over
    // a piece and a clear part would be split by that search down to the piece (its range over
    // the clear part is above the surface; over the whole it neither clears nor fills it), and
    // the code of a node is its tape pruned to it, values unchanged: so the pieces, searched in
    // order from the piece's own tape, are that search's subtrees where it looks.
    std::size_t candidatePiece = 0;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const LinePiece& p = pieces[i];
        const double width = std::ldexp(1.0, -static_cast<int>(p.depth));
        const double t0 = static_cast<double>(p.index) * width;
        const double t1 = static_cast<double>(p.index + 1) * width;
        if (candidate_ && t0 > *candidate_ + kFirstHitConfirmWindow * tolerance_) break;
        prepare(p.tape, p.origin, p.direction, offset);
        const bool had = candidate_.has_value();
        const bool done = descend(0, t0, t1);
        if (!had && candidate_) candidatePiece = i;
        if (done) break;
    }
    if (hit_) return hit_;
    if (candidate_) {
        const LinePiece& p = pieces[candidatePiece];
        prepare(p.tape, p.origin, p.direction, offset);
        return hitAt(code_[0], *candidate_, *candidate_);
    }
    return std::nullopt;
}

} // namespace orienteer::kernel
