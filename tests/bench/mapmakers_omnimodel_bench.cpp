// Thesis Appendix B (Tables B.1–B.3) and Figures 5.20–5.29, 5.33–5.35 as tables: time, contact %
// by volume and peak memory of the five omnimodel projections against depth, the thesis's
// seconds (SG Onyx, 150 MHz R4400; B.3 on an SG Origin, 2000) beside ours with the speed-up.
//
//   mapmakers_omnimodel_bench [--reps N] [--threads N] [--max-seconds S] [--quick]
//
// Every cell runs in a forked child (omnimodel built, then projected), which reports its time
// (steady clock around project()), contact %, leaves, the map's node bytes and the projection's
// own peak heap use (the map's peak_memory_mb, counted by the counting allocator:
// kernel/memory_meter.hpp). The thesis's "max. resident set size" (§5.12.2) included the
// process's baseline; the omnimodel's own build peak is printed once instead. Time is the median of
// --reps runs (default 3; a cell slower than 5 s runs once). --threads: threads per projection
// (default 2, every core here); the 1 → 2 thread speed-up is measured on the deepest row of each
// table.
// --max-seconds: once a method's cell takes longer, its deeper cells are skipped (default 120).
// --quick: depths up to 7 (2-D) and 5 (3-D) only. Google Benchmark flags (--benchmark_*) run the
// registered micro-benchmarks instead.
//
// Cases: the thesis scenes of resources/scenes. The workspace resolution is the default (side =
// translational C side, §5.12.3). Figure 5.34's "3-D medium spheres with two translational
// DOFs" is medium_spheres_3d with its z DOF pinned at 0.
#include "orienteer/kernel/memory_meter.hpp"
#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;

namespace {

Scene sceneFile(const char* file) {
    return loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file);
}

const ProjectionMethod kMethods[5] = {ProjectionMethod::CollDetPoint, ProjectionMethod::CollDetBox,
                                      ProjectionMethod::CollDetBSD, ProjectionMethod::IsotropicBSD,
                                      ProjectionMethod::LCollDetBSD};

struct Run {
    double seconds = 0;
    double contact = 0; ///< % of the C-space volume
    double leaves = 0;
    double nodeKb = 0;  ///< the map's nodes, kB
    double peakMb = -1; ///< the build's own peak heap use; < 0: unavailable
    bool ok = false;
};

double mb(std::optional<std::size_t> bytes) {
    return bytes ? static_cast<double>(*bytes) / (1024.0 * 1024.0) : -1.0;
}

/// One projection in a forked child (fresh peak memory, no thread pool shared with the parent).
/// method nullopt: only build the omnimodel (the process baseline).
Run runChild(const Scene& scene, std::optional<ProjectionMethod> m, int depth, unsigned threads) {
    int fd[2];
    if (pipe(fd) != 0) return {};
    const pid_t pid = fork();
    if (pid == 0) {
        close(fd[0]);
        Run r;
        std::optional<Omnimodel> built;
        {
            const orienteer::kernel::memory::PeakScope memory;
            built.emplace(Omnimodel::fromScene(scene));
            r.peakMb = mb(memory.peakBytes());
        }
        const Omnimodel& om = *built;
        if (m) {
            ProjectionOptions o;
            o.method = *m;
            o.depth = depth;
            o.threads = threads;
            const auto t0 = std::chrono::steady_clock::now();
            const auto map = project(om, o);
            r.seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            r.contact = 100.0 * map->volumeFraction(CellTree::Kind::Contact);
            r.leaves = static_cast<double>(map->leafCount());
            r.nodeKb = static_cast<double>(map->nodes().size() * sizeof(CellTree::Node)) / 1024;
            const std::string peak = map->stats().entries.at("peak_memory_mb");
            r.peakMb = peak == "unavailable" ? -1.0 : std::stod(peak);
        }
        r.ok = true;
        const ssize_t n = write(fd[1], &r, sizeof r);
        _exit(n == static_cast<ssize_t>(sizeof r) ? 0 : 1);
    }
    close(fd[1]);
    Run r;
    if (read(fd[0], &r, sizeof r) != static_cast<ssize_t>(sizeof r)) r.ok = false;
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return r;
}

Run median(const Scene& scene, ProjectionMethod m, int depth, unsigned threads, int reps) {
    std::vector<Run> runs{runChild(scene, m, depth, threads)};
    if (runs[0].seconds < 5)
        for (int i = 1; i < reps; ++i)
            runs.push_back(runChild(scene, m, depth, threads));
    std::sort(runs.begin(), runs.end(),
              [](const Run& a, const Run& b) { return a.seconds < b.seconds; });
    return runs[runs.size() / 2];
}

struct Case {
    const char* key;   ///< table / figure label
    const char* title; ///< what it is
    Scene scene;
    int lo, hi;                                ///< depths
    std::map<int, std::vector<double>> thesis; ///< depth → thesis seconds per method (−1: none)
};

std::vector<Case> cases(bool quick) {
    Scene med3d2 = sceneFile("medium_spheres_3d.json");
    for (Dof& d : med3d2.dofs)
        if (d.fullName == "ball.z") d.lo = d.hi = 0;
    const int hi2 = quick ? 7 : 9, hi3 = quick ? 5 : 6;
    return {
        {"B.1 / Fig. 5.23-5.26, 5.28, 5.33",
         "2-D medium spheres, 2 DOFs",
         sceneFile("medium_spheres_2d.json"),
         3,
         hi2,
         {{4, {1, 2, 4, 1, 2}},
          {5, {8, 10, 15, 7, 10}},
          {6, {38, 52, 62, 34, 164}},
          {7, {181, 242, 225, 653, 124}},
          {8, {808, 1032, 781, 424, -1}},
          {9, {3634, 4781, 2727, 2553, 1501}}}},
        {"B.2 / Fig. 5.29",
         "2-D big spheres, 2 DOFs",
         sceneFile("big_spheres_2d.json"),
         3,
         hi2,
         {{3, {0, 1, 2, 1, 1}},
          {4, {4, 6, 12, 8, 8}},
          {5, {25, 34, 56, 34, 34}},
          {6, {125, 177, 194, 671, 402}},
          {7, {557, 773, 2378, 2611, 1449}},
          {8, {2322, 3198, 7834, 10579, 4752}}}},
        {"B.3 / Fig. 5.35",
         "3-D medium spheres, 3 translational DOFs (thesis: SG Origin)",
         sceneFile("medium_spheres_3d.json"),
         3,
         hi3,
         {{3, {18, 23, 33, 11, 18}},
          {4, {217, 322, 571, 225, 332}},
          {5, {2286, 3960, 6287, 3011, 3431}},
          {6, {23407, 40785, 57278, 32518, 30193}}}},
        {"Fig. 5.20-5.22",
         "2-D gen-poly touch-latch, 2 DOFs",
         sceneFile("touch_latch_2d.json"),
         3,
         hi2,
         {}},
        {"Fig. 5.27", "2-D small spheres, 2 DOFs", sceneFile("small_spheres_2d.json"), 3, hi2, {}},
        {"Fig. 5.34",
         "3-D medium spheres, 2 translational DOFs (z pinned at 0)",
         med3d2,
         3,
         hi2,
         {}},
    };
}

void printCase(const Case& c, int reps, unsigned threads, double maxSeconds) {
    const Run base = runChild(c.scene, std::nullopt, 0, threads);
    std::printf("\n%s — %s; %u thread(s), time median of %d (1 when > 5 s); omnimodel build "
                "peak %.3f MB\n",
                c.key, c.title, threads, reps, base.peakMb);
    std::map<int, std::vector<Run>> rows;
    std::vector<bool> stopped(5, false);
    for (int depth = c.lo; depth <= c.hi; ++depth) {
        auto& row = rows[depth];
        for (std::size_t i = 0; i < 5; ++i) {
            row.push_back(stopped[i] ? Run{} : median(c.scene, kMethods[i], depth, threads, reps));
            if (row.back().ok && row.back().seconds > maxSeconds) stopped[i] = true;
        }
    }
    const auto header = [&](const char* what) {
        std::printf("  %s\n  %-5s", what, "depth");
        for (ProjectionMethod m : kMethods)
            std::printf(" | %-24s", std::string(methodName(m)).c_str());
        std::printf("\n");
    };
    header(c.thesis.empty() ? "time, s" : "time, s: ours (thesis s, thesis/ours)");
    for (const auto& [depth, row] : rows) {
        std::printf("  %-5d", depth);
        const auto t = c.thesis.find(depth);
        for (std::size_t i = 0; i < 5; ++i) {
            char cell[64];
            if (!row[i].ok)
                std::snprintf(cell, sizeof cell, "skipped");
            else if (t == c.thesis.end() || t->second[i] < 0)
                std::snprintf(cell, sizeof cell, "%.4f", row[i].seconds);
            else
                std::snprintf(cell, sizeof cell, "%.4f (%g, %.0fx)", row[i].seconds, t->second[i],
                              t->second[i] / std::max(row[i].seconds, 1e-9));
            std::printf(" | %-24s", cell);
        }
        std::printf("\n");
    }
    header("contact % by volume");
    for (const auto& [depth, row] : rows) {
        std::printf("  %-5d", depth);
        for (std::size_t i = 0; i < 5; ++i)
            row[i].ok ? std::printf(" | %-24.4g", row[i].contact) : std::printf(" | %-24s", "-");
        std::printf("\n");
    }
    header("peak heap, MB (the build's own) / map nodes, kB / leaves");
    for (const auto& [depth, row] : rows) {
        std::printf("  %-5d", depth);
        for (std::size_t i = 0; i < 5; ++i) {
            char cell[64];
            if (row[i].ok && row[i].peakMb < 0)
                std::snprintf(cell, sizeof cell, "unavailable / %.1f / %.0f", row[i].nodeKb,
                              row[i].leaves);
            else if (row[i].ok)
                std::snprintf(cell, sizeof cell, "%.2f / %.1f / %.0f", row[i].peakMb, row[i].nodeKb,
                              row[i].leaves);
            else
                std::snprintf(cell, sizeof cell, "-");
            std::printf(" | %-24s", cell);
        }
        std::printf("\n");
    }
    std::fflush(stdout);
}

void printThreadSpeedup(const std::vector<Case>& cs, int reps) {
    std::printf("\n1 -> 2 threads (median of %d; 1 when > 5 s)\n", reps);
    for (const Case& c : cs) {
        if (c.thesis.empty()) continue;
        const int depth = c.hi - 1;
        for (ProjectionMethod m : kMethods) {
            const double one = median(c.scene, m, depth, 1, reps).seconds;
            const double two = median(c.scene, m, depth, 2, reps).seconds;
            std::printf("  %-16s depth %d %-13s 1 thread %.4f s, 2 threads %.4f s, speed-up "
                        "%.2fx\n",
                        c.key, depth, std::string(methodName(m)).c_str(), one, two, one / two);
            std::fflush(stdout);
        }
    }
}

void BM_Project(benchmark::State& state, ProjectionMethod m, int depth) {
    const Omnimodel om = Omnimodel::fromScene(sceneFile("medium_spheres_2d.json"));
    ProjectionOptions o;
    o.method = m;
    o.depth = depth;
    o.threads = 1;
    for (auto _ : state)
        benchmark::DoNotOptimize(project(om, o));
}

} // namespace

int main(int argc, char** argv) {
    bool gbench = false;
    for (int i = 1; i < argc; ++i)
        gbench |= std::strncmp(argv[i], "--benchmark_", 12) == 0;
    benchmark::Initialize(&argc, argv);
    int reps = 3;
    bool quick = false;
    unsigned threads = 2;
    double maxSeconds = 120;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
            reps = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--quick"))
            quick = true;
        else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
            threads = static_cast<unsigned>(std::max(1, std::atoi(argv[++i])));
        else if (!std::strcmp(argv[i], "--max-seconds") && i + 1 < argc)
            maxSeconds = std::atof(argv[++i]);
        else {
            std::fprintf(stderr, "usage: %s [--reps N] [--threads N] [--max-seconds S] [--quick]\n",
                         argv[0]);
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
    const std::vector<Case> cs = cases(quick);
    for (const Case& c : cs)
        printCase(c, reps, threads, maxSeconds);
    printThreadSpeedup(cs, reps);
    return 0;
}
