# turf_monitor: the live web monitor (cpp-httplib server, page embedded from web/), the
# colour-table trainer behind it, run control (pause/step/speed), and the MCAP recorder and
# reader. Depends on agents/perception/core/hal; never on world/ (the app layer wires it).
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# The page, embedded at build time so the monitor works offline.
set(TURF_WEB_FILES index.html app.js style.css)
set(TURF_WEB_ENTRIES "")
foreach(f IN LISTS TURF_WEB_FILES)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/web/${f} content)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/${f})
  if(f MATCHES "\\.html$")
    set(type "text/html; charset=utf-8")
  elseif(f MATCHES "\\.js$")
    set(type "text/javascript; charset=utf-8")
  else()
    set(type "text/css; charset=utf-8")
  endif()
  string(APPEND TURF_WEB_ENTRIES "    {\"${f}\", \"${type}\", R\"turfweb(${content})turfweb\"},\n")
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/web_assets.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.hpp @ONLY)

add_library(turf_monitor
  src/foxglove.cpp
  src/mcap.cpp
  src/playback.cpp
  src/recorder.cpp
  src/sample.cpp
  src/server.cpp
  src/trainer.cpp
)
add_library(turf::monitor ALIAS turf_monitor)
target_include_directories(turf_monitor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(turf_monitor PUBLIC turf_agents turf_perception turf_core turf_hal
  nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::CPPHTTPLIB opencv_core opencv_imgproc opencv_imgcodecs Threads::Threads
  turf_warnings)
