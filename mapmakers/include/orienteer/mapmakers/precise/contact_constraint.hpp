#pragma once
// Contact constraints of thesis §6.2–6.6: the C-space obstacle that one convex obstacle piece
// causes to one convex nomad piece, as a kernel set over the nomad's DOF dimensions.
//
// View used throughout (it is the thesis's "union over the other body's vertices, intersected
// over halfspaces" read as a separating-axis test): for a fixed orientation the C-space obstacle
// is the Minkowski sum M = O ⊕ (−R N), and for any direction u the halfspace
//     u·t − h_M(u) ≤ 0,   h_M(u) = max_k u·w_k + max_j (−u·R v_j)
// contains M. Its potential is min over vertices, i.e. a union of halfspaces through vertices:
//   Type A (nomad face a·p + b ≤ 0, §6.4.1, helicoids):  min_k (R a)·(w_k − t) + b
//   Type B (obstacle face c·p + d ≤ 0, §6.4.2, sinusoids): min_j c·(t + R v_j) + d
//   Type C (edge directions e of N, o of O, §6.6, 3-D only): u = (R e) × o, both signs,
//          u·t + min_k (−u·w_k) + min_j (u·R v_j), divided by |u| (so every term is a signed
//          distance), with the expanded cross-product identities u·R v = o·R(v × e) and
//          u·w = (o × w)·R e keeping every term linear in the entries of R.
// The C-space obstacle is the max (intersection) of all these terms: since the directions
// include every facet normal of M, potential < 0 ⇔ the interiors overlap, and for overlapping
// bodies the potential is minus the penetration depth. Every term is a valid supporting
// halfspace for every orientation, so no applicability condition is needed for bounded pieces
// (Table 6.6 "B"); unbounded pieces need them (applicability_cone.hpp).
//
// Degenerate Type C axes: an edge pair parallel for every orientation (|u| ≡ 0, e.g. vertical
// edges of boxes rotating about z) would add a 0 term to the max and make the obstacle empty; such
// pairs are dropped. A pair that is parallel only at some orientations is neutralised near them:
// for |u| < ε the term is pushed below any real separation (it is only ever lowered, so the max
// stays a lower bound of the true separation), which moves the surface by at most ε × body size
// within ε radians of those orientations.
//
// Any rigid relative motion (RelativeMotion: a PoseChain) works the same way: the moving piece is
// posed by p ↦ T + R p in the fixed piece's frame, with R and T trigonometric polynomials in the
// chain's angles. Type A terms are written in the moving piece's frame (the fixed vertex posed by
// the inverse motion, thesis's "change of perspective"), Type B and C in the fixed one's.
//
// Pose (docs/scene-format.md "Nomads and their DOFs"): p_world = t + R p_body, t = Σ q_i e_axis(i)
// over translate DOFs, R = R_1(q_1) … R_k(q_k) over rotate DOFs in listed order. DOFs a nomad lacks
// are absent dimensions: translations 0, rotations identity — so a nomad with fewer DOFs gets the
// full map sliced at those values.
#include "orienteer/mapmakers/scene/convex_pieces.hpp"
#include "orienteer/mapmakers/scene/pose_chain.hpp"
#include "orienteer/mapmakers/scene/scene.hpp"

#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/set.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace orienteer::mapmakers {

/// The pose of a moving piece in the frame of a fixed one (pose_chain.hpp), in a 2-D or 3-D
/// workspace.
struct RelativeMotion {
    int dims = 2;
    PoseChain chain;
    /// Design parameters (docs/scene-format.md "Design parameters", thesis §9.7): their map
    /// dimensions and the values p0 the pieces were taken at. A piece's vertices and face
    /// offsets move as v(p) = v + Σ (p_k − p0_k) ConvexPiece::vertexRates[k][i]; the contact
    /// terms then hold p_k affinely beside the translations (Algebra's "translation" dims).
    std::vector<kernel::Dimension> parameters;
    std::vector<double> parameterBase;
    /// Per parameter, the largest |p_k − p0_k| over its range: bounds how far a vertex moves
    /// (the Type C terms' neutralising penalty must cover every design).
    std::vector<double> parameterReach;
};

/// A nomad's DOFs as kernel dimensions (Dimension::named(dof.fullName)).
class NomadMotion {
  public:
    NomadMotion(int dims, std::vector<Dof> dofs);
    int dims() const { return dims_; }
    const std::vector<Dof>& dofs() const { return dofs_; }
    kernel::Dimension dimension(std::size_t dof) const { return dimensions_[dof]; }
    std::size_t rotationCount() const { return rotations_.size(); }
    /// Indices into dofs() of the rotate DOFs, in listed order (the order of R's factors).
    const std::vector<std::size_t>& rotations() const { return rotations_; }
    /// Largest |t| over the DOF ranges.
    double maxTranslation() const;
    /// The nomad's pose (docs/scene-format.md "Nomads and their DOFs") as a motion relative to the
    /// world.
    RelativeMotion relative() const;

  private:
    int dims_;
    std::vector<Dof> dofs_;
    std::vector<kernel::Dimension> dimensions_;
    std::vector<std::size_t> rotations_;
};

struct ContactOptions {
    /// sin of the angle between a nomad and an obstacle edge below which their Type C axis is
    /// neutralised (see the header comment).
    double parallelEpsilon = 1e-6;
};

/// What a construction produced (for `cspace info` and the Table 6.1–6.4 checks).
struct ContactCounts {
    std::size_t typeA = 0;           ///< nomad face × obstacle vertex terms
    std::size_t typeB = 0;           ///< obstacle face × nomad vertex terms
    std::size_t typeC = 0;           ///< edge-direction pairs kept (each gives two signed axes)
    std::size_t parallelDropped = 0; ///< edge-direction pairs parallel for every orientation
    ContactCounts& operator+=(const ContactCounts& o);
};

/// Union (min) and intersection (max) that keep the potential value when some operands are
/// constants: kernel::Set's booleans absorb non-zero constants, which keeps membership only.
kernel::Set exactUnion(std::span<const kernel::Set> sets);
kernel::Set exactIntersection(std::span<const kernel::Set> sets);

/// Type A constraint (§6.4.1): nomad face `face` (body frame) against obstacle vertex `w`.
/// Potential (R a)·(w − t) + b: negative where w is inside the posed face's halfspace.
kernel::Set typeAConstraint(const Halfspace& face, const Eigen::Vector3d& w,
                            const NomadMotion& motion);
/// Type B constraint (§6.4.2, eq. 6.4): obstacle face `face` against nomad vertex `v` (body
/// frame). Potential c·(t + R v) + d.
kernel::Set typeBConstraint(const Halfspace& face, const Eigen::Vector3d& v,
                            const NomadMotion& motion);

/// Unit edge directions of a 3-D polytope piece, one per parallel class (sign arbitrary).
std::vector<Eigen::Vector3d> edgeDirections(const ConvexPiece& piece);

/// Type C constraint (§6.6): the separating axis (R e) × o of nomad edge direction `e` (body
/// frame, unit) and obstacle edge direction `o` (unit), both signs, as a signed distance; the
/// pieces supply the vertices of the support terms. nullopt when the edges are parallel for
/// every orientation of the motion.
std::optional<kernel::Set> typeCConstraint(const Eigen::Vector3d& e, const Eigen::Vector3d& o,
                                           const ConvexPiece& obstacle, const ConvexPiece& nomad,
                                           const NomadMotion& motion,
                                           const ContactOptions& options = {});

/// The C-space obstacle of convex `obstacle` (world frame) for convex `nomad` (body frame):
/// potential < 0 exactly where the interiors overlap. Both pieces bounded polytopes.
kernel::Set convexPairObstacle(const ConvexPiece& obstacle, const ConvexPiece& nomad,
                               const NomadMotion& motion, const ContactOptions& options = {},
                               ContactCounts* counts = nullptr);

/// Pair obstacles of many piece pairs under one relative motion (the pieces of two non-convex
/// bodies, or one body against every obstacle piece): the motion's trigonometric algebra and its
/// emitted monomials are built once and shared.
class PairObstacleBuilder {
  public:
    explicit PairObstacleBuilder(const RelativeMotion& motion, ContactOptions options = {});
    ~PairObstacleBuilder();
    PairObstacleBuilder(const PairObstacleBuilder&) = delete;
    PairObstacleBuilder& operator=(const PairObstacleBuilder&) = delete;
    /// convexPairObstacle(fixed, moving, motion, options, counts).
    kernel::Set obstacle(const ConvexPiece& fixed, const ConvexPiece& moving,
                         ContactCounts* counts = nullptr) const;
    /// The halfspaces whose exactIntersection, in this order, is obstacle(fixed, moving): Type A
    /// terms, Type B, Type C axes, each handed to `each` as soon as it is made, so that a caller
    /// can compile it and drop it before the next (PreciseMap::build's peak memory).
    void halfspaces(const ConvexPiece& fixed, const ConvexPiece& moving, ContactCounts* counts,
                    const std::function<void(kernel::Set)>& each) const;
    /// Separation guard (docs/maps.md "Separation guards"): with the fixed body inside the ball
    /// (c_f, r_f) of its frame and the moving one inside (c_m, r_m) of its own,
    ///     g = |T + R c_m − c_f| − (r_f + r_m) − margin,   margin = (r_f + r_m) / 20,
    /// is at most the true separation minus the margin. Intersected with a pair obstacle it
    /// changes no value where the bodies are nearer than the margin (there g < the pair's own
    /// potential: g < 0 < it when apart, g ≤ −penetration − margin when overlapping), and it
    /// only raises values, to a valid lower bound, farther out; so no class changes, while a
    /// cheap translation-led term now proves far pairs safe, point-wise and over cells.
    kernel::Set separationGuard(const Eigen::Vector3d& fixedCentre, double fixedRadius,
                                const Eigen::Vector3d& movingCentre, double movingRadius) const;

  private:
    struct Algebras;
    std::unique_ptr<Algebras> algebras_;
    ContactOptions options_;
};

/// The same for any relative motion: `fixed` in its own frame, `moving` posed in that frame by
/// `motion` (thesis ch. 7: a nomad relative to another; ch. 8: a link relative to the world or
/// to another link).
kernel::Set convexPairObstacle(const ConvexPiece& fixed, const ConvexPiece& moving,
                               const RelativeMotion& motion, const ContactOptions& options = {},
                               ContactCounts* counts = nullptr);

} // namespace orienteer::mapmakers
