# turf_core: what every room shares and nothing else: the configuration error type, parameter
# declarations (key, unit, range, default, doc), atomic file writes and the process settings of
# frame-streaming programs. No third-party deps.
add_library(turf_core
  src/params.cpp
  src/atomic_file.cpp
  src/process_tuning.cpp
)
add_library(turf::core ALIAS turf_core)
target_include_directories(turf_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(turf_core PRIVATE turf_warnings)
