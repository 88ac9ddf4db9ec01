cmake_minimum_required(VERSION 3.22)
project(turf VERSION 0.1.0 LANGUAGES CXX)

# turf: a Bullet + OSMesa sandbox for humanoid obstacle avoidance (see README.md).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
find_program(TURF_CCACHE ccache)
if(TURF_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # base_dir: paths inside the tree hash as relative, so clones at other paths share the cache
  set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${TURF_CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TURF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TURF_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TURF_BUILD_FUZZ "Build the fuzz targets (libFuzzer with clang, else a random-input driver)" OFF)
option(TURF_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
include(cmake/turf_sanitize.cmake)

# Warnings on for our own targets only (third-party headers are SYSTEM includes).
add_library(turf_warnings INTERFACE)
target_compile_options(turf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Bullet REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)

# Dependencies point down: core <- hal <- perception <- planning <- agents; hal <- world;
# scenarios (the library) on agents + world; apps (the program) on top.
add_subdirectory(core)
add_subdirectory(hal)
add_subdirectory(perception)
add_subdirectory(planning)
add_subdirectory(agents)
add_subdirectory(world)
add_subdirectory(monitor)
add_subdirectory(scenarios)
add_subdirectory(apps)

if(TURF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TURF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TURF_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
