#pragma once
// Disjunctive form (thesis §6.7): a set rewritten as a union of products, each product the
// intersection of primitives. A primitive is any sub-expression that is not a boolean: a flat,
// a constant, or arithmetic (a disc x² + y² − r², a thin set |f|, ...). Complements are pushed
// to the leaves by De Morgan (!(a ∪ b) = !a ∩ !b, !(a ∩ b) = !a ∪ !b) and applied to the
// primitive (a flat's complement is the flat with negated normal); intersections distribute
// over unions, A ∩ (B ∪ C) = (A ∩ B) ∪ (A ∩ C) (eq. 6.10). Min/max form a distributive
// lattice, so the form has the original's potential exactly, except that SOLID / AIR constants
// are absorbed (a product containing AIR is dropped, SOLID leaves a product), which keeps
// membership but not the value.
//
// Blow-up. An intersection of unions multiplies out: ∩_{i<K} (a_i ∪ b_i) has 2^K products of K
// primitives each (Rossignac, quoted in §6.7). Pass `maxProducts` to stop with
// std::length_error before such a form is built.
#include "orienteer/kernel/set.hpp"

#include <cstddef>
#include <limits>
#include <vector>

namespace orienteer::kernel {

/// Products: the outer vector is a union, each inner vector an intersection of primitives.
/// An empty outer vector is the empty set (AIR); an empty product is SOLID everywhere.
using DisjunctiveForm = std::vector<std::vector<Set>>;

/// The disjunctive form of `set`. Duplicate primitives in a product and duplicate products are
/// removed. Throws std::length_error naming the limit when more than `maxProducts` products
/// would arise at any step.
DisjunctiveForm disjunctiveForm(const Set& set,
                                std::size_t maxProducts = std::numeric_limits<std::size_t>::max());

/// The set ∪_i ∩_j form[i][j] (balanced trees; none() for no products).
Set fromDisjunctive(const DisjunctiveForm& form);

} // namespace orienteer::kernel
