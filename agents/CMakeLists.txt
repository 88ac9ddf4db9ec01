# turf_agents: walk engine, head control, behaviours, the Agent tick. Never links turf_world.
file(GLOB TURF_AGENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(turf_agents ${TURF_AGENTS_SOURCES})
target_include_directories(turf_agents PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(turf_agents PUBLIC turf_hal turf_perception turf_planning PRIVATE turf_warnings)
target_compile_definitions(turf_agents PRIVATE TURF_DATA_DIR="${PROJECT_SOURCE_DIR}/perception/data")
