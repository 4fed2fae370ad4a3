#pragma once
// First hit along a straight line on a tape, without building a set over the line (thesis
// §9.6.1: checking the whole path between two configurations).
//
// kernel::firstHit (first_hit.hpp) takes a Set over the segment parameter; a caller that has a
// tape over many dimensions and a line through them (a map's potential and a chord of a drive)
// would first rewrite the tape over that parameter and compile it again. LineTracer instead reads
// the tape as it is: every input row r is the affine function origin[r] + u·direction[r] of the
// line parameter u ∈ [0, 1], so every leaf — Constant, Var, and a Flat clause Σ wᵣ·xᵣ + c — is
// one affine A + B·u, its two coefficients summed in double before interval arithmetic sees u.
// A term the line slides along (B = 0) is then a constant, not a sum of intervals that cancel
// only in exact arithmetic. The operators apply the kernel's one operator dispatch over
// u-intervals and u-points, so the search is firstHit's on the set
//     tape(origin + u·direction) + offset
// (the same bisection, leaf width `tolerance` in u, the same confirmation window of 256
// leaves, the same FirstHit fields), its first hit the same within the tolerance. As there, each
// piece's code is pruned to the piece (a min/max one operand of which wins over all of it is
// that operand, thesis §3.2.10), so deep in the bisection only the few clauses near the hit
// are evaluated.
#include "orienteer/kernel/first_hit.hpp"
#include "orienteer/kernel/interval.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace orienteer::kernel {

/// A piece [index·2^−depth, (index + 1)·2^−depth] of a line's parameter range [0, 1], read off
/// its own tape: one whose value at every point of the line over the piece is the whole tape's
/// (the tape pruned to a box holding that part of the line), with `origin` and `direction` per
/// that tape's input rows.
struct LinePiece {
    unsigned depth = 0;
    std::uint64_t index = 0;
    Tape tape;
    std::vector<double> origin, direction;
};

/// Reusable scratch for first hits along lines on tapes. Not thread-safe: one per thread.
class LineTracer {
  public:
    /// The first u ∈ [0, 1] where tape(origin + u·direction) + offset ≤ options.surfaceTolerance,
    /// as firstHit (first_hit.hpp) on that set over u: tLower, t, confirmed and membership mean
    /// what they mean there; `point` names the tape's input dimensions at u = t. `origin` and
    /// `direction` have one value per tape input row (tape.inputs()). Throws
    /// std::invalid_argument for a tolerance that is not positive and finite, sizes that do not
    /// match the tape's inputs, or a non-finite coordinate.
    std::optional<FirstHit> firstHit(const Tape& tape, std::span<const double> origin,
                                     std::span<const double> direction,
                                     const FirstHitOptions& options, double offset = 0.0);

    /// firstHit over pieces of the line: `pieces`, in increasing order and not overlapping, cover
    /// every part of [0, 1] where the value + offset may reach the surface tolerance; the rest is
    /// known to stay above it by more than rounding (a range over a box holding it). The search
    /// is firstHit's over [0, 1] (the same halvings, candidates and window), each piece's nodes
    /// read off its tape and those of the parts left out taken as clear, so its hit is the one
    /// the whole line's search finds; only the pieces it reaches are prepared. The hit's `point`
    /// names the input dimensions of the tape of the piece it is in.
    std::optional<FirstHit> firstHit(std::span<const LinePiece> pieces,
                                     const FirstHitOptions& options, double offset = 0.0);

    /// The conservative range of tape(origin + u·direction) + offset over u ∈ [u0, u1], for the
    /// line the last firstHit() call (or prepare()) was given.
    Interval range(double u0, double u1);
    /// Its value at u, by the same operations as PointEvaluator on the rewritten set.
    double value(double u);
    /// Sets the line without searching (for range() and value()).
    void prepare(const Tape& tape, std::span<const double> origin,
                 std::span<const double> direction, double offset = 0.0);

    /// One clause over u: operands are earlier positions in the same code; a leaf is A + B·u.
    struct Step {
        Op op;
        std::uint32_t a = 0, b = 0; ///< operand positions; Pow: b = exponent
        double A = 0, B = 0;        ///< leaves
    };

  private:
    /// A search's start, shared by both firstHit()s: options checked and kept, one code per
    /// halving down to the tolerance, no hit yet.
    void begin(const FirstHitOptions& options);
    void fold(const std::vector<Step>& code, Step& st);
    Interval rangeOf(const std::vector<Step>& code, double u0, double u1);
    double valueOf(const std::vector<Step>& code, double u);
    /// code pruned to the ranges the last rangeOf() left, into out.
    void pruneInto(const std::vector<Step>& code, std::vector<Step>& out);
    bool descend(std::size_t depth, double t0, double t1);
    FirstHit hitAt(const std::vector<Step>& code, double tLower, double t);

    std::vector<Dimension> inputs_;
    double offset_ = 0, surface_ = 0, tolerance_ = 0;
    std::vector<double> origin_, direction_;
    std::vector<std::vector<Step>> code_; ///< per bisection depth: the code pruned to the piece
    std::vector<Interval> ranges_;
    std::vector<double> values_;
    std::vector<std::uint32_t> position_; ///< pruning scratch: new position per old, or alias
    std::vector<std::uint8_t> needed_;
    std::optional<double> candidate_;
    std::optional<FirstHit> hit_;
};

} // namespace orienteer::kernel
