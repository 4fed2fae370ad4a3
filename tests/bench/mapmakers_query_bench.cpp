// Issue #16 item 4, query speed: a precise (analytic) map against direct collision checks, per
// resources scene. Run: build/bin/mapmakers_query_bench [SUBSTRING]   (prints one table; medians)
// SUBSTRING keeps only the scenes whose file name contains it.
//
// Per scene of resources/scenes/*.json that the analytic mapmaker maps (others are listed as
// skipped with the reason): build s = one PreciseMap::build; batch s = PreciseMap::classifyBatch
// of 20 000 scattered configurations (what `cspace classify MAP --batch CSV` runs, without the
// CSV); check s = InterferenceChecker::classify of the same configurations one by one (what `cspace
// check SCENE --batch CSV` runs: FCL); both medians of 3 runs; ratio = check s / batch s (target: >
// 1, and >= 10 on 6-DOF scenes); cold us = median single PreciseMap::classify of 2000 scattered
// configurations (each far from the previous one: no cached level, docs/cspace.md); prep ms = the
// first classification's one-off set-up of the scattered-query structures (the trained short
// circuit and the translation index, built lazily: docs/maps.md), timed apart and not in batch s.
#include "bench/bench_timing.hpp"
#include "orienteer/kernel/tape.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

using namespace orienteer::mapmakers;
using orienteer::bench::median;
using orienteer::bench::now;

int main(int argc, char** argv) {
    if (argc > 2) {
        std::fprintf(stderr, "usage: %s [SUBSTRING]\n", argv[0]);
        return 2;
    }
    const std::string filter = argc == 2 ? argv[1] : "";
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(std::string(ORIENTEER_SOURCE_DIR) +
                                                             "/resources/scenes"))
        if (e.path().extension() == ".json" &&
            e.path().filename().string().find(filter) != std::string::npos)
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::printf("%-34s %4s | %8s %7s %8s | %9s %9s %8s %6s | %8s\n", "scene", "DOFs", "build s",
                "clauses", "prep ms", "batch s", "check s", "ratio", "target", "cold us");
    int met = 0, missed = 0;
    for (const auto& file : files) {
        const std::string name = file.filename().string();
        Scene scene;
        std::unique_ptr<PreciseMap> map;
        double build = 0;
        try {
            scene = loadScene(file.string());
            const double t0 = now();
            map = std::make_unique<PreciseMap>(PreciseMap::build(scene));
            build = now() - t0;
        } catch (const std::exception& e) {
            std::printf("%-34s skipped: %.90s\n", name.c_str(), e.what());
            std::fflush(stdout);
            continue;
        }
        const std::size_t n = 20000, d = scene.dofs.size();
        std::mt19937 rng(1);
        std::vector<double> flat(n * d);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t k = 0; k < d; ++k)
                flat[i * d + k] =
                    std::uniform_real_distribution<double>(scene.dofs[k].lo, scene.dofs[k].hi)(rng);
        std::vector<Classification> out(n);
        std::vector<double> batch, check, cold;
        const double p0 = now();
        volatile int first =
            static_cast<int>(map->classify(std::span<const double>(flat.data(), d)));
        const double prep = now() - p0;
        (void)first;
        const InterferenceChecker checker(scene);
        volatile int sink = 0;
        for (int rep = 0; rep < 3; ++rep) {
            double t0 = now();
            map->classifyBatch(flat, out);
            batch.push_back(now() - t0);
            t0 = now();
            for (std::size_t i = 0; i < n; ++i) {
                Configuration q;
                q.values.assign(flat.begin() + i * d, flat.begin() + (i + 1) * d);
                sink = sink + static_cast<int>(checker.classify(q));
            }
            check.push_back(now() - t0);
        }
        for (std::size_t i = 0; i < 2000; ++i) {
            std::span<const double> q(flat.data() + i * d, d);
            const double t0 = now();
            sink = sink + static_cast<int>(map->classify(q));
            cold.push_back(now() - t0);
        }
        const double ratio = median(check) / median(batch);
        const bool ok = d >= 6 ? ratio >= 10 : ratio > 1;
        (ok ? met : missed)++;
        std::printf("%-34s %4zu | %8.3f %7zu %8.2f | %9.4f %9.4f %8.2f %6s | %8.2f\n", name.c_str(),
                    d, build, map->tape().size(), prep * 1e3, median(batch), median(check), ratio,
                    ok ? "met" : "missed", median(cold) * 1e6);
        std::fflush(stdout);
    }
    std::printf("\nbatch target (ratio > 1; >= 10 at 6 DOFs): met on %d scenes, missed on %d\n",
                met, missed);
    return 0;
}
