#pragma once
// A tape written piece by piece: sets (or whole tapes) appended one after another into one
// growing clause list, and clauses combined by index, so that a caller can drop each set's DAG
// as soon as it is appended and never hold a big set and its tape at once (a PreciseMap build:
// each contact constraint appended, the unions and intersections over them made on clauses).
//
// Sharing invariant: the clauses are hash-consed at the tape level (op, operand clauses,
// immediate and flat terms → one clause), so a sub-expression shared by two appended sets is one
// clause, as the one DAG of both would have held it once. No simplification is applied: the
// caller applies whatever rules the Set factories would (op() and value() tell it what a clause
// is), so that finish(root).toSet() is the set the factories would have built.
#include "orienteer/kernel/set.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstdint>
#include <memory>

namespace orienteer::kernel {

class TapeWriter {
  public:
    using Ref = std::uint32_t; ///< a clause of the tape being written

    TapeWriter();
    ~TapeWriter();
    TapeWriter(TapeWriter&&) noexcept;
    TapeWriter& operator=(TapeWriter&&) noexcept;

    /// Every node of s once (children first); the clause of its root.
    Ref append(const Set& s);
    /// Every clause of t; the clause of its root.
    Ref append(const Tape& t);

    Ref constant(double value);
    /// `op` (unary) of clause a; `exponent` for Pow only.
    Ref unary(Op op, Ref a, unsigned exponent = 0);
    /// `op` (binary) of clauses a and b, in that operand order.
    Ref binary(Op op, Ref a, Ref b);
    /// The flat of clause `flat` with its offset replaced (Set's flat ± constant folding).
    Ref flatWithOffset(Ref flat, double offset);

    Op op(Ref r) const;
    double value(Ref r) const; ///< Constant: its value; Flat: its offset
    std::size_t size() const;  ///< clauses written so far

    /// The tape of clause `root` and what it reaches (other clauses are dropped); the writer is
    /// left empty. Its clauses are copied out chunk by chunk, each freed when copied, so the
    /// writer and the tape are not both held whole.
    Tape finish(Ref root);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace orienteer::kernel
