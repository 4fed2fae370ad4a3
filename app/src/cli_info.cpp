// `cspace info SCENE` (docs/cspace.md "cspace info"): what a scene holds and the C-space it spans.
#include "orienteer/cli/cli.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/cli/cli_support.hpp"
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace orienteer::cli {

namespace {

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string pieces(const Shape& shape, int dims, const Eigen::AlignedBox3d* clip) {
    std::string kind = Shape::kindName(shape.kind);
    try {
        const auto p = convexPieces(shape, dims, clip);
        std::size_t balls = 0;
        for (const auto& piece : p)
            balls += piece.isBall;
        std::string s = kind + ", " + std::to_string(p.size()) +
                        (p.size() == 1 ? " convex piece" : " convex pieces");
        if (balls) s += " (" + std::to_string(balls) + " curved)";
        return s;
    } catch (const PieceError& e) {
        return kind + ", curved (no convex-piece form: " + e.what() + ")";
    }
}

const char* dofTypeName(DofType t) {
    return t == DofType::Translate ? "translate" : t == DofType::Rotate ? "rotate" : "parameter";
}

// True when the file parses as a JSON object with a "workspace" key, i.e. it means to be a scene.
bool looksLikeScene(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return true; // let the loader report it
    const auto j = nlohmann::json::parse(in, nullptr, false);
    return !j.is_discarded() && j.is_object() && j.contains("workspace");
}

} // namespace

int runInfo(const Args& args, std::ostream& out, std::ostream&) {
    const ParsedArgs p = parseArgs(args, {}, {}, "cspace info SCENE|MAP");
    if (p.positional.size() != 1)
        throw CliError("expected one SCENE or MAP (usage: cspace info SCENE|MAP)");
    const std::string& path = p.positional.front();
    Scene scene;
    try {
        scene = loadScene(path);
    } catch (const SceneError& e) {
        if (!looksLikeScene(path)) {
            // Not meant as a scene: describe it as a map file, or say it is neither.
            std::vector<std::string> lines;
            try {
                lines = describeMap(path);
            } catch (const MapFileError& m) {
                throw CliError(path +
                               ": not a scene file (a JSON object with a \"workspace\") "
                               "nor a readable map file: " +
                               m.what());
            }
            for (const auto& line : lines)
                out << line << "\n";
            return kExitOk;
        }
        throw CliError(e.what());
    }
    const char* axes = "xyz";
    out << "scene: " << scene.name << "\n";
    out << "file: " << scene.path << "\n";
    out << "content hash: " << scene.contentHash << "\n";
    out << "workspace: " << scene.dims << "-D, box";
    for (int k = 0; k < scene.dims; ++k)
        out << " " << axes[k] << " [" << num(scene.boxLo[k]) << ", " << num(scene.boxHi[k]) << "]";
    out << "\n";
    const Eigen::AlignedBox3d box(scene.boxLo, scene.boxHi);
    out << "obstacles: " << scene.obstacles.size() << "\n";
    for (const auto& o : scene.obstacles)
        out << "  " << o.name << ": " << pieces(o.shape, scene.dims, &box) << "\n";
    out << "nomads: " << scene.nomads.size() << "\n";
    for (const auto& n : scene.nomads)
        out << "  " << n.name << ": " << pieces(n.shape, scene.dims, nullptr) << ", "
            << n.dofs.size() << " DOFs\n";
    out << "manipulators: " << scene.manipulators.size() << "\n";
    for (const auto& m : scene.manipulators) {
        const char* sc = m.selfCollision == SelfCollision::All    ? "all"
                         : m.selfCollision == SelfCollision::None ? "none"
                                                                  : "non_adjacent";
        out << "  " << m.name << ": " << m.links.size() << " links, self_collision " << sc << "\n";
        if (!m.urdf.empty()) out << "    read from URDF " << m.urdf << "\n";
        bool round = false;
        for (const auto& l : m.links) {
            round = round || l.shape.hasRoundSolid();
            out << "    " << m.name << "." << l.name << ": "
                << pieces(l.shape, scene.dims, nullptr);
            if (l.joint.type == JointType::Fixed) {
                out << ", fixed to the base (no DOF)";
            } else {
                out << ", "
                    << (l.joint.type == JointType::Prismatic ? "prismatic joint along "
                        : l.joint.continuous                 ? "continuous joint about "
                                                             : "revolute joint about ")
                    << l.joint.axisLabel();
            }
            if (l.hasOrigin()) out << ", with a fixed origin";
            out << "\n";
        }
        // docs/scene-format.md: say that the analytic map of such an arm is conservative.
        if (round && m.polygonise > 0)
            out << "    analytic: cylinders and spheres polygonised with " << m.polygonise
                << " sides (circumscribed: an analytic map is conservative, not precise)\n";
    }
    out << "C-space dimension: " << scene.dimension() << "\n";
    out << "DOFs:\n";
    for (std::size_t i = 0; i < scene.dofs.size(); ++i) {
        const Dof& d = scene.dofs[i];
        out << "  " << d.fullName << " " << dofTypeName(d.type);
        if (d.type != DofType::Parameter) out << " " << axisName(d.axis);
        out << " [" << num(d.lo) << ", " << num(d.hi) << "]" << (d.periodic ? " periodic" : "");
        if (d.type == DofType::Parameter)
            out << " value " << num(scene.parameters[i - scene.firstParameter()].value);
        out << "\n";
    }
    for (const auto& [name, value] : scene.fixedParameters)
        out << "  param." << name << " fixed at " << num(value) << "\n";
    if (scene.hasGoal()) {
        const auto goal = scene.goalValues();
        out << "goal:";
        for (std::size_t i = 0; i < goal.size(); ++i)
            out << (i ? "," : " ") << scene.dofs[i].fullName << "=" << num(goal[i]);
        out << "\n";
    }
    out << "mapmaker: " << scene.mapmaker.json << "\n";
    if (!scene.notes.empty()) {
        out << "meshes:\n";
        for (const auto& note : scene.notes)
            out << "  " << note << "\n";
        out << "geometry: "
            << (scene.hasConservativeGeometry()
                    ? "conservative, not precise (convex hulls replace some mesh components)"
                    : "precise (every mesh split exactly into convex pieces)")
            << "\n";
    }
    return kExitOk;
}

} // namespace orienteer::cli
