#pragma once
// Batch evaluation of a tape (libfive's eval_array): many points in one pass over the tape,
// structure of arrays, in blocks of kBlock points. Each clause's opcode is dispatched once per
// block and its loop over the block is vectorised by the compiler. Values are those of
// PointEvaluator (eval_point.hpp) bit for bit.
#include "orienteer/kernel/point.hpp"
#include "orienteer/kernel/tape.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace orienteer::kernel {

/// Evaluates many points at once. Not thread-safe; one per thread.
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

} // namespace orienteer::kernel
