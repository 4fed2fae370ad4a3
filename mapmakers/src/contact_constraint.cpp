#include "orienteer/mapmakers/contact_constraint.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>

namespace orienteer::mapmakers {

using kernel::FlatTerm;
using kernel::Set;

NomadMotion::NomadMotion(int dims, std::vector<Dof> dofs) : dims_(dims), dofs_(std::move(dofs)) {
    if (dims_ != 2 && dims_ != 3) throw std::invalid_argument("NomadMotion: dims must be 2 or 3");
    for (std::size_t i = 0; i < dofs_.size(); ++i) {
        dimensions_.push_back(kernel::Dimension::named(dofs_[i].fullName));
        if (dofs_[i].type == DofType::Rotate) rotations_.push_back(i);
    }
    // Monomials are base-3 numbers with one digit per rotation (uint32: up to 20 rotations).
    if (rotations_.size() > 20)
        throw std::invalid_argument("NomadMotion: more than 20 rotate DOFs in one nomad");
}

double NomadMotion::maxTranslation() const {
    double s = 0;
    for (const Dof& d : dofs_)
        if (d.type == DofType::Translate) s += std::max(std::abs(d.lo), std::abs(d.hi));
    return s;
}

ContactCounts& ContactCounts::operator+=(const ContactCounts& o) {
    typeA += o.typeA;
    typeB += o.typeB;
    typeC += o.typeC;
    parallelDropped += o.parallelDropped;
    return *this;
}

namespace {

// --- Trigonometric polynomials in the rotate DOFs -------------------------------------------
// Every entry of R = R_1(q_1)…R_k(q_k) is a sum of monomials Π_i f_i(q_i), f_i ∈ {1, cos, sin},
// each rotation contributing at most one factor. A monomial is a base-3 number, digit i for the
// i-th rotation (0: 1, 1: cos, 2: sin). These monomials are linearly independent functions, so a
// polynomial is constant iff only monomial 0 has a non-zero coefficient.
using Mono = std::uint32_t;
using Poly = std::map<Mono, double>;
using PolyVec = std::array<Poly, 3>;
using PolyMat = std::array<std::array<Poly, 3>, 3>;

constexpr double kDrop = 1e-15; // coefficients below this are rounding residue of 0

void addTo(Poly& p, Mono m, double c) {
    if (c == 0) return;
    p[m] += c;
}

Poly mul(const Poly& a, const Poly& b) {
    Poly r;
    for (auto [ma, ca] : a)
        for (auto [mb, cb] : b)
            addTo(r, ma + mb, ca * cb); // digits are disjoint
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

// The rotation matrix of the motion as polynomials (SPEC §1: product in listed order).
PolyMat rotationMatrix(const NomadMotion& motion) {
    PolyMat r;
    for (int i = 0; i < 3; ++i)
        r[i][i][0] = 1.0;
    Mono weight = 1;
    for (std::size_t idx : motion.rotations()) {
        const Mono c = weight, s = 2 * weight;
        PolyMat f;
        auto put = [&](int i, int j, Mono m, double v) { f[i][j][m] = v; };
        switch (motion.dofs()[idx].axis) {
        case Axis::X:
            put(0, 0, 0, 1);
            put(1, 1, c, 1), put(1, 2, s, -1);
            put(2, 1, s, 1), put(2, 2, c, 1);
            break;
        case Axis::Y:
            put(1, 1, 0, 1);
            put(0, 0, c, 1), put(0, 2, s, 1);
            put(2, 0, s, -1), put(2, 2, c, 1);
            break;
        case Axis::Z:
            put(2, 2, 0, 1);
            put(0, 0, c, 1), put(0, 1, s, -1);
            put(1, 0, s, 1), put(1, 1, c, 1);
            break;
        }
        PolyMat out;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                for (int k = 0; k < 3; ++k)
                    for (auto [m, v] : mul(r[i][k], f[k][j]))
                        out[i][j][m] += v;
                clean(out[i][j]);
            }
        r = out;
        weight *= 3;
    }
    return r;
}

// --- Expressions: Σ_monomial monomial × (affine function of the translate DOFs) -------------
struct Affine {
    std::vector<double> coef; ///< per DOF of the motion (only translate DOFs are non-zero)
    double c = 0;
    bool linear() const {
        return std::any_of(coef.begin(), coef.end(), [](double v) { return v != 0; });
    }
};

class Expr {
  public:
    explicit Expr(std::size_t dofs) : dofs_(dofs) {}

    Affine& at(Mono m) {
        auto it = terms_.find(m);
        if (it == terms_.end())
            it = terms_.emplace(m, Affine{std::vector<double>(dofs_, 0.0), 0}).first;
        return it->second;
    }
    void addConstant(const Poly& p, double s = 1.0) {
        for (auto [m, v] : p)
            at(m).c += v * s;
    }
    /// += p × (coefficient × q_dof)
    void addVar(const Poly& p, std::size_t dof, double s) {
        for (auto [m, v] : p)
            at(m).coef[dof] += v * s;
    }
    void add(const Expr& o, double s = 1.0) {
        for (const auto& [m, a] : o.terms_) {
            Affine& t = at(m);
            for (std::size_t i = 0; i < dofs_; ++i)
                t.coef[i] += s * a.coef[i];
            t.c += s * a.c;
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
            for (std::size_t i = 0; i < dofs_; ++i)
                if (!close(a.coef[i], b.coef[i])) return false;
            if (itA->first != 0 && !close(a.c, b.c)) return false;
            ++itA, ++itB;
        }
    }

    Set emit(const NomadMotion& motion) const;

  private:
    std::size_t dofs_;
    std::map<Mono, Affine> terms_;
};

Set monomialSet(const NomadMotion& motion, Mono m) {
    Set product;
    bool any = false;
    for (std::size_t i = 0; i < motion.rotations().size(); ++i, m /= 3) {
        const Mono digit = m % 3;
        if (digit == 0) continue;
        const Set v = Set::var(motion.dimension(motion.rotations()[i]));
        const Set f = digit == 1 ? cos(v) : sin(v);
        product = any ? product * f : f;
        any = true;
    }
    return any ? product : Set::constant(1.0);
}

// An affine function as a kernel expression: a flat (unit normal, so its value is a signed
// distance) times the normal's length, or a constant.
Set affineSet(const NomadMotion& motion, const Affine& a) {
    if (!a.linear()) return Set::constant(a.c);
    std::vector<FlatTerm> terms;
    double norm2 = 0;
    for (std::size_t i = 0; i < a.coef.size(); ++i)
        if (a.coef[i] != 0) {
            terms.push_back({motion.dimension(i), a.coef[i]});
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

Set Expr::emit(const NomadMotion& motion) const {
    std::vector<Set> parts;
    double constant = 0;
    for (const auto& [m, a] : terms_) {
        if (m == 0) {
            if (a.linear())
                parts.push_back(affineSet(motion, a));
            else
                constant += a.c;
            continue;
        }
        if (!a.linear() && a.c == 0) continue;
        const Set mono = monomialSet(motion, m);
        if (a.linear())
            parts.push_back(mono * affineSet(motion, a));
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

Set uniteExprs(const std::vector<Expr>& terms, const NomadMotion& motion) {
    std::vector<Set> sets;
    sets.reserve(terms.size());
    for (const Expr& t : terms)
        sets.push_back(t.emit(motion));
    return exactUnion(sets);
}

// t_r = Σ q_i over translate DOFs along axis r, as Expr: += p × t_r × s.
void addTranslation(Expr& e, const Poly& p, int r, const NomadMotion& motion, double s) {
    for (std::size_t i = 0; i < motion.dofs().size(); ++i) {
        const Dof& d = motion.dofs()[i];
        if (d.type == DofType::Translate && static_cast<int>(d.axis) == r) e.addVar(p, i, s);
    }
}

Expr typeAExpr(const PolyMat& r, const Halfspace& face, const Eigen::Vector3d& w,
               const NomadMotion& motion) {
    Expr e(motion.dofs().size());
    const PolyVec ra = rotate(r, face.normal);
    for (int i = 0; i < 3; ++i) {
        e.addConstant(ra[i], w[i]);
        addTranslation(e, ra[i], i, motion, -1.0);
    }
    e.addConstant(Poly{{0, face.offset}});
    e.clean();
    return e;
}

Expr typeBExpr(const PolyMat& r, const Halfspace& face, const Eigen::Vector3d& v,
               const NomadMotion& motion) {
    Expr e(motion.dofs().size());
    const Poly one{{0, 1.0}};
    for (int i = 0; i < 3; ++i)
        addTranslation(e, one, i, motion, face.normal[i]);
    e.addConstant(dot(face.normal, rotate(r, v)));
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

} // namespace

namespace {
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
    const Set k = Set::constant(c);
    const Set spread = abs(m - k);
    return Set::constant(0.5) * (isUnion ? m + k - spread : m + k + spread);
}
} // namespace

Set exactUnion(std::span<const Set> sets) {
    return exactBoolean(sets, true);
}
Set exactIntersection(std::span<const Set> sets) {
    return exactBoolean(sets, false);
}

Set typeAConstraint(const Halfspace& face, const Eigen::Vector3d& w, const NomadMotion& motion) {
    return typeAExpr(rotationMatrix(motion), face, w, motion).emit(motion);
}

Set typeBConstraint(const Halfspace& face, const Eigen::Vector3d& v, const NomadMotion& motion) {
    return typeBExpr(rotationMatrix(motion), face, v, motion).emit(motion);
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
    const std::size_t n = motion.dofs().size();
    const double eps = options.parallelEpsilon;
    const PolyMat r = rotationMatrix(motion);
    const PolyVec re = rotate(r, e);
    const Poly g = dot(o, re); // cos of the angle between the edges
    const bool constantAngle = isConstant(g);
    const double gc = constantPart(g);
    if (constantAngle && 1.0 - gc * gc < eps * eps) return std::nullopt;
    // Bound on any unit-axis separation over the C-space: the neutralising penalty.
    const double big =
        2.0 * (motion.maxTranslation() + maxNorm(obstacle.vertices) + maxNorm(nomad.vertices)) +
        1.0;
    const PolyVec u = cross(re, o);
    std::array<Set, 2> signs;
    for (int sgn = 0; sgn < 2; ++sgn) {
        const double s = sgn == 0 ? 1.0 : -1.0;
        Expr ut(n);
        for (int i = 0; i < 3; ++i)
            addTranslation(ut, u[i], i, motion, s);
        std::vector<Expr> wTerms, vTerms;
        for (const auto& w : obstacle.vertices) {
            Expr x(n);
            x.addConstant(dot(o.cross(w), re), -s); // −u·w = −(o × w)·R e
            wTerms.push_back(std::move(x));
        }
        for (const auto& v : nomad.vertices) {
            Expr x(n);
            x.addConstant(dot(o, rotate(r, v.cross(e))), s); // u·R v = o·R(v × e)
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
            signs[sgn] = ut.emit(motion);
        } else {
            ut.clean();
            Set t = ut.emit(motion) + uniteExprs(wMin, motion) + uniteExprs(vMin, motion);
            signs[sgn] = unit == 1.0 ? t : Set::constant(unit) * t;
        }
    }
    Set axis = exactIntersection(std::vector<Set>{signs[0], signs[1]});
    if (constantAngle) return axis;
    Expr ge(n);
    ge.addConstant(g);
    const Set gs = ge.emit(motion);
    const Set s2 = Set::constant(1.0) - pow(gs, 2); // |u|² = sin² of the angle
    const Set norm = sqrt(exactIntersection(std::vector<Set>{s2, Set::constant(eps * eps)}));
    const Set nearParallel = exactIntersection(std::vector<Set>{
        Set::constant(0.0), Set::constant(1.0) - s2 * Set::constant(1.0 / (eps * eps))});
    return axis / norm - Set::constant(big) * nearParallel;
}

Set convexPairObstacle(const ConvexPiece& obstacle, const ConvexPiece& nomad,
                       const NomadMotion& motion, const ContactOptions& options,
                       ContactCounts* counts) {
    if (obstacle.isBall || nomad.isBall)
        throw std::invalid_argument(
            "convexPairObstacle: curved pieces have no contact constraints");
    if (obstacle.vertices.empty() || nomad.vertices.empty())
        throw std::invalid_argument("convexPairObstacle: pieces must be bounded polytopes");
    ContactCounts local;
    const PolyMat r = rotationMatrix(motion);
    std::vector<Set> halfspaces;

    // Type A: each nomad face, union over obstacle vertices (§6.4.1, §6.4.3).
    for (const Halfspace& face : nomad.halfspaces) {
        std::vector<Expr> terms;
        for (const auto& w : obstacle.vertices)
            terms.push_back(typeAExpr(r, face, w, motion));
        local.typeA += terms.size();
        halfspaces.push_back(uniteExprs(reduceMin(std::move(terms)), motion));
    }
    // Type B: each obstacle face, union over nomad vertices (§6.4.2, §6.4.3).
    for (const Halfspace& face : obstacle.halfspaces) {
        std::vector<Expr> terms;
        for (const auto& v : nomad.vertices)
            terms.push_back(typeBExpr(r, face, v, motion));
        local.typeB += terms.size();
        halfspaces.push_back(uniteExprs(reduceMin(std::move(terms)), motion));
    }

    // Type C: edge-direction pairs (§6.6), 3-D only.
    if (motion.dims() == 3)
        for (const auto& e : edgeDirections(nomad))
            for (const auto& o : edgeDirections(obstacle)) {
                auto axis = typeCConstraint(e, o, obstacle, nomad, motion, options);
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

} // namespace orienteer::mapmakers
