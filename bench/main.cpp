// turf_bench's main: the process settings of the turf program (core/process_tuning.hpp), then
// Google Benchmark's usual flags and run.
#include <benchmark/benchmark.h>

#include "turf/core/process_tuning.hpp"

int main(int argc, char** argv) {
  turf::core::tuneProcessForRendering();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
