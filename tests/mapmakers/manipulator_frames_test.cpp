// Links with a fixed origin, joints about any axis and continuous joints (docs/scene-format.md
// "Manipulators"): the frame of a link is exactly F_i = F_(i-1) Trans(next_(i-1)) O_i J_i(q_i),
// checked against matrices built here from the formula; and analytic and omnimodel maps of such
// arms agree with the independent ground-truth checker (its own pose code) on random
// configurations, with both answers occurring.
#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/precise/precise_map.hpp"
#include "orienteer/mapmakers/scene/pose.hpp"
#include "orienteer/mapmakers/scene/pose_chain.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"
#include "orienteer/mapmakers/truth/interference_checker.hpp"
#include "orienteer/mapmakers/truth/map_validation.hpp"
#include "util/sample_budget.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>

using namespace orienteer::mapmakers;

namespace {

// A planar arm: a continuous shoulder behind a turned and shifted origin, an elbow behind a
// turned origin, a slide along the oblique vector (0.6, 0.8).
const char* kPlanar = R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
  "obstacles":[{"name":"block","shape":{"box":[[3,5],[1,3]]}},
               {"name":"post","shape":{"box":[[-4,-3],[-5,-2]]}}],
  "manipulators":[{"name":"arm","base":[0,0],"links":[
    {"name":"l0","shape":{"hull":[[0,-0.3],[3,-0.3],[3,0.3],[0,0.3]]},"next":[3,0],
     "origin":{"translate":[0.5,0],"rotate":[{"axis":"z","angle":0.4}]},
     "joint":{"type":"continuous","axis":"z"}},
    {"name":"l1","shape":{"hull":[[0,-0.25],[2.5,-0.25],[2.5,0.25],[0,0.25]]},"next":[2.5,0],
     "origin":{"rotate":[{"axis":"z","angle":-0.7}]},
     "joint":{"type":"revolute","axis":"z","range":[-2.5,2.5]}},
    {"name":"l2","shape":{"box":[[-0.8,0.8],[-0.2,0.2]]},
     "origin":{"translate":[0.3,0.2]},
     "joint":{"type":"prismatic","axis":[0.6,0.8],"range":[0,1.5]}}]}]})";

// A spatial arm: a continuous yaw, a pitch about the oblique (0, 1, 1) behind a raised and tilted
// origin, a roll about (1, 0.5, −0.3) behind an origin turned about z then y.
const char* kSpatial = R"({"workspace":{"dims":3,"box":[[-8,8],[-8,8],[-8,8]]},
  "obstacles":[{"name":"table","shape":{"box":[[2,6],[-2,2],[-1.5,-1]]}},
               {"name":"post","shape":{"box":[[-3,-2],[1.5,3],[-4,4]]}}],
  "manipulators":[{"name":"arm","base":[0,0,0.2],"links":[
    {"name":"yaw","shape":{"box":[[-0.4,0.4],[-0.4,0.4],[-0.4,0.4]]},
     "joint":{"type":"continuous","axis":"z"}},
    {"name":"pitch","shape":{"box":[[0,3],[-0.25,0.25],[-0.25,0.25]]},"next":[3,0,0],
     "origin":{"translate":[0,0,0.5],"rotate":[{"axis":"x","angle":0.3}]},
     "joint":{"type":"revolute","axis":[0,1,1],"range":[-1.5,1.5]}},
    {"name":"roll","shape":{"box":[[0,2],[-0.2,0.2],[-0.3,0.3]]},
     "origin":{"rotate":[{"axis":"z","angle":0.5},{"axis":"y","angle":-0.4}]},
     "joint":{"type":"revolute","axis":[1,0.5,-0.3],"range":[-3,3]}}]}]})";

// The rotation by q about the unit vector a, as cos q I + sin q [a]× + (1 − cos q) a aᵀ (the
// form of the formula the mapmakers do not use).
Eigen::Matrix3d about(Eigen::Vector3d a, double q) {
    a.normalize();
    Eigen::Matrix3d cross;
    cross << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    return std::cos(q) * Eigen::Matrix3d::Identity() + std::sin(q) * cross +
           (1 - std::cos(q)) * a * a.transpose();
}

Eigen::Matrix4d trans(const Eigen::Vector3d& t) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 1>(0, 3) = t;
    return m;
}

Eigen::Matrix4d rot(const Eigen::Matrix3d& r) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 3>(0, 0) = r;
    return m;
}

// SPEC's frames of kSpatial at q, written out link by link.
std::vector<Eigen::Matrix4d> spatialFrames(const std::vector<double>& q) {
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), x = Eigen::Vector3d::UnitX(),
                          y = Eigen::Vector3d::UnitY();
    const Eigen::Matrix4d f0 = trans({0, 0, 0.2}) * rot(about(z, q[0]));
    const Eigen::Matrix4d o1 = trans({0, 0, 0.5}) * rot(about(x, 0.3));
    const Eigen::Matrix4d f1 = f0 * o1 * rot(about({0, 1, 1}, q[1]));
    const Eigen::Matrix4d o2 = rot(about(z, 0.5) * about(y, -0.4));
    const Eigen::Matrix4d f2 = f1 * trans({3, 0, 0}) * o2 * rot(about({1, 0.5, -0.3}, q[2]));
    return {f0, f1, f2};
}

std::map<orienteer::kernel::Dimension, double> values(const Scene& s,
                                                      const std::vector<double>& q) {
    std::map<orienteer::kernel::Dimension, double> v;
    for (std::size_t i = 0; i < s.dofs.size(); ++i)
        v[orienteer::kernel::Dimension::named(s.dofs[i].fullName)] = q[i];
    return v;
}

} // namespace

TEST(ManipulatorFrames, LinkWithOriginIsPosedExactlyAsTheFormulaSays) {
    const Scene s = parseScene(kSpatial, "spatial");
    ASSERT_EQ(s.dofs.size(), 3u);
    const Manipulator& arm = s.manipulators.front();
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 100; ++trial) {
        std::vector<double> q;
        for (const Dof& d : s.dofs)
            q.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
        const auto expected = spatialFrames(q);
        const auto poses = movingPoses(s, Configuration{q});
        for (std::size_t i = 0; i < 3; ++i) {
            EXPECT_LT((poses[i].matrix() - expected[i]).norm(), 1e-12) << "link " << i;
            const auto [r, t] = PoseChain::link(arm, s.dofs, i).evaluate(values(s, q));
            EXPECT_LT((r - expected[i].block<3, 3>(0, 0)).norm(), 1e-12) << "chain of link " << i;
            EXPECT_LT((t - expected[i].block<3, 1>(0, 3)).norm(), 1e-12) << "chain of link " << i;
        }
    }
}

TEST(ManipulatorFrames, TheGroundTruthPosesALinkWithAnOriginWhereTheFormulaSays) {
    // A small cube where the formula puts the roll link's far end at q is hit there and missed
    // when the roll joint turns it away: the checker's own pose code agrees with the formula.
    const std::vector<double> q{0.7, -0.4, 1.1};
    const Eigen::Matrix4d f2 = spatialFrames(q)[2];
    const Eigen::Vector3d tip = (f2 * Eigen::Vector4d(1.9, 0, 0, 1)).head<3>();
    nlohmann::json j = nlohmann::json::parse(kSpatial);
    const double h = 0.05;
    nlohmann::json box = nlohmann::json::array();
    for (int k = 0; k < 3; ++k)
        box.push_back({tip[k] - h, tip[k] + h});
    j["obstacles"] = nlohmann::json::array();
    j["obstacles"].push_back({{"name", "probe"}, {"shape", {{"box", box}}}});
    const Scene s = parseScene(j.dump(), "probe");
    const InterferenceChecker checker(s);
    EXPECT_EQ(checker.classify(Configuration{q}), Classification::Prohibited);
    EXPECT_EQ(checker.classify(Configuration{{q[0], q[1], q[2] + 1.5}}), Classification::Safe);
    EXPECT_EQ(checker.classify(Configuration{{q[0] + 0.3, q[1], q[2]}}), Classification::Safe);
}

TEST(ManipulatorFrames, LoaderReadsOriginsAxesAndContinuousJoints) {
    const Scene p = parseScene(kPlanar, "planar");
    const Manipulator& arm = p.manipulators.front();
    EXPECT_TRUE(arm.links[0].joint.continuous);
    EXPECT_DOUBLE_EQ(arm.links[0].joint.lo, -std::numbers::pi);
    EXPECT_DOUBLE_EQ(arm.links[0].joint.hi, std::numbers::pi);
    EXPECT_EQ(p.dofs[0].type, DofType::Rotate);
    EXPECT_LT((arm.links[2].joint.axis - Eigen::Vector3d(0.6, 0.8, 0)).norm(), 1e-15);
    EXPECT_EQ(p.dofs[2].type, DofType::Translate);
    EXPECT_EQ(arm.links[0].originTranslate, Eigen::Vector3d(0.5, 0, 0));
    ASSERT_EQ(arm.links[1].originRotate.size(), 1u);
    EXPECT_DOUBLE_EQ(arm.links[1].originRotate[0].angle, -0.7);
    const Scene s = parseScene(kSpatial, "spatial");
    EXPECT_LT(
        (s.manipulators[0].links[1].joint.axis - Eigen::Vector3d(0, 1, 1).normalized()).norm(),
        1e-15);
    EXPECT_FALSE(s.manipulators[0].links[1].joint.coordinateAxis());
    EXPECT_EQ(s.manipulators[0].links[0].joint.coordinateAxis(), Axis::Z);
}

TEST(ManipulatorFrames, BadOriginsAndAxesAreRefusedWithTheirPath) {
    auto error = [](const std::string& from, const std::string& to, const char* base) {
        std::string text = base;
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
        try {
            parseScene(text, "t.json");
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    auto has = [](const std::string& msg, const std::string& part) {
        EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg << "\nlacks: " << part;
    };
    has(error("[0,1,1]", "[0,0,0]", kSpatial),
        "manipulators[0].links[1].joint.axis: expected a non-zero axis vector");
    has(error("[0,1,1]", "[0,1]", kSpatial),
        "manipulators[0].links[1].joint.axis: expected a list of 3 coordinates, got 2");
    has(error(R"("type":"continuous","axis":"z"})",
              R"("type":"continuous","axis":"z","range":[0,1]})", kSpatial),
        "manipulators[0].links[0].joint.range: a continuous joint has no limits");
    has(error(R"("type":"continuous","axis":"z"})", R"("type":"continuous","axis":[0,1]})",
              kPlanar),
        "manipulators[0].links[0].joint.axis: a 2-D workspace rotates about z only");
    has(error(R"("rotate":[{"axis":"z","angle":-0.7}])", R"("rotate":[{"axis":"x","angle":-0.7}])",
              kPlanar),
        "manipulators[0].links[1].origin.rotate[0].axis: a 2-D workspace rotates about z only");
    has(error(R"("origin":{"translate":[0.3,0.2]})", R"("origin":{"translate":[0.3,0.2],"turn":1})",
              kPlanar),
        "manipulators[0].links[2].origin.turn: unknown key 'turn'");
    has(error(R"("type":"revolute","axis":"z","range":[-2.5,2.5])",
              R"("type":"revolute","axis":"z")", kPlanar),
        "manipulators[0].links[1].joint: missing required key 'range'");
}

namespace {

void expectAgreement(const Scene& scene, const CSpaceMap& map, std::size_t samples, bool precise) {
    ValidationOptions o;
    o.samples = orienteer::test::sampleBudget(samples);
    o.seed = 23;
    const ValidationReport r = validateMap(scene, map, InterferenceChecker(scene), o);
    // Both answers occur, so the comparison can fail either way; and the map decides.
    EXPECT_GT(r.prohibited, r.samples / 50);
    EXPECT_LT(r.prohibited, r.samples - r.samples / 50);
    const std::string first = r.kept.empty()
                                  ? std::string("-")
                                  : formatConfiguration(scene, r.kept.front().q) + ": map " +
                                        std::string(toString(r.kept.front().map)) + ", truth " +
                                        std::string(toString(r.kept.front().truth));
    EXPECT_EQ(r.wrong(), 0u) << "first " << first;
    if (precise) {
        EXPECT_LE(r.largestGap, o.band) << "first " << first;
        EXPECT_LE(r.disagreements(), r.samples / 1000);
        EXPECT_LE(r.contactAnswers, r.samples / 1000);
    } else {
        EXPECT_GE(r.decidedFraction(), 0.3) << "the map decides too little to be judged";
        std::printf("decided %.3f, truth prohibited %.3f\n", r.decidedFraction(),
                    double(r.prohibited) / r.samples);
    }
}

} // namespace

TEST(ManipulatorFrames, AnalyticMapOfAPlanarArmWithOriginsAgreesWithGroundTruth) {
    const Scene s = parseScene(kPlanar, "planar");
    const PreciseMap map = PreciseMap::build(s);
    expectAgreement(s, map, 50000, true);
}

TEST(ManipulatorFrames, AnalyticMapOfASpatialArmWithObliqueAxesAgreesWithGroundTruth) {
    const Scene s = parseScene(kSpatial, "spatial");
    const PreciseMap map = PreciseMap::build(s);
    expectAgreement(s, map, 30000, true);
}

TEST(ManipulatorFrames, OmnimodelMapOfAPlanarArmWithOriginsIsConservative) {
    // Two DOFs (omnimodel work grows as 2^(depth · (2 + DOFs))): the continuous shoulder behind
    // its turned origin and a slide along an oblique vector behind a turned origin.
    const Scene s = parseScene(R"({"workspace":{"dims":2,"box":[[-10,10],[-10,10]]},
      "obstacles":[{"name":"block","shape":{"box":[[3,5],[1,3]]}}],
      "manipulators":[{"name":"arm","links":[
        {"name":"l0","shape":{"hull":[[0,-0.3],[3,-0.3],[3,0.3],[0,0.3]]},"next":[3,0],
         "origin":{"translate":[0.5,0],"rotate":[{"axis":"z","angle":0.4}]},
         "joint":{"type":"continuous","axis":"z"}},
        {"name":"l1","shape":{"box":[[-0.8,0.8],[-0.2,0.2]]},
         "origin":{"rotate":[{"axis":"z","angle":-0.7}]},
         "joint":{"type":"prismatic","axis":[0.6,0.8],"range":[0,2]}}]}]})",
                               "planar2");
    ProjectionOptions o;
    o.depth = 6;
    const auto map = buildOmnimodelMap(s, "collDetBSD", o);
    expectAgreement(s, *map, 20000, false);
}
