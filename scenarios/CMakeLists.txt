# turf_scenarios: scenario files, episode runner, metrics, reports; and the `turf` program.
file(GLOB TURF_SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(turf_scenarios ${TURF_SCENARIOS_SOURCES})
target_include_directories(turf_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(turf_scenarios PUBLIC turf_agents turf_world turf_hal_dynamixel yaml-cpp nlohmann_json::nlohmann_json
  opencv_core opencv_imgproc opencv_imgcodecs PRIVATE turf_warnings)

file(GLOB TURF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(turf ${TURF_CLI_SOURCES})
target_link_libraries(turf PRIVATE turf_scenarios CLI11::CLI11 turf_warnings)
if(TARGET turf_hal_dynamixel)
  target_link_libraries(turf PRIVATE turf_hal_dynamixel)
endif()
set_target_properties(turf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The default scenario is compiled in, so `turf run` works from any directory.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/slalom.yaml TURF_SLALOM_YAML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/embedded_scenario.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenario.cpp @ONLY)
target_sources(turf_scenarios PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenario.cpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slalom.yaml)
