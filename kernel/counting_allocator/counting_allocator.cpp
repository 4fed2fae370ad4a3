// The counting allocator: replaces every form of the global operator new/delete (plain, array,
// nothrow, sized, aligned) with malloc/free plus a count of the bytes held, so that a program
// linking it can tell a map build's own peak heap use (kernel/memory_meter.hpp) where the
// process's ru_maxrss tells only its lifetime peak. Link it (target orienteer_counting_allocator)
// into executables only, never into a library.
//
// Counting is by the size of malloc's chunk, the same figure at allocation and release, so
// unsized deletes need no header (heldBytes below). Each thread keeps a running balance and its
// high-water mark since it last published, and adds the balance to the shared counter with one
// relaxed atomic once it exceeds kBatch either way: the hot path of a construction touches no
// shared cache line. Publishing raises the shared peak to the shared figure then plus the
// thread's own high-water mark, so a single-threaded peak is exact; with several threads each
// may be kBatch off. The meter flushes its own thread before it reads.
#include "../src/heap_counters.hpp"

#include <malloc.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr std::int64_t kBatch = 64 * 1024;

constinit OrienteerHeapCounters counters;
constinit thread_local std::int64_t balance = 0; ///< bytes not yet added to counters.live
constinit thread_local std::int64_t high = 0;    ///< max of balance since the last publish

[[gnu::noinline]] void publish();

/// Publishes a thread's balance when it ends (registered at its first publish: the hot path
/// carries no thread_local with a destructor).
struct ExitFlush {
    ~ExitFlush() {
        if (balance != 0 || high != 0) publish();
    }
};

void publish() {
    thread_local ExitFlush atExit;
    (void)atExit;
    const std::int64_t b = balance, h = high;
    balance = 0;
    high = 0;
    const std::int64_t top = counters.live.fetch_add(b, std::memory_order_relaxed) + h;
    std::int64_t peak = counters.peak.load(std::memory_order_relaxed);
    while (top > peak &&
           !counters.peak.compare_exchange_weak(peak, top, std::memory_order_relaxed)) {
    }
}

inline void account(std::int64_t delta) {
    const std::int64_t b = balance + delta;
    balance = b;
    if (b > high) high = b;
    if (b >= kBatch || b <= -kBatch) publish();
}

void flushThread() {
    if (balance != 0 || high != 0) publish();
}

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
/// glibc's chunk layout (malloc/malloc.c, "chunk representation"): the word before the user
/// pointer holds the chunk's size and three flag bits, unchanged while the chunk is allocated.
/// One load from the line the caller is about to use, where malloc_usable_size also reads the
/// next chunk's header. Checked once against malloc_usable_size (another malloc preloaded, or a
/// different layout, falls back to it for the whole run).
std::size_t sizeWord(const void* p) {
    // Through an integer: the word lies before the allocation the compiler knows of.
    return *reinterpret_cast<const std::size_t*>(reinterpret_cast<std::uintptr_t>(p) -
                                                 sizeof(std::size_t));
}
std::size_t chunkSize(const void* p) {
    return sizeWord(p) & ~std::size_t{7};
}
[[gnu::cold, gnu::noinline]] bool chunkSizeReadable() {
    constexpr std::size_t kMmapped = 2; // IS_MMAPPED: the chunk carries no trailing size word
    for (std::size_t n : {24u, 1000u, 300000u}) {
        void* q = std::malloc(n);
        if (!q) return false;
        const std::size_t overhead = sizeWord(q) & kMmapped ? 16 : 8;
        const bool agrees = chunkSize(q) == malloc_usable_size(q) + overhead;
        std::free(q);
        if (!agrees) return false;
    }
    return true;
}
/// 1 chunk sizes are readable, 0 not, -1 not yet checked (racing first checks agree).
constinit std::atomic<int> readable{-1};
[[gnu::cold, gnu::noinline]] std::size_t heldBytesFirst(void* p) { // not const: nothing is read
    int r = readable.load(std::memory_order_relaxed);
    if (r < 0) {
        r = chunkSizeReadable() ? 1 : 0;
        readable.store(r, std::memory_order_relaxed);
    }
    return r ? chunkSize(p) : malloc_usable_size(p);
}
inline std::size_t heldBytes(void* p) {
    if (readable.load(std::memory_order_relaxed) > 0) [[likely]]
        return chunkSize(p);
    return heldBytesFirst(p);
}
#else
inline std::size_t heldBytes(void* p) {
    return malloc_usable_size(p);
}
#endif

constexpr std::size_t kPlain = alignof(std::max_align_t);

/// Over-aligned requests, and the new-handler loop when malloc fails (kept out of the fast path,
/// whose prologue would otherwise save every register this needs).
[[gnu::noinline]] void* allocateSlow(std::size_t size, std::size_t alignment, bool nothrow) {
    for (;;) {
        void* p = nullptr;
        if (alignment <= kPlain) {
            p = std::malloc(size);
        } else if (posix_memalign(&p, alignment, size) != 0) {
            p = nullptr;
        }
        if (p) {
            account(static_cast<std::int64_t>(heldBytes(p)));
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

inline void* allocate(std::size_t size, std::size_t alignment, bool nothrow) {
    if (size == 0) size = 1;
    if (alignment <= kPlain) [[likely]] {
        if (void* p = std::malloc(size)) [[likely]] {
            account(static_cast<std::int64_t>(heldBytes(p)));
            return p;
        }
    }
    return allocateSlow(size, alignment, nothrow);
}

inline void release(void* p) noexcept {
    if (!p) return;
    account(-static_cast<std::int64_t>(heldBytes(p)));
    std::free(p);
}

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
