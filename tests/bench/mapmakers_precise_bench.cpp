// Thesis Table 6.6 case by case: build time, memory, flats of the precise (analytic) C-space map,
// next to the thesis figures (SGI Onyx R4400 150 MHz; * = Origin R10000), plus classify latency
// (cold / near a previous query) and batch throughput next to FCL's direct check.
// Run: build/bin/mapmakers_precise_bench   (prints one table; medians of 5 builds)
#include "orienteer/mapmakers/interference_checker.hpp"
#include "orienteer/mapmakers/precise_map.hpp"
#include "orienteer/mapmakers/scene_loader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

long rssKb() {
    std::ifstream in("/proc/self/statm");
    long size = 0, resident = 0;
    in >> size >> resident;
    return resident * 4;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

struct Case {
    const char* label;
    const char* file;
    std::vector<std::string> dofs; ///< nomad DOFs kept (others absent: the map sliced there)
    double thesisSeconds;
    double thesisMb;
    const char* bounded;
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

} // namespace

int main() {
    const std::vector<Case> cases = {
        {"Cuboids", "cuboids.json", {"x", "y", "z"}, 0.28, 0.6, "B"},
        {"3-D Plunger & shaft", "plunger_shaft_3d.json", {"x", "y", "z"}, 9.69, 1.3, "B"},
        {"Rectangles", "rectangles.json", {"x", "y", "theta"}, 0.42, 3.7, "B"},
        {"2-D Housing & catch", "housing_catch_2d.json", {"x", "y", "theta"}, 25.45, 7.6, "U"},
        {"Cuboids", "cuboids.json", {"x", "y", "z", "phi"}, 6.14, 3.6, "U"},
        {"Cuboids", "cuboids.json", {"x", "y", "z", "phi", "theta", "psi"}, 12.90, 16.3, "U"},
        {"3-D Plunger head & shaft head",
         "plunger_heads_3d.json",
         {"x", "y", "z", "phi", "theta", "psi"},
         70.90,
         76.8,
         "U*"},
        {"3-D Plunger & shaft",
         "plunger_shaft_3d.json",
         {"x", "y", "z", "phi", "theta", "psi"},
         98.37,
         301.2,
         "U*"},
        {"3-D Housing & catch",
         "housing_catch_3d.json",
         {"x", "y", "z", "theta"},
         416.99,
         881.6,
         "U*"},
    };
    std::printf("%-30s %-20s %3s | %9s %8s | %9s %8s %7s | %8s %8s %6s | %9s %9s %9s\n", "case",
                "DOFs", "B?", "thesis s", "thesis MB", "build s", "MB", "speedup", "flats", "nodes",
                "pairs", "cold us", "near us", "batch/FCL");
    for (const Case& c : cases) {
        Scene scene;
        try {
            scene = variant(c);
        } catch (const std::exception& e) {
            std::printf("%-30s skipped: %s\n", c.label, e.what());
            continue;
        }
        std::vector<double> times;
        long mem = 0;
        std::unique_ptr<PreciseMap> map;
        for (int rep = 0; rep < 5; ++rep) {
            map.reset();
            const long before = rssKb();
            const double t0 = now();
            auto m = std::make_unique<PreciseMap>(PreciseMap::build(scene));
            times.push_back(now() - t0);
            if (rep == 0) mem = rssKb() - before; // first build: nothing to reuse yet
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
        std::vector<double> base(flat.begin(), flat.begin() + d);
        for (int i = 0; i < 2000; ++i) {
            std::vector<double> q = base;
            for (std::size_t k = 0; k < d; ++k)
                q[k] = std::clamp(q[k] + 1e-4 * ((i * 7 + k) % 13), scene.dofs[k].lo,
                                  scene.dofs[k].hi);
            double t0 = now();
            sink = sink + static_cast<int>(map->classify(q));
            near.push_back(now() - t0);
        }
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
        std::printf(
            "%-30s %-20s %3s | %9.2f %8.1f | %9.4f %8.2f %7.0f | %8zu %8zu %6zu | %9.1f %9.2f "
            "%9.2f\n",
            c.label, dofs.c_str(), c.bounded, c.thesisSeconds, c.thesisMb, build, mem / 1024.0,
            c.thesisSeconds / build, map->obstacle().flatCount(), map->obstacle().nodeCount(),
            map->buildInfo().piecePairs, median(cold) * 1e6, median(near) * 1e6, fcl / batch);
    }
    return 0;
}
