// The trigonometric algebra of the contact constraints: polynomial arithmetic, expression
// emission as kernel sets (trig_algebra.hpp).
#include "trig_algebra.hpp"

namespace orienteer::mapmakers::trig {

using kernel::FlatTerm;

unsigned cosExp(Mono m, int f) {
    return (m >> (4 * f)) & 7u;
}
unsigned sinExp(Mono m, int f) {
    return (m >> (4 * f + 3)) & 1u;
}
Mono withFactor(Mono m, int f, unsigned c, unsigned s) {
    if (c > 7)
        throw std::length_error("contact constraint: trigonometric degree above 7 in one angle");
    m &= ~(Mono{15} << (4 * f));
    return m | (Mono{c | (s << 3)} << (4 * f));
}

void addTo(Poly& p, Mono m, double c) {
    if (c == 0) return;
    p[m] += c;
}

// (monomial, coefficient) products of two monomials, sin² = 1 − cos² applied per factor.
void multiplyMonos(Mono a, Mono b, double coefficient, Poly& into) {
    std::vector<std::pair<Mono, double>> terms{{0, coefficient}}; // doubles per shared sin
    for (int f = 0; f < kMaxFactors; ++f) {
        const unsigned ca = cosExp(a, f), cb = cosExp(b, f), sa = sinExp(a, f), sb = sinExp(b, f);
        if (ca + cb + sa + sb == 0) continue;
        const unsigned c = ca + cb;
        if (sa && sb) {
            std::vector<std::pair<Mono, double>> next;
            next.reserve(terms.size() * 2);
            for (auto [m, v] : terms) {
                next.emplace_back(withFactor(m, f, c, 0), v);
                next.emplace_back(withFactor(m, f, c + 2, 0), -v);
            }
            terms = std::move(next);
        } else {
            for (auto& [m, v] : terms)
                m = withFactor(m, f, c, sa | sb);
        }
    }
    for (auto [m, v] : terms)
        addTo(into, m, v);
}

Poly mul(const Poly& a, const Poly& b) {
    Poly r;
    for (auto [ma, ca] : a)
        for (auto [mb, cb] : b)
            multiplyMonos(ma, mb, ca * cb, r);
    return r;
}

void addScaled(Poly& into, const Poly& p, double s) {
    if (s == 0) return;
    for (auto [m, c] : p)
        into[m] += c * s;
}

void clean(Poly& p) {
    for (auto it = p.begin(); it != p.end();)
        it = std::abs(it->second) < kDrop ? p.erase(it) : std::next(it);
}

PolyVec rotate(const PolyMat& r, const Eigen::Vector3d& v) {
    PolyVec out;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
            addScaled(out[i], r[i][j], v[j]);
        clean(out[i]);
    }
    return out;
}

Poly dot(const Eigen::Vector3d& c, const PolyVec& v) {
    Poly out;
    for (int i = 0; i < 3; ++i)
        addScaled(out, v[i], c[i]);
    clean(out);
    return out;
}

PolyVec cross(const PolyVec& a, const Eigen::Vector3d& b) {
    PolyVec out;
    addScaled(out[0], a[1], b[2]);
    addScaled(out[0], a[2], -b[1]);
    addScaled(out[1], a[2], b[0]);
    addScaled(out[1], a[0], -b[2]);
    addScaled(out[2], a[0], b[1]);
    addScaled(out[2], a[1], -b[0]);
    for (auto& p : out)
        clean(p);
    return out;
}

bool isConstant(const Poly& p) {
    for (auto [m, c] : p)
        if (m != 0 && std::abs(c) > 1e-12) return false;
    return true;
}

double constantPart(const Poly& p) {
    auto it = p.find(0);
    return it == p.end() ? 0.0 : it->second;
}

PolyMat identityMat() {
    PolyMat r;
    for (int i = 0; i < 3; ++i)
        r[i][i][0] = 1.0;
    return r;
}

PolyMat mulMat(const PolyMat& a, const PolyMat& b) {
    PolyMat out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            for (int k = 0; k < 3; ++k)
                for (auto [m, v] : mul(a[i][k], b[k][j]))
                    out[i][j][m] += v;
            clean(out[i][j]);
        }
    return out;
}

Set monomialSet(const Algebra& algebra, Mono m) {
    auto& memo = algebra.monomials();
    if (auto it = memo.find(m); it != memo.end()) return it->second;
    Set product;
    bool any = false;
    auto times = [&](const Set& f) {
        product = any ? product * f : f;
        any = true;
    };
    for (std::size_t f = 0; f < algebra.factorCount(); ++f) {
        const unsigned c = cosExp(m, static_cast<int>(f)), s = sinExp(m, static_cast<int>(f));
        if (c + s == 0) continue;
        const Set angle = algebra.factor(f).toSet();
        if (c == 1) times(cos(angle));
        if (c > 1) times(pow(cos(angle), c));
        if (s) times(sin(angle));
    }
    return memo[m] = any ? product : Set::constant(1.0);
}

// An affine function as a kernel expression: a flat (unit normal, so its value is a signed
// distance) times the normal's length, or a constant.
Set affineSet(const Algebra& algebra, const Affine& a) {
    if (!a.linear()) return Set::constant(a.c);
    std::vector<FlatTerm> terms;
    double norm2 = 0;
    for (std::size_t i = 0; i < a.coef.size(); ++i)
        if (a.coef[i] != 0) {
            terms.push_back({algebra.transDim(i), a.coef[i]});
            norm2 += a.coef[i] * a.coef[i];
        }
    const double norm = std::sqrt(norm2);
    const Set flat = Set::flat(std::move(terms), a.c);
    return std::abs(norm - 1.0) < 1e-15 ? flat : Set::constant(norm) * flat;
}

Set sum(std::vector<Set> parts) {
    if (parts.empty()) return Set::constant(0.0);
    while (parts.size() > 1) {
        std::vector<Set> next;
        for (std::size_t i = 0; i + 1 < parts.size(); i += 2)
            next.push_back(parts[i] + parts[i + 1]);
        if (parts.size() % 2) next.push_back(parts.back());
        parts = std::move(next);
    }
    return parts.front();
}

Set Expr::emit(const Algebra& algebra) const {
    std::vector<Set> parts;
    double constant = 0;
    for (const auto& [m, a] : terms_) {
        if (m == 0) {
            if (a.linear())
                parts.push_back(affineSet(algebra, a));
            else
                constant += a.c;
            continue;
        }
        if (!a.linear() && a.c == 0) continue;
        const Set mono = monomialSet(algebra, m);
        if (a.linear())
            parts.push_back(mono * affineSet(algebra, a));
        else if (a.c == 1.0)
            parts.push_back(mono);
        else
            parts.push_back(Set::constant(a.c) * mono);
    }
    if (constant != 0 || parts.empty()) parts.push_back(Set::constant(constant));
    return sum(std::move(parts));
}

/// Union (min) of terms; terms with the same non-constant part keep only the smallest constant
/// (in the translation-only cases this folds each union of parallel flats of §6.2 to the one
/// "most solid" flat, the identification the thesis mentions and leaves to pruning).
std::vector<Expr> reduceMin(std::vector<Expr> terms) {
    std::vector<Expr> out;
    for (Expr& t : terms) {
        t.clean();
        bool merged = false;
        for (Expr& o : out)
            if (o.sameShape(t)) {
                o.setConstant(std::min(o.constant(), t.constant()));
                merged = true;
                break;
            }
        if (!merged) out.push_back(std::move(t));
    }
    return out;
}

Set uniteExprs(const std::vector<Expr>& terms, const Algebra& algebra) {
    std::vector<Set> sets;
    sets.reserve(terms.size());
    for (const Expr& t : terms)
        sets.push_back(t.emit(algebra));
    return exactUnion(sets);
}

RelativeMotion inverted(const RelativeMotion& m) {
    return RelativeMotion{m.dims, m.chain.inverse(), m.parameters, m.parameterBase,
                          m.parameterReach};
}

} // namespace orienteer::mapmakers::trig
