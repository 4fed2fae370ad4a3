// `cspace info SCENE` and `cspace check` (docs/cspace.md "cspace check"): output, exit statuses and
// one-line errors that name the file, line or key. Every bundled scene must load and be described.
#include "util/run_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using orienteer::test::runProgram;
namespace fs = std::filesystem;

namespace {

const std::string kScenes = std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes";
const std::string kRect = kScenes + "/rectangles.json";

std::string tempFile(const std::string& name, const std::string& content) {
    const fs::path dir =
        fs::temp_directory_path() / ("orienteer_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path p = dir / name;
    std::ofstream(p) << content;
    return p.string();
}

bool oneLine(const std::string& s) {
    return !s.empty() && s.find('\n') == s.size() - 1;
}

} // namespace

TEST(CspaceInfo, DescribesTheDefaultScene) {
    auto r = runProgram("cspace", {"info", kRect});
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* s : {"scene: rectangles", "workspace: 2-D", "block: box, 1 convex piece",
                          "slider: hull, 1 convex piece, 3 DOFs", "C-space dimension: 3",
                          "slider.x translate x [-9, 9]", "slider.theta rotate z"})
        EXPECT_NE(r.out.find(s), std::string::npos) << "lacks " << s << "\n" << r.out;
}

TEST(CspaceInfo, WorksOnEveryBundledScene) {
    int count = 0;
    for (const auto& e : fs::directory_iterator(kScenes)) {
        if (e.path().extension() != ".json") continue;
        ++count;
        auto r = runProgram("cspace", {"info", e.path().string()});
        EXPECT_EQ(r.status, 0) << e.path() << ": " << r.err;
        EXPECT_NE(r.out.find("C-space dimension: "), std::string::npos) << e.path();
        // Only the bitten spheres (ball minus balls, thesis §5.12) lack a convex-piece form.
        const bool bitten = e.path().filename().string().rfind("bitten", 0) == 0;
        EXPECT_EQ(r.out.find("curved (no convex-piece form") != std::string::npos, bitten)
            << e.path() << r.out;
    }
    EXPECT_GE(count, 20);
}

TEST(CspaceInfo, BadScenesAreBadInput) {
    auto r = runProgram(
        "cspace", {"info", tempFile("typo.json",
                                    R"({"workspace":{"dims":2,"box":[[0,1],[0,1]]},"nomad":[]})")});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(oneLine(r.err)) << r.err;
    EXPECT_NE(r.err.find("typo.json: nomad: unknown key 'nomad'"), std::string::npos) << r.err;
    r = runProgram("cspace", {"info", tempFile("notascene.bin", "\x01\x02garbage")});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("notascene.bin: not a scene file"), std::string::npos) << r.err;
    r = runProgram("cspace", {"info", "/nonexistent/x.json"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("/nonexistent/x.json: cannot open"), std::string::npos) << r.err;
}

TEST(CspaceCheck, AtPrintsOneWord) {
    auto r = runProgram("cspace", {"check", kRect, "--at", "slider.x=1,slider.y=0,slider.theta=0"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "contact\n");
    r = runProgram("cspace", {"check", kRect, "--at", "x=1.001,y=0,theta=0"});
    EXPECT_EQ(r.out, "prohibited\n");
    r = runProgram("cspace", {"check", kRect, "--at", "theta=0,x=0.999,y=0"});
    EXPECT_EQ(r.out, "safe\n");
    r = runProgram("cspace", {"check", kRect, "--at", "x=1.001,y=0,theta=0", "--report"});
    EXPECT_NE(r.out.find("prohibited slider overlaps block by 0.001"), std::string::npos) << r.out;
}

TEST(CspaceCheck, BatchHeaderInAnyOrder) {
    const auto csv =
        tempFile("ok.csv", "# comment\ntheta, slider.x ,y\n0,1,0\n0,1.001,0\n\n0,-5,0\n");
    auto r = runProgram("cspace", {"check", kRect, "--batch", csv});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "contact\nprohibited\nsafe\n");
}

TEST(CspaceCheck, BadConfigurationsAreBadInput) {
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"--at", "x=1,y=0"}, "configuration lacks DOF slider.theta"},
        {{"--at", "x=1,y=0,theta=0,w=1"}, "unknown DOF 'w'"},
        {{"--at", "x=10,y=0,theta=0"}, "slider.x=10 is outside its range [-9, 9]"},
        {{"--at", "x=1e,y=0,theta=0"}, "slider.x: malformed number '1e'"},
        {{"--batch", tempFile("missing.csv", "x,y\n1,0\n")},
         "missing.csv:1: header: missing column slider.theta"},
        {{"--batch", tempFile("unknown.csv", "x,y,theta,q\n1,0,0,0\n")},
         "unknown.csv:1: header: unknown DOF 'q'"},
        {{"--batch", tempFile("dup.csv", "x,y,theta,slider.x\n1,0,0,0\n")},
         "dup.csv:1: header: column slider.x appears twice"},
        {{"--batch", tempFile("range.csv", "x,y,theta\n1,0,0\n\n1,20,0\n")},
         "range.csv:4: slider.y=20 is outside its range"},
        {{"--batch", tempFile("nan.csv", "x,y,theta\n1,zero,0\n")},
         "nan.csv:2: slider.y: malformed number 'zero'"},
        {{"--batch", tempFile("short.csv", "x,y,theta\n1,0\n")},
         "short.csv:2: expected 3 values, got 2"},
        {{"--batch", tempFile("empty.csv", "")}, "empty.csv: empty CSV"},
        {{"--batch", "/nonexistent.csv"}, "/nonexistent.csv: cannot open"},
        {{"--at", "x=1,y=0,theta=0", "--batch", "f.csv"}, "give exactly one of --at and --batch"},
        {{"--frob"}, "unknown option '--frob'"},
        {{"--at", "x=1,y=0,theta=0", "--tolerance", "-1"},
         "--tolerance: expected a positive number"},
    };
    for (const auto& c : cases) {
        std::vector<std::string> args = {"check", kRect};
        args.insert(args.end(), c.args.begin(), c.args.end());
        auto r = runProgram("cspace", args);
        EXPECT_EQ(r.status, 2) << c.message << ": " << r.err;
        EXPECT_TRUE(oneLine(r.err)) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos)
            << "expected: " << c.message << "\ngot: " << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

TEST(CspaceCheck, BadSceneIsBadInputNamingThePath) {
    auto r = runProgram(
        "cspace", {"check", tempFile("deg.json", R"({"workspace":{"dims":2,"box":[[-5,5],[-5,5]]},
      "nomads":[{"name":"n","shape":{"hull":[[0,0],[1,1],[2,2]]},"dofs":[]}]})"),
                   "--at", ""});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("deg.json: nomads[0].shape.hull: degenerate hull"), std::string::npos)
        << r.err;
}
