// libtorch frees each large activation straight back to the OS (glibc serves big blocks with mmap),
// so every layer faults its output's pages in anew; on the 2-core VM that was most of a synthesis
// (2.4 s of 2.8 s at 768 × 1020). Once per process, big blocks are taken from the heap and kept.
// For one-shot commands, the trainers and the benchmarks; not for the many-threaded station, whose
// per-thread heaps would each keep their peak.
#pragma once

namespace aisketch {

// Idempotent; the process then keeps its peak heap (a few hundred MB for synthesis) instead of
// returning it. A no-op where the C library is not glibc.
void reuse_freed_memory();

}  // namespace aisketch
