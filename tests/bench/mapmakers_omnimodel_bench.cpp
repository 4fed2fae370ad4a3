// Thesis Appendix B, Tables B.1–B.3: time of the five omnimodel projections against depth, with
// the thesis's seconds (SG Onyx / Origin, 2000) beside ours, the speed-up, contact % and leaves.
//
//   mapmakers_omnimodel_bench [--reps N] [--full] [--threads N]
//
// --reps: runs per cell (median quoted; default 3). --full: also the cells expected to take
// more than a minute here. --threads: threads for the table (default 1, as the thesis); the
// 1 → 2 thread speed-up is measured on one row per table afterwards. Google Benchmark flags
// (--benchmark_*) run the registered micro-benchmarks instead of/in addition to the table.
//
// Cases: the thesis scenes of resources/scenes (medium_spheres_2d, big_spheres_2d,
// medium_spheres_3d), built into omnimodels once per table; the workspace resolution is the
// default (side = translational C side, §5.12.3).
#include "orienteer/mapmakers/omnimodel.hpp"
#include "orienteer/mapmakers/projection.hpp"
#include "orienteer/mapmakers/scene_loader.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;

namespace {

Omnimodel sceneOmnimodel(const char* file) {
    return Omnimodel::fromScene(
        loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file));
}

struct Table {
    const char* title;
    const char* scene;                         ///< resources/scenes file
    std::map<int, std::vector<double>> thesis; ///< depth → seconds per method (−1: not given)
    int fastMaxDepth;                          ///< deeper rows only with --full
};

std::vector<Table> tables() {
    return {
        {"B.1 2-D medium spheres, 2 DOFs",
         "medium_spheres_2d.json",
         {{4, {1, 2, 4, 1, 2}},
          {5, {8, 10, 15, 7, 10}},
          {6, {38, 52, 62, 34, 164}},
          {7, {181, 242, 225, 653, 124}},
          {8, {808, 1032, 781, 424, -1}},
          {9, {3634, 4781, 2727, 2553, 1501}}},
         9},
        {"B.2 2-D big spheres, 2 DOFs",
         "big_spheres_2d.json",
         {{3, {0, 1, 2, 1, 1}},
          {4, {4, 6, 12, 8, 8}},
          {5, {25, 34, 56, 34, 34}},
          {6, {125, 177, 194, 671, 402}},
          {7, {557, 773, 2378, 2611, 1449}},
          {8, {2322, 3198, 7834, 10579, 4752}}},
         8},
        {"B.3 3-D medium spheres, 3 DOFs (thesis: SG Origin)",
         "medium_spheres_3d.json",
         {{3, {18, 23, 33, 11, 18}},
          {4, {217, 322, 571, 225, 332}},
          {5, {2286, 3960, 6287, 3011, 3431}},
          {6, {23407, 40785, 57278, 32518, 30193}}},
         5},
    };
}

const ProjectionMethod kMethods[5] = {ProjectionMethod::CollDetPoint, ProjectionMethod::CollDetBox,
                                      ProjectionMethod::CollDetBSD, ProjectionMethod::IsotropicBSD,
                                      ProjectionMethod::LCollDetBSD};

struct Run {
    double seconds;
    double contact;
    std::size_t leaves;
};

Run timeOnce(const Omnimodel& om, ProjectionMethod m, int depth, unsigned threads) {
    ProjectionOptions o;
    o.method = m;
    o.depth = depth;
    o.threads = threads;
    const auto t0 = std::chrono::steady_clock::now();
    const auto map = project(om, o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return {s, 100.0 * map->volumeFraction(CellTree::Kind::Contact), map->leafCount()};
}

Run median(const Omnimodel& om, ProjectionMethod m, int depth, unsigned threads, int reps) {
    std::vector<Run> runs;
    for (int i = 0; i < reps; ++i)
        runs.push_back(timeOnce(om, m, depth, threads));
    std::sort(runs.begin(), runs.end(),
              [](const Run& a, const Run& b) { return a.seconds < b.seconds; });
    return runs[runs.size() / 2];
}

void printTables(int reps, bool full, unsigned threads) {
    for (const Table& t : tables()) {
        const Omnimodel om = sceneOmnimodel(t.scene);
        std::printf("\nTable %s — median of %d, %u thread(s); cells: ours s (thesis s, speed-up)\n",
                    t.title, reps, threads);
        std::printf("%-5s", "depth");
        for (ProjectionMethod m : kMethods)
            std::printf(" | %-30s", std::string(methodName(m)).c_str());
        std::printf(" | contact%% leaves(BSD)\n");
        for (const auto& [depth, thesis] : t.thesis) {
            if (depth > t.fastMaxDepth && !full) continue;
            std::printf("%-5d", depth);
            Run bsd{};
            for (std::size_t i = 0; i < 5; ++i) {
                const Run r = median(om, kMethods[i], depth, threads, reps);
                if (kMethods[i] == ProjectionMethod::CollDetBSD) bsd = r;
                char cell[64];
                if (thesis[i] < 0)
                    std::snprintf(cell, sizeof cell, "%.4f (  -  )", r.seconds);
                else
                    std::snprintf(cell, sizeof cell, "%.4f (%g, %.0fx)", r.seconds, thesis[i],
                                  thesis[i] / std::max(r.seconds, 1e-9));
                std::printf(" | %-30s", cell);
                std::fflush(stdout);
            }
            std::printf(" | %.3f %zu\n", bsd.contact, bsd.leaves);
        }
    }
}

void printThreadSpeedup(int reps) {
    std::printf("\n1 → 2 threads (median of %d)\n", reps);
    struct Row {
        const char* name;
        const char* scene;
        int depth;
    };
    for (const Row& row : {Row{"B.1 medium 2-D", "medium_spheres_2d.json", 9},
                           Row{"B.2 big 2-D", "big_spheres_2d.json", 8},
                           Row{"B.3 medium 3-D", "medium_spheres_3d.json", 5}}) {
        const Omnimodel om = sceneOmnimodel(row.scene);
        for (ProjectionMethod m : kMethods) {
            const double one = median(om, m, row.depth, 1, reps).seconds;
            const double two = median(om, m, row.depth, 2, reps).seconds;
            std::printf("%-16s depth %d %-13s 1 thread %.4f s, 2 threads %.4f s, speed-up %.2fx\n",
                        row.name, row.depth, std::string(methodName(m)).c_str(), one, two,
                        one / two);
        }
    }
}

void BM_Project(benchmark::State& state, ProjectionMethod m, int depth) {
    const Omnimodel om = sceneOmnimodel("medium_spheres_2d.json");
    for (auto _ : state)
        benchmark::DoNotOptimize(timeOnce(om, m, depth, 1));
}

} // namespace

int main(int argc, char** argv) {
    bool gbench = false;
    for (int i = 1; i < argc; ++i)
        gbench |= std::strncmp(argv[i], "--benchmark_", 12) == 0;
    benchmark::Initialize(&argc, argv);
    int reps = 3;
    bool full = false;
    unsigned threads = 1;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
            reps = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--full"))
            full = true;
        else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
            threads = static_cast<unsigned>(std::max(1, std::atoi(argv[++i])));
        else {
            std::fprintf(stderr, "usage: %s [--reps N] [--full] [--threads N]\n", argv[0]);
            return 2;
        }
    }
    if (gbench) {
        for (ProjectionMethod m : kMethods)
            benchmark::RegisterBenchmark(("B.1 depth 7 " + std::string(methodName(m))).c_str(),
                                         [m](benchmark::State& s) { BM_Project(s, m, 7); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
        benchmark::RunSpecifiedBenchmarks();
        benchmark::Shutdown();
        return 0;
    }
    printTables(reps, full, threads);
    printThreadSpeedup(reps);
    return 0;
}
