// Design parameters on the command line (docs/cspace.md "cspace map", docs/scene-format.md
// "Design parameters"): a parameter is a map dimension named param.<name>; --fix maps one
// design; bad --fix values and parameterised omnimodel builds are refused with exit 2.
#include "util/run_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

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

TEST_F(DesignCli, BadFixAndOmnimodelAreRefused) {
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
    r = runProgram("cspace", {"map", scene, "-o", map, "--method", "collDetBox"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("do not map design parameters yet"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(map));
    // An omnimodel map of one fixed design is fine.
    r = runProgram("cspace", {"map", scene, "-o", map, "--method", "collDetBox", "--fix", "h=0",
                              "--depth", "4"});
    EXPECT_EQ(r.status, 0) << r.err;
}
