// `cspace map SCENE -o MAP [--method analytic] [--tolerance T]` (SPEC §3).
#include "orienteer/mapmakers/cli.hpp"
#include "orienteer/mapmakers/cli_commands.hpp"
#include "orienteer/mapmakers/cli_support.hpp"
#include "orienteer/mapmakers/map_file.hpp"
#include "orienteer/mapmakers/precise_map.hpp"

#include <iomanip>

namespace orienteer::mapmakers::cli {

namespace {
const char* kUsage = "cspace map SCENE -o MAP [--method analytic] [--tolerance T]";
}

int runMap(const Args& rawArgs, std::ostream& out, std::ostream& err) {
    Args args = rawArgs;
    for (auto& a : args)
        if (a == "-o") a = "--output";
    const ParsedArgs p = parseArgs(args, {"--output", "--method", "--tolerance"}, {}, kUsage);
    if (p.positional.size() != 1)
        throw CliError(std::string("expected one SCENE (usage: ") + kUsage + ")");
    const auto output = p.get("--output");
    if (!output || output->empty())
        throw CliError(std::string("-o MAP is required (usage: ") + kUsage + ")");
    const Scene scene = loadSceneArg(p.positional.front());
    std::string method = "analytic";
    if (auto m = p.get("--method"))
        method = *m;
    else if (scene.mapmaker.contains("method") && scene.mapmaker["method"].is_string())
        method = scene.mapmaker["method"].get<std::string>();
    if (method != "analytic")
        throw CliError("--method: '" + method +
                       "' is not available in this build of `cspace map` (available: analytic)");
    PreciseBuildOptions options;
    if (auto t = p.get("--tolerance")) {
        options.tolerance = numberOption("--tolerance", *t);
        if (!(options.tolerance > 0))
            throw CliError("--tolerance: expected a positive number, got " + *t);
    }
    options.progress = [&err](std::size_t done, std::size_t total) {
        err << "\rcspace map: obstacle pieces " << done << "/" << total << std::flush;
        if (done == total) err << "\n";
    };
    try {
        const PreciseMap map = PreciseMap::build(scene, options);
        map.save(*output, scene.contentHash);
        out << "wrote " << *output << ": analytic map of " << scene.dofs.size() << " DOFs, "
            << map.obstacle().flatCount() << " flats, " << map.obstacle().nodeCount()
            << " nodes, built in " << std::setprecision(3) << map.buildInfo().buildSeconds
            << " s\n";
    } catch (const PreciseMapError& e) {
        throw CliError(scene.path + ": " + e.what());
    } catch (const MapFileError& e) {
        err << "cspace map: " << e.what() << "\n";
        return kExitFailure;
    }
    return kExitOk;
}

} // namespace orienteer::mapmakers::cli
