// Every scene of resources/scenes mapped by an omnimodel method at a modest depth and judged
// by the InterferenceChecker: no wrong safe or prohibited answer (curved scenes included).
#include "orienteer/mapmakers/interference_checker.hpp"
#include "orienteer/mapmakers/projection.hpp"
#include "orienteer/mapmakers/scene_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace orienteer::mapmakers;

namespace {

/// Depth for a quick map, or 0 when the omnimodel has too many dimensions for a unit test
/// (omnimodel work grows as 2^(depth·(a+b)); those scenes belong in the benchmark).
int quickDepth(const Scene& s) {
    const std::size_t n = s.dofs.size() + static_cast<std::size_t>(s.dims);
    if (!s.manipulators.empty() || n > 5) return 0;
    return n <= 4 ? 6 : 4;
}

} // namespace

TEST(OmnimodelScenes, EveryResourceSceneMapsConservatively) {
    const std::filesystem::path dir =
        std::filesystem::path(ORIENTEER_SOURCE_DIR) / "resources/scenes";
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    ASSERT_FALSE(files.empty());
    int mapped = 0;
    for (const auto& f : files) {
        const Scene scene = loadScene(f.string());
        ProjectionOptions o;
        o.depth = quickDepth(scene);
        if (o.depth == 0) {
            std::printf("%-32s skipped: %zu DOFs in %d-D\n", f.filename().c_str(),
                        scene.dofs.size(), scene.dims);
            continue;
        }
        o.threads = 2;
        const auto map = buildOmnimodelMap(scene, "L-collDetBSD", o);
        ++mapped;
        std::unique_ptr<InterferenceChecker> checker;
        try {
            checker = std::make_unique<InterferenceChecker>(scene);
        } catch (const CheckerError& e) {
            // No ground truth for this geometry (e.g. a ball subtracted from a ball).
            std::printf("%-32s mapped, not judged: %s\n", f.filename().c_str(), e.what());
            continue;
        }
        std::mt19937_64 rng(5);
        int wrong = 0, decided = 0;
        for (int i = 0; i < 2000; ++i) {
            Configuration q;
            for (const Dof& d : scene.dofs)
                q.values.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
            const Classification m = map->classify(q.values);
            if (m == Classification::Contact) continue;
            ++decided;
            const Classification t = checker->classify(q);
            if (t != m) {
                ++wrong;
                ADD_FAILURE() << f.filename() << ": map says " << toString(m) << ", checker "
                              << toString(t) << " at " << formatConfiguration(scene, q);
                break;
            }
        }
        EXPECT_EQ(wrong, 0) << f.filename();
        EXPECT_GT(decided, 0) << f.filename() << " depth " << o.depth;
        std::printf("%-32s depth %d: %s leaves, %s%% contact, %d/2000 decided, %s s\n",
                    f.filename().c_str(), o.depth, map->stats().entries.at("leaves").c_str(),
                    map->stats().entries.at("contact_percent").c_str(), decided,
                    map->stats().entries.at("time_s").c_str());
    }
    EXPECT_GE(mapped, 8);
}
