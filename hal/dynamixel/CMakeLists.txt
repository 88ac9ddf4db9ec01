# turf_hal_dynamixel: Dynamixel protocol 1.0/2.0 serial servo backend of turf::hal
# (transports, codecs, servo models, bus cycle, DynamixelRobot, bus emulator, OpenCV camera).
file(GLOB TURF_HAL_DYNAMIXEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(turf_hal_dynamixel ${TURF_HAL_DYNAMIXEL_SOURCES})
target_include_directories(turf_hal_dynamixel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OpenCV is used only by the camera backend (src/camera_opencv.cpp) and stays private.
target_link_libraries(turf_hal_dynamixel
  PUBLIC turf_hal Threads::Threads
  PRIVATE opencv_videoio opencv_core turf_warnings)
