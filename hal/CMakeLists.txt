# turf_hal: the robot's contract (SI types, Robot interface, robot model, kinematics).
add_library(turf_hal
  src/robot_model.cpp
  src/kinematics.cpp
  src/yuyv.cpp
  src/lens.cpp
)
add_library(turf::hal ALIAS turf_hal)
target_include_directories(turf_hal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(turf_hal PUBLIC Eigen3::Eigen PRIVATE turf_warnings)

# hal/dynamixel: the serial servo backend (Dynamixel protocol 1.0/2.0), when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dynamixel/CMakeLists.txt)
  add_subdirectory(dynamixel)
endif()

# hal/gamecontroller: the RoboCup GameController protocol (codec and UDP endpoints).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gamecontroller/CMakeLists.txt)
  add_subdirectory(gamecontroller)
endif()
