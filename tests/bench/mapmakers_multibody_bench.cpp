// Thesis Figures 7.2/7.3 (precise maps of 1–6 2-D 3-DOF nomads) and Figure 8.10 (2-D revolute
// manipulators of 1–6 links, with and without link–link interactions), convex and non-convex,
// as tables: build time (median of 5), peak memory (the build's own peak heap use as the map
// records it, counted by the counting allocator: kernel/memory_meter.hpp; -1 when unavailable),
// tree size, then the fitted growth
// exponents and classify latency / batch throughput on the two record maps next to FCL.
//
// Run: build/bin/mapmakers_multibody_bench [--plot DIR]   (prints the tables; about a minute)
// --plot DIR: also Figs 7.2, 7.3 and 8.10 as PNG charts (fig7_2.png, fig7_3.png, fig8_10.png),
// the thesis's quoted values (§7.3: m = 6; §8.5: N = 6 with link-link) as dashed points.
//
// Geometry follows the thesis's cases: convex bodies of 8 planes (octagons), non-convex bodies the
// union of an octagon and a 4-plane rectangle. Nomads sit on a ring among four blocks; links are
// 2 units long, the arm's base in the middle of four blocks that the first link can reach.
#include "bench/bench_timing.hpp"
#include "bench/plot/bench_plot.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;
using nlohmann::json;

namespace {

using orienteer::bench::median;
using orienteer::bench::now;

json octagon(double cx, double cy, double r) {
    json pts = json::array();
    for (int k = 0; k < 8; ++k) {
        const double a = (k + 0.5) * M_PI / 4;
        pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    return {{"hull", pts}};
}

json bodyShape(bool convex, double length, double width) {
    // Convex: one octagon stretched along x; non-convex: the octagon ∪ a crossbar rectangle.
    json pts = json::array();
    for (int k = 0; k < 8; ++k) {
        const double a = (k + 0.5) * M_PI / 4;
        pts.push_back({length / 2 * (1 + std::cos(a)), width / 2 * std::sin(a)});
    }
    json oct = {{"hull", pts}};
    if (convex) return oct;
    json bar = {{"box", {{length * 0.6, length * 0.8}, {-width * 1.2, width * 1.2}}}};
    return {{"union", {oct, bar}}};
}

// Four octagonal blocks on the diagonals at `distance` from the origin.
json blocks(double distance, double radius) {
    json obs = json::array();
    for (int i = 0; i < 4; ++i) {
        const double a = M_PI / 4 + i * M_PI / 2;
        obs.push_back({{"name", "block" + std::to_string(i)},
                       {"shape", octagon(distance * std::cos(a), distance * std::sin(a), radius)}});
    }
    return obs;
}

Scene nomadScene(int count, bool convex) {
    json nomads = json::array();
    for (int i = 0; i < count; ++i) {
        const double a = 2 * M_PI * i / 6;
        json dofs = json::array(
            {{{"name", "x"}, {"type", "translate"}, {"axis", "x"}, {"range", {-9, 9}}},
             {{"name", "y"}, {"type", "translate"}, {"axis", "y"}, {"range", {-9, 9}}},
             {{"name", "theta"}, {"type", "rotate"}, {"axis", "z"}, {"range", {-M_PI, M_PI}}}});
        nomads.push_back({{"name", "n" + std::to_string(i)},
                          {"shape", bodyShape(convex, 2.0, 1.0)},
                          {"dofs", dofs},
                          {"initial", {{"x", 3 * std::cos(a)}, {"y", 3 * std::sin(a)}}}});
    }
    json j = {{"name", "nomads"},
              {"workspace", {{"dims", 2}, {"box", {{-10, 10}, {-10, 10}}}}},
              {"obstacles", blocks(8.5, 1.5)},
              {"nomads", nomads},
              {"manipulators", json::array()}};
    return parseScene(j.dump(), "nomads");
}

Scene armScene(int links, bool convex, bool interactions) {
    json ls = json::array();
    for (int i = 0; i < links; ++i)
        ls.push_back({{"name", "l" + std::to_string(i)},
                      {"shape", bodyShape(convex, 2.0, 0.6)},
                      {"next", {2.0, 0}},
                      {"joint", {{"type", "revolute"}, {"axis", "z"}, {"range", {-2.5, 2.5}}}}});
    json arm = {{"name", "arm"},
                {"base", {0, 0}},
                {"self_collision", interactions ? "all" : "none"},
                {"links", ls}};
    json j = {{"name", "arm"},
              {"workspace", {{"dims", 2}, {"box", {{-14, 14}, {-14, 14}}}}},
              {"obstacles", blocks(2.4, 0.6)}, // within reach of the first link
              {"nomads", json::array()},
              {"manipulators", json::array({arm})}};
    return parseScene(j.dump(), "arm");
}

struct Measure {
    double seconds = 0;
    double peakMb = -1;
    std::size_t nodes = 0, flats = 0, pairs = 0;
};

// Build time as the median of 5; peak memory the largest of the 5 builds' own peaks.
Measure measure(const Scene& scene) {
    Measure m;
    std::vector<double> times;
    for (int rep = 0; rep < 5; ++rep) {
        const double t0 = now();
        const PreciseMap map = PreciseMap::build(scene);
        times.push_back(now() - t0);
        m.nodes = map.obstacle().nodeCount();
        m.flats = map.obstacle().flatCount();
        m.pairs = map.buildInfo().piecePairs;
        const auto peak = map.buildInfo().peakBytes;
        m.peakMb = std::max(m.peakMb, peak ? static_cast<double>(*peak) / (1024.0 * 1024.0) : -1.0);
    }
    m.seconds = median(times);
    return m;
}

// Least-squares slope of log(time) against log(count) over counts 2..6.
double exponent(const std::vector<double>& seconds) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (std::size_t i = 1; i < seconds.size(); ++i) {
        const double x = std::log(static_cast<double>(i + 1)), y = std::log(seconds[i]);
        sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void queries(const char* label, const Scene& scene) {
    const PreciseMap map = PreciseMap::build(scene);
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
        const double t0 = now();
        sink = sink + static_cast<int>(map.classify(q));
        cold.push_back(now() - t0);
    }
    std::vector<double> base(flat.begin(), flat.begin() + d);
    for (int i = 0; i < 2000; ++i) {
        std::vector<double> q = base;
        for (std::size_t k = 0; k < d; ++k)
            q[k] = std::clamp(q[k] + 1e-4 * ((i * 7 + k) % 13), scene.dofs[k].lo, scene.dofs[k].hi);
        const double t0 = now();
        sink = sink + static_cast<int>(map.classify(q));
        near.push_back(now() - t0);
    }
    std::vector<Classification> out(n);
    double t0 = now();
    map.classifyBatch(flat, out);
    const double batch = (now() - t0) / n;
    const InterferenceChecker checker(scene);
    t0 = now();
    for (std::size_t i = 0; i < n; ++i) {
        Configuration q;
        q.values.assign(flat.begin() + i * d, flat.begin() + (i + 1) * d);
        sink = sink + static_cast<int>(checker.classify(q));
    }
    const double fcl = (now() - t0) / n;
    std::printf("%-44s %3zu | %9.2f %9.2f | %9.2f %9.2f %8.1fx\n", label, d, median(cold) * 1e6,
                median(near) * 1e6, batch * 1e6, fcl * 1e6, fcl / batch);
}

namespace plot = orienteer::bench::plot;

/// Series of values against 1..n (the count of nomads or links); negative values left out.
plot::Series counted(std::string name, const std::vector<double>& v, std::size_t colour,
                     bool dashed = false, int first = 1) {
    plot::Series s{std::move(name), {}, {}, plot::colour(colour), dashed};
    for (std::size_t i = 0; i < v.size(); ++i)
        if (v[i] >= 0) s.x.push_back(first + static_cast<double>(i)), s.y.push_back(v[i]);
    return s;
}

plot::Chart chart(std::string title, std::string x, std::string y) {
    plot::Chart c;
    c.title = std::move(title);
    c.xTitle = std::move(x);
    c.yTitle = std::move(y);
    c.logY = true;
    return c;
}

} // namespace

int main(int argc, char** argv) {
    const std::string plotDir = plot::takePlotDir(argc, argv);
    if (argc > 1) {
        std::fprintf(stderr, "usage: %s [--plot DIR]\n", argv[0]);
        return 2;
    }
    std::printf("Figures 7.2 / 7.3: precise maps of m 2-D x-y-theta nomads (C-space 3m-D)\n");
    std::printf("%-12s %2s | %10s %8s %8s %7s | %10s %8s %8s %7s\n", "", "m", "convex s", "MB",
                "nodes", "pairs", "nonconv s", "MB", "nodes", "pairs");
    std::vector<double> convexT, nonT, convexMb, nonMb;
    for (int m = 1; m <= 6; ++m) {
        const Measure c = measure(nomadScene(m, true)), u = measure(nomadScene(m, false));
        convexT.push_back(c.seconds);
        nonT.push_back(u.seconds);
        convexMb.push_back(c.peakMb);
        nonMb.push_back(u.peakMb);
        std::printf("%-12s %2d | %10.5f %8.2f %8zu %7zu | %10.5f %8.2f %8zu %7zu\n", "nomads", m,
                    c.seconds, c.peakMb, c.nodes, c.pairs, u.seconds, u.peakMb, u.nodes, u.pairs);
    }
    std::printf("thesis, m = 6: ~60 s, ~30 MB (SGI Onyx R4400 150 MHz); target < 0.05 s\n");
    std::printf("fitted exponent t ~ m^k (m = 2..6): convex k = %.2f, non-convex k = %.2f "
                "(thesis: O(m^2))\n\n",
                exponent(convexT), exponent(nonT));

    std::printf("Figure 8.10: precise maps of 2-D revolute arms with N links (C-space N-D)\n");
    std::printf("%-12s %2s | %10s %8s %10s %8s | %10s %8s %10s %8s\n", "", "N", "cvx no-ll s", "MB",
                "cvx ll s", "MB", "ncv no-ll s", "MB", "ncv ll s", "MB");
    std::vector<std::vector<double>> series(4), seriesMb(4);
    for (int n = 1; n <= 6; ++n) {
        Measure r[4];
        for (int k = 0; k < 4; ++k) {
            r[k] = measure(armScene(n, k < 2, k % 2 == 1));
            series[k].push_back(r[k].seconds);
            seriesMb[k].push_back(r[k].peakMb);
        }
        std::printf("%-12s %2d | %10.5f %8.2f %10.5f %8.2f | %10.5f %8.2f %10.5f %8.2f\n", "links",
                    n, r[0].seconds, r[0].peakMb, r[1].seconds, r[1].peakMb, r[2].seconds,
                    r[2].peakMb, r[3].seconds, r[3].peakMb);
    }
    std::printf("thesis, N = 6 with link-link interactions: ~4 min, ~50 MB; target < 0.25 s\n");
    std::printf("fitted exponent t ~ N^k (N = 2..6): convex %.2f / %.2f (without / with "
                "link-link), non-convex %.2f / %.2f (thesis: O(N^3) with link-link)\n\n",
                exponent(series[0]), exponent(series[1]), exponent(series[2]), exponent(series[3]));

    if (!plotDir.empty()) {
        auto t = chart("Figure 7.2: time vs. number of 2-D x-y-theta nomads", "nomads, m",
                       "build time, s");
        t.series = {counted("convex", convexT, 0), counted("non-convex", nonT, 1),
                    counted("thesis, m = 6 (SG Onyx)", {60}, 6, true, 6)};
        plot::save(t, plotDir, "fig7_2.png");
        auto m = chart("Figure 7.3: peak memory vs. number of 2-D x-y-theta nomads", "nomads, m",
                       "peak heap of the build, MB");
        m.series = {counted("convex", convexMb, 0), counted("non-convex", nonMb, 1),
                    counted("thesis, m = 6", {30}, 6, true, 6)};
        plot::save(m, plotDir, "fig7_3.png");
        auto a = chart("Figure 8.10: time vs. number of links, 2-D revolute arm", "links, N",
                       "build time, s");
        const char* names[4] = {"convex, no link-link", "convex, link-link",
                                "non-convex, no link-link", "non-convex, link-link"};
        for (int k = 0; k < 4; ++k)
            a.series.push_back(counted(names[k], series[k], static_cast<std::size_t>(k)));
        a.series.push_back(counted("thesis, N = 6 with link-link (~4 min)", {240}, 6, true, 6));
        plot::save(a, plotDir, "fig8_10.png");
    }

    std::printf("Queries (medians; cold = scattered, near = a slider drag; batch and FCL per "
                "configuration)\n");
    std::printf("%-44s %3s | %9s %9s | %9s %9s %9s\n", "map", "dim", "cold us", "near us",
                "batch us", "FCL us", "FCL/batch");
    queries("six non-convex nomads (18-D)", nomadScene(6, false));
    queries("six-link non-convex arm, link-link (6-D)", armScene(6, false, true));
    const std::string lib = std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/";
    queries("resources six_nomads_2d.json", loadScene(lib + "six_nomads_2d.json"));
    queries("resources six_link_arm_nonconvex.json",
            loadScene(lib + "six_link_arm_nonconvex.json"));
    std::printf("target: median classify < 50 us on the record maps\n");
    return 0;
}
