#include "mesh_surface.hpp"

#include <cmath>
#include <map>
#include <numbers>

namespace orienteer::mapmakers::truth {

namespace {

void finish(MeshSurface& s) {
    s.bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    s.bvh->beginModel(static_cast<int>(s.triangles.size()), static_cast<int>(s.vertices.size()));
    std::vector<fcl::Vector3d> points(s.vertices.begin(), s.vertices.end());
    std::vector<fcl::Triangle> tris;
    tris.reserve(s.triangles.size());
    for (const auto& t : s.triangles)
        tris.emplace_back(t[0], t[1], t[2]);
    s.bvh->addSubModel(points, tris);
    s.bvh->endModel();
    Eigen::AlignedBox3d box;
    for (const auto& v : s.vertices)
        box.extend(v);
    s.sphereCenter = box.center();
    for (const auto& v : s.vertices)
        s.sphereRadius = std::max(s.sphereRadius, (v - s.sphereCenter).norm());
}

} // namespace

bool MeshSurface::contains(const Eigen::Vector3d& p) const {
    if (cell) {
        for (const auto& h : cell->planes)
            if (h.eval(p) > 0) return false;
        return true;
    }
    if ((p - sphereCenter).norm() > sphereRadius) return false;
    // Van Oosterom and Strackee's solid angle of each triangle seen from p.
    double total = 0;
    for (const auto& t : triangles) {
        const Eigen::Vector3d a = vertices[t[0]] - p, b = vertices[t[1]] - p,
                              c = vertices[t[2]] - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double num = a.dot(b.cross(c));
        const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        total += 2 * std::atan2(num, den);
    }
    // |w|, so that a component oriented either way counts.
    return std::abs(total) / (4 * std::numbers::pi) >= 0.5;
}

MeshSurface meshSurface(const std::vector<Eigen::Vector3d>& vertices,
                        const std::vector<std::array<int, 3>>& triangles,
                        const std::vector<int>& componentOf, const Eigen::Isometry3d& place) {
    MeshSurface s;
    s.vertices.reserve(vertices.size());
    for (const auto& v : vertices)
        s.vertices.push_back(place * v);
    s.triangles = triangles;
    std::map<int, int> seen;
    for (std::size_t f = 0; f < triangles.size(); ++f)
        if (seen.emplace(componentOf[f], triangles[f][0]).second)
            s.representatives.push_back(triangles[f][0]);
    finish(s);
    return s;
}

MeshSurface cellSurface(const ConvexCell& cell) {
    MeshSurface s;
    s.vertices = cell.vertices;
    s.triangles = cell.triangles;
    s.representatives = {0};
    s.cell = cell;
    finish(s);
    return s;
}

} // namespace orienteer::mapmakers::truth
