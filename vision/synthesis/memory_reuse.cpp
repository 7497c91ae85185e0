#include "vision/synthesis/memory_reuse.hpp"

#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace aisketch {

void reuse_freed_memory() {
  static std::once_flag once;
  std::call_once(once, [] {
#if defined(__GLIBC__)
    mallopt(M_MMAP_MAX, 0);              // big blocks from the heap, which free() keeps for reuse
    mallopt(M_TRIM_THRESHOLD, 1 << 30);  // and the heap is not shrunk after each of them
#endif
  });
}

}  // namespace aisketch
