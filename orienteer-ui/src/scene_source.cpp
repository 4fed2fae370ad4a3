#include "orienteer/ui/scene_source.hpp"

#include "orienteer/mapmakers/io/ompl_problem.hpp"
#include "orienteer/mapmakers/io/scene_file.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;
namespace fs = std::filesystem;

namespace {

std::string extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw mm::SceneError(path + ": cannot open the scene file");
    std::ostringstream buf;
    buf << in.rdbuf();
    if (in.bad()) throw mm::SceneError(path + ": cannot read the scene file");
    return buf.str();
}

} // namespace

SceneSource openSceneSource(const std::string& path) {
    SceneSource source;
    source.baseDir = fs::path(path).parent_path().string();
    const std::string ext = extension(path);
    if (ext == ".cfg") {
        mm::ImportedProblem problem;
        source.scene = mm::loadOmplProblem(path, &problem);
        source.json = std::move(problem.sceneJson);
        source.kind = "OMPL.app problem";
        source.notes = std::move(problem.notes);
    } else {
        // (A ".urdf" branch goes here: build the manipulator scene's JSON in memory, as the
        // .cfg branch does, and parse it under the URDF's name.)
        source.json = readText(path);
        source.scene = mm::parseScene(source.json, path);
        source.scene.path = path;
        source.kind = "scene file";
    }
    source.notes.insert(source.notes.end(), source.scene.notes.begin(), source.scene.notes.end());
    return source;
}

const char* sceneFileFilter() {
    return "Scenes and problems (*.json *.cfg);;Scene files (*.json);;"
           "OMPL.app problems (*.cfg);;All files (*)";
}

void saveSceneSource(const SceneSource& source, const std::string& path) {
    const std::string dir = fs::path(path).parent_path().string();
    mm::writeFileAtomically(path, mm::rebaseMeshPaths(source.json, source.baseDir, dir));
}

} // namespace orienteer::ui
