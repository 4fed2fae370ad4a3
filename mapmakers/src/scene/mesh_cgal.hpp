#pragma once
// The exact geometry of mesh shapes, behind a header without CGAL: mesh_solid_3d.cpp (Nef
// polyhedra, convex decomposition, self-intersection) and mesh_footprint_2d.cpp (the Boolean
// union of projected triangles, then convex pieces). CGAL is heavy to compile; only those two
// translation units include it.
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace orienteer::mapmakers::mesh {

using Points = std::vector<Eigen::Vector3d>;
using Triangles = std::vector<std::array<int, 3>>;

/// Whether two faces of the surface intersect other than at shared edges and corners (exact
/// predicates).
bool selfIntersects(const Points& vertices, const Triangles& triangles);

/// Whether the closed, oriented, embedded surface bounds a convex solid: every edge convex
/// (exact orientation tests). For such a surface local convexity at each edge is global.
bool isConvexSurface(const Points& vertices, const Triangles& triangles);

/// The solid bounded by the closed, outward, embedded surface split exactly into convex pieces
/// (Nef polyhedron, convex_decomposition_3, exact kernel), each given by its corners rounded to
/// double. Pieces have disjoint interiors.
std::vector<Points> convexDecomposition3d(const Points& vertices, const Triangles& triangles);

/// The exact union of the triangles (2-D, each given counter-clockwise or not; zero-area ones
/// are left out by the caller), split into convex pieces: constrained triangulation of each
/// polygon with holes, then triangles merged across diagonals while the result stays convex.
struct Footprint {
    std::vector<Points> pieces; ///< counter-clockwise, z = 0
    std::size_t polygons = 0, holes = 0;
    double area = 0;
};
Footprint footprint(const std::vector<std::array<Eigen::Vector2d, 3>>& triangles);

} // namespace orienteer::mapmakers::mesh
