#pragma once
// World poses of the moving bodies and the pairs that may collide, for the ground-truth checker,
// written from the scene format's conventions (docs/scene-format.md) and not from the
// mapmakers' pose code:
//   nomad  p_world = t + R p_body, t = Σ q_i e_axis(i) over translate DOFs,
//          R = R_1(q_1) … R_k(q_k) over rotate DOFs in listed order;
//   links  F_0 = Trans(base) O_0 J_0(q_0), F_i = F_(i-1) Trans(next_(i-1)) O_i J_i(q_i),
//          O_i the link's fixed origin, revolute J = rotation by q about the unit axis a
//          (Rodrigues' formula, written out here), prismatic J = Trans(q a), fixed J = I.
// Pairs: every moving body with every obstacle; moving bodies of different nomads or
// manipulators; links of one manipulator as its self_collision says.
#include "orienteer/mapmakers/scene/configuration.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace orienteer::mapmakers::truth {

struct MovingBody {
    std::string name; ///< nomad name, or "arm.link"
    const Shape* shape = nullptr;
    std::size_t owner = 0; ///< nomads 0…N−1, then manipulators N…
    std::size_t link = 0;  ///< link index within its manipulator (0 for a nomad)
};

/// Nomads in order, then every manipulator's links in order.
std::vector<MovingBody> movingBodiesOf(const Scene& scene);

/// The pose of every moving body (order of movingBodiesOf) at q, whose values follow the
/// C-space order: each nomad's DOFs, then each manipulator's joints. Throws
/// std::invalid_argument when q has the wrong size.
std::vector<Eigen::Isometry3d> bodyPoses(const Scene& scene, const Configuration& q);

/// One pair to test: moving body `a` against obstacle `b` or moving body `b`.
struct BodyPair {
    std::size_t a = 0;
    bool withObstacle = true;
    std::size_t b = 0;
};

std::vector<BodyPair> bodyPairs(const Scene& scene);

} // namespace orienteer::mapmakers::truth
