#pragma once
// Circumscribed polytopes for round solids (docs/scene-format.md "URDF manipulators"): the
// analytic mapmaker maps polytopes only, so a URDF cylinder or sphere reaches it as a polytope
// that contains the true solid. Containment is what keeps such a map conservative: a
// configuration where the polytopes are apart has the true solids apart, so a colliding
// configuration is never called safe (the price: configurations within the polytope's excess
// of an obstacle are called prohibited).
#include <Eigen/Core>

#include <vector>

namespace orienteer::mapmakers {

/// Vertices of the right prism over the regular `sides`-gon whose inscribed circle has radius
/// `radius` (so every side touches the circle), |z| ≤ length / 2: it contains the cylinder
/// x² + y² ≤ radius², |z| ≤ length / 2. sides ≥ 3.
std::vector<Eigen::Vector3d> circumscribedCylinder(double radius, double length, int sides);

/// Vertices of a polytope that contains the ball of `radius` about the origin: `sides`
/// meridians by max(2, sides / 2) bands of latitude, scaled so that every facet is at least
/// `radius` from the centre. sides ≥ 3.
std::vector<Eigen::Vector3d> circumscribedSphere(double radius, int sides);

} // namespace orienteer::mapmakers
