#pragma once
// The least change of the free DOFs that keeps a drive's active constraints from closing, shared
// by the drive over precise maps (drive.cpp) and over cell trees (drive_cells.cpp).
#include <Eigen/Dense>

#include <optional>

namespace orienteer::mapmakers::detail {

/// The least-norm x with A x ≥ b (rows of A: constraints), or nothing when none exists. Exact
/// for the handful of rows a drive meets (every subset of up to 14 rows is tried).
std::optional<Eigen::VectorXd> leastChange(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

} // namespace orienteer::mapmakers::detail
