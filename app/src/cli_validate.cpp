// `cspace validate SCENE MAP [--samples N] [--seed S] [--band B]` (docs/cspace.md).
//
// Poses the bodies at N uniformly random configurations in the DOF ranges, asks the
// InterferenceChecker (FCL, independent of the kernel) and compares with the map. Every sample
// is agree, within band, wrong safe, wrong prohibited or spurious contact (map_validation.hpp,
// the help text below). A spurious contact is wrong for a precise map (contact promised on the
// surface only) and a measure of what is left undecided for an approximate one. The exit status
// is 1 when a conservative map (every method but collDetPoint) gives a wrong answer.
#include "orienteer/cli/cli.hpp"
#include "orienteer/cli/cli_commands.hpp"
#include "orienteer/cli/cli_support.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/map_validation.hpp"

#include "cli_map_support.hpp"

#include <iomanip>

namespace orienteer::cli {

namespace {
const char* kUsage = "cspace validate SCENE MAP [--samples N] [--seed S] [--band B] [--fix PARAMS]";

const char* kHelp =
    R"(Usage: cspace validate SCENE MAP [--samples N] [--seed S] [--band B] [--fix PARAMS]

Poses the bodies of SCENE at N (default 100000) uniformly random configurations in the DOF
ranges (random seed S, default 1), tests them for interference directly with FCL, independently
of the map, and compares with MAP's answers. A sample's gap is how far the ground truth lies from
contact: the bodies' distance when it is safe or contact, their penetration depth when it is
prohibited. Every sample is counted in one of these lines:

  agree              the map answers what the ground truth says
  within band        they differ, but the gap is at most B (default 1e-6): too close to contact
                     to judge (a ground-truth contact always is)
  wrong safe,        the map answers safe (prohibited), the ground truth differs and lies
  wrong prohibited   farther than B from contact
  spurious contact   the map answers contact, the ground truth is safe or prohibited farther
                     than B from contact. A precise map (analytic) answers contact only on the
                     C-space obstacle's surface, so for it these are wrong answers; an
                     approximate map (the omnimodel methods) answers contact for cells it left
                     undecided, and their share of the samples says how much that is
  contact answers    every sample the map answers contact, right or not (for an approximate
                     map: the share it leaves undecided)
  containment test   (3-D scenes) overlaps the ground truth found because one solid holds the
                     other while a mesh's surface and the other body's do not cross: FCL's
                     surface test alone misses these, a winding-number test finds them

A scene with design parameters: samples share 16 random designs, each posed as its concrete
scene (the shapes re-read at those values). A map built with --fix is validated with the same
--fix.

The first 20 wrong answers are listed before the counts.
"result: INVALID" when any answer is wrong. Exit status 1 when a conservative map (every method
but collDetPoint) gives a wrong answer, 2 on bad input, 0 otherwise.
)";

double percent(std::size_t part, std::size_t whole) {
    return whole ? 100.0 * double(part) / double(whole) : 0.0;
}
} // namespace

int runValidate(const Args& args, std::ostream& out, std::ostream& err) {
    for (const std::string& a : args)
        if (a == "--help" || a == "-h") {
            out << kHelp;
            return kExitOk;
        }
    const ParsedArgs p = parseArgs(args, {"--samples", "--seed", "--band", "--fix"}, {}, kUsage);
    if (p.positional.size() != 2)
        throw CliError(std::string("expected SCENE and MAP (usage: ") + kUsage + ")");
    const long long samples =
        p.has("--samples") ? integerOption("--samples", *p.get("--samples"), 1) : 100000;
    const long long seed = p.has("--seed") ? integerOption("--seed", *p.get("--seed"), 0) : 1;
    const double band = p.has("--band") ? numberOption("--band", *p.get("--band")) : 1e-6;
    if (band < 0) throw CliError("--band: expected a non-negative number, got " + *p.get("--band"));
    Scene scene = loadSceneArg(p.positional[0]);
    if (auto f = p.get("--fix")) scene = fixParametersArg(scene, *f);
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
        if (x.wrong)
            out << "disagreement at " << formatConfiguration(scene, x.q) << ": map "
                << toString(x.map) << ", FCL " << toString(x.truth)
                << (x.truth == Classification::Prohibited ? " (penetration " : " (distance ")
                << x.gap << (x.body.empty() ? "" : " with " + x.body) << ") "
                << (x.kind == DisagreementKind::SpuriousContact ? "spurious contact, WRONG"
                                                                : "WRONG")
                << "\n";
    const std::size_t n = r.samples;
    const bool precise = r.contactMeaning == ContactMeaning::Surface;
    out << std::setprecision(6);
    out << "samples: " << n << " (seed " << seed << ")\n";
    out << "prohibited by the ground truth: " << r.prohibited << " (" << percent(r.prohibited, n)
        << " %)\n";
    out << "agree: " << r.agree << " (" << percent(r.agree, n) << " %)\n";
    out << "within band (gap <= " << band << "): " << r.withinBand << ", largest gap "
        << r.largestBandGap << "\n";
    out << "wrong safe: " << r.wrongSafe << ", wrong prohibited: " << r.wrongProhibited << "\n";
    out << "spurious contact (gap > " << band << "): " << r.spuriousContact << " ("
        << percent(r.spuriousContact, n) << " % of samples"
        << (precise ? "; wrong answers of a precise map" : "; undecided cells") << ")\n";
    out << "contact answers: " << r.contactAnswers << " (" << percent(r.contactAnswers, n)
        << " % of samples)\n";
    if (scene.dims == 3)
        out << "containment test: " << checker->containmentsFound()
            << " overlaps of a solid held inside a mesh, surfaces apart (FCL's surface test "
               "alone misses these)\n";
    if (const std::size_t d = checker->solverDisagreements())
        out << "GJK solver disagreements: " << d
            << " cell pairs, decided by the separating-axis test\n";
    out << "result: " << (r.valid() ? "valid" : "INVALID");
    if (!r.valid() && !r.conservative)
        out << " (" << m.map->method() << " is not conservative: exit status 0)";
    out << "\n";
    return r.fails() ? kExitFailure : kExitOk;
}

} // namespace orienteer::cli
