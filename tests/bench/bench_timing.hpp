#pragma once
// Wall-clock timing shared by the table-printing benches (mapmakers_mesh_bench,
// mapmakers_multibody_bench, mapmakers_precise_bench).
#include <algorithm>
#include <chrono>
#include <vector>

namespace orienteer::bench {

/// Seconds on the steady clock.
inline double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// The middle value (the upper one of an even count); v must not be empty.
inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace orienteer::bench
