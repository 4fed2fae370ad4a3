#pragma once
// Interval evaluation of a tape (libfive's eval_interval; thesis §3.2.9): a conservative range
// of the potential over a box, containing the value PointEvaluator gives at every point of the
// box. The same evaluator prunes tapes to boxes (prune.hpp), reusing its scratch.
#include "orienteer/kernel/interval.hpp"
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/prune.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace orienteer::kernel {

/// Evaluates a box to a conservative interval and prunes tapes to boxes. Not thread-safe.
class IntervalEvaluator {
  public:
    IntervalEvaluator() = default;
    explicit IntervalEvaluator(Tape tape) : tape_(std::move(tape)) {}
    Interval eval(const Box& b) { return eval(tape_, b); }
    Interval eval(const Tape& t, const Box& b); ///< src/eval_interval.cpp
    /// The range over b and a tape valid inside b (see PruneMode), usually much shorter. The
    /// range is the one eval() gives, except that in PruneMode::Membership and ::Band it is that
    /// of the pruned tape. `tolerance`: Band's τ (prune.hpp). src/prune.cpp.
    std::pair<Interval, Tape> evalAndPrune(const Tape& t, const Box& b,
                                           PruneMode mode = PruneMode::Exact,
                                           double tolerance = 0.0);

  private:
    Tape tape_;
    std::vector<Interval> slots_, inputs_;
    std::vector<std::uint8_t> choice_;
    std::vector<double> fold_; ///< Band: the constant a folded clause becomes
};

} // namespace orienteer::kernel
