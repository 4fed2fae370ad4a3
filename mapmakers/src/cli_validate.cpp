// `cspace validate SCENE MAP [--samples N] [--seed S] [--band B]` (SPEC §3).
//
// Poses the bodies at N uniformly random configurations in the DOF ranges, asks the FCL
// InterferenceChecker (independent of the kernel) and compares with the map. A disagreement is
// "near contact" when FCL puts the configuration within B (default 1e-6) of contact: the FCL
// distance (when FCL says safe/contact) or penetration depth (when it says prohibited) is ≤ B,
// or either side answered contact. Any other disagreement is WRONG: for a conservative map
// (every method but collDetPoint) a wrong safe or prohibited answer makes the exit status 1.
#include "orienteer/mapmakers/cli.hpp"
#include "orienteer/mapmakers/cli_commands.hpp"
#include "orienteer/mapmakers/cli_support.hpp"
#include "orienteer/mapmakers/interference_checker.hpp"

#include "cli_map_support.hpp"

#include <algorithm>
#include <iomanip>
#include <random>

namespace orienteer::mapmakers::cli {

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
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const std::size_t n = static_cast<std::size_t>(samples), d = scene.dofs.size();
    std::vector<double> flat(n * d);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < d; ++k)
            flat[i * d + k] =
                std::uniform_real_distribution<double>(scene.dofs[k].lo, scene.dofs[k].hi)(rng);
    std::vector<Classification> answers(n);
    m.map->classifyBatch(flat, answers);

    std::size_t agree = 0, nearContact = 0, wrongSafe = 0, wrongProhibited = 0, wrongOther = 0,
                shown = 0;
    double worstNear = 0;
    for (std::size_t i = 0; i < n; ++i) {
        Configuration q;
        q.values.assign(flat.begin() + i * d, flat.begin() + (i + 1) * d);
        const Classification truth = checker->classify(q);
        if (truth == answers[i]) {
            ++agree;
            continue;
        }
        const CheckReport r = checker->check(q);
        const double gap =
            truth == Classification::Prohibited ? r.worst.penetration : r.worst.distance;
        const bool near = truth == Classification::Contact ||
                          answers[i] == Classification::Contact || gap <= band;
        if (near) {
            ++nearContact;
            worstNear = std::max(worstNear, gap);
        } else if (answers[i] == Classification::Safe)
            ++wrongSafe;
        else if (answers[i] == Classification::Prohibited)
            ++wrongProhibited;
        else
            ++wrongOther;
        if (shown++ < 20)
            out << "disagreement at " << formatConfiguration(scene, q) << ": map "
                << toString(answers[i]) << ", FCL " << toString(truth)
                << (truth == Classification::Prohibited ? " (penetration " : " (distance ") << gap
                << (r.worst.b.empty() ? "" : " with " + r.worst.b) << ")"
                << (near ? " near contact" : " WRONG") << "\n";
    }
    const std::size_t wrong = wrongSafe + wrongProhibited + wrongOther;
    out << "samples: " << n << " (seed " << seed << ")\n";
    out << "agree: " << agree << " (" << std::setprecision(6) << 100.0 * agree / n << " %)\n";
    out << "near contact (within " << band << "): " << nearContact << ", largest FCL gap "
        << worstNear << "\n";
    out << "wrong safe: " << wrongSafe << ", wrong prohibited: " << wrongProhibited << "\n";
    out << "result: " << (wrong == 0 ? "valid" : "INVALID") << "\n";
    return m.map->conservative() && (wrongSafe + wrongProhibited) > 0 ? kExitFailure : kExitOk;
}

} // namespace orienteer::mapmakers::cli
