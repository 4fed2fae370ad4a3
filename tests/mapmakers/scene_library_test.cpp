// Every bundled scene (resources/scenes) loads, and the ground truth can pose and test its
// bodies: the initial configuration is collision-free (the UI opens on it).
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace orienteer::mapmakers;
namespace fs = std::filesystem;

TEST(SceneLibrary, EverySceneLoadsAndItsInitialConfigurationIsSafe) {
    const fs::path dir = fs::path(ORIENTEER_SOURCE_DIR) / "resources" / "scenes";
    int count = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".json") continue;
        ++count;
        SCOPED_TRACE(e.path().string());
        Scene s;
        ASSERT_NO_THROW(s = loadScene(e.path().string()));
        EXPECT_GT(s.dimension(), 0u);
        const Configuration q = initialConfiguration(s);
        EXPECT_NO_THROW(checkInRange(s, q));
        if (e.path().filename().string().rfind("bitten", 0) == 0) {
            EXPECT_THROW(InterferenceChecker{s}, CheckerError); // ball minus balls
            continue;
        }
        const InterferenceChecker checker(s);
        const CheckReport r = checker.check(q);
        EXPECT_EQ(r.classification, Classification::Safe) << r.worst.a << " / " << r.worst.b;
    }
    EXPECT_GE(count, 20);
}

TEST(SceneLibrary, DefaultSceneIsTheSpecExample) {
    const Scene s =
        loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/rectangles.json");
    ASSERT_EQ(s.nomads.size(), 1u);
    EXPECT_EQ(s.nomads[0].name, "slider");
    ASSERT_EQ(s.dofs.size(), 3u);
    EXPECT_EQ(s.dofs[0].fullName, "slider.x");
    EXPECT_EQ(s.dofs[1].fullName, "slider.y");
    EXPECT_EQ(s.dofs[2].fullName, "slider.theta");
    EXPECT_EQ(InterferenceChecker(s).classify(parseConfiguration(s, "x=1,y=0,theta=0")),
              Classification::Contact);
}
