// `cspace map / classify / trace / validate` on an analytic map, as a user runs them.
#include "util/run_process.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

using orienteer::test::runProgram;

class PreciseCli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("orienteer_precise_cli_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir);
        scene = (dir / "rect.json").string();
        map = (dir / "rect.map").string();
        std::ofstream(scene) << R"({ "name": "rectangles",
  "workspace": { "dims": 2, "box": [[-10, 10], [-10, 10]] },
  "obstacles": [ { "name": "block", "shape": { "box": [[2, 4], [-1, 1]] } } ],
  "nomads": [ { "name": "slider", "shape": { "hull": [[-1, -0.5], [1, -0.5], [1, 0.5], [-1, 0.5]] },
      "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-9, 9] },
        { "name": "y", "type": "translate", "axis": "y", "range": [-9, 9] },
        { "name": "theta", "type": "rotate", "axis": "z", "range": [-3.14159265, 3.14159265] } ] } ] })";
        const auto r = runProgram("cspace", {"map", scene, "-o", map});
        ASSERT_EQ(r.status, 0) << r.err;
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::filesystem::path dir;
    std::string scene, map;
};

TEST_F(PreciseCli, ClassifyPrintsOneWordAConfiguration) {
    auto r =
        runProgram("cspace", {"classify", map, "--at", "slider.x=3,slider.y=0,slider.theta=0.3"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "prohibited\n");
    r = runProgram("cspace", {"classify", map, "--at", "x=-5,y=0,theta=0"});
    EXPECT_EQ(r.out, "safe\n");
    r = runProgram("cspace", {"classify", map, "--at", "x=1,y=0,theta=0"});
    EXPECT_EQ(r.out, "contact\n");
    const std::string csv = (dir / "q.csv").string();
    std::ofstream(csv) << "theta,x,y\n0,3,0\n0,-5,0\n";
    r = runProgram("cspace", {"classify", map, "--batch", csv});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "prohibited\nsafe\n");
}

TEST_F(PreciseCli, TraceFindsTheFirstContact) {
    const auto r = runProgram(
        "cspace", {"trace", map, "--from", "x=-5,y=0,theta=0", "--to", "x=5,y=0,theta=0"});
    EXPECT_EQ(r.status, 0) << r.err;
    ASSERT_EQ(r.out.rfind("t=0.59999999", 0), 0u) << r.out; // nomad edge x+1 meets the block at x=2
    EXPECT_NE(r.out.find(" contact"), std::string::npos) << r.out;
    const auto safe = runProgram(
        "cspace", {"trace", map, "--from", "x=-5,y=0,theta=0", "--to", "x=-5,y=5,theta=1"});
    EXPECT_EQ(safe.out, "t=1 safe\n");
}

std::size_t countAfter(const std::string& out, const std::string& label) {
    const auto at = out.find(label);
    if (at == std::string::npos) return static_cast<std::size_t>(-1);
    return std::stoul(out.substr(at + label.size()));
}

// The precise map and the independent checker agree on every sample. (The checker of before
// this round misjudged about 1 in 10^5 of these, e.g. slider.x=0.953556,y=-0.205323,
// theta=-3.060716, where FCL's own GJK reported penetration 8e-4 with the nomad 0.0097 clear;
// its separating-axis tie-break now decides such cases.)
TEST_F(PreciseCli, ValidateAgreesWithFcl) {
    const std::size_t n = orienteer::test::sampleBudget(100000);
    const auto r = runProgram(
        "cspace", {"validate", scene, map, "--samples", std::to_string(n), "--seed", "3"});
    EXPECT_NE(r.out.find("samples: " + std::to_string(n) + " (seed 3)"), std::string::npos)
        << r.out;
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_GE(countAfter(r.out, "agree: "), n - n / 10000) << r.out;
    EXPECT_EQ(countAfter(r.out, "wrong safe: "), 0u) << r.out;
    EXPECT_EQ(countAfter(r.out, "wrong prohibited: "), 0u) << r.out;
    // Contact is the obstacle's surface: random configurations almost never meet it.
    EXPECT_LE(countAfter(r.out, "contact answers: "), n / 10000) << r.out;
    EXPECT_EQ(countAfter(r.out, "spurious contact (gap > 1e-06): "), 0u) << r.out;
    EXPECT_NE(r.out.find("within band (gap <= 1e-06): "), std::string::npos) << r.out;
}

// A tolerance of 1000 makes every configuration of this scene contact (|potential| is far below
// it everywhere in the DOF ranges): a precise map that promises the C-space obstacle's surface
// everywhere is wrong, and validate must fail it.
TEST_F(PreciseCli, ValidateFailsAMapThatAnswersContactEverywhere) {
    const std::string blurred = (dir / "blurred.map").string();
    auto r = runProgram("cspace", {"map", scene, "-o", blurred, "--tolerance", "1000"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = runProgram("cspace", {"classify", blurred, "--at", "x=-8,y=8,theta=0"});
    ASSERT_EQ(r.out, "contact\n") << "the tolerance no longer blurs the whole map";
    const std::size_t n = orienteer::test::sampleBudget(10000);
    r = runProgram("cspace",
                   {"validate", scene, blurred, "--samples", std::to_string(n), "--seed", "3"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("contact answers: " + std::to_string(n) + " (100 % of samples)"),
              std::string::npos)
        << r.out;
    EXPECT_GE(countAfter(r.out, "spurious contact (gap > 1e-06): "), n - n / 1000) << r.out;
    EXPECT_NE(r.out.find("wrong answers of a precise map"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("result: INVALID\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("spurious contact, WRONG"), std::string::npos) << r.out;
}

TEST_F(PreciseCli, BadInputExitsTwoWithTheReason) {
    auto r = runProgram("cspace", {"classify", map, "--at", "x=12,y=0,theta=0"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("slider.x=12 is outside its range [-9, 9]"), std::string::npos) << r.err;
    r = runProgram("cspace", {"classify", map, "--at", "x=0,y=0,bogus=1"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("unknown DOF 'bogus'"), std::string::npos) << r.err;
    r = runProgram("cspace", {"classify", scene, "--at", "x=0,y=0,theta=0"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("not an Orienteer map file"), std::string::npos) << r.err;
    const std::string other = (dir / "other.json").string();
    std::ofstream(other)
        << R"({ "name": "other", "workspace": { "dims": 2, "box": [[-10, 10], [-10, 10]] },
  "obstacles": [], "nomads": [ { "name": "slider", "shape": { "box": [[-1, 1], [-1, 1]] },
  "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-9, 9] },
            { "name": "y", "type": "translate", "axis": "y", "range": [-9, 9] },
            { "name": "theta", "type": "rotate", "axis": "z", "range": [-3, 3] } ] } ] })";
    r = runProgram("cspace", {"validate", other, map, "--samples", "10"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("this map was made for another scene"), std::string::npos) << r.err;
    const std::string ball = (dir / "ball.json").string();
    std::ofstream(ball)
        << R"({ "name": "b", "workspace": { "dims": 2, "box": [[-10, 10], [-10, 10]] },
  "obstacles": [ { "name": "pillar", "shape": { "ball": { "center": [3, 0], "radius": 1 } } } ],
  "nomads": [ { "name": "slider", "shape": { "box": [[-1, 1], [-1, 1]] },
  "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-9, 9] } ] } ] })";
    r = runProgram("cspace", {"map", ball, "-o", (dir / "b.map").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("obstacle 'pillar' has a curved shape"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("collDetBox"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "b.map"));
}

} // namespace
