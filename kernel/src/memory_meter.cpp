#include "orienteer/kernel/memory_meter.hpp"

#include "heap_counters.hpp"

#include <algorithm>
#include <sstream>

// Weak: null unless the counting allocator is linked into the program (heap_counters.hpp).
#pragma weak orienteer_heap_counters
#pragma weak orienteer_heap_flush

namespace orienteer::kernel::memory {
namespace {

OrienteerHeapCounters* counters() {
    if (!orienteer_heap_counters) return nullptr;
    orienteer_heap_flush(); // this thread's balance, so a single-threaded figure is exact
    return orienteer_heap_counters();
}

} // namespace

bool counting() {
    return orienteer_heap_counters != nullptr;
}

std::optional<std::size_t> liveBytes() {
    OrienteerHeapCounters* c = counters();
    if (!c) return std::nullopt;
    return static_cast<std::size_t>(std::max<std::int64_t>(0, c->live.load()));
}

PeakScope::PeakScope() {
    OrienteerHeapCounters* c = counters();
    if (!c) return;
    start_ = c->live.load();
    // Restart the high-water mark here, remembering the enclosing scope's for the destructor.
    outerPeak_ = c->peak.exchange(start_);
}

PeakScope::~PeakScope() {
    OrienteerHeapCounters* c = counters();
    if (!c) return;
    std::int64_t peak = c->peak.load();
    while (peak < outerPeak_ && !c->peak.compare_exchange_weak(peak, outerPeak_)) {
    }
}

std::optional<std::size_t> PeakScope::peakBytes() const {
    OrienteerHeapCounters* c = counters();
    if (!c) return std::nullopt;
    return static_cast<std::size_t>(std::max<std::int64_t>(0, c->peak.load() - start_));
}

std::string formatMegabytes(std::optional<std::size_t> bytes) {
    if (!bytes) return "unavailable";
    std::ostringstream o;
    o.precision(3);
    o << static_cast<double>(*bytes) / (1024.0 * 1024.0);
    return o.str();
}

} // namespace orienteer::kernel::memory
