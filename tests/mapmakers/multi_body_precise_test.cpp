// Precise maps of several nomads (thesis ch. 7) and manipulators (ch. 8) against the FCL
// InterferenceChecker (posed geometry, independent of the kernel; validateMap) on 1e5 random
// configurations of the library scenes (a tenth under the sanitizers): ≤ 0.1 % disagreement,
// every one within the 1e-6 band of contact by the checker's gap, no spurious contact.
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/map_validation.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <fstream>
#include <ostream>
#include <random>

using namespace orienteer::mapmakers;

namespace {

std::string libraryPath(const std::string& file) {
    return std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file;
}

struct Case {
    const char* file;
    std::size_t samples;
};

// Readable in test listings and failures (gtest would print the struct's bytes).
void PrintTo(const Case& c, std::ostream* os) {
    *os << c.file << " (" << c.samples << " samples)";
}

class MultiBodyPrecise : public ::testing::TestWithParam<Case> {};

TEST_P(MultiBodyPrecise, AgreesWithPosedGeometryOnRandomConfigurations) {
    const Scene scene = loadScene(libraryPath(GetParam().file));
    const PreciseMap map = PreciseMap::build(scene);
    EXPECT_EQ(map.dofCount(), scene.dofs.size());
    ValidationOptions o;
    o.samples = orienteer::test::sampleBudget(GetParam().samples);
    o.seed = 11;
    const ValidationReport r = validateMap(scene, map, InterferenceChecker(scene), o);
    // Both answers occur, so the comparison can fail either way.
    EXPECT_GT(r.prohibited, r.samples / 100) << scene.name;
    EXPECT_LT(r.prohibited, r.samples - r.samples / 100) << scene.name;
    const std::string first = r.kept.empty()
                                  ? std::string("-")
                                  : formatConfiguration(scene, r.kept.front().q) + ": map " +
                                        std::string(toString(r.kept.front().map)) + ", FCL " +
                                        std::string(toString(r.kept.front().truth)) + ", gap " +
                                        std::to_string(r.kept.front().gap);
    EXPECT_EQ(r.wrong(), 0u) << scene.name << ": first " << first;
    EXPECT_EQ(r.spuriousContact, 0u) << scene.name << ": first " << first;
    EXPECT_LE(r.largestGap, o.band) << scene.name << ": first " << first;
    EXPECT_LE(r.disagreements(), r.samples / 1000) << scene.name;
    RecordProperty("disagreements", static_cast<int>(r.disagreements()));
}

INSTANTIATE_TEST_SUITE_P(
    Library, MultiBodyPrecise,
    ::testing::Values(
        Case{"six_nomads_2d.json", 100000}, Case{"two_link_arm.json", 100000},
        Case{"two_link_arm_nonconvex.json", 100000}, Case{"six_link_arm.json", 100000},
        Case{"six_link_arm_nonconvex.json", 100000}, Case{"prismatic_arm.json", 100000},
        Case{"two_nomads_3d.json", 100000}, Case{"two_translating_nomads.json", 100000},
        Case{"two_rotating_nomads.json", 100000}, Case{"hammers_pivots_2d.json", 100000},
        Case{"three_link_arm.json", 100000}, Case{"two_link_arm_self.json", 100000},
        Case{"arm_and_nomad_2d.json", 100000}, Case{"spatial_arm_3d.json", 100000},
        Case{"two_arms_2d.json", 100000}, Case{"mixed_nomads_3d.json", 100000}),
    [](const auto& info) {
        std::string n = info.param.file;
        n = n.substr(0, n.find('.'));
        for (char& c : n)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        return n;
    });

// §8.3.3: link–link obstacles follow the manipulator's self_collision policy.
TEST(MultiBodyPrecise, SelfCollisionPolicyChangesTheMap) {
    // A configuration where links 0 and 2 overlap but nothing touches an obstacle: prohibited
    // under "all"/"non_adjacent", safe under "none".
    std::ifstream in(libraryPath("six_link_arm.json"));
    nlohmann::json j = nlohmann::json::parse(in);
    Scene withSelf = parseScene(j.dump(), "six_link_arm");
    const InterferenceChecker checker(withSelf);
    const PreciseMap map = PreciseMap::build(withSelf);
    j["manipulators"][0]["self_collision"] = "none";
    const Scene without = parseScene(j.dump(), "six_link_arm_none");
    const PreciseMap mapNone = PreciseMap::build(without);
    // Fold the arm back on itself at several random shoulder angles: links overlap their
    // non-neighbours.
    std::mt19937_64 rng(3);
    int selfOnly = 0;
    for (int trial = 0; trial < 2000 && selfOnly < 5; ++trial) {
        std::vector<double> q;
        for (const Dof& d : withSelf.dofs)
            q.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
        const Classification a = map.classify(q), b = mapNone.classify(q);
        if (a == b) continue;
        EXPECT_EQ(a, Classification::Prohibited);
        EXPECT_EQ(b, Classification::Safe);
        EXPECT_EQ(checker.classify(Configuration{q}), Classification::Prohibited);
        ++selfOnly;
    }
    EXPECT_EQ(selfOnly, 5) << "no configuration found where only self-collision matters";
    EXPECT_GT(map.buildInfo().bodyPairs, mapNone.buildInfo().bodyPairs);
}

} // namespace
