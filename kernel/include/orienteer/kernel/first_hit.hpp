#pragma once
// First hit of a straight segment with a set, in any number of dimensions (thesis §9.6.1:
// checking the whole path between two configurations, so a thin C-space obstacle cannot be
// jumped over as it can between discrete membership tests).
//
// Method: interval bisection on the segment parameter. A sub-segment [t0, t1] is evaluated
// over the box it spans (an interval in every dimension); a range proven above the surface
// tolerance is AIR and discarded; otherwise its halves are examined, earliest first, down to
// parameter width `tolerance`. No fixed-step sampling: an obstacle of any thickness that the
// segment meets is never missed, because interval evaluation contains every point value.
// Each sub-segment's tape is pruned to its box (thesis §3.2.10), so deep in the bisection only
// the few clauses near the segment are evaluated.
#include "orienteer/kernel/eval_interval.hpp"
#include "orienteer/kernel/eval_point.hpp"
#include "orienteer/kernel/evaluate.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/set.hpp"
#include "orienteer/kernel/tape.hpp"

#include <optional>

namespace orienteer::kernel {

/// Where a segment p(t) = a + t (b − a), t ∈ [0, 1], first stops being AIR.
struct FirstHit {
    /// Every p(t') with t' < tLower is proven AIR (potential > surfaceTolerance).
    double tLower = 0.0;
    /// The reported hit, t ≥ tLower. When `confirmed`, p(t) itself is not AIR by point
    /// evaluation, so the first non-AIR parameter t* satisfies tLower ≤ t* ≤ t, and
    /// t − tLower ≤ tolerance unless the segment meets the surface at a shallow angle (then up
    /// to 256 tolerances: the boxes of sub-segments just before the hit still reach it).
    double t = 0.0;
    Point point; ///< p(t)
    /// p(t) evaluates to a potential ≤ surfaceTolerance. False only when the interval range of a
    /// tolerance-wide sub-segment reaches the surface but no point sampled on the segment there
    /// or in the next 256 tolerances does: the segment passes within the evaluator's
    /// resolution of the set (a graze, or a sliver thinner than the tolerance). It is reported
    /// (t = tLower) rather than risk jumping an obstacle.
    bool confirmed = true;
    /// Classification of p(t) at surfaceTolerance: SOLID, else SURFACE (also when unconfirmed).
    Membership membership = Membership::Surface;
};

struct FirstHitOptions {
    double tolerance = 1e-9;       ///< width in t of the final sub-segment
    double surfaceTolerance = 0.0; ///< potential ≤ this is SURFACE or SOLID (not AIR)
};

/// Answers many first-hit queries on one set, compiling its tape once. Not thread-safe (it
/// holds evaluator scratch memory); use one per thread.
class SegmentTracer {
  public:
    explicit SegmentTracer(const Set& set, const FirstHitOptions& options = {});
    /// The same over a tape already compiled (Tape::compile of the set): no compile per tracer.
    explicit SegmentTracer(Tape tape, const FirstHitOptions& options = {});
    /// The first non-AIR point of the segment from a to b (see firstHit).
    std::optional<FirstHit> firstHit(const Point& a, const Point& b);
    /// The same with other options for this query (a tolerance in t that depends on the
    /// segment's length); throws as the constructor does for bad ones.
    std::optional<FirstHit> firstHit(const Point& a, const Point& b,
                                     const FirstHitOptions& options);

  private:
    Tape tape_;
    FirstHitOptions options_;
    PointEvaluator points_;
};

/// Where the segment leaves an obstacle it is inside (thesis Figure 6.13: entry and exit of a
/// path through a C-space obstacle) is the first hit of the complement, firstHit(!set, ...):
/// the complement is non-AIR exactly where the set is not SOLID.
///
/// The first non-AIR point of the segment from a to b, or nothing when the whole segment is
/// proven AIR. Dimensions neither point names are 0 along the segment (Point semantics).
/// Throws std::invalid_argument for a tolerance that is not positive and finite, or a
/// non-finite coordinate (naming its dimension).
std::optional<FirstHit> firstHit(const Set& set, const Point& a, const Point& b,
                                 const FirstHitOptions& options = {});
/// Shorthand: tolerance in t, surface tolerance 0.
std::optional<FirstHit> firstHit(const Set& set, const Point& a, const Point& b, double tolerance);

} // namespace orienteer::kernel
