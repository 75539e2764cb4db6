#include "llum/core/HeapTuning.h"

#ifdef __GLIBC__
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#endif

namespace llum {

// Mesa's software rasteriser allocates and frees its large per-draw vertex buffers on every
// frame. With glibc's defaults each one is a fresh mmap, and every frame pays a page fault
// per 4 KiB page (dear in a VM): the bunny's frame took 45 ms instead of 6. So freed memory
// stays in the heap for reuse, and the heap, grown in large steps, is marked for huge pages:
// the first frame faults 2 MiB at a time (a whole `llum render` of the bunny: 0.34 s ->
// 0.2 s here). LLUM_NO_HEAP_TUNING=1 turns this off.
void tuneHeap() {
#ifdef __GLIBC__
    if (std::getenv("LLUM_NO_HEAP_TUNING") != nullptr)
        return;
    constexpr std::size_t PAD = std::size_t(256) << 20, HUGE_PAGE = std::size_t(2) << 20;
    mallopt(M_MMAP_THRESHOLD, int(PAD));
    mallopt(M_TRIM_THRESHOLD, int(2 * PAD));
    mallopt(M_TOP_PAD, int(PAD));
    void* probe = std::malloc(PAD / 2); // grows the heap by 1.5 PAD, untouched
    const auto start = (reinterpret_cast<std::uintptr_t>(probe) + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
    const auto top = reinterpret_cast<std::uintptr_t>(sbrk(0));
    if (top > start)
        madvise(reinterpret_cast<void*>(start), top - start, MADV_HUGEPAGE); // advice only
    std::free(probe);
#endif
}

} // namespace llum
