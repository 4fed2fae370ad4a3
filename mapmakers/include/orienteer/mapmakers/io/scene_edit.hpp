#pragma once
// Edits of a scene file's obstacles as edits of its JSON text (docs/scene-format.md "Shapes";
// thesis §9.7: the designer edits the scene and watches the map follow). Every key the file has,
// design-parameter expressions included, is kept: an edit changes only the numbers it moves, so
// the edited text parses back to the edited scene and saves as it is (writeFileAtomically).
//
// Numbers that are affine expressions of design parameters stay expressions: moving one by d
// writes "(e) + d" (still affine, docs/scene-format.md "Design parameters"). Solids that have no
// coordinates to move (a mesh; a halfspace whose normal is an expression) are wrapped in a
// `transform` instead. The result is parsed by the caller (parseScene), which refuses an edit
// that makes a shape invalid (a polygon dragged into a self-intersection).
#include "orienteer/mapmakers/scene/scene.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// A corner of a hull or polygon inside an obstacle's shape tree.
struct ShapeVertex {
    /// Child indices from the obstacle's shape down to the hull / polygon node (a transform's
    /// shape is child 0, as in Shape::children).
    std::vector<std::size_t> path;
    std::size_t point = 0;                                 ///< index in the node's points
    Eigen::Vector3d world = Eigen::Vector3d::Zero();       ///< where it is, world frame
    Eigen::Matrix3d toWorld = Eigen::Matrix3d::Identity(); ///< rotation of its node's frame
};

/// Every hull and polygon corner of obstacle `obstacle` (through unions, intersections,
/// differences and transforms). Throws std::out_of_range for a bad index.
std::vector<ShapeVertex> obstacleVertices(const Scene& scene, std::size_t obstacle);

/// Scene JSON text → the same text with obstacle `obstacle`'s solid moved rigidly by `delta`
/// (world frame; z ignored in 2-D). Throws SceneWriteError when the text is not a scene's JSON.
std::string translateObstacle(const std::string& sceneJson, int dims, std::size_t obstacle,
                              const Eigen::Vector3d& delta);

/// The text with one corner moved by `delta` (world frame) — the other corners stay.
std::string moveObstacleVertex(const std::string& sceneJson, int dims, std::size_t obstacle,
                               const ShapeVertex& vertex, const Eigen::Vector3d& delta);

/// An obstacle's placement: its shape's outermost `transform` p ↦ t + R p, R = R_x(a_x) R_y(a_y)
/// R_z(a_z) (radians; in 2-D only a_z). Identity when the shape is not a transform.
struct Placement {
    Eigen::Vector3d translate = Eigen::Vector3d::Zero();
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
};

/// The obstacle's placement as the file gives it (a rotate list in another order is the same
/// rotation as x-y-z angles); nullopt when it holds design-parameter expressions.
std::optional<Placement> obstaclePlacement(const std::string& sceneJson, int dims,
                                           std::size_t obstacle);

/// The text with the obstacle's placement replaced (its outermost transform's translate and
/// rotate; a shape that is no transform is wrapped in one). Zero angles are left out.
std::string placeObstacle(const std::string& sceneJson, int dims, std::size_t obstacle,
                          const Placement& placement);

} // namespace orienteer::mapmakers
