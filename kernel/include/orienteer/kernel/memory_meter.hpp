#pragma once
// Heap bytes held through the global operator new, as the counting allocator counts them
// (CMake target orienteer_counting_allocator, linked into the programs: cspace, orienteer, the
// benches and the tests that check it). Without it in the program every figure here is
// std::nullopt: map files and benches then say "unavailable" rather than print a wrong number.
//
// A PeakScope answers "how much memory did this build take": the high-water mark of live bytes
// since the scope began, less the live bytes at its start, so a small build after a big one
// reports its own figure (the process's ru_maxrss keeps the big one for ever). The figures are
// process-wide: allocations of other threads running meanwhile count too. Memory taken by malloc
// directly (C libraries) is not counted.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace orienteer::kernel::memory {

/// True when the counting allocator is linked into this program.
bool counting();

/// Bytes held through operator new now, all threads.
std::optional<std::size_t> liveBytes();

/// Measures the peak heap use of what runs while it exists. Scopes may nest (an inner scope
/// does not hide its peak from the outer one); scopes on several threads at once see each
/// other's allocations.
class PeakScope {
  public:
    PeakScope();
    ~PeakScope();
    PeakScope(const PeakScope&) = delete;
    PeakScope& operator=(const PeakScope&) = delete;

    /// High-water mark of live bytes since construction, less the live bytes then (≥ 0).
    std::optional<std::size_t> peakBytes() const;

  private:
    std::int64_t start_ = 0, outerPeak_ = 0;
};

/// A byte count for map files and tables: megabytes with 3 significant digits, or
/// "unavailable" without the counting allocator.
std::string formatMegabytes(std::optional<std::size_t> bytes);

} // namespace orienteer::kernel::memory
