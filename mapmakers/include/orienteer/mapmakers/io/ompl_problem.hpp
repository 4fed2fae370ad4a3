#pragma once
// OMPL.app rigid-body problems (.cfg) as scenes (docs/cspace.md "cspace import"). The one
// conversion both `cspace import` and the application's File ▸ Open use: it builds the scene
// JSON in memory and writes no file. Errors name the .cfg file and line.
#include "orienteer/mapmakers/scene/scene.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// A .cfg that cannot be read or turned into a scene: "FILE:LINE: what" (or "FILE: what").
class ProblemError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The scene of an OMPL.app problem, as scene-file JSON text (docs/scene-format.md).
struct ImportedProblem {
    std::string sceneJson; ///< pretty-printed, ending in a newline
    std::string name;      ///< the problem's name (its `name` key, else the file's stem)
    bool planar = false;   ///< SE(2) (no start.z) rather than SE(3)
    std::size_t dofCount = 0;
    /// Keys of [problem] the scene has no place for, one "FILE:LINE: ..." line each.
    std::vector<std::string> notes;
};

/// Converts `cfgPath` and the meshes it names. Mesh paths in the JSON are relative to
/// `sceneDir` (where the scene file will live, or is imagined to; "" = the working directory).
/// Reads the robot mesh (for its vertex mean) but does not load the scene. Throws ProblemError.
ImportedProblem importOmplProblem(const std::string& cfgPath, const std::string& sceneDir);

/// importOmplProblem with the meshes relative to the .cfg's own folder, parsed as if the scene
/// file sat there under the .cfg's name (so mesh errors name the .cfg). Throws ProblemError or
/// SceneError (a mesh that does not load).
Scene loadOmplProblem(const std::string& cfgPath, ImportedProblem* imported = nullptr);

} // namespace orienteer::mapmakers
