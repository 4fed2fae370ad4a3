// `cspace import PROBLEM.cfg -o SCENE.json` (docs/cspace.md "cspace import"): an OMPL.app
// rigid-body problem as a scene. The conversion is mapmakers::importOmplProblem
// (mapmakers/io/ompl_problem.hpp), shared with the application's File ▸ Open; this file only
// parses the arguments, checks that the scene loads and writes it atomically.
#include "orienteer/cli/cli.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/cli/cli_support.hpp"
#include "orienteer/mapmakers/io/ompl_problem.hpp"
#include "orienteer/mapmakers/io/scene_file.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <filesystem>

namespace orienteer::cli {

namespace {

namespace fs = std::filesystem;

const char* kUsage = "cspace import PROBLEM.cfg -o SCENE.json";

const char* kHelp = R"(cspace import PROBLEM.cfg -o SCENE.json

Turn an OMPL.app rigid-body problem (a .cfg file with its robot and world meshes) into a scene:
obstacle "env" is the world mesh, nomad "robot" the robot mesh moved about the mean of its
vertices (as OMPL.app does), both referenced by path relative to SCENE.json with
"decompose": "auto"; the workspace box is the problem's volume. A problem without start.z is
planar: a 2-D scene with DOFs robot.x, robot.y (the volume) and robot.theta (periodic,
[-pi, pi]). Otherwise a 3-D scene with robot.x, robot.y, robot.z, robot.yaw (about z),
robot.pitch (about y, [-pi/2, pi/2]) and robot.roll (about x): R = Rz(yaw) Ry(pitch) Rx(roll).
start becomes "initial", goal becomes "goal". The scene is loaded before it is written, so its
mesh repairs are printed; nothing is written when anything fails.

Exit status: 0 written, 2 bad input (the message names the file and line), 1 other failure.
)";

} // namespace

int runImport(const Args& rawArgs, std::ostream& out, std::ostream& err) {
    for (const auto& a : rawArgs)
        if (a == "--help" || a == "-h") {
            out << kHelp;
            return kExitOk;
        }
    Args args = rawArgs;
    for (auto& a : args)
        if (a == "-o") a = "--output";
    const ParsedArgs p = parseArgs(args, {"--output"}, {}, kUsage);
    if (p.positional.size() != 1)
        throw CliError(std::string("expected one PROBLEM.cfg (usage: ") + kUsage + ")");
    const auto output = p.get("--output");
    if (!output || output->empty())
        throw CliError(std::string("-o SCENE.json is required (usage: ") + kUsage + ")");
    const std::string cfgPath = p.positional.front();
    const std::string outDir = fs::path(*output).parent_path().string();
    ImportedProblem problem;
    try {
        problem = importOmplProblem(cfgPath, outDir);
    } catch (const ProblemError& e) {
        throw CliError(e.what());
    }
    for (const auto& line : problem.notes)
        err << "cspace import: note: " << line << "\n";

    // Loaded (as if it sat at the target) before anything is written, then written atomically.
    try {
        const Scene loaded = parseScene(problem.sceneJson, *output);
        for (const auto& note : loaded.notes)
            err << "cspace import: " << note << "\n";
    } catch (const SceneError& e) {
        throw CliError("the imported scene does not load (nothing written): " +
                       std::string(e.what()));
    }
    try {
        writeFileAtomically(*output, problem.sceneJson);
    } catch (const SceneWriteError& e) {
        err << "cspace import: " << e.what() << "\n";
        return kExitFailure;
    }
    out << "wrote " << *output << ": " << (problem.planar ? "planar SE(2)" : "SE(3)")
        << " problem '" << problem.name << "', " << problem.dofCount << " DOFs\n";
    return kExitOk;
}

} // namespace orienteer::cli
