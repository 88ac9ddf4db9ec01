# turf_agents: walk engine, head control, behaviours, the Agent tick. Never links turf_world.
add_library(turf_agents
  src/agent.cpp
  src/balance.cpp
  src/dribble.cpp
  src/fall_detector.cpp
  src/game_state.cpp
  src/head_control.cpp
  src/joint_commands.cpp
  src/motion_player.cpp
  src/motion_supervisor.cpp
  src/roles.cpp
  src/vision.cpp
  src/walk_engine.cpp
)
add_library(turf::agents ALIAS turf_agents)
target_include_directories(turf_agents PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(turf_agents PUBLIC turf_core turf_hal turf_perception turf_planning
  turf_planning_ompl
  PRIVATE turf_warnings)
