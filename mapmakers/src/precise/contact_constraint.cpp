#include "orienteer/mapmakers/precise/contact_constraint.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

namespace orienteer::mapmakers {

using kernel::Dimension;
using kernel::FlatTerm;
using kernel::Set;

NomadMotion::NomadMotion(int dims, std::vector<Dof> dofs) : dims_(dims), dofs_(std::move(dofs)) {
    if (dims_ != 2 && dims_ != 3) throw std::invalid_argument("NomadMotion: dims must be 2 or 3");
    for (std::size_t i = 0; i < dofs_.size(); ++i) {
        dimensions_.push_back(kernel::Dimension::named(dofs_[i].fullName));
        if (dofs_[i].type == DofType::Rotate) rotations_.push_back(i);
    }
}

double NomadMotion::maxTranslation() const {
    double s = 0;
    for (const Dof& d : dofs_)
        if (d.type == DofType::Translate) s += std::max(std::abs(d.lo), std::abs(d.hi));
    return s;
}

RelativeMotion NomadMotion::relative() const {
    return RelativeMotion{dims_, PoseChain::nomad(dofs_)};
}

ContactCounts& ContactCounts::operator+=(const ContactCounts& o) {
    typeA += o.typeA;
    typeB += o.typeB;
    typeC += o.typeC;
    parallelDropped += o.parallelDropped;
    return *this;
}

namespace {

// --- Trigonometric polynomials in the rotation angles -----------------------------------------
// A pose's rotations are R_axis(φ_f) for angles φ_f affine in the C-space dimensions (a DOF, a
// cumulative joint angle θ1+θ2, a relative angle θa−θb: pose_chain.hpp). Each distinct angle is a
// factor; a monomial is Π_f cos^a_f(φ_f) sin^b_f(φ_f), b_f ∈ {0, 1} (sin² is rewritten 1 − cos²),
// packed 4 bits a factor: bits 0–2 a_f, bit 3 b_f (at most 16 factors, exponents ≤ 7). Within one
// factor these monomials are linearly independent; distinct factors may be dependent as functions
// (φ and φ+ψ), which only costs a missed simplification, never a wrong value.
using Mono = std::uint64_t;
using Poly = std::map<Mono, double>;
using PolyVec = std::array<Poly, 3>;
using PolyMat = std::array<std::array<Poly, 3>, 3>;

constexpr int kMaxFactors = 16;
constexpr double kDrop = 1e-15; // coefficients below this are rounding residue of 0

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

// --- Expressions: Σ_monomial monomial × (affine function of the translation dimensions) -------
struct Affine {
    std::vector<double> coef; ///< per translation dimension of the algebra
    double c = 0;
    bool linear() const {
        return std::any_of(coef.begin(), coef.end(), [](double v) { return v != 0; });
    }
};

class Algebra;

class Expr {
  public:
    explicit Expr(std::size_t dims) : dims_(dims) {}

    Affine& at(Mono m) {
        auto it = terms_.find(m);
        if (it == terms_.end())
            it = terms_.emplace(m, Affine{std::vector<double>(dims_, 0.0), 0}).first;
        return it->second;
    }
    void addConstant(const Poly& p, double s = 1.0) {
        for (auto [m, v] : p)
            at(m).c += v * s;
    }
    void add(const Expr& o, double s = 1.0) {
        for (const auto& [m, a] : o.terms_) {
            Affine& t = at(m);
            for (std::size_t i = 0; i < dims_; ++i)
                t.coef[i] += s * a.coef[i];
            t.c += s * a.c;
        }
    }
    /// += s × p × o
    void addProduct(const Poly& p, const Expr& o, double s) {
        for (auto [mp, cp] : p)
            for (const auto& [mo, a] : o.terms_) {
                Poly prod;
                multiplyMonos(mp, mo, cp * s, prod);
                for (auto [m, k] : prod) {
                    Affine& t = at(m);
                    for (std::size_t i = 0; i < dims_; ++i)
                        t.coef[i] += k * a.coef[i];
                    t.c += k * a.c;
                }
            }
    }
    void scale(double s) {
        for (auto& [m, a] : terms_) {
            for (double& v : a.coef)
                v *= s;
            a.c *= s;
        }
    }
    void clean() {
        for (auto it = terms_.begin(); it != terms_.end();) {
            Affine& a = it->second;
            for (double& v : a.coef)
                if (std::abs(v) < kDrop) v = 0;
            if (std::abs(a.c) < kDrop) a.c = 0;
            it = (!a.linear() && a.c == 0) ? terms_.erase(it) : std::next(it);
        }
    }
    double constant() const {
        auto it = terms_.find(0);
        return it == terms_.end() ? 0.0 : it->second.c;
    }
    void setConstant(double v) { at(0).c = v; }

    /// Same non-constant part (everything but monomial 0's constant), to relative 1e-12.
    bool sameShape(const Expr& o) const {
        auto significant = [](const Affine& a, bool isZero) {
            return a.linear() || (!isZero && a.c != 0);
        };
        auto itA = terms_.begin(), itB = o.terms_.begin();
        auto skip = [&](auto& it, const auto& end) {
            while (it != end && !significant(it->second, it->first == 0))
                ++it;
        };
        for (;;) {
            skip(itA, terms_.end());
            skip(itB, o.terms_.end());
            if (itA == terms_.end() || itB == o.terms_.end())
                return itA == terms_.end() && itB == o.terms_.end();
            if (itA->first != itB->first) return false;
            const Affine &a = itA->second, &b = itB->second;
            auto close = [](double x, double y) {
                return std::abs(x - y) <= 1e-12 * std::max({1.0, std::abs(x), std::abs(y)});
            };
            for (std::size_t i = 0; i < dims_; ++i)
                if (!close(a.coef[i], b.coef[i])) return false;
            if (itA->first != 0 && !close(a.c, b.c)) return false;
            ++itA, ++itB;
        }
    }

    Set emit(const Algebra& algebra) const;

  private:
    std::size_t dims_;
    std::map<Mono, Affine> terms_;
};

// The pose of a moving piece relative to a fixed one, as trigonometric polynomials:
// p ↦ R p + T with R a PolyMat and T an Expr vector (pose_chain.hpp). Angles of the factors are
// normalised to a positive leading coefficient (R_axis(−φ) is built from cos φ and −sin φ), so a
// nomad's θ and the inverse pose's −θ share the factor θ.
class Algebra {
  public:
    explicit Algebra(const RelativeMotion& motion) : dims_(motion.dims) {
        if (dims_ != 2 && dims_ != 3)
            throw std::invalid_argument("contact constraint: dims must be 2 or 3");
        for (const ChainElement& e : motion.chain.elements())
            if (e.kind == ChainElement::Kind::Translate)
                for (const LinearExpr& s : e.shift)
                    for (auto [d, c] : s.coef)
                        if (std::find(transDims_.begin(), transDims_.end(), d) == transDims_.end())
                            transDims_.push_back(d);
        // Rotations merge with their like neighbours in the rotation-only sequence (two
        // z-rotations separated by a translation are one cumulative angle for R, §8.3).
        std::vector<std::pair<Axis, LinearExpr>> sequence;
        t_ = {Expr(transDims_.size()), Expr(transDims_.size()), Expr(transDims_.size())};
        for (const ChainElement& e : motion.chain.elements()) {
            if (e.kind == ChainElement::Kind::Rotate) {
                if (!sequence.empty() && sequence.back().first == e.axis) {
                    sequence.back().second = sequence.back().second + e.angle;
                    if (sequence.back().second.isZero()) sequence.pop_back();
                } else {
                    sequence.emplace_back(e.axis, e.angle);
                }
                continue;
            }
            const PolyMat prefix = matrixOf(sequence);
            for (int i = 0; i < 3; ++i) {
                Expr shift(transDims_.size());
                shift.at(0).c = e.shift[i].constant;
                for (auto [d, c] : e.shift[i].coef)
                    shift.at(0).coef[dimIndex(d)] = c;
                for (int r = 0; r < 3; ++r)
                    t_[r].addProduct(prefix[r][i], shift, 1.0);
            }
        }
        for (auto& x : t_)
            x.clean();
        r_ = matrixOf(sequence);
        maxTranslation_ = motion.chain.maxTranslation();
    }

    int dims() const { return dims_; }
    std::size_t transDims() const { return transDims_.size(); }
    Dimension transDim(std::size_t i) const { return transDims_[i]; }
    const PolyMat& r() const { return r_; }
    const Expr& t(int i) const { return t_[i]; }
    double maxTranslation() const { return maxTranslation_; }
    std::size_t factorCount() const { return factors_.size(); }
    const LinearExpr& factor(std::size_t f) const { return factors_[f]; }
    /// Memo of emitted monomials: every term of a pair shares a few of them, and building one
    /// again costs a hash-consing lookup per node.
    std::map<Mono, Set>& monomials() const { return monomials_; }

  private:
    std::size_t dimIndex(Dimension d) const {
        return static_cast<std::size_t>(std::find(transDims_.begin(), transDims_.end(), d) -
                                        transDims_.begin());
    }

    // Factor index of an angle and the sign that normalises it.
    std::pair<int, double> internFactor(const LinearExpr& angle) {
        double lead = angle.coef.empty() ? angle.constant : angle.coef.begin()->second;
        const double sign = lead < 0 ? -1.0 : 1.0;
        const LinearExpr key = angle.scaled(sign);
        for (std::size_t f = 0; f < factors_.size(); ++f)
            if (factors_[f] == key) return {static_cast<int>(f), sign};
        if (factors_.size() >= kMaxFactors)
            throw std::length_error("contact constraint: more than 16 distinct rotation angles");
        factors_.push_back(key);
        return {static_cast<int>(factors_.size() - 1), sign};
    }

    PolyMat matrixOf(const std::vector<std::pair<Axis, LinearExpr>>& sequence) {
        PolyMat r = identityMat();
        for (const auto& [axis, angle] : sequence) {
            const auto [f, sign] = internFactor(angle);
            const Mono c = withFactor(0, f, 1, 0), s = withFactor(0, f, 0, 1);
            PolyMat m;
            auto put = [&](int i, int j, Mono mono, double v) { m[i][j][mono] = v; };
            switch (axis) {
            case Axis::X:
                put(0, 0, 0, 1);
                put(1, 1, c, 1), put(1, 2, s, -sign);
                put(2, 1, s, sign), put(2, 2, c, 1);
                break;
            case Axis::Y:
                put(1, 1, 0, 1);
                put(0, 0, c, 1), put(0, 2, s, sign);
                put(2, 0, s, -sign), put(2, 2, c, 1);
                break;
            case Axis::Z:
                put(2, 2, 0, 1);
                put(0, 0, c, 1), put(0, 1, s, -sign);
                put(1, 0, s, sign), put(1, 1, c, 1);
                break;
            }
            r = mulMat(r, m);
        }
        return r;
    }

    int dims_;
    std::vector<Dimension> transDims_;
    std::vector<LinearExpr> factors_;
    PolyMat r_;
    std::array<Expr, 3> t_ = {Expr(0), Expr(0), Expr(0)};
    double maxTranslation_ = 0;
    mutable std::map<Mono, Set> monomials_;
};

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

// c·(T + R v) + d: the signed distance of the moving vertex v (its own frame) to the fixed face
// c·p + d = 0. Type B directly; Type A is this with the roles swapped (see typeAExprs).
Expr faceVertexExpr(const Algebra& a, const Halfspace& face, const Eigen::Vector3d& v) {
    Expr e(a.transDims());
    for (int i = 0; i < 3; ++i)
        e.add(a.t(i), face.normal[i]);
    e.addConstant(dot(face.normal, rotate(a.r(), v)));
    e.addConstant(Poly{{0, face.offset}});
    e.clean();
    return e;
}

double maxNorm(const std::vector<Eigen::Vector3d>& points) {
    double m = 0;
    for (const auto& p : points)
        m = std::max(m, p.norm());
    return m;
}

// Set's booleans absorb non-zero constants (membership is kept, the value is not); these keep
// the value, which the arithmetic of Type C terms and the contact tolerance rely on.
Set exactBoolean(std::span<const Set> sets, bool isUnion) {
    std::vector<Set> varying;
    bool haveConstant = false;
    double c = 0;
    for (const Set& x : sets) {
        if (!x.isConstant()) {
            varying.push_back(x);
            continue;
        }
        const double v = x.node()->value();
        c = !haveConstant ? v : isUnion ? std::min(c, v) : std::max(c, v);
        haveConstant = true;
    }
    if (varying.empty())
        return haveConstant ? Set::constant(c) : (isUnion ? Set::none() : Set::all());
    Set m = isUnion ? Set::unite(varying) : Set::intersect(varying);
    if (!haveConstant) return m;
    // min/max(m, k) = min/max(m − k, 0) + k: the booleans keep a zero-constant operand as a real
    // min/max node, so values are kept (to rounding) and interval pruning can still decide the
    // node. (The form 0.5·(m + k ± |m − k|) kept values too, but interval arithmetic loses the
    // tie between m and |m − k|, so no box was ever small enough to prune above it.)
    const Set zero = Set::constant(0.0);
    const Set shifted = c == 0 ? m : m - Set::constant(c);
    const Set bounded = isUnion ? (shifted | zero) : (shifted & zero);
    return c == 0 ? bounded : bounded + Set::constant(c);
}

// Type C (§6.6) over an algebra: axis u = (R e) × o, both signs, as a signed distance.
std::optional<Set> typeCAxis(const Eigen::Vector3d& e, const Eigen::Vector3d& o,
                             const ConvexPiece& fixed, const ConvexPiece& moving, const Algebra& a,
                             const ContactOptions& options) {
    const std::size_t n = a.transDims();
    const double eps = options.parallelEpsilon;
    const PolyVec re = rotate(a.r(), e);
    const Poly g = dot(o, re); // cos of the angle between the edges
    const bool constantAngle = isConstant(g);
    const double gc = constantPart(g);
    if (constantAngle && 1.0 - gc * gc < eps * eps) return std::nullopt;
    // Bound on any unit-axis separation over the C-space: the neutralising penalty.
    const double big =
        2.0 * (a.maxTranslation() + maxNorm(fixed.vertices) + maxNorm(moving.vertices)) + 1.0;
    const PolyVec u = cross(re, o);
    std::array<Set, 2> signs;
    for (int sgn = 0; sgn < 2; ++sgn) {
        const double s = sgn == 0 ? 1.0 : -1.0;
        Expr ut(n);
        for (int i = 0; i < 3; ++i)
            ut.addProduct(u[i], a.t(i), s);
        std::vector<Expr> wTerms, vTerms;
        for (const auto& w : fixed.vertices) {
            Expr x(n);
            x.addConstant(dot(o.cross(w), re), -s); // −u·w = −(o × w)·R e
            wTerms.push_back(std::move(x));
        }
        for (const auto& v : moving.vertices) {
            Expr x(n);
            x.addConstant(dot(o, rotate(a.r(), v.cross(e))), s); // u·R v = o·R(v × e)
            vTerms.push_back(std::move(x));
        }
        auto wMin = reduceMin(std::move(wTerms));
        auto vMin = reduceMin(std::move(vTerms));
        const double unit = constantAngle ? 1.0 / std::sqrt(1.0 - gc * gc) : 1.0;
        if (wMin.size() == 1 && vMin.size() == 1) {
            ut.add(wMin.front());
            ut.add(vMin.front());
            ut.scale(unit);
            ut.clean();
            signs[sgn] = ut.emit(a);
        } else {
            ut.clean();
            Set t = ut.emit(a) + uniteExprs(wMin, a) + uniteExprs(vMin, a);
            signs[sgn] = unit == 1.0 ? t : Set::constant(unit) * t;
        }
    }
    Set axis = exactIntersection(std::vector<Set>{signs[0], signs[1]});
    if (constantAngle) return axis;
    Expr ge(n);
    ge.addConstant(g);
    const Set gs = ge.emit(a);
    const Set s2 = Set::constant(1.0) - pow(gs, 2); // |u|² = sin² of the angle
    const Set norm = sqrt(exactIntersection(std::vector<Set>{s2, Set::constant(eps * eps)}));
    const Set nearParallel = exactIntersection(std::vector<Set>{
        Set::constant(0.0), Set::constant(1.0) - s2 * Set::constant(1.0 / (eps * eps))});
    return axis / norm - Set::constant(big) * nearParallel;
}

RelativeMotion inverted(const RelativeMotion& m) {
    return RelativeMotion{m.dims, m.chain.inverse()};
}

} // namespace

Set exactUnion(std::span<const Set> sets) {
    return exactBoolean(sets, true);
}
Set exactIntersection(std::span<const Set> sets) {
    return exactBoolean(sets, false);
}

Set typeAConstraint(const Halfspace& face, const Eigen::Vector3d& w, const NomadMotion& motion) {
    // (R a)·(w − t) + b = a·(Rᵀ w − Rᵀ t) + b: the fixed vertex w posed by the inverse motion
    // against the moving face (the thesis's change of perspective).
    const Algebra inverse(inverted(motion.relative()));
    return faceVertexExpr(inverse, face, w).emit(inverse);
}

Set typeBConstraint(const Halfspace& face, const Eigen::Vector3d& v, const NomadMotion& motion) {
    const Algebra a(motion.relative());
    return faceVertexExpr(a, face, v).emit(a);
}

std::vector<Eigen::Vector3d> edgeDirections(const ConvexPiece& piece) {
    double scale = 1;
    for (const auto& v : piece.vertices)
        scale = std::max(scale, v.cwiseAbs().maxCoeff());
    const double onTol = 1e-9 * scale;
    std::vector<Eigen::Vector3d> dirs;
    const auto& hs = piece.halfspaces;
    for (std::size_t i = 0; i < hs.size(); ++i)
        for (std::size_t j = i + 1; j < hs.size(); ++j) {
            int shared = 0;
            for (const auto& v : piece.vertices)
                if (std::abs(hs[i].eval(v)) <= onTol && std::abs(hs[j].eval(v)) <= onTol) ++shared;
            if (shared < 2) continue;
            Eigen::Vector3d d = hs[i].normal.cross(hs[j].normal);
            if (d.norm() < 1e-12) continue;
            d.normalize();
            const bool known = std::any_of(dirs.begin(), dirs.end(), [&](const Eigen::Vector3d& o) {
                return o.cross(d).norm() < 1e-9;
            });
            if (!known) dirs.push_back(d);
        }
    return dirs;
}

std::optional<Set> typeCConstraint(const Eigen::Vector3d& e, const Eigen::Vector3d& o,
                                   const ConvexPiece& obstacle, const ConvexPiece& nomad,
                                   const NomadMotion& motion, const ContactOptions& options) {
    return typeCAxis(e, o, obstacle, nomad, Algebra(motion.relative()), options);
}

struct PairObstacleBuilder::Algebras {
    explicit Algebras(const RelativeMotion& m) : dims(m.dims), forward(m), inverse(inverted(m)) {}
    int dims;
    Algebra forward, inverse;
};

PairObstacleBuilder::PairObstacleBuilder(const RelativeMotion& motion, ContactOptions options)
    : algebras_(std::make_unique<Algebras>(motion)), options_(options) {}
PairObstacleBuilder::~PairObstacleBuilder() = default;

Set PairObstacleBuilder::obstacle(const ConvexPiece& fixed, const ConvexPiece& moving,
                                  ContactCounts* counts) const {
    if (fixed.isBall || moving.isBall)
        throw std::invalid_argument(
            "convexPairObstacle: curved pieces have no contact constraints");
    if (fixed.vertices.empty() || moving.vertices.empty())
        throw std::invalid_argument("convexPairObstacle: pieces must be bounded polytopes");
    ContactCounts local;
    const Algebra& forward = algebras_->forward;
    const Algebra& inverse = algebras_->inverse;
    std::vector<Set> halfspaces;

    // Type A: each moving face, union over fixed vertices (§6.4.1, §6.4.3), written in the
    // moving body's frame with the fixed body posed by the inverse motion.
    for (const Halfspace& face : moving.halfspaces) {
        std::vector<Expr> terms;
        for (const auto& w : fixed.vertices)
            terms.push_back(faceVertexExpr(inverse, face, w));
        local.typeA += terms.size();
        halfspaces.push_back(uniteExprs(reduceMin(std::move(terms)), inverse));
    }
    // Type B: each fixed face, union over moving vertices (§6.4.2, §6.4.3).
    for (const Halfspace& face : fixed.halfspaces) {
        std::vector<Expr> terms;
        for (const auto& v : moving.vertices)
            terms.push_back(faceVertexExpr(forward, face, v));
        local.typeB += terms.size();
        halfspaces.push_back(uniteExprs(reduceMin(std::move(terms)), forward));
    }

    // Type C: edge-direction pairs (§6.6), 3-D only.
    if (algebras_->dims == 3)
        for (const auto& e : edgeDirections(moving))
            for (const auto& o : edgeDirections(fixed)) {
                auto axis = typeCAxis(e, o, fixed, moving, forward, options_);
                if (!axis) {
                    ++local.parallelDropped;
                    continue;
                }
                ++local.typeC;
                halfspaces.push_back(*axis);
            }
    if (counts) *counts += local;
    return exactIntersection(halfspaces);
}

Set convexPairObstacle(const ConvexPiece& fixed, const ConvexPiece& moving,
                       const RelativeMotion& motion, const ContactOptions& options,
                       ContactCounts* counts) {
    return PairObstacleBuilder(motion, options).obstacle(fixed, moving, counts);
}

Set convexPairObstacle(const ConvexPiece& obstacle, const ConvexPiece& nomad,
                       const NomadMotion& motion, const ContactOptions& options,
                       ContactCounts* counts) {
    return convexPairObstacle(obstacle, nomad, motion.relative(), options, counts);
}

} // namespace orienteer::mapmakers
