#pragma once
// prunableForm (private to mapmakers/src/precise): rewrites the two value-preserving patterns
// exactUnion / exactIntersection produced for a zero constant in maps saved before they emitted
// min/max, 0.5·(X + |X|) and 0.5·(X − |X|), into max(X, 0) and min(X, 0). Both are equal bit for
// bit at every point (X + |X| is exactly 2X or 0, and halving is exact), up to the sign of a zero
// result. Interval arithmetic cannot see the identity (it loses the dependence between X and
// |X|), so for X ≈ −1e12 (the Type C near-parallel penalty far from parallel) the range of the
// original form is ±1e6 even in a tiny box and no max above it can ever be pruned; min/max nodes
// prune (kernel/prune.hpp KEEP_A/KEEP_B).
#include "orienteer/kernel/set.hpp"

namespace orienteer::mapmakers::detail {

kernel::Set prunableForm(const kernel::Set& s);

} // namespace orienteer::mapmakers::detail
