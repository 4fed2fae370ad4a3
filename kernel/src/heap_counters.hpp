#pragma once
// The link between the counting allocator (kernel/counting_allocator/, which replaces the global
// operator new/delete) and memory_meter.cpp. The allocator defines orienteer_heap_counters() and
// orienteer_heap_flush(); the meter declares them weak, so a program without the allocator
// sees a null function and reports "unavailable" instead of a wrong number.
#include <atomic>
#include <cstdint>

extern "C" {

struct OrienteerHeapCounters {
    std::atomic<std::int64_t> live{0}; ///< bytes held through operator new, all threads
    std::atomic<std::int64_t> peak{0}; ///< high-water mark of `live` since the last reset
};

OrienteerHeapCounters* orienteer_heap_counters();
/// Adds the calling thread's not yet counted bytes to `live` (see counting_allocator.cpp).
void orienteer_heap_flush();
}
