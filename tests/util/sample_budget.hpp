#pragma once
// How many random samples a sampling test draws. Under ASan/UBSan (ORIENTEER_SANITIZE, which
// tests/CMakeLists.txt passes on as ORIENTEER_TEST_SANITIZED) the instrumented code runs several
// times slower; the sanitizers look for memory and undefined-behaviour errors, which every code
// path shows at any sample count, so those builds draw a tenth. The tests' thresholds are shares
// of the samples drawn, so they hold at either count.
#include <cstddef>

#ifndef ORIENTEER_TEST_SANITIZED
#define ORIENTEER_TEST_SANITIZED 0
#endif

namespace orienteer::test {

inline constexpr bool kSanitized = ORIENTEER_TEST_SANITIZED != 0;

/// `full` in a normal build, a tenth of it (at least 1) under the sanitizers.
constexpr std::size_t sampleBudget(std::size_t full) {
    return kSanitized ? (full / 10 > 0 ? full / 10 : 1) : full;
}

} // namespace orienteer::test
