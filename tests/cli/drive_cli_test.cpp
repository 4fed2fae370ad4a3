// `cspace drive` (docs/cspace.md "cspace drive") as a user runs it: a square pushed up a slope
// into a wall, events and end state in the documented format, the end checked by `cspace check`
// (the FCL route); bad input exits 2 with a one-line message naming the option.
#include "util/run_process.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using orienteer::test::runProgram;

const fs::path kScene = fs::path(ORIENTEER_SOURCE_DIR) / "tests/data/drive/slope_corner_2d.json";

class DriveCli : public ::testing::Test {
  protected:
    void SetUp() override {
        map_ = fs::temp_directory_path() / ("drive_cli_" + std::to_string(getpid()) + ".map");
        const auto r = runProgram(
            "cspace", {"map", kScene.string(), "-o", map_.string(), "--method", "analytic"});
        ASSERT_EQ(r.status, 0) << r.err;
    }
    void TearDown() override { fs::remove(map_); }
    fs::path map_;
};

TEST_F(DriveCli, SlidesUpTheSlopeAndJamsAtTheWallNamingTheBodies) {
    const auto r = runProgram("cspace", {"drive", map_.string(), "--from", "x=0,y=-2", "--drive",
                                         "x=8", "--free", "y", "--scene", kScene.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    // Contact with the slope at x = 1 (t = 1/8), with the wall at x = 5.5 (t = 5.5/8).
    EXPECT_EQ(r.out, "t=0.125000000884 contact square slope\n"
                     "t=0.687500000625 contact square wall\n"
                     "end: square.x=5.500000004999996,square.y=2.4999999979289314 jammed at "
                     "t=0.687500000625\n");
    const auto check =
        runProgram("cspace", {"check", kScene.string(), "--at",
                              "square.x=5.500000004999996,square.y=2.4999999979289314",
                              "--tolerance", "1e-6"});
    EXPECT_EQ(check.out, "contact\n") << check.err;
}

TEST_F(DriveCli, WithoutTheSceneAFixedObstacleIsNamedObstacle) {
    const auto r = runProgram(
        "cspace", {"drive", map_.string(), "--from", "x=0,y=-2", "--drive", "x=3", "--free", "y"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "t=0.33333333569 contact square obstacle");
    EXPECT_NE(r.out.find(" reached\n"), std::string::npos) << r.out;
}

// On a cell-tree map of the same scene (docs/cspace.md "cspace drive", approximate): the note
// first, then the same motion within the cells' resolution, its end not penetrating by
// `cspace check` (the FCL route).
TEST(DriveCliCells, OnACellTreeMapSaysItIsApproximateAndJamsNearTheAnalyticEnd) {
    const fs::path map =
        fs::temp_directory_path() / ("drive_cli_cells_" + std::to_string(getpid()) + ".map");
    const auto built = runProgram("cspace", {"map", kScene.string(), "-o", map.string(), "--method",
                                             "collDetBSD", "--depth", "7"});
    ASSERT_EQ(built.status, 0) << built.err;
    const auto r = runProgram("cspace", {"drive", map.string(), "--from", "x=0,y=-2", "--drive",
                                         "x=8", "--free", "y", "--scene", kScene.string()});
    fs::remove(map);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string first = r.out.substr(0, r.out.find('\n'));
    EXPECT_EQ(first.rfind("note: cell-tree map (collDetBSD, depth 7): approximate, within one "
                          "cell of the contact",
                          0),
              0u)
        << r.out;
    EXPECT_NE(r.out.find("\nt="), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" contact square obstacle\n"), std::string::npos) << r.out;
    // The analytic end is x = 5.5, y = 2.5 (DriveCli above); cells are 1/8 wide.
    // "end: square.x=X,square.y=Y jammed at t=T"
    const std::size_t at = r.out.find("end: square.x="), jam = r.out.find(" jammed at t=", at);
    ASSERT_TRUE(at != std::string::npos && jam != std::string::npos) << r.out;
    const std::string config = r.out.substr(at + 5, jam - at - 5);
    const std::size_t comma = config.find(",square.y=");
    ASSERT_NE(comma, std::string::npos) << r.out;
    EXPECT_NEAR(std::stod(config.substr(9, comma - 9)), 5.5 - 0.125, 0.13);
    EXPECT_NEAR(std::stod(config.substr(comma + 10)), 2.5, 0.5);
    const auto check =
        runProgram("cspace", {"check", kScene.string(), "--at", config, "--tolerance", "1e-6"});
    EXPECT_NE(check.out, "prohibited\n") << check.err;
    EXPECT_EQ(check.status, 0) << check.err;
}

TEST_F(DriveCli, BadInputExitsTwoNamingTheOption) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--from", "x=0,y=-2", "--drive", "z=3"}, "--drive: unknown DOF 'z'"},
        {{"--from", "x=0,y=-2", "--drive", "x=3", "--free", "x"}, "--free: square.x is driven"},
        {{"--from", "x=0,y=-2", "--drive", "x=30"}, "--drive: square.x=30"},
        {{"--from", "x=6,y=0", "--drive", "x=3"}, "--from: the start configuration is prohibited"},
        {{"--from", "x=0,y=-2"}, "--from and --drive are required"},
    };
    for (const auto& [extra, message] : cases) {
        std::vector<std::string> args = {"drive", map_.string()};
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = runProgram("cspace", args);
        EXPECT_EQ(r.status, 2) << message;
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err; // one line
    }
}

} // namespace

namespace {

// The indexing stroke (resources/scenes/indexing_2d.json): the bar meets the wheel's arm once
// and slides along it, a curved contact traced chord by chord; that is one contact line, with
// the scene and without it.
TEST(DriveCliIndexing, ACurvedContactIsOneEventLine) {
    const fs::path scene = fs::path(ORIENTEER_SOURCE_DIR) / "resources/scenes/indexing_2d.json";
    const fs::path map =
        fs::temp_directory_path() / ("drive_index_" + std::to_string(getpid()) + ".map");
    ASSERT_EQ(
        runProgram("cspace", {"map", scene.string(), "-o", map.string(), "--method", "analytic"})
            .status,
        0);
    for (const bool named : {true, false}) {
        std::vector<std::string> args = {
            "drive",   map.string(), "--from", "wheel.angle=0,bar.y=-1",
            "--drive", "bar.y=4",    "--free", "wheel.angle"};
        if (named) args.insert(args.end(), {"--scene", scene.string()});
        const auto r = runProgram("cspace", args);
        ASSERT_EQ(r.status, 0) << r.err;
        std::size_t lines = 0;
        for (std::size_t at = r.out.find(" contact "); at != std::string::npos;
             at = r.out.find(" contact ", at + 1))
            ++lines;
        EXPECT_EQ(lines, 1u) << r.out.substr(0, 400);
        EXPECT_EQ(r.out.rfind("t=0.14", 0), 0u) << r.out.substr(0, 200);
        EXPECT_NE(r.out.find(" reached\n"), std::string::npos);
    }
    fs::remove(map);
}

} // namespace

namespace {

// Legs separated by ';' (docs/cspace.md "cspace drive"): three cycles of the indexing bar (in,
// up, out, down) as one command. Leg k covers t from k − 1 to k; the stroke up of each cycle
// meets the wheel at 1/7 of its leg (the arm's lowest point is 1 above the bar's start), and
// each cycle turns the wheel π/2 (resources/scenes/README.md).
TEST(DriveCliLegs, ThreeCyclesOfTheIndexingBarTurnTheWheelThreeQuarterTurns) {
    const fs::path scene =
        fs::path(ORIENTEER_SOURCE_DIR) / "resources/scenes/indexing_cycles_2d.json";
    const fs::path map =
        fs::temp_directory_path() / ("drive_legs_" + std::to_string(getpid()) + ".map");
    ASSERT_EQ(
        runProgram("cspace", {"map", scene.string(), "-o", map.string(), "--method", "analytic"})
            .status,
        0);
    const std::string cycle = "bar.y=4;bar.x=1.5;bar.y=-3;bar.x=0";
    const double release = std::atan2(std::sqrt(5.09), 2) + std::atan2(0.3, 3);
    const auto r = runProgram(
        "cspace",
        {"drive", map.string(), "--from",
         "wheel.angle=" + std::to_string(release - M_PI / 2) + ",bar.x=0,bar.y=-3", "--drive",
         cycle + ";" + cycle + ";" + cycle, "--free", "wheel.angle", "--scene", scene.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<double> times;
    for (std::size_t at = r.out.find("t="); at != std::string::npos; at = r.out.find("\nt=", at)) {
        at += r.out[at] == '\n' ? 1 : 0;
        times.push_back(std::stod(r.out.substr(at + 2)));
        EXPECT_EQ(r.out.substr(r.out.find(' ', at), 19), " contact wheel bar\n");
        ++at;
    }
    ASSERT_EQ(times.size(), 3u) << r.out;
    for (std::size_t k = 0; k < 3; ++k)
        EXPECT_NEAR(times[k], 4.0 * k + 1.0 / 7, 1e-7);
    const auto end = r.out.find("end: wheel.angle=");
    ASSERT_NE(end, std::string::npos) << r.out;
    const double angle = std::stod(r.out.substr(end + 17));
    EXPECT_NEAR(angle, release + M_PI - 2 * M_PI, 1e-6); // release + 3π/2 − π/2, wrapped
    EXPECT_NE(r.out.find(",bar.x=0,bar.y=-3 reached\n"), std::string::npos) << r.out;

    const auto bad =
        runProgram("cspace", {"drive", map.string(), "--from", "wheel.angle=0,bar.x=0,bar.y=-3",
                              "--drive", "bar.y=4;bar.x", "--free", "wheel.angle"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--drive leg 2: expected dof=value, got 'bar.x'"), std::string::npos)
        << bad.err;
    fs::remove(map);
}

} // namespace
