# The `uav-sim` command-line tool: runs scenarios, writes trajectories, metrics, figures.
add_executable(uav_sim uav_sim.cpp battery_cli.cpp)
set_target_properties(uav_sim PROPERTIES OUTPUT_NAME uav-sim)
fuzzynav_target_options(uav_sim)
target_link_libraries(uav_sim PRIVATE fuzzynav::uav fuzzynav_support)
target_compile_definitions(uav_sim PRIVATE FUZZYNAV_VERSION="${PROJECT_VERSION}")
if(FUZZYNAV_INSTALL)
  install(TARGETS uav_sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT fuzzynav_runtime)
endif()
