#include "vision/memory_reuse.hpp"

#include <cstdint>
#include <cstdlib>
#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace aisketch {

void reuse_freed_memory() {
  static std::once_flag once;
  std::call_once(once, [] {
#if defined(__GLIBC__)
    mallopt(M_MMAP_MAX, 0);                                    // big blocks from the heap, which free() keeps for reuse
    mallopt(M_TRIM_THRESHOLD, kHeapReserveBytes + (1 << 28));  // and the heap is not shrunk after each of them
    mallopt(M_ARENA_MAX, 1);  // threads too (the face models' loaders) allocate from that one heap
    // Reserve the heap's first kHeapReserveBytes (address space only, nothing is touched) and ask
    // for transparent huge pages there: the first synthesis then faults its activations in 2 MB at a
    // time instead of 4 kB (bench_cold_draw measures what a cold draw spends).
    if (void* p = std::malloc(kHeapReserveBytes)) {
      constexpr std::uintptr_t kPage = 2u << 20;
      const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + kPage - 1) & ~(kPage - 1);
      const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + kHeapReserveBytes) & ~(kPage - 1);
      if (end > begin)
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // a hint; ignored where THP is off
      std::free(p);
    }
#endif
  });
}

}  // namespace aisketch
