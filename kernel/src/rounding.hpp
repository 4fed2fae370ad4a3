#pragma once
// One-ulp outward steps for interval bounds (internal). NaN widens to the whole line.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace orienteer::kernel::detail {

inline double roundDown(double x) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (x != x) return -inf;
    if (x == -inf) return x;
    if (x == 0) return -std::numeric_limits<double>::denorm_min();
    auto u = std::bit_cast<std::uint64_t>(x);
    return std::bit_cast<double>(x > 0 ? u - 1 : u + 1);
}

inline double roundUp(double x) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (x != x) return inf;
    if (x == inf) return x;
    if (x == 0) return std::numeric_limits<double>::denorm_min();
    auto u = std::bit_cast<std::uint64_t>(x);
    return std::bit_cast<double>(x > 0 ? u + 1 : u - 1);
}

} // namespace orienteer::kernel::detail
