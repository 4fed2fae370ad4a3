// `cspace validate SCENE MAP [--samples N] [--seed S] [--band B]` (SPEC §3).
//
// Poses the bodies at N uniformly random configurations in the DOF ranges, asks the FCL
// InterferenceChecker (independent of the kernel) and compares with the map. A disagreement is
// "near contact" when FCL puts the configuration within B (default 1e-6) of contact: the FCL
// distance (when FCL says safe/contact) or penetration depth (when it says prohibited) is ≤ B,
// or either side answered contact (map_validation.hpp). Any other disagreement is WRONG: for a
// conservative map (every method but collDetPoint) a wrong safe or prohibited answer makes the
// exit status 1.
#include "orienteer/cli/cli.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/cli/cli_support.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/map_validation.hpp"

#include "cli_map_support.hpp"

#include <iomanip>

namespace orienteer::cli {

namespace {
const char* kUsage = "cspace validate SCENE MAP [--samples N] [--seed S] [--band B]";
}

int runValidate(const Args& args, std::ostream& out, std::ostream& err) {
    const ParsedArgs p = parseArgs(args, {"--samples", "--seed", "--band"}, {}, kUsage);
    if (p.positional.size() != 2)
        throw CliError(std::string("expected SCENE and MAP (usage: ") + kUsage + ")");
    const long long samples =
        p.has("--samples") ? integerOption("--samples", *p.get("--samples"), 1) : 100000;
    const long long seed = p.has("--seed") ? integerOption("--seed", *p.get("--seed"), 0) : 1;
    const double band = p.has("--band") ? numberOption("--band", *p.get("--band")) : 1e-6;
    const Scene scene = loadSceneArg(p.positional[0]);
    const LoadedMap m = loadMapArg(p.positional[1], scene.contentHash);
    if (m.map->dofCount() != scene.dofs.size())
        throw CliError(p.positional[1] + ": the map has " + std::to_string(m.map->dofCount()) +
                       " DOFs, the scene " + std::to_string(scene.dofs.size()));
    std::optional<InterferenceChecker> checker;
    try {
        checker.emplace(scene);
    } catch (const CheckerError& e) {
        err << "cspace validate: " << scene.path << ": " << e.what() << "\n";
        return kExitFailure;
    }
    ValidationOptions o;
    o.samples = static_cast<std::size_t>(samples);
    o.seed = static_cast<std::uint64_t>(seed);
    o.band = band;
    const ValidationReport r = validateMap(scene, *m.map, *checker, o);
    for (const Disagreement& x : r.kept)
        out << "disagreement at " << formatConfiguration(scene, x.q) << ": map " << toString(x.map)
            << ", FCL " << toString(x.truth)
            << (x.truth == Classification::Prohibited ? " (penetration " : " (distance ") << x.gap
            << (x.body.empty() ? "" : " with " + x.body) << ")"
            << (x.near ? " near contact" : " WRONG") << "\n";
    const std::size_t n = r.samples;
    out << "samples: " << n << " (seed " << seed << ")\n";
    out << "agree: " << r.agree << " (" << std::setprecision(6) << 100.0 * r.agree / n << " %)\n";
    out << "near contact (within " << band << "): " << r.nearContact << ", largest FCL gap "
        << r.largestNearGap << "\n";
    out << "wrong safe: " << r.wrongSafe << ", wrong prohibited: " << r.wrongProhibited << "\n";
    if (const std::size_t d = checker->solverDisagreements())
        out << "GJK solver disagreements: " << d
            << " cell pairs, decided by the separating-axis test\n";
    out << "result: " << (r.wrong() == 0 ? "valid" : "INVALID") << "\n";
    return m.map->conservative() && (r.wrongSafe + r.wrongProhibited) > 0 ? kExitFailure : kExitOk;
}

} // namespace orienteer::cli
