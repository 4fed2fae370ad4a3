// Issue #14: `cspace plan` on precise (analytic) maps. For each problem: the analytic map's build
// (PreciseMap::build of the loaded scene), then 30 plans from start to goal, one a seed, each
// dividing the map's set afresh (motion/plan.hpp planOnPreciseMap): success, plan time, map + plan
// time, path length (medians), and every returned segment re-traced by the map (short way round).
// Infeasible queries report the time to prove "no path".
//
//   mapmakers_precise_plan_bench [DATA_DIR] [--seeds N] [--problem NAME] [--start-depth D]
//                                [--max-depth D] [--clauses D]
//
// DATA_DIR: the OMPL.app data (Maze_planar and BugTrap_planar are read from DATA_DIR or
// DATA_DIR/2D); default $ORIENTEER_OMPLAPP_DIR, else tests/data/omplapp. A problem whose files are
// absent is named as skipped. The scenes of tests/data/plan with polygon bodies run too (the
// infeasible ones: the start walled in). --benchmark_* flags (the `bench` target passes them) are
// ignored.
//
// Beside them, in a build with OMPL, OMPL.app's own planning of each OMPL.app problem: RRTConnect
// and KPIECE1 at their defaults on OMPL's SE(2) space, states checked by FCL on the raw meshes
// (omplapp_fcl_check.hpp), motions by OMPL's DiscreteMotionValidator (its default resolution),
// the .cfg's time limit; success and median time over the seeds (one process-wide OMPL seed,
// fixed first: the runs are its consecutive draws), and how many of OMPL's solutions have a
// segment that the analytic map's exact trace (short way round) rejects.
//
// Columns: map ms (PreciseMap::build, median over the seeds), then over the seeds: ok (found /
// seeds, or the verdict: "no path", "undecided"), plan ms, map+plan ms, length, cells (the final
// division's), searches (refinements + 1), traced (returned segments the map's trace accepts /
// all). Medians throughout.
//
// --clauses D: after them, per OMPL.app problem, the clause counts of the undecided cells' tapes
// when every DOF is halved D times (each half pruned from its parent, as the planner's division
// prunes), PruneMode::Exact against the planner's PruneMode::Band at the map's tolerance.
#include "bench/bench_timing.hpp"
#include "bench/omplapp_fcl_check.hpp"
#include "bench/plan_tally.hpp"
#include "orienteer/mapmakers/io/ompl_problem.hpp"
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/periodic.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/prune.hpp"

#ifdef ORIENTEER_HAVE_OMPL
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;
using orienteer::bench::median;
using orienteer::bench::now;
namespace fs = std::filesystem;

namespace {

struct Problem {
    std::string name;
    std::function<Scene()> scene;
    std::vector<double> from, to; ///< empty: the scene's initial and goal
};

struct Settings {
    int seeds = 30;
    int clauseDepths = 0; ///< --clauses D: the clause table to depth D (0: none)
    int startDepth = PlanOptions{}.startDepth, maxDepth = PlanOptions{}.maxDepth;
};

void run(const Problem& p, const Settings& s) {
    const std::optional<Scene> loaded = orienteer::bench::openProblem(p.name, 26, p.scene);
    if (!loaded) return;
    const Scene& scene = *loaded;
    const std::vector<double> from =
        p.from.empty() ? orienteer::bench::sceneValues(scene, false) : p.from;
    const std::vector<double> to = p.to.empty() ? orienteer::bench::sceneValues(scene, true) : p.to;
    std::vector<double> mapMs, planMs, totalMs, cells, searches;
    orienteer::bench::PlanTally tally;
    for (int seed = 1; seed <= s.seeds; ++seed) {
        const double t0 = now();
        const PreciseMap map = PreciseMap::build(scene);
        const double t1 = now();
        PlanOptions o;
        o.seed = static_cast<std::uint64_t>(seed);
        o.timeLimit = 20; // OMPL.app's limit for these problems
        o.startDepth = s.startDepth;
        o.maxDepth = s.maxDepth;
        PlanResult r;
        try {
            r = planOnPreciseMap(map, from, to, o);
        } catch (const PlanInputError& e) {
            tally.verdict = e.what();
            break;
        }
        const double t2 = now();
        mapMs.push_back(1e3 * (t1 - t0));
        planMs.push_back(1e3 * (t2 - t1));
        totalMs.push_back(1e3 * (t2 - t0));
        cells.push_back(static_cast<double>(r.cellsInMap));
        searches.push_back(static_cast<double>(r.searches));
        tally.add(r, map, map.dofs());
    }
    if (planMs.empty()) {
        std::printf("%s\n", tally.verdict.c_str());
        return;
    }
    std::printf("%8.2f %-10s %9.2f %9.2f %8.2f %8.0f %8.0f %5zu/%zu\n", median(mapMs),
                tally.ok(planMs.size()).c_str(), median(planMs), median(totalMs),
                tally.length.empty() ? 0.0 : median(tally.length), median(cells), median(searches),
                tally.traced, tally.segments);
}

#ifdef ORIENTEER_HAVE_OMPL
/// OMPL.app's planning of a planar problem (see the head of the file): one table row a planner.
void runOmpl(const fs::path& cfg, int seeds) {
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    const Scene scene = loadOmplProblem(cfg.string());
    const PreciseMap map = PreciseMap::build(scene);
    const std::vector<Dof>& dofs = scene.dofs; // robot.x, robot.y, robot.theta
    const orienteer::bench::OmplAppCheck fcl(cfg, dofs, scene.dims);
    const auto keys = orienteer::bench::cfgKeys(cfg);
    const double timeLimit = keys.count("time_limit") ? std::stod(keys.at("time_limit")) : 20;
    const std::vector<double> from = orienteer::bench::sceneValues(scene, false),
                              to = orienteer::bench::sceneValues(scene, true);
    for (const char* name : {"RRTConnect", "KPIECE1"}) {
        std::printf("%-26s %-10s ", cfg.stem().c_str(), name);
        std::fflush(stdout);
        std::vector<double> secs;
        std::size_t found = 0, rejected = 0;
        for (int seed = 1; seed <= seeds; ++seed) {
            auto space = std::make_shared<ob::SE2StateSpace>();
            ob::RealVectorBounds bounds(2);
            for (int k = 0; k < 2; ++k) {
                bounds.setLow(k, dofs[static_cast<std::size_t>(k)].lo);
                bounds.setHigh(k, dofs[static_cast<std::size_t>(k)].hi);
            }
            space->setBounds(bounds);
            og::SimpleSetup setup(space);
            auto config = [&](const ob::State* st) {
                const auto* se2 = st->as<ob::SE2StateSpace::StateType>();
                return std::vector<double>{se2->getX(), se2->getY(),
                                           wrapValue(dofs[2], se2->getYaw())};
            };
            setup.setStateValidityChecker(
                [&](const ob::State* st) { return fcl.free(config(st).data()); });
            ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
            start->setXY(from[0], from[1]);
            start->setYaw(std::remainder(from[2], 2 * std::numbers::pi));
            goal->setXY(to[0], to[1]);
            goal->setYaw(std::remainder(to[2], 2 * std::numbers::pi));
            setup.setStartAndGoalStates(start, goal);
            const auto si = setup.getSpaceInformation();
            if (std::string(name) == "RRTConnect")
                setup.setPlanner(std::make_shared<og::RRTConnect>(si));
            else
                setup.setPlanner(std::make_shared<og::KPIECE1>(si));
            const double t0 = now();
            const bool solved = setup.solve(timeLimit) == ob::PlannerStatus::EXACT_SOLUTION;
            secs.push_back(now() - t0);
            if (!solved) continue;
            ++found;
            const og::PathGeometric& path = setup.getSolutionPath();
            bool accepted = true;
            for (std::size_t i = 0; i + 1 < path.getStateCount() && accepted; ++i)
                accepted =
                    traceShortWay(map, dofs, config(path.getState(i)), config(path.getState(i + 1)))
                        .classification == Classification::Safe;
            rejected += !accepted;
        }
        std::printf("%5zu/%-4zu %10.3f %12zu/%zu\n", found, secs.size(), median(secs), rejected,
                    found);
    }
}
#endif

/// --clauses: how fast pruning shrinks the map's tape towards the contact (issue #14's diagnosis).
/// Every cell undecided at ±τ is halved in every DOF, each half pruned from its parent's tape,
/// PruneMode::Exact (values) against PruneMode::Band(τ) (classes, kernel/prune.hpp): per depth,
/// the undecided cells and the median and largest clause count of their tapes.
void clauseTable(const std::string& name, const PreciseMap& map, int depths) {
    namespace k = orienteer::kernel;
    std::vector<k::Dimension> dims;
    for (const Dof& d : map.dofs())
        dims.push_back(k::Dimension::named(d.fullName));
    const std::size_t n = dims.size();
    const double tau = map.tolerance();
    struct Cell {
        std::vector<double> lo, hi;
        k::Tape tape;
    };
    std::printf("%-16s %6s %-6s %8s %10s %10s %9s\n", name.c_str(), "depth", "mode", "cells",
                "median", "max", "prune ms");
    for (k::PruneMode mode : {k::PruneMode::Exact, k::PruneMode::Band}) {
        std::vector<Cell> level{{{}, {}, map.tape()}};
        for (const Dof& d : map.dofs()) {
            level[0].lo.push_back(d.lo);
            level[0].hi.push_back(d.hi);
        }
        k::IntervalEvaluator ie;
        k::Box box;
        for (int depth = 1; depth <= depths && !level.empty(); ++depth) {
            std::vector<Cell> next;
            std::vector<double> sizes;
            const double t0 = now();
            for (const Cell& c : level)
                for (std::size_t child = 0; child < (std::size_t{1} << n); ++child) {
                    Cell h{c.lo, c.hi, {}};
                    for (std::size_t j = 0; j < n; ++j) {
                        const double mid = 0.5 * (c.lo[j] + c.hi[j]);
                        ((child >> j) & 1 ? h.lo[j] : h.hi[j]) = mid;
                        box.set(dims[j], k::Interval(h.lo[j], h.hi[j]));
                    }
                    auto [range, tape] = ie.evalAndPrune(c.tape, box, mode, tau);
                    if (range.lo() > tau || range.hi() < -tau) continue; // decided
                    h.tape = std::move(tape);
                    sizes.push_back(static_cast<double>(h.tape.size()));
                    next.push_back(std::move(h));
                }
            const double ms = 1e3 * (now() - t0);
            const double largest =
                sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
            std::printf("%-16s %6d %-6s %8zu %10.0f %10.0f %9.1f\n", "", depth,
                        mode == k::PruneMode::Exact ? "exact" : "band", next.size(),
                        sizes.empty() ? 0.0 : median(sizes), largest, ms);
            level = std::move(next);
        }
    }
}

/// The .cfg of an OMPL.app problem in data or data/2D; empty when absent.
fs::path findCfg(const fs::path& data, const std::string& name) {
    for (const fs::path& d : {data, data / "2D"})
        if (fs::exists(d / (name + ".cfg"))) return d / (name + ".cfg");
    return {};
}

} // namespace

int main(int argc, char** argv) {
    Settings s;
    std::string only;
    const char* env = std::getenv("ORIENTEER_OMPLAPP_DIR");
    fs::path data =
        env && *env ? fs::path(env) : fs::path(ORIENTEER_SOURCE_DIR) / "tests/data/omplapp";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        if (a == "--seeds" && hasValue)
            s.seeds = std::max(1, std::atoi(argv[++i]));
        else if (a == "--problem" && hasValue)
            only = argv[++i];
        else if (a == "--start-depth" && hasValue)
            s.startDepth = std::atoi(argv[++i]);
        else if (a == "--max-depth" && hasValue)
            s.maxDepth = std::atoi(argv[++i]);
        else if (a == "--clauses" && hasValue)
            s.clauseDepths = std::max(1, std::atoi(argv[++i]));
        else if (a.rfind("--benchmark_", 0) == 0)
            continue;
        else if (a.rfind("--", 0) != 0)
            data = a;
        else {
            std::fprintf(stderr,
                         "usage: %s [DATA_DIR] [--seeds N] [--problem NAME] [--start-depth D] "
                         "[--max-depth D] [--clauses D]\n",
                         argv[0]);
            return 2;
        }
    }
    auto plan = [](const std::string& f) {
        return [f] {
            return loadScene((fs::path(ORIENTEER_SOURCE_DIR) / "tests/data/plan" / f).string());
        };
    };
    std::vector<Problem> problems;
    for (const char* name : {"BugTrap_planar", "Maze_planar"}) {
        const fs::path cfg = findCfg(data, name);
        problems.push_back({name,
                            [cfg, data, name] {
                                if (cfg.empty())
                                    throw std::runtime_error(std::string(name) + ".cfg not in " +
                                                             data.string());
                                return loadOmplProblem(cfg.string());
                            },
                            {},
                            {}});
    }
    problems.push_back(
        {"square_room_wide_doors", plan("square_room_wide_doors.json"), {0, 0}, {0, 6}});
    problems.push_back(
        {"square_room_narrow_doors", plan("square_room_narrow_doors.json"), {0, 0}, {6, 0}});
    problems.push_back({"octagon_in_ring", plan("octagon_in_ring.json"), {0, 0}, {6, 0}});
    problems.push_back({"bar_through_seam", plan("bar_through_seam.json"), {}, {}});
    std::printf("start depth %s, max depth %d, %d seeds\n",
                s.startDepth < 0 ? "auto" : std::to_string(s.startDepth).c_str(), s.maxDepth,
                s.seeds);
    std::printf("%-26s %8s %-10s %9s %9s %8s %8s %8s %7s\n", "problem", "map ms", "ok", "plan ms",
                "total ms", "length", "cells", "searches", "traced");
    for (const Problem& p : problems)
        if (only.empty() || p.name.find(only) != std::string::npos) run(p, s);
    if (s.clauseDepths > 0) {
        std::printf("\nclauses of the undecided cells' tapes, every DOF halved per depth\n");
        for (const char* name : {"BugTrap_planar", "Maze_planar"}) {
            const fs::path cfg = findCfg(data, name);
            if (cfg.empty() || !(only.empty() || std::string(name).find(only) != std::string::npos))
                continue;
            const PreciseMap map = PreciseMap::build(loadOmplProblem(cfg.string()));
            std::printf("%s: %zu clauses, tolerance %g\n", name, map.tape().size(),
                        map.tolerance());
            clauseTable(name, map, s.clauseDepths);
        }
    }
#ifdef ORIENTEER_HAVE_OMPL
    std::printf("\nOMPL.app: FCL on the raw meshes, discrete motion checks, the .cfg time limit\n");
    std::printf("%-26s %-10s %10s %10s %14s\n", "problem", "planner", "ok", "median s",
                "trace rejects");
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(1);
    for (const char* name : {"BugTrap_planar", "Maze_planar"}) {
        const fs::path cfg = findCfg(data, name);
        if (cfg.empty() || !(only.empty() || std::string(name).find(only) != std::string::npos))
            continue;
        try {
            runOmpl(cfg, s.seeds);
        } catch (const std::exception& e) {
            std::printf("skipped: %s\n", e.what());
        }
    }
#endif
    return 0;
}
