#pragma once
// Slicing and substitution of sets (thesis §3.4.9; θ ↦ θ1 + θ0 of §7.3 and §8.3).
//
// Both are memoised over the DAG: every distinct node is rewritten once, so a sub-tree shared
// in the input is one node in the output. Constants fold.
//
// Potentials. Where only booleans, negation, abs, products, quotients, roots or powers lie
// between a flat and the root, only the flat's sign affects membership, and a rewritten flat is
// renormalised over its new dimensions: its potential is again the signed Euclidean distance
// in the space it now lives in (a slice of a flat is a flat of the slice, as in svLis-m). Under
// +, −, sin or cos a flat's potential is kept exactly (as a positive multiple of a unit flat).
// So the result always has the same sign as the original at every point — the same SOLID /
// AIR / SURFACE membership at tolerance 0 — and its potential equals the original's wherever
// the flat's value matters arithmetically. (A boolean that meets a constant operand simplifies
// by membership, as Set's | and & always do: A ∪ AIR = A, A ∩ AIR = AIR, ...)
#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/set.hpp"

#include <span>
#include <utility>
#include <vector>

namespace orienteer::kernel {

/// The set with each listed dimension fixed at fixedValues[d] (thesis §3.4.9): the result no
/// longer depends on those dimensions. A flat over fixed and free dimensions becomes a flat
/// over the free ones with a new offset; a flat over fixed dimensions only becomes a constant.
Set slice(const Set& set, const Point& fixedValues, std::span<const Dimension> dims);
/// Slice at every dimension fixedValues names explicitly.
Set slice(const Set& set, const Point& fixedValues);

/// Every occurrence of coordinate d replaced by `expression` (which may itself use d: the
/// substitution is not applied inside `expression`). When the expression is affine (vars,
/// flats, constants under +, −, scaling) flats stay flats; otherwise a flat with a term c·p_d
/// becomes (flat without d) + c·expression.
Set substitute(const Set& set, Dimension d, const Set& expression);
/// Simultaneous substitution: every listed coordinate is replaced by its expression at once
/// (e.g. θ2 ↦ θ2 + θ1 + θ0 together with θ1 ↦ θ1 + θ0). Throws std::invalid_argument when a
/// dimension is listed twice.
Set substitute(const Set& set, const std::vector<std::pair<Dimension, Set>>& substitutions);

} // namespace orienteer::kernel
