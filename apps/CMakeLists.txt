# turf_apps: the application layer on top of the scenario library: the serial-bus backend, runs
# on hardware, the perception evaluator, experiment orchestration, data paths. And the `turf`
# program (apps/cli/), a thin command line over it.
add_library(turf_apps
  src/consistency.cpp
  src/data_paths.cpp
  src/experiment.cpp
  src/experiment_plan.cpp
  src/experiment_report.cpp
  src/experiment_run.cpp
  src/game_control.cpp
  src/hw_run.cpp
  src/monitoring.cpp
  src/perception_eval.cpp
  src/serial_bus_bridge.cpp
)
add_library(turf::apps ALIAS turf_apps)
target_include_directories(turf_apps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(turf_apps
  PUBLIC turf_scenarios turf_monitor turf_hal_dynamixel turf_hal_gamecontroller
  PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs turf_warnings)

add_executable(turf
  cli/main.cpp
  cli/cli_util.cpp
  cli/cmd_compare.cpp
  cli/cmd_consistency.cpp
  cli/cmd_experiment.cpp
  cli/cmd_hw.cpp
  cli/cmd_lut.cpp
  cli/cmd_match.cpp
  cli/cmd_params.cpp
  cli/cmd_perception_eval.cpp
  cli/cmd_replay.cpp
  cli/cmd_run.cpp
)
target_link_libraries(turf PRIVATE turf_apps CLI11::CLI11 opencv_core opencv_imgproc
  opencv_imgcodecs turf_warnings)
set_target_properties(turf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Data the program finds beside itself (apps/data_paths.hpp): build tree and install tree.
configure_file(${PROJECT_SOURCE_DIR}/perception/data/sim_default.lut
  ${PROJECT_BINARY_DIR}/share/turf/sim_default.lut COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/perception/data/sim_lighting.lut
  ${PROJECT_BINARY_DIR}/share/turf/sim_lighting.lut COPYONLY)
install(TARGETS turf RUNTIME DESTINATION bin)
install(FILES ${PROJECT_SOURCE_DIR}/perception/data/sim_default.lut
  ${PROJECT_SOURCE_DIR}/perception/data/sim_lighting.lut DESTINATION share/turf)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION share/turf/scenarios
  FILES_MATCHING PATTERN "*.yaml" PATTERN "include" EXCLUDE PATTERN "src" EXCLUDE)
