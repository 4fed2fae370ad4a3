// Design parameters on the command line (docs/cspace.md "cspace map", docs/scene-format.md
// "Design parameters"): a parameter is a map dimension named param.<name>, of analytic and
// omnimodel maps alike; --fix maps one design; bad --fix values are refused with exit 2; plan
// and drive keep a parameter at FROM's value unless --free names it.
#include "util/run_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using orienteer::test::runProgram;

class DesignCli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("orienteer_design_cli_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir);
        scene = (dir / "wall.json").string();
        // The unit box nomad touches the wall [-1, 1] x [-9, h] at y = h + 0.5.
        std::ofstream(scene) << R"({ "workspace": { "dims": 2, "box": [[-10, 10], [-10, 10]] },
  "parameters": [ { "name": "h", "range": [-2, 2], "value": 0.5 } ],
  "obstacles": [ { "name": "wall", "shape": { "box": [[-1, 1], [-9, "h"]] } } ],
  "nomads": [ { "name": "n", "shape": { "box": [[-0.5, 0.5], [-0.5, 0.5]] },
      "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-9, 9] },
                { "name": "y", "type": "translate", "axis": "y", "range": [-8, 9] } ],
      "initial": { "x": -5 } } ] })";
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::filesystem::path dir;
    std::string scene;
};

} // namespace

TEST_F(DesignCli, ParameterIsAMapDimensionAfterTheDofs) {
    const std::string map = (dir / "wall.map").string();
    auto r = runProgram("cspace", {"map", scene, "-o", map});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("analytic map of 3 DOFs"), std::string::npos) << r.out;
    r = runProgram("cspace", {"info", map});
    EXPECT_NE(r.out.find("param.h"), std::string::npos) << r.out;
    r = runProgram("cspace", {"classify", map, "--at", "x=0,y=1,param.h=0.4"});
    EXPECT_EQ(r.out, "safe\n") << r.err;
    r = runProgram("cspace", {"classify", map, "--at", "x=0,y=1,h=0.6"});
    EXPECT_EQ(r.out, "prohibited\n") << r.err;
    r = runProgram("cspace", {"classify", map, "--at", "x=0,y=1,h=0.5"});
    EXPECT_EQ(r.out, "contact\n") << r.err;
    // Along the parameter: the first contact of y = 1 as h rises from -1 to 1 is at h = 0.5.
    r = runProgram("cspace", {"trace", map, "--from", "x=0,y=1,h=-1", "--to", "x=0,y=1,h=1"});
    ASSERT_EQ(r.out.rfind("t=", 0), 0u) << r.out;
    EXPECT_NEAR(std::stod(r.out.substr(2)), 0.75, 1e-6) << r.out;
    EXPECT_NE(r.out.find(" contact"), std::string::npos) << r.out;
    r = runProgram("cspace", {"check", scene, "--at", "x=0,y=1,h=0.6"});
    EXPECT_EQ(r.out.rfind("prohibited", 0), 0u) << r.out;
    r = runProgram("cspace", {"validate", scene, map, "--samples", "4000"});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("result: valid"), std::string::npos) << r.out;
}

TEST_F(DesignCli, FixMapsOneDesign) {
    const std::string map = (dir / "fixed.map").string();
    auto r = runProgram("cspace", {"map", scene, "-o", map, "--fix", "param.h=0.6"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("analytic map of 2 DOFs"), std::string::npos) << r.out;
    r = runProgram("cspace", {"classify", map, "--at", "x=0,y=1"});
    EXPECT_EQ(r.out, "prohibited\n") << r.err;
    r = runProgram("cspace", {"validate", scene, map, "--samples", "2000", "--fix", "h=0.6"});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    // Without the --fix the map is not one of this scene's.
    r = runProgram("cspace", {"validate", scene, map, "--samples", "10"});
    EXPECT_EQ(r.status, 2) << r.out << r.err;
}

TEST_F(DesignCli, BadFixIsRefused) {
    const std::string map = (dir / "x.map").string();
    auto r = runProgram("cspace", {"map", scene, "-o", map, "--fix", "param.h=3"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("param.h=3 is outside its range [-2, 2]"), std::string::npos) << r.err;
    r = runProgram("cspace", {"map", scene, "-o", map, "--fix", "w=1"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("unknown parameter 'w' (this scene has: param.h)"), std::string::npos)
        << r.err;
    r = runProgram("cspace", {"map", scene, "-o", map, "--fix", "h=abc"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("malformed number"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(map));
    // An omnimodel map of one fixed design is fine.
    r = runProgram("cspace", {"map", scene, "-o", map, "--method", "collDetBox", "--fix", "h=0",
                              "--depth", "4"});
    EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(DesignCli, OmnimodelMapsOverTheParameter) {
    const std::string map = (dir / "omni.map").string();
    auto r =
        runProgram("cspace", {"map", scene, "-o", map, "--method", "collDetBSD", "--depth", "5"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("collDetBSD map of 3 DOFs"), std::string::npos) << r.out;
    r = runProgram("cspace", {"info", map});
    EXPECT_NE(r.out.find("param.h"), std::string::npos) << r.out;
    // Far from the wall's top y = h + 0.5 on either side.
    r = runProgram("cspace", {"classify", map, "--at", "x=0,y=2,h=-1"});
    EXPECT_EQ(r.out, "safe\n") << r.err;
    // Inside the wall: never safe (collDetBSD leaves this wall's cells contact: its faces lie
    // on the cells' dyadic planes, so no cell is wholly inside it even for one design).
    r = runProgram("cspace", {"classify", map, "--at", "x=0,y=-1,h=1.5"});
    EXPECT_NE(r.out, "safe\n") << r.err;
    r = runProgram("cspace", {"validate", scene, map, "--samples", "4000"});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("result: valid"), std::string::npos) << r.out;
    // A parameter that turns a face is refused by name.
    const std::string tri = (dir / "tri.json").string();
    std::ofstream(tri) << R"({ "workspace": { "dims": 2, "box": [[-10, 10], [-10, 10]] },
  "parameters": [ { "name": "w", "range": [1, 3], "value": 2 } ],
  "obstacles": [ { "name": "tri", "shape": { "hull": [[-2, 0], [2, 0], [0, "w"]] } } ],
  "nomads": [ { "name": "n", "shape": { "box": [[-0.5, 0.5], [-0.5, 0.5]] },
      "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-9, 9] } ] } ] })";
    r = runProgram("cspace", {"map", tri, "-o", map + "2", "--method", "collDetBox"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("obstacle tri: its set does not move affinely with param.w (a face "
                         "turns)"),
              std::string::npos)
        << r.err;
}

namespace {
// A wall across x = 0 with a slot of half-width g; the 1.1 x 3 box fits through only for g > 1.5.
const char* kSlot = R"({ "workspace": { "dims": 2, "box": [[-10, 10], [-10, 10]] },
  "parameters": [ { "name": "g", "range": [0.21, 2.5], "value": 0.3 } ],
  "obstacles": [ { "name": "wall", "shape": { "union": [
      { "box": [[-0.5, 0.5], [-10, "-g"]] }, { "box": [[-0.5, 0.5], ["g", 10]] } ] } } ],
  "nomads": [ { "name": "n", "shape": { "box": [[-0.55, 0.55], [-1.5, 1.5]] },
      "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-8, 8] },
                { "name": "y", "type": "translate", "axis": "y", "range": [-3, 3] } ] } ] })";
} // namespace

TEST_F(DesignCli, PlanKeepsTheDesignUnlessFree) {
    const std::string slot = (dir / "slot.json").string(), map = (dir / "slot.map").string();
    std::ofstream(slot) << kSlot;
    for (const char* method : {"analytic", "collDetBSD"}) {
        SCOPED_TRACE(method);
        std::vector<std::string> args{"map", slot, "-o", map, "--method", method};
        if (std::string(method) != "analytic") args.insert(args.end(), {"--depth", "5"});
        auto r = runProgram("cspace", args);
        ASSERT_EQ(r.status, 0) << r.err;
        r = runProgram("cspace",
                       {"plan", map, "--from", "x=-5,y=0,g=0.3", "--to", "x=5,y=0,g=0.3"});
        EXPECT_EQ(r.status, 3) << r.out << r.err;
        EXPECT_EQ(r.out.rfind("no path: ", 0), 0u) << r.out;
        r = runProgram("cspace", {"plan", map, "--from", "x=-5,y=0,g=0.3", "--to", "x=5,y=0,g=0.3",
                                  "--free", "param.g"});
        EXPECT_EQ(r.status, 0) << r.out << r.err;
        EXPECT_EQ(r.out.rfind("path: ", 0), 0u) << r.out;
        EXPECT_NE(r.out.find("n.x,n.y,param.g"), std::string::npos) << r.out;
        r = runProgram("cspace",
                       {"plan", map, "--from", "x=-5,y=0,g=2.2", "--to", "x=5,y=0,g=2.0"});
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("--to \"x=5,y=0,g=2.0\": goal has param.g=2, the start 2.2: a plan "
                             "keeps the design (give --free param.g"),
                  std::string::npos)
            << r.err;
        r = runProgram("cspace", {"plan", map, "--from", "x=-5,y=0,g=0.3", "--to", "x=5,y=0,g=0.3",
                                  "--free", "x"});
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("--free: n.x is a DOF, not a design parameter"), std::string::npos)
            << r.err;
    }
}

TEST_F(DesignCli, DriveMovesAParameterOnlyWhenFree) {
    const std::string map = (dir / "wall.map").string();
    auto r = runProgram("cspace", {"map", scene, "-o", map});
    ASSERT_EQ(r.status, 0) << r.err;
    // The box comes down on the wall's top at y = h + 0.5 = 1.
    r = runProgram("cspace", {"drive", map, "--from", "x=0,y=3,h=0.5", "--drive", "y=0"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("contact n obstacle"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("jammed"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("param.h=0.5"), std::string::npos) << r.out;
    // Free, the top gives way: h = y − 0.5 down to y = 0.
    r = runProgram(
        "cspace", {"drive", map, "--from", "x=0,y=3,h=0.5", "--drive", "y=0", "--free", "param.h"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("contact n obstacle"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("reached"), std::string::npos) << r.out;
    const auto at = r.out.find("param.h=");
    ASSERT_NE(at, std::string::npos) << r.out;
    EXPECT_NEAR(std::stod(r.out.substr(at + 8)), -0.5, 1e-5) << r.out;
}
