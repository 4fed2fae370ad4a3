// Mechanism behaviour over several drives (thesis §9.6.1, Fig. 9.2): an indexing wheel driven
// through cycles, and a latch that does or does not capture its catch. The expected states
// follow from the scenes' geometry (resources/scenes/README.md); every state drive reports is
// checked by the independent FCL route (InterferenceChecker): never penetrating, and where it
// jams, touching.
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/periodic.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

using namespace orienteer::mapmakers;

namespace {

constexpr auto D = DriveRole::Driven, F = DriveRole::Free, X = DriveRole::Fixed;

struct SceneCase {
    Scene scene;
    PreciseMap map;
    InterferenceChecker truth;
    explicit SceneCase(const std::string& file)
        : scene(loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file)),
          map(PreciseMap::build(scene)), truth(scene, 1e-6) {}

    DriveResult run(const std::vector<double>& from, std::vector<DriveRole> roles,
                    std::vector<double> target) const {
        DriveResult r = drive(map, {from, std::move(roles), std::move(target)});
        for (const DriveEvent& e : r.events)
            EXPECT_NE(truth.classify(Configuration{e.q}), Classification::Prohibited)
                << "t=" << e.t;
        EXPECT_NE(truth.classify(Configuration{r.end}), Classification::Prohibited);
        if (r.jammed) {
            EXPECT_EQ(truth.classify(Configuration{r.end}), Classification::Contact);
        }
        return r;
    }
};

/// The signed turn from a to b, in (−π, π].
double turn(double a, double b) {
    return wrapTurn(b - a, -std::numbers::pi, std::numbers::pi);
}

// The pushed arm's end (3, −0.3) slides off the bar's corner (2, y) where |(2, y)| = |(3, 0.3)|:
// the stroke leaves that arm at this wheel angle, whatever angle it began at (the release is a
// place, not an amount).
const double kRelease = std::atan2(std::sqrt(5.09), 2) + std::atan2(0.3, 3);

TEST(DriveCycles, TheWheelIndexesAQuarterTurnEachCycleOfTheBar) {
    // resources/scenes/indexing_cycles_2d.json: the bar goes in, up, out and down. From rest at
    // kRelease − π/2 (the arm below the +x axis where the last stroke left its predecessor) a
    // stroke leaves it at kRelease: π/2 a cycle, the next arm then where this one began (the
    // four arms are π/2 apart). Five cycles pass the wheel's angle through ±π.
    const SceneCase c("indexing_cycles_2d.json");
    std::vector<double> q = {kRelease - std::numbers::pi / 2, 0, -3};
    for (int cycle = 0; cycle < 5; ++cycle) {
        const double start = q[0];
        const std::vector<std::vector<double>> legs = {
            {0, 0, 4}, {0, 1.5, 0}, {0, 0, -3}, {0, 0, 0}};
        const std::vector<std::vector<DriveRole>> roles = {
            {F, X, D}, {F, D, X}, {F, X, D}, {F, D, X}};
        for (std::size_t leg = 0; leg < legs.size(); ++leg) {
            const DriveResult r = c.run(q, roles[leg], legs[leg]);
            ASSERT_FALSE(r.jammed) << "cycle " << cycle << " leg " << leg;
            // Only the stroke up touches the wheel; out, down and in the bar clears it.
            if (leg > 0) {
                EXPECT_TRUE(r.events.empty()) << "cycle " << cycle << " leg " << leg;
                EXPECT_EQ(r.end[0], q[0]);
            }
            q = r.end;
        }
        EXPECT_NEAR(turn(start, q[0]), std::numbers::pi / 2, 1e-6) << "cycle " << cycle;
        EXPECT_NEAR(turn(kRelease + cycle * std::numbers::pi / 2, q[0]), 0, 1e-6);
        EXPECT_EQ(q[1], 0);
        EXPECT_EQ(q[2], -3);
    }
}

TEST(DriveCycles, TheSingleStrokeWheelRocksAndDoesNotIndex) {
    // resources/scenes/indexing_2d.json, the mechanism of thesis Fig. 9.2 that "does not function
    // as an indexing mechanism": the bar strokes up and leaves the wheel at kRelease, but coming
    // back down the same way its underside meets the next arm and turns the wheel back; the next
    // stroke up turns it forward to kRelease again. Cycle after cycle the wheel rocks in place.
    const SceneCase c("indexing_2d.json");
    std::vector<double> q = {0, -1};
    for (int cycle = 0; cycle < 3; ++cycle) {
        const DriveResult up = c.run(q, {F, D}, {0, 4});
        ASSERT_FALSE(up.jammed);
        EXPECT_NEAR(up.end[0], kRelease, 1e-6) << "cycle " << cycle;
        const DriveResult down = c.run(up.end, {F, D}, {0, -1});
        ASSERT_FALSE(down.jammed);
        EXPECT_LT(down.end[0], kRelease - 0.05) << "cycle " << cycle; // turned back
        q = down.end;
    }
}

TEST(DriveCycles, TheRockerLatchCapturesTheBarbedCatch) {
    // resources/scenes/touch_latch_rocker_2d.json: driven in, the catch lifts tooth A over its
    // head, its finger lifts tooth B, so A comes down behind the barb (the lip nearly back at
    // its rest stop, 0); driven back out the barb's undercut face pushes A toward the stop:
    // jammed, captured, with A at the stop.
    const SceneCase c("touch_latch_rocker_2d.json");
    const DriveResult in = c.run({0, -6}, {F, D}, {0, 0.5});
    ASSERT_FALSE(in.jammed);
    EXPECT_FALSE(in.events.empty());
    EXPECT_GT(in.end[0], -0.05); // A down again
    const DriveResult out = c.run(in.end, {F, D}, {0, -6});
    EXPECT_TRUE(out.jammed);
    EXPECT_NEAR(out.end[0], 0, 1e-9); // at the stop
    EXPECT_GT(out.end[1], -2.0);      // held well short of the way out
}

TEST(DriveCycles, TheRockerLatchReleasesACatchWithARampedBack) {
    // resources/scenes/touch_latch_rocker_ramped_2d.json: the same latch and catch, but the head's
    // back is a ramp: driven back out it lifts tooth A again and the catch comes out.
    const SceneCase c("touch_latch_rocker_ramped_2d.json");
    const DriveResult in = c.run({0, -6}, {F, D}, {0, 0.5});
    ASSERT_FALSE(in.jammed);
    const DriveResult out = c.run(in.end, {F, D}, {0, -6});
    EXPECT_FALSE(out.jammed);
    EXPECT_EQ(out.end[1], -6);
    EXPECT_LT(out.end[0], -0.1); // A left lifted: nothing pushes it down again
}

} // namespace
