// Pose conventions of docs/scene-format.md: a body point lands where its formulas say, checked
// against rotations built independently (explicit matrices) and a hand-computed arm.
#include "orienteer/mapmakers/scene/pose.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

using namespace orienteer::mapmakers;

namespace {

Eigen::Matrix3d rz(double a) {
    Eigen::Matrix3d m;
    m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    return m;
}
Eigen::Matrix3d ry(double a) {
    Eigen::Matrix3d m;
    m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
    return m;
}

const char* kEuler = R"({"workspace":{"dims":3,"box":[[-10,10],[-10,10],[-10,10]]},
  "nomads":[{"name":"n","shape":{"box":[[0,1],[0,1],[0,1]]},"dofs":[
    {"name":"phi","type":"rotate","axis":"z","range":[-4,4]},
    {"name":"x","type":"translate","axis":"x","range":[-5,5]},
    {"name":"theta","type":"rotate","axis":"y","range":[-4,4]},
    {"name":"y","type":"translate","axis":"y","range":[-5,5]},
    {"name":"psi","type":"rotate","axis":"z","range":[-4,4]},
    {"name":"z","type":"translate","axis":"z","range":[-5,5]}]}]})";

const char* kPivots = R"({"workspace":{"dims":3,"box":[[-10,10],[-10,10],[-10,10]]},
  "nomads":[{"name":"n","shape":{"box":[[0,1],[0,1],[0,1]]},"dofs":[
    {"name":"x","type":"translate","axis":"x","range":[-5,5]},
    {"name":"phi","type":"rotate","axis":"z","range":[-4,4],"pivot":[2,1,0]},
    {"name":"theta","type":"rotate","axis":"y","range":[-4,4],"pivot":[0,0,3]}]}]})";

} // namespace

// docs/scene-format.md "Pivots": p_world = t + A_1(A_2(p)), A_i(p) = c_i + R_i (p − c_i).
TEST(Pose, RotationsTurnAboutTheirPivots) {
    const Scene s = parseScene(kPivots, "pivots");
    const double x = 1.25, phi = 0.9, theta = -0.6;
    const Eigen::Isometry3d pose = movingPoses(s, Configuration{{x, phi, theta}}).at(0);
    const Eigen::Vector3d c1(2, 1, 0), c2(0, 0, 3), t(x, 0, 0);
    const Eigen::Matrix3d r1 = rz(phi), r2 = ry(theta);
    const std::array<Eigen::Vector3d, 2> bodies = {Eigen::Vector3d(0.3, -0.8, 1.7),
                                                   Eigen::Vector3d(2, 1, 3)};
    for (const Eigen::Vector3d& body : bodies) {
        const Eigen::Vector3d inner = c2 + r2 * (body - c2);
        const Eigen::Vector3d expected = t + c1 + r1 * (inner - c1);
        EXPECT_LT((pose * body - expected).norm(), 1e-14);
    }
    // A body with one pivoted rotation keeps its pivot where the translation puts it.
    const Scene one = parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "nomads":[{"name":"n","shape":{"box":[[0,1],[0,1]]},"dofs":[
        {"name":"t","type":"rotate","axis":"z","range":[-4,4],"pivot":[-4,0]}]}]})",
                                 "one");
    for (double a : {-2.0, 0.5, 3.0}) {
        const Eigen::Isometry3d p = movingPoses(one, Configuration{{a}}).at(0);
        EXPECT_LT((p * Eigen::Vector3d(-4, 0, 0) - Eigen::Vector3d(-4, 0, 0)).norm(), 1e-14);
        EXPECT_LT(
            (p * Eigen::Vector3d(-3, 0, 0) - Eigen::Vector3d(-4 + std::cos(a), std::sin(a), 0))
                .norm(),
            1e-14);
    }
}

TEST(Pose, ZyzEulerNomadMatchesIndependentRotation) {
    const Scene s = parseScene(kEuler, "euler");
    const double phi = 0.7, x = 1.5, theta = -1.1, y = -2, psi = 2.3, z = 0.25;
    const Configuration q{{phi, x, theta, y, psi, z}};
    const Eigen::Isometry3d pose = movingPoses(s, q).at(0);
    const Eigen::Vector3d body(0.3, -0.8, 1.7);
    const Eigen::Vector3d expected =
        Eigen::Vector3d(x, y, z) + rz(phi) * ry(theta) * rz(psi) * body;
    EXPECT_LT((pose * body - expected).norm(), 1e-14);
    // The order matters: R = Rz(psi) Ry(theta) Rz(phi) would put the point elsewhere.
    const Eigen::Vector3d wrong = Eigen::Vector3d(x, y, z) + rz(psi) * ry(theta) * rz(phi) * body;
    EXPECT_GT((pose * body - wrong).norm(), 0.1);
}

TEST(Pose, PlanarRotationIsCounterClockwise) {
    const Scene s = parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "nomads":[{"name":"n","shape":{"box":[[0,1],[0,1]]},"dofs":[
        {"name":"x","type":"translate","axis":"x","range":[-5,5]},
        {"name":"t","type":"rotate","axis":"z","range":[-4,4]}]}]})",
                               "p");
    const Eigen::Isometry3d pose = movingPoses(s, Configuration{{2, std::numbers::pi / 2}}).at(0);
    const Eigen::Vector3d p = pose * Eigen::Vector3d(1, 0, 0);
    EXPECT_NEAR(p.x(), 2, 1e-15);
    EXPECT_NEAR(p.y(), 1, 1e-15);
    EXPECT_EQ(p.z(), 0);
}

TEST(Pose, ThreeLinkArmWithPrismaticJoint) {
    const Scene s = parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "manipulators":[{"name":"arm","base":[1,0],"links":[
        {"name":"a","shape":{"box":[[0,4],[-0.1,0.1]]},"next":[4,0],"joint":{"type":"revolute","axis":"z","range":[-4,4]}},
        {"name":"b","shape":{"box":[[0,3],[-0.1,0.1]]},"next":[3,0],"joint":{"type":"prismatic","axis":"x","range":[0,2]}},
        {"name":"c","shape":{"box":[[0,1],[-0.1,0.1]]},"joint":{"type":"revolute","axis":"z","range":[-4,4]}}]}]})",
                               "arm");
    const auto poses =
        movingPoses(s, Configuration{{std::numbers::pi / 2, 0.5, -std::numbers::pi / 2}});
    ASSERT_EQ(poses.size(), 3u);
    // F0 = Trans(1,0) Rz(90°): (1,0) in link a → (1, 1).
    EXPECT_LT((poses[0] * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 1, 0)).norm(), 1e-14);
    // F1 = F0 Trans(4,0) Trans(0.5,0): origin (1, 4.5), still facing +y; (1,0) → (1, 5.5).
    EXPECT_LT((poses[1] * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 5.5, 0)).norm(), 1e-14);
    // F2 = F1 Trans(3,0) Rz(-90°): origin (1, 7.5), facing +x; (1,0) → (2, 7.5).
    EXPECT_LT((poses[2] * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(2, 7.5, 0)).norm(), 1e-14);
}

TEST(Pose, CollisionPairsFollowSelfCollision) {
    auto scene = [](const std::string& mode) {
        return parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
          "obstacles":[{"name":"o","shape":{"box":[[5,6],[5,6]]}}],
          "nomads":[{"name":"n","shape":{"box":[[0,1],[0,1]]},"dofs":[]},{"name":"m","shape":{"box":[[0,1],[0,1]]},"dofs":[]}],
          "manipulators":[{"name":"arm","self_collision":")" +
                              mode + R"(","links":[
            {"name":"a","shape":{"box":[[0,1],[0,1]]},"joint":{"type":"revolute","axis":"z","range":[0,1]}},
            {"name":"b","shape":{"box":[[0,1],[0,1]]},"joint":{"type":"revolute","axis":"z","range":[0,1]}},
            {"name":"c","shape":{"box":[[0,1],[0,1]]},"joint":{"type":"revolute","axis":"z","range":[0,1]}}]}]})",
                          "pairs");
    };
    auto count = [](const Scene& s, bool obstacle) {
        int n = 0;
        for (const auto& p : collisionPairs(s))
            n += p.bIsObstacle == obstacle;
        return n;
    };
    const Scene all = scene("all"), adj = scene("non_adjacent"), none = scene("none");
    EXPECT_EQ(count(all, true), 5);           // 5 moving bodies vs 1 obstacle
    EXPECT_EQ(count(none, false), 1 + 2 * 3); // n–m, n–links, m–links
    EXPECT_EQ(count(adj, false), 7 + 1);      // plus a–c
    EXPECT_EQ(count(all, false), 7 + 3);      // plus a–b, a–c, b–c
    EXPECT_EQ(all.movingName(all.movingBodies()[3]), "arm.b");
}
