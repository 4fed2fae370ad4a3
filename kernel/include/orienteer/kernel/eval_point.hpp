#pragma once
// Point evaluation of a tape (libfive's eval_point): the potential at one point, clause by
// clause in tape order. The same value, bit for bit, as the tree walk of evaluate.hpp, the
// batch evaluator (eval_batch.hpp) and the query tape (query_tape.hpp): every one applies an
// opcode through the kernel's one dispatch.
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/tape.hpp"

#include <utility>
#include <vector>

namespace orienteer::kernel {

/// Evaluates one point at a time. Not thread-safe (scratch); one per thread.
class PointEvaluator {
  public:
    PointEvaluator() = default;
    explicit PointEvaluator(Tape tape) : tape_(std::move(tape)) {}
    double eval(const Point& p) { return eval(tape_, p); }
    /// The potential of t at p; a dimension p does not set reads 0 (thesis §3.4.3).
    double eval(const Tape& t, const Point& p);
    const Tape& tape() const { return tape_; }

  private:
    Tape tape_;
    std::vector<double> slots_, inputs_;
};

} // namespace orienteer::kernel
