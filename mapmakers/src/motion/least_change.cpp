#include "least_change.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace orienteer::mapmakers::detail {

// The optimum is the least-norm solution of the equalities of its active rows, so the least-norm
// feasible one among every subset's is it (exact; the cones met here have a handful of rows).
std::optional<Eigen::VectorXd> leastChange(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
    const Eigen::Index m = A.rows(), f = A.cols();
    const double slack = 1e-12 * (1 + (m > 0 ? b.cwiseAbs().maxCoeff() : 0.0));
    auto feasible = [&](const Eigen::VectorXd& x) {
        return m == 0 || ((A * x - b).array() >= -slack).all();
    };
    if (f == 0)
        return feasible(Eigen::VectorXd()) ? std::optional(Eigen::VectorXd()) : std::nullopt;
    std::optional<Eigen::VectorXd> best;
    if (feasible(Eigen::VectorXd::Zero(f))) return Eigen::VectorXd::Zero(f);
    const Eigen::Index rows = std::min<Eigen::Index>(m, 14);
    for (std::uint32_t mask = 1; mask < (1u << rows); ++mask) {
        std::vector<Eigen::Index> idx;
        for (Eigen::Index i = 0; i < rows; ++i)
            if (mask & (1u << i)) idx.push_back(i);
        if (static_cast<Eigen::Index>(idx.size()) > f) continue;
        Eigen::MatrixXd As(idx.size(), f);
        Eigen::VectorXd bs(idx.size());
        for (std::size_t k = 0; k < idx.size(); ++k) {
            As.row(k) = A.row(idx[k]);
            bs(k) = b(idx[k]);
        }
        const Eigen::VectorXd x = As.completeOrthogonalDecomposition().solve(bs);
        if (!((As * x - bs).cwiseAbs().array() <= slack + 1e-9 * x.norm()).all()) continue;
        if (feasible(x) && (!best || x.squaredNorm() < best->squaredNorm())) best = x;
    }
    return best;
}

std::optional<Eigen::VectorXd> leastFreeChange(std::span<const std::span<const double>> normals,
                                               std::span<const double> rate,
                                               std::span<const std::size_t> free,
                                               std::span<const FreeRange> ranges,
                                               std::span<const double> q) {
    const Eigen::Index f = static_cast<Eigen::Index>(free.size());
    // Rows: normal_F · x ≥ −normal · rate (the constraint does not close), and a free DOF at an
    // end of its range cannot go beyond it.
    std::vector<Eigen::VectorXd> rows;
    std::vector<double> rhs;
    for (const std::span<const double> normal : normals) {
        Eigen::VectorXd r(f);
        for (Eigen::Index j = 0; j < f; ++j)
            r(j) = normal[free[j]];
        double b = 0;
        for (std::size_t k = 0; k < rate.size(); ++k)
            b -= normal[k] * rate[k];
        rows.push_back(r);
        rhs.push_back(b);
    }
    for (Eigen::Index j = 0; j < f; ++j) {
        const FreeRange& d = ranges[j];
        if (d.wraps) continue;
        const double eps = 1e-12 * std::max(1.0, d.hi - d.lo);
        for (int side : {-1, 1})
            if ((side < 0 ? q[free[j]] - d.lo : d.hi - q[free[j]]) <= eps) {
                Eigen::VectorXd r = Eigen::VectorXd::Zero(f);
                r(j) = side < 0 ? 1 : -1;
                rows.push_back(r);
                rhs.push_back(0);
            }
    }
    Eigen::MatrixXd A(rows.size(), f);
    Eigen::VectorXd b(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        A.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
        b(static_cast<Eigen::Index>(i)) = rhs[i];
    }
    return leastChange(A, b);
}

} // namespace orienteer::mapmakers::detail
