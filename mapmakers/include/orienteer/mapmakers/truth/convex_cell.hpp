#pragma once
// Convex cells of the ground-truth checker (InterferenceChecker): its own geometry, built from
// the scene's shapes without the mapmakers' convex pieces, so an error there cannot hide here.
// A cell is a bounded convex polytope with non-empty interior or a ball. Points are 3-vectors; in
// a 2-D scene z = 0 throughout and a cell stands for the prism over it (docs/scene-format.md).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace orienteer::mapmakers::truth {

/// The halfspace n·p + offset ≤ 0 (n of unit length, pointing out of the solid).
struct Plane {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    double offset = 0;
    double eval(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
    /// The plane of the moved solid, for the rigid map p ↦ t p.
    Plane moved(const Eigen::Isometry3d& t) const;
};

struct ConvexCell {
    bool isBall = false;
    Eigen::Vector3d center = Eigen::Vector3d::Zero(); ///< ball
    double radius = 0;                                ///< ball
    std::vector<Plane> planes;                        ///< polytope: irredundant facets
    /// Polytope corners; in 2-D counter-clockwise without collinear corners.
    std::vector<Eigen::Vector3d> vertices;
    /// 3-D: the boundary as outward triangles (counter-clockwise seen from outside).
    std::vector<std::array<int, 3>> triangles;
    /// 3-D: the true edges (between facets of different planes) as vertex index pairs.
    std::vector<std::pair<int, int>> edges;
};

/// Convex hull in the plane z = 0: counter-clockwise, no collinear points (Andrew's monotone
/// chain). Fewer than 3 points back means the input is degenerate.
std::vector<Eigen::Vector3d> hull2d(std::vector<Eigen::Vector3d> points);

/// The convex hull of `points` as a cell (2-D: monotone chain; 3-D: qhull). nullopt when the
/// points span no area (2-D) / volume (3-D).
std::optional<ConvexCell> cellFromPoints(const std::vector<Eigen::Vector3d>& points, int dims);

/// The intersection of bounded halfspaces as a cell: every feasible intersection point of
/// `dims` planes, then their hull. The planes must bound a bounded set. nullopt when the
/// intersection has an empty interior.
std::optional<ConvexCell> cellFromPlanes(const std::vector<Plane>& planes, int dims);

/// The cell with every point within `depth` of its boundary removed (facets moved inwards, a
/// ball's radius reduced); nullopt when nothing with an interior is left.
std::optional<ConvexCell> erodedCell(const ConvexCell& cell, int dims, double depth);

/// A bounding sphere (centre, radius) of the cell.
std::pair<Eigen::Vector3d, double> boundingSphere(const ConvexCell& cell);

} // namespace orienteer::mapmakers::truth
