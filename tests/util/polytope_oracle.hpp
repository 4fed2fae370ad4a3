#pragma once
// Test-side convex polytopes and a numeric separating-axis oracle, written independently of the
// symbolic construction in contact_constraint.cpp: it poses the nomad's vertices with Eigen,
// derives face normals and edge directions from the posed geometry and measures signed
// separation along each candidate axis. Used to cross-check constraint construction on pieces
// built directly (no scene file); scene-level tests use the FCL InterferenceChecker.
#include "orienteer/mapmakers/scene/convex_pieces.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace orienteer::test {

using mapmakers::ConvexPiece;
using mapmakers::Halfspace;

/// 2-D convex polygon from counter-clockwise vertices.
inline ConvexPiece polygonPiece(const std::vector<Eigen::Vector2d>& ccw) {
    ConvexPiece p;
    const std::size_t n = ccw.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d a = ccw[i], b = ccw[(i + 1) % n];
        const Eigen::Vector2d e = (b - a).normalized();
        Halfspace h;
        h.normal = Eigen::Vector3d(e.y(), -e.x(), 0); // outward for CCW
        h.offset = -h.normal.head<2>().dot(a);
        p.halfspaces.push_back(h);
        p.vertices.emplace_back(a.x(), a.y(), 0);
    }
    return p;
}

/// Axis-aligned box (2-D when lo/hi z are both 0 and dims == 2), optionally rotated about its
/// centre by `rotation` (3-D) and translated.
inline ConvexPiece boxPiece(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int dims,
                            const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
    ConvexPiece p;
    const Eigen::Vector3d c = (lo + hi) / 2;
    auto place = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(c + rotation * (v - c)); };
    for (int axis = 0; axis < dims; ++axis)
        for (int s = -1; s <= 1; s += 2) {
            Halfspace h;
            Eigen::Vector3d n = Eigen::Vector3d::Zero();
            n[axis] = s;
            h.normal = rotation * n;
            const Eigen::Vector3d onFace = s > 0 ? hi : lo;
            h.offset = -h.normal.dot(place(onFace));
            p.halfspaces.push_back(h);
        }
    if (dims == 2) {
        for (auto [x, y] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}})
            p.vertices.push_back(
                place(Eigen::Vector3d(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), 0)));
    } else {
        for (int i = 0; i < 8; ++i)
            p.vertices.push_back(place(Eigen::Vector3d(
                i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z())));
    }
    return p;
}

/// Edges of a piece as vertex pairs (vertices sharing two facets).
inline std::vector<std::pair<int, int>> pieceEdges(const ConvexPiece& p) {
    std::vector<std::pair<int, int>> edges;
    const int n = static_cast<int>(p.vertices.size());
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            int shared = 0;
            for (const auto& h : p.halfspaces)
                if (std::abs(h.eval(p.vertices[i])) < 1e-9 &&
                    std::abs(h.eval(p.vertices[j])) < 1e-9)
                    ++shared;
            if (shared >= 2) edges.emplace_back(i, j);
        }
    return edges;
}

/// Signed separation of two convex polytopes given by vertex lists (world frame), with their
/// facet normals and edges: the max over candidate axes of the gap between projections
/// (negative: minus the penetration depth).
inline double
separation(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& an,
           const std::vector<Eigen::Vector3d>& ae, const std::vector<Eigen::Vector3d>& b,
           const std::vector<Eigen::Vector3d>& bn, const std::vector<Eigen::Vector3d>& be) {
    auto gap = [&](Eigen::Vector3d u) {
        u.normalize();
        double aLo = 1e300, aHi = -1e300, bLo = 1e300, bHi = -1e300;
        for (const auto& v : a)
            aLo = std::min(aLo, u.dot(v)), aHi = std::max(aHi, u.dot(v));
        for (const auto& v : b)
            bLo = std::min(bLo, u.dot(v)), bHi = std::max(bHi, u.dot(v));
        return std::max(bLo - aHi, aLo - bHi);
    };
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& n : an)
        best = std::max(best, gap(n));
    for (const auto& n : bn)
        best = std::max(best, gap(n));
    for (const auto& e : ae)
        for (const auto& f : be) {
            const Eigen::Vector3d u = e.cross(f);
            if (u.norm() > 1e-9) best = std::max(best, gap(u));
        }
    return best;
}

/// Separation of `obstacle` (world) and `nomad` (body frame) posed by p ↦ t + R p.
inline double posedSeparation(const ConvexPiece& obstacle, const ConvexPiece& nomad,
                              const Eigen::Vector3d& t, const Eigen::Matrix3d& r) {
    std::vector<Eigen::Vector3d> nv, nn, ne, ov, on, oe;
    for (const auto& v : nomad.vertices)
        nv.push_back(t + r * v);
    for (const auto& h : nomad.halfspaces)
        nn.push_back(r * h.normal);
    for (auto [i, j] : pieceEdges(nomad))
        ne.push_back(r * (nomad.vertices[j] - nomad.vertices[i]));
    ov = obstacle.vertices;
    for (const auto& h : obstacle.halfspaces)
        on.push_back(h.normal);
    for (auto [i, j] : pieceEdges(obstacle))
        oe.push_back(obstacle.vertices[j] - obstacle.vertices[i]);
    return separation(nv, nn, ne, ov, on, oe);
}

} // namespace orienteer::test
