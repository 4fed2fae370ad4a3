#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/mapmakers/scene/configuration.hpp"

#include <algorithm>
#include <sstream>

namespace orienteer::mapmakers {

std::optional<Axis> Joint::coordinateAxis() const {
    for (Axis a : {Axis::X, Axis::Y, Axis::Z})
        if (axis == axisVector(a)) return a;
    return std::nullopt;
}

Eigen::Matrix3d Link::originRotation() const {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (const auto& step : originRotate)
        r = r * axisRotation(step.axis, step.angle);
    return r;
}

std::size_t Manipulator::dofCount() const {
    return static_cast<std::size_t>(std::count_if(links.begin(), links.end(), [](const Link& l) {
        return l.joint.type != JointType::Fixed;
    }));
}

std::string Joint::axisLabel() const {
    if (const auto a = coordinateAxis()) return axisName(*a);
    std::ostringstream s;
    s << '[' << axis.x() << ", " << axis.y() << ", " << axis.z() << ']';
    return s.str();
}

std::size_t Scene::dofIndex(const std::string& name) const {
    for (std::size_t i = 0; i < dofs.size(); ++i)
        if (dofs[i].fullName == name) return i;
    std::vector<std::size_t> bare;
    for (std::size_t i = 0; i < dofs.size(); ++i)
        if (dofs[i].name == name) bare.push_back(i);
    if (bare.size() == 1) return bare.front();
    if (bare.empty()) {
        std::string known;
        for (const auto& d : dofs)
            known += (known.empty() ? "" : ", ") + d.fullName;
        throw ConfigError("unknown DOF '" + name + "' (this scene has: " + known + ")");
    }
    std::string which;
    for (std::size_t i : bare)
        which += (which.empty() ? "" : " or ") + dofs[i].fullName;
    throw ConfigError("ambiguous DOF name '" + name + "' (did you mean " + which + "?)");
}

std::vector<MovingRef> Scene::movingBodies() const {
    std::vector<MovingRef> out;
    for (std::size_t i = 0; i < nomads.size(); ++i)
        out.push_back({MovingRef::Owner::Nomad, i, 0});
    for (std::size_t i = 0; i < manipulators.size(); ++i)
        for (std::size_t k = 0; k < manipulators[i].links.size(); ++k)
            out.push_back({MovingRef::Owner::Manipulator, i, k});
    return out;
}

std::string Scene::movingName(const MovingRef& ref) const {
    if (ref.owner == MovingRef::Owner::Nomad) return nomads.at(ref.body).name;
    const auto& m = manipulators.at(ref.body);
    return m.name + "." + m.links.at(ref.link).name;
}

const Shape& Scene::movingShape(const MovingRef& ref) const {
    if (ref.owner == MovingRef::Owner::Nomad) return nomads.at(ref.body).shape;
    return manipulators.at(ref.body).links.at(ref.link).shape;
}

double Scene::size() const {
    return (boxHi - boxLo).head(dims).maxCoeff();
}

bool Scene::hasConservativeGeometry() const {
    for (const auto& o : obstacles)
        if (o.shape.hasConservativeMesh()) return true;
    for (const auto& ref : movingBodies())
        if (movingShape(ref).hasConservativeMesh()) return true;
    return false;
}

bool Scene::hasGoal() const {
    for (const auto& n : nomads)
        if (n.goal) return true;
    for (const auto& m : manipulators)
        if (m.goal) return true;
    return false;
}

std::vector<double> Scene::goalValues() const {
    std::vector<double> out;
    for (const auto& n : nomads) {
        const auto& v = n.goal ? *n.goal : n.initial;
        out.insert(out.end(), v.begin(), v.end());
    }
    for (const auto& m : manipulators) {
        const auto& v = m.goal ? *m.goal : m.initial;
        out.insert(out.end(), v.begin(), v.end());
    }
    // A plan keeps the design (docs/scene-format.md "Design parameters").
    for (const auto& p : parameters)
        out.push_back(p.value);
    return out;
}

} // namespace orienteer::mapmakers
