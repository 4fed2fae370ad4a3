// Design parameters in the omnimodel maps and in motion (docs/scene-format.md "Design
// parameters", docs/cspace.md "cspace plan", "cspace drive"; thesis §9.7). An omnimodel map over
// a parameter never contradicts the omnimodel map of a concrete design (designAt) at the same
// value, nor the independent FCL route at random (configuration, design) points, and it decides
// a real share of them. A plan keeps a parameter at the start's value unless it is free: hand
// cases whose answer is known exactly (a slot the nomad fits through only when it is widened).
#include "orienteer/mapmakers/motion/drive.hpp"
#include "orienteer/mapmakers/motion/plan.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/map_validation.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace orienteer::mapmakers;

namespace {

const std::filesystem::path kScenes =
    std::filesystem::path(ORIENTEER_SOURCE_DIR) / "resources" / "scenes";

struct Case {
    std::string file;
    int depth;         ///< every DOF's C-space depth
    int paramDepth;    ///< the parameter's
    double minDecided; ///< share of random samples the family map must decide
};

std::ostream& operator<<(std::ostream& o, const Case& c) {
    return o << c.file;
}

std::unique_ptr<CellTree> omnimodelMap(const Scene& s, int depth, int paramDepth = -1) {
    ProjectionOptions o;
    o.depth = depth;
    if (paramDepth >= 0) {
        o.dofDepths.assign(s.dofs.size(), -1);
        for (std::size_t k = s.firstParameter(); k < s.dofs.size(); ++k)
            o.dofDepths[k] = paramDepth;
    }
    return buildOmnimodelMap(s, "collDetBSD", o);
}

class DesignOmnimodel : public ::testing::TestWithParam<Case> {};

} // namespace

TEST_P(DesignOmnimodel, AgreesWithConcreteDesignsAndGroundTruth) {
    const Case& c = GetParam();
    const Scene family = loadScene((kScenes / c.file).string());
    ASSERT_EQ(family.parameters.size(), 1u);
    const Parameter& par = family.parameters.front();
    const auto familyMap = omnimodelMap(family, c.depth, c.paramDepth);
    ASSERT_EQ(familyMap->dofCount(), family.dimension());
    EXPECT_EQ(familyMap->dofs().back().name, "param." + par.name);

    const std::size_t n = orienteer::test::sampleBudget(20000), d = family.firstParameter();
    std::mt19937_64 rng(5150);
    for (double t : {0.1, 0.55, 0.9}) {
        const double value = par.lo + t * (par.hi - par.lo);
        const Scene design = designAt(family, {{par.name, value}});
        const auto designMap = omnimodelMap(design, c.depth);
        std::size_t contradictions = 0, bothDecided = 0;
        for (std::size_t i = 0; i < n; ++i) {
            std::vector<double> q(d + 1);
            for (std::size_t k = 0; k < d; ++k)
                q[k] = std::uniform_real_distribution<double>(design.dofs[k].lo,
                                                              design.dofs[k].hi)(rng);
            q[d] = value;
            const Classification a = familyMap->classify(q);
            q.pop_back();
            const Classification b = designMap->classify(q);
            if (a == Classification::Contact || b == Classification::Contact) continue;
            ++bothDecided;
            contradictions += a != b;
        }
        EXPECT_EQ(contradictions, 0u) << par.name << "=" << value;
        EXPECT_GT(bothDecided, n / 10) << par.name << "=" << value << ": too few to compare";
    }
    // The family map against the FCL route at random designs.
    ValidationOptions o;
    o.samples = orienteer::test::sampleBudget(20000);
    const ValidationReport r = validateMap(family, *familyMap, InterferenceChecker(family), o);
    EXPECT_EQ(r.wrongSafe, 0u);
    EXPECT_EQ(r.wrongProhibited, 0u);
    const double decided = 1.0 - static_cast<double>(r.contactAnswers) / r.samples;
    EXPECT_GT(decided, c.minDecided) << "a map that answers contact everywhere cannot pass";
}

INSTANTIATE_TEST_SUITE_P(Resources, DesignOmnimodel,
                         // (snap_fit_2d.json is all contact at an affordable depth even for
                         // one design: its hook needs depth 6, minutes in four dimensions.)
                         ::testing::Values(Case{"housing_catch_lip_2d.json", 4, 2, 0.2},
                                           Case{"peg_slot_gap_3d.json", 5, 5, 0.6}),
                         [](const auto& info) {
                             std::string s = info.param.file;
                             return s.substr(0, s.find('.'));
                         });

TEST(DesignOmnimodel, AParameterThatTurnsAFaceIsRefusedByName) {
    // The apex of the triangle moves with w: its slanted faces turn.
    const Scene s = parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "parameters":[{"name":"w","range":[1,3],"value":2}],
      "obstacles":[{"name":"tri","shape":{"hull":[[-2,0],[2,0],[0,"w"]]}}],
      "nomads":[{"name":"n","shape":{"box":[[-0.5,0.5],[-0.5,0.5]]},"dofs":[
        {"name":"x","type":"translate","axis":"x","range":[-9,9]}]}]})",
                               "tri.json");
    try {
        omnimodelMap(s, 3);
        FAIL() << "expected a refusal";
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("obstacle tri"), std::string::npos) << m;
        EXPECT_NE(m.find("param.w"), std::string::npos) << m;
        EXPECT_NE(m.find("a face turns"), std::string::npos) << m;
    }
}

namespace {

// A wall across x = 0 with a slot of half-width g about y = 0; the 1.1 x 3 box nomad fits through
// exactly when g > 1.5 (sizes off the dyadic grid of the omnimodel's cells, so that its
// cells inside the wall are proven prohibited, not left in contact on a cell face). No way round:
// the wall spans the whole workspace in y.
const char* kSlot = R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
  "parameters":[{"name":"g","range":[0.21,2.5],"value":0.3}],
  "obstacles":[{"name":"wall","shape":{"union":[{"box":[[-0.5,0.5],[-10,"-g"]]},
                                                {"box":[[-0.5,0.5],["g",10]]}]}}],
  "nomads":[{"name":"n","shape":{"box":[[-0.55,0.55],[-1.5,1.5]]},"dofs":[
    {"name":"x","type":"translate","axis":"x","range":[-8,8]},
    {"name":"y","type":"translate","axis":"y","range":[-3,3]}]}]})";

/// Every segment of the path traces safe on `map`, every waypoint is safe by the FCL route.
void expectSafePath(const CSpaceMap& map, const Scene& scene, const PlanResult& r) {
    const InterferenceChecker truth(scene);
    for (std::size_t i = 0; i < r.path.size(); ++i) {
        EXPECT_EQ(truth.classify(Configuration{r.path[i]}), Classification::Safe) << i;
        if (i > 0) {
            EXPECT_EQ(map.trace(r.path[i - 1], r.path[i]).t, 1.0) << i;
        }
    }
}

void expectSlotPlans(const CSpaceMap& map, const Scene& scene) {
    const std::vector<Dof>& dofs = scene.dofs;
    const std::vector<double> from{-5, 0, 0.3}, to{5, 0, 0.3};
    // The slot at 0.3 is too narrow: a proof, found in the slice g = 0.3.
    PlanResult r = planOnMap(map, dofs, from, to);
    EXPECT_EQ(r.status, PlanStatus::NoPath) << r.why;
    for (const CellBox& b : r.wall) {
        EXPECT_EQ(b.lo[2], 0.3);
        EXPECT_EQ(b.hi[2], 0.3);
    }
    // Free, the path widens the slot to pass and narrows it again.
    PlanOptions free;
    free.free = {"param.g"};
    r = planOnMap(map, dofs, from, to, free);
    ASSERT_EQ(r.status, PlanStatus::Found) << r.why;
    EXPECT_EQ(r.path.front(), from);
    EXPECT_EQ(r.path.back(), to);
    double widest = 0;
    for (const auto& q : r.path)
        widest = std::max(widest, q[2]);
    EXPECT_GT(widest, 1.5);
    expectSafePath(map, scene, r);
    // A wide slot fixed: found, and the parameter never moves.
    r = planOnMap(map, dofs, {-5, 0, 2.2}, {5, 0, 2.2});
    ASSERT_EQ(r.status, PlanStatus::Found) << r.why;
    for (const auto& q : r.path)
        EXPECT_EQ(q[2], 2.2);
    expectSafePath(map, scene, r);
    // Start and goal in two designs: refused unless the parameter is free.
    try {
        planOnMap(map, dofs, {-5, 0, 2.2}, {5, 0, 2.0});
        FAIL() << "expected a refusal";
    } catch (const PlanInputError& e) {
        EXPECT_EQ(e.end, PlanInputError::End::Goal);
        EXPECT_NE(std::string(e.what()).find("--free param.g"), std::string::npos) << e.what();
    }
    r = planOnMap(map, dofs, {-5, 0, 2.2}, {5, 0, 2.0}, free);
    EXPECT_EQ(r.status, PlanStatus::Found) << r.why;
    free.free = {"param.q"};
    EXPECT_THROW(planOnMap(map, dofs, from, to, free), std::invalid_argument);
}

} // namespace

TEST(DesignPlan, SlotIsPassableOnlyWithItsWidthFreeOnAnAnalyticMap) {
    const Scene s = parseScene(kSlot, "slot.json");
    const PreciseMap map = PreciseMap::build(s);
    expectSlotPlans(map, s);
}

TEST(DesignPlan, SlotIsPassableOnlyWithItsWidthFreeOnAnOmnimodelMap) {
    const Scene s = parseScene(kSlot, "slot.json");
    const auto map = omnimodelMap(s, 5);
    expectSlotPlans(*map, s);
}

TEST(DesignDrive, ContactPushesAFreeParameter) {
    // The unit box comes down on a wall whose top is at h = 0.5: it meets it at y = h + 0.5.
    const Scene s = parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "parameters":[{"name":"h","range":[-2,2],"value":0.5}],
      "obstacles":[{"name":"wall","shape":{"box":[[-1,1],[-9,"h"]]}}],
      "nomads":[{"name":"n","shape":{"box":[[-0.5,0.5],[-0.5,0.5]]},"dofs":[
        {"name":"x","type":"translate","axis":"x","range":[-9,9]},
        {"name":"y","type":"translate","axis":"y","range":[-8,9]}]}]})",
                               "wall.json");
    const PreciseMap map = PreciseMap::build(s);
    DriveRequest req{
        {0, 3, 0.5}, {DriveRole::Fixed, DriveRole::Driven, DriveRole::Fixed}, {0, 0, 0}};
    DriveResult r = drive(map, req);
    EXPECT_TRUE(r.jammed);
    EXPECT_NEAR(r.t, 2.0 / 3.0, 1e-6); // y from 3 to 1 of 3 to 0
    EXPECT_NEAR(r.end[1], 1.0, 1e-6);
    EXPECT_EQ(r.end[2], 0.5);
    // Free, the wall's top gives way: h = y − 0.5 all the way down to y = 0.
    req.roles[2] = DriveRole::Free;
    r = drive(map, req);
    EXPECT_FALSE(r.jammed);
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_NEAR(r.events[0].t, 2.0 / 3.0, 1e-6);
    EXPECT_NEAR(r.end[0], 0.0, 1e-9);
    EXPECT_NEAR(r.end[1], 0.0, 1e-9);
    EXPECT_NEAR(r.end[2], -0.5, 1e-5);
}
