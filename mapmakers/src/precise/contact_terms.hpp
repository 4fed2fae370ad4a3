#pragma once
// The terms of the contact constraints shared by contact_constraint.cpp (Types A, B and the pair
// obstacle) and contact_type_c.cpp (Type C). Private to precise/.
#include "trig_algebra.hpp"

#include <optional>

namespace orienteer::mapmakers::trig {

/// c·(T + R v) + d: the signed distance of the moving vertex v (its own frame) to the fixed face
/// c·p + d = 0. Type B directly; Type A is this with the roles swapped (the inverse motion).
Expr faceVertexExpr(const Algebra& a, const Halfspace& face, const Eigen::Vector3d& v);

/// The same with design parameters (RelativeMotion::parameters): the face's offset and the
/// vertex move with rates d offset/d p_k and d v/d p_k, so the term gains
/// Σ_k (p_k − p0_k)(c·R dv_k + dd_k), still affine in each p_k.
Expr faceVertexExpr(const Algebra& a, const Halfspace& face, const Eigen::Vector3d& v,
                    const std::vector<double>& offsetRates,
                    const std::vector<Eigen::Vector3d>& vertexRates);

/// Type C (§6.6) over an algebra: axis u = (R e) × o, both signs, as a signed distance; nullopt
/// when the edges are parallel for every orientation.
std::optional<Set> typeCAxis(const Eigen::Vector3d& e, const Eigen::Vector3d& o,
                             const ConvexPiece& fixed, const ConvexPiece& moving, const Algebra& a,
                             const ContactOptions& options);

} // namespace orienteer::mapmakers::trig
