#include "orienteer/cli/cli.hpp"

#include "orienteer/cli/cli_commands.hpp"

#include "cluster/cluster.hpp"

#include <exception>
#include <map>

namespace orienteer::cli {

std::string cspaceHelp() {
    return R"(cspace - configuration-space maps of rigid bodies (Orienteer)

Usage:
  cspace map SCENE -o MAP [--method NAME] [--depth N] [--workspace-depth N] [--threads N]
      [--fix PARAMS]
      Build the C-space map of SCENE and write it atomically to MAP. A scene's design
      parameters are dimensions of the map (param.<name>, after the DOFs); --fix
      "param.w=1.2,..." maps that one design, without those dimensions.
      Methods: analytic (precise, polytopes only), collDetPoint, collDetBox, collDetBSD,
      isotropicBSD, L-collDetBSD (approximate, any geometry).
      Under mpirun -np N (approximate methods): built across the ranks, the same map;
      --split-depth S sets where it is cut into subtrees (docs/cluster.md).
  cspace classify MAP --at CONFIG | --batch CONFIGS.csv
      Print safe, prohibited or contact for each configuration, one word a line.
  cspace trace MAP --from CONFIG --to CONFIG
      Print "t=<t> <classification>" for the first non-safe point of the straight segment
      (the short way round a periodic DOF), or "t=1 safe" when the whole segment is safe.
  cspace validate SCENE MAP [--samples N] [--seed S] [--band B] [--fix PARAMS]
      Compare the map with direct interference tests at random configurations; exit 1 when a
      conservative map answers wrong (cspace validate --help explains the report).
  cspace plan MAP --from CONFIG --to CONFIG [-o PATH.csv] [--planner NAME] [--time-limit S]
      [--seed N] [--max-depth D]
      A safe path over a cell-tree or analytic map (an analytic map is divided by interval
      arithmetic, refined to at most depth D, default 12, where the route is undecided), or
      with --planner rrtconnect|kpiece|prm|... OMPL's planner (in a build with OMPL): prints
      "path: <n> waypoints, length <L>" and writes PATH.csv (without -o, the CSV follows on
      standard output); "no path: <why>" (exit 3) when the map proves that none exists;
      "undecided: <why>" (exit 4) otherwise.
  cspace drive MAP --from CONFIG --drive "dof=value,...[;dof=value,...]" [--free "dof,..."]
      [--scene SCENE]
      Mechanism behaviour on an analytic map (quasi-static, frictionless): the driven DOFs move
      linearly to their values, the --free ones only as contact pushes them, the rest stay.
      Legs separated by ';' run one after another (leg k covers t from k-1 to k).
      Prints "t=<t> contact <body> <body>" per contact event, then "end: <CONFIG> reached" or
      "end: <CONFIG> jammed at t=<t>". --scene (the map's scene) names the bodies by the FCL
      route; without it a fixed obstacle reads "obstacle".
  cspace check SCENE --at CONFIG | --batch CONFIGS.csv
      Pose the bodies and test them for interference directly (the ground truth).
  cspace info SCENE|MAP
      Describe a scene (bodies, DOFs, C-space dimension) or a map (method, size, statistics).
  cspace import PROBLEM.cfg -o SCENE.json
      Turn an OMPL.app rigid-body problem (.cfg and its meshes) into a scene.
  cspace --help
      This text.

CONFIG is a comma-separated list of DOF=value, e.g. "slider.x=1.5,slider.y=0,slider.theta=0.3";
a DOF's full name is body.dof (a design parameter's param.<name>), the bare name is accepted
where unambiguous; a periodic DOF's
value (a rotation spanning a full turn) is taken modulo 2 pi. CONFIGS.csv has a header row of
DOF names, then one configuration a line.

Exit status: 0 success, 2 bad input (the message names the file, key or line), 1 other failure;
`plan` also 3 no path exists, 4 undecided.
)";
}

namespace {

using Command = int (*)(const Args&, std::ostream&, std::ostream&);

const std::map<std::string, Command>& commands() {
    static const std::map<std::string, Command> table = {
        {"map", runMap},           {"classify", runClassify}, {"trace", runTrace},
        {"validate", runValidate}, {"check", runCheck},       {"info", runInfo},
        {"import", runImport},     {"plan", runPlan},         {"drive", runDrive},
    };
    return table;
}

} // namespace

int runCspaceProgram(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    return cluster::main(args, out, err);
}

int runCspace(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    if (args.empty()) {
        err << cspaceHelp();
        return kExitBadInput;
    }
    const std::string& command = args.front();
    if (command == "--help" || command == "-h" || command == "help") {
        out << cspaceHelp();
        return kExitOk;
    }
    const auto it = commands().find(command);
    if (it == commands().end()) {
        err << "cspace: unknown command '" << command << "' (try cspace --help)\n";
        return kExitBadInput;
    }
    try {
        return it->second(Args(args.begin() + 1, args.end()), out, err);
    } catch (const CliError& e) {
        err << "cspace " << command << ": " << e.what() << "\n";
        return kExitBadInput;
    } catch (const std::exception& e) {
        err << "cspace " << command << ": " << e.what() << "\n";
        return kExitFailure;
    }
}

} // namespace orienteer::cli
