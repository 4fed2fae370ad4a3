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
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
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
    // The map it returns is part of what the build held at its peak.
    EXPECT_GE(*map.buildInfo().peakBytes, map.obstacle().nodeCount() * sizeof(kernel::Node));
    const std::string path = testing::TempDir() + "/peak_memory_cuboids.cspace";
    map.save(path, "0000000000000000");
    const PreciseMap loaded = PreciseMap::load(path);
    ASSERT_TRUE(loaded.buildInfo().peakBytes.has_value());
    EXPECT_NEAR(static_cast<double>(*loaded.buildInfo().peakBytes),
                static_cast<double>(*map.buildInfo().peakBytes),
                0.01 * static_cast<double>(*map.buildInfo().peakBytes));
}
