#include "drive_contact.hpp"

#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/prune.hpp"
#include "orienteer/kernel/set.hpp"

#include <algorithm>
#include <cmath>

namespace orienteer::mapmakers::detail {

using kernel::Op;

ContactAnalyser::ContactAnalyser(LocalTape& local, std::span<const Dof> dofs, double above,
                                 double below)
    : local_(local), above_(above), below_(below) {
    for (const Dof& d : dofs) {
        dims_.push_back(kernel::Dimension::named(d.fullName));
        halfWidth_.push_back(std::max({1e-7 * (d.hi - d.lo), 4 * above, 1e-12}));
    }
}

void ContactAnalyser::forward(std::span<const double> q) {
    const auto clauses = pruned_.clauses();
    const auto terms = pruned_.terms();
    const std::size_t n = dims_.size();
    value_.assign(clauses.size(), 0.0);
    gradient_.assign(clauses.size() * n, 0.0);
    smooth_.assign(clauses.size(), 1);
    for (std::size_t i = 0; i < clauses.size(); ++i) {
        const auto& c = clauses[i];
        double* g = &gradient_[i * n];
        double& v = value_[i];
        const bool unary = c.op >= Op::Neg && c.op <= Op::Pow;
        const bool binary = c.op >= Op::Add;
        const double a = unary || binary ? value_[c.a] : 0;
        const double b = binary ? value_[c.b] : 0;
        const double* ga = unary || binary ? &gradient_[c.a * n] : nullptr;
        const double* gb = binary ? &gradient_[c.b * n] : nullptr;
        if (unary) smooth_[i] = smooth_[c.a];
        if (binary) smooth_[i] = smooth_[c.a] && smooth_[c.b];
        // d(result) = da · ka + db · kb (the chain rule, clause by clause).
        double ka = 0, kb = 0;
        switch (c.op) {
        case Op::Constant:
            v = c.imm;
            break;
        case Op::Var:
            if (rowDof_[c.a] >= 0) {
                v = q[static_cast<std::size_t>(rowDof_[c.a])];
                g[rowDof_[c.a]] = 1;
            }
            break;
        case Op::Flat:
            v = c.imm;
            for (std::uint32_t k = c.a; k < c.a + c.b; ++k)
                if (const int d = rowDof_[terms[k].row]; d >= 0) {
                    v += terms[k].coefficient * q[static_cast<std::size_t>(d)];
                    g[d] += terms[k].coefficient;
                }
            break;
        case Op::Neg:
            v = -a, ka = -1;
            break;
        case Op::Abs:
            v = std::abs(a), ka = a < 0 ? -1 : 1;
            break;
        case Op::Sin:
            v = std::sin(a), ka = std::cos(a);
            break;
        case Op::Cos:
            v = std::cos(a), ka = -std::sin(a);
            break;
        case Op::Sqrt:
            v = std::sqrt(a), ka = v > 0 ? 0.5 / v : 0;
            break;
        case Op::Ssqrt:
            v = kernel::ssqrtValue(a), ka = v != 0 ? 0.5 / std::abs(v) : 0;
            break;
        case Op::Pow:
            v = kernel::powInt(a, c.b), ka = c.b * kernel::powInt(a, c.b - 1);
            break;
        case Op::Add:
            v = a + b, ka = 1, kb = 1;
            break;
        case Op::Sub:
            v = a - b, ka = 1, kb = -1;
            break;
        case Op::Mul:
            v = a * b, ka = b, kb = a;
            break;
        case Op::Div:
            v = a / b, ka = 1 / b, kb = -a / (b * b);
            break;
        case Op::Min:
            v = std::min(a, b), (a <= b ? ka : kb) = 1, smooth_[i] = 0;
            break;
        case Op::Max:
            v = std::max(a, b), (a >= b ? ka : kb) = 1, smooth_[i] = 0;
            break;
        }
        for (std::size_t k = 0; k < n && (ka != 0 || kb != 0); ++k)
            g[k] = (ka != 0 ? ka * ga[k] : 0) + (kb != 0 ? kb * gb[k] : 0);
    }
}

ActiveConstraint ContactAnalyser::term(std::uint32_t clause, double sign, double threshold) const {
    const std::size_t n = dims_.size();
    ActiveConstraint c;
    c.clause = clause;
    c.sign = sign;
    c.threshold = threshold;
    c.value = sign * value_[clause] - threshold;
    c.normal.resize(n);
    for (std::size_t k = 0; k < n; ++k)
        c.normal[k] = sign * gradient_[clause * n + k];
    return c;
}

namespace {
std::vector<Cone> conjunction(const std::vector<Cone>& x, const std::vector<Cone>& y,
                              std::size_t maxCones) {
    std::vector<Cone> out;
    for (const Cone& a : x)
        for (const Cone& b : y) {
            if (out.size() == maxCones) return out;
            Cone c = a;
            c.insert(c.end(), b.begin(), b.end());
            out.push_back(std::move(c));
        }
    return out;
}

std::vector<Cone> disjunction(std::vector<Cone> x, const std::vector<Cone>& y,
                              std::size_t maxCones) {
    for (const Cone& c : y) {
        if (x.size() == maxCones) break;
        x.push_back(c);
    }
    // One alternative without a constraint: nothing restricts the motion here.
    for (const Cone& c : x)
        if (c.empty()) return {Cone{}};
    return x;
}
} // namespace

std::vector<Cone> ContactAnalyser::formula(std::uint32_t clause, double sign, double threshold,
                                           std::size_t maxCones) {
    const auto clauses = pruned_.clauses();
    const auto& c = clauses[clause];
    auto constant = [&](std::uint32_t k, double& out) {
        if (clauses[k].op != Op::Constant) return false;
        out = clauses[k].imm;
        return true;
    };
    double k = 0;
    if (!smooth_[clause]) switch (c.op) {
        case Op::Neg:
            return formula(c.a, -sign, threshold, maxCones);
        case Op::Min:
        case Op::Max: {
            auto x = formula(c.a, sign, threshold, maxCones);
            auto y = formula(c.b, sign, threshold, maxCones);
            // sign > 0: min(a, b) ≥ θ is a conjunction, max a disjunction; sign < 0 swaps them.
            return (c.op == Op::Min) == (sign > 0) ? conjunction(x, y, maxCones)
                                                   : disjunction(std::move(x), y, maxCones);
        }
        case Op::Add:
            if (constant(c.b, k)) return formula(c.a, sign, threshold - sign * k, maxCones);
            if (constant(c.a, k)) return formula(c.b, sign, threshold - sign * k, maxCones);
            break;
        case Op::Sub:
            if (constant(c.b, k)) return formula(c.a, sign, threshold + sign * k, maxCones);
            if (constant(c.a, k)) return formula(c.b, -sign, threshold - sign * k, maxCones);
            break;
        case Op::Mul:
            if ((constant(c.b, k) || constant(c.a, k)) && k != 0)
                return formula(clauses[c.b].op == Op::Constant ? c.a : c.b, k > 0 ? sign : -sign,
                               threshold / std::abs(k), maxCones);
            break;
        case Op::Div:
            if (constant(c.b, k) && k != 0)
                return formula(c.a, k > 0 ? sign : -sign, threshold * std::abs(k), maxCones);
            break;
        default:
            break;
        }
    // A term (or an expression over min/max the rules above do not open: its subgradient).
    ActiveConstraint t = term(clause, sign, threshold);
    if (t.value > above_) return {Cone{}};
    if (t.value < -below_) return {};
    if (std::all_of(t.normal.begin(), t.normal.end(), [](double x) { return x == 0; }))
        return {Cone{}};
    return {Cone{std::move(t)}};
}

std::vector<Cone> ContactAnalyser::at(std::span<const double> q, std::size_t maxCones) {
    // The same q as the last call (a drive starting where the last ended): the same answer, and
    // pruned_ is still the tape it read (only a call that does not return early replaces it).
    if (lastValid_ && lastMax_ == maxCones &&
        std::equal(q.begin(), q.end(), lastQ_.begin(), lastQ_.end()))
        return lastCones_;
    lastValid_ = false;
    lastCones_ = analyse(q, maxCones);
    lastQ_.assign(q.begin(), q.end());
    lastMax_ = maxCones;
    lastValid_ = true;
    return lastCones_;
}

std::vector<Cone> ContactAnalyser::analyse(std::span<const double> q, std::size_t maxCones) {
    box_.resize(dims_.size());
    for (std::size_t k = 0; k < dims_.size(); ++k)
        box_[k] = kernel::Interval(q[k] - halfWidth_[k], q[k] + halfWidth_[k]);
    // Far from every contact the lattice cell round the box decides it (local_tape.hpp).
    if (local_.floor(box_) > above_) return {Cone{}};
    return over(q, box_, maxCones);
}

std::vector<Cone> ContactAnalyser::over(std::span<const double> q,
                                        const std::vector<kernel::Interval>& box,
                                        std::size_t maxCones) {
    lastValid_ = false; // pruned_ is replaced: at()'s kept answer no longer reads it
    auto [range, tape] = local_.prune(box);
    if (!range.isEmpty() && range.lo() > above_) return {Cone{}};
    pruned_ = std::move(tape);
    rowDof_.assign(pruned_.inputs().size(), -1);
    for (std::size_t r = 0; r < rowDof_.size(); ++r)
        for (std::size_t k = 0; k < dims_.size(); ++k)
            if (pruned_.inputs()[r] == dims_[k]) rowDof_[r] = static_cast<int>(k);
    forward(q);
    return formula(static_cast<std::uint32_t>(pruned_.clauses().size() - 1), 1, 0, maxCones);
}

namespace {
bool inside(const std::vector<kernel::Interval>& box, const std::vector<kernel::Interval>& outer) {
    for (std::size_t k = 0; k < box.size(); ++k)
        if (box[k].lo() < outer[k].lo() || box[k].hi() > outer[k].hi()) return false;
    return true;
}

/// The same term at the same q: the same value and gradient (from tapes pruned to different
/// boxes the term's clauses are the same, so the same to rounding).
bool sameTerm(const ActiveConstraint& t, const ActiveConstraint& c, double above) {
    if (t.sign != c.sign || !(std::abs(t.value - c.value) <= 1e-6 * above)) return false;
    double d2 = 0, n2 = 0;
    for (std::size_t k = 0; k < c.normal.size(); ++k)
        d2 += (t.normal[k] - c.normal[k]) * (t.normal[k] - c.normal[k]),
            n2 += c.normal[k] * c.normal[k];
    return d2 <= 1e-18 * n2;
}

kernel::Interval applyRange(const kernel::Tape::Clause& c, const kernel::Interval& a,
                            const kernel::Interval& b) {
    switch (c.op) {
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
        return pow(a, c.b);
    case Op::Add:
        return a + b;
    case Op::Sub:
        return a - b;
    case Op::Mul:
        return a * b;
    case Op::Div:
        return a / b;
    case Op::Min:
        return min(a, b);
    case Op::Max:
        return max(a, b);
    default: // leaves: read by the caller
        return kernel::Interval::entire();
    }
}
} // namespace

std::pair<kernel::Interval, kernel::Interval>
ContactAnalyser::rangesHolding(const std::vector<kernel::Interval>& box, std::uint32_t held,
                               double first, double second) {
    using kernel::Interval;
    const auto clauses = pruned_.clauses();
    const auto terms = pruned_.terms();
    // range_: with the held clause at `first`; second_: at `second`, for the clauses that read
    // it (held_ is read once, so those are its chain up to the root), else unused.
    range_.resize(clauses.size());
    second_.resize(clauses.size());
    reads_.assign(clauses.size(), 0);
    for (std::size_t i = 0; i < clauses.size(); ++i) {
        const auto& c = clauses[i];
        if (i == held) {
            range_[i] = Interval(first, first);
            second_[i] = Interval(second, second);
            reads_[i] = 1;
            continue;
        }
        switch (c.op) {
        case Op::Constant:
            range_[i] = Interval(c.imm, c.imm);
            continue;
        case Op::Var: // an input that is no DOF reads 0, as in forward()
            range_[i] =
                rowDof_[c.a] >= 0 ? box[static_cast<std::size_t>(rowDof_[c.a])] : Interval();
            continue;
        case Op::Flat: {
            Interval r(c.imm, c.imm);
            for (std::uint32_t k = c.a; k < c.a + c.b; ++k)
                if (const int d = rowDof_[terms[k].row]; d >= 0)
                    r = r + Interval(terms[k].coefficient, terms[k].coefficient) *
                                box[static_cast<std::size_t>(d)];
            range_[i] = r;
            continue;
        }
        default:
            break;
        }
        const bool binary = c.op >= Op::Add;
        const Interval& a = range_[c.a];
        const Interval& b = binary ? range_[c.b] : a;
        range_[i] = applyRange(c, a, b);
        const bool readsA = reads_[c.a], readsB = binary && reads_[c.b];
        if (readsA || readsB) {
            reads_[i] = 1;
            second_[i] = applyRange(c, readsA ? second_[c.a] : a, readsB ? second_[c.b] : b);
        }
    }
    const std::size_t root = clauses.size() - 1;
    return {range_[root], reads_[root] ? second_[root] : range_[root]};
}

bool ContactAnalyser::prepareAlone(const std::vector<kernel::Interval>& box,
                                   std::span<const double> q, const ActiveConstraint& c,
                                   double clearance) {
    clearance_ = std::max(clearance, above_);
    // A box inside the last one prepared, from the same q: its tape holds there (exact pruning),
    // and analysed at the same q it gives the same term.
    if (held_ && heldQ_.size() == q.size() && std::equal(q.begin(), q.end(), heldQ_.begin()) &&
        inside(box, heldBox_) && sameTerm(*held_, c, above_))
        return true;
    held_.reset();
    const std::vector<Cone> cones = over(q, box, 2);
    if (cones.size() != 1 || cones[0].size() != 1) return false;
    const ActiveConstraint& t = cones[0][0];
    // The same term as at() found in its small box.
    if (!sameTerm(t, c, above_)) return false;
    // Held at one value the term must be read once only (a DAG may share a clause), by the
    // monotone chain the formula descended through (neg, min/max, a constant added or scaled).
    int uses = 0;
    for (const auto& k : pruned_.clauses()) {
        if (k.op >= Op::Neg && k.op <= Op::Pow) uses += k.a == t.clause;
        if (k.op >= Op::Add) uses += (k.a == t.clause) + (k.b == t.clause);
    }
    if (uses > 1) return false;
    held_ = t;
    heldBox_ = box;
    heldQ_.assign(q.begin(), q.end());
    return true;
}

bool ContactAnalyser::alone(const std::vector<kernel::Interval>& box) {
    if (!held_ || !inside(box, heldBox_)) return false;
    // Far past any value of the potential in scene units (terms are distances), yet finite, so
    // that no interval operation above it meets ∞ − ∞.
    constexpr double kFar = 1e9;
    const ActiveConstraint& t = *held_;
    const auto [others, alternatives] =
        rangesHolding(box, t.clause, t.sign * (t.threshold + kFar), t.sign * (t.threshold - kFar));
    return !others.isEmpty() && others.lo() > clearance_ && !alternatives.isEmpty() &&
           alternatives.hi() < -above_;
}

void ContactAnalyser::refresh(std::span<const double> q, Cone& cone) {
    forward(q);
    for (ActiveConstraint& c : cone)
        c = term(c.clause, c.sign, c.threshold);
}

} // namespace orienteer::mapmakers::detail
