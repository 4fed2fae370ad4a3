#include "orienteer/mapmakers/scene/body_sets.hpp"

#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/geometry_2d.hpp"
#include "orienteer/mapmakers/scene/mesh.hpp"

namespace orienteer::mapmakers {

using kernel::FlatTerm;
using kernel::Set;

FrameDims FrameDims::named(const std::string& x, const std::string& y, const std::string& z) {
    return FrameDims{
        {kernel::Dimension::named(x), kernel::Dimension::named(y), kernel::Dimension::named(z)}};
}

FrameDims FrameDims::world() {
    return named("x", "y", "z");
}

namespace {

Set flatOf(const Halfspace& h, int dims, const FrameDims& f) {
    std::vector<FlatTerm> terms;
    for (int k = 0; k < dims; ++k)
        if (h.normal[k] != 0) terms.push_back({f.axes[k], h.normal[k]});
    return Set::flat(std::move(terms), h.offset);
}

Set polytopeOf(const std::vector<Halfspace>& hs, int dims, const FrameDims& f) {
    std::vector<Set> flats;
    for (const auto& h : hs)
        flats.push_back(flatOf(h, dims, f));
    return Set::intersect(flats);
}

Set hullOf(const std::vector<Eigen::Vector3d>& pts, const Eigen::Isometry3d& t, int dims,
           const FrameDims& f) {
    std::vector<Eigen::Vector3d> moved;
    for (const auto& p : pts)
        moved.push_back(t * p);
    return polytopeOf(hullPiece(moved, dims).halfspaces, dims, f);
}

// Transforms are applied to the data (points, normals, centres), never to the set, so every
// flat stays a flat: a rigid map p ↦ t + R p sends n·p + d ≤ 0 to (R n)·p + d − (R n)·t ≤ 0.
Set build(const Shape& s, const Eigen::Isometry3d& t, int dims, const FrameDims& f) {
    switch (s.kind) {
    case Shape::Kind::Hull:
        return hullOf(s.points, t, dims, f);
    case Shape::Kind::Box: {
        if (t.linear().isIdentity(0)) {
            std::vector<Set> flats;
            for (int k = 0; k < dims; ++k) {
                flats.push_back(Set::flat({{f.axes[k], 1.0}}, -(s.hi[k] + t.translation()[k])));
                flats.push_back(Set::flat({{f.axes[k], -1.0}}, s.lo[k] + t.translation()[k]));
            }
            return Set::intersect(flats);
        }
        std::vector<Eigen::Vector3d> corners;
        const Eigen::AlignedBox3d b(s.lo, s.hi);
        for (int c = 0; c < (dims == 2 ? 4 : 8); ++c)
            corners.push_back(b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
        return hullOf(corners, t, dims, f);
    }
    case Shape::Kind::Polygon: {
        std::vector<Set> pieces;
        for (const auto& piece : convexDecomposition(s.points))
            pieces.push_back(hullOf(piece, t, dims, f));
        return Set::unite(pieces);
    }
    case Shape::Kind::Halfspace: {
        const Eigen::Vector3d n = t.linear() * s.normal;
        return flatOf({n, s.offset - n.dot(t.translation())}, dims, f);
    }
    case Shape::Kind::Ball: {
        const Eigen::Vector3d c = t * s.center;
        Set sum = Set::constant(0);
        for (int k = 0; k < dims; ++k) {
            const Set d =
                c[k] == 0 ? Set::var(f.axes[k]) : Set::var(f.axes[k]) - Set::constant(c[k]);
            sum = k == 0 ? pow(d, 2) : sum + pow(d, 2);
        }
        return sqrt(sum) - Set::constant(s.radius);
    }
    case Shape::Kind::Cylinder: {
        // Exact: the distance to the placed axis a through c, less the radius, intersected with
        // the slab |a·(p − c)| ≤ length/2. The distance is written with two unit vectors u, v
        // across the axis (√((u·d)² + (v·d)²)), never as |d|² − (a·d)², which rounding can make
        // negative under the root.
        const Eigen::Vector3d a = (t.linear() * Eigen::Vector3d::UnitZ()).normalized();
        const Eigen::Vector3d c = t * s.center;
        const Eigen::Vector3d u = a.unitOrthogonal(), v = a.cross(u);
        const Set across = sqrt(pow(flatOf({u, -u.dot(c)}, dims, f), 2) +
                                pow(flatOf({v, -v.dot(c)}, dims, f), 2)) -
                           Set::constant(s.radius);
        const std::vector<Set> parts{across, flatOf({a, -a.dot(c) - s.length / 2}, dims, f),
                                     flatOf({-a, a.dot(c) - s.length / 2}, dims, f)};
        return Set::intersect(parts);
    }
    case Shape::Kind::Union:
    case Shape::Kind::Intersection: {
        std::vector<Set> parts;
        for (const auto& c : s.children)
            parts.push_back(build(c, t, dims, f));
        return s.kind == Shape::Kind::Union ? Set::unite(parts) : Set::intersect(parts);
    }
    case Shape::Kind::Difference:
        return difference(build(s.children[0], t, dims, f), build(s.children[1], t, dims, f));
    case Shape::Kind::Transform:
        return build(s.children.front(), t * s.transform(), dims, f);
    case Shape::Kind::Mesh: { // a union of its convex pieces, each an intersection of flats
        std::vector<Set> pieces;
        for (const auto& piece : s.mesh->pieces)
            pieces.push_back(hullOf(piece, t, dims, f));
        return Set::unite(pieces);
    }
    }
    return Set::none();
}

} // namespace

Set shapeSet(const Shape& shape, int dims, const FrameDims& frame) {
    return build(shape, Eigen::Isometry3d::Identity(), dims, frame);
}

Shape clippedObstacle(const Scene& scene, std::size_t obstacle) {
    Shape clipped;
    clipped.kind = Shape::Kind::Intersection;
    clipped.children.push_back(scene.obstacles.at(obstacle).shape);
    Shape box;
    box.kind = Shape::Kind::Box;
    box.lo = scene.boxLo;
    box.hi = scene.boxHi;
    clipped.children.push_back(box);
    return clipped;
}

Set obstacleSet(const Scene& scene, std::size_t obstacle, const FrameDims& frame) {
    return shapeSet(clippedObstacle(scene, obstacle), scene.dims, frame);
}

Set movingSet(const Scene& scene, const MovingRef& ref, const FrameDims& frame) {
    return shapeSet(scene.movingShape(ref), scene.dims, frame);
}

} // namespace orienteer::mapmakers
