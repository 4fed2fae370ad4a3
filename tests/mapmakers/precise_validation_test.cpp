// Every polytope scene of resources/scenes with one nomad and no manipulator (thesis ch. 6):
// the precise map against the FCL InterferenceChecker (posed geometry, independent of the
// kernel) on 10^5 random configurations (a tenth under the sanitizers), as `cspace validate`
// judges it (map_validation.hpp): at most 0.1 % disagreement, every disagreement within 1e-6 of
// contact by the checker's distance or penetration depth, and so no spurious contact.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/map_validation.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <string>

namespace orienteer::mapmakers {
namespace {

const std::filesystem::path kScenes =
    std::filesystem::path(ORIENTEER_SOURCE_DIR) / "resources/scenes";

// Ch. 6 scenes: one nomad, no manipulator, nothing curved.
bool singleNomadPolytopes(const Scene& s) {
    if (s.nomads.size() != 1 || !s.manipulators.empty()) return false;
    if (s.nomads[0].shape.isCurved()) return false;
    return std::none_of(s.obstacles.begin(), s.obstacles.end(),
                        [](const Body& b) { return b.shape.isCurved(); });
}

const char* const kFiles[] = {"rectangles.json",
                              "cuboids.json",
                              "housing_catch_2d.json",
                              "housing_catch_2d_polygonised.json",
                              "housing_catch_3d.json",
                              "housing_catch_3d_6dof.json",
                              "housing_catch_3d_polygonised.json",
                              "housing_catch_lip_2d.json",
                              "peg_slot_gap_3d.json",
                              "plunger_shaft_3d.json",
                              "plunger_heads_3d.json",
                              "snap_fit_2d.json",
                              "touch_latch_2d.json"};

// The list below is every such scene: a new one must be added to it (and so be validated).
TEST(PreciseValidation, ListsEverySingleNomadPolytopeScene) {
    std::set<std::string> found, listed(std::begin(kFiles), std::end(kFiles));
    for (const auto& e : std::filesystem::directory_iterator(kScenes))
        if (e.path().extension() == ".json" && singleNomadPolytopes(loadScene(e.path().string())))
            found.insert(e.path().filename().string());
    EXPECT_EQ(found, listed);
}

class PreciseValidation : public ::testing::TestWithParam<const char*> {};

TEST_P(PreciseValidation, AgreesWithFclOnRandomConfigurations) {
    const Scene scene = loadScene((kScenes / GetParam()).string());
    const PreciseMap map = PreciseMap::build(scene);
    const InterferenceChecker checker(scene);
    ValidationOptions o;
    o.samples = orienteer::test::sampleBudget(100000);
    o.seed = 5;
    const ValidationReport r = validateMap(scene, map, checker, o);
    std::string shown;
    for (const Disagreement& x : r.kept)
        shown += "\n  " + formatConfiguration(scene, x.q) + ": map " +
                 std::string(toString(x.map)) + ", FCL " + std::string(toString(x.truth)) +
                 ", gap " + std::to_string(x.gap) + " (" + x.body + ")";
    // Both answers occur, so the comparison can fail either way.
    EXPECT_GT(r.prohibited, r.samples / 200) << "too few prohibited samples";
    EXPECT_LT(r.prohibited, r.samples - r.samples / 200) << "too few safe samples";
    EXPECT_LE(r.disagreements(), r.samples / 1000) << shown;
    EXPECT_EQ(r.wrong(), 0u) << shown;
    EXPECT_EQ(r.spuriousContact, 0u) << shown;
    EXPECT_LE(r.largestGap, o.band) << shown;
    RecordProperty("disagreements", static_cast<int>(r.disagreements()));
    char gap[32];
    std::snprintf(gap, sizeof gap, "%.3g", r.largestGap);
    RecordProperty("largest_gap", gap);
}

INSTANTIATE_TEST_SUITE_P(Library, PreciseValidation, ::testing::ValuesIn(kFiles),
                         [](const auto& info) {
                             std::string n = info.param;
                             n = n.substr(0, n.find('.'));
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

// trace (the kernel's exact first hit) against FCL sampling 2000 points (200 under the
// sanitizers) of random segments, in the 4-D and 6-D scenes (the 2-D x y theta case is tested
// against a SAT oracle in precise_map_test.cpp): the first non-safe point is never later than the
// first sample FCL finds non-safe (refined by bisection), and an earlier one is a real contact.
void expectTraceMatchesSampling(const char* file, unsigned seed) {
    SCOPED_TRACE(file);
    const Scene scene = loadScene((kScenes / file).string());
    const PreciseMap map = PreciseMap::build(scene);
    const InterferenceChecker checker(scene);
    std::mt19937 rng(seed);
    auto distance = [&](const Configuration& q) {
        const CheckReport r = checker.check(q);
        return r.classification == Classification::Prohibited ? -r.worst.penetration
                                                              : r.worst.distance;
    };
    int hits = 0;
    for (int seg = 0; seg < 30; ++seg) {
        // From a random configuration to one the map prohibits (most segments meet the
        // obstacle; a few thousand draws find such an end in every scene here).
        auto draw = [&] {
            Configuration q;
            for (const Dof& d : scene.dofs)
                q.values.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
            return q;
        };
        const Configuration a = draw();
        Configuration b = draw();
        for (int i = 0; i < 5000 && map.classify(b.values) != Classification::Prohibited; ++i)
            b = draw();
        auto at = [&](double t) {
            Configuration q;
            for (std::size_t i = 0; i < a.size(); ++i)
                q.values.push_back(a[i] + t * (b[i] - a[i]));
            return q;
        };
        const TraceResult r = map.trace(a.values, b.values);
        const int n = static_cast<int>(orienteer::test::sampleBudget(2000)); // points a segment
        int first = -1;
        for (int i = 0; i <= n && first < 0; ++i)
            if (checker.classify(at(double(i) / n)) != Classification::Safe) first = i;
        if (first < 0) {
            if (r.classification != Classification::Safe) {
                EXPECT_LE(distance(at(r.t)), 1e-6);
            }
            continue;
        }
        ++hits;
        double lo = first == 0 ? 0 : double(first - 1) / n, hi = double(first) / n;
        if (first > 0)
            for (int k = 0; k < 50; ++k) {
                const double mid = (lo + hi) / 2;
                (checker.classify(at(mid)) == Classification::Safe ? lo : hi) = mid;
            }
        EXPECT_NE(r.classification, Classification::Safe) << "segment " << seg;
        EXPECT_LE(r.t, hi + 1e-6) << "segment " << seg;
        if (r.t < lo - 1e-6) {
            EXPECT_LE(distance(at(r.t)), 1e-6) << "segment " << seg;
        }
    }
    EXPECT_GT(hits, 20) << "too few segments meet the obstacle to test anything";
}

TEST(PreciseValidation, TraceMatchesFclSamplingInFourAndSixDofs) {
    expectTraceMatchesSampling("housing_catch_3d.json", 3);
    expectTraceMatchesSampling("cuboids.json", 4);
    expectTraceMatchesSampling("plunger_heads_3d.json", 5);
}

} // namespace
} // namespace orienteer::mapmakers
