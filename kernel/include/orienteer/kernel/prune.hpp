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
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstdint>

namespace orienteer::kernel {

enum class PruneMode : std::uint8_t { Exact, Membership };

/// A tape valid inside b (see PruneMode); shorthand for IntervalEvaluator::evalAndPrune with a
/// fresh evaluator.
Tape prune(const Tape& t, const Box& b, PruneMode mode = PruneMode::Exact);

} // namespace orienteer::kernel
