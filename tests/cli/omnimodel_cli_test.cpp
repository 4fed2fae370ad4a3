// `cspace map --method <omnimodel>`, `info MAP`, `classify` and `validate` on a CellTree map.
#include "util/run_process.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace {

using orienteer::test::runProgram;

class OmnimodelCli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("orienteer_omni_cli_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir);
        scene = (dir / "discs.json").string();
        map = (dir / "discs.map").string();
        // A disc of radius 1 translating past a disc of radius 2 at the origin: prohibited
        // exactly where |q| < 3.
        std::ofstream(scene) << R"({ "name": "discs",
  "workspace": { "dims": 2, "box": [[-10, 10], [-10, 10]] },
  "obstacles": [ { "name": "post", "shape": { "ball": { "center": [0, 0], "radius": 2 } } } ],
  "nomads": [ { "name": "puck", "shape": { "ball": { "center": [0, 0], "radius": 1 } },
      "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-8, 8] },
                { "name": "y", "type": "translate", "axis": "y", "range": [-8, 8] } ] } ] })";
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::filesystem::path dir;
    std::string scene, map;
};

TEST_F(OmnimodelCli, MapInfoClassifyValidate) {
    auto r =
        runProgram("cspace", {"map", scene, "-o", map, "--method", "collDetBSD", "--depth", "6"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("collDetBSD map of 2 DOFs"), std::string::npos) << r.out;

    r = runProgram("cspace", {"info", map});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("method: collDetBSD"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("contact means: an undecided cell"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("leaves: "), std::string::npos) << r.out;
    // Issue #7 stats: % contact by volume, leaf count, time, peak memory.
    for (const char* key : {"contact_percent: ", "time_s: ", "peak_memory_mb: "})
        EXPECT_NE(r.out.find(key), std::string::npos) << key << " missing from " << r.out;
    const auto at = r.out.find("contact_percent: ");
    if (at != std::string::npos) {
        const double contact = std::stod(r.out.substr(at + 17));
        EXPECT_GT(contact, 0.0); // the disc's boundary is a contact layer at any depth
        EXPECT_LT(contact, 20.0);
    }
    EXPECT_NE(r.out.find("dof: puck.x translate x [-8, 8]"), std::string::npos) << r.out;

    r = runProgram("cspace", {"classify", map, "--at", "x=0,y=0"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "prohibited\n");
    r = runProgram("cspace", {"classify", map, "--at", "x=7,y=7"});
    EXPECT_EQ(r.out, "safe\n");

    const std::size_t n = orienteer::test::sampleBudget(20000);
    r = runProgram("cspace",
                   {"validate", scene, map, "--samples", std::to_string(n), "--seed", "3"});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("wrong safe: 0, wrong prohibited: 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("result: valid\n"), std::string::npos) << r.out;
    // An approximate map's contact answers are its undecided cells: reported as shares of the
    // samples, a thin layer about the circle |q| = 3 here (and never wrong).
    const auto ca = r.out.find("contact answers: ");
    ASSERT_NE(ca, std::string::npos) << r.out;
    const std::size_t contact = std::stoul(r.out.substr(ca + 17));
    EXPECT_GT(contact, 0u) << r.out;
    EXPECT_LT(contact, n / 5) << r.out;
    const auto sp = r.out.find("spurious contact (gap > 1e-06): ");
    ASSERT_NE(sp, std::string::npos) << r.out;
    const std::size_t spurious = std::stoul(r.out.substr(sp + 32));
    EXPECT_LE(spurious, contact) << r.out;
    EXPECT_GT(spurious, 0u) << r.out; // cells straddle the circle: most lie off it
    EXPECT_NE(r.out.find("undecided cells"), std::string::npos) << r.out;
}

TEST_F(OmnimodelCli, OptionsOfTheOtherMethodAreRefused) {
    auto r = runProgram(
        "cspace", {"map", scene, "-o", map, "--method", "isotropicBSD", "--tolerance", "1e-3"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--tolerance applies to the analytic method only"), std::string::npos)
        << r.err;
    r = runProgram("cspace",
                   {"map", scene, "-o", map, "--method", "isotropicBSD", "--depth", "-1"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_FALSE(std::filesystem::exists(map));
}

TEST_F(OmnimodelCli, InfoOnAFileThatIsNeitherSceneNorMap) {
    const std::string junk = (dir / "junk.bin").string();
    std::ofstream(junk) << "not a map";
    auto r = runProgram("cspace", {"info", junk});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("junk.bin: not a scene file"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nor a readable map file"), std::string::npos) << r.err;
}

} // namespace
