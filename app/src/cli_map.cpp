// `cspace map SCENE -o MAP [--method analytic] [--tolerance T]` (docs/cspace.md "cspace map").
#include "orienteer/cli/cli.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/cli/cli_support.hpp"
#include "orienteer/mapmakers/io/cell_tree_file.hpp"
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/kernel/cancelled.hpp"

#include "cluster/cluster.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <iomanip>

namespace orienteer::cli {

namespace {
const char* kUsage = "cspace map SCENE -o MAP [--method NAME] [--depth N] [--workspace-depth N] "
                     "[--threads N] [--split-depth N] [--tolerance T] [--fix PARAMS]";

int buildOmnimodel(const Scene& scene, const std::string& method, const ParsedArgs& p,
                   const std::string& output, std::ostream& out, std::ostream& err) {
    ProjectionOptions options;
    if (auto d = p.get("--depth"))
        options.depth = static_cast<int>(integerOption("--depth", *d, 0));
    if (auto d = p.get("--workspace-depth"))
        options.workspaceDepth = static_cast<int>(integerOption("--workspace-depth", *d, 0));
    if (auto t = p.get("--threads"))
        options.threads = static_cast<unsigned>(integerOption("--threads", *t, 1));
    if (options.depth > 30 || options.workspaceDepth > 30)
        throw CliError("--depth / --workspace-depth: expected at most 30");
    // Under mpirun only (docs/cluster.md); checked against the map's halvings by buildMap.
    int splitDepth = -1;
    if (auto s = p.get("--split-depth"))
        splitDepth =
            static_cast<int>(std::min<long long>(integerOption("--split-depth", *s, 1), 64));
    int lastPercent = -1;
    options.progress = [&err, &lastPercent](double fraction) {
        const int percent = static_cast<int>(fraction * 100);
        if (percent == lastPercent) return;
        lastPercent = percent;
        err << "\rcspace map: " << percent << "% of C-space volume" << std::flush;
        if (percent >= 100) err << "\n";
    };
    // Ctrl-C / SIGTERM: the work throws kernel::Cancelled at its next poll; nothing is written.
    const CancelOnSignal cancel;
    options.cancel = cancel.flag();
    if (cluster::ranks() > 1) {
        options.method = *projectionMethodFromName(method);
        return cluster::buildMap(scene, options, splitDepth, output, out, err);
    }
    std::unique_ptr<CellTree> map;
    try {
        map = buildOmnimodelMap(scene, method, options);
    } catch (const kernel::Cancelled&) {
        err << "\ncspace map: cancelled; nothing written\n";
        return kExitFailure;
    } catch (const std::invalid_argument& e) {
        throw CliError(scene.path + ": " + e.what());
    }
    try {
        writeCellTreeMap(output, scene, *map);
    } catch (const MapFileError& e) {
        err << "cspace map: " << e.what() << "\n";
        return kExitFailure;
    }
    out << "wrote " << output << ": " << method << " map of " << scene.dofs.size() << " DOFs, "
        << map->leafCount() << " leaves\n";
    return kExitOk;
}

} // namespace

int runMap(const Args& rawArgs, std::ostream& out, std::ostream& err) {
    Args args = rawArgs;
    for (auto& a : args)
        if (a == "-o") a = "--output";
    const ParsedArgs p = parseArgs(args,
                                   {"--output", "--method", "--tolerance", "--depth",
                                    "--workspace-depth", "--threads", "--split-depth", "--fix"},
                                   {}, kUsage);
    if (p.positional.size() != 1)
        throw CliError(std::string("expected one SCENE (usage: ") + kUsage + ")");
    const auto output = p.get("--output");
    if (!output || output->empty())
        throw CliError(std::string("-o MAP is required (usage: ") + kUsage + ")");
    Scene scene = loadSceneArg(p.positional.front());
    // docs/cspace.md: --fix maps one design; the fixed parameters are no dimension of the map.
    if (auto f = p.get("--fix")) scene = fixParametersArg(scene, *f);
    for (const auto& note : scene.notes)
        err << "cspace map: " << note << "\n";
    std::string method = "analytic";
    if (auto m = p.get("--method"))
        method = *m;
    else if (scene.mapmaker.method)
        method = *scene.mapmaker.method;
    if (isOmnimodelMethod(method)) {
        if (p.get("--tolerance")) throw CliError("--tolerance applies to the analytic method only");
        return buildOmnimodel(scene, method, p, *output, out, err);
    }
    if (method != "analytic")
        throw CliError("--method: unknown method '" + method +
                       "' (expected analytic, collDetPoint, collDetBox, collDetBSD, "
                       "isotropicBSD or L-collDetBSD)");
    for (const char* option : {"--depth", "--workspace-depth", "--threads", "--split-depth"})
        if (p.get(option))
            throw CliError(std::string(option) + " applies to the omnimodel methods only");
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
        if (scene.hasConservativeGeometry()) {
            // docs/maps.md: hulls grew some mesh, so this map is conservative, not precise.
            const std::string staging = *output + ".unmarked";
            map.save(staging, scene.contentHash);
            copyMapWithParameters(staging, *output, {{"geometry", "conservative"}});
            err << "cspace map: the map is conservative, not precise (convex hulls replace some "
                   "mesh components)\n";
        } else {
            map.save(*output, scene.contentHash);
        }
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

} // namespace orienteer::cli
