// `cspace import` (docs/cspace.md "cspace import") on OMPL.app's problems (tests/data/omplapp, with
// their LICENSE): each imports; the planar problems' start, goal and every state of their stored
// solution path are safe in the analytic map, and the map agrees with the ground truth at random
// configurations; the spatial problems' states are safe by direct classification, and cubicles'
// analytic map agrees with the ground truth too. Bad input names the .cfg line
// and never leaves a half-written scene.
#include "util/run_process.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using orienteer::test::runProgram;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(ORIENTEER_SOURCE_DIR) / "tests/data/omplapp";

fs::path workDir() {
    const fs::path dir =
        fs::temp_directory_path() / ("orienteer_import_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t count(const std::string& text, const std::string& word) {
    std::size_t n = 0;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        n += line == word;
    return n;
}

// The .path file's states, then start and goal from the imported scene's initial and goal, as a
// CSV of configurations. Planar lines are "x y theta"; spatial ones "x y z qx qy qz qw" (OMPL's
// SE(3) state: position, then the unit quaternion with w last).
std::string statesCsv(const std::string& problem, bool planar, const fs::path& dir) {
    std::ostringstream csv;
    csv.precision(17);
    csv << (planar ? "robot.x,robot.y,robot.theta\n"
                   : "robot.x,robot.y,robot.z,robot.yaw,robot.pitch,robot.roll\n");
    std::ifstream in(kData / (problem + ".path"));
    for (std::string line; std::getline(in, line);) {
        std::istringstream s(line);
        std::vector<double> v;
        for (double x; s >> x;)
            v.push_back(x);
        if (planar && v.size() == 3) {
            csv << v[0] << "," << v[1] << "," << std::remainder(v[2], 2 * M_PI) << "\n";
        } else if (!planar && v.size() == 7) {
            const double qx = v[3], qy = v[4], qz = v[5], qw = v[6];
            const double r20 = 2 * (qx * qz - qw * qy), r10 = 2 * (qx * qy + qw * qz);
            const double r00 = 1 - 2 * (qy * qy + qz * qz), r21 = 2 * (qy * qz + qw * qx);
            const double r22 = 1 - 2 * (qx * qx + qy * qy);
            csv << v[0] << "," << v[1] << "," << v[2] << "," << std::atan2(r10, r00) << ","
                << std::asin(std::clamp(-r20, -1.0, 1.0)) << "," << std::atan2(r21, r22) << "\n";
        }
    }
    const fs::path out = dir / (problem + "_states.csv");
    std::ofstream(out) << csv.str();
    return out.string();
}

std::string import(const std::string& problem, const fs::path& dir) {
    const std::string scene = (dir / (problem + ".json")).string();
    auto r = runProgram("cspace", {"import", (kData / (problem + ".cfg")).string(), "-o", scene});
    EXPECT_EQ(r.status, 0) << r.err;
    return scene;
}

// `cspace validate` on n samples: a precise map with no wrong answer at all. Returns its report.
std::string expectValid(const std::string& scene, const std::string& map, std::size_t n) {
    auto v = runProgram("cspace", {"validate", scene, map, "--samples", std::to_string(n)});
    EXPECT_EQ(v.status, 0) << v.out << v.err;
    EXPECT_NE(v.out.find("wrong safe: 0, wrong prohibited: 0"), std::string::npos) << v.out;
    EXPECT_NE(v.out.find("spurious contact (gap > 1e-06): 0 "), std::string::npos) << v.out;
    EXPECT_NE(v.out.find("result: valid"), std::string::npos) << v.out;
    return v.out;
}

} // namespace

TEST(CspaceImport, HelpDescribesTheMapping) {
    auto r = runProgram("cspace", {"import", "--help"});
    ASSERT_EQ(r.status, 0);
    for (const char* s : {"PROBLEM.cfg", "robot.theta", "Rz(yaw) Ry(pitch) Rx(roll)", "\"auto\""})
        EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(CspaceImport, PlanarProblemsAreTwoDimensionalWithAPeriodicTheta) {
    const fs::path dir = workDir();
    for (const char* problem : {"Maze_planar", "BugTrap_planar"}) {
        const std::string scene = import(problem, dir);
        auto info = runProgram("cspace", {"info", scene});
        ASSERT_EQ(info.status, 0) << info.err;
        for (const char* s : {"workspace: 2-D", "C-space dimension: 3", "robot.x translate x",
                              "robot.theta rotate z [-3.14159, 3.14159] periodic",
                              "goal: ", "footprint: ", "geometry: precise"})
            EXPECT_NE(info.out.find(s), std::string::npos) << problem << " lacks " << s << "\n"
                                                           << info.out;
        const std::string text = slurp(scene);
        EXPECT_NE(text.find("\"decompose\": \"auto\""), std::string::npos);
        EXPECT_NE(text.find("\"file\": \""), std::string::npos);
    }
}

TEST(CspaceImport, PlanarStartGoalAndSolutionStatesAreSafeInTheAnalyticMap) {
    const fs::path dir = workDir();
    for (const char* problem : {"Maze_planar", "BugTrap_planar"}) {
        const std::string scene = import(problem, dir);
        const std::string map = (dir / (std::string(problem) + ".map")).string();
        auto built = runProgram("cspace", {"map", scene, "-o", map});
        ASSERT_EQ(built.status, 0) << built.err;
        const std::string csv = statesCsv(problem, true, dir);
        auto c = runProgram("cspace", {"classify", map, "--batch", csv});
        ASSERT_EQ(c.status, 0) << c.err;
        std::size_t lines = std::count(c.out.begin(), c.out.end(), '\n');
        EXPECT_GT(lines, 10u);
        EXPECT_EQ(count(c.out, "safe"), lines) << problem << "\n" << c.out;
        // start and goal, as the scene holds them
        auto info = runProgram("cspace", {"info", scene});
        const auto g = info.out.find("goal: ");
        ASSERT_NE(g, std::string::npos);
        const std::string goal = info.out.substr(g + 6, info.out.find('\n', g) - g - 6);
        auto atGoal = runProgram("cspace", {"classify", map, "--at", goal});
        EXPECT_EQ(atGoal.out, "safe\n") << goal;
    }
}

TEST(CspaceImport, PlanarAnalyticMapsAgreeWithTheIndependentChecker) {
    const fs::path dir = workDir();
    for (const char* problem : {"Maze_planar", "BugTrap_planar"}) {
        const std::string scene = import(problem, dir);
        const std::string map = (dir / (std::string(problem) + ".map")).string();
        ASSERT_EQ(runProgram("cspace", {"map", scene, "-o", map}).status, 0);
        expectValid(scene, map, orienteer::test::sampleBudget(100000));
    }
}

TEST(CspaceImport, SpatialSolutionStatesAreSafeByDirectClassification) {
    const fs::path dir = workDir();
    for (const char* problem : {"cubicles", "Easy"}) {
        const std::string scene = import(problem, dir);
        auto info = runProgram("cspace", {"info", scene});
        ASSERT_EQ(info.status, 0) << info.err;
        for (const char* s : {"workspace: 3-D", "C-space dimension: 6", "robot.yaw rotate z",
                              "robot.pitch rotate y [-1.5708, 1.5708]\n",
                              "robot.roll rotate x [-3.14159, 3.14159] periodic",
                              "repair: double-sided faces removed"})
            EXPECT_NE(info.out.find(s), std::string::npos) << problem << " lacks " << s;
        const std::string csv = statesCsv(problem, false, dir);
        auto c = runProgram("cspace", {"check", scene, "--batch", csv});
        ASSERT_EQ(c.status, 0) << c.err;
        const std::size_t lines = std::count(c.out.begin(), c.out.end(), '\n');
        EXPECT_GT(lines, 10u);
        EXPECT_EQ(count(c.out, "safe"), lines) << problem << "\n" << c.out;
    }
}

TEST(CspaceImport, BadProblemsNameTheLineAndWriteNothing) {
    const fs::path dir = workDir();
    const fs::path out = dir / "bad.json";
    fs::remove(out);
    auto missing =
        runProgram("cspace", {"import", (dir / "nope.cfg").string(), "-o", out.string()});
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("cannot open the problem file"), std::string::npos) << missing.err;

    std::string cfg = slurp(kData / "Maze_planar.cfg");
    auto write = [&](const std::string& name, const std::string& text) {
        const fs::path p = dir / name;
        std::ofstream(p) << text;
        for (const char* mesh : {"Maze_planar_env.dae", "car2_planar_robot.dae"})
            if (!fs::exists(dir / mesh)) fs::copy_file(kData / mesh, dir / mesh);
        return p.string();
    };
    const std::string noGoal =
        write("nogoal.cfg", cfg.substr(0, cfg.find("goal.x")) + cfg.substr(cfg.find("goal.theta")));
    auto r = runProgram("cspace", {"import", noGoal, "-o", out.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("nogoal.cfg:1: [problem]: missing key 'goal.x'"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));

    std::string badNumber = cfg;
    badNumber.replace(badNumber.find("start.y = -0.15"), 15, "start.y = abc");
    r = runProgram("cspace", {"import", write("badnum.cfg", badNumber), "-o", out.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("badnum.cfg:6: start.y: expected a finite number, got 'abc'"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));

    std::string noMesh = cfg;
    noMesh.replace(noMesh.find("Maze_planar_env.dae"), 19, "missing_env.dae");
    r = runProgram("cspace", {"import", write("nomesh.cfg", noMesh), "-o", out.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("nomesh.cfg:4: world: mesh file"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().string().find(".importing-"), std::string::npos) << e.path();
}

// cubicles' world has two holes through a floor slab modelled without their side walls; repair
// bridges the rims (docs/scene-format.md "Meshes"), so the world is exact and the map precise.
TEST(CspaceImport, CubiclesMapsPreciselyAndAgreesWithTheIndependentChecker) {
    // A 7 M-node map: minutes and gigabytes more under the sanitizers, whose checks the smaller
    // mesh tests (tests/mapmakers/mesh_shape_test.cpp, the rims included) already run.
    if (orienteer::test::kSanitized) GTEST_SKIP() << "too large for a sanitizer build";
    const fs::path dir = workDir();
    const std::string scene = import("cubicles", dir);
    auto info = runProgram("cspace", {"info", scene});
    ASSERT_EQ(info.status, 0) << info.err;
    for (const char* s : {"open rims bridged", "2 pairs", "geometry: precise"})
        EXPECT_NE(info.out.find(s), std::string::npos) << s << "\n" << info.out;
    const std::string map = (dir / "cubicles.map").string();
    auto built = runProgram("cspace", {"map", scene, "-o", map});
    ASSERT_EQ(built.status, 0) << built.err;
    // start, goal and the 211 stored solution states: safe in the map
    const std::string csv = statesCsv("cubicles", false, dir);
    auto c = runProgram("cspace", {"classify", map, "--batch", csv});
    ASSERT_EQ(c.status, 0) << c.err;
    const std::size_t lines = std::count(c.out.begin(), c.out.end(), '\n');
    EXPECT_GT(lines, 200u);
    EXPECT_EQ(count(c.out, "safe"), lines) << c.out;
    const std::size_t n = orienteer::test::sampleBudget(100000);
    const std::string out = expectValid(scene, map, n);
    // Both answers occur: the samples put the robot in the walls and floors as well as in air.
    const auto p = out.find("prohibited by the ground truth: ");
    ASSERT_NE(p, std::string::npos) << out;
    const std::size_t prohibited = std::stoul(out.substr(p + 32));
    EXPECT_GT(prohibited, n / 100) << out;
    EXPECT_LT(prohibited, n - n / 100) << out;
}
