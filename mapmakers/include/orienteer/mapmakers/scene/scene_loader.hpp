#pragma once
// Scene files (docs/scene-format.md) → Scene. Every error names the file, the JSON path of the
// offending value (e.g. `nomads[0].dofs[2].range`) and what was expected.
#include "orienteer/mapmakers/scene/scene.hpp"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

class SceneError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Reads and validates a scene file. Throws SceneError ("FILE: PATH: expected ...").
Scene loadScene(const std::string& path);
/// Parses scene JSON text; `sourceName` stands for the file in error messages. A scene with
/// design parameters is also checked at the ends of their ranges (every shape must be valid
/// there too).
Scene parseScene(const std::string& jsonText, const std::string& sourceName);

/// The same family with some design parameters fixed (docs/scene-format.md "Design
/// parameters", `cspace map --fix`): the shapes are re-read with those values, the parameters
/// leave Scene::parameters and the dimensions, and the content hash names the fixed values.
/// Throws SceneError for an unknown parameter or a value outside its range.
Scene designAt(const Scene& scene, const std::map<std::string, double>& fixed);
/// The concrete design at one value per Scene::parameters (in order): a scene without
/// parameters.
Scene designAt(const Scene& scene, const std::vector<double>& parameterValues);

} // namespace orienteer::mapmakers
