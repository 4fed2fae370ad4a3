// InterferenceChecker (the ground truth) against hand-computed cases: touching = contact,
// overlap by 1e-3 = prohibited, separated by 1e-3 = safe; 2-D and 3-D, balls, non-convex
// polygons, differences, manipulators.
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include "util/one_nomad_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

using namespace orienteer::mapmakers;

namespace {

Scene scene2d(const std::string& obstacle, const std::string& nomad) {
    return orienteer::test::planarScene(obstacle, nomad);
}

Scene scene3d(const std::string& obstacle, const std::string& nomad) {
    return parseScene(R"({"workspace":{"dims":3,"box":[[-10,10],[-10,10],[-10,10]]},
      "obstacles":[{"name":"o","shape":)" +
                          obstacle + R"(}],
      "nomads":[{"name":"n","shape":)" +
                          nomad + R"(,"dofs":[
        {"name":"x","type":"translate","axis":"x","range":[-9,9]},
        {"name":"y","type":"translate","axis":"y","range":[-9,9]},
        {"name":"z","type":"translate","axis":"z","range":[-9,9]},
        {"name":"a","type":"rotate","axis":"z","range":[-4,4]},
        {"name":"b","type":"rotate","axis":"y","range":[-4,4]}]}]})",
                      "t");
}

constexpr auto Safe = Classification::Safe;
constexpr auto Prohibited = Classification::Prohibited;
constexpr auto Contact = Classification::Contact;

} // namespace

TEST(InterferenceChecker, RectanglesTouchOverlapSeparate) {
    const Scene s =
        scene2d(R"({"box":[[2,4],[-1,1]]})", R"({"hull":[[-1,-0.5],[1,-0.5],[1,0.5],[-1,0.5]]})");
    const InterferenceChecker c(s);
    EXPECT_EQ(c.classify({{1, 0, 0}}), Contact);           // right edge at x = 2
    EXPECT_EQ(c.classify({{1 + 1e-3, 0, 0}}), Prohibited); // 1e-3 overlap
    EXPECT_EQ(c.classify({{1 - 1e-3, 0, 0}}), Safe);       // 1e-3 gap
    EXPECT_EQ(c.classify({{3, 0, 0}}), Prohibited);
    EXPECT_EQ(c.classify({{-5, 0, 0}}), Safe);
    // Corner to corner: slider's top-right corner at (2, -1).
    EXPECT_EQ(c.classify({{1, -1.5, 0}}), Contact);
    // Rotated by 90°, the slider is 1 wide along x: its right edge at x + 0.5.
    EXPECT_EQ(c.classify({{1.5, 0, std::numbers::pi / 2}}), Contact);
    EXPECT_EQ(c.classify({{1.5 + 1e-3, 0, std::numbers::pi / 2}}), Prohibited);
    EXPECT_EQ(c.classify({{1.5 - 1e-3, 0, std::numbers::pi / 2}}), Safe);
    const CheckReport r = c.check({{1 + 1e-3, 0, 0}});
    EXPECT_EQ(r.worst.a, "n");
    EXPECT_EQ(r.worst.b, "o");
    EXPECT_NEAR(r.worst.penetration, 1e-3, 1e-9);
    const CheckReport safe = c.check({{-5, 0, 0}});
    EXPECT_TRUE(safe.colliding.empty());
    EXPECT_NEAR(safe.worst.distance, 6, 1e-9);
}

TEST(InterferenceChecker, DiscsAndBoxes2d) {
    const Scene s = scene2d(R"({"box":[[2,4],[-1,1]]})", R"({"ball":{"center":[0,0],"radius":1}})");
    const InterferenceChecker c(s);
    EXPECT_EQ(c.classify({{1, 0, 0}}), Contact);
    EXPECT_EQ(c.classify({{1.001, 0, 0}}), Prohibited);
    EXPECT_EQ(c.classify({{0.999, 0, 0}}), Safe);
    // Near the box corner (2, 1): the disc touches it when its centre is at distance 1.
    const double k = 1 / std::sqrt(2.0);
    EXPECT_EQ(c.classify({{2 - k - 1e-3, 1 + k + 1e-3, 0}}), Safe);
    EXPECT_EQ(c.classify({{2 - k + 1e-3, 1 + k - 1e-3, 0}}), Prohibited);
}

TEST(InterferenceChecker, CubesAndSpheres3d) {
    const Scene s =
        scene3d(R"({"box":[[2,4],[-1,1],[-1,1]]})", R"({"box":[[-1,1],[-1,1],[-1,1]]})");
    const InterferenceChecker c(s);
    EXPECT_EQ(c.classify({{1, 0, 0, 0, 0}}), Contact);
    EXPECT_EQ(c.classify({{1.001, 0, 0, 0, 0}}), Prohibited);
    EXPECT_EQ(c.classify({{0.999, 0, 0, 0, 0}}), Safe);
    // Rotated 45° about z, the cube reaches sqrt(2) along x.
    EXPECT_EQ(c.classify({{2 - std::sqrt(2.0) - 1e-3, 0, 0, std::numbers::pi / 4, 0}}), Safe);
    EXPECT_EQ(c.classify({{2 - std::sqrt(2.0) + 1e-3, 0, 0, std::numbers::pi / 4, 0}}), Prohibited);
    // Stacked along z: the nomad above the obstacle's top face z = 1 is not in contact in x.
    EXPECT_EQ(c.classify({{3, 0, 2, 0, 0}}), Contact);
    EXPECT_EQ(c.classify({{3, 0, 2.001, 0, 0}}), Safe);

    const Scene b = scene3d(R"({"ball":{"center":[3,0,0],"radius":1}})",
                            R"({"ball":{"center":[0,0,0],"radius":0.5}})");
    const InterferenceChecker cb(b);
    EXPECT_EQ(cb.classify({{1.5, 0, 0, 0, 0}}), Contact);
    EXPECT_EQ(cb.classify({{1.501, 0, 0, 0, 0}}), Prohibited);
    EXPECT_EQ(cb.classify({{1.499, 0, 0, 0, 0}}), Safe);
}

TEST(InterferenceChecker, NotchOfAnLIsSafe) {
    // L: the square [0,2]² minus its top-right quarter [1,2]².
    const Scene s = scene2d(R"({"polygon":[[0,0],[2,0],[2,1],[1,1],[1,2],[0,2]]})",
                            R"({"box":[[-0.25,0.25],[-0.25,0.25]]})");
    const InterferenceChecker c(s);
    EXPECT_EQ(c.classify({{1.5, 1.5, 0}}), Safe);     // in the notch, clear of it
    EXPECT_EQ(c.classify({{1.25, 1.5, 0}}), Contact); // left side touches x = 1
    EXPECT_EQ(c.classify({{1.25 - 1e-3, 1.5, 0}}), Prohibited);
    EXPECT_EQ(c.classify({{1.25, 1.25, 0}}), Contact); // corner into the re-entrant corner
    EXPECT_EQ(c.classify({{0.5, 0.5, 0}}), Prohibited);
    EXPECT_EQ(c.classify({{2.25 + 1e-3, 1.5, 0}}), Safe);
}

TEST(InterferenceChecker, DifferenceFrameHasAFreeHole) {
    const Scene s = scene2d(R"({"difference":[{"box":[[-3,3],[-3,3]]},{"box":[[-1,1],[-1,1]]}]})",
                            R"({"box":[[-0.5,0.5],[-0.5,0.5]]})");
    const InterferenceChecker c(s);
    EXPECT_EQ(c.classify({{0, 0, 0}}), Safe);
    EXPECT_EQ(c.classify({{0.5, 0, 0}}), Contact);
    EXPECT_EQ(c.classify({{0.501, 0, 0}}), Prohibited);
    EXPECT_EQ(c.classify({{0.499, 0.499, 0}}), Safe);
}

TEST(InterferenceChecker, CurvedDifferenceIsRefusedClearly) {
    const Scene s = scene2d(
        R"({"difference":[{"ball":{"center":[0,0],"radius":2}},{"ball":{"center":[1,0],"radius":1}}]})",
        R"({"box":[[-0.5,0.5],[-0.5,0.5]]})");
    try {
        InterferenceChecker c(s);
        FAIL() << "expected CheckerError";
    } catch (const CheckerError& e) {
        EXPECT_NE(std::string(e.what()).find("obstacle 'o': not supported by the checker"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("ball"), std::string::npos) << e.what();
    }
}

TEST(InterferenceChecker, HalfspaceFloorIsClippedToTheWorkspace) {
    const Scene s = scene2d(R"({"halfspace":{"normal":[0,1],"offset":0}})",
                            R"({"box":[[-0.5,0.5],[-0.5,0.5]]})");
    const InterferenceChecker c(s);
    EXPECT_EQ(c.classify({{0, 0.5, 0}}), Contact);
    EXPECT_EQ(c.classify({{0, 0.499, 0}}), Prohibited);
    EXPECT_EQ(c.classify({{0, 0.501, 0}}), Safe);
}

TEST(InterferenceChecker, ManipulatorSelfCollision) {
    auto arm = [](const std::string& mode) {
        return parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
          "manipulators":[{"name":"arm","self_collision":")" +
                              mode + R"(","links":[
            {"name":"a","shape":{"box":[[0,2],[-0.1,0.1]]},"next":[2,0],"joint":{"type":"revolute","axis":"z","range":[-4,4]}},
            {"name":"b","shape":{"box":[[0,2],[-0.1,0.1]]},"next":[2,0],"joint":{"type":"revolute","axis":"z","range":[-4,4]}},
            {"name":"c","shape":{"box":[[0,2],[-0.1,0.1]]},"joint":{"type":"revolute","axis":"z","range":[-4,4]}}]}]})",
                          "arm");
    };
    // Folded back: b turns 180° (lying on a), c turns 180° again and lies on a too.
    const Configuration folded{{0, std::numbers::pi, std::numbers::pi}};
    // Adjacent links overlap at their joint; `non_adjacent` ignores them, `all` does not.
    const Configuration straight{{0, 0, 0}};
    const Scene all = arm("all"), adj = arm("non_adjacent"), none = arm("none");
    EXPECT_EQ(InterferenceChecker(all).classify(straight), Contact); // a and b share the joint edge
    EXPECT_EQ(InterferenceChecker(adj).classify(straight), Safe);
    EXPECT_EQ(InterferenceChecker(adj).classify(folded), Prohibited); // a and c overlap
    const CheckReport r = InterferenceChecker(adj).check(folded);
    EXPECT_EQ(r.worst.a, "arm.a");
    EXPECT_EQ(r.worst.b, "arm.c");
    EXPECT_EQ(InterferenceChecker(none).classify(folded), Safe);
}

TEST(InterferenceChecker, ToleranceParameter) {
    const Scene s = scene2d(R"({"box":[[2,4],[-1,1]]})", R"({"box":[[-1,1],[-1,1]]})");
    EXPECT_DOUBLE_EQ(InterferenceChecker(s).tolerance(), 1e-9 * 20);
    const InterferenceChecker loose(s, 1e-2);
    EXPECT_EQ(loose.classify({{1 + 5e-3, 0, 0}}), Contact);
    EXPECT_EQ(loose.classify({{1 - 5e-3, 0, 0}}), Contact);
    EXPECT_EQ(loose.classify({{1 - 2e-2, 0, 0}}), Safe);
}

TEST(InterferenceChecker, ConcurrentQueriesAgreeWithSerialOnes) {
    const Scene s = scene2d(R"({"polygon":[[0,0],[2,0],[2,1],[1,1],[1,2],[0,2]]})",
                            R"({"hull":[[-1,-0.5],[1,-0.5],[1,0.5],[-1,0.5]]})");
    const InterferenceChecker c(s);
    std::vector<Configuration> qs;
    for (int i = 0; i < 400; ++i)
        qs.push_back({{-3 + 0.02 * i, 1 + 0.01 * i - 2, 0.03 * i - 6}});
    for (auto& q : qs)
        q[2] = std::clamp(q[2], -4.0, 4.0);
    std::vector<Classification> serial;
    for (const auto& q : qs)
        serial.push_back(c.classify(q));
    std::vector<std::vector<Classification>> parallel(4, std::vector<Classification>(qs.size()));
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (std::size_t i = 0; i < qs.size(); ++i)
                parallel[t][i] = c.classify(qs[(i + 97 * t) % qs.size()]);
        });
    for (auto& th : threads)
        th.join();
    int nonSafe = 0;
    for (int t = 0; t < 4; ++t)
        for (std::size_t i = 0; i < qs.size(); ++i) {
            EXPECT_EQ(parallel[t][i], serial[(i + 97 * t) % qs.size()]);
            nonSafe += serial[i] != Classification::Safe;
        }
    EXPECT_GT(nonSafe, 0);
}
