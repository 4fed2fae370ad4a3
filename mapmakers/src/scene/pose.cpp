#include "orienteer/mapmakers/scene/pose.hpp"

#include <stdexcept>

namespace orienteer::mapmakers {

Eigen::Isometry3d nomadPose(const Nomad& nomad, const double* values) {
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < nomad.dofs.size(); ++i)
        if (nomad.dofs[i].type == DofType::Translate)
            t += values[i] * axisVector(nomad.dofs[i].axis);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = t;
    // Each rotation turns about its pivot (docs/scene-format.md "Pivots"):
    // Trans(c) R(q) Trans(−c), which is R(q) alone for the default pivot c = 0.
    for (std::size_t i = 0; i < nomad.dofs.size(); ++i) {
        const Dof& d = nomad.dofs[i];
        if (d.type != DofType::Rotate) continue;
        pose.translate(d.pivot);
        pose.linear() = pose.linear() * axisRotation(d.axis, values[i]);
        pose.translate(-d.pivot);
    }
    return pose;
}

std::vector<Eigen::Isometry3d> linkPoses(const Manipulator& arm, const double* values) {
    std::vector<Eigen::Isometry3d> frames;
    Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
    f.translate(arm.base);
    std::size_t dof = 0;
    for (std::size_t i = 0; i < arm.links.size(); ++i) {
        const Link& l = arm.links[i];
        if (i > 0) f.translate(arm.links[i - 1].next);
        f.translate(l.originTranslate); // O_i = Trans(t) R_origin
        f.rotate(l.originRotation());
        const Joint& j = l.joint;
        if (j.type == JointType::Revolute)
            f.rotate(Eigen::AngleAxisd(values[dof++], j.axis));
        else if (j.type == JointType::Prismatic)
            f.translate(values[dof++] * j.axis);
        frames.push_back(f);
    }
    return frames;
}

std::vector<Eigen::Isometry3d> movingPoses(const Scene& scene, const Configuration& q) {
    if (q.size() != scene.dimension())
        throw std::invalid_argument("movingPoses: expected " + std::to_string(scene.dimension()) +
                                    " DOF values, got " + std::to_string(q.size()));
    std::vector<Eigen::Isometry3d> poses;
    std::size_t offset = 0;
    for (const auto& n : scene.nomads) {
        poses.push_back(nomadPose(n, q.values.data() + offset));
        offset += n.dofs.size();
    }
    for (const auto& m : scene.manipulators) {
        auto frames = linkPoses(m, q.values.data() + offset);
        poses.insert(poses.end(), frames.begin(), frames.end());
        offset += m.dofCount();
    }
    return poses;
}

std::vector<CollisionPair> collisionPairs(const Scene& scene) {
    const auto moving = scene.movingBodies();
    std::vector<CollisionPair> pairs;
    for (std::size_t a = 0; a < moving.size(); ++a)
        for (std::size_t o = 0; o < scene.obstacles.size(); ++o)
            pairs.push_back({a, true, o});
    for (std::size_t a = 0; a < moving.size(); ++a)
        for (std::size_t b = a + 1; b < moving.size(); ++b) {
            const MovingRef& ra = moving[a];
            const MovingRef& rb = moving[b];
            if (ra.owner != rb.owner || ra.body != rb.body) {
                pairs.push_back({a, false, b});
                continue;
            }
            if (ra.owner == MovingRef::Owner::Nomad) continue;
            const std::size_t gap = rb.link - ra.link;
            switch (scene.manipulators[ra.body].selfCollision) {
            case SelfCollision::All:
                pairs.push_back({a, false, b});
                break;
            case SelfCollision::NonAdjacent:
                if (gap >= 2) pairs.push_back({a, false, b});
                break;
            case SelfCollision::None:
                break;
            }
        }
    return pairs;
}

} // namespace orienteer::mapmakers
