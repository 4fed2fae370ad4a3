#pragma once
// Where the window's scene comes from: a file opened by File ▸ Open or the command line, turned
// into a Scene and kept as scene-file JSON so File ▸ Save scene as… can write it anywhere
// (docs/cspace.md "orienteer"). By the file's extension:
//   .cfg  — an OMPL.app problem, converted in memory as `cspace import` does
//           (mapmakers::loadOmplProblem, docs/cspace.md "cspace import");
//   .urdf — a URDF robot alone: one manipulator at the origin, no obstacles, a workspace box
//           that holds every pose (docs/cspace.md "orienteer");
//   else  — a scene file (docs/scene-format.md).
// A further kind is one more branch in openSceneSource() and one more pattern in
// sceneFileFilter(); nothing else in the window depends on the kind.
#include "orienteer/mapmakers/scene/scene.hpp"

#include <string>
#include <vector>

namespace orienteer::ui {

struct SceneSource {
    mapmakers::Scene scene;
    /// The scene as scene-file JSON; its relative mesh paths are relative to `baseDir`.
    std::string json;
    std::string baseDir;
    /// "scene file", "OMPL.app problem" or "URDF robot" (the status bar says which was opened).
    std::string kind;
    /// What the conversion and the loader noted (unused .cfg keys, mesh repairs).
    std::vector<std::string> notes;
};

/// Reads `path` as its extension says. Throws mapmakers::SceneError (scene files, meshes) or
/// mapmakers::ProblemError (a .cfg: "FILE:LINE: what"); every message names the file.
SceneSource openSceneSource(const std::string& path);

/// The file dialog's filter: every kind openSceneSource() reads.
const char* sceneFileFilter();

/// Writes the source's scene as a scene file at `path`, atomically (a staging file renamed over
/// it), mesh paths made relative to `path`'s folder. Throws mapmakers::SceneWriteError.
void saveSceneSource(const SceneSource& source, const std::string& path);

} // namespace orienteer::ui
