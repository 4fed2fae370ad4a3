#include "orienteer/kernel/tape.hpp"

#include "dag.hpp"
#include "rounding.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace orienteer::kernel {

struct Tape::Data {
    std::vector<Clause> clauses;
    std::vector<Term> terms;
    std::vector<Dimension> inputs;
    std::vector<std::uint8_t> signOnly;
    std::uint32_t slotCount = 0;
};

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

int arity(Op op) {
    return detail::isLeaf(op) ? 0 : detail::isUnary(op) ? 1 : 2;
}

bool signTransparent(Op op) {
    return op == Op::Min || op == Op::Max || op == Op::Neg || op == Op::Abs;
}

double applyPoint(Op op, double a, double b, unsigned exponent) {
    switch (op) {
    case Op::Neg:
        return -a;
    case Op::Abs:
        return std::abs(a);
    case Op::Sin:
        return std::sin(a);
    case Op::Cos:
        return std::cos(a);
    case Op::Sqrt:
        return std::sqrt(a);
    case Op::Ssqrt:
        return detail::ssqrtValue(a);
    case Op::Pow:
        return detail::powInt(a, exponent);
    case Op::Add:
        return a + b;
    case Op::Sub:
        return a - b;
    case Op::Mul:
        return a * b;
    case Op::Div:
        return a / b;
    case Op::Min:
        return std::min(a, b);
    case Op::Max:
        return std::max(a, b);
    default:
        return 0;
    }
}

Interval applyInterval(Op op, const Interval& a, const Interval& b, unsigned exponent) {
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
        return min(a, b);
    case Op::Max:
        return max(a, b);
    default:
        return Interval(0.0);
    }
}

} // namespace

// Assembles clauses (operands by clause index), then allocates scratch slots and sign flags.
struct TapeBuilder {
    std::vector<Tape::Clause> clauses;
    std::vector<Tape::Term> terms;
    std::vector<Dimension> inputs;
    std::unordered_map<std::uint32_t, std::uint32_t> rowOf;         // dimension index → row
    std::vector<std::pair<std::uint64_t, std::uint32_t>> constants; // value bits → clause
    std::vector<std::uint32_t> rowFrom; // pruning: old tape's row → row here (kNone: not yet)

    std::uint32_t row(Dimension d) {
        auto [it, inserted] = rowOf.emplace(d.index(), static_cast<std::uint32_t>(inputs.size()));
        if (inserted) inputs.push_back(d);
        return it->second;
    }
    std::uint32_t push(const Tape::Clause& c) {
        clauses.push_back(c);
        return static_cast<std::uint32_t>(clauses.size() - 1);
    }
    std::uint32_t constant(double v) {
        // Tapes hold few distinct constants: a linear search beats hashing here.
        const auto bits = std::bit_cast<std::uint64_t>(v);
        for (const auto& [b, k] : constants)
            if (b == bits) return k;
        Tape::Clause c{};
        c.op = Op::Constant;
        c.imm = v;
        std::uint32_t k = push(c);
        constants.emplace_back(bits, k);
        return k;
    }
    std::uint32_t rowFromOld(std::uint32_t oldRow, std::span<const Dimension> oldInputs) {
        if (rowFrom.empty()) rowFrom.assign(oldInputs.size(), kNone);
        if (rowFrom[oldRow] == kNone) {
            rowFrom[oldRow] = static_cast<std::uint32_t>(inputs.size());
            inputs.push_back(oldInputs[oldRow]);
        }
        return rowFrom[oldRow];
    }
    bool isConst(std::uint32_t k) const { return clauses[k].op == Op::Constant; }

    // Drops clauses the root (last clause) does not reach and renumbers operands.
    void compact() {
        const std::size_t n = clauses.size();
        std::vector<std::uint8_t> live(n, 0);
        live[n - 1] = 1;
        for (std::size_t k = n; k-- > 0;) {
            if (!live[k]) continue;
            int ar = arity(clauses[k].op);
            if (ar >= 1) live[clauses[k].a] = 1;
            if (ar >= 2) live[clauses[k].b] = 1;
        }
        if (std::find(live.begin(), live.end(), 0) == live.end()) return;
        std::vector<std::uint32_t> map(n, kNone);
        std::vector<Tape::Clause> kept;
        for (std::size_t k = 0; k < n; ++k) {
            if (!live[k]) continue;
            Tape::Clause c = clauses[k];
            int ar = arity(c.op);
            if (ar >= 1) c.a = map[c.a];
            if (ar >= 2) c.b = map[c.b];
            map[k] = static_cast<std::uint32_t>(kept.size());
            kept.push_back(c);
        }
        clauses = std::move(kept);
    }

    Tape finish() {
        auto data = std::make_shared<Tape::Data>();
        if (clauses.empty()) constant(0.0);
        compact();
        const std::size_t n = clauses.size();
        // Last use of each clause; the root (last clause) lives to the end.
        std::vector<std::uint32_t> lastUse(n, 0);
        for (std::uint32_t k = 0; k < n; ++k) {
            int ar = arity(clauses[k].op);
            if (ar >= 1) lastUse[clauses[k].a] = k;
            if (ar >= 2) lastUse[clauses[k].b] = k;
        }
        lastUse[n - 1] = kNone;
        std::vector<std::uint32_t> slotOf(n), freeSlots;
        std::uint32_t slotCount = 0;
        for (std::uint32_t k = 0; k < n; ++k) {
            Tape::Clause& c = clauses[k];
            int ar = arity(c.op);
            if (ar >= 1) c.sa = slotOf[c.a];
            if (ar >= 2) c.sb = slotOf[c.b];
            // Allocate before freeing the operands, so out never aliases sa / sb.
            if (!freeSlots.empty()) {
                slotOf[k] = freeSlots.back();
                freeSlots.pop_back();
            } else {
                slotOf[k] = slotCount++;
            }
            c.out = slotOf[k];
            if (ar >= 1 && lastUse[c.a] == k) freeSlots.push_back(slotOf[c.a]);
            if (ar >= 2 && lastUse[c.b] == k && c.b != c.a) freeSlots.push_back(slotOf[c.b]);
        }
        // Sign-only flags: the root, and clauses used only by sign-only min/max/neg/abs.
        std::vector<std::uint8_t> sign(n, 1);
        for (std::size_t k = n; k-- > 0;) {
            const Tape::Clause& c = clauses[k];
            bool passes = sign[k] && signTransparent(c.op);
            int ar = arity(c.op);
            if (ar >= 1 && !passes) sign[c.a] = 0;
            if (ar >= 2 && !passes) sign[c.b] = 0;
        }
        data->clauses = std::move(clauses);
        data->terms = std::move(terms);
        data->inputs = std::move(inputs);
        data->signOnly = std::move(sign);
        data->slotCount = slotCount;
        return Tape(std::shared_ptr<const Tape::Data>(std::move(data)));
    }
};

Tape::Tape() {
    static const Tape zero = TapeBuilder{}.finish(); // shared: default tapes cost nothing
    data_ = zero.data_;
}

Tape Tape::compile(const Set& s) {
    TapeBuilder builder;
    std::vector<const Node*> order = detail::topologicalOrder(s.node().get());
    std::unordered_map<const Node*, std::uint32_t> index;
    index.reserve(order.size());
    for (const Node* n : order) {
        Clause c{};
        c.op = n->op();
        switch (n->op()) {
        case Op::Constant:
            index[n] = builder.constant(n->value());
            continue;
        case Op::Var:
            c.a = builder.row(n->var());
            break;
        case Op::Flat:
            c.a = static_cast<std::uint32_t>(builder.terms.size());
            c.b = static_cast<std::uint32_t>(n->terms().size());
            c.imm = n->value();
            for (const FlatTerm& t : n->terms())
                builder.terms.push_back({builder.row(t.dim), t.coefficient});
            break;
        default:
            c.a = index.at(n->a().get());
            if (n->op() == Op::Pow)
                c.b = n->exponent();
            else if (detail::isBinary(n->op()))
                c.b = index.at(n->b().get());
        }
        index[n] = builder.push(c);
    }
    // The root must be the last clause (a constant root may have been deduplicated earlier).
    std::uint32_t root = index.at(order.back());
    if (root != builder.clauses.size() - 1) {
        Clause c = builder.clauses[root];
        builder.push(c);
    }
    return builder.finish();
}

std::size_t Tape::size() const {
    return data_->clauses.size();
}
std::size_t Tape::slotCount() const {
    return data_->slotCount;
}
std::span<const Tape::Clause> Tape::clauses() const {
    return data_->clauses;
}
std::span<const Tape::Term> Tape::terms() const {
    return data_->terms;
}
std::span<const Dimension> Tape::inputs() const {
    return data_->inputs;
}
std::uint32_t Tape::resultSlot() const {
    return data_->clauses.back().out;
}
bool Tape::signOnly(std::size_t clause) const {
    return data_->signOnly.at(clause) != 0;
}
bool Tape::isConstant() const {
    return data_->clauses.size() == 1 && data_->clauses[0].op == Op::Constant;
}

Set Tape::toSet() const {
    const Data& d = *data_;
    std::vector<Set> sets;
    sets.reserve(d.clauses.size());
    for (const Clause& c : d.clauses) {
        auto A = [&] { return sets[c.a]; };
        auto B = [&] { return sets[c.b]; };
        switch (c.op) {
        case Op::Constant:
            sets.push_back(Set::constant(c.imm));
            break;
        case Op::Var:
            sets.push_back(Set::var(d.inputs[c.a]));
            break;
        case Op::Flat: {
            // Already normalised: intern as is (re-normalising could change the last bit).
            std::vector<FlatTerm> terms;
            for (std::uint32_t i = 0; i < c.b; ++i)
                terms.push_back({d.inputs[d.terms[c.a + i].row], d.terms[c.a + i].coefficient});
            std::sort(terms.begin(), terms.end(),
                      [](const FlatTerm& x, const FlatTerm& y) { return x.dim < y.dim; });
            sets.emplace_back(
                detail::intern(Op::Flat, c.imm, 0, std::move(terms), nullptr, nullptr));
            break;
        }
        default: // every operator: children are built already (topological order)
            sets.push_back(detail::applyOp(c.op, A(), detail::isUnary(c.op) ? Set() : B(),
                                           c.op == Op::Pow ? c.b : 0));
            break;
        }
    }
    return sets.back();
}

// ---------------------------------------------------------------- point evaluation

double PointEvaluator::eval(const Tape& t, const Point& p) {
    std::span<const Dimension> in = t.inputs();
    inputs_.resize(in.size());
    for (std::size_t r = 0; r < in.size(); ++r)
        inputs_[r] = p[in[r]];
    slots_.resize(t.slotCount());
    double* s = slots_.data();
    const double* x = inputs_.data();
    const Tape::Term* terms = t.terms().data();
    for (const Tape::Clause& c : t.clauses()) {
        double v;
        switch (c.op) {
        case Op::Constant:
            v = c.imm;
            break;
        case Op::Var:
            v = x[c.a];
            break;
        case Op::Flat: {
            v = c.imm;
            for (std::uint32_t i = c.a, e = c.a + c.b; i < e; ++i)
                v += terms[i].coefficient * x[terms[i].row];
            break;
        }
        case Op::Add:
            v = s[c.sa] + s[c.sb];
            break;
        case Op::Sub:
            v = s[c.sa] - s[c.sb];
            break;
        case Op::Mul:
            v = s[c.sa] * s[c.sb];
            break;
        case Op::Div:
            v = s[c.sa] / s[c.sb];
            break;
        case Op::Min:
            v = std::min(s[c.sa], s[c.sb]);
            break;
        case Op::Max:
            v = std::max(s[c.sa], s[c.sb]);
            break;
        default:
            v = applyPoint(c.op, s[c.sa], 0.0, c.b);
        }
        s[c.out] = v;
    }
    return s[t.resultSlot()];
}

// ---------------------------------------------------------------- batch evaluation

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
            switch (c.op) {
            case Op::Constant:
                std::fill(o, o + B, c.imm);
                break;
            case Op::Var:
                std::copy(inputs_.data() + c.a * B, inputs_.data() + (c.a + 1) * B, o);
                break;
            case Op::Flat: {
                std::fill(o, o + B, c.imm);
                for (std::uint32_t k = c.a, e = c.a + c.b; k < e; ++k) {
                    const double* __restrict xi = inputs_.data() + terms[k].row * B;
                    const double w = terms[k].coefficient;
                    for (std::size_t i = 0; i < B; ++i)
                        o[i] += w * xi[i];
                }
                break;
            }
            case Op::Neg:
                map1(o, x, [](double a) { return -a; });
                break;
            case Op::Abs:
                map1(o, x, [](double a) { return std::abs(a); });
                break;
            case Op::Add:
                map2(o, x, y, [](double a, double b) { return a + b; });
                break;
            case Op::Sub:
                map2(o, x, y, [](double a, double b) { return a - b; });
                break;
            case Op::Mul:
                map2(o, x, y, [](double a, double b) { return a * b; });
                break;
            case Op::Div:
                map2(o, x, y, [](double a, double b) { return a / b; });
                break;
            case Op::Min:
                map2(o, x, y, [](double a, double b) { return std::min(a, b); });
                break;
            case Op::Max:
                map2(o, x, y, [](double a, double b) { return std::max(a, b); });
                break;
            default: {
                const Op op = c.op;
                const unsigned e = c.b;
                for (std::size_t i = 0; i < B; ++i)
                    o[i] = applyPoint(op, x[i], 0.0, e);
            }
            }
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

// ---------------------------------------------------------------- interval evaluation, pruning

namespace {
enum Choice : std::uint8_t { Keep, KeepA, KeepB, ConstSolid, ConstAir };

// Σ coefficient·x + offset over a box, bit-identical to acc + Interval(c) * x term by term
// (operator* with a point factor reduces to these two products), without the general cases.
Interval flatRange(const Tape::Clause& c, const Tape::Term* terms, const Interval* x) {
    double lo = c.imm, hi = c.imm;
    for (std::uint32_t i = c.a, e = c.a + c.b; i < e; ++i) {
        const double w = terms[i].coefficient;
        const Interval& v = x[terms[i].row];
        if (v.isEmpty()) return Interval::empty();
        double pl = w >= 0 ? w * v.lo() : w * v.hi(), ph = w >= 0 ? w * v.hi() : w * v.lo();
        if (pl != pl) pl = 0; // 0 · inf, as in operator*
        if (ph != ph) ph = 0;
        lo = detail::roundDown(lo + detail::roundDown(pl));
        hi = detail::roundUp(hi + detail::roundUp(ph));
    }
    return Interval(lo, hi);
}
bool solid(const Interval& i) {
    return !i.isEmpty() && i.hi() < 0;
}
bool air(const Interval& i) {
    return !i.isEmpty() && i.lo() > 0;
}
} // namespace

Interval IntervalEvaluator::eval(const Tape& t, const Box& b) {
    std::span<const Dimension> in = t.inputs();
    inputs_.resize(in.size());
    for (std::size_t r = 0; r < in.size(); ++r)
        inputs_[r] = b[in[r]];
    slots_.resize(t.slotCount());
    Interval* s = slots_.data();
    const Tape::Term* terms = t.terms().data();
    for (const Tape::Clause& c : t.clauses()) {
        switch (c.op) {
        case Op::Constant:
            s[c.out] = Interval(c.imm);
            break;
        case Op::Var:
            s[c.out] = inputs_[c.a];
            break;
        case Op::Flat:
            s[c.out] = flatRange(c, terms, inputs_.data());
            break;
        default:
            s[c.out] = applyInterval(c.op, s[c.sa], s[c.sb], c.b);
        }
    }
    return s[t.resultSlot()];
}

std::pair<Interval, Tape> IntervalEvaluator::evalAndPrune(const Tape& t, const Box& b,
                                                          PruneMode mode) {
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
    bool changed = false;

    // Forward: ranges and choices. In Membership mode a sign-only clause's slot holds the range
    // of its replacement, so the choices above it are consistent with the replaced values.
    for (std::size_t k = 0; k < n; ++k) {
        const Tape::Clause& c = clauses[k];
        Interval v;
        std::uint8_t ch = Keep;
        switch (c.op) {
        case Op::Constant:
            v = Interval(c.imm);
            break;
        case Op::Var:
            v = inputs_[c.a];
            break;
        case Op::Flat:
            v = flatRange(c, terms, inputs_.data());
            break;
        case Op::Min:
        case Op::Max: {
            const Interval &x = s[c.sa], &y = s[c.sb];
            bool isMin = c.op == Op::Min;
            if (!x.isEmpty() && !y.isEmpty()) {
                if (membership && t.signOnly(k)) {
                    // §3.2.10: anything ∩ SOLID and anything ∪ AIR is itself.
                    if (isMin ? air(x) : solid(x))
                        ch = KeepB;
                    else if (isMin ? air(y) : solid(y))
                        ch = KeepA;
                }
                if (ch == Keep) {
                    // libfive KEEP_A / KEEP_B: one operand wins everywhere in the box.
                    if (isMin ? x.hi() <= y.lo() : x.lo() >= y.hi())
                        ch = KeepA;
                    else if (isMin ? y.hi() <= x.lo() : y.lo() >= x.hi())
                        ch = KeepB;
                }
            }
            v = ch == KeepA ? x : ch == KeepB ? y : isMin ? min(x, y) : max(x, y);
            break;
        }
        default:
            v = applyInterval(c.op, s[c.sa], s[c.sb], c.b);
        }
        if (membership && t.signOnly(k) && c.op != Op::Constant) {
            if (solid(v)) {
                ch = ConstSolid;
                v = Interval(-1.0);
            } else if (air(v)) {
                ch = ConstAir;
                v = Interval(1.0);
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
    for (std::size_t k = n; k-- > 0;) {
        if (!live[k]) continue;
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
            break;
        default:
            if (arity(c.op) >= 1) live[c.a] = 1;
            if (arity(c.op) >= 2) live[c.b] = 1;
        }
    }

    // Rebuild the live clauses, aliasing chosen operands and folding constant operands.
    TapeBuilder builder;
    std::vector<std::uint32_t> map(n, kNone);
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
            int ar = arity(c.op);
            nc.b = ar == 2 ? map[c.b] : c.b;
            if ((c.op == Op::Min || c.op == Op::Max) && nc.a == nc.b) {
                map[k] = nc.a;
                continue;
            }
            if (builder.isConst(nc.a) && (ar == 1 || builder.isConst(nc.b))) {
                double bv = ar == 2 ? builder.clauses[nc.b].imm : 0.0;
                map[k] = builder.constant(
                    applyPoint(c.op, builder.clauses[nc.a].imm, bv, ar == 1 ? c.b : 0));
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

Tape prune(const Tape& t, const Box& b, PruneMode mode) {
    IntervalEvaluator e;
    return e.evalAndPrune(t, b, mode).second;
}

} // namespace orienteer::kernel
