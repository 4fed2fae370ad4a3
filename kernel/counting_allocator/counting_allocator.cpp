// The counting allocator: replaces every form of the global operator new/delete (plain, array,
// nothrow, sized, aligned) with malloc/free plus a count of the bytes held, so that a program
// linking it can tell a map build's own peak heap use (kernel/memory_meter.hpp) where the
// process's ru_maxrss tells only its lifetime peak. Link it (target orienteer_counting_allocator)
// into executables only, never into a library.
//
// Counting is by malloc_usable_size, the same figure at allocation and release, so unsized
// deletes need no header. Each thread keeps a running balance and adds it to the shared counter
// with one relaxed atomic once it exceeds kBatch either way: the hot path of a construction
// (hash-consing allocates a node per lookup) touches no shared cache line. The shared figures
// are therefore exact to kBatch bytes per thread; the meter flushes its own thread's balance so a
// single-threaded measurement is exact.
#include "../src/heap_counters.hpp"

#include <malloc.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

constexpr std::int64_t kBatch = 16 * 1024;

constinit OrienteerHeapCounters counters;
constinit thread_local std::int64_t balance = 0;

void publish(std::int64_t delta) {
    const std::int64_t live = counters.live.fetch_add(delta, std::memory_order_relaxed) + delta;
    std::int64_t peak = counters.peak.load(std::memory_order_relaxed);
    while (live > peak &&
           !counters.peak.compare_exchange_weak(peak, live, std::memory_order_relaxed)) {
    }
}

inline void account(std::int64_t delta) {
    const std::int64_t b = balance + delta;
    if (b < kBatch && b > -kBatch) {
        balance = b;
        return;
    }
    balance = 0;
    publish(b);
}

void flushThread() {
    const std::int64_t b = balance;
    balance = 0;
    if (b != 0) publish(b);
}

void* allocate(std::size_t size, std::size_t alignment, bool nothrow) {
    if (size == 0) size = 1;
    for (;;) {
        void* p = nullptr;
        if (alignment <= alignof(std::max_align_t)) {
            p = std::malloc(size);
        } else if (posix_memalign(&p, alignment, size) != 0) {
            p = nullptr;
        }
        if (p) {
            account(static_cast<std::int64_t>(malloc_usable_size(p)));
            return p;
        }
        std::new_handler handler = std::get_new_handler();
        if (!handler) {
            if (nothrow) return nullptr;
            throw std::bad_alloc();
        }
        if (nothrow) {
            try {
                handler();
            } catch (...) {
                return nullptr;
            }
        } else {
            handler();
        }
    }
}

void release(void* p) noexcept {
    if (!p) return;
    account(-static_cast<std::int64_t>(malloc_usable_size(p)));
    std::free(p);
}

constexpr std::size_t kPlain = alignof(std::max_align_t);

} // namespace

extern "C" OrienteerHeapCounters* orienteer_heap_counters() {
    return &counters;
}
extern "C" void orienteer_heap_flush() {
    flushThread();
}

// clang-format off
void* operator new(std::size_t n) { return allocate(n, kPlain, false); }
void* operator new[](std::size_t n) { return allocate(n, kPlain, false); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, kPlain, true); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, kPlain, true); }
void* operator new(std::size_t n, std::align_val_t a) { return allocate(n, static_cast<std::size_t>(a), false); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate(n, static_cast<std::size_t>(a), false); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return allocate(n, static_cast<std::size_t>(a), true); }
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return allocate(n, static_cast<std::size_t>(a), true); }

void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
// clang-format on
