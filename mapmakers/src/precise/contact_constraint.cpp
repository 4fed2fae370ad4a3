#include "orienteer/mapmakers/precise/contact_constraint.hpp"

#include "contact_terms.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace orienteer::mapmakers {

using kernel::Set;
using trig::Algebra;
using trig::Expr;
using trig::faceVertexExpr;
using trig::inverted;
using trig::reduceMin;
using trig::typeCAxis;
using trig::uniteExprs;

NomadMotion::NomadMotion(int dims, std::vector<Dof> dofs) : dims_(dims), dofs_(std::move(dofs)) {
    if (dims_ != 2 && dims_ != 3) throw std::invalid_argument("NomadMotion: dims must be 2 or 3");
    for (std::size_t i = 0; i < dofs_.size(); ++i) {
        dimensions_.push_back(kernel::Dimension::named(dofs_[i].fullName));
        if (dofs_[i].type == DofType::Rotate) rotations_.push_back(i);
    }
}

double NomadMotion::maxTranslation() const {
    double s = 0;
    for (const Dof& d : dofs_)
        if (d.type == DofType::Translate) s += std::max(std::abs(d.lo), std::abs(d.hi));
    return s;
}

RelativeMotion NomadMotion::relative() const {
    return RelativeMotion{dims_, PoseChain::nomad(dofs_), {}, {}, {}};
}

ContactCounts& ContactCounts::operator+=(const ContactCounts& o) {
    typeA += o.typeA;
    typeB += o.typeB;
    typeC += o.typeC;
    parallelDropped += o.parallelDropped;
    return *this;
}

namespace trig {

Expr faceVertexExpr(const Algebra& a, const Halfspace& face, const Eigen::Vector3d& v) {
    Expr e(a.transDims());
    for (int i = 0; i < 3; ++i)
        e.add(a.t(i), face.normal[i]);
    e.addConstant(dot(face.normal, rotate(a.r(), v)));
    e.addConstant(Poly{{0, face.offset}});
    e.clean();
    return e;
}

Expr faceVertexExpr(const Algebra& a, const Halfspace& face, const Eigen::Vector3d& v,
                    const std::vector<double>& offsetRates,
                    const std::vector<Eigen::Vector3d>& vertexRates) {
    Expr e = faceVertexExpr(a, face, v);
    for (std::size_t k = 0; k < a.parameterCount(); ++k) {
        Poly rate = dot(face.normal, rotate(a.r(), vertexRates[k]));
        rate[0] += offsetRates[k];
        e.addProduct(rate, a.parameterShift(k), 1.0);
    }
    e.clean();
    return e;
}

} // namespace trig

namespace {

// Set's booleans absorb non-zero constants (membership is kept, the value is not); these keep
// the value, which the arithmetic of Type C terms and the contact tolerance rely on.
Set exactBoolean(std::span<const Set> sets, bool isUnion) {
    std::vector<Set> varying;
    bool haveConstant = false;
    double c = 0;
    for (const Set& x : sets) {
        if (!x.isConstant()) {
            varying.push_back(x);
            continue;
        }
        const double v = x.node()->value();
        c = !haveConstant ? v : isUnion ? std::min(c, v) : std::max(c, v);
        haveConstant = true;
    }
    if (varying.empty())
        return haveConstant ? Set::constant(c) : (isUnion ? Set::none() : Set::all());
    Set m = isUnion ? Set::unite(varying) : Set::intersect(varying);
    if (!haveConstant) return m;
    // min/max(m, k) = min/max(m − k, 0) + k: the booleans keep a zero-constant operand as a real
    // min/max node, so values are kept (to rounding) and interval pruning can still decide the
    // node. (The form 0.5·(m + k ± |m − k|) kept values too, but interval arithmetic loses the
    // tie between m and |m − k|, so no box was ever small enough to prune above it.)
    const Set zero = Set::constant(0.0);
    const Set shifted = c == 0 ? m : m - Set::constant(c);
    const Set bounded = isUnion ? (shifted | zero) : (shifted & zero);
    return c == 0 ? bounded : bounded + Set::constant(c);
}

} // namespace

Set exactUnion(std::span<const Set> sets) {
    return exactBoolean(sets, true);
}
Set exactIntersection(std::span<const Set> sets) {
    return exactBoolean(sets, false);
}

Set typeAConstraint(const Halfspace& face, const Eigen::Vector3d& w, const NomadMotion& motion) {
    // (R a)·(w − t) + b = a·(Rᵀ w − Rᵀ t) + b: the fixed vertex w posed by the inverse motion
    // against the moving face (the thesis's change of perspective).
    const Algebra inverse(inverted(motion.relative()));
    return faceVertexExpr(inverse, face, w).emit(inverse);
}

Set typeBConstraint(const Halfspace& face, const Eigen::Vector3d& v, const NomadMotion& motion) {
    const Algebra a(motion.relative());
    return faceVertexExpr(a, face, v).emit(a);
}

struct PairObstacleBuilder::Algebras {
    explicit Algebras(const RelativeMotion& m) : dims(m.dims), forward(m), inverse(inverted(m)) {}
    int dims;
    Algebra forward, inverse;
};

PairObstacleBuilder::PairObstacleBuilder(const RelativeMotion& motion, ContactOptions options)
    : algebras_(std::make_unique<Algebras>(motion)), options_(options) {}
PairObstacleBuilder::~PairObstacleBuilder() = default;

Set PairObstacleBuilder::obstacle(const ConvexPiece& fixed, const ConvexPiece& moving,
                                  ContactCounts* counts) const {
    std::vector<Set> all;
    halfspaces(fixed, moving, counts, [&all](Set h) { all.push_back(std::move(h)); });
    return exactIntersection(all);
}

void PairObstacleBuilder::halfspaces(const ConvexPiece& fixed, const ConvexPiece& moving,
                                     ContactCounts* counts,
                                     const std::function<void(Set)>& each) const {
    if (fixed.isBall || moving.isBall)
        throw std::invalid_argument(
            "convexPairObstacle: curved pieces have no contact constraints");
    if (fixed.vertices.empty() || moving.vertices.empty())
        throw std::invalid_argument("convexPairObstacle: pieces must be bounded polytopes");
    ContactCounts local;
    const Algebra& forward = algebras_->forward;
    const Algebra& inverse = algebras_->inverse;

    // Type A: each moving face, union over fixed vertices (§6.4.1, §6.4.3), written in the
    // moving body's frame with the fixed body posed by the inverse motion.
    const bool designed = forward.parameterCount() > 0;
    for (std::size_t f = 0; f < moving.halfspaces.size(); ++f) {
        const Halfspace& face = moving.halfspaces[f];
        std::vector<Expr> terms;
        for (std::size_t i = 0; i < fixed.vertices.size(); ++i)
            terms.push_back(designed ? faceVertexExpr(inverse, face, fixed.vertices[i],
                                                      moving.offsetRates[f], fixed.vertexRates[i])
                                     : faceVertexExpr(inverse, face, fixed.vertices[i]));
        local.typeA += terms.size();
        each(uniteExprs(reduceMin(std::move(terms)), inverse));
    }
    // Type B: each fixed face, union over moving vertices (§6.4.2, §6.4.3).
    for (std::size_t f = 0; f < fixed.halfspaces.size(); ++f) {
        const Halfspace& face = fixed.halfspaces[f];
        std::vector<Expr> terms;
        for (std::size_t i = 0; i < moving.vertices.size(); ++i)
            terms.push_back(designed ? faceVertexExpr(forward, face, moving.vertices[i],
                                                      fixed.offsetRates[f], moving.vertexRates[i])
                                     : faceVertexExpr(forward, face, moving.vertices[i]));
        local.typeB += terms.size();
        each(uniteExprs(reduceMin(std::move(terms)), forward));
    }

    // Type C: edge-direction pairs (§6.6), 3-D only.
    if (algebras_->dims == 3)
        for (const auto& e : edgeDirections(moving))
            for (const auto& o : edgeDirections(fixed)) {
                auto axis = typeCAxis(e, o, fixed, moving, forward, options_);
                if (!axis) {
                    ++local.parallelDropped;
                    continue;
                }
                ++local.typeC;
                each(std::move(*axis));
            }
    if (counts) *counts += local;
}

Set PairObstacleBuilder::separationGuard(const Eigen::Vector3d& fixedCentre, double fixedRadius,
                                         const Eigen::Vector3d& movingCentre,
                                         double movingRadius) const {
    const Algebra& forward = algebras_->forward;
    std::vector<Set> squares;
    for (int i = 0; i < algebras_->dims; ++i) {
        // i-th coordinate of T + R c_m − c_f, in the fixed frame.
        Expr e = forward.t(i);
        for (int j = 0; j < 3; ++j)
            if (movingCentre[j] != 0) e.addConstant(forward.r()[i][j], movingCentre[j]);
        e.setConstant(e.constant() - fixedCentre[i]);
        e.clean();
        squares.push_back(pow(e.emit(forward), 2));
    }
    Set norm2 = squares[0];
    for (std::size_t i = 1; i < squares.size(); ++i)
        norm2 = norm2 + squares[i];
    const double radii = fixedRadius + movingRadius;
    return sqrt(norm2) - Set::constant(radii + radii / 20);
}

Set convexPairObstacle(const ConvexPiece& fixed, const ConvexPiece& moving,
                       const RelativeMotion& motion, const ContactOptions& options,
                       ContactCounts* counts) {
    return PairObstacleBuilder(motion, options).obstacle(fixed, moving, counts);
}

Set convexPairObstacle(const ConvexPiece& obstacle, const ConvexPiece& nomad,
                       const NomadMotion& motion, const ContactOptions& options,
                       ContactCounts* counts) {
    return convexPairObstacle(obstacle, nomad, motion.relative(), options, counts);
}

} // namespace orienteer::mapmakers
