// Symbolic pose chains (pose_chain.hpp) against the numeric poses of pose.hpp
// (docs/scene-format.md) on random configurations of the library's multi-body scenes, and the
// "change of perspective" of thesis §7.3/§8.3: a body seen from another is F_b⁻¹ F_a, with shared
// joints cancelled.
#include "orienteer/mapmakers/scene/pose.hpp"
#include "orienteer/mapmakers/scene/pose_chain.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace orienteer::mapmakers;
using orienteer::kernel::Dimension;

namespace {

Scene library(const std::string& file) {
    return loadScene(std::string(ORIENTEER_SOURCE_DIR) + "/resources/scenes/" + file);
}

std::vector<PoseChain> chains(const Scene& s) {
    std::vector<PoseChain> out;
    std::vector<std::vector<Dof>> armDofs(s.manipulators.size());
    for (std::size_t i = 0; i < s.dofs.size(); ++i)
        if (s.dofRefs[i].owner == DofRef::Owner::Manipulator)
            armDofs[s.dofRefs[i].body].push_back(s.dofs[i]);
    for (const MovingRef& r : s.movingBodies())
        out.push_back(r.owner == MovingRef::Owner::Nomad
                          ? PoseChain::nomad(s.nomads[r.body].dofs)
                          : PoseChain::link(s.manipulators[r.body], armDofs[r.body], r.link));
    return out;
}

std::map<Dimension, double> values(const Scene& s, const Configuration& q) {
    std::map<Dimension, double> v;
    for (std::size_t i = 0; i < s.dofs.size(); ++i)
        v[Dimension::named(s.dofs[i].fullName)] = q.values[i];
    return v;
}

Configuration randomConfiguration(const Scene& s, std::mt19937_64& rng) {
    Configuration q;
    for (const Dof& d : s.dofs)
        q.values.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
    return q;
}

class PoseChainScenes : public ::testing::TestWithParam<const char*> {};

TEST_P(PoseChainScenes, WorldAndRelativePosesMatchSpecPoses) {
    const Scene s = library(GetParam());
    const auto cs = chains(s);
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const Configuration q = randomConfiguration(s, rng);
        const auto poses = movingPoses(s, q);
        const auto v = values(s, q);
        for (std::size_t a = 0; a < cs.size(); ++a) {
            const auto [r, t] = cs[a].evaluate(v);
            EXPECT_TRUE(r.isApprox(poses[a].linear(), 1e-12)) << s.name << " body " << a;
            EXPECT_TRUE(t.isApprox(poses[a].translation(), 1e-12) ||
                        (t - poses[a].translation()).norm() < 1e-12)
                << s.name << " body " << a;
            for (std::size_t b = 0; b < cs.size(); ++b) {
                const Eigen::Isometry3d expected = poses[b].inverse() * poses[a];
                const auto [rr, rt] = PoseChain::relative(cs[b], cs[a]).evaluate(v);
                EXPECT_LT((rr - expected.linear()).norm(), 1e-12) << s.name << a << " in " << b;
                EXPECT_LT((rt - expected.translation()).norm(), 1e-11) << s.name << a << "/" << b;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Library, PoseChainScenes,
                         ::testing::Values("six_nomads_2d.json", "two_nomads_3d.json",
                                           "two_link_arm.json", "six_link_arm.json",
                                           "prismatic_arm.json", "rectangles.json",
                                           "cuboids.json"));

std::set<Dimension> usedDimensions(const PoseChain& c) {
    std::set<Dimension> used;
    for (const ChainElement& e : c.elements()) {
        for (auto [d, k] : e.angle.coef)
            used.insert(d);
        for (const LinearExpr& x : e.shift)
            for (auto [d, k] : x.coef)
                used.insert(d);
    }
    return used;
}

TEST(PoseChain, LinkSeenFromAnEarlierLinkDependsOnlyOnTheJointsBetween) {
    // §8.3 change of perspective: link 4 relative to link 1 moves with joints 2, 3, 4 only.
    const Scene s = library("six_link_arm.json");
    const auto cs = chains(s);
    const auto rel = PoseChain::relative(cs[1], cs[4]);
    std::set<Dimension> expected;
    for (std::size_t i = 2; i <= 4; ++i)
        expected.insert(Dimension::named(s.dofs[i].fullName));
    EXPECT_EQ(usedDimensions(rel), expected);
    // Revolute joints about z separated by link offsets: Trans, Rz, Trans, Rz, Trans, Rz.
    EXPECT_EQ(rel.elements().size(), 6u);
}

TEST(PoseChain, TwoPlanarNomadsTurnByTheirRelativeAngle) {
    // §7.3: absolute orientations are replaced by the relative one θa − θb.
    const Scene s = library("six_nomads_2d.json");
    const auto cs = chains(s);
    const auto rel = PoseChain::relative(cs[0], cs[1]);
    ASSERT_EQ(rel.elements().size(), 3u); // Rz(−θ0) Trans(t1 − t0) Rz(θ1)
    EXPECT_EQ(rel.elements()[0].kind, ChainElement::Kind::Rotate);
    EXPECT_EQ(rel.elements()[1].kind, ChainElement::Kind::Translate);
    EXPECT_EQ(rel.elements()[2].kind, ChainElement::Kind::Rotate);
}

TEST(PoseChain, AdjacentRotationsAboutOneAxisMergeAndInverseCancels) {
    PoseChain c;
    const Dimension a = Dimension::named("pc.a"), b = Dimension::named("pc.b");
    c.rotate(Axis::Z, LinearExpr::of(a));
    c.rotate(Axis::Z, LinearExpr::of(b));
    ASSERT_EQ(c.elements().size(), 1u);
    EXPECT_EQ(c.elements()[0].angle, LinearExpr::of(a) + LinearExpr::of(b));
    EXPECT_TRUE(PoseChain::relative(c, c).isIdentity());
    c.translate(Eigen::Vector3d(1, 2, 0));
    c.setRange(a, -1, 1);
    c.setRange(b, -1, 1);
    EXPECT_DOUBLE_EQ(c.maxTranslation(), std::sqrt(5.0));
    const auto [r, t] = c.evaluate({{a, 0.3}, {b, -0.1}});
    EXPECT_NEAR(t.x(), std::cos(0.2) * 1 - std::sin(0.2) * 2, 1e-15);
}

} // namespace
