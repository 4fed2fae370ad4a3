#pragma once
// A body's shape as parsed from a scene file (docs/scene-format.md "Shapes"): a validated tree,
// kept in the body's own frame. Points are stored as 3-vectors; in a 2-D scene every z is 0 (and
// every normal has z = 0), so 2-D and 3-D code share one representation.
#include "orienteer/kernel/axis.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

struct MeshData; // scene/mesh.hpp

using kernel::Axis; // one definition for scenes and the kernel's sweeps (kernel/axis.hpp)

/// Unit vector of an axis.
Eigen::Vector3d axisVector(Axis axis);
/// "x", "y" or "z".
const char* axisName(Axis axis);
/// The right-handed rotation by `angle` about `axis` (counter-clockwise seen from +axis).
Eigen::Matrix3d axisRotation(Axis axis, double angle);

struct Shape {
    enum class Kind {
        Hull,
        Box,
        Polygon,
        Halfspace,
        Ball,
        Cylinder,
        Union,
        Intersection,
        Difference,
        Transform,
        Mesh
    };
    Kind kind = Kind::Box;

    /// Hull: the points (≥ dims+1, affinely spanning); Polygon: the vertices in file order
    /// (simple, ≥ 3, either winding; z = 0).
    std::vector<Eigen::Vector3d> points;
    /// Box: lo ≤ hi per axis; in 2-D lo.z() = hi.z() = 0.
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    /// Halfspace n·p + offset ≤ 0 with n of unit length (the file's normal is normalised and its
    /// offset scaled with it).
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    double offset = 0;
    /// Ball: centre and radius > 0. Cylinder (3-D only, from URDF collision geometry): the
    /// solid x² + y² ≤ radius², |z| ≤ length / 2 about its frame's origin (URDF's convention).
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0;
    double length = 0; ///< Cylinder
    /// Ball and cylinder: the number of sides of the circumscribed polytope that stands for the
    /// solid in the analytic mapmaker (a URDF manipulator's "polygonise"); 0 = none, the
    /// analytic mapmaker refuses the solid (every ball of a JSON scene).
    int sides = 0;
    /// Union / Intersection: ≥ 1 children; Difference: exactly 2 (a minus b); Transform: 1.
    std::vector<Shape> children;
    /// Transform: p ↦ translate + R p, R the product of `rotate` in listed order (angles in
    /// radians).
    Eigen::Vector3d translate = Eigen::Vector3d::Zero();
    std::vector<kernel::AxisRotation<double>> rotate;
    /// Mesh: the file read, repaired and decomposed once per load (scene/mesh.hpp), shared by
    /// every shape that names the same file with the same scale and decompose mode.
    std::shared_ptr<const MeshData> mesh;

    /// Transform only: the rigid map of this node.
    Eigen::Isometry3d transform() const;

    /// True when the shape's solid is bounded (halfspaces only occur bounded by intersections).
    /// `dims` is 2 or 3; in 2-D only x and y count.
    bool isBounded(int dims) const;
    /// True when a curved solid the precise mapmaker cannot take occurs in the tree: a ball or
    /// cylinder without `sides` (the precise mapmaker maps polytopes only; polygonised solids
    /// reach it as their circumscribed polytopes, convex_pieces.hpp).
    bool isCurved() const;
    /// True when some mesh in the tree was replaced in part by convex hulls, so that the pieces
    /// hold more than the mesh (docs/scene-format.md "Meshes").
    bool hasConservativeMesh() const;
    /// True when any ball or cylinder occurs, polygonised or not (a precise map of it is then
    /// conservative rather than exact).
    bool hasRoundSolid() const;
    /// Axis-aligned bounding box in the shape's frame; only meaningful when isBounded().
    Eigen::AlignedBox3d bounds(int dims) const;

    static const char* kindName(Kind kind);
};

} // namespace orienteer::mapmakers
