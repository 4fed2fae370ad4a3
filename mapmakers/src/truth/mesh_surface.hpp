#pragma once
// The ground-truth checker's own view of a 3-D mesh body: the repaired triangles themselves in
// an FCL bounding-volume hierarchy, plus a point-in-solid test by the generalised winding number
// (docs/maps.md "Ground truth"). It never sees the mapmakers' convex pieces of the mesh. Two
// surfaces that do not cross can still overlap as solids when one holds the other, so each
// connected component keeps one of its vertices to test for containment.
#include "orienteer/mapmakers/truth/convex_cell.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <array>
#include <memory>
#include <vector>

namespace orienteer::mapmakers::truth {

struct MeshSurface {
    std::vector<Eigen::Vector3d> vertices; ///< in the body's frame
    std::vector<std::array<int, 3>> triangles;
    std::vector<int> representatives; ///< one vertex of each connected component
    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
    Eigen::Vector3d sphereCenter = Eigen::Vector3d::Zero();
    double sphereRadius = 0;
    /// A convex cell's surface: point-in-solid by its planes instead of the winding number.
    std::optional<ConvexCell> cell;

    /// Whether p (in the body's frame) lies inside the solid: for a cell its planes, for a mesh a
    /// winding number of at least one half (1 inside a closed outward surface, 0 outside).
    bool contains(const Eigen::Vector3d& p) const;
};

/// A mesh's triangles placed by `place` into the body's frame; `componentOf` per triangle.
MeshSurface meshSurface(const std::vector<Eigen::Vector3d>& vertices,
                        const std::vector<std::array<int, 3>>& triangles,
                        const std::vector<int>& componentOf, const Eigen::Isometry3d& place);

/// A 3-D polytope cell's boundary triangles as a surface.
MeshSurface cellSurface(const ConvexCell& cell);

} // namespace orienteer::mapmakers::truth
