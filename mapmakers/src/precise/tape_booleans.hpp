#pragma once
// exactUnion / exactIntersection (contact_constraint.hpp) on the clauses of a kernel::TapeWriter
// (private to mapmakers/src/precise): PreciseMap::build appends each contact constraint and
// guard to one tape and combines them there, so the whole obstacle's DAG is never held. The
// rules are those the Set factories apply on the way (Set's booleans over the non-constant
// operands in the same balanced tree, a == b collapsing; operator− / operator+ folding a
// constant into a flat's offset), so the tape's toSet() is the set exactUnion would have made.
#include "orienteer/kernel/tape_writer.hpp"

#include <span>

namespace orienteer::mapmakers::detail {

using Clause = kernel::TapeWriter::Ref;

Clause exactUnion(kernel::TapeWriter& tape, std::span<const Clause> parts);
Clause exactIntersection(kernel::TapeWriter& tape, std::span<const Clause> parts);
/// s + constant(c), by operator+'s rules.
Clause plusConstant(kernel::TapeWriter& tape, Clause s, double c);

} // namespace orienteer::mapmakers::detail
