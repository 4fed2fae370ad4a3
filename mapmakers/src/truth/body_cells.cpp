#include "body_cells.hpp"

#include "orienteer/mapmakers/scene/mesh.hpp"
#include "orienteer/mapmakers/truth/polygon_triangulation.hpp"

#include <algorithm>

namespace orienteer::mapmakers::truth {

namespace {

Eigen::Vector3d unit(Axis axis) {
    return Eigen::Vector3d::Unit(axis == Axis::X ? 0 : axis == Axis::Y ? 1 : 2);
}

// A transform node's placement p ↦ t + R p, R = R_1 … R_k in listed order.
Eigen::Isometry3d placement(const Shape& s) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = s.translate;
    for (const auto& r : s.rotate)
        t.linear() = t.linear() * Eigen::AngleAxisd(r.angle, unit(r.axis)).toRotationMatrix();
    return t;
}

std::vector<Eigen::Vector3d> boxCorners(const Shape& s, int dims) {
    std::vector<Eigen::Vector3d> out;
    for (int c = 0; c < (1 << dims); ++c) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (int k = 0; k < dims; ++k)
            p[k] = (c >> k) & 1 ? s.hi[k] : s.lo[k];
        out.push_back(p);
    }
    return out;
}

std::vector<Plane> boxPlanes(const Eigen::AlignedBox3d& box, int dims) {
    std::vector<Plane> out;
    for (int k = 0; k < dims; ++k) {
        out.push_back({Eigen::Vector3d::Unit(k), -box.max()[k]});
        out.push_back({-Eigen::Vector3d::Unit(k), box.min()[k]});
    }
    return out;
}

// A cell under construction: finished (vertices known) or only halfspaces (a halfspace leaf,
// possibly unbounded until clipped).
struct Raw {
    ConvexCell cell;
    bool finished = true;
};

class Builder {
  public:
    Builder(int dims, const Eigen::AlignedBox3d& clip, std::vector<MeshSurface>& meshes)
        : dims_(dims), clipPlanes_(boxPlanes(clip, dims)), meshes_(&meshes) {}

    std::vector<Raw> build(const Shape& s, const Eigen::Isometry3d& t) const {
        using K = Shape::Kind;
        switch (s.kind) {
        case K::Hull:
            return {fromPoints(s.points, t, "a hull")};
        case K::Box:
            return {fromPoints(boxCorners(s, dims_), t, "a box")};
        case K::Polygon: {
            std::vector<Raw> out;
            std::vector<std::vector<int>> rings;
            try {
                rings = convexPolygonPieces(s.points);
            } catch (const std::invalid_argument& e) {
                throw CellError(e.what());
            }
            for (const auto& ring : rings) {
                std::vector<Eigen::Vector3d> pts;
                for (int i : ring)
                    pts.push_back(s.points[i]);
                out.push_back(fromPoints(pts, t, "a polygon piece"));
            }
            return out;
        }
        case K::Halfspace: {
            Raw r;
            r.finished = false;
            r.cell.planes.push_back(Plane{s.normal, s.offset}.moved(t));
            return {r};
        }
        case K::Ball: {
            Raw r;
            r.cell.isBall = true;
            r.cell.center = t * s.center;
            r.cell.radius = s.radius;
            return {r};
        }
        case K::Cylinder:
            // The checker's exact separating-axis test and its penetration depths are written
            // for polytopes and balls; a cylinder would need its own (not yet done).
            throw CellError("a cylinder (URDF collision geometry) is not supported by the "
                            "ground-truth checker");
        case K::Union: {
            std::vector<Raw> out;
            for (const auto& c : s.children) {
                auto cells = build(c, t);
                out.insert(out.end(), cells.begin(), cells.end());
            }
            return out;
        }
        case K::Mesh: {
            const MeshData& m = *s.mesh;
            if (dims_ == 3) {
                meshes_->push_back(meshSurface(m.vertices, m.triangles, m.componentOf, t));
                return {};
            }
            // 2-D: the footprint is the union of the projected triangles, each one cell.
            std::vector<Raw> out;
            for (const auto& tri : m.triangles) {
                std::vector<Eigen::Vector3d> pts;
                for (int i : tri)
                    pts.push_back(m.vertices[i]);
                auto c = cellFromPoints(placed(pts, t), dims_);
                if (c) out.push_back({std::move(*c), true});
            }
            return out;
        }
        case K::Intersection: {
            const std::size_t meshesBefore = meshes_->size();
            std::vector<Raw> acc = build(s.children.front(), t);
            for (std::size_t i = 1; i < s.children.size(); ++i) {
                const std::vector<Raw> other = build(s.children[i], t);
                std::vector<Raw> next;
                for (const auto& a : acc)
                    for (const auto& b : other) {
                        if (a.cell.isBall || b.cell.isBall)
                            throw CellError("the intersection of a ball with another shape is not "
                                            "a union of convex polytopes");
                        std::vector<Plane> hs = a.cell.planes;
                        hs.insert(hs.end(), b.cell.planes.begin(), b.cell.planes.end());
                        if (auto c = clipped(hs)) next.push_back({std::move(*c), true});
                    }
                acc = std::move(next);
            }
            noMeshSince(meshesBefore, "an intersection");
            return acc;
        }
        case K::Difference: {
            const std::size_t meshesBefore = meshes_->size();
            std::vector<Raw> acc = build(s.children[0], t);
            const std::vector<Raw> cut = build(s.children[1], t);
            noMeshSince(meshesBefore, "a difference");
            for (const auto& b : cut) {
                std::vector<Raw> next;
                for (const auto& a : acc) {
                    if (a.cell.isBall || b.cell.isBall)
                        throw CellError("a difference involving a ball is not a union of convex "
                                        "polytopes");
                    // A − B = ∪_i A ∩ {h_i ≥ 0} ∩ {h_j ≤ 0, j < i} for B = ∩_j {h_j ≤ 0}; the
                    // parts have disjoint interiors.
                    std::vector<Plane> prefix = a.cell.planes;
                    for (const auto& h : b.cell.planes) {
                        std::vector<Plane> part = prefix;
                        part.push_back({-h.normal, -h.offset});
                        if (auto c = clipped(part)) next.push_back({std::move(*c), true});
                        prefix.push_back(h);
                        if (!clipped(prefix)) break; // the rest of A lies inside B
                    }
                }
                acc = std::move(next);
            }
            return acc;
        }
        case K::Transform:
            return build(s.children.front(), t * placement(s));
        }
        return {};
    }

    std::optional<ConvexCell> clipped(std::vector<Plane> planes) const {
        planes.insert(planes.end(), clipPlanes_.begin(), clipPlanes_.end());
        return cellFromPlanes(planes, dims_);
    }

  private:
    void noMeshSince(std::size_t before, const char* where) const {
        if (meshes_->size() != before)
            throw CellError(std::string("a 3-D mesh inside ") + where +
                            " (the checker tests mesh surfaces whole)");
    }

    static std::vector<Eigen::Vector3d> placed(const std::vector<Eigen::Vector3d>& pts,
                                               const Eigen::Isometry3d& t) {
        std::vector<Eigen::Vector3d> moved;
        for (const auto& p : pts)
            moved.push_back(t * p);
        return moved;
    }

    Raw fromPoints(const std::vector<Eigen::Vector3d>& pts, const Eigen::Isometry3d& t,
                   const char* what) const {
        std::vector<Eigen::Vector3d> moved;
        for (const auto& p : pts)
            moved.push_back(t * p);
        auto c = cellFromPoints(moved, dims_);
        if (!c)
            throw CellError(std::string(what) + " spans no " + (dims_ == 2 ? "area" : "volume"));
        return {std::move(*c), true};
    }

    int dims_;
    std::vector<Plane> clipPlanes_;
    std::vector<MeshSurface>* meshes_;
};

// Bounds of every bounded leaf (hull, box, polygon, ball) of the shape, placed.
void leafBounds(const Shape& s, const Eigen::Isometry3d& t, int dims, Eigen::AlignedBox3d& box) {
    using K = Shape::Kind;
    switch (s.kind) {
    case K::Hull:
    case K::Polygon:
        for (const auto& p : s.points)
            box.extend(t * p);
        break;
    case K::Box:
        for (const auto& p : boxCorners(s, dims))
            box.extend(t * p);
        break;
    case K::Ball:
        box.extend(t * s.center + Eigen::Vector3d::Constant(s.radius));
        box.extend(t * s.center - Eigen::Vector3d::Constant(s.radius));
        break;
    case K::Halfspace:
        break;
    case K::Mesh:
        for (const auto& v : s.mesh->vertices)
            box.extend(t * v);
        break;
    case K::Transform:
        leafBounds(s.children.front(), t * placement(s), dims, box);
        break;
    default:
        for (const auto& c : s.children)
            leafBounds(c, t, dims, box);
    }
}

} // namespace

std::vector<ConvexCell> obstacleCells(const Scene& scene, std::size_t index,
                                      std::vector<MeshSurface>& meshes) {
    const int dims = scene.dims;
    Eigen::AlignedBox3d box(scene.boxLo, scene.boxHi);
    if (dims == 2) box.min().z() = box.max().z() = 0;
    const std::size_t meshesBefore = meshes.size();
    const Builder builder(dims, box, meshes);
    const double slack = 1e-12 * scene.size();
    std::vector<ConvexCell> out;
    for (auto& r : builder.build(scene.obstacles.at(index).shape, Eigen::Isometry3d::Identity())) {
        if (r.cell.isBall) { // a ball stays whole (a clipped ball would be curved and cut)
            out.push_back(std::move(r.cell));
            continue;
        }
        const bool inside =
            r.finished &&
            std::all_of(r.cell.vertices.begin(), r.cell.vertices.end(),
                        [&](const Eigen::Vector3d& v) { return box.exteriorDistance(v) <= slack; });
        if (inside) {
            out.push_back(std::move(r.cell));
        } else if (auto c = builder.clipped(r.cell.planes)) {
            out.push_back(std::move(*c));
        }
    }
    // A surface is not clipped: it must lie in the box, up to a sliver far thinner than any
    // body (OMPL.app's volumes cut their meshes' outer walls by ~1e-6 of the scene's size).
    const double allowance = 1e-5 * scene.size();
    for (std::size_t m = meshesBefore; m < meshes.size(); ++m)
        for (const auto& v : meshes[m].vertices)
            if (box.exteriorDistance(v) > allowance)
                throw CellError("a 3-D mesh reaching out of the workspace box (by " +
                                std::to_string(box.exteriorDistance(v)) +
                                "; the checker does not clip mesh surfaces)");
    return out;
}

std::vector<ConvexCell> movingCells(const Shape& shape, int dims,
                                    std::vector<MeshSurface>& meshes) {
    // Clip by a box well outside every bounded leaf: a cell that reaches it came from an
    // unbounded part of the shape.
    Eigen::AlignedBox3d box;
    leafBounds(shape, Eigen::Isometry3d::Identity(), dims, box);
    if (box.isEmpty()) box = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    double pad = 1;
    for (int k = 0; k < dims; ++k)
        pad = std::max(pad, 1 + box.max()[k] - box.min()[k]);
    auto grown = [&](double by) {
        Eigen::Vector3d lo = box.min(), hi = box.max();
        for (int k = 0; k < 3; ++k) {
            lo[k] = k < dims ? lo[k] - by : 0;
            hi[k] = k < dims ? hi[k] + by : 0;
        }
        return Eigen::AlignedBox3d(lo, hi);
    };
    const Builder builder(dims, grown(pad), meshes);
    const Eigen::AlignedBox3d inner = grown(0.5 * pad);
    std::vector<ConvexCell> out;
    for (auto& r : builder.build(shape, Eigen::Isometry3d::Identity())) {
        if (!r.finished) {
            auto c = builder.clipped(r.cell.planes);
            if (!c) continue;
            r.cell = std::move(*c);
        }
        if (!r.cell.isBall)
            for (const auto& v : r.cell.vertices)
                if (inner.exteriorDistance(v) > 0)
                    throw CellError("the shape is unbounded (a halfspace not bounded by an "
                                    "intersection)");
        out.push_back(std::move(r.cell));
    }
    return out;
}

} // namespace orienteer::mapmakers::truth
