#pragma once
// Scene files (docs/scene-format.md) → Scene. Every error names the file, the JSON path of the
// offending value (e.g. `nomads[0].dofs[2].range`) and what was expected.
#include "orienteer/mapmakers/scene/scene.hpp"

#include <stdexcept>
#include <string>

namespace orienteer::mapmakers {

class SceneError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Reads and validates a scene file. Throws SceneError ("FILE: PATH: expected ...").
Scene loadScene(const std::string& path);
/// Parses scene JSON text; `sourceName` stands for the file in error messages.
Scene parseScene(const std::string& jsonText, const std::string& sourceName);

} // namespace orienteer::mapmakers
