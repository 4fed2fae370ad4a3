#include "body_poses.hpp"

#include <cmath>
#include <stdexcept>

namespace orienteer::mapmakers::truth {

namespace {

Eigen::Vector3d unit(Axis axis) {
    return Eigen::Vector3d::Unit(axis == Axis::X ? 0 : axis == Axis::Y ? 1 : 2);
}

// Right-handed rotation by `angle` about `axis` (counter-clockwise seen from +axis).
Eigen::Matrix3d rotation(Axis axis, double angle) {
    return Eigen::AngleAxisd(angle, unit(axis)).toRotationMatrix();
}

// Rodrigues' formula, written out: the right-handed rotation by `angle` about the unit vector
// a is I + sin(angle) K + (1 − cos(angle)) K², K the cross-product matrix of a (K p = a × p).
Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& a, double angle) {
    Eigen::Matrix3d k;
    k << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    return Eigen::Matrix3d::Identity() + std::sin(angle) * k + (1 - std::cos(angle)) * k * k;
}

Eigen::Isometry3d translation(const Eigen::Vector3d& v) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = v;
    return t;
}

} // namespace

std::vector<MovingBody> movingBodiesOf(const Scene& scene) {
    std::vector<MovingBody> out;
    for (std::size_t i = 0; i < scene.nomads.size(); ++i)
        out.push_back({scene.nomads[i].name, &scene.nomads[i].shape, i, 0});
    for (std::size_t m = 0; m < scene.manipulators.size(); ++m) {
        const Manipulator& arm = scene.manipulators[m];
        for (std::size_t k = 0; k < arm.links.size(); ++k)
            out.push_back({arm.name + "." + arm.links[k].name, &arm.links[k].shape,
                           scene.nomads.size() + m, k});
    }
    return out;
}

std::vector<Eigen::Isometry3d> bodyPoses(const Scene& scene, const Configuration& q) {
    std::size_t count = 0;
    for (const auto& n : scene.nomads)
        count += n.dofs.size();
    for (const auto& m : scene.manipulators)
        for (const auto& l : m.links)
            count += l.joint.type == JointType::Fixed ? 0 : 1;
    if (q.size() != count)
        throw std::invalid_argument("interference check: expected " + std::to_string(count) +
                                    " DOF values, got " + std::to_string(q.size()));
    std::vector<Eigen::Isometry3d> poses;
    std::size_t i = 0;
    for (const auto& n : scene.nomads) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        for (const auto& d : n.dofs) {
            const double v = q[i++];
            if (d.type == DofType::Translate) {
                pose.translation() += v * unit(d.axis); // a world translation: order-free
            } else {
                // About the pivot c (docs/scene-format.md "Pivots"): p ↦ c + R (p − c).
                Eigen::Isometry3d turn = translation(d.pivot);
                turn.linear() = rotation(d.axis, v);
                turn.translation() -= turn.linear() * d.pivot;
                pose = pose * turn;
            }
        }
        poses.push_back(pose);
    }
    for (const auto& arm : scene.manipulators) {
        Eigen::Isometry3d frame = translation(arm.base);
        for (std::size_t k = 0; k < arm.links.size(); ++k) {
            const Link& link = arm.links[k];
            if (k > 0) frame = frame * translation(arm.links[k - 1].next);
            Eigen::Isometry3d origin = translation(link.originTranslate);
            for (const auto& step : link.originRotate)
                origin.linear() = origin.linear() * rotation(step.axis, step.angle);
            frame = frame * origin;
            const Joint& j = link.joint;
            Eigen::Isometry3d joint = Eigen::Isometry3d::Identity();
            if (j.type == JointType::Revolute)
                joint.linear() = rotationAbout(j.axis, q[i++]);
            else if (j.type == JointType::Prismatic)
                joint.translation() = q[i++] * j.axis;
            frame = frame * joint;
            poses.push_back(frame);
        }
    }
    return poses;
}

std::vector<BodyPair> bodyPairs(const Scene& scene) {
    const std::vector<MovingBody> bodies = movingBodiesOf(scene);
    std::vector<BodyPair> out;
    for (std::size_t a = 0; a < bodies.size(); ++a)
        for (std::size_t o = 0; o < scene.obstacles.size(); ++o)
            out.push_back({a, true, o});
    for (std::size_t a = 0; a < bodies.size(); ++a)
        for (std::size_t b = a + 1; b < bodies.size(); ++b) {
            if (bodies[a].owner != bodies[b].owner) {
                out.push_back({a, false, b});
                continue;
            }
            if (bodies[a].owner < scene.nomads.size()) continue; // a nomad is one body
            const SelfCollision mode =
                scene.manipulators[bodies[a].owner - scene.nomads.size()].selfCollision;
            const bool adjacent = bodies[b].link == bodies[a].link + 1;
            if (mode == SelfCollision::All || (mode == SelfCollision::NonAdjacent && !adjacent))
                out.push_back({a, false, b});
        }
    return out;
}

} // namespace orienteer::mapmakers::truth
