add_library(fuzzynav_uav
  src/arbiter.cpp
  src/avoidance.cpp
  src/avoider.cpp
  src/battery.cpp
  src/dynamics.cpp
  src/obstacle.cpp
  src/path.cpp
  src/potential_field.cpp
  src/report_export.cpp
  src/report_figure.cpp
  src/report_html.cpp
  src/report_replay.cpp
  src/report_text.cpp
  src/scenario.cpp
  src/sensor.cpp
  src/simulation.cpp
  src/tracker.cpp
  src/velocity_obstacle.cpp
)
add_library(fuzzynav::uav ALIAS fuzzynav_uav)
set_target_properties(fuzzynav_uav PROPERTIES
  OUTPUT_NAME fuzzynav_uav
  EXPORT_NAME uav
  POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
fuzzynav_target_options(fuzzynav_uav)
target_include_directories(fuzzynav_uav
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fuzzynav_uav PUBLIC fuzzynav::fuzzy Eigen3::Eigen PRIVATE fuzzynav_support nlohmann_json::nlohmann_json)

if(FUZZYNAV_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
