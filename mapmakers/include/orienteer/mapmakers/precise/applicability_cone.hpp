#pragma once
// Thesis §6.5: the C-space obstacle of an UNBOUNDED convex obstacle piece (halfspaces, not
// clipped to any box — a floor, a wedge, a corner) for a bounded convex nomad piece, with the
// applicability conditions as C-space sets.
//
// With the separating-axis reading of contact_constraint.hpp, a contact term for direction u
// needs the obstacle's support h_O(u) = max_{o∈O} u·o. For an unbounded O it is finite exactly
// when u lies in O's normal cone N(O) = cone{c_i} of its face normals (the polar of its
// recession cone), and then a minimal face of O attains it. That is the thesis's applicability
// cone taken over all vertices at once (the union of the vertex cones of §6.5 is N(O), and where
// u is in the cone of vertex w, w is the minimising vertex of the Type A union):
//   Type A (nomad face a, posed R a, §6.5.1): u = −R a; applicable where −R a ∈ N(O);
//   Type B (obstacle face, nomad vertex, §6.5.2): always applicable (the nomad is bounded);
//   Type C (edge pair, §6.6): u = ±(R e) × o, each sign with its own applicability.
// N(O) = {u : g_j·u ≤ 0 for the rays g_j of the recession cone, u·l = 0 on its lineality
// space}. A condition that needs u·l = 0 holds on a set of measure zero unless u·l is zero for
// every orientation (e.g. a floor and a nomad turning about its normal); such terms are dropped
// (they bound nothing a neighbouring term does not).
//
// A term T with applicability margin s(q) = min_j(−g_j·u(q)) (≥ 0 ⇔ applicable) enters the
// intersection as min(T, K·s): T where it applies, strongly negative (no constraint) where it
// does not; K is a length far above any separation in the DOF ranges. Within |s| < tol / K of an
// applicability boundary this can lower a positive potential to contact or raise a deep
// negative one to a smaller negative value; signs are otherwise those of the true obstacle.
#include "orienteer/mapmakers/precise/contact_constraint.hpp"
#include "orienteer/mapmakers/scene/convex_pieces.hpp"

#include "orienteer/kernel/set.hpp"

#include <stdexcept>
#include <vector>

namespace orienteer::mapmakers {

/// The halfspaces do not describe a convex set with interior (or normals are not unit / have
/// z ≠ 0 in 2-D).
class UnboundedPieceError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// An unbounded (or bounded) convex obstacle piece: the intersection of `halfspaces` (world
/// frame, n·p + d ≤ 0, |n| = 1), in `dims` = 2 or 3.
struct UnboundedPiece {
    std::vector<Halfspace> halfspaces;
    int dims = 3;
};

/// What applicabilityObstacle built (for tests and `cspace info`).
struct ApplicabilityCounts {
    std::size_t typeA = 0, typeB = 0, typeC = 0; ///< terms kept (Type C: per sign)
    std::size_t dropped = 0;                     ///< terms applicable on a set of measure zero
    std::size_t minimalFaces = 0;                ///< points standing for O's minimal faces
    std::size_t recessionRays = 0, linealityDims = 0;
};

/// The C-space obstacle of `obstacle` for `nomad` (bounded, body frame) under `motion`:
/// potential < 0 where the interiors overlap (see the header comment for the band near
/// applicability boundaries). Throws UnboundedPieceError for an empty or flat obstacle.
kernel::Set applicabilityObstacle(const UnboundedPiece& obstacle, const ConvexPiece& nomad,
                                  const NomadMotion& motion, ApplicabilityCounts* counts = nullptr);

} // namespace orienteer::mapmakers
