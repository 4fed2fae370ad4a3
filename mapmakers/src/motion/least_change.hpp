#pragma once
// The least change of the free DOFs that keeps a drive's active constraints from closing, shared
// by the drive over precise maps (drive.cpp) and over cell trees (drive_cells.cpp).
#include <Eigen/Dense>

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace orienteer::mapmakers::detail {

/// The least-norm x with A x ≥ b (rows of A: constraints), or nothing when none exists. Exact
/// for the handful of rows a drive meets (every subset of up to 14 rows is tried).
std::optional<Eigen::VectorXd> leastChange(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

/// The range of a free DOF; one that wraps (a periodic angle) has no end to be held at.
struct FreeRange {
    double lo = 0, hi = 0;
    bool wraps = false;
};

/// The least change x of the free DOFs (DOF indices `free`, their ranges `ranges`) that keeps
/// every active constraint from closing, normal · (rate + x) ≥ 0 with `rate` the driven DOFs'
/// velocity (every normal and rate per DOF), a free DOF at an end of its range held there (at q).
/// Nothing when no such change exists.
std::optional<Eigen::VectorXd> leastFreeChange(std::span<const std::span<const double>> normals,
                                               std::span<const double> rate,
                                               std::span<const std::size_t> free,
                                               std::span<const FreeRange> ranges,
                                               std::span<const double> q);

} // namespace orienteer::mapmakers::detail
