#include "orienteer/mapmakers/scene/shape.hpp"

#include "orienteer/mapmakers/scene/mesh.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace orienteer::mapmakers {

Eigen::Vector3d axisVector(Axis axis) {
    switch (axis) {
    case Axis::X:
        return Eigen::Vector3d::UnitX();
    case Axis::Y:
        return Eigen::Vector3d::UnitY();
    case Axis::Z:
        return Eigen::Vector3d::UnitZ();
    }
    return Eigen::Vector3d::UnitZ();
}

const char* axisName(Axis axis) {
    switch (axis) {
    case Axis::X:
        return "x";
    case Axis::Y:
        return "y";
    case Axis::Z:
        return "z";
    }
    return "?";
}

Eigen::Matrix3d axisRotation(Axis axis, double angle) {
    return Eigen::AngleAxisd(angle, axisVector(axis)).toRotationMatrix();
}

Eigen::Isometry3d Shape::transform() const {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (const auto& step : rotate)
        r = r * axisRotation(step.axis, step.angle);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = r;
    t.translation() = translate;
    return t;
}

namespace {

// Recession cones (thesis-independent): a shape is bounded iff the recession cone of its solid
// is {0}. Each shape's cone is over-approximated by a union of polyhedral cones
// {v : n_i·v ≤ 0}; a bounded shape contributes no cone at all.
using Cone = std::vector<Eigen::Vector3d>; // constraint normals
using Cones = std::vector<Cone>;

Cones recession(const Shape& s, int dims) {
    switch (s.kind) {
    case Shape::Kind::Hull:
    case Shape::Kind::Box:
    case Shape::Kind::Polygon:
    case Shape::Kind::Ball:
    case Shape::Kind::Mesh:
    case Shape::Kind::Cylinder:
        return {};
    case Shape::Kind::Halfspace:
        return {Cone{s.normal}};
    case Shape::Kind::Union: {
        Cones all;
        for (const auto& c : s.children) {
            auto cs = recession(c, dims);
            all.insert(all.end(), cs.begin(), cs.end());
        }
        return all;
    }
    case Shape::Kind::Intersection: {
        Cones acc = {Cone{}}; // the whole space
        for (const auto& c : s.children) {
            Cones cs = recession(c, dims);
            Cones next;
            for (const auto& a : acc)
                for (const auto& b : cs) {
                    Cone m = a;
                    m.insert(m.end(), b.begin(), b.end());
                    next.push_back(std::move(m));
                }
            acc = std::move(next);
            if (acc.empty()) break;
        }
        return acc;
    }
    case Shape::Kind::Difference:
        return recession(s.children.at(0), dims);
    case Shape::Kind::Transform: {
        Cones cs = recession(s.children.at(0), dims);
        const Eigen::Matrix3d r = s.transform().linear();
        for (auto& cone : cs)
            for (auto& n : cone)
                n = r * n;
        return cs;
    }
    }
    return {};
}

// True when {v : n_i·v ≤ 0 ∀i} contains a non-zero vector. If it does, it contains one of the
// candidates below: an extreme ray of a pointed cone is tight on dims−1 independent constraints
// (perpendicular of a normal in 2-D, cross product of two in 3-D); a lineality space is
// orthogonal to every normal and contains a candidate of the same kinds or a coordinate axis.
bool coneNonTrivial(const Cone& cone, int dims) {
    constexpr double tol = 1e-12;
    auto inside = [&](Eigen::Vector3d v) {
        if (dims == 2) v.z() = 0;
        const double len = v.norm();
        if (len < 1e-9) return false;
        v /= len;
        for (const auto& n : cone)
            if (n.dot(v) > tol) return false;
        return true;
    };
    std::vector<Eigen::Vector3d> candidates;
    for (int k = 0; k < dims; ++k) {
        candidates.push_back(Eigen::Vector3d::Unit(k));
        candidates.push_back(-Eigen::Vector3d::Unit(k));
    }
    for (std::size_t i = 0; i < cone.size(); ++i) {
        const Eigen::Vector3d& n = cone[i];
        if (dims == 2) {
            candidates.emplace_back(-n.y(), n.x(), 0);
            candidates.emplace_back(n.y(), -n.x(), 0);
        } else {
            for (int k = 0; k < 3; ++k) {
                Eigen::Vector3d c = n.cross(Eigen::Vector3d::Unit(k));
                candidates.push_back(c);
                candidates.push_back(-c);
            }
            for (std::size_t j = i + 1; j < cone.size(); ++j) {
                Eigen::Vector3d c = n.cross(cone[j]);
                candidates.push_back(c);
                candidates.push_back(-c);
            }
        }
    }
    for (const auto& c : candidates)
        if (inside(c)) return true;
    return false;
}

} // namespace

bool Shape::isBounded(int dims) const {
    for (const auto& cone : recession(*this, dims))
        if (coneNonTrivial(cone, dims)) return false;
    return true;
}

bool Shape::hasConservativeMesh() const {
    if (kind == Kind::Mesh) return mesh && mesh->conservative;
    for (const auto& c : children)
        if (c.hasConservativeMesh()) return true;
    return false;
}

bool Shape::isCurved() const {
    if ((kind == Kind::Ball || kind == Kind::Cylinder) && sides == 0) return true;
    for (const auto& c : children)
        if (c.isCurved()) return true;
    return false;
}

bool Shape::hasRoundSolid() const {
    if (kind == Kind::Ball || kind == Kind::Cylinder) return true;
    for (const auto& c : children)
        if (c.hasRoundSolid()) return true;
    return false;
}

Eigen::AlignedBox3d Shape::bounds(int dims) const {
    Eigen::AlignedBox3d box; // empty
    switch (kind) {
    case Kind::Hull:
    case Kind::Polygon:
        for (const auto& p : points)
            box.extend(p);
        break;
    case Kind::Box:
        box = Eigen::AlignedBox3d(lo, hi);
        break;
    case Kind::Ball: {
        Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
        if (dims == 2) r.z() = 0;
        box = Eigen::AlignedBox3d(center - r, center + r);
        break;
    }
    case Kind::Cylinder: {
        const Eigen::Vector3d r(radius, radius, length / 2);
        box = Eigen::AlignedBox3d(center - r, center + r);
        break;
    }
    case Kind::Halfspace:
        break;
    case Kind::Mesh:
        if (mesh) box = mesh->bounds;
        break;
    case Kind::Union:
        for (const auto& c : children)
            box.extend(c.bounds(dims));
        break;
    case Kind::Intersection: {
        bool first = true;
        for (const auto& c : children) {
            if (!c.isBounded(dims)) continue;
            box = first ? c.bounds(dims) : box.intersection(c.bounds(dims));
            first = false;
        }
        break;
    }
    case Kind::Difference:
        box = children.at(0).bounds(dims);
        break;
    case Kind::Transform: {
        const Eigen::AlignedBox3d inner = children.at(0).bounds(dims);
        if (inner.isEmpty()) break;
        const Eigen::Isometry3d t = transform();
        for (int corner = 0; corner < 8; ++corner)
            box.extend(t * inner.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
        break;
    }
    }
    return box;
}

const char* Shape::kindName(Kind kind) {
    switch (kind) {
    case Kind::Hull:
        return "hull";
    case Kind::Box:
        return "box";
    case Kind::Polygon:
        return "polygon";
    case Kind::Halfspace:
        return "halfspace";
    case Kind::Ball:
        return "ball";
    case Kind::Cylinder:
        return "cylinder";
    case Kind::Union:
        return "union";
    case Kind::Intersection:
        return "intersection";
    case Kind::Difference:
        return "difference";
    case Kind::Transform:
        return "transform";
    case Kind::Mesh:
        return "mesh";
    }
    return "?";
}

} // namespace orienteer::mapmakers
