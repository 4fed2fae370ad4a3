// `cspace check SCENE --at CONFIG | --batch CONFIGS.csv` (docs/cspace.md "cspace check"): the
// ground truth, no map.
#include "orienteer/cli/cli.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/cli/cli_support.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

namespace orienteer::cli {

namespace {

const char* kUsage =
    "cspace check SCENE --at CONFIG | --batch CONFIGS.csv [--tolerance T] [--report]";

void print(std::ostream& out, const InterferenceChecker& checker, const Configuration& q,
           bool report) {
    if (!report) {
        out << toString(checker.classify(q)) << "\n";
        return;
    }
    const CheckReport r = checker.check(q);
    out << toString(r.classification);
    if (r.classification == Classification::Prohibited)
        out << " " << r.worst.a << " overlaps " << r.worst.b << " by " << r.worst.penetration;
    else if (r.classification == Classification::Contact)
        out << " " << r.worst.a << " touches " << r.worst.b << " (distance " << r.worst.distance
            << ")";
    else if (!r.worst.a.empty())
        out << " closest " << r.worst.a << " / " << r.worst.b << " at " << r.worst.distance;
    out << "\n";
}

} // namespace

int runCheck(const Args& args, std::ostream& out, std::ostream& err) {
    const ParsedArgs p = parseArgs(args, {"--at", "--batch", "--tolerance"}, {"--report"}, kUsage);
    if (p.positional.size() != 1)
        throw CliError(std::string("expected one SCENE (usage: ") + kUsage + ")");
    if (p.has("--at") == p.has("--batch"))
        throw CliError(std::string("give exactly one of --at and --batch (usage: ") + kUsage + ")");
    double tolerance = 0;
    if (auto t = p.get("--tolerance")) {
        tolerance = numberOption("--tolerance", *t);
        if (!(tolerance > 0)) throw CliError("--tolerance: expected a positive number, got " + *t);
    }
    const Scene scene = loadSceneArg(p.positional.front());
    std::vector<Configuration> configs;
    if (auto at = p.get("--at"))
        configs.push_back(parseConfigArg(scene, *at));
    else
        configs = readConfigCsv(scene, *p.get("--batch"));
    std::optional<InterferenceChecker> checker;
    try {
        checker.emplace(scene, tolerance);
    } catch (const CheckerError& e) {
        err << "cspace check: " << scene.path << ": " << e.what() << "\n";
        return kExitFailure;
    }
    const bool report = p.has("--report");
    for (const auto& q : configs)
        print(out, *checker, q, report);
    // On stderr: stdout stays one word a configuration.
    if (const std::size_t d = checker->solverDisagreements())
        err << "cspace check: GJK solver disagreements: " << d
            << " cell pairs, decided by the separating-axis test\n";
    return kExitOk;
}

} // namespace orienteer::cli
