#include "orienteer/ui/scene_source.hpp"

#include "orienteer/mapmakers/io/ompl_problem.hpp"
#include "orienteer/mapmakers/io/scene_file.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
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

// A URDF robot alone, as a scene (docs/cspace.md "orienteer"): one manipulator at the origin
// named after the file, its package:// URIs resolved in the URDF's folder and the three above it
// (a ROS package keeps its URDF in NAME/urdf/), self-collision of non-adjacent links (the scene
// loader's default), no obstacles. The workspace box holds every pose: a cube whose half-width
// bounds the distance of every link's body and of the chain's end from the base.
mm::Scene urdfScene(const std::string& path, std::string& json) {
    const std::string name = fs::path(path).stem().string();
    nlohmann::ordered_json scene;
    scene["name"] = name;
    scene["description"] = "the URDF robot " + fs::path(path).filename().string() +
                           ", opened directly (no obstacles: add them in the scene file)";
    scene["workspace"] = {{"dims", 3}, {"box", {{-1, 1}, {-1, 1}, {-1, 1}}}};
    scene["obstacles"] = nlohmann::ordered_json::array();
    nlohmann::ordered_json arm;
    arm["name"] = name;
    arm["urdf"] = fs::path(path).filename().string();
    arm["base"] = {0, 0, 0};
    arm["package_path"] = {".", "..", "../..", "../../.."};
    scene["manipulators"] = nlohmann::ordered_json::array({arm});
    mm::Scene first = mm::parseScene(scene.dump(2), path);
    // Link i's frame lies within the sum of the offsets before it (its own origin and prismatic
    // travel included) of the base, and its body within `far` of that frame; the chain's end
    // within all of them.
    double reach = 0;
    for (const mm::Manipulator& m : first.manipulators) {
        double frame = 0; // bound on the distance of link i's joint from the base
        for (const mm::Link& l : m.links) {
            const Eigen::AlignedBox3d b = l.shape.bounds(3);
            double far = 0;
            if (!b.isEmpty())
                for (int c = 0; c < 8; ++c)
                    far = std::max(
                        far, b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)).norm());
            frame += l.originTranslate.norm();
            if (l.joint.type == mm::JointType::Prismatic) // J(q) = Trans(q axis), |axis| = 1
                frame += std::max(std::abs(l.joint.lo), std::abs(l.joint.hi));
            reach = std::max(reach, frame + far);
            frame += l.next.norm();
        }
        reach = std::max(reach, frame);
    }
    reach = std::max(reach, 1e-3);
    scene["workspace"]["box"] = {{-reach, reach}, {-reach, reach}, {-reach, reach}};
    json = scene.dump(2) + "\n";
    mm::Scene out = mm::parseScene(json, path);
    out.path = path;
    return out;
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
    } else if (ext == ".urdf") {
        source.scene = urdfScene(path, source.json);
        source.kind = "URDF robot";
    } else {
        source.json = readText(path);
        source.scene = mm::parseScene(source.json, path);
        source.scene.path = path;
        source.kind = "scene file";
    }
    source.notes.insert(source.notes.end(), source.scene.notes.begin(), source.scene.notes.end());
    return source;
}

const char* sceneFileFilter() {
    return "Scenes, problems and robots (*.json *.cfg *.urdf);;Scene files (*.json);;"
           "OMPL.app problems (*.cfg);;URDF robots (*.urdf);;All files (*)";
}

void saveSceneSource(const SceneSource& source, const std::string& path) {
    const std::string dir = fs::path(path).parent_path().string();
    mm::writeFileAtomically(path, mm::rebaseMeshPaths(source.json, source.baseDir, dir));
}

} // namespace orienteer::ui
