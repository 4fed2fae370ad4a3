// Thesis Table 6.6 case by case: build time, peak memory, flats of the precise (analytic) C-space
// map, next to the thesis figures (SGI Onyx R4400 150 MHz; * = Origin R10000), plus classify
// latency and batch throughput next to FCL's direct check.
// Run: build/bin/mapmakers_precise_bench [--plot DIR]   (prints one table; medians)
// --plot DIR: also the speed-up and memory ratios per row as a chart (DIR/table6_6.png).
//
// Every row of Table 6.6 runs the thesis's case: its DOFs, and a scene of its composition (the
// last column prints the thesis's Table 6.5 input composition next to ours; the geometry is
// reconstructed from the figures, resources/scenes/README.md).
//
// Columns: build s = median of 5 builds (1 when a build takes over 20 s); flats(th), prims(th),
// maxprim = the map's set counted as the thesis counts (§6.9: the complete tree, a shared part
// once per use; kernel/set_composition.hpp), stored = distinct flats held; peak MB = the build's
// own peak heap use, as the map records it (PreciseBuildInfo::peakBytes, counted by the counting
// allocator: kernel/memory_meter.hpp; "?" when unavailable); cold us = median classify of scattered
// random configurations; near us = median classify of configurations within ±1e-4 of each DOF range
// about points on the obstacle surface (found by bisection), each after the previous one; drag us =
// median classify along a slider drag through such a point (one DOF, steps of 1/2000 of its range);
// clauses = the compiled tape's clauses (kernel/tape.hpp: one per distinct DAG node).
//
// What the two memory columns count. The thesis's "Max. memory usage" (§6.10) is the maximum
// memory of the svLis-m mapping program over its run, by whatever the IRIX tools reported: the
// thesis does not say more, so it is at least the set tree the build made and whatever the
// program held besides (its code, the input, svLis's own tables). Ours, peak MB, is narrower:
// the high-water mark of heap bytes held through operator new from the start of
// PreciseMap::build to the finished map, less what was held before (so neither the program, nor
// the parsed scene, nor memory C libraries take by malloc directly), counted by malloc chunk
// (what the heap really gives, header and rounding included). It does include everything the
// build needs and the map keeps: the obstacle's tape and its query form (kernel/query_tape.hpp),
// each contact constraint's hash-consed DAG while it is appended to the tape (docs/maps.md
// "Build memory"), and every scratch array of the construction while it lives; not the
// structures a map makes at its first scattered classification (kernel/short_circuit.hpp, the
// translation index), nor the set obstacle() makes from the tape when first asked for (this
// bench asks, after the build, for the composition columns). target = thesis MB / 20 (issue #16
// item 4).
#include "bench/bench_timing.hpp"
#include "bench/plot/bench_plot.hpp"
#include "orienteer/kernel/set_composition.hpp"
#include "orienteer/kernel/tape.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;

namespace {

using orienteer::bench::median;
using orienteer::bench::now;

struct Case {
    const char* label;
    const char* file;
    std::vector<std::string> dofs; ///< nomad DOFs kept (others absent: the map sliced there)
    double thesisSeconds;
    double thesisMb;
    const char* bounded;
    /// The thesis's input composition (Table 6.5: obstacle / nomad, products x flats).
    const char* thesisInput;
};

Scene variant(const Case& c) {
    const std::string path = std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + c.file;
    std::ifstream in(path);
    nlohmann::json j = nlohmann::json::parse(in);
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& d : j["nomads"][0]["dofs"])
        if (std::find(c.dofs.begin(), c.dofs.end(), d["name"].get<std::string>()) != c.dofs.end())
            kept.push_back(d);
    j["nomads"][0]["dofs"] = kept;
    if (j["nomads"][0].contains("initial")) j["nomads"][0].erase("initial");
    return parseScene(j.dump(), path);
}

/// Our input composition in the thesis's terms: convex products and their flats (facets),
/// grouped as Table 6.5 writes them ("1x5,10x4").
std::string composition(const std::vector<ConvexPiece>& pieces) {
    std::map<std::size_t, int, std::greater<>> byFlats;
    for (const ConvexPiece& p : pieces)
        ++byFlats[p.halfspaces.size()];
    std::string out;
    for (const auto& [flats, products] : byFlats)
        out += (out.empty() ? "" : ",") + std::to_string(products) + "x" + std::to_string(flats);
    return out;
}

std::string inputComposition(const Scene& scene) {
    std::vector<ConvexPiece> obstacle;
    for (std::size_t o = 0; o < scene.obstacles.size(); ++o)
        for (ConvexPiece& p : obstaclePieces(scene, o))
            obstacle.push_back(std::move(p));
    return composition(obstacle) + " / " + composition(movingPieces(scene, MovingRef{}));
}

namespace plot = orienteer::bench::plot;

/// One Table 6.6 row for the chart: thesis s / build s, thesis MB / peak MB (< 0: unknown).
struct Ratio {
    std::string row;
    double speedup, memory;
};

void plotRatios(const std::vector<Ratio>& ratios, const std::string& dir) {
    plot::Chart c;
    c.title = "Table 6.6: thesis / ours per row (precise maps)";
    c.xTitle = "Table 6.6 row";
    c.yTitle = "ratio, thesis / ours";
    c.logY = c.pointsOnly = true;
    c.height = 720;
    plot::Series speed{"build time: thesis s / ours", {}, {}, plot::colour(0), false};
    plot::Series memory{
        "peak memory: thesis MB / ours (target 20)", {}, {}, plot::colour(1), false};
    for (std::size_t i = 0; i < ratios.size(); ++i) {
        c.xLabels.emplace_back(static_cast<double>(i), ratios[i].row);
        speed.x.push_back(static_cast<double>(i));
        speed.y.push_back(ratios[i].speedup);
        if (ratios[i].memory > 0)
            memory.x.push_back(static_cast<double>(i)), memory.y.push_back(ratios[i].memory);
    }
    c.series = {speed, memory};
    plot::save(c, dir, "table6_6.png");
}

} // namespace

int main(int argc, char** argv) {
    const std::string plotDir = plot::takePlotDir(argc, argv);
    if (argc > 1) {
        std::fprintf(stderr, "usage: %s [--plot DIR]\n", argv[0]);
        return 2;
    }
    std::vector<Ratio> ratios;
    // Every row of Table 6.6, in its order. "B?" is the thesis's bounded hint; our mapmaker
    // always knows the bodies are bounded (docs/scene-format.md requires it), so a U row runs
    // the same build as its B twin: only the thesis's figures differ.
    const std::vector<Case> cases = {
        {"Cuboids", "cuboids.json", {"x", "y", "z"}, 0.28, 0.6, "B", "1x6 / 1x6"},
        {"Cuboids", "cuboids.json", {"x", "y", "z"}, 0.42, 1.3, "U", "1x6 / 1x6"},
        {"3-D Plunger & shaft",
         "plunger_shaft_3d.json",
         {"x", "y", "z"},
         9.69,
         1.3,
         "B",
         "1x13,2x6 / 5x6"},
        {"3-D Plunger & shaft",
         "plunger_shaft_3d.json",
         {"x", "y", "z"},
         15.42,
         5.6,
         "U",
         "1x13,2x6 / 5x6"},
        {"Rectangles", "rectangles.json", {"x", "y", "theta"}, 0.42, 3.7, "B", "1x4 / 1x4"},
        {"Rectangles", "rectangles.json", {"x", "y", "theta"}, 0.46, 5.5, "U", "1x4 / 1x4"},
        {"2-D Housing & catch (simpl.)",
         "housing_catch_2d.json",
         {"x", "y", "theta"},
         10.76,
         8.2,
         "U",
         "1x5,10x4 / 2x5,2x4"},
        {"2-D Housing & catch (polyg.)",
         "housing_catch_2d_polygonised.json",
         {"x", "y", "theta"},
         25.45,
         7.6,
         "U",
         "1x7,5x4,5x3,2x2,2x1 / 2x14,2x5"},
        {"Cuboids", "cuboids.json", {"x", "y", "z", "phi"}, 6.14, 3.6, "U", "1x6 / 1x6"},
        {"Cuboids",
         "cuboids.json",
         {"x", "y", "z", "phi", "theta", "psi"},
         12.90,
         16.3,
         "U",
         "1x6 / 1x6"},
        {"3-D Plunger head & shaft head",
         "plunger_heads_3d.json",
         {"x", "y", "z", "phi", "theta", "psi"},
         70.90,
         76.8,
         "U*",
         "1x9 / 1x13"},
        {"3-D Plunger & shaft",
         "plunger_shaft_3d.json",
         {"x", "y", "z", "phi", "theta", "psi"},
         98.37,
         301.2,
         "U*",
         "1x13,2x6 / 5x6"},
        {"3-D Housing & catch (simpl.)",
         "housing_catch_3d_6dof.json",
         {"x", "y", "z", "phi", "theta", "psi"},
         131.81,
         354.1,
         "U*",
         "1x7,10x6 / 2x7,2x6"},
        {"3-D Housing & catch (polyg.)",
         "housing_catch_3d_polygonised.json",
         {"x", "y", "z", "phi", "theta", "psi"},
         416.99,
         881.6,
         "U",
         "1x9,5x6,5x5,2x4,2x3 / 2x16,2x7"},
    };
    std::printf("%-30s %-20s %3s | %9s %9s | %9s %7s %7s %7s | %9s %9s %9s | %6s %6s %5s %7s | "
                "%7s %7s %7s %9s | %s\n",
                "case", "DOFs", "B?", "thesis s", "thesis MB", "build s", "speedup", "peak MB",
                "target", "flats(th)", "prims(th)", "maxprim", "stored", "nodes", "pairs",
                "clauses", "cold us", "near us", "drag us", "batch/FCL",
                "input: thesis | ours (obstacle / nomad, products x flats)");
    std::map<std::string, orienteer::kernel::SetComposition> ours;
    for (std::size_t ci = 0; ci < cases.size(); ++ci) {
        const Case& c = cases[ci];
        Scene scene;
        try {
            scene = variant(c);
        } catch (const std::exception& e) {
            std::printf("%-30s skipped: %s\n", c.label, e.what());
            continue;
        }
        std::vector<double> times;
        std::unique_ptr<PreciseMap> map;
        // Five builds, or one when a build takes minutes (the 6-DOF housing & catch).
        for (int rep = 0; rep < (times.empty() || times[0] < 20 ? 5 : 1); ++rep) {
            map.reset();
            const double t0 = now();
            auto m = std::make_unique<PreciseMap>(PreciseMap::build(scene));
            times.push_back(now() - t0);
            map = std::move(m);
        }
        std::string dofs;
        for (const auto& d : c.dofs)
            dofs += (dofs.empty() ? "" : ",") + d;
        // Queries: cold (scattered) and near a previous query (a slider drag).
        std::mt19937 rng(1);
        const std::size_t n = 20000, d = scene.dofs.size();
        std::vector<double> flat(n * d);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t k = 0; k < d; ++k)
                flat[i * d + k] =
                    std::uniform_real_distribution<double>(scene.dofs[k].lo, scene.dofs[k].hi)(rng);
        std::vector<double> cold, near;
        volatile int sink = 0;
        for (std::size_t i = 0; i < 2000; ++i) {
            std::span<const double> q(flat.data() + i * d, d);
            double t0 = now();
            sink = sink + static_cast<int>(map->classify(q));
            cold.push_back(now() - t0);
        }
        // Surface points: bisection between a safe and a prohibited configuration.
        std::vector<std::vector<double>> surface;
        {
            std::vector<std::size_t> safe, prohibited;
            for (std::size_t i = 0; i < n && (safe.size() < 20 || prohibited.size() < 20); ++i) {
                const auto k = map->classify(std::span<const double>(flat.data() + i * d, d));
                (k == Classification::Safe ? safe : prohibited).push_back(i);
            }
            for (std::size_t j = 0; j < std::min(safe.size(), prohibited.size()); ++j) {
                std::vector<double> a(flat.begin() + safe[j] * d, flat.begin() + safe[j] * d + d);
                std::vector<double> b(flat.begin() + prohibited[j] * d,
                                      flat.begin() + prohibited[j] * d + d);
                for (int it = 0; it < 60; ++it) {
                    std::vector<double> m(d);
                    for (std::size_t k = 0; k < d; ++k)
                        m[k] = 0.5 * (a[k] + b[k]);
                    (map->classify(m) == Classification::Safe ? a : b) = m;
                }
                surface.push_back(a);
            }
        }
        std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
        for (const auto& s : surface)
            for (int i = 0; i < 100; ++i) {
                std::vector<double> q = s;
                for (std::size_t k = 0; k < d; ++k)
                    q[k] = std::clamp(q[k] + jitter(rng) * (scene.dofs[k].hi - scene.dofs[k].lo),
                                      scene.dofs[k].lo, scene.dofs[k].hi);
                double t0 = now();
                sink = sink + static_cast<int>(map->classify(q));
                near.push_back(now() - t0);
            }
        std::vector<double> drag;
        for (std::size_t j = 0; j < surface.size(); ++j) {
            const std::size_t k = j % d;
            const double step = (scene.dofs[k].hi - scene.dofs[k].lo) / 2000;
            for (int i = -100; i <= 100; ++i) {
                std::vector<double> q = surface[j];
                q[k] = std::clamp(q[k] + i * step, scene.dofs[k].lo, scene.dofs[k].hi);
                double t0 = now();
                sink = sink + static_cast<int>(map->classify(q));
                drag.push_back(now() - t0);
            }
        }
        if (near.empty()) near.push_back(0); // no prohibited configuration found
        if (drag.empty()) drag.push_back(0);
        std::vector<Classification> out(n);
        double t0 = now();
        map->classifyBatch(flat, out);
        const double batch = now() - t0;
        const InterferenceChecker checker(scene);
        t0 = now();
        for (std::size_t i = 0; i < n; ++i) {
            Configuration q;
            q.values.assign(flat.begin() + i * d, flat.begin() + (i + 1) * d);
            sink = sink + static_cast<int>(checker.classify(q));
        }
        const double fcl = now() - t0;
        const double build = median(times);
        char peak[32] = "?";
        if (const auto bytes = map->buildInfo().peakBytes)
            std::snprintf(peak, sizeof peak, "%.2f",
                          static_cast<double>(*bytes) / (1024.0 * 1024.0));
        const auto tree = orienteer::kernel::composition(map->obstacle());
        ours[std::string(c.label) + " " + dofs] = tree;
        std::printf("%-30s %-20s %3s | %9.2f %9.1f | %9.4f %7.0f %7s %7.2f | %9.3g %9.3g %9.3g | "
                    "%6zu %6zu %5zu %7zu | %7.1f %7.2f %7.2f %9.2f | %s | %s\n",
                    c.label, dofs.c_str(), c.bounded, c.thesisSeconds, c.thesisMb, build,
                    c.thesisSeconds / build, peak, c.thesisMb / 20, tree.flats, tree.primitives,
                    tree.maxPrimitiveFlats, map->obstacle().flatCount(),
                    map->obstacle().nodeCount(), map->buildInfo().piecePairs, map->tape().size(),
                    median(cold) * 1e6, median(near) * 1e6, median(drag) * 1e6, fcl / batch,
                    c.thesisInput, inputComposition(scene).c_str());
        std::fflush(stdout);
        const auto bytes = map->buildInfo().peakBytes;
        ratios.push_back({std::string(c.label) + " (" + dofs + ")", c.thesisSeconds / build,
                          bytes ? c.thesisMb * 1024 * 1024 / static_cast<double>(*bytes) : -1});
    }
    // Table 6.4 (bounded convex cases): the set-tree composition of the thesis's C-space
    // obstacle next to ours, both counted over the complete tree.
    struct Composition {
        const char* row;
        const char* key;
        double flats, prims, maxPrim;
    };
    const Composition table64[] = {
        {"rectangle/rectangle x y theta", "Rectangles x,y,theta", 128, 32, 6},
        {"cuboid/cuboid x y z", "Cuboids x,y,z", 240, 240, 1},
        {"cuboid/cuboid x y z theta", "Cuboids x,y,z,phi", 18720, 1536, 23},
        {"cuboid/cuboid x y z phi theta psi", "Cuboids x,y,z,phi,theta,psi", 89376, 1536, 103},
    };
    std::printf("\nTable 6.4, bounded convex cases (complete tree):\n%-36s | %9s %9s %7s | %9s "
                "%9s %7s\n",
                "case", "thesis fl", "prims", "maxprim", "ours fl", "prims", "maxprim");
    for (const Composition& r : table64) {
        const auto it = ours.find(r.key);
        if (it == ours.end()) continue;
        std::printf("%-36s | %9.0f %9.0f %7.0f | %9.0f %9.0f %7.0f\n", r.row, r.flats, r.prims,
                    r.maxPrim, it->second.flats, it->second.primitives,
                    it->second.maxPrimitiveFlats);
    }
    if (!plotDir.empty()) plotRatios(ratios, plotDir);
    return 0;
}
