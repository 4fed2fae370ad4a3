#include "orienteer/mapmakers/scene/convex_pieces.hpp"

#include "orienteer/mapmakers/scene/geometry_2d.hpp"
#include "orienteer/mapmakers/scene/mesh.hpp"
#include "orienteer/mapmakers/scene/polygonise.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace orienteer::mapmakers {

bool ConvexPiece::contains(const Eigen::Vector3d& p, double tol) const {
    if (isBall) return (p - center).norm() <= radius + tol;
    for (const auto& h : halfspaces)
        if (h.eval(p) > tol) return false;
    return true;
}

namespace {

void halfspacesFrom2dHull(ConvexPiece& piece) {
    piece.halfspaces.clear();
    const std::size_t n = piece.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d& a = piece.vertices[i];
        const Eigen::Vector3d e = piece.vertices[(i + 1) % n] - a;
        Eigen::Vector3d normal(e.y(), -e.x(), 0);
        normal.normalize();
        piece.halfspaces.push_back({normal, -normal.dot(a)});
    }
}

FILE* devNull() {
    static FILE* f = std::fopen("/dev/null", "w");
    return f;
}

// 3-D hull through qhull (reentrant libqhull_r; "Qt" triangulates the facets). Returns false for
// degenerate (flat) input.
bool qhull3d(const std::vector<Eigen::Vector3d>& points, ConvexPiece& piece) {
    if (points.size() < 4) return false;
    std::vector<coordT> coords;
    coords.reserve(points.size() * 3);
    for (const auto& p : points)
        coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    qhT qhStruct;
    qhT* qh = &qhStruct;
    qh_zero(qh, devNull());
    char options[] = "qhull Qt";
    const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                  options, nullptr, devNull());
    bool ok = code == 0;
    if (ok) {
        std::vector<int> remap(points.size(), -1);
        piece.vertices.clear();
        piece.triangles.clear();
        piece.halfspaces.clear();
        vertexT* vertex;
        FORALLvertices {
            const int id = qh_pointid(qh, vertex->point);
            remap[id] = static_cast<int>(piece.vertices.size());
            piece.vertices.push_back(points[id]);
        }
        facetT* facet;
        FORALLfacets {
            const Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
            const double off = facet->offset;
            bool dup = false;
            for (const auto& h : piece.halfspaces)
                dup = dup || ((h.normal - n).norm() < 1e-12 && std::abs(h.offset - off) < 1e-12);
            if (!dup) piece.halfspaces.push_back({n, off});
            std::array<int, 3> tri{};
            int k = 0;
            vertexT** vertexp;
            FOREACHvertex_(facet->vertices) {
                if (k < 3) tri[k] = remap[qh_pointid(qh, vertex->point)];
                ++k;
            }
            if (k != 3) continue;
            const Eigen::Vector3d& a = piece.vertices[tri[0]];
            const Eigen::Vector3d& b = piece.vertices[tri[1]];
            const Eigen::Vector3d& c = piece.vertices[tri[2]];
            if ((b - a).cross(c - a).dot(n) < 0) std::swap(tri[1], tri[2]);
            piece.triangles.push_back(tri);
        }
        ok = piece.vertices.size() >= 4 && piece.halfspaces.size() >= 4;
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    return ok;
}

// A piece under construction: a ball, or an intersection of halfspaces (bounded, or made so by
// the clip box later).
struct Raw {
    bool isBall = false;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0;
    std::vector<Halfspace> hs;
};

Halfspace transformed(const Halfspace& h, const Eigen::Isometry3d& t) {
    const Eigen::Vector3d n = t.linear() * h.normal;
    return {n, h.offset - n.dot(t.translation())};
}

std::vector<Halfspace> boxHalfspaces(const Eigen::AlignedBox3d& box, int dims) {
    std::vector<Halfspace> hs;
    for (int k = 0; k < dims; ++k) {
        hs.push_back({Eigen::Vector3d::Unit(k), -box.max()[k]});
        hs.push_back({-Eigen::Vector3d::Unit(k), box.min()[k]});
    }
    return hs;
}

std::vector<Eigen::Vector3d> shifted(std::vector<Eigen::Vector3d> pts, const Shape& s) {
    for (auto& p : pts)
        p += s.center;
    return pts;
}

class Builder {
  public:
    Builder(int dims, const Eigen::AlignedBox3d& clip) : dims_(dims), clip_(clip) {}

    std::vector<Raw> build(const Shape& s, const Eigen::Isometry3d& t) const {
        switch (s.kind) {
        case Shape::Kind::Hull:
            return {fromPoints(s.points, t)};
        case Shape::Kind::Box: {
            std::vector<Eigen::Vector3d> corners;
            const Eigen::AlignedBox3d b(s.lo, s.hi);
            for (int c = 0; c < (dims_ == 2 ? 4 : 8); ++c)
                corners.push_back(b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
            return {fromPoints(corners, t)};
        }
        case Shape::Kind::Polygon: {
            std::vector<Raw> out;
            for (const auto& piece : convexDecomposition(s.points))
                out.push_back(fromPoints(piece, t));
            return out;
        }
        case Shape::Kind::Halfspace: {
            Raw r;
            r.hs.push_back(transformed({s.normal, s.offset}, t));
            return {r};
        }
        case Shape::Kind::Ball: {
            if (s.sides > 0)
                return {fromPoints(shifted(circumscribedSphere(s.radius, s.sides), s), t)};
            Raw r;
            r.isBall = true;
            r.center = t * s.center;
            r.radius = s.radius;
            return {r};
        }
        case Shape::Kind::Cylinder:
            // Only its circumscribed prism has a convex-piece form (polygonise.hpp).
            if (s.sides == 0)
                throw PieceError("a cylinder has no convex-piece form without a polygonisation");
            return {fromPoints(shifted(circumscribedCylinder(s.radius, s.length, s.sides), s), t)};
        case Shape::Kind::Union: {
            std::vector<Raw> out;
            for (const auto& c : s.children) {
                auto pieces = build(c, t);
                out.insert(out.end(), pieces.begin(), pieces.end());
            }
            return out;
        }
        case Shape::Kind::Intersection: {
            std::vector<Raw> acc = build(s.children.front(), t);
            for (std::size_t i = 1; i < s.children.size(); ++i) {
                const std::vector<Raw> other = build(s.children[i], t);
                std::vector<Raw> next;
                for (const auto& a : acc)
                    for (const auto& b : other) {
                        if (a.isBall || b.isBall)
                            throw PieceError("the intersection of a ball with another shape has "
                                             "no convex-piece form");
                        Raw m = a;
                        m.hs.insert(m.hs.end(), b.hs.begin(), b.hs.end());
                        if (nonEmpty(m)) next.push_back(std::move(m));
                    }
                acc = std::move(next);
            }
            return acc;
        }
        case Shape::Kind::Difference: {
            std::vector<Raw> acc = build(s.children[0], t);
            const std::vector<Raw> cut = build(s.children[1], t);
            for (const auto& b : cut) {
                std::vector<Raw> next;
                for (const auto& a : acc) {
                    if (a.isBall || b.isBall)
                        throw PieceError("a difference involving a ball has no convex-piece form");
                    // A − B = ∪_k (A ∩ h_1 ∩ … ∩ h_(k−1) ∩ !h_k) for B = h_1 ∩ … ∩ h_m; the pieces
                    // have disjoint interiors.
                    Raw prefix = a;
                    for (const auto& h : b.hs) {
                        Raw piece = prefix;
                        piece.hs.push_back({-h.normal, -h.offset});
                        if (nonEmpty(piece)) next.push_back(std::move(piece));
                        prefix.hs.push_back(h);
                        if (!nonEmpty(prefix)) break;
                    }
                }
                acc = std::move(next);
            }
            return acc;
        }
        case Shape::Kind::Transform:
            return build(s.children.front(), t * s.transform());
        case Shape::Kind::Mesh: { // decomposed by the loader (scene/mesh.hpp)
            std::vector<Raw> out;
            for (const auto& piece : s.mesh->pieces)
                out.push_back(fromPoints(piece, t));
            return out;
        }
        }
        return {};
    }

    bool nonEmpty(const Raw& r) const {
        ConvexPiece p;
        p.halfspaces = r.hs;
        const auto clip = boxHalfspaces(clip_, dims_);
        p.halfspaces.insert(p.halfspaces.end(), clip.begin(), clip.end());
        return finishPolytope(p, dims_);
    }

  private:
    Raw fromPoints(const std::vector<Eigen::Vector3d>& pts, const Eigen::Isometry3d& t) const {
        std::vector<Eigen::Vector3d> moved;
        for (const auto& p : pts)
            moved.push_back(t * p);
        const ConvexPiece piece = hullPiece(moved, dims_);
        Raw r;
        r.hs = piece.halfspaces;
        return r;
    }

    int dims_;
    Eigen::AlignedBox3d clip_;
};

} // namespace

ConvexPiece hullPiece(const std::vector<Eigen::Vector3d>& points, int dims) {
    ConvexPiece piece;
    if (dims == 2) {
        piece.vertices = convexHull2d(points);
        if (piece.vertices.size() < 3) throw PieceError("degenerate hull (collinear points)");
        halfspacesFrom2dHull(piece);
        return piece;
    }
    if (!qhull3d(points, piece)) throw PieceError("degenerate hull (coplanar points)");
    return piece;
}

bool finishPolytope(ConvexPiece& piece, int dims) {
    const auto& hs = piece.halfspaces;
    double scale = 1;
    for (const auto& h : hs)
        scale = std::max(scale, std::abs(h.offset));
    const double tol = 1e-10 * scale;
    auto feasible = [&](const Eigen::Vector3d& p) {
        for (const auto& h : hs)
            if (h.eval(p) > tol) return false;
        return true;
    };
    std::vector<Eigen::Vector3d> pts;
    const std::size_t n = hs.size();
    if (dims == 2) {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) {
                Eigen::Matrix2d m;
                m << hs[i].normal.x(), hs[i].normal.y(), hs[j].normal.x(), hs[j].normal.y();
                if (std::abs(m.determinant()) < 1e-12) continue;
                const Eigen::Vector2d p =
                    m.inverse() * Eigen::Vector2d(-hs[i].offset, -hs[j].offset);
                const Eigen::Vector3d q(p.x(), p.y(), 0);
                if (feasible(q)) pts.push_back(q);
            }
        ConvexPiece out;
        out.vertices = convexHull2d(pts);
        if (out.vertices.size() < 3) return false;
        if (std::abs(signedArea2(out.vertices)) <= 1e-18 * scale * scale) return false;
        halfspacesFrom2dHull(out);
        piece = std::move(out);
        return true;
    }
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
            for (std::size_t k = j + 1; k < n; ++k) {
                Eigen::Matrix3d m;
                m.row(0) = hs[i].normal.transpose();
                m.row(1) = hs[j].normal.transpose();
                m.row(2) = hs[k].normal.transpose();
                if (std::abs(m.determinant()) < 1e-12) continue;
                const Eigen::Vector3d p =
                    m.inverse() * Eigen::Vector3d(-hs[i].offset, -hs[j].offset, -hs[k].offset);
                if (feasible(p)) pts.push_back(p);
            }
    // Merge near-duplicate vertices (several planes through one corner).
    std::vector<Eigen::Vector3d> unique;
    for (const auto& p : pts) {
        bool dup = false;
        for (const auto& u : unique)
            dup = dup || (p - u).norm() <= 10 * tol;
        if (!dup) unique.push_back(p);
    }
    ConvexPiece out;
    if (!qhull3d(unique, out)) return false;
    piece = std::move(out);
    return true;
}

std::vector<ConvexPiece> convexPieces(const Shape& shape, int dims,
                                      const Eigen::AlignedBox3d* clip) {
    Eigen::AlignedBox3d box;
    if (clip) {
        box = *clip;
    } else {
        if (!shape.isBounded(dims)) throw PieceError("unbounded shape without a clip box");
        box = shape.bounds(dims);
        const double pad = 1 + (box.isEmpty() ? 1e3 : 10 * box.sizes().maxCoeff());
        if (box.isEmpty())
            box = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
        box.min().array() -= pad;
        box.max().array() += pad;
    }
    if (dims == 2) box.min().z() = box.max().z() = 0;
    const Builder builder(dims, box);
    const auto raws = builder.build(shape, Eigen::Isometry3d::Identity());
    std::vector<ConvexPiece> out;
    const auto clipHs = boxHalfspaces(box, dims);
    for (const auto& r : raws) {
        ConvexPiece p;
        if (r.isBall) {
            p.isBall = true;
            p.center = r.center;
            p.radius = r.radius;
            out.push_back(std::move(p));
            continue;
        }
        p.halfspaces = r.hs;
        if (clip)
            p.halfspaces.insert(p.halfspaces.end(), clipHs.begin(), clipHs.end());
        else {
            // Unclipped: the clip box only bounds pieces of bounded shapes; keep it out unless
            // needed.
            bool bounded = true;
            Shape probe;
            probe.kind = Shape::Kind::Intersection;
            for (const auto& h : r.hs) {
                Shape c;
                c.kind = Shape::Kind::Halfspace;
                c.normal = h.normal;
                c.offset = h.offset;
                probe.children.push_back(c);
            }
            bounded = probe.isBounded(dims);
            if (!bounded) p.halfspaces.insert(p.halfspaces.end(), clipHs.begin(), clipHs.end());
        }
        if (finishPolytope(p, dims)) out.push_back(std::move(p));
    }
    return out;
}

std::vector<ConvexPiece> obstaclePieces(const Scene& scene, std::size_t obstacle) {
    Eigen::AlignedBox3d box(scene.boxLo, scene.boxHi);
    return convexPieces(scene.obstacles.at(obstacle).shape, scene.dims, &box);
}

std::vector<ConvexPiece> movingPieces(const Scene& scene, const MovingRef& ref) {
    return convexPieces(scene.movingShape(ref), scene.dims, nullptr);
}

} // namespace orienteer::mapmakers
