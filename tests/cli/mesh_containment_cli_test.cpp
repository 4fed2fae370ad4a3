// `cspace validate` on a 3-D mesh scene (docs/cspace.md "cspace validate"): a small box that
// lies wholly inside a mesh obstacle, its surface far from the mesh's, overlaps the obstacle.
// The analytic map says prohibited; the ground truth finds the overlap only by its containment
// test (FCL's triangle tests see no crossing faces), and the report's count says how often.
#include "util/run_process.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using orienteer::test::runProgram;
namespace fs = std::filesystem;

namespace {

fs::path workDir() {
    const fs::path dir =
        fs::temp_directory_path() / ("orienteer_containment_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

// The cube [-2, 2]³ as an OBJ surface, outward triangles.
std::string cubeObj() {
    std::string s;
    for (int i = 0; i < 8; ++i)
        s += "v " + std::to_string(i & 1 ? 2 : -2) + " " + std::to_string(i & 2 ? 2 : -2) + " " +
             std::to_string(i & 4 ? 2 : -2) + "\n";
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        s += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " +
             std::to_string(q[2] + 1) + "\n";
        s += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[2] + 1) + " " +
             std::to_string(q[3] + 1) + "\n";
    }
    return s;
}

// Nomad `pip`, a 0.2-wide box, translating in [-1, 1]³: always at least 0.9 from the surface.
std::string sceneText(double range) {
    const std::string r = std::to_string(range);
    return R"({"workspace": {"dims": 3, "box": [[-5, 5], [-5, 5], [-5, 5]]},
      "obstacles": [{"name": "cube", "shape": {"mesh": {"file": "cube.obj"}}}],
      "nomads": [{"name": "pip", "shape": {"box": [[-0.1, 0.1], [-0.1, 0.1], [-0.1, 0.1]]},
        "dofs": [{"name": "x", "type": "translate", "axis": "x", "range": [-)" +
           r + ", " + r + R"(]},
                 {"name": "y", "type": "translate", "axis": "y", "range": [-1, 1]},
                 {"name": "z", "type": "translate", "axis": "z", "range": [-1, 1]}]}]})";
}

std::size_t countAfter(const std::string& text, const std::string& label) {
    const auto at = text.find(label);
    if (at == std::string::npos) return static_cast<std::size_t>(-1);
    return std::stoul(text.substr(at + label.size()));
}

} // namespace

TEST(CspaceValidateMesh, ABodyInsideAMeshIsFoundByTheContainmentTest) {
    const fs::path dir = workDir();
    std::ofstream(dir / "cube.obj") << cubeObj();
    const std::string scene = (dir / "inside.json").string();
    std::ofstream(scene) << sceneText(1);
    const std::string map = (dir / "inside.map").string();
    auto built = runProgram("cspace", {"map", scene, "-o", map});
    ASSERT_EQ(built.status, 0) << built.err;
    auto at = runProgram("cspace", {"classify", map, "--at", "pip.x=0.5,pip.y=-0.5,pip.z=0"});
    EXPECT_EQ(at.out, "prohibited\n") << at.err;
    // The checker alone, directly: prohibited.
    auto check = runProgram("cspace", {"check", scene, "--at", "pip.x=0,pip.y=0,pip.z=0"});
    EXPECT_NE(check.out.find("prohibited"), std::string::npos) << check.out << check.err;

    const std::size_t n = orienteer::test::sampleBudget(2000);
    auto v = runProgram("cspace", {"validate", scene, map, "--samples", std::to_string(n)});
    EXPECT_EQ(v.status, 0) << v.out << v.err;
    EXPECT_NE(v.out.find("agree: " + std::to_string(n) + " (100 %)"), std::string::npos) << v.out;
    // Every sample is an overlap that only the containment test can see.
    EXPECT_EQ(countAfter(v.out, "containment test: "), n) << v.out;
}

TEST(CspaceValidateMesh, ABodyCrossingTheSurfaceIsNotACountedContainment) {
    const fs::path dir = workDir();
    std::ofstream(dir / "cube.obj") << cubeObj();
    // x reaches 3: the box is inside, crosses the face x = 2, or lies outside.
    const std::string scene = (dir / "across.json").string();
    std::ofstream(scene) << sceneText(3);
    const std::string map = (dir / "across.map").string();
    ASSERT_EQ(runProgram("cspace", {"map", scene, "-o", map}).status, 0);
    const std::size_t n = orienteer::test::sampleBudget(3000);
    auto v = runProgram("cspace", {"validate", scene, map, "--samples", std::to_string(n)});
    EXPECT_EQ(v.status, 0) << v.out << v.err;
    EXPECT_NE(v.out.find("wrong safe: 0, wrong prohibited: 0"), std::string::npos) << v.out;
    const std::size_t held = countAfter(v.out, "containment test: ");
    // Inside, x in [-1.9, 1.9] of [-3, 3]: about 63 %; crossing, |x| in (1.9, 2.1): about 7 %,
    // found by FCL's surface test and not counted.
    EXPECT_GT(held, n / 2) << v.out;
    EXPECT_LT(held, n * 2 / 3 + n / 20) << v.out;
    // The help explains the line.
    auto v2 = runProgram("cspace", {"validate", "--help"});
    EXPECT_NE(v2.out.find("containment test"), std::string::npos);
}
