# fuzzynav's internal support library (DESIGN.md, "Growing the house"): located JSON
# reading, the bounded file read, the one file writer (atomic or straight), text escaping.
# Linked PRIVATE by fuzzy and uav, never installed as public API: its headers stay in the
# source tree. Static libraries need their archive at link time, so a static build installs
# the archive (no headers) into the export set as the link-only fuzzynav::support_internal.
add_library(fuzzynav_support STATIC
  src/file.cpp
  src/json_location.cpp
  src/text.cpp
)
set_target_properties(fuzzynav_support PROPERTIES
  OUTPUT_NAME fuzzynav_support
  EXPORT_NAME support_internal
  POSITION_INDEPENDENT_CODE ON
  # In a shared build its symbols stay inside libfuzzynav_fuzzy.so / libfuzzynav_uav.so.
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
fuzzynav_target_options(fuzzynav_support)
target_include_directories(fuzzynav_support
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(fuzzynav_support PUBLIC nlohmann_json::nlohmann_json)
