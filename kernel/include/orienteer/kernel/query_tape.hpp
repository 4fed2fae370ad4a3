#pragma once
// Point evaluation for C-space map queries (thesis §3.2.10 pruning used as a query cache): the
// clauses of a kernel::Tape in a compact layout that reads a configuration array directly —
// constants folded into the clauses that use them as immediates, 16-byte clauses, 16-bit slots.
// It performs the same floating-point operations in the same order as PointEvaluator
// (eval_point.hpp): each opcode, immediate forms included, applies the kernel's one operator
// dispatch (src/ops.hpp), so the value is the same bit for bit (tests/kernel/query_tape_test.cpp).
// A tape needing more slots than 16 bits address is evaluated by PointEvaluator instead.
#include "orienteer/kernel/dimension.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace orienteer::kernel {

class QueryTape {
  public:
    QueryTape() = default;
    /// `dofs[i]` is the dimension of configuration value i; tape inputs that are not DOFs read 0.
    QueryTape(const Tape& tape, std::span<const Dimension> dofs);
    /// The clauses `order` (a topological order of a subset) with output slots slotOf[clause]
    /// (slotCount of them); the result is the last clause's slot.
    QueryTape(const Tape& tape, std::span<const Dimension> dofs,
              std::span<const std::uint32_t> order, std::span<const std::uint32_t> slotOf,
              std::uint32_t slotCount);
    /// Potential at configuration q (q.size() == dofs.size()); `slots` is per-thread scratch.
    double eval(const double* q, std::vector<double>& slots) const;
    std::size_t size() const { return code_.size(); } ///< clauses of code
    /// Too many slots for 16 bits: eval() uses PointEvaluator, run() must not be called.
    bool generic() const { return generic_; }
    std::uint32_t slotCount() const { return slotCount_; }
    /// Executes code [begin, end) into the slots s (slotCount() of them).
    void run(const double* q, double* s, std::size_t begin, std::size_t end) const;
    /// Whether tape clause k becomes code: every clause but a constant that all its uses take as
    /// an immediate (not generic()).
    bool emits(std::size_t k) const;

    /// 16 bytes: the immediate first, so the 8 bytes after it hold the rest unpadded.
    struct Code {
        double imm = 0; ///< Constant operand / flat offset; Pow: exponent
        std::uint8_t op = 0;
        std::uint8_t spare = 0;              ///< Flat, Var: first term >> 16 (terms < 2^24)
        std::uint16_t out = 0, a = 0, b = 0; ///< slots (Flat: a = term count, b = first term)
    };
    static_assert(sizeof(Code) == 16);
    struct Term {
        std::uint32_t dof; ///< index into q, or kNoDof (reads 0)
        double coefficient;
    };

  private:
    void append(const Tape& tape, std::size_t clause, const std::uint32_t* slotOf);

    std::vector<Code> code_;
    std::vector<std::uint32_t> dofOfRow_;
    std::vector<std::uint8_t> needed_; ///< constant clauses that are emitted
    std::vector<Term> terms_;          ///< flat terms, in clause order
    std::uint32_t slotCount_ = 0, result_ = 0;
    bool generic_ = false; ///< too many slots for 16 bits: evaluate with PointEvaluator
    Tape tape_;
    std::vector<Dimension> dofs_;
};

} // namespace orienteer::kernel
