// drive() keeps the map's tape pruned round the last drive's end per thread, for the next drive
// (mapmakers/src/motion/local_tape.hpp). That must not change any answer: a drive gives bit for
// bit what it gives on a fresh thread (nothing kept), whatever was driven before it on its
// thread: another map with the same DOFs, a map built where a destroyed one was, a drive far
// from the kept box. The answers are also checked against the geometry (closed form).
// Outside its kept boxes a drive reads the tape pruned to lattice cells, made the second time a
// cell is asked for (tape_lattice.hpp): random drives each driven three times on one thread (the
// third reads the cells) give what they give alone, and never penetrate (FCL).
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <thread>

using namespace orienteer::mapmakers;

namespace {

// One square nomad (x, y in [−8, 8]) in every scene, so every map has the same DOFs.
Scene scene(const std::string& obstacles) {
    return parseScene(
        R"({"name": "drive cache", "workspace": {"dims": 2, "box": [[-10, 10], [-10, 10]]},
            "obstacles": [)" +
            obstacles + R"(], "nomads": [{"name": "square", "shape": {"box": [[-0.5, 0.5],
            [-0.5, 0.5]]}, "dofs": [{"name": "x", "type": "translate", "axis": "x",
            "range": [-8, 8]}, {"name": "y", "type": "translate", "axis": "y", "range": [-8, 8]}],
            "initial": {"x": 0, "y": -2}}]})",
        "drive cache");
}

const std::string kSlope = R"({"name": "slope", "shape": {"polygon": [[1, -3], [8, -3], [8, 4]]}})";
const std::string kWall = R"({"name": "wall", "shape": {"box": [[3, 4], [-5, 5]]}})";

constexpr auto D = DriveRole::Driven, F = DriveRole::Free;

// The square pushed right from (0, −2), its height free: up the slope to (5, 2), or into the wall
// (its face x = 3 stops the square's side at x = 2.5).
const DriveRequest kPush{{0, -2}, {D, F}, {5, 0}};
// Far from both contacts: down and left, touching nothing.
const DriveRequest kFar{{-6, 6}, {D, D}, {-7, 7}};

/// The drive on a thread of its own: nothing kept from an earlier drive.
DriveResult alone(const PreciseMap& map, const DriveRequest& request) {
    DriveResult r;
    std::thread([&] { r = drive(map, request); }).join();
    return r;
}

void expectSame(const DriveResult& a, const DriveResult& b, const std::string& what) {
    SCOPED_TRACE(what);
    EXPECT_EQ(a.end, b.end);
    EXPECT_EQ(a.t, b.t);
    EXPECT_EQ(a.jammed, b.jammed);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.trajectory, b.trajectory);
    ASSERT_EQ(a.events.size(), b.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) {
        EXPECT_EQ(a.events[i].t, b.events[i].t);
        EXPECT_EQ(a.events[i].q, b.events[i].q);
        EXPECT_EQ(a.events[i].dofs, b.events[i].dofs);
        EXPECT_EQ(a.events[i].continuing, b.events[i].continuing);
    }
}

TEST(DriveCache, TwoMapsDrivenAlternatelyOnOneThreadGiveWhatEachGivesAlone) {
    const Scene slopeScene = scene(kSlope), wallScene = scene(kWall);
    const PreciseMap slope = PreciseMap::build(slopeScene), wall = PreciseMap::build(wallScene);
    const DriveResult slopeAlone = alone(slope, kPush), wallAlone = alone(wall, kPush);
    // The geometry: up the slope to (5, 2); against the wall at x = 2.5, jammed.
    EXPECT_FALSE(slopeAlone.jammed);
    EXPECT_NEAR(slopeAlone.end[1], 2, 1e-7);
    EXPECT_TRUE(wallAlone.jammed);
    EXPECT_NEAR(wallAlone.end[0], 2.5, 1e-7);
    for (int round = 0; round < 2; ++round) {
        expectSame(drive(slope, kPush), slopeAlone, "slope, round " + std::to_string(round));
        expectSame(drive(wall, kPush), wallAlone, "wall, round " + std::to_string(round));
    }
}

TEST(DriveCache, AMapBuiltWhereADestroyedOneWasGetsNothingOfIt) {
    const Scene slopeScene = scene(kSlope), wallScene = scene(kWall);
    auto first = std::make_unique<PreciseMap>(PreciseMap::build(slopeScene));
    drive(*first, kPush);
    drive(*first, kPush);
    first.reset();
    const auto second = std::make_unique<PreciseMap>(PreciseMap::build(wallScene));
    const DriveResult r = drive(*second, kPush);
    expectSame(r, alone(*second, kPush), "wall after a destroyed slope map");
    EXPECT_TRUE(r.jammed);
    EXPECT_NEAR(r.end[0], 2.5, 1e-7);
}

TEST(DriveCache, ADriveFarFromTheKeptBoxGivesWhatItGivesAlone) {
    const Scene s = scene(kSlope + "," + kWall);
    const PreciseMap map = PreciseMap::build(s);
    const DriveResult nearAlone = alone(map, kPush), farAlone = alone(map, kFar);
    EXPECT_FALSE(farAlone.jammed);
    EXPECT_TRUE(farAlone.events.empty());
    EXPECT_EQ(farAlone.end, (std::vector<double>{-7, 7}));
    expectSame(drive(map, kPush), nearAlone, "near");
    expectSame(drive(map, kFar), farAlone, "far after near");
    expectSame(drive(map, kPush), nearAlone, "near after far");
}

TEST(DriveCache, TheSixDofBounceGivesWhatEachDriveGivesAloneAndNeverPenetrates) {
    // tests/bench/mapmakers_drive_bench.cpp's bounce, two rounds each way: the catch across
    // outside the housing, in until its face stops it (x, y free: a jam), back out. Each
    // drive starts where the last ended, so the kept box and the band's tape are reused.
    const Scene s = loadScene(std::string(ORIENTEER_SOURCE_DIR) +
                              "/resources/scenes/housing_catch_3d_6dof.json");
    const PreciseMap map = PreciseMap::build(s);
    const InterferenceChecker truth(s, 1e-6);
    constexpr auto X = DriveRole::Fixed;
    std::vector<double> q{-6, 0, 0, 0, 0, 0};
    for (int i = 0; i < 4; ++i) {
        const double y = i % 2 ? -3.5 : 3.5;
        const std::vector<DriveRequest> legs = {
            {q, {X, D, X, X, X, X}, {0, y, 0, 0, 0, 0}},
            {{-6, y, 0, 0, 0, 0}, {D, F, X, X, X, X}, {-1, 0, 0, 0, 0, 0}},
            {{}, {D, X, X, X, X, X}, {-6, 0, 0, 0, 0, 0}}};
        for (std::size_t l = 0; l < legs.size(); ++l) {
            DriveRequest request = legs[l];
            request.from = q;
            const DriveResult r = drive(map, request);
            expectSame(r, alone(map, request), "leg " + std::to_string(3 * i + l));
            for (const auto& p : r.trajectory)
                EXPECT_NE(truth.classify(Configuration{p}), Classification::Prohibited);
            if (l == 1) {
                // The face's normal has no y: the catch jams against it.
                EXPECT_TRUE(r.jammed);
                EXPECT_EQ(r.events.size(), 1u);
            }
            q = r.end;
        }
    }
}

TEST(DriveCache, RandomDrivesOnTheSixDofHousingDrivenAgainGiveWhatEachGivesAlone) {
    const Scene s = loadScene(std::string(ORIENTEER_SOURCE_DIR) +
                              "/resources/scenes/housing_catch_3d_6dof.json");
    const PreciseMap map = PreciseMap::build(s);
    const InterferenceChecker truth(s, 1e-6);
    constexpr auto X = DriveRole::Fixed;
    std::mt19937 rng(151);
    auto uniform = [&](double lo, double hi) {
        return std::uniform_real_distribution<>(lo, hi)(rng);
    };
    DriveOptions options;
    options.maxSteps =
        40; // a bound on each drive (some slide past it); the comparison is of whatever it did
    int contacts = 0, drives = 0, stopped = 0;
    while (drives < 12) {
        // Round the housing's outer face (the bounce's x = -6 .. -1, y = ±3.5), tilted a little.
        std::vector<double> from{uniform(-6, -2),    uniform(-4, 4),     uniform(-0.5, 0.5),
                                 uniform(-0.2, 0.2), uniform(-0.2, 0.2), uniform(-0.2, 0.2)};
        if (map.classify(from) == Classification::Prohibited) continue;
        std::vector<DriveRole> roles(6, X);
        std::vector<double> target(6, 0.0);
        roles[0] = D;
        target[0] = uniform(-3, 0);
        const int other = std::uniform_int_distribution<>(1, 5)(rng);
        roles[other] = drives % 2 ? F : D;
        target[other] = from[other] + uniform(-0.3, 0.3);
        const DriveRequest request{from, roles, target};
        DriveResult first;
        std::thread([&] { first = drive(map, request, options); }).join(); // nothing kept
        for (int again = 0; again < 3; ++again)
            expectSame(drive(map, request, options), first,
                       "drive " + std::to_string(drives) + ", time " + std::to_string(again));
        for (const auto& p : first.trajectory)
            EXPECT_NE(truth.classify(Configuration{p}), Classification::Prohibited);
        EXPECT_NE(truth.classify(Configuration{first.end}), Classification::Prohibited);
        if (first.steps > options.maxSteps) { // stopped short: not at the target
            EXPECT_LT(first.t, 1.0);
            EXPECT_FALSE(first.jammed);
            stopped += 1;
        }
        contacts += first.events.empty() ? 0 : 1;
        ++drives;
    }
    EXPECT_GE(contacts, 3);  // some drives meet the housing
    EXPECT_LT(contacts, 12); // and some pass it
    EXPECT_GE(stopped, 1);   // and some slide on past maxSteps (stopped where they were)
}

} // namespace
