#pragma once
// Direct (tree-walking) evaluation of sets: potential at a point, membership, range over a box,
// symbolic gradient. Tapes (tape.hpp) are the fast path for repeated queries; these are the
// reference the tape evaluators are tested against.
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/set.hpp"

namespace orienteer::kernel {

enum class Membership : std::uint8_t { Solid, Air, Surface };

/// Potential value at p (negative SOLID, positive AIR).
double evaluate(const Set& s, const Point& p);
/// SURFACE where |potential| ≤ tolerance, else by sign.
Membership classify(const Set& s, const Point& p, double tolerance = 0.0);
/// Conservative potential range over the box (contains every point value).
Interval evaluate(const Set& s, const Box& b);
/// Classification of a whole box: SOLID / AIR only when the range proves it, else SURFACE.
Membership classify(const Set& s, const Box& b);
/// Symbolic partial derivative ∂s/∂d as a new expression. Defined for differentiable sets
/// (arithmetic over flats, vars and constants); a set containing min/max/abs has no symbolic
/// derivative and throws std::domain_error naming the operator.
Set derivative(const Set& s, Dimension d);

} // namespace orienteer::kernel
