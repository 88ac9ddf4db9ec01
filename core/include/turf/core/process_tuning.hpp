// Process-wide settings for programs that render and stream camera frames (the turf program and
// the benchmarks). Measured on a 10-robot match (turf match scenarios/match_5v5.yaml, 8 s, this
// 2-core machine, outputs byte-identical with and without):
//  - glibc's malloc returns large freed blocks to the kernel (mmap threshold, heap trimming), so
//    a simulation that allocates and frees several 150-300 kB frames per tick, and llvmpipe's
//    per-frame buffers, took fresh zero pages (page faults, about 10% of the run in perf);
//  - Mesa's llvmpipe rasterizes on worker threads by default; for many small 320x240 frames the
//    hand-off costs more than it gains: rasterizing in the calling thread (LP_NUM_THREADS=0)
//    raised the real-time factor from 4.4 to 5.7. It also keeps a forked experiment worker
//    from inheriting a parent's idle rasterizer threads.
#pragma once

namespace turf::core {

/// Keeps blocks up to 64 MiB in the heap and the heap's top mapped up to 512 MiB (glibc
/// mallopt M_MMAP_THRESHOLD, M_TRIM_THRESHOLD), and sets LP_NUM_THREADS=0 unless the
/// environment already sets it (the user's choice wins). Call once, early in main(), before
/// any GL context exists; idempotent.
void tuneProcessForRendering();

}  // namespace turf::core
