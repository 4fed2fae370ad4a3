#pragma once
// Pruning a tape to a box (thesis §3.2.10, libfive's KEEP_A / KEEP_B): interval evaluation over
// the box decides, for each min/max, whether one operand always wins inside the box; the pruned
// tape keeps only the winner, and constant operands fold. It is done by
// IntervalEvaluator::evalAndPrune (eval_interval.hpp; source src/prune.cpp), which returns the
// range as well.
//
// PruneMode::Exact keeps exactly the same potential value at every point of the box.
// PruneMode::Membership additionally applies the svLis identities of §3.2.10 wherever only the
// sign of a clause reaches the result (Tape::signOnly: clauses under nothing but min/max/neg/abs):
// a clause proven all SOLID / all AIR becomes the constant -1 / +1, and anything ∩ SOLID / ∪ AIR
// becomes itself. That preserves the sign (SOLID / AIR / SURFACE) at every point of the box but
// not the potential value; it is the pruning svLis models use.
//
// PruneMode::Band(τ) is for consumers that decide classes at ±τ, as a precise map's classify
// does (docs/maps.md: |v| ≤ τ contact, v < −τ prohibited, v > τ safe). On sign-only clauses it
// drops a min operand whose lower bound is > τ (min(a,b) → b) and a max operand whose upper
// bound is < −τ (max(a,b) → a), and folds a clause proven wholly > τ (< −τ) to the constant of
// its lower (upper) bound, itself beyond the threshold; elsewhere it prunes as Exact does.
// Invariant, at every point of the box: the pruned tape's class at ±τ equals the original's,
// and wherever the original value is within [−τ, τ] the pruned tape's value is that same value.
// (min(a,b) with a > τ equals b wherever it is ≤ τ, and both are > τ elsewhere; min, max, neg
// and abs carry "same class, same value in band" from operands to result.) Interval bounds of
// the Band-pruned tape therefore decide classes at ±τ soundly, though its values beyond the
// band are not the original's. τ = 0 keeps every sign and every zero.
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstdint>

namespace orienteer::kernel {

enum class PruneMode : std::uint8_t { Exact, Membership, Band };

/// A tape valid inside b (see PruneMode); shorthand for IntervalEvaluator::evalAndPrune with a
/// fresh evaluator. `tolerance` is Band's τ (≥ 0; std::invalid_argument otherwise), unused by
/// the other modes.
Tape prune(const Tape& t, const Box& b, PruneMode mode = PruneMode::Exact, double tolerance = 0.0);

} // namespace orienteer::kernel
