#include "design_sets.hpp"

#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/geometry_2d.hpp"
#include "orienteer/mapmakers/scene/mesh.hpp"
#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <utility>

namespace orienteer::mapmakers {

using kernel::Dimension;
using kernel::FlatTerm;
using kernel::Set;

DesignRange designRange(const Scene& scene) {
    DesignRange r;
    for (const Parameter& p : scene.parameters) {
        r.lo.push_back(designAt(scene, {{p.name, p.lo}}));
        r.hi.push_back(designAt(scene, {{p.name, p.hi}}));
    }
    return r;
}

namespace {

// The shape trees of the designs are walked side by side (the files differ only in numbers, so
// the trees match node for node): [0] the design at the parameters' values, then for parameter
// k its low end at 1 + 2k and its high end at 2 + 2k. Every number the set needs is taken at
// each design and written as its affine function of the parameters.
class Lifter {
  public:
    Lifter(const Scene& scene, std::string what)
        : scene_(scene), what_(std::move(what)), tol_(1e-9 * scene.size()), dims_(scene.dims),
          axes_(FrameDims::world().axes) {
        for (const Parameter& p : scene.parameters)
            params_.push_back(Dimension::named("param." + p.name));
    }

    Set build(const std::vector<const Shape*>& s, const std::vector<Eigen::Isometry3d>& t) {
        const Shape& s0 = *s[0];
        for (const Shape* x : s)
            if (x->kind != s0.kind || x->children.size() != s0.children.size())
                refuse(0, "its shape changes over the range");
        switch (s0.kind) {
        case Shape::Kind::Hull: {
            std::vector<std::vector<Eigen::Vector3d>> pts;
            for (std::size_t j = 0; j < s.size(); ++j)
                pts.push_back(s[j]->points);
            return hull(pts, t);
        }
        case Shape::Kind::Box: {
            std::vector<std::vector<Eigen::Vector3d>> corners(s.size());
            for (std::size_t j = 0; j < s.size(); ++j) {
                const Eigen::AlignedBox3d b(s[j]->lo, s[j]->hi);
                for (int c = 0; c < (dims_ == 2 ? 4 : 8); ++c)
                    corners[j].push_back(b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
            }
            return hull(corners, t);
        }
        case Shape::Kind::Polygon:
        case Shape::Kind::Mesh: {
            std::vector<std::vector<std::vector<Eigen::Vector3d>>> pieces;
            for (const Shape* x : s)
                pieces.push_back(x->kind == Shape::Kind::Mesh ? x->mesh->pieces
                                                              : convexDecomposition(x->points));
            std::vector<Set> out;
            for (std::size_t i = 0; i < pieces[0].size(); ++i) {
                std::vector<std::vector<Eigen::Vector3d>> pts;
                for (auto& p : pieces) {
                    if (p.size() != pieces[0].size())
                        refuse(0, "the number of its convex pieces changes");
                    pts.push_back(p[i]);
                }
                out.push_back(hull(pts, t));
            }
            return Set::unite(out);
        }
        case Shape::Kind::Halfspace: {
            std::vector<std::vector<Halfspace>> h;
            for (std::size_t j = 0; j < s.size(); ++j) {
                const Eigen::Vector3d n = t[j].linear() * s[j]->normal;
                h.push_back({Halfspace{n, s[j]->offset - n.dot(t[j].translation())}});
            }
            return polytope(h);
        }
        case Shape::Kind::Ball: {
            std::vector<Eigen::Vector3d> c;
            std::vector<double> r;
            for (std::size_t j = 0; j < s.size(); ++j) {
                c.push_back(t[j] * s[j]->center);
                r.push_back(s[j]->radius);
            }
            std::optional<Set> sum;
            for (int k = 0; k < dims_; ++k) {
                const Set d = Set::var(axes_[k]) - affine(component(c, k));
                sum = sum ? *sum + pow(d, 2) : pow(d, 2);
            }
            return sqrt(*sum) - affine(r);
        }
        case Shape::Kind::Cylinder: {
            // As body_sets.cpp: the distance to the axis less the radius, within the slab.
            std::vector<Eigen::Vector3d> c;
            std::vector<double> r, half;
            const Eigen::Vector3d a = (t[0].linear() * Eigen::Vector3d::UnitZ()).normalized();
            for (std::size_t j = 0; j < s.size(); ++j) {
                const Eigen::Vector3d aj = (t[j].linear() * Eigen::Vector3d::UnitZ()).normalized();
                if ((aj - a).norm() > 1e-9) refuse(j == 0 ? 0 : (j - 1) / 2, "a face turns");
                c.push_back(t[j] * s[j]->center);
                r.push_back(s[j]->radius);
                half.push_back(s[j]->length / 2);
            }
            const Eigen::Vector3d u = a.unitOrthogonal(), v = a.cross(u);
            const auto offsets = [&](const Eigen::Vector3d& n, double sign, bool slab) {
                std::vector<double> o;
                for (std::size_t j = 0; j < c.size(); ++j)
                    o.push_back(-sign * n.dot(c[j]) - (slab ? half[j] : 0.0));
                return o;
            };
            const Set across = sqrt(pow(flat(u, offsets(u, 1, false), false), 2) +
                                    pow(flat(v, offsets(v, 1, false), false), 2)) -
                               affine(r);
            const std::vector<Set> parts{across, flat(a, offsets(a, 1, true), true),
                                         flat(-a, offsets(a, -1, true), true)};
            return Set::intersect(parts);
        }
        case Shape::Kind::Union:
        case Shape::Kind::Intersection:
        case Shape::Kind::Difference: {
            std::vector<Set> parts;
            for (std::size_t i = 0; i < s0.children.size(); ++i)
                parts.push_back(build(childAt(s, i), t));
            if (s0.kind == Shape::Kind::Difference) return difference(parts[0], parts[1]);
            return s0.kind == Shape::Kind::Union ? Set::unite(parts) : Set::intersect(parts);
        }
        case Shape::Kind::Transform: {
            std::vector<Eigen::Isometry3d> inner;
            for (std::size_t j = 0; j < s.size(); ++j)
                inner.push_back(t[j] * s[j]->transform());
            return build(childAt(s, 0), inner);
        }
        }
        return Set::none();
    }

  private:
    [[noreturn]] void refuse(std::size_t k, const std::string& why) const {
        throw DesignSetError(what_ + ": its set does not move affinely with param." +
                             scene_.parameters[k].name + " (" + why +
                             "); the omnimodel methods map parameters that move faces without "
                             "turning them. Fix the parameter (cspace map --fix)");
    }

    static std::vector<const Shape*> childAt(const std::vector<const Shape*>& s, std::size_t i) {
        std::vector<const Shape*> c;
        for (const Shape* x : s)
            c.push_back(&x->children[i]);
        return c;
    }

    static std::vector<double> component(const std::vector<Eigen::Vector3d>& v, int k) {
        std::vector<double> out;
        for (const auto& x : v)
            out.push_back(x[k]);
        return out;
    }

    /// Per parameter, the rate at which a number taken at each design moves (exact: the file is
    /// affine in the parameters); refuses a number that does not move on a straight line.
    std::vector<double> rates(const std::vector<double>& v) const {
        std::vector<double> r(params_.size(), 0.0);
        for (std::size_t k = 0; k < params_.size(); ++k) {
            const Parameter& p = scene_.parameters[k];
            const double lo = v[1 + 2 * k], hi = v[2 + 2 * k];
            r[k] = (hi - lo) / (p.hi - p.lo);
            if (std::abs(lo + (p.value - p.lo) * r[k] - v[0]) > tol_)
                refuse(k, "a number of its shape does not move linearly");
        }
        return r;
    }

    /// v0 + Σ r_k (p_k − value_k) as an expression.
    Set affine(const std::vector<double>& v) const {
        const std::vector<double> r = rates(v);
        double c = v[0];
        std::optional<Set> m;
        for (std::size_t k = 0; k < r.size(); ++k) {
            if (r[k] == 0) continue;
            c -= r[k] * scene_.parameters[k].value;
            const Set term = Set::constant(r[k]) * Set::var(params_[k]);
            m = m ? *m + term : term;
        }
        return m ? Set::constant(c) + *m : Set::constant(c);
    }

    /// The halfspace n·p + d ≤ 0 (n of unit length), d taken at each design. Where only its sign
    /// matters (`signOnly`) one flat over the parameter dimensions too (renormalised: a positive
    /// multiple of the potential); else the flat plus Σ rate·param, the potential itself.
    Set flat(const Eigen::Vector3d& n, const std::vector<double>& d, bool signOnly) const {
        std::vector<FlatTerm> terms;
        for (int k = 0; k < dims_; ++k)
            if (n[k] != 0) terms.push_back({axes_[k], n[k]});
        const std::vector<double> r = rates(d);
        double c = d[0];
        for (std::size_t k = 0; k < r.size(); ++k)
            c -= r[k] * scene_.parameters[k].value;
        std::optional<Set> m;
        for (std::size_t k = 0; k < r.size(); ++k) {
            if (r[k] == 0) continue;
            if (signOnly) {
                terms.push_back({params_[k], r[k]});
                continue;
            }
            const Set term = Set::constant(r[k]) * Set::var(params_[k]);
            m = m ? *m + term : term;
        }
        const Set f = Set::flat(std::move(terms), c);
        return m ? f + *m : f;
    }

    /// The intersection of the design's halfspaces, each matched by its normal to one of every
    /// other design (a normal without a match: a face turns).
    Set polytope(const std::vector<std::vector<Halfspace>>& designs) const {
        std::vector<Set> flats;
        for (const Halfspace& h0 : designs[0]) {
            const double len = h0.normal.norm();
            const Eigen::Vector3d n = h0.normal / len;
            std::vector<double> d{h0.offset / len};
            for (std::size_t j = 1; j < designs.size(); ++j) {
                std::optional<double> found;
                for (const Halfspace& h : designs[j]) {
                    const double l = h.normal.norm();
                    if ((h.normal / l - n).norm() <= 1e-9) found = h.offset / l;
                }
                if (!found) refuse((j - 1) / 2, "a face turns");
                if (designs[j].size() != designs[0].size())
                    refuse((j - 1) / 2, "a piece gains or loses a face");
                d.push_back(*found);
            }
            flats.push_back(flat(n, d, true));
        }
        return Set::intersect(flats);
    }

    Set hull(const std::vector<std::vector<Eigen::Vector3d>>& points,
             const std::vector<Eigen::Isometry3d>& t) const {
        std::vector<std::vector<Halfspace>> designs;
        for (std::size_t j = 0; j < points.size(); ++j) {
            std::vector<Eigen::Vector3d> moved;
            for (const auto& p : points[j])
                moved.push_back(t[j] * p);
            designs.push_back(hullPiece(moved, dims_).halfspaces);
        }
        return polytope(designs);
    }

    const Scene& scene_;
    std::string what_;
    double tol_;
    int dims_;
    std::array<Dimension, 3> axes_;
    std::vector<Dimension> params_;
};

} // namespace

Set liftOverParameters(const Scene& scene, const DesignRange& range,
                       const std::function<Shape(const Scene&)>& shapeOf, const std::string& what) {
    std::vector<Shape> shapes{shapeOf(scene)};
    for (std::size_t k = 0; k < scene.parameters.size(); ++k) {
        shapes.push_back(shapeOf(range.lo[k]));
        shapes.push_back(shapeOf(range.hi[k]));
    }
    std::vector<const Shape*> s;
    for (const Shape& x : shapes)
        s.push_back(&x);
    return Lifter(scene, what)
        .build(s, std::vector<Eigen::Isometry3d>(s.size(), Eigen::Isometry3d::Identity()));
}

} // namespace orienteer::mapmakers
