#pragma once
// World poses of the moving bodies at a configuration (docs/scene-format.md) and the collision
// pairs of docs/scene-format.md "Collisions". 2-D scenes are embedded in 3-D with z = 0.
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace orienteer::mapmakers {

/// Nomad pose: p_world = t + R p_body, t = Σ q_i e_axis(i) over translate DOFs,
/// R = R_1(q_1) ... R_k(q_k) over rotate DOFs in listed order. `values` are the nomad's own DOF
/// values in its dofs order.
Eigen::Isometry3d nomadPose(const Nomad& nomad, const double* values);

/// Link frames F_0 = Trans(base) O_0 J_0(q_0), F_i = F_(i-1) Trans(next_(i-1)) O_i J_i(q_i),
/// O_i the link's fixed origin, revolute J = rotation by q about the joint's unit axis a
/// (right-handed), prismatic J = Trans(q a), fixed J = identity. `values` has one value per DOF
/// (Manipulator::dofCount()).
std::vector<Eigen::Isometry3d> linkPoses(const Manipulator& arm, const double* values);

/// The pose of every moving body (order of Scene::movingBodies()) at q.
std::vector<Eigen::Isometry3d> movingPoses(const Scene& scene, const Configuration& q);

/// One pair to test. `a` is a moving body (index into movingBodies()); `b` is either an obstacle
/// (index into Scene::obstacles) or another moving body.
struct CollisionPair {
    std::size_t a = 0;
    bool bIsObstacle = true;
    std::size_t b = 0;
};

/// The pairs of docs/scene-format.md "Collisions": every moving body vs every obstacle; moving
/// bodies of different nomads/manipulators; links of one manipulator as its self_collision says
/// (non_adjacent: |i − j| ≥ 2).
std::vector<CollisionPair> collisionPairs(const Scene& scene);

} // namespace orienteer::mapmakers
