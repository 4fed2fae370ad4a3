// Thesis Appendix B (Tables B.1–B.3) and Figures 5.20–5.29, 5.33–5.35 as tables: time, contact %
// by volume and peak memory of the five omnimodel projections against depth, the thesis's
// seconds (SG Onyx, 150 MHz R4400; B.3 on an SG Origin, 2000) beside ours with the speed-up.
//
//   mapmakers_omnimodel_bench [--reps N] [--threads N] [--max-seconds S] [--quick] [--plot DIR]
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
// --quick: depths up to 7 (2-D) and 5 (3-D) only. --plot DIR: also write the thesis's figures as
// PNG charts into DIR (fig5_20.png ...; Appendix B's seconds dashed beside ours). Google Benchmark
// flags (--benchmark_*) run the registered micro-benchmarks instead.
//
// First §5.12's bitten-sphere series (Figs 5.30–5.32), scenes generated from
// resources/scenes/bitten_sphere_2d.json: a medium disc (the template's obstacle disc) with n tiny
// discs (the template's bite radius) centred on its perimeter at random angles (seed 1) cut
// away; nomads a small disc (radius 0.1) and a medium one (the obstacle's size). Fig. 5.31
// swaps a large obstacle and a small nomad, Fig. 5.32 a complex (16 bites) and a plain disc.
//
// Cases: the thesis scenes of resources/scenes. The workspace resolution is the default (side =
// translational C side, §5.12.3). Figure 5.34's "3-D medium spheres with two translational
// DOFs" is medium_spheres_3d with its z DOF pinned at 0.
#include "bench/plot/bench_plot.hpp"
#include "orienteer/kernel/memory_meter.hpp"
#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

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
#include <random>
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

using Rows = std::map<int, std::vector<Run>>; ///< depth → one Run per method (kMethods order)

Rows printCase(const Case& c, int reps, unsigned threads, double maxSeconds) {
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
    return rows;
}

enum class Measured { Time, Contact, Memory };

/// One thesis figure drawn from a case's rows: the measured quantity of the five methods
/// against depth; `thesis` adds the case's Appendix B seconds (dashed, same colours).
struct Figure {
    const char* file;
    const char* caption;
    Measured what;
    bool logY;
    bool thesis;
};

std::vector<Figure> figuresOf(const Case& c) {
    const std::string key = c.key;
    if (key.starts_with("B.1"))
        return {{"fig5_23.png", "Figure 5.23: % contact vs. depth, 2-D medium spheres",
                 Measured::Contact, false, false},
                {"fig5_24.png", "Figure 5.24: % contact vs. depth, 2-D medium spheres (log)",
                 Measured::Contact, true, false},
                {"fig5_25.png", "Figure 5.25: time vs. depth, 2-D medium spheres (log)",
                 Measured::Time, true, true},
                {"fig5_26.png", "Figure 5.26: peak memory vs. depth, 2-D medium spheres",
                 Measured::Memory, false, false},
                {"fig5_28.png", "Figure 5.28: time vs. depth, 2-D medium spheres", Measured::Time,
                 false, true},
                {"fig5_33.png", "Figure 5.33: time vs. depth, 2-D medium spheres, 2 DOFs (log)",
                 Measured::Time, true, false}};
    if (key.starts_with("B.2"))
        return {{"fig5_29.png", "Figure 5.29: time vs. depth, 2-D big spheres", Measured::Time,
                 false, true}};
    if (key.starts_with("B.3"))
        return {{"fig5_35.png", "Figure 5.35: time vs. depth, 3-D medium spheres, 3 DOFs (log)",
                 Measured::Time, true, true}};
    if (key.starts_with("Fig. 5.20"))
        return {{"fig5_20.png", "Figure 5.20: % contact vs. depth, 2-D touch-latch",
                 Measured::Contact, false, false},
                {"fig5_21.png", "Figure 5.21: time vs. depth, 2-D touch-latch (log)",
                 Measured::Time, true, false},
                {"fig5_22.png", "Figure 5.22: peak memory vs. depth, 2-D touch-latch",
                 Measured::Memory, false, false}};
    if (key.starts_with("Fig. 5.27"))
        return {{"fig5_27.png", "Figure 5.27: time vs. depth, 2-D small spheres (log)",
                 Measured::Time, true, false}};
    if (key.starts_with("Fig. 5.34"))
        return {{"fig5_34.png", "Figure 5.34: time vs. depth, 3-D medium spheres, 2 DOFs (log)",
                 Measured::Time, true, false}};
    return {};
}

void plotCase(const Case& c, const Rows& rows, const std::string& dir) {
    namespace plot = orienteer::bench::plot;
    for (const Figure& f : figuresOf(c)) {
        plot::Chart chart;
        chart.title = f.caption;
        chart.xTitle = "depth of division";
        chart.yTitle = f.what == Measured::Time      ? "time, s"
                       : f.what == Measured::Contact ? "CONTACT, % of C-space volume"
                                                     : "peak heap of the projection, MB";
        chart.logY = f.logY;
        chart.layered = f.what == Measured::Contact; // four methods agree on contact %
        chart.y2Title = "thesis time, s (Appendix B)";
        for (std::size_t i = 0; i < 5; ++i) {
            plot::Series ours{std::string(methodName(kMethods[i])), {}, {}, plot::colour(i), false};
            // Linear axis: the thesis's seconds on their own (right-hand) scale.
            plot::Series thesis{ours.name + " (thesis)", {}, {}, plot::colour(i), true, !f.logY};
            for (const auto& [depth, row] : rows) {
                const Run& r = row[i];
                const double y = f.what == Measured::Time      ? r.seconds
                                 : f.what == Measured::Contact ? r.contact
                                                               : r.peakMb;
                if (r.ok && y >= 0) ours.x.push_back(depth), ours.y.push_back(y);
                const auto t = c.thesis.find(depth);
                if (f.thesis && t != c.thesis.end() && t->second[i] >= 0)
                    thesis.x.push_back(depth), thesis.y.push_back(t->second[i]);
            }
            chart.series.push_back(ours);
            if (!thesis.x.empty()) chart.series.push_back(thesis);
        }
        plot::save(chart, dir, f.file);
    }
}

// §5.12 "The effect of obstacle complexity" and "swapping obstacle and nomad sets".
namespace bitten {

using nlohmann::json;
namespace plot = orienteer::bench::plot;

struct Template {
    json scene;          ///< bitten_sphere_2d.json
    json disc;           ///< its medium disc: {"ball": {"center", "radius"}}
    double biteRadius{}; ///< radius of its first bite
};

Template load() {
    const std::string path =
        std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + "bitten_sphere_2d.json";
    std::ifstream in(path);
    Template t{json::parse(in), {}, 0};
    json shape = t.scene["obstacles"][0]["shape"];
    while (shape.contains("difference")) {
        t.biteRadius = shape["difference"][1]["ball"]["radius"].get<double>();
        shape = shape["difference"][0];
    }
    t.disc = shape;
    t.scene["nomads"][0].erase("initial");
    return t;
}

json disc(double radius) {
    return {{"ball", {{"center", {0, 0}}, {"radius", radius}}}};
}

/// The template's medium disc minus n tiny discs centred on its perimeter (deterministic).
json bitten(const Template& t, int n) {
    if (n == 0) return t.disc;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> angle(0, 2 * M_PI);
    const double r = t.disc["ball"]["radius"].get<double>();
    const double cx = t.disc["ball"]["center"][0].get<double>();
    const double cy = t.disc["ball"]["center"][1].get<double>();
    json bites = json::array();
    for (int i = 0; i < n; ++i) {
        const double a = angle(rng);
        bites.push_back({{"ball",
                          {{"center", {cx + r * std::cos(a), cy + r * std::sin(a)}},
                           {"radius", t.biteRadius}}}});
    }
    return {{"difference", {t.disc, {{"union", bites}}}}};
}

Scene scene(const Template& t, const json& obstacle, const json& nomad, const std::string& name) {
    json j = t.scene;
    j["name"] = name;
    j["obstacles"][0]["shape"] = obstacle;
    j["nomads"][0]["shape"] = nomad;
    return parseScene(j.dump(), name);
}

/// Fig. 5.30: time vs bites for three methods and two nomads; Figs 5.31/5.32: time vs depth for
/// an obstacle / nomad pair and the same pair swapped.
void run(bool quick, int reps, unsigned threads, const std::string& plotDir) {
    const Template t = load();
    const ProjectionMethod methods[3] = {ProjectionMethod::CollDetBox,
                                         ProjectionMethod::IsotropicBSD,
                                         ProjectionMethod::LCollDetBSD};
    const double medium = t.disc["ball"]["radius"].get<double>(), small = 0.1;
    const int depth = quick ? 6 : 7;
    const std::vector<int> bites = {0, 4, 8, 12, 16, 20, 24, 28, 32};
    std::printf("\nFig. 5.30 — bitten disc (radius %g, bites of radius %g) against a disc nomad; "
                "depth %d, time s (median of %d)\n  %-5s",
                medium, t.biteRadius, depth, reps, "bites");
    plot::Chart c30;
    c30.title =
        "Figure 5.30: time vs. bites taken from the obstacle, depth " + std::to_string(depth);
    c30.xTitle = "number of discs subtracted from the obstacle";
    c30.yTitle = "time, s";
    for (const double nomad : {small, medium})
        for (ProjectionMethod m : methods) {
            std::printf(
                " | %-22s",
                (std::string(methodName(m)) + (nomad == small ? " small" : " medium")).c_str());
            c30.series.push_back({std::string(methodName(m)) + ", " +
                                      (nomad == small ? "small" : "medium") + " nomad",
                                  {},
                                  {},
                                  plot::colour(c30.series.size()),
                                  false});
        }
    std::printf("\n");
    for (const int n : bites) {
        std::printf("  %-5d", n);
        std::size_t k = 0;
        for (const double nomad : {small, medium})
            for (ProjectionMethod m : methods) {
                const Run r =
                    median(scene(t, bitten(t, n), disc(nomad), "bitten"), m, depth, threads, reps);
                std::printf(" | %-22.4f", r.seconds);
                if (r.ok) c30.series[k].x.push_back(n), c30.series[k].y.push_back(r.seconds);
                ++k;
            }
        std::printf("\n");
        std::fflush(stdout);
    }
    if (!plotDir.empty()) plot::save(c30, plotDir, "fig5_30.png");

    // Figs 5.31 / 5.32: one method, a pair and the pair swapped, against depth.
    struct Swap {
        const char* fig;
        const char* file;
        ProjectionMethod method;
        json a, b; ///< obstacle a / nomad b, then swapped
        const char* aName;
        const char* bName;
    };
    const Swap swaps[2] = {{"Figure 5.31", "fig5_31.png", ProjectionMethod::LCollDetBSD,
                            disc(medium), disc(0.5), "large disc", "small disc"},
                           {"Figure 5.32", "fig5_32.png", ProjectionMethod::IsotropicBSD,
                            bitten(t, 16), disc(medium), "bitten disc (16 bites)", "plain disc"}};
    for (const Swap& s : swaps) {
        std::printf("\n%s — %s, obstacle and nomad swapped: time s (median of %d)\n  %-5s | "
                    "%-36s | %-36s\n",
                    s.fig, std::string(methodName(s.method)).c_str(), reps, "depth",
                    (std::string("obstacle ") + s.aName + ", nomad " + s.bName).c_str(),
                    (std::string("obstacle ") + s.bName + ", nomad " + s.aName).c_str());
        plot::Chart c;
        c.title = std::string(s.fig) + ": " + std::string(methodName(s.method)) +
                  ", obstacle and nomad swapped";
        c.xTitle = "depth of division";
        c.yTitle = "time, s";
        c.logY = true;
        c.series = {{std::string("obstacle ") + s.aName + ", nomad " + s.bName,
                     {},
                     {},
                     plot::colour(0),
                     false},
                    {std::string("obstacle ") + s.bName + ", nomad " + s.aName,
                     {},
                     {},
                     plot::colour(1),
                     false}};
        for (int d = 3; d <= depth; ++d) {
            const Run one = median(scene(t, s.a, s.b, "swap"), s.method, d, threads, reps);
            const Run two = median(scene(t, s.b, s.a, "swapped"), s.method, d, threads, reps);
            std::printf("  %-5d | %-36.4f | %-36.4f\n", d, one.seconds, two.seconds);
            std::fflush(stdout);
            if (one.ok) c.series[0].x.push_back(d), c.series[0].y.push_back(one.seconds);
            if (two.ok) c.series[1].x.push_back(d), c.series[1].y.push_back(two.seconds);
        }
        if (!plotDir.empty()) plot::save(c, plotDir, s.file);
    }
}

} // namespace bitten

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
    const std::string plotDir = orienteer::bench::plot::takePlotDir(argc, argv);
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
            std::fprintf(stderr,
                         "usage: %s [--reps N] [--threads N] [--max-seconds S] [--quick] "
                         "[--plot DIR]\n",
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
    bitten::run(quick, reps, threads, plotDir);
    const std::vector<Case> cs = cases(quick);
    for (const Case& c : cs) {
        const Rows rows = printCase(c, reps, threads, maxSeconds);
        if (!plotDir.empty()) plotCase(c, rows, plotDir);
    }
    printThreadSpeedup(cs, reps);
    return 0;
}
