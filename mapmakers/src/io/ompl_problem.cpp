// OMPL.app rigid-body problems as scenes (docs/cspace.md "cspace import"). The world mesh
// becomes obstacle `env`, the robot mesh nomad `robot`, moved about the mean of its vertices as
// OMPL.app moves it (z of the shift dropped for planar problems); the volume is the workspace box
// and the translate ranges; start and goal become initial and goal. Planar (no start.z): x, y,
// theta. Spatial: x, y, z, yaw, pitch, roll with R = Rz(yaw) Ry(pitch) Rx(roll), from the
// file's axis-angle.
#include "orienteer/mapmakers/io/ompl_problem.hpp"

#include "orienteer/mapmakers/scene/mesh.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

namespace orienteer::mapmakers {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct Entry {
    std::string value;
    int line = 0;
};

// The [problem] section of an OMPL.app .cfg: key = value lines; '#' and ';' start comments.
class ProblemFile {
  public:
    explicit ProblemFile(const std::string& path) : path_(path) {
        std::ifstream in(path);
        if (!in) throw ProblemError(path + ": cannot open the problem file");
        std::string line, section;
        int n = 0;
        while (std::getline(in, line)) {
            ++n;
            const std::string t = trim(line.substr(0, line.find_first_of("#;")));
            if (t.empty()) continue;
            if (t.front() == '[') {
                if (t.back() != ']') fail(n, "expected a section header [name], got '" + t + "'");
                section = trim(t.substr(1, t.size() - 2));
                if (section == "problem") problemLine_ = n;
                continue;
            }
            const auto eq = t.find('=');
            if (eq == std::string::npos) fail(n, "expected 'key = value', got '" + t + "'");
            if (section != "problem") continue; // [benchmark], [planner]: how to plan, not what
            const std::string key = trim(t.substr(0, eq));
            if (entries_.count(key))
                fail(n, "key '" + key + "' given twice (first on line " +
                            std::to_string(entries_[key].line) + ")");
            entries_[key] = {trim(t.substr(eq + 1)), n};
        }
        if (problemLine_ == 0) throw ProblemError(path + ": no [problem] section");
    }

    bool has(const std::string& key) const { return entries_.count(key) != 0; }

    const Entry& entry(const std::string& key) {
        used_.insert(key);
        const auto it = entries_.find(key);
        if (it == entries_.end())
            throw ProblemError(path_ + ":" + std::to_string(problemLine_) +
                               ": [problem]: missing key '" + key + "'");
        return it->second;
    }

    std::string text(const std::string& key) {
        const Entry& e = entry(key);
        if (e.value.empty()) fail(e.line, key + ": expected a value");
        return e.value;
    }

    double number(const std::string& key) {
        const Entry& e = entry(key);
        std::istringstream s(e.value);
        double v = 0;
        s >> v;
        if (!s || !(s >> std::ws).eof() || !std::isfinite(v))
            fail(e.line, key + ": expected a finite number, got '" + e.value + "'");
        return v;
    }

    /// Keys of [problem] never read: told, not silently dropped.
    std::vector<std::string> unused() const {
        std::vector<std::string> out;
        for (const auto& [k, e] : entries_)
            if (!used_.count(k))
                out.push_back(path_ + ":" + std::to_string(e.line) + ": '" + k +
                              "' is not part of the scene (left out)");
        return out;
    }

    [[noreturn]] void fail(int line, const std::string& what) const {
        throw ProblemError(path_ + ":" + std::to_string(line) + ": " + what);
    }

  private:
    static std::string trim(const std::string& s) {
        const auto a = s.find_first_not_of(" \t\r");
        if (a == std::string::npos) return "";
        return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
    }
    std::string path_;
    int problemLine_ = 0;
    std::map<std::string, Entry> entries_;
    std::set<std::string> used_;
};

double wrapAngle(double a) {
    a = std::remainder(a, 2 * std::numbers::pi);
    return std::clamp(a, -std::numbers::pi, std::numbers::pi);
}

// Yaw, pitch, roll of R = Rz(yaw) Ry(pitch) Rx(roll), pitch in [−π/2, π/2].
Eigen::Vector3d yawPitchRoll(const Eigen::Matrix3d& r) {
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    if (std::abs(r(2, 0)) > 1 - 1e-12) // gimbal lock: only yaw − roll (or + roll) is defined
        return {std::atan2(-r(0, 1), r(1, 1)), pitch, 0};
    return {std::atan2(r(1, 0), r(0, 0)), pitch, std::atan2(r(2, 1), r(2, 2))};
}

ordered_json dof(const std::string& name, const char* type, const char* axis, double lo, double hi,
                 bool periodic) {
    ordered_json d = {{"name", name}, {"type", type}, {"axis", axis}, {"range", {lo, hi}}};
    if (periodic) d["periodic"] = true;
    return d;
}

// One configuration (start or goal) as DOF name → value.
ordered_json state(ProblemFile& cfg, const std::string& prefix, bool planar,
                   const std::vector<std::pair<double, double>>& box) {
    ordered_json out;
    const char* axes[] = {"x", "y", "z"};
    for (int k = 0; k < (planar ? 2 : 3); ++k) {
        const std::string key = prefix + "." + axes[k];
        const double v = cfg.number(key);
        if (v < box[k].first || v > box[k].second)
            cfg.fail(cfg.entry(key).line,
                     key + " = " + cfg.entry(key).value + " lies outside the volume [" +
                         std::to_string(box[k].first) + ", " + std::to_string(box[k].second) + "]");
        out[axes[k]] = v;
    }
    const double theta = cfg.number(prefix + ".theta");
    if (planar) {
        out["theta"] = wrapAngle(theta);
        return out;
    }
    Eigen::Vector3d axis(cfg.number(prefix + ".axis.x"), cfg.number(prefix + ".axis.y"),
                         cfg.number(prefix + ".axis.z"));
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    if (axis.norm() > 0)
        r = Eigen::AngleAxisd(theta, axis.normalized()).toRotationMatrix();
    else if (theta != 0)
        cfg.fail(cfg.entry(prefix + ".axis.x").line,
                 prefix + ".axis: a zero axis with a non-zero angle " + std::to_string(theta));
    const Eigen::Vector3d ypr = yawPitchRoll(r);
    out["yaw"] = wrapAngle(ypr[0]);
    out["pitch"] = std::clamp(ypr[1], -std::numbers::pi / 2, std::numbers::pi / 2);
    out["roll"] = wrapAngle(ypr[2]);
    return out;
}

std::string relativeTo(const fs::path& file, const fs::path& dir) {
    const fs::path rel = fs::absolute(file).lexically_normal().lexically_relative(
        fs::absolute(dir).lexically_normal());
    return rel.empty() ? fs::absolute(file).string() : rel.generic_string();
}

} // namespace

ImportedProblem importOmplProblem(const std::string& cfgPath, const std::string& sceneDir) {
    ProblemFile cfg(cfgPath);
    const fs::path cfgDir = fs::path(cfgPath).parent_path();
    const fs::path outDir = sceneDir.empty() ? fs::path(".") : fs::path(sceneDir);
    const bool planar = !cfg.has("start.z");
    const int dims = planar ? 2 : 3;

    std::vector<std::pair<double, double>> box;
    const char* axes[] = {"x", "y", "z"};
    for (int k = 0; k < dims; ++k) {
        const std::string lo = std::string("volume.min.") + axes[k];
        const std::string hi = std::string("volume.max.") + axes[k];
        box.emplace_back(cfg.number(lo), cfg.number(hi));
        if (!(box.back().first < box.back().second))
            cfg.fail(cfg.entry(hi).line, "the volume is empty along " + std::string(axes[k]) +
                                             " (expected volume.min." + axes[k] + " < " + hi + ")");
    }
    auto meshPath = [&](const std::string& key) {
        const fs::path file = cfgDir / cfg.text(key);
        if (!fs::is_regular_file(file))
            cfg.fail(cfg.entry(key).line, key + ": mesh file '" + file.string() + "' not found");
        return file;
    };
    const fs::path world = meshPath("world"), robot = meshPath("robot");
    Eigen::Vector3d centre;
    try {
        centre = vertexMean(readMeshFile(robot.string()));
    } catch (const MeshError& e) {
        cfg.fail(cfg.entry("robot").line, "robot: " + robot.string() + ": " + e.what());
    }
    if (planar) centre.z() = 0;

    ordered_json initial = state(cfg, "start", planar, box);
    ordered_json goal = state(cfg, "goal", planar, box);
    const double pi = std::numbers::pi;
    ordered_json dofs = ordered_json::array();
    for (int k = 0; k < dims; ++k)
        dofs.push_back(dof(axes[k], "translate", axes[k], box[k].first, box[k].second, false));
    if (planar) {
        dofs.push_back(dof("theta", "rotate", "z", -pi, pi, true));
    } else {
        dofs.push_back(dof("yaw", "rotate", "z", -pi, pi, true));
        dofs.push_back(dof("pitch", "rotate", "y", -pi / 2, pi / 2, false));
        dofs.push_back(dof("roll", "rotate", "x", -pi, pi, true));
    }
    ordered_json shift = ordered_json::array();
    for (int k = 0; k < dims; ++k)
        shift.push_back(-centre[k]);
    auto mesh = [&](const fs::path& file) {
        return ordered_json{{"mesh", {{"file", relativeTo(file, outDir)}, {"decompose", "auto"}}}};
    };
    ImportedProblem result;
    result.name = cfg.has("name") ? cfg.text("name") : fs::path(cfgPath).stem().string();
    result.planar = planar;
    result.dofCount = dofs.size();
    ordered_json scene;
    scene["name"] = result.name;
    scene["description"] =
        "OMPL.app problem " + fs::path(cfgPath).filename().string() + ", imported by cspace import";
    ordered_json boxJson = ordered_json::array();
    for (const auto& [lo, hi] : box)
        boxJson.push_back({lo, hi});
    scene["workspace"] = {{"dims", dims}, {"box", boxJson}};
    scene["obstacles"] = ordered_json::array({{{"name", "env"}, {"shape", mesh(world)}}});
    scene["nomads"] = ordered_json::array(
        {{{"name", "robot"},
          {"shape", {{"transform", {{"translate", shift}, {"shape", mesh(robot)}}}}},
          {"dofs", dofs},
          {"initial", initial},
          {"goal", goal}}});
    result.notes = cfg.unused();
    result.sceneJson = scene.dump(2) + "\n";
    return result;
}

Scene loadOmplProblem(const std::string& cfgPath, ImportedProblem* imported) {
    ImportedProblem problem = importOmplProblem(cfgPath, fs::path(cfgPath).parent_path().string());
    // Parsed under the .cfg's own name: relative mesh paths resolve beside it, and every
    // loader error names the problem file.
    Scene scene = parseScene(problem.sceneJson, cfgPath);
    scene.path = cfgPath;
    if (imported) *imported = std::move(problem);
    return scene;
}

} // namespace orienteer::mapmakers
