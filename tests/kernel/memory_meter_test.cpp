// The memory meter over the counting allocator (kernel_tests links it): a scope reports the peak
// of what ran inside it, measured from its own start, not the process's lifetime peak.
#include "orienteer/kernel/memory_meter.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

using namespace orienteer::kernel::memory;

namespace {

constexpr std::size_t kMiB = 1024 * 1024;

// Allocates and touches `bytes`, then frees them.
void build(std::size_t bytes) {
    auto block = std::make_unique<char[]>(bytes);
    std::memset(block.get(), 1, bytes);
    asm volatile("" : : "g"(block.get()) : "memory"); // the allocation is not elided
    ASSERT_EQ(block[bytes - 1], 1);
}

std::size_t peakOf(std::size_t bytes) {
    const PeakScope scope;
    build(bytes);
    return scope.peakBytes().value();
}

} // namespace

TEST(MemoryMeter, CountsWhenTheAllocatorIsLinked) {
    ASSERT_TRUE(counting());
    const std::size_t before = liveBytes().value();
    auto block = std::make_unique<char[]>(8 * kMiB);
    asm volatile("" : : "g"(block.get()) : "memory");
    EXPECT_GE(liveBytes().value(), before + 8 * kMiB);
    block.reset();
    EXPECT_LT(liveBytes().value(), before + kMiB);
}

TEST(MemoryMeter, ABuildReportsAtLeastWhatItAllocated) {
    EXPECT_GE(peakOf(64 * kMiB), 64 * kMiB);
}

TEST(MemoryMeter, ASmallerBuildAfterABigOneReportsTheSmallerFigure) {
    const std::size_t big = peakOf(64 * kMiB);
    const std::size_t small = peakOf(2 * kMiB);
    EXPECT_GE(big, 64 * kMiB);
    EXPECT_GE(small, 2 * kMiB);
    EXPECT_LT(small, 3 * kMiB); // the process's lifetime peak would say 64 MiB again
}

TEST(MemoryMeter, NestedScopesEachSeeTheirOwnPeak) {
    const PeakScope outer;
    build(32 * kMiB);
    std::size_t inner = 0;
    {
        const PeakScope scope;
        build(4 * kMiB);
        inner = scope.peakBytes().value();
    }
    EXPECT_GE(inner, 4 * kMiB);
    EXPECT_LT(inner, 5 * kMiB);
    EXPECT_GE(outer.peakBytes().value(), 32 * kMiB); // not hidden by the inner scope
}

TEST(MemoryMeter, FormatsMegabytesOrUnavailable) {
    EXPECT_EQ(formatMegabytes(std::nullopt), "unavailable");
    EXPECT_EQ(formatMegabytes(3 * kMiB / 2), "1.5");
}
