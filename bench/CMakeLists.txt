# One benchmark binary: `turf_bench` (Google Benchmark), Release build.
find_package(benchmark REQUIRED)
set(TURF_BENCH_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dynamic_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/episode_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/match_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/perception_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planner_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world_bench.cpp
)
if(TURF_BENCH_SOURCES)
  add_executable(turf_bench ${TURF_BENCH_SOURCES})
  target_link_libraries(turf_bench PRIVATE turf_apps benchmark::benchmark
    turf_warnings)
  target_compile_definitions(turf_bench PRIVATE TURF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
