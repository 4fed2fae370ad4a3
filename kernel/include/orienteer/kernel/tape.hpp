#pragma once
// A set compiled once into a flat straight-line clause list (libfive's tape, Fidget's VM): each
// shared DAG node becomes one clause, evaluated once, with its result in a scratch slot reused
// after its last use. Tapes are immutable and cheap to copy (shared data), so one tape may be
// read by many threads at once.
//
// The evaluators of a tape, one a header (as libfive's eval/): eval_point.hpp (one point),
// eval_batch.hpp (many points, structure of arrays), eval_interval.hpp (a box, conservatively),
// prune.hpp (a shorter tape valid inside a box, thesis §3.2.10), query_tape.hpp and
// short_circuit.hpp (configuration arrays, for C-space map queries). They all apply an opcode
// through one dispatch (src/ops.hpp), so they agree on what every clause computes. Evaluators
// hold scratch memory and are NOT thread-safe: use one per thread (each may be reused for any
// number of tapes). evaluate.hpp is the direct tree walk the tape evaluators are tested against.
#include "orienteer/kernel/set.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>

namespace orienteer::kernel {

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
    friend struct TapeBuilder; // src/tape_builder.hpp: compilation and pruning assemble tapes
};

} // namespace orienteer::kernel
