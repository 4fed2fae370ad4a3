// Periodic rotate DOFs at the command line (docs/cspace.md "Configurations", "cspace trace"):
// values beyond a periodic range are wrapped, not refused, in --at, --from/--to and batch files;
// `cspace trace` turns the short way round the seam; `cspace info` says which DOFs wrap.
// Classifications are checked against `cspace check` (the independent interference test).
#include "util/periodic_scene_json.hpp"
#include "util/run_process.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

using orienteer::test::runProgram;

std::string number(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

double traceT(const std::string& out) {
    EXPECT_EQ(out.rfind("t=", 0), 0u) << out;
    return std::stod(out.substr(2));
}

class PeriodicCli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("orienteer_periodic_cli_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir);
        for (bool periodic : {true, false}) {
            const std::string name = periodic ? "periodic" : "bounded";
            std::ofstream((dir / (name + ".json")).string())
                << orienteer::test::periodicBarJson(periodic);
        }
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string scene(bool periodic) const {
        return (dir / (periodic ? "periodic.json" : "bounded.json")).string();
    }
    std::string map(bool periodic, const std::string& method = "analytic") const {
        const std::string path =
            (dir / ((periodic ? "periodic." : "bounded.") + method + ".map")).string();
        if (!std::filesystem::exists(path)) {
            std::vector<std::string> args{"map", scene(periodic), "-o", path, "--method", method};
            if (method != "analytic") args.insert(args.end(), {"--depth", "7"});
            const auto r = runProgram("cspace", args);
            EXPECT_EQ(r.status, 0) << r.err;
        }
        return path;
    }
    std::filesystem::path dir;
};

TEST_F(PeriodicCli, ClassifyWrapsAPeriodicValueInEveryMapKindAsCheckDoes) {
    const double pi = std::numbers::pi;
    for (const std::string method : {"analytic", "collDetBox"}) {
        SCOPED_TRACE(method);
        const std::string m = map(true, method);
        for (double theta : {0.0, 0.5, 1.6, 3.0, pi, -3.1}) {
            const std::string in = "x=0.2,theta=" + number(theta);
            const std::string beyond = "x=0.2,theta=" + number(theta + 2 * pi);
            const std::string below = "x=0.2,theta=" + number(theta - 4 * pi);
            const auto a = runProgram("cspace", {"classify", m, "--at", in});
            ASSERT_EQ(a.status, 0) << a.err;
            for (const auto& q : {beyond, below}) {
                const auto b = runProgram("cspace", {"classify", m, "--at", q});
                EXPECT_EQ(b.status, 0) << b.err;
                EXPECT_EQ(b.out, a.out) << q;
            }
            // The ground truth wraps the same way, and a conservative map never calls a
            // configuration it says is prohibited safe.
            const auto truthIn = runProgram("cspace", {"check", scene(true), "--at", in});
            const auto truthBeyond = runProgram("cspace", {"check", scene(true), "--at", beyond});
            ASSERT_EQ(truthBeyond.status, 0) << truthBeyond.err;
            const std::string word = truthIn.out.substr(0, truthIn.out.find('\n'));
            EXPECT_EQ(truthBeyond.out.substr(0, truthBeyond.out.find('\n')), word);
            if (method == "analytic") {
                EXPECT_EQ(a.out, word + "\n") << in;
            } else if (word == "prohibited") {
                EXPECT_NE(a.out, "safe\n") << in;
            }
        }
        // Batch files wrap too.
        const std::string csv = (dir / "q.csv").string();
        std::ofstream(csv) << "theta,x\n"
                           << number(pi + 2 * pi) << ",0\n"
                           << number(1.6 - 2 * pi) << ",0\n";
        const auto batch = runProgram("cspace", {"classify", m, "--batch", csv});
        EXPECT_EQ(batch.status, 0) << batch.err;
        const auto one = runProgram("cspace", {"classify", m, "--at", "x=0,theta=" + number(pi)});
        const auto two = runProgram("cspace", {"classify", m, "--at", "x=0,theta=1.6"});
        EXPECT_EQ(batch.out, one.out + two.out);
    }
}

TEST_F(PeriodicCli, ABoundedRotationAndATranslationStillRefuseValuesBeyondTheirRange) {
    auto r = runProgram("cspace", {"classify", map(false), "--at", "x=0,theta=7"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--at \"x=0,theta=7\": bar.theta=7 is outside its range"),
              std::string::npos)
        << r.err;
    r = runProgram("cspace", {"classify", map(true), "--at", "x=0.7,theta=7"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("bar.x=0.7 is outside its range [-0.5, 0.5]"), std::string::npos) << r.err;
    r = runProgram("cspace", {"check", scene(false), "--at", "x=0,theta=-7"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("bar.theta=-7 is outside its range"), std::string::npos) << r.err;
}

TEST_F(PeriodicCli, TraceTurnsTheShortWayRoundThroughTheSeam) {
    const double shortWay = 2 * std::numbers::pi - 5.8;
    // Periodic: 2.9 → −2.9 turns 2π − 5.8 through ±π and meets the seam block; the checker agrees
    // that the bar is clear just before the hit and not clear just after.
    for (const std::string method : {"analytic", "collDetBox"}) {
        SCOPED_TRACE(method);
        const auto r = runProgram("cspace", {"trace", map(true, method), "--from",
                                             "x=0.2,theta=2.9", "--to", "x=0.2,theta=-2.9"});
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.out.find(" safe"), std::string::npos) << r.out;
        const double t = traceT(r.out);
        EXPECT_GT(t, 0.0);
        EXPECT_LT(t, 0.5) << "the hit lies before the seam, between 2.9 and pi";
        const double theta = 2.9 + t * shortWay;
        const auto before = runProgram(
            "cspace", {"check", scene(true), "--at", "x=0.2,theta=" + number(theta - 1e-4)});
        EXPECT_EQ(before.out.substr(0, 5), "safe\n") << before.out;
        if (method == "analytic") {
            const auto after = runProgram(
                "cspace", {"check", scene(true), "--at", "x=0.2,theta=" + number(theta + 1e-4)});
            EXPECT_EQ(after.out.substr(0, 11), "prohibited\n") << after.out;
        }
        // The same segment with its ends given a turn away is the same segment.
        const auto turned =
            runProgram("cspace", {"trace", map(true, method), "--from",
                                  "x=0.2,theta=" + number(2.9 - 2 * std::numbers::pi), "--to",
                                  "x=0.2,theta=" + number(-2.9 + 2 * std::numbers::pi)});
        ASSERT_EQ(turned.status, 0) << turned.err;
        EXPECT_NEAR(traceT(turned.out), t, 1e-9);
    }
    // "periodic": false: the same ends, the long way through 0, and the block there.
    const auto r = runProgram(
        "cspace", {"trace", map(false), "--from", "x=0.2,theta=2.9", "--to", "x=0.2,theta=-2.9"});
    ASSERT_EQ(r.status, 0) << r.err;
    const double t = traceT(r.out);
    const double theta = 2.9 - 5.8 * t;
    EXPECT_GT(theta, 0.0);
    EXPECT_LT(theta, 0.2);
    const auto before = runProgram(
        "cspace", {"check", scene(false), "--at", "x=0.2,theta=" + number(theta + 1e-4)});
    const auto after = runProgram(
        "cspace", {"check", scene(false), "--at", "x=0.2,theta=" + number(theta - 1e-4)});
    EXPECT_EQ(before.out.substr(0, 5), "safe\n") << before.out;
    EXPECT_EQ(after.out.substr(0, 11), "prohibited\n") << after.out;
}

TEST_F(PeriodicCli, InfoSaysWhichDofsWrapAndTheMapFileRecordsIt) {
    for (bool periodic : {true, false}) {
        const auto r = runProgram("cspace", {"info", map(periodic)});
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find("format version: 2\n"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("dof: bar.theta rotate z [-3.1415926535897931, 3.1415926535897931]" +
                             std::string(periodic ? " periodic\n" : "\n")),
                  std::string::npos)
            << r.out;
        const auto s = runProgram("cspace", {"info", scene(periodic)});
        EXPECT_EQ(s.out.find("bar.theta rotate z [-3.14159, 3.14159] periodic") !=
                      std::string::npos,
                  periodic)
            << s.out;
    }
}

} // namespace
