// The precise (analytic) map of whole scenes against the FCL InterferenceChecker
// (docs/scene-format.md ground truth) on many random configurations, trace against dense sampling,
// map files.
#include "orienteer/mapmakers/precise/precise_map.hpp"

#include "orienteer/mapmakers/io/map_file.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/pose.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include "util/polytope_oracle.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>

namespace orienteer::mapmakers {
namespace {

std::string dofJson(const std::string& name, const std::string& type, const std::string& axis,
                    double lo, double hi) {
    std::ostringstream s;
    s << "{\"name\":\"" << name << "\",\"type\":\"" << type << "\",\"axis\":\"" << axis
      << "\",\"range\":[" << lo << "," << hi << "]}";
    return s.str();
}

const std::string kPi = "3.141592653589793";

std::string xyTheta() {
    return dofJson("x", "translate", "x", -6, 6) + "," + dofJson("y", "translate", "y", -6, 6) +
           "," + dofJson("theta", "rotate", "z", -3.141592653589793, 3.141592653589793);
}

std::string scene2d(const std::string& obstacles, const std::string& nomadShape,
                    const std::string& dofs) {
    return R"({"name":"t","workspace":{"dims":2,"box":[[-8,8],[-8,8]]},"obstacles":[)" + obstacles +
           R"(],"nomads":[{"name":"slider","shape":)" + nomadShape + R"(,"dofs":[)" + dofs + "]}]}";
}

std::string scene3d(const std::string& obstacles, const std::string& nomadShape,
                    const std::string& dofs) {
    return R"({"name":"t3","workspace":{"dims":3,"box":[[-6,6],[-6,6],[-6,6]]},"obstacles":[)" +
           obstacles + R"(],"nomads":[{"name":"nomad","shape":)" + nomadShape + R"(,"dofs":[)" +
           dofs + "]}]}";
}

std::string xyz(double r = 4) {
    return dofJson("x", "translate", "x", -r, r) + "," + dofJson("y", "translate", "y", -r, r) +
           "," + dofJson("z", "translate", "z", -r, r);
}
std::string rot(const std::string& name, const std::string& axis) {
    return dofJson(name, "rotate", axis, -3.141592653589793, 3.141592653589793);
}

// Independent of the kernel and of FCL: numeric separating-axis test over every piece pair
// (tests/util/polytope_oracle.hpp); negative inside (minus the penetration depth).
double oracleSeparation(const Scene& scene, const Configuration& q) {
    const auto pose = nomadPose(scene.nomads[0], q.values.data());
    const auto nomadPieces = movingPieces(scene, MovingRef{});
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t o = 0; o < scene.obstacles.size(); ++o)
        for (const auto& op : obstaclePieces(scene, o))
            for (const auto& np : nomadPieces)
                best = std::min(best,
                                test::posedSeparation(op, np, pose.translation(), pose.linear()));
    return best;
}

struct Validation {
    std::size_t samples = 0, prohibited = 0;
    std::size_t disagreements = 0; ///< map ≠ FCL
    /// map ≠ FCL where the independent SAT oracle agrees with the map to 1e-9 and puts the
    /// configuration farther than 1e-6 from contact: the checker is wrong there, not the map.
    std::size_t checkerErrors = 0;
    double worstDistance = 0; ///< max FCL distance / penetration at a map error
};

Validation validate(const Scene& scene, const PreciseMap& map, std::size_t n, unsigned seed) {
    const InterferenceChecker checker(scene);
    std::mt19937 rng(seed);
    Validation v;
    std::vector<double> batch;
    std::vector<Configuration> configs;
    for (std::size_t s = 0; s < n; ++s) {
        Configuration q;
        for (const Dof& d : scene.dofs)
            q.values.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
        configs.push_back(q);
        batch.insert(batch.end(), q.values.begin(), q.values.end());
    }
    std::vector<Classification> answers(n);
    map.classifyBatch(batch, answers);
    for (std::size_t s = 0; s < n; ++s) {
        const Classification single = map.classify(configs[s].values);
        EXPECT_EQ(single, answers[s]) << "classify and classifyBatch disagree";
        const Classification truth = checker.classify(configs[s]);
        ++v.samples;
        if (truth == Classification::Prohibited) ++v.prohibited;
        if (truth == single) continue;
        ++v.disagreements;
        const CheckReport report = checker.check(configs[s]);
        const double oracle = oracleSeparation(scene, configs[s]);
        const double value = map.potential(configs[s].values);
        const bool checkerWrong = std::abs(oracle - value) < 1e-9 && std::abs(oracle) > 1e-6;
        if (checkerWrong)
            ++v.checkerErrors;
        else
            v.worstDistance =
                std::max({v.worstDistance, report.worst.distance, report.worst.penetration});
        std::cerr << (checkerWrong ? "FCL checker error at " : "map disagreement at ")
                  << formatConfiguration(scene, configs[s]) << ": map " << toString(single)
                  << " (potential " << value << "), FCL " << toString(truth) << " (distance "
                  << report.worst.distance << ", penetration " << report.worst.penetration
                  << " with " << report.worst.b << "), SAT oracle " << oracle << "\n";
    }
    return v;
}

void expectValid(const std::string& json, std::size_t n, unsigned seed) {
    const Scene scene = parseScene(json, "test scene");
    const PreciseMap map = PreciseMap::build(scene);
    const Validation v = validate(scene, map, n, seed);
    EXPECT_GT(v.prohibited, n / 50) << "too few prohibited samples to test anything";
    EXPECT_LT(v.prohibited, n - n / 50) << "too few safe samples";
    EXPECT_LE(v.disagreements - v.checkerErrors, n / 1000) << "more than 0.1 % map errors";
    EXPECT_LE(v.checkerErrors, n / 1000) << "FCL and the SAT oracle disagree too often";
    EXPECT_LE(v.worstDistance, 1e-6) << "a map error farther than 1e-6 from contact";
}

const std::string kRectangle = R"({"hull":[[-1,-0.5],[1,-0.5],[1,0.5],[-1,0.5]]})";

TEST(PreciseMap, RectanglesXYThetaAgreeWithFcl) {
    expectValid(scene2d(R"({"name":"block","shape":{"box":[[2,4],[-1,1]]}},
                           {"name":"wall","shape":{"transform":{"translate":[-3,2],"rotate":[{"axis":"z","angle":0.6}],
                            "shape":{"box":[[-2,2],[-0.4,0.4]]}}}})",
                        kRectangle, xyTheta()),
                10000, 1);
}

TEST(PreciseMap, NonConvexPolygonsAgreeWithFcl) {
    // An L-shaped obstacle, a U-shaped nomad and a halfspace floor clipped to the workspace.
    expectValid(
        scene2d(
            R"({"name":"ell","shape":{"polygon":[[0,0],[4,0],[4,1],[1,1],[1,3],[0,3]]}},
                           {"name":"floor","shape":{"halfspace":{"normal":[0,1],"offset":5}}})",
            R"({"polygon":[[-1.5,-1],[1.5,-1],[1.5,1],[0.8,1],[0.8,-0.3],[-0.8,-0.3],[-0.8,1],[-1.5,1]]})",
            xyTheta()),
        10000, 2);
}

const std::string kCuboidObstacles =
    R"({"name":"block","shape":{"box":[[1,3],[-1,1],[-1,1]]}},
       {"name":"slab","shape":{"transform":{"translate":[-2,0,0],"rotate":[{"axis":"x","angle":0.5},{"axis":"z","angle":0.3}],
        "shape":{"box":[[-1,1],[-2,2],[-0.3,0.3]]}}}})";
const std::string kCuboid = R"({"box":[[-1,1],[-0.5,0.5],[-0.3,0.3]]})";

TEST(PreciseMap, CuboidsTranslationAgreeWithFcl) {
    expectValid(scene3d(kCuboidObstacles, kCuboid, xyz()), 10000, 3);
}

TEST(PreciseMap, CuboidsXYZThetaAgreeWithFcl) {
    expectValid(scene3d(kCuboidObstacles, kCuboid, xyz() + "," + rot("theta", "z")), 10000, 4);
}

TEST(PreciseMap, CuboidsRollPitchRollAgreeWithFcl) {
    expectValid(
        scene3d(kCuboidObstacles, kCuboid,
                xyz() + "," + rot("phi", "z") + "," + rot("theta", "y") + "," + rot("psi", "z")),
        10000, 5);
}

TEST(PreciseMap, NomadWithSomeDofsAgreesWithFcl) {
    expectValid(scene3d(kCuboidObstacles, kCuboid,
                        rot("pitch", "y") + "," + dofJson("x", "translate", "x", -4, 4) + "," +
                            dofJson("z", "translate", "z", -1, 1)),
                10000, 6);
}

// A nomad lacking θ is the full x′y′θ map sliced at θ = 0.
TEST(PreciseMap, FewerDofsIsTheSliceOfTheFullMap) {
    const std::string obstacles = R"({"name":"block","shape":{"box":[[2,4],[-1,1]]}})";
    const PreciseMap full =
        PreciseMap::build(parseScene(scene2d(obstacles, kRectangle, xyTheta()), "full"));
    const PreciseMap xy =
        PreciseMap::build(parseScene(scene2d(obstacles, kRectangle,
                                             dofJson("x", "translate", "x", -6, 6) + "," +
                                                 dofJson("y", "translate", "y", -6, 6)),
                                     "xy"));
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-6, 6);
    int prohibited = 0;
    for (int i = 0; i < 2000; ++i) {
        const double x = u(rng), y = u(rng);
        const std::vector<double> a{x, y}, b{x, y, 0.0};
        EXPECT_NEAR(xy.potential(a), full.potential(b), 1e-12);
        prohibited += xy.classify(a) == Classification::Prohibited;
    }
    EXPECT_GT(prohibited, 20);
}

TEST(PreciseMap, OutOfRangeConfigurationsThrow) {
    const PreciseMap map = PreciseMap::build(parseScene(
        scene2d(R"({"name":"block","shape":{"box":[[2,4],[-1,1]]}})", kRectangle, xyTheta()), "s"));
    try {
        map.classify(std::vector<double>{7, 0, 0});
        FAIL() << "no exception";
    } catch (const std::out_of_range& e) {
        EXPECT_NE(std::string(e.what()).find("slider.x=7 is outside its range [-6, 6]"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(map.classify(std::vector<double>{0, 0}), std::out_of_range);
}

TEST(PreciseMap, CurvedShapesAreRefusedNamingBodyAndMethods) {
    const std::string json = scene2d(
        R"({"name":"pillar","shape":{"ball":{"center":[3,0],"radius":1}}})", kRectangle, xyTheta());
    try {
        PreciseMap::build(parseScene(json, "s"));
        FAIL() << "no exception";
    } catch (const PreciseMapError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("obstacle 'pillar'"), std::string::npos) << m;
        for (const char* method :
             {"collDetBox", "collDetBSD", "isotropicBSD", "L-collDetBSD", "collDetPoint"})
            EXPECT_NE(m.find(method), std::string::npos) << m;
    }
}

// trace against dense sampling of the SAT oracle (independent of the kernel) and bisection.
// (Not FCL: its convex-convex test misjudges thin pieces, see the validate() log.)
TEST(PreciseMap, TraceMatchesDenseSamplingAndBisection) {
    const Scene scene = parseScene(scene2d(R"({"name":"block","shape":{"box":[[2,4],[-1,1]]}},
        {"name":"thin","shape":{"box":[[-3,-2.98],[-6,6]]}})",
                                           kRectangle, xyTheta()),
                                   "s");
    const PreciseMap map = PreciseMap::build(scene);
    std::mt19937 rng(11);
    int hits = 0;
    for (int seg = 0; seg < 60; ++seg) {
        Configuration a, b;
        for (const Dof& d : scene.dofs) {
            std::uniform_real_distribution<double> u(d.lo, d.hi);
            a.values.push_back(u(rng));
            b.values.push_back(u(rng));
        }
        auto at = [&](double t) {
            Configuration q;
            for (std::size_t i = 0; i < a.size(); ++i)
                q.values.push_back(a[i] + t * (b[i] - a[i]));
            return q;
        };
        const TraceResult r = map.trace(a.values, b.values);
        const int n = 4000;
        int first = -1;
        for (int i = 0; i <= n && first < 0; ++i)
            if (oracleSeparation(scene, at(double(i) / n)) <= map.tolerance()) first = i;
        if (first < 0) {
            // Dense sampling saw nothing; trace may still find a sliver, which must be real.
            if (r.classification != Classification::Safe) {
                EXPECT_LE(oracleSeparation(scene, at(r.t)), 1e-6);
            }
            continue;
        }
        ++hits;
        double lo = first == 0 ? 0 : double(first - 1) / n, hi = double(first) / n;
        if (first > 0)
            for (int k = 0; k < 50; ++k) {
                const double mid = (lo + hi) / 2;
                (oracleSeparation(scene, at(mid)) > map.tolerance() ? lo : hi) = mid;
            }
        EXPECT_NE(r.classification, Classification::Safe);
        // Never later than the true first contact; earlier only onto something FCL confirms.
        EXPECT_LE(r.t, hi + 1e-6);
        if (r.t < lo - 1e-6) {
            EXPECT_LE(oracleSeparation(scene, at(r.t)), 1e-6);
        } else {
            EXPECT_NEAR(r.t, hi, 1e-6);
        }
    }
    EXPECT_GT(hits, 20);
}

class MapFileTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("orienteer_mapfile_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir);
        scene = parseScene(
            scene2d(R"({"name":"block","shape":{"box":[[2,4],[-1,1]]}})", kRectangle, xyTheta()),
            "s");
        path = (dir / "rect.map").string();
        PreciseMap::build(scene).save(path, scene.contentHash);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string bytes() {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }
    void write(const std::string& b) { std::ofstream(path, std::ios::binary) << b; }
    std::string loadError(const std::optional<std::string>& hash = std::nullopt) {
        try {
            PreciseMap::load(path, hash);
        } catch (const MapFileError& e) {
            return e.what();
        }
        return "";
    }
    std::filesystem::path dir;
    Scene scene;
    std::string path;
};

TEST_F(MapFileTest, RoundTripAnswersTheSame) {
    const PreciseMap built = PreciseMap::build(scene);
    const PreciseMap loaded = PreciseMap::load(path, scene.contentHash);
    EXPECT_EQ(loaded.dofs().size(), 3u);
    EXPECT_EQ(loaded.dofs()[2].fullName, "slider.theta");
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-3, 3);
    for (int i = 0; i < 500; ++i) {
        const std::vector<double> q{u(rng) * 2, u(rng) * 2, u(rng)};
        EXPECT_EQ(built.potential(q), loaded.potential(q));
    }
    // No temporary file left beside the map.
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir))
        ++files;
    EXPECT_EQ(files, 1);
    const auto lines = describeMap(path);
    std::string all;
    for (const auto& l : lines)
        all += l + "\n";
    EXPECT_NE(all.find("method: analytic"), std::string::npos) << all;
    EXPECT_NE(all.find("dimension: 3"), std::string::npos) << all;
    EXPECT_NE(all.find("flats: "), std::string::npos) << all;
    EXPECT_NE(all.find("build-seconds: "), std::string::npos) << all;
}

TEST_F(MapFileTest, TruncatedFileIsRefused) {
    const std::string b = bytes();
    write(b.substr(0, b.size() - 10));
    EXPECT_NE(loadError().find(path + ": truncated map file: payload has"), std::string::npos)
        << loadError();
    write(b.substr(0, 30));
    EXPECT_NE(loadError().find(path + ": truncated map file: the header ends early"),
              std::string::npos)
        << loadError();
}

TEST_F(MapFileTest, CorruptPayloadIsRefused) {
    std::string b = bytes();
    b[b.size() - 20] ^= 0x5a;
    write(b);
    EXPECT_NE(loadError().find(path + ": corrupt map file: payload checksum"), std::string::npos)
        << loadError();
    write(bytes() + "x");
    EXPECT_NE(loadError().find("unexpected bytes after the payload"), std::string::npos)
        << loadError();
}

TEST_F(MapFileTest, WrongSceneIsRefused) {
    EXPECT_NE(loadError("0123456789abcdef").find("this map was made for another scene"),
              std::string::npos);
    EXPECT_EQ(loadError(scene.contentHash), "");
}

TEST_F(MapFileTest, NewerVersionIsRefused) {
    std::string b = bytes();
    b.replace(0, std::string("orienteer-map 1").size(), "orienteer-map 7");
    write(b);
    EXPECT_NE(loadError().find(path + ": map format version 7 is newer than this program reads"),
              std::string::npos)
        << loadError();
}

TEST_F(MapFileTest, NotAMapIsRefused) {
    write("{\"name\": \"a scene, not a map\"}\n");
    EXPECT_NE(loadError().find(path + ": not an Orienteer map file"), std::string::npos)
        << loadError();
    std::filesystem::remove(path);
    EXPECT_NE(loadError().find(path + ": cannot open map file"), std::string::npos) << loadError();
}

} // namespace
} // namespace orienteer::mapmakers
