# turf_world: Bullet world, OSMesa renderer, simulated hal::Robot.
file(GLOB TURF_WORLD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(turf_world ${TURF_WORLD_SOURCES})
target_include_directories(turf_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(turf_world SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(turf_world PUBLIC turf_hal PRIVATE ${BULLET_LIBRARIES} PkgConfig::OSMESA turf_warnings)
