// cspace drive's core (motion/drive.hpp, thesis §9.6.1): hand cases whose answers follow from
// the geometry alone, and every state drive reports checked by the independent FCL route
// (InterferenceChecker): never prohibited, and at a contact event touching.
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <string>

using namespace orienteer::mapmakers;

namespace {

const char* kSquare = R"({"box": [[-0.5, 0.5], [-0.5, 0.5]]})";

std::string nomad(const std::string& name, const std::string& shape, double x, double y,
                  bool rotates = false) {
    return R"({"name": ")" + name + R"(", "shape": )" + shape +
           R"(, "dofs": [{"name": "x", "type": "translate", "axis": "x", "range": [-8, 8]},
                         {"name": "y", "type": "translate", "axis": "y", "range": [-8, 8]})" +
           (rotates ? R"(, {"name": "theta", "type": "rotate", "axis": "z",
                            "range": [-3.141592653589793, 3.141592653589793]})"
                    : "") +
           R"(], "initial": {"x": )" + std::to_string(x) + R"(, "y": )" + std::to_string(y) + "}}";
}

Scene scene(const std::string& obstacles, const std::string& nomads) {
    return parseScene(
        R"({"name": "drive case", "workspace": {"dims": 2, "box": [[-10, 10], [-10, 10]]},
                          "obstacles": [)" +
            obstacles + R"(], "nomads": [)" + nomads + "]}",
        "drive case");
}

const std::string kSlope = R"({"name": "slope", "shape": {"polygon": [[1, -3], [8, -3], [8, 4]]}})";
const std::string kWall = R"({"name": "wall", "shape": {"box": [[3, 4], [-5, 5]]}})";

struct Case {
    Scene scene;
    PreciseMap map;
    explicit Case(Scene s) : scene(std::move(s)), map(PreciseMap::build(scene)) {}

    DriveResult run(std::vector<double> from, std::vector<DriveRole> roles,
                    std::vector<double> target) const {
        DriveResult r = drive(map, {std::move(from), std::move(roles), std::move(target)});
        // Every reported state, by the FCL route: not penetrating by more than 1e-6; an event
        // state touching (within 1e-6), so the events are where contact really begins.
        const InterferenceChecker truth(scene, 1e-6);
        for (const DriveEvent& e : r.events) {
            EXPECT_EQ(truth.classify(Configuration{e.q}), Classification::Contact) << "t=" << e.t;
        }
        EXPECT_NE(truth.classify(Configuration{r.end}), Classification::Prohibited);
        if (r.jammed) {
            EXPECT_EQ(truth.classify(Configuration{r.end}), Classification::Contact);
        }
        return r;
    }
};

constexpr auto D = DriveRole::Driven, F = DriveRole::Free, X = DriveRole::Fixed;

TEST(Drive, SquarePushedAlongASlopeSlidesUpItWhenItsHeightIsFree) {
    const Case c(scene(kSlope, nomad("square", kSquare, 0, -2)));
    // The lower right corner (x + 0.5, y − 0.5) meets the face y = x − 4 at x = 1, then slides
    // along it: y = x − 3.
    const DriveResult r = c.run({0, -2}, {D, F}, {5, 0});
    EXPECT_FALSE(r.jammed);
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_NEAR(r.events[0].t, 0.2, 1e-8);
    EXPECT_EQ(r.events[0].dofs, (std::vector<std::size_t>{0, 1}));
    EXPECT_NEAR(r.end[0], 5, 1e-12);
    EXPECT_NEAR(r.end[1], 2, 1e-7);
}

TEST(Drive, SquareStopsRisingWhereTheSlopeEnds) {
    // The face y = x − 4 ends at (4, 0): the corner leaves it at x = 3.5, y = 0.5, and the
    // square's bottom then passes over the top vertex at that height (frictionless: no push up).
    const std::string ramp =
        R"({"name": "ramp", "shape": {"polygon": [[1, -3], [4, -3], [4, 0]]}})";
    const Case c(scene(ramp, nomad("square", kSquare, 0, -2)));
    const DriveResult r = c.run({0, -2}, {D, F}, {6, 0});
    EXPECT_FALSE(r.jammed);
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_NEAR(r.end[0], 6, 1e-12);
    EXPECT_NEAR(r.end[1], 0.5, 1e-7);
}

TEST(Drive, SquarePushedIntoASlopeJamsWhenItsHeightIsFixed) {
    const Case c(scene(kSlope, nomad("square", kSquare, 0, -2)));
    const DriveResult r = c.run({0, -2}, {D, X}, {5, 0});
    EXPECT_TRUE(r.jammed);
    EXPECT_NEAR(r.t, 0.2, 1e-8);
    EXPECT_NEAR(r.end[0], 1, 1e-7);
    EXPECT_EQ(r.end[1], -2);
}

TEST(Drive, SquarePushedIntoAWallJamsThoughItsHeightIsFree) {
    const Case c(scene(kWall, nomad("square", kSquare, 0, 1)));
    const DriveResult r = c.run({0, 1}, {D, F}, {5, 0});
    EXPECT_TRUE(r.jammed);
    EXPECT_NEAR(r.t, 0.5, 1e-8);
    EXPECT_NEAR(r.end[0], 2.5, 1e-7);
    EXPECT_NEAR(r.end[1], 1, 1e-12); // a wall's normal has no y: nothing moves the height
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_EQ(r.events[0].dofs, (std::vector<std::size_t>{0}));
}

TEST(Drive, SquareSlidingUpASlopeJamsInTheCornerWithAWall) {
    const std::string wall = R"({"name": "wall", "shape": {"box": [[6, 7], [-5, 9]]}})";
    const Case c(scene(kSlope + "," + wall, nomad("square", kSquare, 0, -2)));
    const DriveResult r = c.run({0, -2}, {D, F}, {8, 0});
    EXPECT_TRUE(r.jammed);
    ASSERT_EQ(r.events.size(), 2u);
    EXPECT_NEAR(r.events[0].t, 1.0 / 8, 1e-8);
    EXPECT_NEAR(r.events[1].t, 5.5 / 8, 1e-7);
    EXPECT_NEAR(r.t, 5.5 / 8, 1e-7);
    EXPECT_NEAR(r.end[0], 5.5, 1e-7);
    EXPECT_NEAR(r.end[1], 2.5, 1e-7);
}

TEST(Drive, BarPushedPastAPegTurnsUntilItsEndClearsIt) {
    // A bar 4 × 0.4 driven up (y) with x fixed and its angle free meets the corner (1, 1) of a
    // peg at y = 0.8; the peg then slides along the bar's top face, turning it clockwise, until
    // the bar's corner (2, 0.2) passes it: |(1, 1 − y)| = |(2, 0.2)|, so y = 1 + √3.04, and
    // the angle is that between (2, 0.2) and (1, 1 − y); beyond, the bar moves without turning.
    const std::string bar = R"({"box": [[-2, 2], [-0.2, 0.2]]})";
    const std::string peg = R"({"name": "peg", "shape": {"box": [[1, 1.4], [1, 1.4]]}})";
    const Case c(scene(peg, nomad("bar", bar, 0, 0, true)));
    const DriveResult r = c.run({0, 0, 0}, {X, D, F}, {0, 4, 0});
    EXPECT_FALSE(r.jammed);
    ASSERT_GE(r.events.size(), 1u);
    EXPECT_NEAR(r.events[0].t, 0.2, 1e-8);
    const double release = 1 + std::sqrt(3.04);
    const double angle = std::atan2(1 - release, 1) - std::atan2(0.2, 2);
    EXPECT_EQ(r.end[0], 0);
    EXPECT_NEAR(r.end[1], 4, 1e-12);
    EXPECT_NEAR(r.end[2], angle, 1e-4);
}

TEST(Drive, OneNomadPushesAnotherIntoAWall) {
    // a (x driven) meets b at a.x = 2, pushes it face to face (b.y unchanged: the normal is x)
    // until b meets the wall at b.x = 7.5, a.x = 6.5: jammed.
    const std::string wall = R"({"name": "wall", "shape": {"box": [[8, 9], [-5, 5]]}})";
    const Case c(scene(wall, nomad("a", kSquare, 0, 0) + "," + nomad("b", kSquare, 3, 0.3)));
    const DriveResult r = c.run({0, 0, 3, 0.3}, {D, X, F, F}, {8, 0, 0, 0});
    EXPECT_TRUE(r.jammed);
    ASSERT_EQ(r.events.size(), 2u);
    EXPECT_NEAR(r.events[0].t, 2.0 / 8, 1e-8);
    EXPECT_EQ(r.events[0].dofs, (std::vector<std::size_t>{0, 2}));
    EXPECT_NEAR(r.events[1].t, 6.5 / 8, 1e-7);
    EXPECT_EQ(r.events[1].dofs, (std::vector<std::size_t>{2}));
    EXPECT_NEAR(r.end[0], 6.5, 1e-7);
    EXPECT_NEAR(r.end[2], 7.5, 1e-7);
    EXPECT_NEAR(r.end[3], 0.3, 1e-12);
}

TEST(Drive, FreeMotionWithoutContactReachesTheTarget) {
    const Case c(scene(kWall, nomad("square", kSquare, 0, 1)));
    const DriveResult r = c.run({0, 1}, {D, D}, {2, -3});
    EXPECT_FALSE(r.jammed);
    EXPECT_TRUE(r.events.empty());
    EXPECT_EQ(r.end, (std::vector<double>{2, -3}));
}

TEST(Drive, RefusesAProhibitedStartAndATargetOutOfRange) {
    const Case c(scene(kWall, nomad("square", kSquare, 0, 1)));
    EXPECT_THROW(drive(c.map, {{3.5, 0}, {D, F}, {0, 0}}), DriveInputError);
    EXPECT_THROW(drive(c.map, {{0, 0}, {D, F}, {9, 0}}), DriveInputError);
}

} // namespace

namespace {

TEST(Drive, IndexingStrokeTurnsTheWheelByTheDesignedAngle) {
    // resources/scenes/indexing_2d.json (thesis §9.6.1, Fig. 9.2): the bar's corner (2, y)
    // lifts the wheel's arm until the arm's end (3, −0.3) slides off it, at |(2, y)| = |(3, 0.3)|:
    // one stroke turns the wheel by atan2(√5.09, 2) + atan2(0.3, 3).
    const Scene s =
        loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/indexing_2d.json");
    const Case c(s);
    const DriveResult r = c.run({0, -1}, {F, D}, {0, 4});
    EXPECT_FALSE(r.jammed);
    // One contact begins, the bar's top meeting the arm at y = −0.3; the chords that follow the
    // curved contact meet it again and again, each marked as continuing it.
    ASSERT_GE(r.events.size(), 1u);
    EXPECT_NEAR(r.events[0].t, 0.7 / 5, 1e-8);
    EXPECT_FALSE(r.events[0].continuing);
    EXPECT_EQ(std::count_if(r.events.begin(), r.events.end(),
                            [](const DriveEvent& e) { return !e.continuing; }),
              1);
    EXPECT_NEAR(r.end[0], std::atan2(std::sqrt(5.09), 2) + std::atan2(0.3, 3), 1e-6);
    EXPECT_EQ(r.end[1], 4);
}

} // namespace
