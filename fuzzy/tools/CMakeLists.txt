# The `fuzzy` command-line tool (check, eval, explain, convert, surface): one source per
# command in cli/, main.cpp dispatching; fuzzynav::fuzzy and the internal support library
# (its file writer and XML escaping).
add_executable(fuzzy_cli
  cli/main.cpp
  cli/common.cpp
  cli/check.cpp
  cli/codegen.cpp
  cli/eval.cpp
  cli/explain.cpp
  cli/convert.cpp
  cli/surface.cpp
  cli/surface_svg.cpp
)
set_target_properties(fuzzy_cli PROPERTIES OUTPUT_NAME fuzzy)
fuzzynav_target_options(fuzzy_cli)
target_link_libraries(fuzzy_cli PRIVATE fuzzynav::fuzzy fuzzynav_support)
target_compile_definitions(fuzzy_cli PRIVATE FUZZYNAV_VERSION="${PROJECT_VERSION}")
if(FUZZYNAV_INSTALL)
  install(TARGETS fuzzy_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT fuzzynav_runtime)
endif()
