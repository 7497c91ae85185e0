// libtorch frees each large activation straight back to the OS (glibc serves big blocks with mmap),
// so every layer faults its output's pages in anew; on a 2-core VM that was most of a synthesis's
// time. Once per process, big blocks are taken from the heap and kept.
// For one-shot commands, the trainers and the benchmarks; not for the many-threaded station, whose
// per-thread heaps would each keep their peak. The heap's first part is also marked for transparent
// huge pages (madvise; the kernel's default "madvise" mode honours it), and every thread allocates from
// it, so a cold process faults its activations and the 65 MB landmark model in 2 MB pages instead of
// 4 kB ones (each fault costs microseconds; the landmark model alone has sixteen thousand 4 kB pages).
#pragma once

#include <cstddef>

namespace aisketch {

constexpr std::size_t kHeapReserveBytes = std::size_t(768) << 20;  // bytes of heap advised for huge pages

// Idempotent; the process then keeps its peak heap (a few hundred MB for synthesis) instead of
// returning it. A no-op where the C library is not glibc.
void reuse_freed_memory();

}  // namespace aisketch
