# turf_world: Bullet world, OSMesa renderer, simulated hal::Robot.
add_library(turf_world
  src/camera_effects.cpp
  src/footprint.cpp
  src/humanoid.cpp
  src/mesh.cpp
  src/physics.cpp
  src/renderer.cpp
  src/dynamic_humanoid.cpp
  src/scene.cpp
  src/servo_model.cpp
  src/sim_robot.cpp
  src/world.cpp
  src/world_params.cpp
  src/yuyv_packer.cpp
)
add_library(turf::world ALIAS turf_world)
target_include_directories(turf_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(turf_world SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(turf_world PUBLIC turf_core turf_hal
  PRIVATE ${BULLET_LIBRARIES} PkgConfig::OSMESA turf_warnings)
