// Process-wide allocator settings for programs that stream camera frames (the turf program and
// the benchmarks). glibc's malloc returns large freed blocks to the kernel (mmap threshold,
// heap trimming); a simulation that allocates and frees several 150-300 kB frames per tick,
// and llvmpipe's per-frame buffers, then takes fresh zero pages (page faults) every frame.
// Measured with perf on a 10-robot match: about 10% of the run in page faults before.
#pragma once

namespace turf::core {

/// Keeps blocks up to 64 MiB in the heap and the heap's top mapped up to 512 MiB (glibc
/// mallopt M_MMAP_THRESHOLD, M_TRIM_THRESHOLD). Call once, early in main(); idempotent.
void keepFrameBuffersMapped();

}  // namespace turf::core
