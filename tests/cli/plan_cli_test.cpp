// `cspace plan` (docs/cspace.md "cspace plan") as a user runs it: the path file, each of its
// segments checked by `cspace trace` (cut at the seam where it goes the short way round) and by
// `cspace check` densely; "no path" (exit 3) and "undecided" (exit 4) on scenes built to be
// disconnected (tests/data/plan); bad input (exit 2).
#include "util/run_process.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using orienteer::test::runProgram;
constexpr double kPi = std::numbers::pi;

const fs::path kData = fs::path(ORIENTEER_SOURCE_DIR) / "tests/data/plan";

struct Csv {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');)
        out.push_back(f);
    return out;
}

Csv parseCsv(const std::string& text) {
    Csv c;
    std::stringstream in(text);
    std::string line;
    std::getline(in, line);
    c.header = split(line);
    while (std::getline(in, line)) {
        std::vector<double> row;
        for (const auto& f : split(line))
            row.push_back(std::stod(f));
        c.rows.push_back(row);
    }
    return c;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string config(const Csv& c, const std::vector<double>& q) {
    std::ostringstream o;
    o.precision(17);
    for (std::size_t k = 0; k < q.size(); ++k)
        o << (k ? "," : "") << c.header[k] << "=" << q[k];
    return o.str();
}

class PlanCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir = fs::temp_directory_path() / ("orienteer_plan_cli_" + std::to_string(::getpid()));
        fs::create_directories(dir);
    }
    static void TearDownTestSuite() { fs::remove_all(dir); }

    /// The map of a tests/data/plan scene at a depth, made once per run by `cspace map`.
    static std::string mapOf(const std::string& scene, int depth,
                             const std::string& method = "collDetBSD") {
        const fs::path map = dir / (scene + "." + method + "." + std::to_string(depth) + ".map");
        if (!fs::exists(map)) {
            std::vector<std::string> args{"map",      (kData / (scene + ".json")).string(),
                                          "-o",       map.string(),
                                          "--method", method};
            if (method != "analytic") args.insert(args.end(), {"--depth", std::to_string(depth)});
            const auto r = runProgram("cspace", args);
            EXPECT_EQ(r.status, 0) << r.err;
        }
        return map.string();
    }

    /// Every segment of the path: `cspace trace` t=1 safe (a segment that goes the short way
    /// round through ±π of a periodic DOF traced as its two pieces, cut at the seam), and
    /// `cspace check` safe at points at most `step` apart along it.
    static void expectSafe(const std::string& scene, const std::string& map, const Csv& path,
                           const std::vector<bool>& periodic, double step = 0.02) {
        std::ostringstream batch;
        for (std::size_t k = 0; k < path.header.size(); ++k)
            batch << (k ? "," : "") << path.header[k];
        batch << "\n";
        batch.precision(17);
        for (std::size_t i = 0; i + 1 < path.rows.size(); ++i) {
            const auto& a = path.rows[i];
            const auto& b = path.rows[i + 1];
            std::vector<double> d(a.size());
            double len = 0, cut = 2; // cut: the parameter where the segment crosses a seam
            std::size_t seamDof = 0;
            for (std::size_t k = 0; k < a.size(); ++k) {
                d[k] = b[k] - a[k];
                if (periodic[k] && std::abs(d[k]) > kPi) {
                    d[k] += d[k] > 0 ? -2 * kPi : 2 * kPi;
                    cut = ((d[k] > 0 ? kPi : -kPi) - a[k]) / d[k];
                    seamDof = k;
                }
                len += d[k] * d[k];
            }
            auto point = [&](double t, bool after) {
                std::vector<double> q(a.size());
                for (std::size_t k = 0; k < a.size(); ++k)
                    q[k] = a[k] + t * d[k];
                if (cut <= 1 && (after || t > cut))
                    q[seamDof] += d[seamDof] > 0 ? -2 * kPi : 2 * kPi;
                return q;
            };
            std::vector<std::pair<std::vector<double>, std::vector<double>>> pieces;
            if (cut <= 1) {
                auto end = point(cut, false), start = point(cut, true);
                end[seamDof] = d[seamDof] > 0 ? kPi : -kPi;
                start[seamDof] = -end[seamDof];
                pieces = {{a, end}, {start, b}};
            } else {
                pieces = {{a, b}};
            }
            for (const auto& [p, q] : pieces) {
                const auto r = runProgram(
                    "cspace", {"trace", map, "--from", config(path, p), "--to", config(path, q)});
                EXPECT_EQ(r.out, "t=1 safe\n") << "segment " << i << ": " << r.err;
            }
            const int n = std::max(32, static_cast<int>(std::ceil(std::sqrt(len) / step)));
            for (int s = 0; s <= n; ++s) {
                const auto q = point(static_cast<double>(s) / n, false);
                for (std::size_t k = 0; k < q.size(); ++k)
                    batch << (k ? "," : "") << q[k];
                batch << "\n";
            }
        }
        const fs::path csv = dir / "dense.csv";
        std::ofstream(csv) << batch.str();
        const auto r = runProgram(
            "cspace", {"check", (kData / (scene + ".json")).string(), "--batch", csv.string()});
        ASSERT_EQ(r.status, 0) << r.err;
        std::stringstream words(r.out);
        std::size_t count = 0;
        for (std::string w; std::getline(words, w); ++count)
            ASSERT_EQ(w, "safe") << "dense sample " << count;
        EXPECT_GT(count, path.rows.size());
    }

    static fs::path dir;
};

fs::path PlanCli::dir;

TEST_F(PlanCli, WritesAPathThatTraceAndCheckAccept) {
    const std::string map = mapOf("room_wide_doors", 7);
    const fs::path out = dir / "room.csv";
    const auto r = runProgram(
        "cspace", {"plan", map, "--from", "x=0,y=0", "--to", "x=0,y=6", "-o", out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const Csv path = parseCsv(readFile(out));
    EXPECT_EQ(path.header, (std::vector<std::string>{"puck.x", "puck.y"}));
    ASSERT_GE(path.rows.size(), 3u); // the straight line crosses the north wall
    std::ostringstream summary;
    summary << "path: " << path.rows.size() << " waypoints, length ";
    EXPECT_EQ(r.out.rfind(summary.str(), 0), 0u) << r.out;
    const double length = std::stod(r.out.substr(summary.str().size()));
    EXPECT_GT(length, 9.0);
    EXPECT_LT(length, 20.0);
    EXPECT_EQ(path.rows.front(), (std::vector<double>{0, 0}));
    EXPECT_EQ(path.rows.back(), (std::vector<double>{0, 6}));
    expectSafe("room_wide_doors", map, path, {false, false});
    // Without -o the same path follows the summary on standard output.
    const auto s = runProgram("cspace", {"plan", map, "--from", "x=0,y=0", "--to", "x=0,y=6"});
    ASSERT_EQ(s.status, 0) << s.err;
    EXPECT_EQ(s.out, r.out + readFile(out));
}

TEST_F(PlanCli, TheSameSeedWritesTheSamePath) {
    const std::string map = mapOf("room_wide_doors", 7);
    std::vector<std::string> args{"plan", map,        "--from", "x=0.3,y=-1",
                                  "--to", "x=-6,y=5", "--seed", "11"};
    const auto a = runProgram("cspace", args);
    const auto b = runProgram("cspace", args);
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(a.out, b.out);
}

TEST_F(PlanCli, APathThroughTheSeamOfAPeriodicAngle) {
    const std::string map = mapOf("bar_through_seam", 7);
    const auto r =
        runProgram("cspace", {"plan", map, "--from", "y=0,theta=1.5", "--to", "y=0,theta=-1.5"});
    ASSERT_EQ(r.status, 0) << r.err;
    const Csv path = parseCsv(r.out.substr(r.out.find('\n') + 1));
    EXPECT_EQ(path.header, (std::vector<std::string>{"bar.y", "bar.theta"}));
    bool crosses = false;
    for (std::size_t i = 0; i + 1 < path.rows.size(); ++i)
        crosses = crosses || std::abs(path.rows[i + 1][1] - path.rows[i][1]) > kPi;
    EXPECT_TRUE(crosses) << r.out;
    expectSafe("bar_through_seam", map, path, {false, true}, 0.01);
}

TEST_F(PlanCli, ProvesThatNoPathLeavesARoomWithNarrowDoors) {
    const fs::path out = dir / "none.csv";
    auto r = runProgram("cspace", {"plan", mapOf("room_narrow_doors", 7), "--from", "x=0,y=0",
                                   "--to", "x=6,y=0", "-o", out.string()});
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_EQ(r.out.rfind("no path: the start's component of safe and contact cells", 0), 0u)
        << r.out;
    EXPECT_FALSE(fs::exists(out));
    // At depth 6 the doors are contact cells: undecided, and the command that may decide.
    r = runProgram("cspace",
                   {"plan", mapOf("room_narrow_doors", 6), "--from", "x=0,y=0", "--to", "x=6,y=0"});
    EXPECT_EQ(r.status, 4) << r.err;
    EXPECT_EQ(r.out.rfind("undecided: start and goal are joined only through contact cells", 0), 0u)
        << r.out;
    EXPECT_NE(r.out.find("cspace map SCENE -o MAP --method collDetBSD --depth 8\n"),
              std::string::npos)
        << r.out;
    r = runProgram("cspace",
                   {"plan", mapOf("disc_in_ring", 6), "--from", "x=0,y=0", "--to", "x=6,y=0"});
    EXPECT_EQ(r.status, 3) << r.out << r.err;
    EXPECT_EQ(r.out.rfind("no path: ", 0), 0u) << r.out;
}

TEST_F(PlanCli, TimeLimitAndNonConservativeMapsAreUndecided) {
    auto r = runProgram("cspace", {"plan", mapOf("room_narrow_doors", 7), "--from", "x=0,y=0",
                                   "--to", "x=6,y=0", "--time-limit", "1e-12"});
    EXPECT_EQ(r.status, 4) << r.err;
    EXPECT_EQ(r.out.rfind("undecided: time limit of 1e-12 s reached", 0), 0u) << r.out;
    r = runProgram("cspace", {"plan", mapOf("room_narrow_doors", 7, "collDetPoint"), "--from",
                              "x=0.1,y=0.1", "--to", "x=6.1,y=0.1"});
    EXPECT_EQ(r.status, 4) << r.err;
    EXPECT_NE(r.out.find("collDetPoint map is not conservative"), std::string::npos) << r.out;
}

// Analytic maps: the planner divides the map's set itself (docs/cspace.md "cspace plan").
TEST_F(PlanCli, OnAnAnalyticMapAPathThatTraceAndCheckAcceptAndProofsOfNoPath) {
    const std::string wide = mapOf("square_room_wide_doors", 0, "analytic");
    const fs::path out = dir / "analytic.csv";
    auto r = runProgram("cspace",
                        {"plan", wide, "--from", "x=0,y=0", "--to", "x=0,y=6", "-o", out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("path: ", 0), 0u) << r.out;
    EXPECT_NE(r.err.find("of an interval division of"), std::string::npos) << r.err;
    expectSafe("square_room_wide_doors", wide, parseCsv(readFile(out)), {false, false});
    const std::string bar = mapOf("bar_through_seam", 0, "analytic");
    r = runProgram("cspace", {"plan", bar, "--from", "y=0,theta=1.5", "--to", "y=0,theta=-1.5"});
    ASSERT_EQ(r.status, 0) << r.err;
    expectSafe("bar_through_seam", bar, parseCsv(r.out.substr(r.out.find('\n') + 1)), {false, true},
               0.01);
    for (const std::string scene : {"square_room_narrow_doors", "octagon_in_ring"}) {
        r = runProgram("cspace", {"plan", mapOf(scene, 0, "analytic"), "--from", "x=0,y=0", "--to",
                                  "x=6,y=0", "-o", (dir / "none.csv").string()});
        EXPECT_EQ(r.status, 3) << scene << ": " << r.out << r.err;
        EXPECT_EQ(r.out.rfind("no path: the start's component of safe and contact cells", 0), 0u)
            << r.out;
        EXPECT_FALSE(fs::exists(dir / "none.csv"));
    }
    // Refinement stopped above the doors' resolution: undecided, and the option that may decide.
    r = runProgram("cspace", {"plan", mapOf("square_room_narrow_doors", 0, "analytic"), "--from",
                              "x=0.1,y=0.1", "--to", "x=6.1,y=0.1", "--max-depth", "3"});
    EXPECT_EQ(r.status, 4) << r.out << r.err;
    EXPECT_EQ(r.out.rfind("undecided: start and goal are joined only through cells that interval "
                          "arithmetic leaves undecided at the deepest division",
                          0),
              0u)
        << r.out;
    EXPECT_NE(r.out.find("a deeper division may decide: --max-depth 5\n"), std::string::npos)
        << r.out;
}

#ifdef ORIENTEER_HAVE_OMPL
// --planner NAME: OMPL's planner, the map its validity checker and exact trace its motion check.
TEST_F(PlanCli, AnOmplPlannerWritesAPathThatTraceAndCheckAccept) {
    const std::string map = mapOf("square_room_wide_doors", 0, "analytic");
    auto r = runProgram("cspace", {"plan", map, "--from", "x=0,y=0", "--to", "x=0,y=6", "--planner",
                                   "rrtconnect", "--seed", "3"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("OMPL's rrtconnect"), std::string::npos) << r.err;
    expectSafe("square_room_wide_doors", map, parseCsv(r.out.substr(r.out.find('\n') + 1)),
               {false, false});
    // Where the cell planner proves no path, OMPL runs to its limit and proves nothing.
    r = runProgram("cspace",
                   {"plan", mapOf("square_room_narrow_doors", 0, "analytic"), "--from", "x=0,y=0",
                    "--to", "x=6,y=0", "--planner", "kpiece", "--time-limit", "0.3"});
    EXPECT_EQ(r.status, 4) << r.out << r.err;
    EXPECT_EQ(r.out.rfind("undecided: OMPL's kpiece found no path in 0.3 s", 0), 0u) << r.out;
}
#endif

TEST_F(PlanCli, BadInputIsRefusedWithOneLine) {
    const std::string map = mapOf("room_wide_doors", 6);
    const std::string rect = (dir / "rect.map").string();
    ASSERT_EQ(runProgram("cspace", {"map", ORIENTEER_SOURCE_DIR "/resources/scenes/rectangles.json",
                                    "-o", rect})
                  .status,
              0);
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{map, "--from", "x=0,q=0", "--to", "x=0,y=6"}, "--from \"x=0,q=0\": unknown DOF 'q'"},
        {{map, "--from", "x=0,y=0", "--to", "x=30,y=6"},
         "--to \"x=30,y=6\": puck.x=30 is outside its range [-8, 8]"},
        {{map, "--from", "x=0,y=3.5", "--to", "x=0,y=6"},
         "--from \"x=0,y=3.5\": start is prohibited by the map"},
        {{map, "--from", "x=0,y=0", "--to", "x=0.1,y=2.5"},
         "--to \"x=0.1,y=2.5\": goal lies in a contact cell (depth"},
        {{map, "--from", "x=0,y=0"}, "--from and --to are required"},
        {{map, "--from", "x=0,y=0", "--to", "x=0,y=6", "--planner", "nonsense"},
         "--planner: unknown planner 'nonsense' (this build has 'cells'"},
        {{map, "--from", "x=0,y=0", "--to", "x=0,y=6", "--planner", "rrtconnect", "--max-depth",
          "9"},
         "--max-depth: only with --planner cells"},
        {{map, "--from", "x=0,y=0", "--to", "x=0,y=6", "--time-limit", "0"},
         "--time-limit: expected a positive number of seconds, got 0"},
        {{map, "--from", "x=0,y=0", "--to", "x=0,y=6", "--seed", "-1"},
         "--seed: expected at least 0"},
        {{map, "--from", "x=0,y=0", "--to", "x=0,y=6", "--max-depth", "9"},
         "--max-depth: only for analytic maps"},
        {{rect, "--from", "x=-5,y=0,theta=0", "--to", "x=5,y=0,theta=0", "--max-depth", "31"},
         "--max-depth: expected 1 to 30, got 31"},
        {{rect, "--from", "x=-5,y=0,theta=0", "--to", "x=5,y=0,theta=0", "--max-depth", "0"},
         "--max-depth: expected at least 1"},
        {{(dir / "missing.map").string(), "--from", "x=0", "--to", "x=1"}, "missing.map"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args{"plan"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        const auto r = runProgram("cspace", args);
        EXPECT_EQ(r.status, 2) << c.message << ": " << r.out;
        EXPECT_EQ(r.err.rfind("cspace plan: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

} // namespace
