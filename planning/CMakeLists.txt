# turf_planning: the Planner interface and registry, go-to-goal, potential field.
# OMPL will live only in planning/ompl/ (turf_planning_ompl, not built yet).
file(GLOB TURF_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(turf_planning ${TURF_PLANNING_SOURCES})
target_include_directories(turf_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(turf_planning PUBLIC turf_hal turf_perception PRIVATE turf_warnings)
