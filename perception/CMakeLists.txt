# turf_perception: colour table, labelling, free-space contours, ground projection,
# occupancy grid, obstacles, ball.
file(GLOB TURF_PERCEPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(turf_perception ${TURF_PERCEPTION_SOURCES})
target_include_directories(turf_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(turf_perception PUBLIC turf_hal opencv_core opencv_imgproc PRIVATE turf_warnings)
