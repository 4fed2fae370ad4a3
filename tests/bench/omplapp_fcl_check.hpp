#pragma once
// OMPL.app's own collision check of a problem, rebuilt from its files (shared by
// mapmakers_mesh_bench and mapmakers_precise_plan_bench): an fcl::BVHModel<OBBRSS> of each mesh's
// triangles as read (readMeshFile: Assimp with OMPL.app's flags, no repair), the robot moved about
// its vertex mean (docs/cspace.md "cspace import"), posed by docs/scene-format.md "The pose".
// It shares nothing with the map's pieces.
#include "orienteer/mapmakers/scene/mesh.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace orienteer::bench {

using namespace orienteer::mapmakers;

inline std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> rawBvh(const RawMesh& mesh,
                                                           const Eigen::Vector3d& shift) {
    std::vector<fcl::Vector3d> points;
    points.reserve(mesh.vertices.size());
    for (const auto& v : mesh.vertices)
        points.push_back(v + shift);
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles)
        triangles.emplace_back(t[0], t[1], t[2]);
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
    bvh->addSubModel(points, triangles);
    bvh->endModel();
    return bvh;
}

// docs/scene-format.md "The pose": p_world = t + R p_body, R the product of the rotate DOFs in
// listed order.
inline fcl::Transform3d pose(const std::vector<Dof>& dofs, const double* q) {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < dofs.size(); ++k) {
        const int axis = static_cast<int>(dofs[k].axis);
        if (dofs[k].type == DofType::Translate)
            t[axis] += q[k];
        else
            r = r * Eigen::AngleAxisd(q[k], Eigen::Vector3d::Unit(axis)).toRotationMatrix();
    }
    fcl::Transform3d x = fcl::Transform3d::Identity();
    x.linear() = r;
    x.translation() = t;
    return x;
}

// The cfg's key = value (the [problem] section; cli_import.cpp reads the same file).
inline std::map<std::string, std::string> cfgKeys(const std::filesystem::path& cfg) {
    std::map<std::string, std::string> keys;
    std::ifstream in(cfg);
    std::string line;
    auto trim = [](std::string s) {
        const auto a = s.find_first_not_of(" \t\r");
        if (a == std::string::npos) return std::string();
        return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
    };
    while (std::getline(in, line)) {
        const auto eq = line.find('=');
        if (eq != std::string::npos)
            keys.emplace(trim(line.substr(0, eq)), trim(line.substr(eq + 1)));
    }
    return keys;
}

/// The problem's robot and world as OMPL.app checks them; free(q) is fcl::collide's "no contact"
/// at configuration q of `dofs` (the scene's, robot.x, robot.y, robot.theta for a planar one).
class OmplAppCheck {
  public:
    OmplAppCheck(const std::filesystem::path& cfg, const std::vector<Dof>& dofs, int dims)
        : dofs_(dofs) {
        const auto keys = cfgKeys(cfg);
        const RawMesh robotRaw = readMeshFile((cfg.parent_path() / keys.at("robot")).string());
        const RawMesh worldRaw = readMeshFile((cfg.parent_path() / keys.at("world")).string());
        Eigen::Vector3d centre = vertexMean(robotRaw);
        if (dims == 2) centre.z() = 0;
        robot_ = rawBvh(robotRaw, -centre);
        world_ = rawBvh(worldRaw, Eigen::Vector3d::Zero());
    }
    bool free(const double* q) const {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(robot_.get(), pose(dofs_, q), world_.get(), fcl::Transform3d::Identity(),
                     request, result);
        return !result.isCollision();
    }

  private:
    std::vector<Dof> dofs_;
    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> robot_, world_;
};

} // namespace orienteer::bench
