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
    /// The clauses `order` (a topological order of a subset) with output slots slotOf[clause]
    /// (slotCount of them); the result is the last clause's slot.
    QueryTape(const kernel::Tape& tape, std::span<const kernel::Dimension> dofs,
              std::span<const std::uint32_t> order, std::span<const std::uint32_t> slotOf,
              std::uint32_t slotCount);
    /// Potential at configuration q (q.size() == dofs.size()); `slots` is per-thread scratch.
    double eval(const double* q, std::vector<double>& slots) const;
    std::size_t size() const { return code_.size(); }
    bool generic() const { return generic_; }
    std::uint32_t slotCount() const { return slotCount_; }
    /// Executes code [begin, end) into the slots s (slotCount() of them).
    void run(const double* q, double* s, std::size_t begin, std::size_t end) const;

    struct Code {
        std::uint8_t op;
        std::uint8_t pad = 0;
        std::uint16_t out = 0, a = 0, b = 0; ///< slots (Flat: a = term count, b = first term)
        std::uint16_t spare = 0;             ///< Flat: first term >> 16
        double imm = 0;                      ///< Constant operand / flat offset; Pow: exponent
    };
    struct Term {
        std::uint32_t dof; ///< index into q, or kNoDof (reads 0)
        double coefficient;
    };

  private:
    void append(const kernel::Tape& tape, std::size_t clause, const std::uint32_t* slotOf);

    std::vector<Code> code_;
    std::vector<std::uint32_t> dofOfRow_;
    std::vector<std::uint8_t> needed_; ///< constant clauses that are emitted
    std::vector<Term> terms_;          ///< flat terms, in clause order
    std::uint32_t slotCount_ = 0, result_ = 0;
    bool generic_ = false; ///< too many slots for 16 bits: evaluate with kernel::PointEvaluator
    kernel::Tape tape_;
    std::vector<kernel::Dimension> dofs_;
};

/// Classification with short-circuit (thesis §3.2.10's identities read as evaluation order): the
/// min/max clauses above the root form a skeleton whose leaves are arithmetic terms; the
/// class of a value (prohibited < contact < safe, by the tolerance) commutes with min and max,
/// so a max is safe as soon as one operand is and a min prohibited as soon as one operand is.
/// Leaves are evaluated cheapest first, each from its own clauses (those no other leaf needs;
/// shared clauses run first), and the evaluation stops when the root's class is decided. The
/// answer is the class of the full tape's value at q.
class ShortCircuit {
  public:
    ShortCircuit() = default;
    ShortCircuit(const kernel::Tape& tape, std::span<const kernel::Dimension> dofs,
                 double tolerance);
    /// 0 prohibited, 1 contact, 2 safe; -1 when the tape has no min/max root (use eval).
    /// `executed` (optional): clauses run.
    int classify(const double* q, std::vector<double>& slots,
                 std::size_t* executed = nullptr) const;
    /// Clauses of the whole tape (to compare with `executed`).
    std::size_t size() const { return code_.size(); }
    bool usable() const { return root_ >= 0; }

  private:
    struct Node {
        bool isMax = false;
        std::uint32_t children = 0; ///< child edges (leaves and nodes)
        std::uint32_t rangeEnd = 0; ///< leaves_ index after this node's leaves
        std::vector<std::uint32_t> parents;
    };
    struct Leaf {
        std::uint32_t begin = 0, end = 0; ///< code range (empty: computed in the prefix)
        std::uint32_t slot = 0;
        std::vector<std::uint32_t> parents;
    };
    QueryTape code_;
    std::uint32_t prefixEnd_ = 0;
    std::vector<Node> nodes_;
    std::vector<Leaf> leaves_; ///< in evaluation order
    std::vector<std::int8_t> agg0_;
    std::vector<std::uint32_t> pending0_;
    int root_ = -1;
    double tolerance_ = 0;
};

} // namespace orienteer::mapmakers::detail
