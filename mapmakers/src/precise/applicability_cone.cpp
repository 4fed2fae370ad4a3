#include "orienteer/mapmakers/precise/applicability_cone.hpp"

#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/point.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <random>

namespace orienteer::mapmakers {

using kernel::Set;

namespace {

using Vec = Eigen::Vector3d;
using SetVec = std::array<Set, 3>;

// --- the obstacle: minimal faces, recession cone, lineality space -------------------------
struct Geometry {
    std::vector<Vec> points;    ///< one point on each minimal face
    std::vector<Vec> rays;      ///< extreme rays g_j of the recession cone (within L⊥)
    std::vector<Vec> lineality; ///< orthonormal basis of L
    std::vector<Vec> edges;     ///< candidate edge directions (unit): c_i × c_j, and L
};

bool known(const std::vector<Vec>& list, const Vec& v, double tol, bool upToSign) {
    return std::any_of(list.begin(), list.end(), [&](const Vec& o) {
        return (o - v).norm() < tol || (upToSign && (o + v).norm() < tol);
    });
}

Geometry analyse(const UnboundedPiece& piece) {
    const int dims = piece.dims;
    if (dims != 2 && dims != 3) throw UnboundedPieceError("an unbounded piece must be 2-D or 3-D");
    const auto& hs = piece.halfspaces;
    if (hs.empty()) throw UnboundedPieceError("an unbounded piece needs at least one halfspace");
    double scale = 1;
    for (const Halfspace& h : hs) {
        if (std::abs(h.normal.norm() - 1) > 1e-9)
            throw UnboundedPieceError("halfspace normals must have unit length");
        if (dims == 2 && h.normal.z() != 0)
            throw UnboundedPieceError("2-D halfspace normals must have z = 0");
        scale = std::max(scale, std::abs(h.offset));
    }
    Geometry g;
    // L = null space of the normals (within the first `dims` coordinates).
    Eigen::MatrixXd c(hs.size(), dims);
    for (std::size_t i = 0; i < hs.size(); ++i)
        c.row(static_cast<Eigen::Index>(i)) = hs[i].normal.head(dims).transpose();
    Eigen::FullPivLU<Eigen::MatrixXd> lu(c);
    lu.setThreshold(1e-10);
    const Eigen::MatrixXd kernel = lu.kernel();
    if (lu.rank() < dims && kernel.cols() > 0) {
        Eigen::HouseholderQR<Eigen::MatrixXd> qr(kernel);
        const Eigen::MatrixXd q =
            qr.householderQ() * Eigen::MatrixXd::Identity(dims, kernel.cols());
        for (Eigen::Index k = 0; k < q.cols(); ++k) {
            Vec l = Vec::Zero();
            l.head(dims) = q.col(k);
            g.lineality.push_back(l.normalized());
        }
    }
    const int m = dims - static_cast<int>(g.lineality.size()); // dimension of L⊥
    auto feasible = [&](const Vec& x) {
        return std::all_of(hs.begin(), hs.end(),
                           [&](const Halfspace& h) { return h.eval(x) <= 1e-9 * scale; });
    };
    auto inCone = [&](const Vec& d) {
        return std::all_of(hs.begin(), hs.end(),
                           [&](const Halfspace& h) { return h.normal.dot(d) <= 1e-12; });
    };
    auto orthogonalToL = [&](Vec x) {
        for (const Vec& l : g.lineality)
            x -= l.dot(x) * l;
        return x;
    };
    // Minimal faces: m independent facets meet in an affine subspace parallel to L; take its
    // point in L⊥ (the lineality equations x·l = 0 complete the system).
    const std::size_t n = hs.size();
    std::vector<std::size_t> idx(static_cast<std::size_t>(m));
    std::function<void(std::size_t, int)> choose = [&](std::size_t from, int depth) {
        if (depth == m) {
            Eigen::MatrixXd a(dims, dims);
            Eigen::VectorXd b(dims);
            int r = 0;
            for (std::size_t i : idx) {
                a.row(r) = hs[i].normal.head(dims).transpose();
                b(r++) = -hs[i].offset;
            }
            for (const Vec& l : g.lineality) {
                a.row(r) = l.head(dims).transpose();
                b(r++) = 0;
            }
            Eigen::FullPivLU<Eigen::MatrixXd> s(a);
            if (s.rank() < dims) return;
            Vec x = Vec::Zero();
            x.head(dims) = s.solve(b);
            if (feasible(x) && !known(g.points, x, 1e-9 * scale, false)) g.points.push_back(x);
            return;
        }
        for (std::size_t i = from; i < n; ++i) {
            idx[static_cast<std::size_t>(depth)] = i;
            choose(i + 1, depth + 1);
        }
    };
    if (m > 0) choose(0, 0);
    if (g.points.empty()) throw UnboundedPieceError("the halfspaces have no common point");
    // Recession cone rays within L⊥: directions where m − 1 facet planes through the origin
    // meet (m = 1: the line L⊥ itself), on the cone's side.
    std::vector<Vec> candidates;
    if (m == 1) {
        Vec b = Vec::Zero();
        for (int k = 0; k < dims && b.norm() < 0.5; ++k) {
            Vec e = Vec::Zero();
            e[k] = 1;
            b = orthogonalToL(e);
        }
        candidates.push_back(b.normalized());
    } else if (m == 2) {
        for (const Halfspace& h : hs) {
            // the direction in L⊥ orthogonal to h.normal
            Vec d = dims == 2
                        ? Vec(-h.normal.y(), h.normal.x(), 0)
                        : Vec(h.normal.cross(g.lineality.empty() ? Vec::UnitZ() : g.lineality[0]));
            d = orthogonalToL(d);
            if (d.norm() > 1e-12) candidates.push_back(d.normalized());
        }
    } else if (m == 3) {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) {
                const Vec d = hs[i].normal.cross(hs[j].normal);
                if (d.norm() > 1e-12) candidates.push_back(d.normalized());
            }
    }
    for (const Vec& d : candidates)
        for (double sign : {1.0, -1.0})
            if (inCone(sign * d) && !known(g.rays, sign * d, 1e-9, false))
                g.rays.push_back(sign * d);
    // Candidate obstacle edge directions for Type C (extra ones only add valid axes).
    if (dims == 3) {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) {
                const Vec d = hs[i].normal.cross(hs[j].normal);
                if (d.norm() > 1e-9 && !known(g.edges, d.normalized(), 1e-9, true))
                    g.edges.push_back(d.normalized());
            }
        for (const Vec& l : g.lineality)
            if (!known(g.edges, l, 1e-9, true)) g.edges.push_back(l);
    }
    return g;
}

// --- the rotation and translation of the motion as kernel expressions ---------------------
Set constant(double v) {
    return Set::constant(v);
}

std::array<SetVec, 3> rotationSets(const NomadMotion& motion) {
    std::array<SetVec, 3> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r[i][j] = constant(i == j ? 1.0 : 0.0);
    for (std::size_t idx : motion.rotations()) {
        const Set v = Set::var(motion.dimension(idx));
        const Set c = cos(v), s = sin(v);
        std::array<SetVec, 3> f;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                f[i][j] = constant(i == j ? 1.0 : 0.0);
        int a = 0, b = 1; // the plane the axis rotates (right-handed, docs/scene-format.md)
        switch (motion.dofs()[idx].axis) {
        case Axis::X:
            a = 1, b = 2;
            break;
        case Axis::Y:
            a = 2, b = 0;
            break;
        case Axis::Z:
            a = 0, b = 1;
            break;
        }
        f[a][a] = c, f[a][b] = -s, f[b][a] = s, f[b][b] = c;
        std::array<SetVec, 3> out;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                Set sum = constant(0.0);
                for (int k = 0; k < 3; ++k)
                    sum = sum + r[i][k] * f[k][j];
                out[i][j] = sum;
            }
        r = out;
    }
    return r;
}

SetVec apply(const std::array<SetVec, 3>& r, const Vec& v) {
    SetVec out;
    for (int i = 0; i < 3; ++i) {
        Set sum = constant(0.0);
        for (int j = 0; j < 3; ++j)
            if (v[j] != 0) sum = sum + r[i][j] * constant(v[j]);
        out[i] = sum;
    }
    return out;
}

Set dot(const Vec& a, const SetVec& b) {
    Set sum = constant(0.0);
    for (int i = 0; i < 3; ++i)
        if (a[i] != 0) sum = sum + constant(a[i]) * b[i];
    return sum;
}

Set dot(const SetVec& a, const SetVec& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

SetVec cross(const SetVec& a, const Vec& b) {
    return {a[1] * constant(b[2]) - a[2] * constant(b[1]),
            a[2] * constant(b[0]) - a[0] * constant(b[2]),
            a[0] * constant(b[1]) - a[1] * constant(b[0])};
}

SetVec scaled(const SetVec& a, double s) {
    return {a[0] * constant(s), a[1] * constant(s), a[2] * constant(s)};
}

SetVec translation(const NomadMotion& motion) {
    SetVec t{constant(0.0), constant(0.0), constant(0.0)};
    for (std::size_t i = 0; i < motion.dofs().size(); ++i) {
        const Dof& d = motion.dofs()[i];
        if (d.type == DofType::Translate) {
            const int a = static_cast<int>(d.axis);
            t[a] = t[a] + Set::var(motion.dimension(i));
        }
    }
    return t;
}

// Whether an expression of the DOFs is 0 at every configuration (trigonometric polynomials:
// checked at random configurations in the DOF ranges).
bool identicallyZero(const Set& s, const NomadMotion& motion) {
    if (s.isConstant()) return std::abs(s.node()->value()) < 1e-12;
    std::mt19937 rng(17);
    for (int k = 0; k < 24; ++k) {
        kernel::Point p;
        for (std::size_t i = 0; i < motion.dofs().size(); ++i) {
            const Dof& d = motion.dofs()[i];
            p.set(motion.dimension(i), std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
        }
        if (std::abs(kernel::evaluate(s, p)) > 1e-12) return false;
    }
    return true;
}

} // namespace

Set applicabilityObstacle(const UnboundedPiece& obstacle, const ConvexPiece& nomad,
                          const NomadMotion& motion, ApplicabilityCounts* counts) {
    if (nomad.isBall || nomad.vertices.empty())
        throw std::invalid_argument("applicabilityObstacle: the nomad must be a bounded polytope");
    if (obstacle.dims != motion.dims())
        throw std::invalid_argument("applicabilityObstacle: obstacle and motion dims differ");
    const Geometry g = analyse(obstacle);
    ApplicabilityCounts local;
    local.minimalFaces = g.points.size();
    local.recessionRays = g.rays.size();
    local.linealityDims = g.lineality.size();

    double size = 1 + motion.maxTranslation();
    for (const Vec& w : g.points)
        size = std::max(size, 1 + motion.maxTranslation() + w.norm());
    double nomadRadius = 0;
    for (const Vec& v : nomad.vertices)
        nomadRadius = std::max(nomadRadius, v.norm());
    const double k = 1e6 * (size + nomadRadius); // K of the header comment
    const auto r = rotationSets(motion);
    const SetVec t = translation(motion);

    // A term for direction u (unnormalised): kept as is, dropped, or cut by its condition.
    std::vector<Set> terms;
    auto addTerm = [&](const Set& term, const SetVec& u, std::size_t& counter,
                       const std::optional<Set>& extraMargin) {
        for (const Vec& l : g.lineality)
            if (!identicallyZero(dot(l, u), motion)) {
                ++local.dropped;
                return;
            }
        std::vector<Set> margins;
        for (const Vec& ray : g.rays)
            margins.push_back(-dot(ray, u)); // ≥ 0 ⇔ u on the normal cone's side of ray
        if (extraMargin) margins.push_back(*extraMargin);
        if (margins.empty()) {
            terms.push_back(term);
        } else {
            const Set s = Set::unite(margins);
            if (s.isConstant()) {
                if (s.node()->value() < 0) {
                    ++local.dropped;
                    return;
                }
                terms.push_back(term);
            } else {
                terms.push_back(term | (constant(k) * s));
            }
        }
        ++counter;
    };

    // Type B (§6.5.2): obstacle face vs the nomad's vertices, always applicable.
    for (const Halfspace& face : obstacle.halfspaces) {
        std::vector<Set> vs;
        for (const Vec& v : nomad.vertices)
            vs.push_back(typeBConstraint(face, v, motion));
        terms.push_back(exactUnion(vs));
        ++local.typeB;
    }
    // Type A (§6.5.1): nomad face a vs the minimal faces, applicable where −R a ∈ N(O).
    for (const Halfspace& face : nomad.halfspaces) {
        std::vector<Set> ws;
        for (const Vec& w : g.points)
            ws.push_back(typeAConstraint(face, w, motion));
        addTerm(exactUnion(ws), scaled(apply(r, face.normal), -1.0), local.typeA, std::nullopt);
    }
    // Type C (§6.6): u = ±(R e) × o, each sign applicable where it lies in N(O).
    if (motion.dims() == 3) {
        constexpr double eps = 1e-6; // sin of the angle below which an axis is not trusted
        for (const Vec& e : edgeDirections(nomad))
            for (const Vec& o : g.edges) {
                const SetVec u0 = cross(apply(r, e), o);
                const Set uu = dot(u0, u0);
                if (identicallyZero(uu, motion)) {
                    ++local.dropped;
                    continue;
                }
                // |u| guarded below by eps; the axis is inapplicable where |u| < eps.
                const Set norm =
                    sqrt(((uu - constant(eps * eps)) & constant(0.0)) + constant(eps * eps));
                const Set parallelMargin = uu * constant(1 / (eps * eps)) - constant(1.0);
                for (double sign : {1.0, -1.0}) {
                    const SetVec u = scaled(u0, sign);
                    std::vector<Set> ws, vs;
                    for (const Vec& w : g.points)
                        ws.push_back(-dot(w, u));
                    for (const Vec& v : nomad.vertices)
                        vs.push_back(dot(u, apply(r, v)));
                    const Set term = (dot(u, t) + exactUnion(ws) + exactUnion(vs)) / norm;
                    addTerm(term, u, local.typeC, parallelMargin);
                }
            }
    }
    if (counts) *counts = local;
    return exactIntersection(terms);
}

} // namespace orienteer::mapmakers
