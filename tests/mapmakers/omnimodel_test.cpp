// Omnimodel construction (thesis §5.3, ch. 8 frame chain) against the poses (docs/scene-format.md)
// of pose.hpp: a world point p is in a body's swept set at configuration q exactly when pose(q)⁻¹ p
// is in the body, and in the examined set exactly when it is inside both bodies of a collision
// pair.
#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/scene/body_sets.hpp"
#include "orienteer/mapmakers/scene/pose.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include "orienteer/kernel/evaluate.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace orienteer::mapmakers;
using orienteer::kernel::Dimension;
using orienteer::kernel::Point;

namespace {

const char* kScene3d = R"({
  "name": "omni3d",
  "workspace": { "dims": 3, "box": [[-6, 6], [-6, 6], [-6, 6]] },
  "obstacles": [ { "name": "post", "shape": { "box": [[-1, 1], [-1, 1], [-6, 2]] } } ],
  "nomads": [
    { "name": "brick", "shape": { "box": [[-2, 1], [-0.5, 0.7], [-0.3, 0.4]] },
      "dofs": [ { "name": "x", "type": "translate", "axis": "x", "range": [-4, 4] },
                { "name": "phi", "type": "rotate", "axis": "z", "range": [-3.2, 3.2] },
                { "name": "y", "type": "translate", "axis": "y", "range": [-4, 4] },
                { "name": "theta", "type": "rotate", "axis": "y", "range": [-3.2, 3.2] },
                { "name": "psi", "type": "rotate", "axis": "x", "range": [-3.2, 3.2] },
                { "name": "z", "type": "translate", "axis": "z", "range": [-4, 4] } ] },
    { "name": "ball", "shape": { "ball": { "center": [0.5, 0, 0], "radius": 1 } },
      "dofs": [ { "name": "z", "type": "translate", "axis": "z", "range": [-3, 3] } ] } ],
  "manipulators": []
})";

const char* kArm2d = R"({
  "name": "arm2d",
  "workspace": { "dims": 2, "box": [[-10, 10], [-10, 10]] },
  "obstacles": [ { "name": "wall", "shape": { "box": [[4, 5], [-10, 10]] } } ],
  "nomads": [],
  "manipulators": [
    { "name": "arm", "base": [0.5, -1], "self_collision": "all",
      "links": [
        { "name": "l0", "shape": { "box": [[0, 3], [-0.3, 0.3]] }, "next": [3, 0],
          "joint": { "type": "revolute", "axis": "z", "range": [-3.1416, 3.1416] } },
        { "name": "l1", "shape": { "box": [[0, 2], [-0.2, 0.2]] }, "next": [2, 0.5],
          "joint": { "type": "prismatic", "axis": "x", "range": [0, 1.5] } },
        { "name": "l2", "shape": { "box": [[0, 2], [-0.5, 0.25]] }, "next": [2, 0],
          "joint": { "type": "revolute", "axis": "z", "range": [-3.1416, 3.1416] } } ] } ]
})";

/// Random (p, q) with p near the bodies; checks swept and examined membership.
void checkMembership(const Scene& scene, int samples) {
    const Omnimodel om = Omnimodel::fromScene(scene);
    const auto moving = scene.movingBodies();
    const FrameDims world = FrameDims::world();
    std::vector<orienteer::kernel::Set> swept, body;
    for (const MovingRef& m : moving) {
        swept.push_back(sweptMovingSet(scene, m));
        body.push_back(movingSet(scene, m, world));
    }
    const auto pairs = collisionPairs(scene);
    std::mt19937_64 rng(17);
    int checked = 0, insideSeen = 0, examinedSeen = 0;
    for (int i = 0; i < samples; ++i) {
        Configuration q;
        Point pq;
        for (const Dof& d : scene.dofs) {
            q.values.push_back(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
            pq.set(Dimension::named(d.fullName), q.values.back());
        }
        const auto poses = movingPoses(scene, q);
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (int k = 0; k < scene.dims; ++k)
            p[k] = std::uniform_real_distribution<double>(scene.boxLo[k], scene.boxHi[k])(rng);
        if (i % 2 == 0) {
            // Half the points near a posed body, so that insides are well sampled.
            const std::size_t b = static_cast<std::size_t>(i / 2) % moving.size();
            const Eigen::AlignedBox3d bb = scene.movingShape(moving[b]).bounds(scene.dims);
            Eigen::Vector3d u = Eigen::Vector3d::Zero();
            for (int k = 0; k < scene.dims; ++k)
                u[k] = std::uniform_real_distribution<double>(bb.min()[k], bb.max()[k])(rng);
            p = poses[b] * u;
        }
        for (int k = 0; k < scene.dims; ++k)
            pq.set(world.axes[k], p[k]);
        std::vector<int> inside(moving.size());
        for (std::size_t b = 0; b < moving.size(); ++b) {
            const Eigen::Vector3d pb = poses[b].inverse() * p;
            Point local;
            for (int k = 0; k < scene.dims; ++k)
                local.set(world.axes[k], pb[k]);
            const double ref = orienteer::kernel::evaluate(body[b], local);
            const double got = orienteer::kernel::evaluate(swept[b], pq);
            if (std::abs(ref) < 1e-7) continue;
            ++checked;
            inside[b] = ref < 0;
            insideSeen += inside[b];
            ASSERT_EQ(got < 0, ref < 0) << scene.movingName(moving[b]) << " sample " << i
                                        << ": swept " << got << " posed " << ref;
        }
        bool expected = false, marginal = false;
        for (const CollisionPair& pr : pairs) {
            Point pw;
            for (int k = 0; k < scene.dims; ++k)
                pw.set(world.axes[k], p[k]);
            const double a = orienteer::kernel::evaluate(body[pr.a], [&] {
                const Eigen::Vector3d pb = poses[pr.a].inverse() * p;
                Point l;
                for (int k = 0; k < scene.dims; ++k)
                    l.set(world.axes[k], pb[k]);
                return l;
            }());
            double b;
            if (pr.bIsObstacle) {
                b = orienteer::kernel::evaluate(obstacleSet(scene, pr.b, world), pw);
            } else {
                const Eigen::Vector3d pb = poses[pr.b].inverse() * p;
                Point l;
                for (int k = 0; k < scene.dims; ++k)
                    l.set(world.axes[k], pb[k]);
                b = orienteer::kernel::evaluate(body[pr.b], l);
            }
            marginal |= std::abs(a) < 1e-7 || std::abs(b) < 1e-7;
            expected |= a < 0 && b < 0;
        }
        if (marginal) continue;
        examinedSeen += expected;
        ASSERT_EQ(orienteer::kernel::evaluate(om.examined(), pq) < 0, expected) << "sample " << i;
    }
    EXPECT_GT(checked, samples);
    EXPECT_GT(insideSeen, samples / 50);
    EXPECT_GT(examinedSeen, 0);
}

} // namespace

TEST(Omnimodel, SweptNomadsMatchTheSpecPoseIn3d) {
    checkMembership(parseScene(kScene3d, "omni3d.json"), 4000);
}

TEST(Omnimodel, SweptManipulatorLinksFollowTheFrameChain) {
    checkMembership(parseScene(kArm2d, "arm2d.json"), 4000);
}

TEST(Omnimodel, DimensionsAreTheWorkspacePlusOnePerDof) {
    const Scene s = parseScene(kScene3d, "omni3d.json");
    const Omnimodel om = Omnimodel::fromScene(s);
    ASSERT_EQ(om.workspaceDims().size(), 3u);
    ASSERT_EQ(om.dofs().size(), 7u);
    EXPECT_EQ(om.dofs()[0].name, "brick.x");
    EXPECT_EQ(om.dofs()[0].dim, Dimension::named("brick.x"));
    EXPECT_EQ(om.dofs()[6].name, "ball.z");
    // Two nomads can meet outside the scene box: the workspace grows to hold their reach.
    EXPECT_LE(om.workspaceBox()[Dimension::named("z")].lo(), -6.0);
    EXPECT_GE(om.workspaceBox()[Dimension::named("x")].hi(), 6.0);
}
