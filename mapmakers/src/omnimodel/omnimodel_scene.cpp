// Scene → omnimodel (thesis §5.3, ch. 8 frame chain) and the `cspace map` hook for the
// omnimodel methods. Kept apart from omnimodel.cpp so hand-built omnimodels need no scene code.
#include "design_sets.hpp"
#include "orienteer/mapmakers/omnimodel/omnimodel.hpp"
#include "orienteer/mapmakers/omnimodel/projection.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include "orienteer/mapmakers/scene/body_sets.hpp"
#include "orienteer/mapmakers/scene/pose.hpp"

#include "orienteer/kernel/slice.hpp"
#include "orienteer/kernel/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

namespace orienteer::mapmakers {

namespace {

using kernel::Dimension;
using kernel::Set;

std::array<Dimension, 3> worldAxes() {
    const FrameDims w = FrameDims::world();
    return w.axes;
}

/// The body rotated about the origin by R_axis(q[angle]).
Set rotateBy(const Set& s, int dims, Axis axis, Dimension angle) {
    const auto xyz = worldAxes();
    if (dims == 2) {
        if (axis != Axis::Z) throw std::invalid_argument("2-D rotation must be about z");
        return kernel::sweepRotatePlane(s, xyz[0], xyz[1], angle);
    }
    return kernel::sweepRotateAxes(s, xyz, {kernel::AxisRotation<Dimension>{axis, angle}});
}

/// The body under the linear map p ↦ M p, M a rotation: S(p) = B(Mᵀ p), every world coordinate
/// replaced by its affine expression (a flat stays linear in the coordinates).
Set rotateFixed(const Set& s, int dims, const Eigen::Matrix3d& m) {
    if (m.isIdentity(0)) return s;
    const auto xyz = worldAxes();
    std::vector<std::pair<Dimension, Set>> subs;
    for (int i = 0; i < dims; ++i) {
        std::optional<Set> e;
        for (int j = 0; j < dims; ++j)
            if (m(j, i) != 0) {
                const Set term = Set::constant(m(j, i)) * Set::var(xyz[j]);
                e = e ? *e + term : term;
            }
        subs.emplace_back(xyz[i], e ? *e : Set::constant(0));
    }
    return kernel::substitute(s, subs);
}

/// The body turned by q about the unit vector a through the origin: S(p, q) = B(R(q)ᵀ p) with
/// R(q)ᵀ = R(−q) = (I + K²) − cos q K² − sin q K (Rodrigues, K the cross-product matrix of a).
Set rotateAboutVector(const Set& s, const Eigen::Vector3d& a, Dimension angle) {
    const auto xyz = worldAxes();
    Eigen::Matrix3d k;
    k << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    const Eigen::Matrix3d k2 = k * k, fixed = Eigen::Matrix3d::Identity() + k2;
    const Set c = cos(Set::var(angle)), sn = sin(Set::var(angle));
    std::vector<std::pair<Dimension, Set>> subs;
    for (int i = 0; i < 3; ++i) {
        std::optional<Set> e;
        for (int j = 0; j < 3; ++j) {
            std::optional<Set> coef;
            auto add = [&](const Set& t) { coef = coef ? *coef + t : t; };
            if (fixed(i, j) != 0) add(Set::constant(fixed(i, j)));
            if (k2(i, j) != 0) add(Set::constant(-k2(i, j)) * c);
            if (k(i, j) != 0) add(Set::constant(-k(i, j)) * sn);
            if (!coef) continue;
            const Set term = *coef * Set::var(xyz[j]);
            e = e ? *e + term : term;
        }
        subs.emplace_back(xyz[i], e ? *e : Set::constant(0));
    }
    return kernel::substitute(s, subs);
}

/// The body moved by q along the vector a: S(p, q) = B(p − q a).
Set translateAlong(const Set& s, int dims, const Eigen::Vector3d& a, Dimension q) {
    const auto xyz = worldAxes();
    std::vector<std::pair<Dimension, Set>> subs;
    for (int k = 0; k < dims; ++k)
        if (a[k] != 0)
            subs.emplace_back(xyz[k], Set::var(xyz[k]) - Set::constant(a[k]) * Set::var(q));
    return kernel::substitute(s, subs);
}

/// The body moved by the fixed vector v: S(p) = B(p − v).
Set translateFixed(const Set& s, int dims, const Eigen::Vector3d& v) {
    const auto xyz = worldAxes();
    std::vector<std::pair<Dimension, Set>> subs;
    for (int k = 0; k < dims; ++k)
        if (v[k] != 0.0) subs.emplace_back(xyz[k], Set::var(xyz[k]) - Set::constant(v[k]));
    return subs.empty() ? s : kernel::substitute(s, subs);
}

/// Radius of the smallest origin-centred ball holding the body's bounding box.
double boundingRadius(const Shape& shape, int dims) {
    const Eigen::AlignedBox3d b = shape.bounds(dims);
    double r = 0;
    if (b.isEmpty()) return r; // a link without geometry (URDF)
    for (int c = 0; c < 8; ++c) {
        Eigen::Vector3d p;
        for (int k = 0; k < 3; ++k)
            p[k] = (c >> k) & 1 ? b.max()[k] : b.min()[k];
        if (dims == 2) p.z() = 0;
        r = std::max(r, p.norm());
    }
    return r;
}

/// A world box that contains the body at every configuration of its DOF ranges.
Eigen::AlignedBox3d reach(const Scene& scene, const MovingRef& ref) {
    const int dims = scene.dims;
    Eigen::AlignedBox3d out;
    if (ref.owner == MovingRef::Owner::Nomad) {
        const Nomad& n = scene.nomads[ref.body];
        Eigen::Vector3d tlo = Eigen::Vector3d::Zero(), thi = Eigen::Vector3d::Zero();
        bool rotates = false;
        double pivotReach = 0; // |c + R (p − c)| ≤ |p| + 2 |c| for each pivot c
        for (const Dof& d : n.dofs) {
            if (d.type == DofType::Rotate) {
                rotates = true;
                pivotReach += 2 * d.pivot.norm();
                continue;
            }
            const int k = static_cast<int>(d.axis);
            tlo[k] += d.lo;
            thi[k] += d.hi;
        }
        Eigen::Vector3d blo, bhi;
        if (rotates) {
            const double r = boundingRadius(n.shape, dims) + pivotReach;
            blo = Eigen::Vector3d::Constant(-r);
            bhi = Eigen::Vector3d::Constant(r);
        } else {
            const Eigen::AlignedBox3d b = n.shape.bounds(dims);
            blo = b.min();
            bhi = b.max();
        }
        out = Eigen::AlignedBox3d(tlo + blo, thi + bhi);
    } else {
        const Manipulator& arm = scene.manipulators[ref.body];
        double r = boundingRadius(arm.links[ref.link].shape, dims);
        for (std::size_t j = 0; j <= ref.link; ++j) {
            const Link& l = arm.links[j];
            if (j < ref.link) r += l.next.norm();
            r += l.originTranslate.norm();
            if (l.joint.type == JointType::Prismatic)
                r += std::max(std::abs(l.joint.lo), std::abs(l.joint.hi));
        }
        out = Eigen::AlignedBox3d(arm.base - Eigen::Vector3d::Constant(r),
                                  arm.base + Eigen::Vector3d::Constant(r));
    }
    if (dims == 2) {
        out.min().z() = 0;
        out.max().z() = 0;
    }
    return out;
}

/// A planar link in one rewrite (thesis ch. 8 frame chain in closed form): frame i has angle
/// φ_i = Σ revolute q_j (j ≤ i) and origin o_i = base + Σ R(φ_(j-1)) (next_(j-1) or the
/// prismatic offset q_j e_axis), so the link set is B(R(−φ_i)(p − o_i)). The same set as
/// rotating and translating link by link; its interval evaluation wraps the workspace box once
/// instead of once per joint (nested interval rotations widen a box by up to √2 each, which
/// left every C-cell of a six-link arm undecided). Over-estimation only costs contact.
Set planarLinkSweep(const Set& body, const Manipulator& arm, std::size_t link) {
    const auto xyz = worldAxes();
    std::optional<Set> phi, c, s; // no rotation yet: the identity
    Set ox = Set::constant(arm.base.x()), oy = Set::constant(arm.base.y());
    const auto addRotated = [&](const Set& vx, const Set& vy) {
        if (phi) {
            ox = ox + (*c * vx - *s * vy);
            oy = oy + (*s * vx + *c * vy);
        } else {
            ox = ox + vx;
            oy = oy + vy;
        }
    };
    for (std::size_t j = 0; j <= link; ++j) {
        const Link& l = arm.links[j];
        const auto turn = [&](const Set& by) {
            phi = phi ? *phi + by : by;
            c = cos(*phi);
            s = sin(*phi);
        };
        if (j > 0) {
            const Eigen::Vector3d& n = arm.links[j - 1].next;
            addRotated(Set::constant(n.x()), Set::constant(n.y()));
        }
        // The origin O_j: its translation, then its constant turn (about z only in 2-D).
        const Eigen::Vector3d& o = l.originTranslate;
        if (o.x() != 0 || o.y() != 0) addRotated(Set::constant(o.x()), Set::constant(o.y()));
        double alpha = 0;
        for (const auto& step : l.originRotate) {
            if (step.axis != Axis::Z) throw std::invalid_argument("2-D rotation must be about z");
            alpha += step.angle;
        }
        if (alpha != 0) turn(Set::constant(alpha));
        if (l.joint.type == JointType::Fixed) continue;
        const Set q = Set::var(Dimension::named(arm.name + "." + l.name));
        if (l.joint.type == JointType::Revolute) {
            if (l.joint.axis != Eigen::Vector3d::UnitZ())
                throw std::invalid_argument("2-D rotation must be about z");
            turn(q);
        } else {
            const Eigen::Vector3d& a = l.joint.axis;
            if (a.z() != 0)
                throw std::invalid_argument("2-D prismatic joint " + arm.name + "." + l.name +
                                            " must slide in the xy plane");
            addRotated(Set::constant(a.x()) * q, Set::constant(a.y()) * q);
        }
    }
    const Set dx = Set::var(xyz[0]) - ox, dy = Set::var(xyz[1]) - oy;
    if (!phi) return kernel::substitute(body, {{xyz[0], dx}, {xyz[1], dy}});
    return kernel::substitute(body, {{xyz[0], *c * dx + *s * dy}, {xyz[1], *c * dy - *s * dx}});
}

/// Whether the closed form is the tighter one for this link: two or more revolute joints on
/// its chain and no prismatic one (one rotation, or a slide between rotations, keeps the nested
/// sweep's exact R(q)ᵀR(q) = I for the offsets, which the closed form multiplies by interval
/// cos² + sin²; measured on prismatic_arm.json: 95 % contact closed, 76 % nested at depth 4).
bool closedFormIsTighter(const Manipulator& arm, std::size_t link) {
    std::size_t revolute = 0;
    for (std::size_t j = 0; j <= link; ++j) {
        if (arm.links[j].joint.type == JointType::Prismatic) return false;
        ++revolute;
    }
    return revolute >= 2;
}

/// The body set `s` (over the world axes, and maybe the parameter dimensions) swept by the
/// DOFs of `ref`.
Set sweepBody(const Scene& scene, const MovingRef& ref, Set s) {
    const int dims = scene.dims;
    const auto xyz = worldAxes();
    if (ref.owner == MovingRef::Owner::Nomad) {
        const Nomad& n = scene.nomads[ref.body];
        // R = R_1 ... R_k: sweeping by R_k first, then R_(k-1), ..., gives B(R_kᵀ ... R_1ᵀ p).
        // A pivot c turns the body by Trans(c) R Trans(−c) (docs/scene-format.md "Pivots").
        for (auto it = n.dofs.rbegin(); it != n.dofs.rend(); ++it) {
            if (it->type != DofType::Rotate) continue;
            const bool pivoted = !it->pivot.isZero();
            if (pivoted) s = translateFixed(s, dims, -it->pivot);
            s = rotateBy(s, dims, it->axis, Dimension::named(it->fullName));
            if (pivoted) s = translateFixed(s, dims, it->pivot);
        }
        for (const Dof& d : n.dofs)
            if (d.type == DofType::Translate)
                s = kernel::sweepTranslate(s, xyz[static_cast<int>(d.axis)],
                                           Dimension::named(d.fullName));
        return s;
    }
    const Manipulator& arm = scene.manipulators[ref.body];
    if (dims == 2 && closedFormIsTighter(arm, ref.link)) return planarLinkSweep(s, arm, ref.link);
    // F_i = Trans(base) O_0 J_0 Trans(next_0) O_1 J_1 ... Trans(next_(i-1)) O_i J_i, applied
    // innermost first; O_j = Trans(t_j) R_j turns before it translates.
    for (std::size_t j = ref.link + 1; j-- > 0;) {
        const Link& l = arm.links[j];
        const Dimension q = Dimension::named(arm.name + "." + l.name);
        const auto coordinate = l.joint.coordinateAxis();
        if (l.joint.type == JointType::Revolute)
            s = coordinate ? rotateBy(s, dims, *coordinate, q)
                           : rotateAboutVector(s, l.joint.axis, q);
        else if (l.joint.type == JointType::Prismatic)
            s = coordinate ? kernel::sweepTranslate(s, xyz[static_cast<int>(*coordinate)], q)
                           : translateAlong(s, dims, l.joint.axis, q);
        s = rotateFixed(s, dims, l.originRotation());
        s = translateFixed(s, dims, l.originTranslate);
        s = translateFixed(s, dims, j > 0 ? Eigen::Vector3d(arm.links[j - 1].next) : arm.base);
    }
    return s;
}

} // namespace

Set sweptMovingSet(const Scene& scene, const MovingRef& ref) {
    return sweepBody(scene, ref, movingSet(scene, ref, FrameDims::world()));
}

Omnimodel Omnimodel::fromScene(const Scene& scene) {
    // docs/scene-format.md "Design parameters": each body's set is lifted over the parameter
    // dimensions (design_sets.hpp) before it is swept, so a C-box's parameter intervals bound
    // every design they hold; the parameters are divided like DOFs.
    const DesignRange range = designRange(scene);
    const int dims = scene.dims;
    const auto xyz = worldAxes();
    std::vector<Dimension> ws(xyz.begin(), xyz.begin() + dims);

    const std::vector<MovingRef> moving = scene.movingBodies();
    std::vector<Set> swept;
    swept.reserve(moving.size());
    const bool design = !scene.parameters.empty();
    for (const MovingRef& m : moving) {
        const Set body = design
                             ? liftOverParameters(
                                   scene, range, [&](const Scene& d) { return d.movingShape(m); },
                                   scene.movingName(m))
                             : movingSet(scene, m, FrameDims::world());
        swept.push_back(sweepBody(scene, m, body));
    }
    std::vector<Set> obstacles;
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        obstacles.push_back(design ? liftOverParameters(
                                         scene, range,
                                         [&](const Scene& d) { return clippedObstacle(d, i); },
                                         "obstacle " + scene.obstacles[i].name)
                                   : obstacleSet(scene, i, FrameDims::world()));

    Eigen::AlignedBox3d wsBox(scene.boxLo, scene.boxHi);
    std::vector<Set> pieces;
    for (const CollisionPair& pair : collisionPairs(scene)) {
        if (pair.bIsObstacle) {
            pieces.push_back(swept[pair.a] & obstacles[pair.b]);
        } else {
            pieces.push_back(swept[pair.a] & swept[pair.b]);
            wsBox.extend(reach(scene, moving[pair.a]));
            wsBox.extend(reach(scene, moving[pair.b]));
        }
    }

    kernel::Box box;
    for (int k = 0; k < dims; ++k)
        box.set(ws[k], kernel::Interval(wsBox.min()[k], wsBox.max()[k]));
    std::vector<OmniDof> dofs;
    for (const Dof& d : scene.dofs)
        dofs.push_back(
            OmniDof{d.fullName, Dimension::named(d.fullName), d.type, d.lo, d.hi, wraps(d)});
    return Omnimodel(std::move(ws), std::move(box), std::move(dofs), Set::unite(pieces));
}

std::unique_ptr<CellTree> buildOmnimodelMap(const Scene& scene, std::string_view method,
                                            ProjectionOptions options) {
    const auto m = projectionMethodFromName(method);
    if (!m)
        throw std::invalid_argument("unknown omnimodel method '" + std::string(method) +
                                    "' (expected one of collDetPoint, collDetBox, collDetBSD, "
                                    "isotropicBSD, L-collDetBSD)");
    options.method = *m;
    return project(Omnimodel::fromScene(scene), options);
}

} // namespace orienteer::mapmakers
