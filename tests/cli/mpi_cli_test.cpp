// `mpirun -np N cspace ...` (docs/cluster.md), run as a user would: the same map cell for cell as
// one process builds, for every method on three scenes, at 2 ranks and 3 oversubscribed;
// `cspace info` naming the ranks; bad options refused once, before any work; a rank killed
// mid-build and Ctrl-C to mpirun each failing the run with nothing written; batch
// classification split across ranks in row order.
#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/omnimodel/cell_tree.hpp"

#include "util/run_process.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using orienteer::test::runExecutable;
using orienteer::test::runProgram;

namespace {

const std::string kCspace = std::string(ORIENTEER_BIN_DIR) + "/cspace";

// Also in the ctest ENVIRONMENT; repeated so the binary runs alone too.
const std::vector<std::string> kEnv = {
    "OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1", "OMPI_MCA_btl=self,vader",
    "OMPI_MCA_btl_vader_single_copy_mechanism=none"};

std::string scenePath(const std::string& file) {
    return std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> mpirun(int ranks, std::vector<std::string> cspaceArgs) {
    std::vector<std::string> a = {"-np", std::to_string(ranks), "--oversubscribe", kCspace};
    a.insert(a.end(), cspaceArgs.begin(), cspaceArgs.end());
    return a;
}

std::unique_ptr<orienteer::mapmakers::CellTree> cellTree(const std::string& path) {
    auto m = orienteer::mapmakers::loadMap(path);
    auto* t = dynamic_cast<orienteer::mapmakers::CellTree*>(m.get());
    if (!t) return nullptr;
    m.release();
    return std::unique_ptr<orienteer::mapmakers::CellTree>(t);
}

/// mpirun started in the background, its output going to files.
struct Background {
    pid_t pid = -1;
    fs::path out, err;
    Background(const std::vector<std::string>& args, const fs::path& dir) {
        out = dir / "mpirun.out";
        err = dir / "mpirun.err";
        pid = ::fork();
        if (pid == 0) {
            ::setpgid(0, 0); // its own process group, as a shell job
            const int in = ::open("/dev/null", O_RDONLY);
            const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            ::dup2(in, 0);
            ::dup2(o, 1);
            ::dup2(e, 2);
            for (const auto& kv : kEnv)
                ::putenv(::strdup(kv.c_str()));
            std::vector<char*> argv;
            argv.push_back(const_cast<char*>(ORIENTEER_MPIEXEC));
            for (const auto& a : args)
                argv.push_back(const_cast<char*>(a.c_str()));
            argv.push_back(nullptr);
            ::execv(ORIENTEER_MPIEXEC, argv.data());
            ::_exit(127);
        }
    }
    /// Exit status (-1 when killed by a signal).
    int wait() {
        int raw = 0;
        ::waitpid(pid, &raw, 0);
        pid = -1;
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }
    ~Background() {
        if (pid > 0) {
            ::kill(-pid, SIGKILL);
            ::waitpid(pid, nullptr, 0);
        }
    }
};

/// Processes whose command line mentions `marker`, with their MPI rank (-1 when none).
std::vector<std::pair<pid_t, int>> ranksMentioning(const std::string& marker) {
    std::vector<std::pair<pid_t, int>> found;
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string name = e.path().filename();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        const std::string cmd = slurp(e.path() / "cmdline");
        if (cmd.find(marker) == std::string::npos || cmd.find("cspace") == std::string::npos)
            continue;
        if (slurp(e.path() / "stat").find(") Z") != std::string::npos) continue; // a zombie
        const std::string env = slurp(e.path() / "environ");
        int rank = -1;
        const std::string key = std::string("OMPI_COMM_WORLD_RANK=");
        const auto at = env.find(key);
        if (at != std::string::npos) rank = std::atoi(env.c_str() + at + key.size());
        if (rank >= 0) found.emplace_back(static_cast<pid_t>(std::stol(name)), rank);
    }
    return found;
}

/// Polls (bounded) until `ready` holds; false if it never did.
template <class F> bool eventually(F&& ready) {
    for (int i = 0; i < 1200; ++i) {
        if (ready()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

class MpiCli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("orienteer_mpi_cli_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::size_t entries() const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
    }
    fs::path dir;
};

struct Scenario {
    const char* scene;
    const char* depth;
};

TEST_F(MpiCli, EveryMethodBuildsTheOneProcessMapCellForCell) {
    for (const Scenario sc :
         {Scenario{"rectangles.json", "3"}, Scenario{"medium_spheres_2d.json", "5"},
          Scenario{"two_link_arm.json", "5"}}) {
        for (const char* method :
             {"collDetPoint", "collDetBox", "collDetBSD", "isotropicBSD", "L-collDetBSD"}) {
            const std::string tag = std::string(sc.scene) + " " + method;
            const std::string one = (dir / "one.map").string();
            auto r = runProgram("cspace", {"map", scenePath(sc.scene), "-o", one, "--method",
                                           method, "--depth", sc.depth, "--threads", "1"});
            ASSERT_EQ(r.status, 0) << tag << r.err;
            const auto expected = cellTree(one);
            ASSERT_TRUE(expected);
            for (int ranks : {2, 3}) {
                const std::string many = (dir / "many.map").string();
                r = runExecutable(ORIENTEER_MPIEXEC,
                                  mpirun(ranks, {"map", scenePath(sc.scene), "-o", many, "--method",
                                                 method, "--depth", sc.depth, "--threads", "1"}),
                                  kEnv);
                ASSERT_EQ(r.status, 0) << tag << " np " << ranks << "\n" << r.out << r.err;
                EXPECT_NE(r.out.find("built across " + std::to_string(ranks) + " ranks"),
                          std::string::npos)
                    << r.out;
                const auto built = cellTree(many);
                ASSERT_TRUE(built);
                EXPECT_TRUE(built->sameCells(*expected))
                    << tag << " np " << ranks << ": " << built->leafCount() << " leaves against "
                    << expected->leafCount();
                EXPECT_EQ(built->method(), expected->method());
                EXPECT_EQ(built->stats().entries.at("ranks"), std::to_string(ranks));
                fs::remove(many);
            }
            fs::remove(one);
        }
    }
}

// docs/scene-format.md "Design parameters": a map over a parameter is a cell tree with one more
// dimension, and the ranks build it cell for cell as one process does.
TEST_F(MpiCli, MapsOverADesignParameterCellForCell) {
    for (const char* method : {"collDetBSD", "L-collDetBSD"}) {
        const std::string one = (dir / "one.map").string(), many = (dir / "many.map").string();
        const std::vector<std::string> args{"map",       scenePath("snap_fit_2d.json"),
                                            "-o",        one,
                                            "--method",  method,
                                            "--depth",   "3",
                                            "--threads", "1"};
        auto r = runProgram("cspace", args);
        ASSERT_EQ(r.status, 0) << method << r.err;
        const auto expected = cellTree(one);
        ASSERT_TRUE(expected);
        EXPECT_EQ(expected->dofs().back().name, "param.depth");
        std::vector<std::string> ranked = args;
        ranked[3] = many;
        r = runExecutable(ORIENTEER_MPIEXEC, mpirun(2, ranked), kEnv);
        ASSERT_EQ(r.status, 0) << method << "\n" << r.out << r.err;
        const auto built = cellTree(many);
        ASSERT_TRUE(built);
        EXPECT_TRUE(built->sameCells(*expected))
            << method << ": " << built->leafCount() << " leaves against " << expected->leafCount();
        fs::remove(one);
        fs::remove(many);
    }
}

TEST_F(MpiCli, InfoPrintsTheRanksAndTheirShares) {
    const std::string map = (dir / "m.map").string();
    auto r = runExecutable(
        ORIENTEER_MPIEXEC,
        mpirun(3, {"map", scenePath("medium_spheres_2d.json"), "-o", map, "--method", "collDetBSD",
                   "--depth", "6", "--threads", "1", "--split-depth", "8"}),
        kEnv);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    r = runProgram("cspace", {"info", map});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("ranks: 3\n"), std::string::npos) << r.out;
    const auto leavesAt = r.out.find("leaves: ");
    ASSERT_NE(leavesAt, std::string::npos);
    const unsigned long leaves = std::stoul(r.out.substr(leavesAt + 8));
    unsigned long sum = 0;
    for (int k = 0; k < 3; ++k) {
        const std::string key = "rank " + std::to_string(k) + ": ";
        const auto at = r.out.find(key);
        ASSERT_NE(at, std::string::npos) << r.out;
        sum += std::stoul(r.out.substr(at + key.size()));
        EXPECT_NE(r.out.find(" leaves (", at), std::string::npos);
    }
    EXPECT_EQ(sum, leaves) << r.out; // every leaf is some rank's
}

TEST_F(MpiCli, BadOptionsAreRefusedOnceBeforeAnyWork) {
    const std::string map = (dir / "bad.map").string();
    const std::string scene = scenePath("rectangles.json");
    struct Bad {
        std::vector<std::string> args;
        const char* says;
    };
    for (const Bad& b : {Bad{{"--method", "collDetBSD", "--depth", "31"}, "--depth"},
                         Bad{{"--method", "collDetBSD", "--depth", "3", "--split-depth", "10"},
                             "--split-depth: expected 1..9"},
                         Bad{{"--method", "collDetBSB"}, "unknown method 'collDetBSB'"},
                         Bad{{"--method", "collDetBSD", "--threads", "0"}, "--threads"}}) {
        std::vector<std::string> args = {"map", scene, "-o", map};
        args.insert(args.end(), b.args.begin(), b.args.end());
        const auto r = runExecutable(ORIENTEER_MPIEXEC, mpirun(2, args), kEnv);
        EXPECT_EQ(r.status, 2) << b.says << "\n" << r.err;
        const auto first = r.err.find("cspace map: ");
        ASSERT_NE(first, std::string::npos) << r.err;
        EXPECT_NE(r.err.find(b.says, first), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("cspace map: ", first + 1), std::string::npos)
            << "said more than once: " << r.err;
        EXPECT_FALSE(fs::exists(map));
    }
    EXPECT_EQ(entries(), 0u);
}

// A long build (seconds on one core), so there is time to interrupt it mid-way.
std::vector<std::string> longBuild(const std::string& map) {
    return {"map",       scenePath("medium_spheres_3d.json"),
            "-o",        map,
            "--method",  "collDetBSD",
            "--depth",   "6",
            "--threads", "1"};
}

TEST_F(MpiCli, ARankKilledMidBuildFailsTheRunNamingItAndWritesNothing) {
    const std::string map = (dir / "killed.map").string();
    Background run(mpirun(3, longBuild(map)), dir);
    // Mid-build: rank 0 reports progress, and rank 1 is running.
    ASSERT_TRUE(eventually([&] {
        return slurp(run.err).find("% of C-space") != std::string::npos;
    })) << slurp(run.err);
    pid_t victim = -1;
    ASSERT_TRUE(eventually([&] {
        for (auto [pid, rank] : ranksMentioning(map))
            if (rank == 1) victim = pid;
        return victim > 0;
    }));
    ASSERT_EQ(::kill(victim, SIGKILL), 0);
    const int status = run.wait();
    const std::string err = slurp(run.err);
    EXPECT_NE(status, 0) << err;
    EXPECT_NE(err.find("rank 1"), std::string::npos) << err;
    EXPECT_NE(err.find("nothing written"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(map));
    EXPECT_EQ(entries(), 2u) << "only mpirun's own output files"; // no partial map, no scratch
    EXPECT_TRUE(eventually([&] { return ranksMentioning(map).empty(); })) << "ranks left running";
}

TEST_F(MpiCli, CtrlCToMpirunCancelsEveryRank) {
    const std::string map = (dir / "cancelled.map").string();
    Background run(mpirun(2, longBuild(map)), dir);
    ASSERT_TRUE(eventually([&] {
        return slurp(run.err).find("% of C-space") != std::string::npos;
    })) << slurp(run.err);
    ASSERT_EQ(::kill(run.pid, SIGINT), 0);
    const int status = run.wait();
    const std::string err = slurp(run.err);
    EXPECT_NE(status, 0) << err;
    EXPECT_NE(err.find("cspace map: cancelled; nothing written"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(map));
    EXPECT_EQ(entries(), 2u);
    EXPECT_TRUE(eventually([&] { return ranksMentioning(map).empty(); })) << "ranks left running";
}

TEST_F(MpiCli, BatchClassificationIsSplitAcrossRanksInOrder) {
    const std::string map = (dir / "discs.map").string();
    auto r = runProgram("cspace", {"map", scenePath("medium_spheres_2d.json"), "-o", map,
                                   "--method", "collDetBSD", "--depth", "6"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = runProgram("cspace", {"info", map});
    // Random rows over the map's DOF box, header from the map's own DOF names.
    std::vector<std::string> names;
    std::vector<std::pair<double, double>> ranges;
    std::istringstream info(r.out);
    for (std::string line; std::getline(info, line);) {
        if (line.rfind("dof: ", 0) != 0) continue;
        std::istringstream l(line.substr(5));
        std::string name, type, axis, range;
        l >> name >> type >> axis;
        std::getline(l, range);
        double lo = 0, hi = 0;
        ASSERT_EQ(std::sscanf(range.c_str(), " [%lf, %lf]", &lo, &hi), 2) << line;
        names.push_back(name);
        ranges.emplace_back(lo, hi);
    }
    ASSERT_EQ(names.size(), 2u) << r.out;
    const std::string csv = (dir / "rows.csv").string();
    {
        std::ofstream f(csv);
        f << names[0] << "," << names[1] << "\n";
        std::mt19937 rng(7);
        for (int i = 0; i < 2001; ++i) { // not a multiple of the rank count
            for (std::size_t k = 0; k < 2; ++k)
                f << (k ? "," : "")
                  << std::uniform_real_distribution<double>(ranges[k].first, ranges[k].second)(rng);
            f << "\n";
        }
    }
    const auto one = runProgram("cspace", {"classify", map, "--batch", csv});
    ASSERT_EQ(one.status, 0) << one.err;
    EXPECT_NE(one.out.find("safe\n"), std::string::npos);
    EXPECT_NE(one.out.find("prohibited\n"), std::string::npos);
    for (int ranks : {2, 3}) {
        const auto many = runExecutable(ORIENTEER_MPIEXEC,
                                        mpirun(ranks, {"classify", map, "--batch", csv}), kEnv);
        ASSERT_EQ(many.status, 0) << many.err;
        EXPECT_TRUE(many.out == one.out) << "np " << ranks << ": answers differ or out of order";
    }
    // A bad row is refused by rank 0 naming the file and line, once.
    { std::ofstream(csv, std::ios::app) << "1e9,0\n"; }
    const auto bad =
        runExecutable(ORIENTEER_MPIEXEC, mpirun(2, {"classify", map, "--batch", csv}), kEnv);
    EXPECT_EQ(bad.status, 2) << bad.err;
    EXPECT_NE(bad.err.find("rows.csv"), std::string::npos) << bad.err;
    EXPECT_TRUE(bad.out.empty()) << bad.out;
}

} // namespace
