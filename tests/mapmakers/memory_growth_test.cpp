// Memory of a long-running process (issue #12).
//
// 1. It does not grow without bound: one process opens and maps the resources scenes one after
//    another, 50 in all, dropping each map before the next, as a user of the UI would. Each is
//    mapped the way `cspace map` would: `analytic` when it is polytopes only, collDetBSD at a
//    small depth otherwise. Afterwards the live set nodes and the live heap are back near where
//    they were after the first scene, and the dimension registry holds no more names than after
//    the first pass over the files (names registered again keep their index: dimension.hpp).
// 2. A map's recorded peak memory is its build's own: a small build after a big one reports the
//    small figure, where the process's lifetime peak (ru_maxrss) would report the big one again.
#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/memory_meter.hpp"
#include "orienteer/kernel/set.hpp"
#include "orienteer/kernel/tape.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace orienteer;
using namespace orienteer::mapmakers;

namespace {

std::string scenesDir() {
    return std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes";
}

std::vector<std::string> sceneFiles() {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(scenesDir()))
        if (e.path().extension() == ".json") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

bool polytopesOnly(const Scene& s) {
    for (const MovingRef& m : s.movingBodies())
        if (s.movingShape(m).isCurved()) return false;
    return std::none_of(s.obstacles.begin(), s.obstacles.end(),
                        [](const Body& b) { return b.shape.isCurved(); });
}

// Opens, maps and drops one scene; returns a count of the map so the build is used.
std::size_t openAndMap(const std::string& path) {
    const Scene scene = loadScene(path);
    const bool analytic = polytopesOnly(scene);
    if (analytic) return PreciseMap::build(scene).obstacle().nodeCount();
    ProjectionOptions o;
    o.depth = 2;
    o.threads = 2;
    return buildOmnimodelMap(scene, "collDetBSD", o)->leafCount();
}

// `after` is no more than 10 % (or `slack`, whichever is more) above `before`.
::testing::AssertionResult near(std::size_t before, std::size_t after, std::size_t slack) {
    if (after <= before + std::max(before / 10, slack)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << after << " is more than 10 % above " << before;
}

double peakMb(const CellTree& map) {
    const std::string v = map.stats().entries.at("peak_memory_mb");
    return std::stod(v);
}

} // namespace

TEST(MemoryGrowth, FiftyScenesInARowComeBackToWhereTheFirstLeft) {
    ASSERT_TRUE(kernel::memory::counting()) << "mapmakers_tests links the counting allocator";
    const std::vector<std::string> files = sceneFiles();
    ASSERT_GE(files.size(), 10u);
    constexpr std::size_t kScenes = 50;
    // The first scene mapped both ways starts what a process keeps once: the thread pool and
    // its workers' evaluators, the kernel's own constants.
    const Scene first = loadScene(files.front());
    ASSERT_TRUE(polytopesOnly(first)) << files.front();
    ASSERT_GT(openAndMap(files.front()), 0u);
    {
        ProjectionOptions o;
        o.depth = 2;
        o.threads = 2;
        ASSERT_GT(buildOmnimodelMap(first, "collDetBSD", o)->leafCount(), 0u);
    }
    const std::size_t nodes0 = kernel::liveNodeCount();
    const std::size_t heap0 = *kernel::memory::liveBytes();

    std::size_t built = 0, dimsAfterFirstPass = 0, biggestHeap = 0;
    for (std::size_t i = 0; i < kScenes; ++i) {
        built += openAndMap(files[i % files.size()]) > 0;
        biggestHeap = std::max(biggestHeap, *kernel::memory::liveBytes());
        if (i + 1 == files.size()) dimsAfterFirstPass = kernel::dimensionCount();
    }
    EXPECT_EQ(built, kScenes);
    // Every map is dropped: what is still alive is what the first scene left.
    EXPECT_TRUE(near(nodes0, kernel::liveNodeCount(), 16)) << "live set nodes";
    EXPECT_EQ(kernel::dimensionCount(), dimsAfterFirstPass) << "registered dimensions";
    // Slack of 1 MiB: the pool's worker threads keep per-thread scratch of their last map.
    EXPECT_TRUE(near(heap0, *kernel::memory::liveBytes(), 1 << 20))
        << "live heap bytes (the most held after a scene: " << biggestHeap << ")";
}

TEST(BuildPeakMemory, ASmallBuildAfterABigOneReportsItsOwnPeak) {
    ASSERT_TRUE(kernel::memory::counting());
    const Scene scene = loadScene(scenesDir() + "/medium_spheres_2d.json");
    ProjectionOptions o;
    o.threads = 1;
    o.depth = 8;
    const double big = peakMb(*buildOmnimodelMap(scene, "collDetBSD", o));
    o.depth = 3;
    const double small = peakMb(*buildOmnimodelMap(scene, "collDetBSD", o));
    EXPECT_GT(big, 0.0);
    EXPECT_GT(small, 0.0);
    EXPECT_LT(small, big / 4) << "depth 3 after depth 8";
}

TEST(BuildPeakMemory, APreciseBuildRecordsItsPeakInTheMapFile) {
    ASSERT_TRUE(kernel::memory::counting());
    const PreciseMap map = PreciseMap::build(loadScene(scenesDir() + "/cuboids.json"));
    ASSERT_TRUE(map.buildInfo().peakBytes.has_value());
    // The map it returns — its tape, one clause per distinct node of its set — is part of what
    // the build held at its peak.
    EXPECT_GE(*map.buildInfo().peakBytes,
              map.obstacle().nodeCount() * sizeof(kernel::Tape::Clause));
    const std::string path = testing::TempDir() + "/peak_memory_cuboids.cspace";
    map.save(path, "0000000000000000");
    const PreciseMap loaded = PreciseMap::load(path);
    ASSERT_TRUE(loaded.buildInfo().peakBytes.has_value());
    EXPECT_NEAR(static_cast<double>(*loaded.buildInfo().peakBytes),
                static_cast<double>(*map.buildInfo().peakBytes),
                0.01 * static_cast<double>(*map.buildInfo().peakBytes));
}

namespace {

// A Table 6.6 row's scene: the file with only `dofs` of its nomad kept (the others absent: the
// map sliced there), as tests/bench/mapmakers_precise_bench.cpp runs it.
Scene tableRow(const std::string& file, const std::vector<std::string>& dofs) {
    const std::string path = scenesDir() + "/" + file;
    std::ifstream in(path);
    nlohmann::json j = nlohmann::json::parse(in);
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& d : j["nomads"][0]["dofs"])
        if (std::find(dofs.begin(), dofs.end(), d["name"].get<std::string>()) != dofs.end())
            kept.push_back(d);
    j["nomads"][0]["dofs"] = kept;
    j["nomads"][0].erase("initial");
    return parseScene(j.dump(), path);
}

// The peak of a second build (the first also grows process-wide tables, the set hash-consing
// and the dimension names, which later builds reuse; the bench reports its fifth).
double precisePeakMb(const Scene& scene) {
    (void)PreciseMap::build(scene);
    const PreciseMap map = PreciseMap::build(scene);
    return static_cast<double>(map.buildInfo().peakBytes.value()) / (1024.0 * 1024.0);
}

} // namespace

// Issue #16 item 4: the build's peak within 1/20 of the thesis's "max. memory usage" (Table 6.6)
// on the rows the whole DAG beside its tape missed. The build holds its tape and one contact
// constraint's DAG at a time (docs/maps.md "Build memory"); holding the obstacle's DAG, some
// 130 bytes a node, took these rows to 0.18 MB and 9.7 MB.
TEST(BuildPeakMemory, PreciseBuildsStayWithinATwentiethOfTheThesis) {
    ASSERT_TRUE(kernel::memory::counting());
    // 3-D plunger & shaft, x y z: thesis 1.3 MB.
    EXPECT_LE(precisePeakMb(tableRow("plunger_shaft_3d.json", {"x", "y", "z"})), 1.3 / 20);
    // 3-D plunger head & shaft head, 6 DOFs: thesis 76.8 MB.
    EXPECT_LE(
        precisePeakMb(tableRow("plunger_heads_3d.json", {"x", "y", "z", "phi", "theta", "psi"})),
        76.8 / 20);
}

// A built map holds its tape only; its set, made from the tape when first asked for, is the
// one the tape compiles from, and a map saved (the set written) and loaded answers the same.
TEST(BuildPeakMemory, ABuiltMapsSetIsItsTapesSet) {
    const Scene scene = tableRow("plunger_shaft_3d.json", {"x", "y", "z"});
    const PreciseMap map = PreciseMap::build(scene);
    EXPECT_EQ(map.obstacle().nodeCount(), map.tape().size());
    EXPECT_TRUE(kernel::Tape::compile(map.obstacle()).toSet() == map.obstacle());
    const std::string path = testing::TempDir() + "/built_map_set.cspace";
    map.save(path, scene);
    const PreciseMap loaded = PreciseMap::load(path);
    EXPECT_TRUE(loaded.obstacle() == map.obstacle());
    std::mt19937 rng(3);
    std::size_t prohibited = 0;
    for (int i = 0; i < 2000; ++i) {
        std::vector<double> q;
        for (const Dof& d : scene.dofs)
            q.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
        EXPECT_EQ(map.potential(q), loaded.potential(q));
        EXPECT_EQ(map.classify(q), loaded.classify(q));
        prohibited += map.classify(q) == Classification::Prohibited;
    }
    EXPECT_GT(prohibited, 0u); // the samples meet the obstacle
}
