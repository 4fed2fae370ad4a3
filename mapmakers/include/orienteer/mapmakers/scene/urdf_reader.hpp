#pragma once
// A manipulator read from a URDF robot description (docs/scene-format.md "URDF manipulators"),
// through urdfdom. The scene loader calls it for a manipulator with a "urdf" key; errors are
// SceneErrors that name the scene file, the JSON path of the "urdf" key, the URDF file and the
// URDF element.
//
// The URDF's chain becomes links of the manipulator as docs/scene-format.md defines them. URDF
// poses a child link by parent · origin(joint) · J(q), origin = Trans(xyz) Rz(yaw) Ry(pitch)
// Rx(roll) (fixed-axis roll, pitch, yaw), which is a link's O_i J_i(q_i) with next = 0. A fixed
// joint has no DOF: the child's collision geometry joins the link it is fixed to (placed by the
// fixed origins between them), and the next moving joint's origin is composed with them, so every
// solid stays where the URDF puts it. The root link (and whatever is fixed to it) becomes a first
// link of JointType::Fixed, without a DOF.
#include "orienteer/mapmakers/scene/scene.hpp"

#include <functional>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

struct UrdfOptions {
    std::string file;                     ///< the URDF file (already resolved against the scene)
    std::vector<std::string> packagePath; ///< folders that package://NAME/… resolves against
    int polygonise = 24;                  ///< Shape::sides of its cylinders and spheres
    std::string where;                    ///< "scene.json: manipulators[0].urdf" for errors
    /// Parses a shape written as scene JSON (the loader's own shape parser, so a mesh node is
    /// read exactly as in a scene file); `path` names it in errors.
    std::function<Shape(const std::string& shapeJson, const std::string& path)> parseShape;
};

/// The links of the URDF's chain, root first. Link names are joint names (a DOF is named after
/// its joint, docs/scene-format.md); the root link keeps its own name.
std::vector<Link> readUrdfLinks(const UrdfOptions& options);

/// Where a URDF file reference points: package://NAME/rest → the first DIR/NAME/rest of the
/// package path that exists; file://path and plain paths relative to the URDF's folder. Throws
/// SceneError listing every place tried.
std::string resolveUrdfReference(const std::string& reference, const UrdfOptions& options);

} // namespace orienteer::mapmakers
