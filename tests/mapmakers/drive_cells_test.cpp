// cspace drive over cell-tree maps (motion/drive_cells.hpp, thesis §9.6.1 on the ch. 5 maps):
// the hand cases of drive_test.cpp on collDetBSD maps of the same scenes, each answer compared
// with the analytic drive over the scene's precise map, within the cells' resolution; and every
// reported state in a safe cell and not penetrating by the independent FCL route.
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/motion/drive_cells.hpp"
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

using namespace orienteer::mapmakers;

namespace {

Scene scene(const std::string& obstacles) {
    return parseScene(
        R"({"name": "drive case", "workspace": {"dims": 2, "box": [[-10, 10], [-10, 10]]},
            "obstacles": [)" +
            obstacles + R"(], "nomads": [{"name": "square",
            "shape": {"box": [[-0.5, 0.5], [-0.5, 0.5]]},
            "dofs": [{"name": "x", "type": "translate", "axis": "x", "range": [-8, 8]},
                     {"name": "y", "type": "translate", "axis": "y", "range": [-8, 8]}]}]})",
        "drive case");
}

const std::string kSlope = R"({"name": "slope", "shape": {"polygon": [[1, -3], [8, -3], [8, 4]]}})";
const std::string kWall = R"({"name": "wall", "shape": {"box": [[3, 4], [-5, 5]]}})";
const std::string kCornerWall = R"({"name": "wall", "shape": {"box": [[6, 7], [-5, 9]]}})";

constexpr auto D = DriveRole::Driven, F = DriveRole::Free, X = DriveRole::Fixed;

// Both maps of one scene: analytic (the exact answer) and collDetBSD at depth 7 (cells 1/8 wide
// over the DOFs' 16-wide ranges).
struct Case {
    Scene scene;
    PreciseMap precise;
    std::unique_ptr<CellTree> cells;
    double cell = 0; ///< the finest cell side (the larger of the first two DOFs')
    explicit Case(Scene s) : scene(std::move(s)), precise(PreciseMap::build(scene)) {
        ProjectionOptions o;
        o.depth = 7;
        o.threads = 1;
        cells = buildOmnimodelMap(scene, "collDetBSD", o);
        const auto side = finestCellSides(*cells);
        cell = std::max(side[0], side[1]);
    }

    DriveResult exact(const DriveRequest& r) const { return drive(precise, r); }

    DriveResult approximate(const DriveRequest& r) const {
        const DriveResult out = drive(*cells, r);
        // Every reported state in a safe cell, and by the FCL route not penetrating.
        const InterferenceChecker truth(scene, 1e-6);
        auto check = [&](const std::vector<double>& q, const std::string& what) {
            EXPECT_EQ(cells->classify(q), Classification::Safe) << what;
            EXPECT_NE(truth.classify(Configuration{q}), Classification::Prohibited) << what;
        };
        for (const DriveEvent& e : out.events)
            check(e.q, "event at t=" + std::to_string(e.t));
        for (const auto& q : out.trajectory)
            check(q, "trajectory state");
        check(out.end, "end");
        return out;
    }
};

TEST(DriveCells, SquarePushedIntoAWallJamsWithinOneCellOfTheAnalyticAnswer) {
    const Case c(scene(kWall));
    const DriveRequest r{{0, 1}, {D, F}, {5, 0}};
    const DriveResult exact = c.exact(r), cells = c.approximate(r);
    ASSERT_TRUE(exact.jammed);
    EXPECT_TRUE(cells.jammed);
    // Conservative: short of the contact, by at most a cell (and the thousandth of one the drive
    // stops short of the blocking cell).
    EXPECT_LE(cells.end[0], exact.end[0] + 1e-9);
    EXPECT_GE(cells.end[0], exact.end[0] - 1.01 * c.cell);
    EXPECT_NEAR(cells.t, exact.t, 1.01 * c.cell / 5);
    EXPECT_NEAR(cells.end[1], 1, c.cell); // the wall does not push the height
    ASSERT_GE(cells.events.size(), 1u);
    EXPECT_EQ(cells.events[0].dofs, (std::vector<std::size_t>{0}));
}

TEST(DriveCells, SquarePushedAlongASlopeSlidesToWithinAFewCellsOfTheAnalyticEnd) {
    const Case c(scene(kSlope));
    const DriveRequest r{{0, -2}, {D, F}, {5, 0}};
    const DriveResult exact = c.exact(r), cells = c.approximate(r);
    ASSERT_FALSE(exact.jammed);
    EXPECT_FALSE(cells.jammed) << "jammed at t=" << cells.t;
    EXPECT_DOUBLE_EQ(cells.end[0], 5);
    // Above the slope (y = x − 3 at the contact), by a few cells at most.
    EXPECT_GE(cells.end[1], exact.end[1] - 1e-9);
    EXPECT_LE(cells.end[1], exact.end[1] + 4 * c.cell);
    ASSERT_GE(cells.events.size(), 1u);
    // The 45° face passes through the corners of the cells beside it: a cell short of the face
    // across its diagonal is two cells short in x.
    EXPECT_LE(cells.events[0].t, exact.events[0].t + 1e-9);
    EXPECT_GE(cells.events[0].t, exact.events[0].t - 2.01 * c.cell / 5);
    EXPECT_EQ(cells.events[0].dofs, (std::vector<std::size_t>{0, 1}));
}

TEST(DriveCells, SquarePushedIntoASlopeJamsWhenItsHeightIsFixed) {
    const Case c(scene(kSlope));
    const DriveRequest r{{0, -2}, {D, X}, {5, 0}};
    const DriveResult exact = c.exact(r), cells = c.approximate(r);
    ASSERT_TRUE(exact.jammed);
    EXPECT_TRUE(cells.jammed);
    EXPECT_LE(cells.end[0], exact.end[0] + 1e-9);
    EXPECT_GE(cells.end[0], exact.end[0] - 2.01 * c.cell); // the 45° face, as above
    EXPECT_EQ(cells.end[1], -2);
}

TEST(DriveCells, SquareSlidingUpASlopeJamsNearTheCornerWithAWall) {
    const Case c(scene(kSlope + "," + kCornerWall));
    const DriveRequest r{{0, -2}, {D, F}, {8, 0}};
    const DriveResult exact = c.exact(r), cells = c.approximate(r);
    ASSERT_TRUE(exact.jammed);
    EXPECT_TRUE(cells.jammed);
    EXPECT_LE(cells.end[0], exact.end[0] + 1e-9);
    EXPECT_GE(cells.end[0], exact.end[0] - 2 * c.cell);
    EXPECT_NEAR(cells.end[1], exact.end[1], 4 * c.cell);
}

// Sliding up the slope into the wall is two contacts, as the analytic drive reports them: the
// slope's (x and y) and then the wall's (x alone). The cells' normal turns from one face to the
// other as its box nears the corner; that turn is the second event.
TEST(DriveCells, SquareSlidingUpASlopeIntoAWallReportsBothContacts) {
    const Case c(scene(kSlope + "," + kCornerWall));
    const DriveRequest r{{0, -2}, {D, F}, {8, 0}};
    const DriveResult exact = c.exact(r), cells = c.approximate(r);
    ASSERT_EQ(exact.events.size(), 2u);
    ASSERT_EQ(cells.events.size(), 2u);
    const double cellT = c.cell / 8; // x is driven 8 over t in [0, 1]
    for (std::size_t i = 0; i < 2; ++i) {
        SCOPED_TRACE("event " + std::to_string(i));
        EXPECT_FALSE(cells.events[i].continuing);
        EXPECT_EQ(cells.events[i].dofs, exact.events[i].dofs);
        EXPECT_LE(cells.events[i].t, exact.events[i].t + 1e-9);
        EXPECT_GE(cells.events[i].t, exact.events[i].t - 3 * cellT);
    }
}

// A rotation through the cells: the indexing stroke (resources/scenes/indexing_2d.json), the bar
// pushed up past the wheel's arm with the wheel free, turns the wheel within a few angle cells of
// the analytic angle.
TEST(DriveCells, TheIndexingStrokeTurnsTheWheelNearTheAnalyticAngle) {
    const Case c(
        loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/indexing_2d.json"));
    const DriveRequest r{{0, -1}, {F, D}, {0, 4}};
    const DriveResult exact = c.exact(r), cells = c.approximate(r);
    ASSERT_FALSE(exact.jammed);
    ASSERT_GT(exact.end[0], 0.5); // the wheel turns
    EXPECT_FALSE(cells.jammed) << "jammed at t=" << cells.t;
    EXPECT_DOUBLE_EQ(cells.end[1], 4);
    const double angleCell = finestCellSides(*c.cells)[0];
    EXPECT_NEAR(cells.end[0], exact.end[0], 4 * angleCell);
}

// The wheel started half a turn round is the same mechanism (its pins are four-fold symmetric),
// so the stroke turns it across the angle's seam at ±π: the normal estimated about a state by
// the seam must see the cells on the seam's other side (docs/scene-format.md "Periodic DOFs").
TEST(DriveCells, TheIndexingStrokeTurnsTheWheelAcrossTheSeamAsItDoesAwayFromIt) {
    const Case c(
        loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/indexing_2d.json"));
    const double pi = std::acos(-1.0);
    const DriveResult plain = c.approximate(DriveRequest{{0, -1}, {F, D}, {0, 4}});
    for (const double start : {pi, -pi + 0.05}) {
        SCOPED_TRACE("start angle " + std::to_string(start));
        const DriveRequest r{{start, -1}, {F, D}, {start, 4}};
        const DriveResult exact = c.exact(r), cells = c.approximate(r);
        ASSERT_FALSE(exact.jammed);
        EXPECT_FALSE(cells.jammed) << "jammed at t=" << cells.t;
        EXPECT_DOUBLE_EQ(cells.end[1], 4);
        const double angleCell = finestCellSides(*c.cells)[0];
        // Turned as far as the exact drive turns it, measured the short way round.
        EXPECT_NEAR(std::remainder(cells.end[0] - exact.end[0], 2 * pi), 0, 4 * angleCell);
        if (start == pi) {
            EXPECT_NEAR(std::remainder(cells.end[0] - start - plain.end[0], 2 * pi), 0,
                        4 * angleCell);
        }
    }
}

TEST(DriveCells, FreeMotionReachesTheTarget) {
    const Case c(scene(kWall));
    const DriveResult r = c.approximate({{0, 1}, {D, D}, {-5, -6}});
    EXPECT_FALSE(r.jammed);
    EXPECT_TRUE(r.events.empty());
    EXPECT_EQ(r.end, (std::vector<double>{-5, -6}));
}

TEST(DriveCells, RefusesAStartOutsideTheSafeCells) {
    const Case c(scene(kWall));
    EXPECT_THROW(drive(*c.cells, {{3.5, 0}, {D, F}, {0, 0}}), DriveInputError); // prohibited
    EXPECT_THROW(drive(*c.cells, {{2.5, 0}, {D, F}, {0, 0}}), DriveInputError); // contact cell
    EXPECT_THROW(drive(*c.cells, {{0, 0}, {D, F}, {9, 0}}), DriveInputError);   // out of range
}

TEST(DriveCells, TheNoteNamesTheMethodAndDepth) {
    const Case c(scene(kWall));
    EXPECT_EQ(cellDepth(*c.cells), 7);
    EXPECT_NE(cellDriveNote(*c.cells).find("cell-tree map (collDetBSD, depth 7): approximate"),
              std::string::npos);
}

} // namespace
