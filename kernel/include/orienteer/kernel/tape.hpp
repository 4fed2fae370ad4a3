#pragma once
// A set compiled once into a flat straight-line clause list (libfive's tape, Fidget's VM): each
// shared DAG node becomes one clause, evaluated once, with its result in a scratch slot reused
// after its last use. Tapes are immutable and cheap to copy (shared data), so one tape may be
// read by many threads at once. The evaluators hold scratch memory and are NOT thread-safe: use
// one evaluator per thread (they may be reused for any number of tapes).
//
// Pruning (thesis §3.2.10, libfive KEEP_A/KEEP_B): interval evaluation over a box decides, for
// each min/max, whether one operand always wins inside the box; the pruned tape keeps only the
// winner. PruneMode::Exact keeps exactly the same potential value at every point of the box.
// PruneMode::Membership additionally applies the svLis identities of §3.2.10 wherever only the
// sign of a clause reaches the result (clauses under nothing but min/max/neg/abs): a clause
// proven all SOLID / all AIR becomes the constant -1 / +1, and anything ∩ SOLID / ∪ AIR becomes
// itself. That preserves the sign (SOLID / AIR / SURFACE) at every point of the box but not the
// potential value; it is the pruning svLis models use.
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/set.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace orienteer::kernel {

enum class PruneMode : std::uint8_t { Exact, Membership };

class Tape {
  public:
    /// One instruction. Operands are earlier clause indices (a, b) and their scratch slots
    /// (sa, sb); the result goes to slot `out`, which differs from sa and sb.
    struct Clause {
        Op op;
        std::uint32_t a = 0, b = 0; ///< operand clauses; Flat: first term, term count; Pow: b =
                                    ///< exponent; Var: a = input row
        std::uint32_t out = 0, sa = 0, sb = 0;
        double imm = 0; ///< Constant: value; Flat: offset
    };
    /// One term of a Flat clause: coefficient times input row `row`.
    struct Term {
        std::uint32_t row;
        double coefficient;
    };

    Tape(); ///< the constant 0
    static Tape compile(const Set& s);

    std::size_t size() const;      ///< number of clauses
    std::size_t slotCount() const; ///< scratch slots an evaluator needs
    std::span<const Clause> clauses() const;
    std::span<const Term> terms() const;
    /// Input rows: the dimensions the tape reads, row r ↔ inputs()[r].
    std::span<const Dimension> inputs() const;
    std::uint32_t resultSlot() const;
    /// Per clause: only the sign of this clause's value can reach the result (it is used only
    /// by min/max/neg/abs above it, up to the root).
    bool signOnly(std::size_t clause) const;
    bool isConstant() const; ///< the whole tape is one Constant clause
    Set toSet() const;       ///< back to a (hash-consed) set, e.g. to slice or serialise

  private:
    struct Data;
    explicit Tape(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
    std::shared_ptr<const Data> data_;
    friend class IntervalEvaluator;
    friend struct TapeBuilder;
};

/// Evaluates one point at a time. Not thread-safe (scratch); one per thread.
class PointEvaluator {
  public:
    PointEvaluator() = default;
    explicit PointEvaluator(Tape tape) : tape_(std::move(tape)) {}
    double eval(const Point& p) { return eval(tape_, p); }
    double eval(const Tape& t, const Point& p);
    const Tape& tape() const { return tape_; }

  private:
    Tape tape_;
    std::vector<double> slots_, inputs_;
};

/// Evaluates many points in one pass over the tape, structure-of-arrays: blocks of kBlock points,
/// inner loops over points (vectorised by the compiler). Not thread-safe; one per thread.
class BatchEvaluator {
  public:
    static constexpr std::size_t kBlock = 256;
    /// coords[d] points at n values for the dimension with index d (Dimension::index()), or is
    /// null: a null pointer or an index past coords.size() reads 0 (thesis §3.4.3). Writes n
    /// potentials to out.
    void eval(const Tape& t, std::span<const double* const> coords, std::size_t n, double* out);
    /// Convenience: evaluates each point.
    std::vector<double> eval(const Tape& t, std::span<const Point> points);

  private:
    std::vector<double> slots_, inputs_;
};

/// Evaluates a box to a conservative interval and prunes tapes to boxes. Not thread-safe.
class IntervalEvaluator {
  public:
    IntervalEvaluator() = default;
    explicit IntervalEvaluator(Tape tape) : tape_(std::move(tape)) {}
    Interval eval(const Box& b) { return eval(tape_, b); }
    Interval eval(const Tape& t, const Box& b);
    /// The range over b and a tape valid inside b (see PruneMode), usually much shorter.
    std::pair<Interval, Tape> evalAndPrune(const Tape& t, const Box& b,
                                           PruneMode mode = PruneMode::Exact);

  private:
    Tape tape_;
    std::vector<Interval> slots_, inputs_;
    std::vector<std::uint8_t> choice_;
};

/// A tape valid inside b (see PruneMode); shorthand for IntervalEvaluator::evalAndPrune.
Tape prune(const Tape& t, const Box& b, PruneMode mode = PruneMode::Exact);

} // namespace orienteer::kernel
