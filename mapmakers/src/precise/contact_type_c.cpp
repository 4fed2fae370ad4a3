// Type C contact constraints (thesis §6.6): separating axes of edge-direction pairs, 3-D only
// (contact_constraint.hpp's header comment for the construction and its degenerate cases).
#include "contact_terms.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace orienteer::mapmakers {

using kernel::Set;

namespace trig {
namespace {

/// The largest |v| over the piece's vertices and every design (a vertex moves by at most
/// Σ |rate_k| reach_k, docs/scene-format.md "Design parameters").
double maxNorm(const ConvexPiece& piece, const Algebra& a) {
    double m = 0;
    for (std::size_t i = 0; i < piece.vertices.size(); ++i) {
        double n = piece.vertices[i].norm();
        for (std::size_t k = 0; k < a.parameterCount() && i < piece.vertexRates.size(); ++k)
            n += piece.vertexRates[i][k].norm() * a.parameterReach(k);
        m = std::max(m, n);
    }
    return m;
}

} // namespace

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
    const double big = 2.0 * (a.maxTranslation() + maxNorm(fixed, a) + maxNorm(moving, a)) + 1.0;
    const PolyVec u = cross(re, o);
    std::array<Set, 2> signs;
    for (int sgn = 0; sgn < 2; ++sgn) {
        const double s = sgn == 0 ? 1.0 : -1.0;
        Expr ut(n);
        for (int i = 0; i < 3; ++i)
            ut.addProduct(u[i], a.t(i), s);
        std::vector<Expr> wTerms, vTerms;
        // A designed vertex moves as w + Σ (p_k − p0_k) rate_k (§9.7): each rate adds its term,
        // affine in p_k beside the translations, in the same algebra.
        const bool designed = a.parameterCount() > 0;
        for (std::size_t i = 0; i < fixed.vertices.size(); ++i) {
            Expr x(n);
            x.addConstant(dot(o.cross(fixed.vertices[i]), re), -s); // −u·w = −(o × w)·R e
            if (designed) {
                for (std::size_t k = 0; k < a.parameterCount(); ++k)
                    x.addProduct(dot(o.cross(fixed.vertexRates[i][k]), re), a.parameterShift(k),
                                 -s);
                x.clean();
            }
            wTerms.push_back(std::move(x));
        }
        for (std::size_t i = 0; i < moving.vertices.size(); ++i) {
            Expr x(n);
            x.addConstant(dot(o, rotate(a.r(), moving.vertices[i].cross(e))),
                          s); // u·R v = o·R(v × e)
            if (designed) {
                for (std::size_t k = 0; k < a.parameterCount(); ++k)
                    x.addProduct(dot(o, rotate(a.r(), moving.vertexRates[i][k].cross(e))),
                                 a.parameterShift(k), s);
                x.clean();
            }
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

} // namespace trig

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
    return trig::typeCAxis(e, o, obstacle, nomad, trig::Algebra(motion.relative()), options);
}

} // namespace orienteer::mapmakers
