// `cspace trace MAP --from CONFIG --to CONFIG` (docs/cspace.md "cspace trace"): the first non-safe
// point of the straight segment, exact to the map's tolerance (kernel first hit, no fixed steps).
// A periodic DOF turns the short way round (docs/scene-format.md "Periodic DOFs"); t is the
// parameter of that whole segment.
#include "orienteer/cli/cli.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/cli/cli_support.hpp"

#include "cli_map_support.hpp"

#include "orienteer/mapmakers/periodic.hpp"

#include <iomanip>

namespace orienteer::cli {

namespace {
const char* kUsage = "cspace trace MAP --from CONFIG --to CONFIG";
}

int runTrace(const Args& args, std::ostream& out, std::ostream&) {
    const ParsedArgs p = parseArgs(args, {"--from", "--to"}, {}, kUsage);
    if (p.positional.size() != 1)
        throw CliError(std::string("expected one MAP (usage: ") + kUsage + ")");
    if (!p.has("--from") || !p.has("--to"))
        throw CliError(std::string("--from and --to are required (usage: ") + kUsage + ")");
    const LoadedMap m = loadMapArg(p.positional.front());
    const Configuration a = parseConfigArg(m.dofScene, *p.get("--from"), "--from");
    const Configuration b = parseConfigArg(m.dofScene, *p.get("--to"), "--to");
    TraceResult r;
    try {
        r = traceShortWay(*m.map, m.header.dofs, a.values, b.values);
    } catch (const std::out_of_range& e) {
        throw CliError(std::string("configuration out of range: ") + e.what());
    }
    out << "t=" << std::setprecision(12) << r.t << " " << toString(r.classification) << "\n";
    return kExitOk;
}

} // namespace orienteer::cli
