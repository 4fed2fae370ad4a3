#pragma once
// Sweeps of a body set into degree-of-freedom dimensions (thesis §5.3, Figure 5.2, Appendix A).
//
// Pose invariant (docs/scene-format.md "Nomads and their DOFs"): a body point p_body is placed at
// p_world = t + R p_body. The swept set S of a body B therefore satisfies, at every world point p
// and configuration q,
//     S(p, q) = B(R(q)ᵀ (p − t(q)))          (potential of S = potential of B, pose-inverted)
// so (p, q) is in S exactly when the pose-inverted point is in B. A flat n·p + d ≤ 0 becomes
// (R n)·(p − t) + d ≤ 0: rotation turns its normal, translation moves it.
//
// Rotation must be swept before translation (thesis §5.3.2): sweeping the rotation of B and
// then translating the result gives B(Rᵀ(p − t)), the pose of docs/scene-format.md. Sweeping in the
// other order would rotate the translation as well.
//
// Every flat and every var of a swept coordinate is rewritten; the boolean / arithmetic tree
// above the leaves is kept, and the rewrite is memoised, so a sub-tree used twice is one node
// in the result. The sin/cos terms and the rotation matrix entries are built once per sweep and
// shared by every flat. A translated flat stays a flat over one more dimension; a rotated flat
// becomes Σ_k (R n)_k · var(x_k) + d (thesis Figure 5.2, with vars in place of axis flats).
#include "orienteer/kernel/axis.hpp"
#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/set.hpp"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace orienteer::kernel {

/// The body moved by q = p[dof] along `spatial`: S(p, q) = B(p − q·e_spatial) (thesis §5.3.1).
Set sweepTranslate(const Set& body, Dimension spatial, Dimension dof);

/// Several translations in one rewrite: each spatial dimension moved by its DOF,
/// S(p, q) = B(p − Σ q_i e_spatial(i)). A spatial dimension may appear more than once (its
/// DOFs add); a DOF must not be a spatial dimension of the list.
Set sweepTranslate(const Set& body, const std::vector<std::pair<Dimension, Dimension>>& spatialDof);

/// The body rotated counter-clockwise by θ = p[theta] about the origin of the (x, y) plane:
/// S(p, θ) = B(R(−θ) p). A flat n·p + d becomes (R(θ) n)·p + d, i.e.
/// (A cos θ − B sin θ) x + (A sin θ + B cos θ) y + D (thesis §5.3.2, Figure 5.2).
Set sweepRotatePlane(const Set& body, Dimension x, Dimension y, Dimension theta);

/// The body rotated by R = R_1(q_1) R_2(q_2) … R_k(q_k) about the origin, each R_i the
/// right-handed rotation about its axis (counter-clockwise seen from the positive axis), in
/// the order listed — the rotate DOFs of docs/scene-format.md "Nomads and their DOFs". {Z, Y, Z}
/// with angles (φ, θ, ψ) is the thesis's roll-pitch-roll Euler sweep (§5.3.2, Appendix A): R =
/// Rz(φ) Ry(θ) Rz(ψ). S(p, q) = B(R(q)ᵀ p). Throws std::invalid_argument if xyz repeats a dimension
/// or an angle dimension is one of xyz.
Set sweepRotateAxes(const Set& body, const std::array<Dimension, 3>& xyz,
                    const std::vector<AxisRotation<Dimension>>& rotations);

/// One translate DOF of a pose: the coordinate `offset` moves the body along `axis`.
struct AxisTranslation {
    Axis axis;
    Dimension offset;
};

/// The whole pose of a rigid body (docs/scene-format.md "Nomads and their DOFs") in two rewrites
/// (rotation, then all translations): S(p, q) = B(R(q)ᵀ (p − t(q))), R = R_1 … R_k over `rotations`
/// in order, t = Σ q_i e_axis(i) over `translations`. The same set as sweepRotateAxes followed by
/// one sweepTranslate per translation, built with fewer rewrites.
Set sweepPose(const Set& body, const std::array<Dimension, 3>& xyz,
              const std::vector<AxisTranslation>& translations,
              const std::vector<AxisRotation<Dimension>>& rotations);

} // namespace orienteer::kernel
