#pragma once
// Query-side helpers of PreciseMap (private to mapmakers/src):
//
// prunableForm — rewrites the two value-preserving patterns exactUnion / exactIntersection
// produce for a zero constant, 0.5·(X + |X|) and 0.5·(X − |X|), into max(X, 0) and min(X, 0).
// Both are equal bit for bit at every point (X + |X| is exactly 2X or 0, and halving is
// exact), up to the sign of a zero result. Interval arithmetic cannot see the identity (it loses
// the dependence between X and |X|), so for X ≈ −1e12 (the Type C near-parallel penalty far from
// parallel) the range of the original form is ±1e6 even in a tiny box and no max above it can
// ever be pruned; min/max nodes prune (tape.hpp KEEP_A/KEEP_B).
//
// QueryTape — the same clauses as a kernel::Tape, same floating-point operations in the same
// order (so the same value bit for bit), in a compact layout that reads the configuration array
// directly: constants folded into the clauses that use them, 16-byte clauses, 16-bit slots.
#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/set.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace orienteer::mapmakers::detail {

kernel::Set prunableForm(const kernel::Set& s);

class QueryTape {
  public:
    QueryTape() = default;
    /// `dofs[i]` is the dimension of configuration value i; tape inputs that are not DOFs read 0.
    QueryTape(const kernel::Tape& tape, std::span<const kernel::Dimension> dofs);
    /// Potential at configuration q (q.size() == dofs.size()); `slots` is per-thread scratch.
    double eval(const double* q, std::vector<double>& slots) const;
    std::size_t size() const { return code_.size(); }

    struct Code {
        std::uint8_t op;
        std::uint8_t pad = 0;
        std::uint16_t out = 0, a = 0, b = 0; ///< slots (Flat: a = term count; Var: a = dof)
        std::uint16_t spare = 0;
        double imm = 0; ///< Constant operand / flat offset; Pow: exponent
    };
    struct Term {
        std::uint32_t dof; ///< index into q, or kNoDof (reads 0)
        double coefficient;
    };

  private:
    std::vector<Code> code_;
    std::vector<Term> terms_; ///< flat terms, in clause order
    std::uint32_t slotCount_ = 0, result_ = 0;
    bool generic_ = false; ///< too many slots for 16 bits: evaluate with kernel::PointEvaluator
    kernel::Tape tape_;
    std::vector<kernel::Dimension> dofs_;
};

} // namespace orienteer::mapmakers::detail
