# One test binary for the whole tree (2-core machine: few binaries, one link).
find_package(GTest REQUIRED)
set(TURF_TEST_SOURCES
  apps/gamecontroller_match_test.cpp
  apps/monitor_test.cpp
  agents/agent_test.cpp
  agents/telemetry_test.cpp
  agents/motion_player_test.cpp
  agents/fall_detector_test.cpp
  agents/game_state_test.cpp
  agents/balance_test.cpp
  agents/dribble_test.cpp
  agents/walk_engine_test.cpp
  hal/dynamixel_bus_test.cpp
  hal/dynamixel_codec_test.cpp
  hal/dynamixel_control_loop_test.cpp
  hal/dynamixel_emulator_strict_test.cpp
  hal/dynamixel_emulator_test.cpp
  hal/dynamixel_model_test.cpp
  hal/dynamixel_pty_test.cpp
  hal/dynamixel_robot_test.cpp
  hal/dynamixel_servo_setup_test.cpp
  hal/dynamixel_transport_test.cpp
  hal/gamecontroller_codec_test.cpp
  hal/gamecontroller_udp_test.cpp
  hal/gamecontroller_watchdog_test.cpp
  hal/kinematics_test.cpp
  perception/ball_test.cpp
  perception/color_table_test.cpp
  perception/color_training_test.cpp
  perception/free_space_test.cpp
  perception/ground_projection_test.cpp
  perception/obstacles_test.cpp
  perception/occupancy_grid_test.cpp
  planning/navigation_field_test.cpp
  planning/ompl_planner_test.cpp
  planning/planner_registry_test.cpp
  planning/potential_field_test.cpp
  planning/stuck_detector_test.cpp
  scenarios/episode_test.cpp
  scenarios/consistency_test.cpp
  scenarios/dribble_episode_test.cpp
  scenarios/experiment_run_test.cpp
  scenarios/experiment_test.cpp
  scenarios/fidelity_test.cpp
  scenarios/match_test.cpp
  scenarios/scenario_loading_test.cpp
  scenarios/serial_bus_episode_test.cpp
  scenarios/shipped_colour_table_test.cpp
  scenarios/trajectory_compare_test.cpp
  scenarios/walk_realism_scenario_test.cpp
  world/dynamic_agent_test.cpp
  world/dynamic_humanoid_test.cpp
  world/world_contact_test.cpp
  world/world_determinism_test.cpp
  world/world_kinematic_test.cpp
  world/world_render_test.cpp
  world/camera_realism_test.cpp
  world/world_walk_odometry_test.cpp
  world/world_walk_realism_test.cpp
)
# Guard: a test file that exists but is not listed would silently never run.
file(GLOB_RECURSE TURF_TEST_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(f IN LISTS TURF_TEST_FILES)
  if(NOT f IN_LIST TURF_TEST_SOURCES)
    message(FATAL_ERROR "tests/${f} is not listed in tests/CMakeLists.txt")
  endif()
endforeach()
add_executable(turf_tests ${TURF_TEST_SOURCES})
target_link_libraries(turf_tests PRIVATE turf_apps turf_hal_gamecontroller GTest::gtest
  GTest::gtest_main opencv_core opencv_imgcodecs turf_warnings)
target_compile_definitions(turf_tests PRIVATE
  TURF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TURF_CLI="$<TARGET_FILE:turf>")
add_dependencies(turf_tests turf)  # the GameController tests run the program
include(GoogleTest)
gtest_discover_tests(turf_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The command line refuses bad input with exit 2 and stops cleanly on signals.
add_test(NAME cli.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.sh
  $<TARGET_FILE:turf>)

# The README's and docs' example commands print what the text says (scripts/docs_check.sh).
add_test(NAME docs.check COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/docs_check.sh
  ${PROJECT_BINARY_DIR})
set_tests_properties(docs.check PROPERTIES TIMEOUT 300)

# The documented recipe (perception/data/README.md) rebuilds the shipped colour table byte for
# byte.
add_test(NAME lut.recipe COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/lut_recipe_test.sh
  $<TARGET_FILE:turf> ${PROJECT_SOURCE_DIR})
set_tests_properties(lut.recipe PROPERTIES TIMEOUT 300)
# ... and the lighting-robust table from the realistic camera (issue 12 item 2).
add_test(NAME lut.recipe_lighting COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/lut_recipe_test.sh
  $<TARGET_FILE:turf> ${PROJECT_SOURCE_DIR} lut-recipe-lighting sim_lighting.lut)
set_tests_properties(lut.recipe_lighting PROPERTIES TIMEOUT 300)

# `turf experiment`: workers, Ctrl-C and resume, refusals, OMPL's log through ompl-demos' parser.
add_test(NAME cli.experiment COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/experiment_test.sh
  $<TARGET_FILE:turf> ${PROJECT_SOURCE_DIR})

# `turf consistency`: one start, two seeds, every condition; the report's rows and verdict.
add_test(NAME cli.consistency COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/consistency_test.sh
  $<TARGET_FILE:turf> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.consistency PROPERTIES TIMEOUT 300)

# `turf experiment --slurm --submit` on a one-node Slurm cluster started by the script (root, Debian
# slurm-wlm + munge: `scripts/setup.sh ci-tools`); registered only where those are installed.
find_program(TURF_SLURMCTLD slurmctld PATHS /usr/sbin NO_CACHE)  # not cached: CI-only tool,
find_program(TURF_MUNGED munged PATHS /usr/sbin NO_CACHE)       # kept out of check_deps.sh
if(TURF_SLURMCTLD AND TURF_MUNGED)
  add_test(NAME cli.slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/slurm_test.sh
    $<TARGET_FILE:turf> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.slurm PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
endif()

# The live monitor in headless chromium and a recording read back with @mcap/core (issue 14;
# tests/browser/, npm packages installed by `scripts/setup.sh test`; skipped without them).
add_test(NAME browser.monitor COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh monitor
  $<TARGET_FILE:turf> ${PROJECT_BINARY_DIR}/browser_test)
add_test(NAME browser.mcap COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh mcap
  $<TARGET_FILE:turf> ${PROJECT_BINARY_DIR}/browser_test)
set_tests_properties(browser.monitor browser.mcap PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE)
