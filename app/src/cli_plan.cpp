// `cspace plan MAP --from CONFIG --to CONFIG [-o PATH.csv] [--planner cells] [--time-limit S]
// [--seed N] [--max-depth D] [--free PARAMS]` (docs/cspace.md "cspace plan"): a path over a
// cell-tree or precise map whose every segment the map traces safe, or a proof that none exists
// (exit 3), or undecided (exit 4). Design parameters keep FROM's value unless --free names them.
#include "orienteer/cli/cli.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/cli/cli_support.hpp"
#include "orienteer/mapmakers/io/path_csv.hpp"
#include "orienteer/mapmakers/io/scene_file.hpp"
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/kernel/cancelled.hpp"

#include "cli_map_support.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace orienteer::cli {

namespace {
const char* kUsage = "cspace plan MAP --from CONFIG --to CONFIG [-o PATH.csv] [--planner NAME] "
                     "[--time-limit S] [--seed N] [--max-depth D] [--free PARAMS]";
} // namespace

int runPlan(const Args& rawArgs, std::ostream& out, std::ostream& err) {
    Args args = rawArgs;
    for (auto& a : args)
        if (a == "-o") a = "--output";
    const ParsedArgs p = parseArgs(args,
                                   {"--from", "--to", "--output", "--planner", "--time-limit",
                                    "--seed", "--max-depth", "--free"},
                                   {}, kUsage);
    if (p.positional.size() != 1)
        throw CliError(std::string("expected one MAP (usage: ") + kUsage + ")");
    if (!p.has("--from") || !p.has("--to"))
        throw CliError(std::string("--from and --to are required (usage: ") + kUsage + ")");
    if (auto o = p.get("--output"); o && o->empty()) throw CliError("-o: expected a file name");
    const std::string planner = p.get("--planner").value_or("cells");
    const std::vector<std::string> ompl = omplPlannerNames();
    if (planner != "cells" && std::find(ompl.begin(), ompl.end(), planner) == ompl.end()) {
        std::string known = "'cells', the search over the map's cells";
        for (const std::string& n : ompl)
            known += ", '" + n + "'";
        throw CliError("--planner: unknown planner '" + planner + "' (this build has " + known +
                       (ompl.empty() ? "; the OMPL planners are not built in)" : ", OMPL's)"));
    }
    PlanOptions options;
    if (auto t = p.get("--time-limit")) {
        options.timeLimit = numberOption("--time-limit", *t);
        if (!(options.timeLimit > 0))
            throw CliError("--time-limit: expected a positive number of seconds, got " + *t);
    }
    if (auto s = p.get("--seed"))
        options.seed = static_cast<std::uint64_t>(integerOption("--seed", *s, 0));

    const std::string& mapPath = p.positional.front();
    const LoadedMap m = loadMapArg(mapPath);
    const auto* tree = dynamic_cast<const CellTree*>(m.map.get());
    const auto* precise = dynamic_cast<const PreciseMap*>(m.map.get());
    if (!tree && !precise)
        throw CliError(mapPath + ": plan works on cell-tree and analytic maps, not on " +
                       m.map->method() + " maps");
    if (auto d = p.get("--max-depth")) {
        if (planner != "cells")
            throw CliError("--max-depth: only with --planner cells (OMPL's planners do not "
                           "divide the map)");
        if (!precise)
            throw CliError("--max-depth: only for analytic maps (a cell-tree map has its own "
                           "cells; map it deeper instead)");
        const long long depth = integerOption("--max-depth", *d, 1);
        if (depth > 30) throw CliError("--max-depth: expected 1 to 30, got " + *d);
        options.maxDepth = static_cast<int>(depth);
    }
    // docs/cspace.md "cspace plan": the design parameters the path may change.
    if (auto f = p.get("--free")) {
        std::istringstream in(*f);
        for (std::string name; std::getline(in, name, ',');) {
            const auto b = name.find_first_not_of(" \t"), e = name.find_last_not_of(" \t");
            name = b == std::string::npos ? "" : name.substr(b, e - b + 1);
            std::size_t k = 0;
            try {
                k = m.dofScene.dofIndex(name);
            } catch (const ConfigError& e) {
                throw CliError("--free: " + std::string(e.what()));
            }
            const Dof& d = m.dofScene.dofs[k];
            if (d.type != DofType::Parameter)
                throw CliError("--free: " + d.fullName +
                               " is a DOF, not a design parameter (a plan moves every DOF; "
                               "--free names the parameters it may change too)");
            options.free.push_back(d.fullName);
        }
    }
    const Configuration from = parseConfigArg(m.dofScene, *p.get("--from"), "--from");
    const Configuration to = parseConfigArg(m.dofScene, *p.get("--to"), "--to");

    // Ctrl-C / SIGTERM: the work throws kernel::Cancelled at its next poll; nothing is written.
    const CancelOnSignal cancel;
    options.cancel = cancel.flag();

    PlanResult r;
    try {
        if (planner != "cells")
            r = planWithOmpl(*m.map, m.header.dofs, from.values, to.values, planner, options);
        else
            r = planOnMap(*m.map, m.header.dofs, from.values, to.values, options);
    } catch (const PlanInputError& e) {
        const bool start = e.end == PlanInputError::End::Start;
        throw CliError(std::string(start ? "--from \"" : "--to \"") +
                       *p.get(start ? "--from" : "--to") + "\": " + e.what());
    } catch (const kernel::Cancelled&) {
        err << "cspace plan: cancelled; nothing written\n";
        return kExitFailure;
    }
    if (planner != "cells")
        err << "cspace plan: OMPL's " << planner << ", every motion checked by the map's exact "
            << "trace\n";
    else if (precise)
        err << "cspace plan: searched " << r.cellsSearched << " cells in " << r.searches
            << (r.searches == 1 ? " search" : " searches") << " of an interval division of "
            << r.cellsInMap << " cells\n";
    else
        err << "cspace plan: searched " << r.cellsSearched << " of " << r.cellsInMap << " cells\n";
    if (r.status == PlanStatus::NoPath) {
        out << "no path: " << r.why << "\n";
        return kExitNoPath;
    }
    if (r.status == PlanStatus::Undecided) {
        out << "undecided: " << r.why;
        // (OMPL's results cross no cells.)
        if (precise && r.contactCellsOnRoute > 0) {
            out << "; a deeper division may decide: --max-depth "
                << std::min(30, options.maxDepth + 2);
        } else if (r.contactCellsOnRoute > 0) {
            // Two levels below the finer of the map's depth and the contact cells' own (merged
            // contact cells can be coarser than the map's resolution).
            int depth = r.contactDepth;
            if (auto d = m.header.parameter("depth")) {
                std::istringstream in(*d);
                for (std::string item; std::getline(in, item, ',');)
                    depth = std::max(depth, std::atoi(item.c_str()));
            }
            out << "; a deeper map may decide: cspace map SCENE -o MAP --method " << tree->method()
                << " --depth " << std::min(30, depth + 2);
        }
        out << "\n";
        return kExitUndecided;
    }
    const std::string csv = pathCsv(m.dofScene.dofs, r.path);
    if (auto o = p.get("--output")) {
        try {
            writeFileAtomically(*o, csv);
        } catch (const SceneWriteError& e) {
            err << "cspace plan: " << e.what() << "\n";
            return kExitFailure;
        }
    }
    out << "path: " << r.path.size() << " waypoints, length " << std::setprecision(6) << r.length
        << "\n";
    if (!p.has("--output")) out << csv;
    return kExitOk;
}

} // namespace orienteer::cli
