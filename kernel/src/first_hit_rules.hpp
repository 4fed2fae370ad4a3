#pragma once
// The rules the two first-hit searches share (internal): kernel::firstHit over a set's tape
// (first_hit.cpp) and LineTracer over a tape read along a line (line_hit.cpp). One copy, so
// that the two report the same hit.
#include "orienteer/kernel/first_hit.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace orienteer::kernel::detail {

/// Below this many clauses a piece's code is evaluated without building a pruned copy.
constexpr std::size_t kFirstHitPruneAbove = 24;
/// How many tolerance-wide leaves past an unconfirmed candidate are searched for a confirmed
/// hit (a segment meeting a surface at a shallow angle has undecided leaves before it).
constexpr double kFirstHitConfirmWindow = 256;

inline void checkFirstHitOptions(const FirstHitOptions& options) {
    if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
        throw std::invalid_argument("firstHit: tolerance must be positive and finite");
    if (!std::isfinite(options.surfaceTolerance) || options.surfaceTolerance < 0.0)
        throw std::invalid_argument("firstHit: surface tolerance must be finite and >= 0");
}

} // namespace orienteer::kernel::detail
