// Both ground-truth routes — InterferenceChecker (cells of its own) and PieceInterferenceChecker
// (the mapmakers' pieces) — against hand-computed answers: a square in and across the notch of
// an L, bodies wholly inside others, touching, set operations, and a manipulator's
// self-collision modes.
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/piece_interference_checker.hpp"

#include "util/one_nomad_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace orienteer::mapmakers;

namespace {

constexpr auto Safe = Classification::Safe;
constexpr auto Prohibited = Classification::Prohibited;
constexpr auto Contact = Classification::Contact;

Scene planar(const std::string& obstacle, const std::string& nomad) {
    return orienteer::test::planarScene(obstacle, nomad);
}

Scene spatial(const std::string& obstacle, const std::string& nomad) {
    return parseScene(R"({"workspace":{"dims":3,"box":[[-10,10],[-10,10],[-10,10]]},
      "obstacles":[{"name":"o","shape":)" +
                          obstacle + R"(}],
      "nomads":[{"name":"n","shape":)" +
                          nomad + R"(,"dofs":[
        {"name":"x","type":"translate","axis":"x","range":[-9,9]},
        {"name":"y","type":"translate","axis":"y","range":[-9,9]},
        {"name":"z","type":"translate","axis":"z","range":[-9,9]},
        {"name":"a","type":"rotate","axis":"z","range":[-4,4]}]}]})",
                      "cases");
}

// L: the square [0,2]² without its top-right quarter, counter-clockwise and clockwise.
const char* kL = R"({"polygon":[[0,0],[2,0],[2,1],[1,1],[1,2],[0,2]]})";
const char* kLClockwise = R"({"polygon":[[0,2],[1,2],[1,1],[2,1],[2,0],[0,0]]})";
const char* kSquare = R"({"box":[[-0.25,0.25],[-0.25,0.25]]})";

template <class Checker> class TruthCases : public ::testing::Test {};
using Routes = ::testing::Types<InterferenceChecker, PieceInterferenceChecker>;
class RouteNames {
  public:
    template <class T> static std::string GetName(int) {
        return std::is_same_v<T, InterferenceChecker> ? "OwnCells" : "MapmakerPieces";
    }
};
TYPED_TEST_SUITE(TruthCases, Routes, RouteNames);

} // namespace

TYPED_TEST(TruthCases, SquareInTheNotchOfAnLAndAcrossItsElbow) {
    for (const char* l : {kL, kLClockwise}) {
        SCOPED_TRACE(l);
        const TypeParam c(planar(l, kSquare));
        EXPECT_EQ(c.classify({{1.5, 1.5, 0}}), Safe);   // in the notch, 0.25 clear of both sides
        EXPECT_EQ(c.classify({{1.5, 1.5, 0.7}}), Safe); // turned: reaches at most 0.25·√2 < 0.5
        EXPECT_EQ(c.classify({{1, 1, 0}}), Prohibited); // centred on the elbow (re-entrant corner)
        EXPECT_EQ(c.classify({{1.2, 1.2, 0}}), Prohibited);
        EXPECT_EQ(c.classify({{1.5, 1.25, 0}}), Contact);     // bottom side on y = 1
        EXPECT_EQ(c.classify({{1.25, 1.25, 0}}), Contact);    // corner into the elbow
        EXPECT_EQ(c.classify({{1.5, 1.249, 0}}), Prohibited); // 1e-3 into the lower arm
        EXPECT_EQ(c.classify({{1.251, 1.251, 0}}), Safe);
        // Across the L's inside: wholly within it, away from its boundary.
        EXPECT_EQ(c.classify({{0.5, 0.5, 0}}), Prohibited);
        EXPECT_EQ(c.classify({{0.5, 1.5, 0.3}}), Prohibited);
        EXPECT_EQ(c.classify({{2.5, 2.5, 0}}), Safe); // beyond the missing corner
    }
}

TYPED_TEST(TruthCases, WhollyInsideWithoutBoundaryContactIsProhibited) {
    // A small nomad inside a big obstacle, and a big nomad around a small obstacle.
    const TypeParam inBox(planar(R"({"box":[[-3,3],[-3,3]]})", kSquare));
    EXPECT_EQ(inBox.classify({{0.3, -0.2, 0.5}}), Prohibited);
    const TypeParam around(planar(kSquare, R"({"box":[[-3,3],[-3,3]]})"));
    EXPECT_EQ(around.classify({{0.1, 0.1, 1}}), Prohibited);
    const TypeParam inHull(spatial(R"({"hull":[[-3,-3,-3],[3,-3,-3],[0,4,-3],[0,0,4]]})",
                                   R"({"ball":{"center":[0,0,0],"radius":0.3}})"));
    EXPECT_EQ(inHull.classify({{0, 0, 0, 0}}), Prohibited);
    const TypeParam inBall(spatial(R"({"ball":{"center":[1,1,1],"radius":4}})",
                                   R"({"box":[[-0.5,0.5],[-0.5,0.5],[-0.5,0.5]]})"));
    EXPECT_EQ(inBall.classify({{1, 1, 1, 0.4}}), Prohibited);
    const TypeParam inPolygon(planar(kL, R"({"ball":{"center":[0,0],"radius":0.2}})"));
    EXPECT_EQ(inPolygon.classify({{0.5, 1.5, 0}}), Prohibited);
}

TYPED_TEST(TruthCases, TouchingIsContact) {
    const TypeParam faces(
        spatial(R"({"box":[[1,2],[-1,1],[-1,1]]})", R"({"box":[[-1,1],[-1,1],[-1,1]]})"));
    EXPECT_EQ(faces.classify({{0, 0, 0, 0}}), Contact);
    EXPECT_EQ(faces.classify({{0, 1.5, 1.5, 0}}), Contact); // edge on edge
    EXPECT_EQ(faces.classify({{0, 2, 2, 0}}), Contact);     // corner on corner
    EXPECT_EQ(faces.classify({{-1e-3, 0, 0, 0}}), Safe);
    EXPECT_EQ(faces.classify({{1e-3, 0, 0, 0}}), Prohibited);
    // A triangle's apex on a box's side.
    const TypeParam apex(planar(R"({"box":[[1,2],[-1,1]]})", R"({"hull":[[0,0],[-1,1],[-1,-1]]})"));
    EXPECT_EQ(apex.classify({{1, 0.3, 0}}), Contact);
    EXPECT_EQ(apex.classify({{1.001, 0.3, 0}}), Prohibited);
    EXPECT_EQ(apex.classify({{0.999, 0.3, 0}}), Safe);
}

TYPED_TEST(TruthCases, SetOperationsAndPlacements) {
    // Intersection of two crossing bars is the unit square at the origin.
    const TypeParam cross(
        planar(R"({"intersection":[{"box":[[-1,1],[-5,5]]},{"box":[[-5,5],[-1,1]]}]})", kSquare));
    EXPECT_EQ(cross.classify({{1.25, 0, 0}}), Contact);
    EXPECT_EQ(cross.classify({{1.3, 3, 0}}), Safe);
    EXPECT_EQ(cross.classify({{0, 1.2, 0}}), Prohibited);
    // A union with a transformed (turned 90°, moved) arm: the bar [0,4]×[-0.5,0.5] turned to
    // [-0.5,0.5]×[0,4], then moved by (3,0).
    const TypeParam placed(planar(R"({"union":[{"box":[[-1,1],[-1,1]]},
        {"transform":{"translate":[3,0],"rotate":[{"axis":"z","angle":1.5707963267948966}],
                      "shape":{"box":[[0,4],[-0.5,0.5]]}}}]})",
                                  kSquare));
    EXPECT_EQ(placed.classify({{3, 3, 0}}), Prohibited);
    EXPECT_EQ(placed.classify({{3.75, 3, 0}}), Contact);
    EXPECT_EQ(placed.classify({{2, 3, 0}}), Safe);
    EXPECT_EQ(placed.classify({{2, 0, 0}}), Safe);
    // A 3-D frame: a cube with a square hole along z; a thin rod passes through.
    const TypeParam frame(
        spatial(R"({"difference":[{"box":[[-2,2],[-2,2],[-2,2]]},{"box":[[-1,1],[-1,1],[-3,3]]}]})",
                R"({"box":[[-0.5,0.5],[-0.5,0.5],[-4,4]]})"));
    EXPECT_EQ(frame.classify({{0, 0, 0, 0}}), Safe);
    EXPECT_EQ(frame.classify({{0.5, 0, 0, 0}}), Contact);
    EXPECT_EQ(frame.classify({{0.5, 0.5, 0, 0}}), Contact);
    EXPECT_EQ(frame.classify({{0, 0, 0, std::numbers::pi / 4}}), Safe); // √2/2 < 1
    EXPECT_EQ(frame.classify({{0.6, 0, 0, 0}}), Prohibited);
}

TYPED_TEST(TruthCases, ManipulatorSelfCollisionModes) {
    // Links overlapping 0.4 about each joint: adjacent pairs collide only under "all".
    auto arm = [](const std::string& mode) {
        return parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
          "manipulators":[{"name":"arm","self_collision":")" +
                              mode + R"(","links":[
            {"name":"a","shape":{"box":[[-0.2,2.2],[-0.1,0.1]]},"next":[2,0],"joint":{"type":"revolute","axis":"z","range":[-4,4]}},
            {"name":"b","shape":{"box":[[-0.2,2.2],[-0.1,0.1]]},"next":[2,0],"joint":{"type":"revolute","axis":"z","range":[-4,4]}},
            {"name":"c","shape":{"box":[[-0.2,2.2],[-0.1,0.1]]},"joint":{"type":"revolute","axis":"z","range":[-4,4]}}]}]})",
                          "arm");
    };
    const Configuration straight{{0, 0, 0}}, folded{{0, 2.8, 2.8}}, bent{{0, 1.5, 1.5}};
    const TypeParam all(arm("all")), adj(arm("non_adjacent")), none(arm("none"));
    EXPECT_EQ(all.classify(straight), Prohibited);
    EXPECT_EQ(adj.classify(straight), Safe);
    EXPECT_EQ(none.classify(straight), Safe);
    // Folded: c swings back over a, two links apart.
    EXPECT_EQ(adj.classify(folded), Prohibited);
    EXPECT_EQ(none.classify(folded), Safe);
    const CheckReport r = adj.check(folded);
    EXPECT_EQ(r.worst.a, "arm.a");
    EXPECT_EQ(r.worst.b, "arm.c");
    // Bent by 1.5 rad twice: b heads up, c back along −x at y ≈ 2, far clear of a.
    EXPECT_EQ(adj.classify(bent), Safe);
    EXPECT_EQ(all.classify(bent), Prohibited); // adjacent links still overlap at their joints
}

TEST(TruthDisagreements, TheRunningTotalIsTheSumOverQueries) {
    // Configurations close to contact, where GJK solvers are least reliable: a small nomad
    // slid along the top of a box in 1e-9 steps about touching.
    const Scene s = spatial(R"({"box":[[-2,2],[-2,2],[-2,0]]})",
                            R"({"hull":[[-1,-1,0],[1,-1,0],[0,1,0],[0,0,1.5]]})");
    const InterferenceChecker c(s);
    std::size_t sum = 0;
    int prohibited = 0;
    for (int i = -100; i <= 100; ++i) {
        const Configuration q{{0.006 * i, -0.004 * i, 1e-9 * i, 0.02 * i}};
        const CheckReport r = c.check(q);
        sum += r.solverDisagreements;
        prohibited += r.classification == Prohibited;
        // Below z = 0 by more than the tolerance is an overlap, above it is clear.
        const double z = 1e-9 * i, tol = c.tolerance();
        if (z < -tol) {
            EXPECT_EQ(r.classification, Prohibited) << i;
        } else if (z > tol) {
            EXPECT_EQ(r.classification, Safe) << i;
        }
    }
    EXPECT_EQ(c.solverDisagreements(), sum);
    EXPECT_GT(prohibited, 70);
}
