// Issue #14: `cspace plan` on cell-tree maps. For each problem: the map's build time (collDetBSD
// at the depth given), then 30 plans from start to goal, one a seed: success, plan time and path
// length (medians), every returned segment re-traced by the map (short way round). Infeasible
// problems report the time to prove "no path". One table.
//
//   mapmakers_plan_bench [--seeds N] [--omplapp] [--omplapp-depth D] [--problem NAME]
//
// Problems: the scenes of tests/data/plan (a room with wide doors, the same with doors too narrow,
// a disc in a ring, a bar that must turn through ±π), resources/scenes/two_link_arm.json and a
// six-DOF window of resources/scenes/cuboids.json (the Euler angles within ±0.3 rad). --omplapp
// adds the planar OMPL.app problems of tests/data/omplapp (Maze_planar, BugTrap_planar), mapped at
// --omplapp-depth (default 6): several minutes each, so not by default. --benchmark_* flags (the
// `bench` target passes them) are ignored.
//
// Columns: map s (one build), leaves, then over the seeds: ok (found / seeds, or the verdict the
// map proves: "no path", "undecided"), plan ms (median; includes building the leaf graph), length
// (median), waypoints (median), traced (returned segments the map's trace accepts / all).
#include "bench/plan_tally.hpp"
#include "orienteer/mapmakers/io/ompl_problem.hpp"
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = ORIENTEER_SOURCE_DIR;

struct Problem {
    std::string name;
    std::function<Scene()> scene;
    int depth;
    std::vector<int> dofDepths;   ///< empty: depth for every DOF
    std::vector<double> from, to; ///< empty: the scene's initial and goal
};

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Scene cuboidsWindow() {
    std::ifstream in(kRoot / "resources/scenes/cuboids.json");
    nlohmann::json j = nlohmann::json::parse(in);
    for (auto& d : j["nomads"][0]["dofs"])
        if (d["type"] == "rotate") d["range"] = {-0.3, 0.3};
    return parseScene(j.dump(), "cuboids, angles within 0.3");
}

void run(const Problem& p, int seeds) {
    const std::optional<Scene> loaded = orienteer::bench::openProblem(p.name, 22, p.scene);
    if (!loaded) return;
    const Scene& scene = *loaded;
    ProjectionOptions o;
    o.depth = p.depth;
    o.dofDepths = p.dofDepths;
    const auto t0 = std::chrono::steady_clock::now();
    const auto map = buildOmnimodelMap(scene, "collDetBSD", o);
    const double mapSeconds = seconds(t0);
    const std::vector<Dof>& dofs = scene.dofs;
    const std::vector<double> from =
        p.from.empty() ? orienteer::bench::sceneValues(scene, false) : p.from;
    const std::vector<double> to = p.to.empty() ? orienteer::bench::sceneValues(scene, true) : p.to;
    std::vector<double> ms, waypoints;
    orienteer::bench::PlanTally tally;
    for (int seed = 1; seed <= seeds; ++seed) {
        PlanOptions options;
        options.seed = static_cast<std::uint64_t>(seed);
        options.timeLimit = 20; // OMPL.app's default limit for these problems
        const auto t1 = std::chrono::steady_clock::now();
        PlanResult r;
        try {
            r = planOnCellTree(*map, dofs, from, to, options);
        } catch (const PlanInputError& e) {
            tally.verdict = e.what();
            break;
        }
        ms.push_back(1e3 * seconds(t1));
        if (tally.add(r, *map, dofs)) waypoints.push_back(static_cast<double>(r.path.size()));
    }
    std::printf("%2d %-14s %8.3f %8zu ", p.depth, p.dofDepths.empty() ? "" : "(per DOF)",
                mapSeconds, map->leafCount());
    if (ms.empty()) {
        std::printf("%s\n", tally.verdict.c_str());
        return;
    }

    std::printf("%-10s %9.3f %8.3f %9.0f %7zu/%zu\n", tally.ok(ms.size()).c_str(), median(ms),
                median(tally.length), median(waypoints), tally.traced, tally.segments);
}

} // namespace

int main(int argc, char** argv) {
    int seeds = 30, omplDepth = 6;
    bool ompl = false;
    std::string only;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--seeds" && i + 1 < argc)
            seeds = std::max(1, std::atoi(argv[++i]));
        else if (a == "--omplapp")
            ompl = true;
        else if (a == "--omplapp-depth" && i + 1 < argc)
            omplDepth = std::atoi(argv[++i]);
        else if (a == "--problem" && i + 1 < argc)
            only = argv[++i];
        else if (a.rfind("--benchmark_", 0) != 0) {
            std::fprintf(stderr,
                         "usage: %s [--seeds N] [--omplapp] [--omplapp-depth D] "
                         "[--problem NAME]\n",
                         argv[0]);
            return 2;
        }
    }
    auto data = [](const std::string& f) {
        return [f] { return loadScene((kRoot / "tests/data/plan" / f).string()); };
    };
    std::vector<Problem> problems = {
        {"room_wide_doors", data("room_wide_doors.json"), 7, {}, {0, 0}, {0, 6}},
        {"room_narrow_doors", data("room_narrow_doors.json"), 7, {}, {0, 0}, {6, 0}},
        {"disc_in_ring", data("disc_in_ring.json"), 6, {}, {0, 0}, {6, 0}},
        {"bar_through_seam", data("bar_through_seam.json"), 7, {}, {}, {}},
        {"two_link_arm",
         [] { return loadScene((kRoot / "resources/scenes/two_link_arm.json").string()); },
         7,
         {},
         {2, 0},
         {2, 2}},
        {"cuboids_window_6dof",
         cuboidsWindow,
         3,
         {3, 3, 3, 1, 1, 1},
         {-6.2, 5.0, 0.3, 0.1, -0.1, 0.05},
         {6.5, -6.0, 5.5, -0.1, 0.1, 0.15}},
    };
    if (ompl)
        for (const char* name : {"BugTrap_planar", "Maze_planar"})
            problems.push_back(
                {name,
                 [name] {
                     return loadOmplProblem(
                         (kRoot / "tests/data/omplapp" / (std::string(name) + ".cfg")).string());
                 },
                 omplDepth,
                 {},
                 {},
                 {}});
    std::printf("%-22s %2s %-14s %8s %8s %-10s %9s %8s %9s %9s\n", "problem", "d", "", "map s",
                "leaves", "ok", "plan ms", "length", "waypoints", "traced");
    for (const Problem& p : problems)
        if (only.empty() || p.name.find(only) != std::string::npos) run(p, seeds);
    return 0;
}
