#pragma once
// Writing scene files (docs/scene-format.md): atomically, and with every mesh path rebased so a
// scene saved elsewhere still finds its meshes.
#include <stdexcept>
#include <string>

namespace orienteer::mapmakers {

/// A file that cannot be written; the message names it.
class SceneWriteError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Scene JSON text whose relative paths (`mesh.file`, a manipulator's `urdf` and `package_path`)
/// are relative to `fromDir` → the same JSON
/// (pretty-printed, key order kept) with each relative path made relative to `toDir`. Absolute
/// paths stay. Throws SceneWriteError when the text is not JSON.
std::string rebaseMeshPaths(const std::string& sceneJson, const std::string& fromDir,
                            const std::string& toDir);

/// Writes `text` to a staging file beside `path` and renames it over `path`: a failure leaves
/// `path` as it was and no staging file behind. Throws SceneWriteError.
void writeFileAtomically(const std::string& path, const std::string& text);

} // namespace orienteer::mapmakers
