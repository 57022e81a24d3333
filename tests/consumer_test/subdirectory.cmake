# Configures, builds and runs the separate project tests/consumer_subdir, which
# add_subdirectory()s this source tree (no install, no network) with an empty build type:
# fuzzynav must leave it empty and keep its tests, tools and Python off. A second, configure-
# only run sets FUZZYNAV_MASTER_PROJECT=ON with a Debug build type. Chained with ctest
# fixtures: `ctest -R consumer_subdir` runs all of it. The build compiles fuzzynav::fuzzy and
# fuzzynav::uav again (at -O0, no other target): on in the release preset only
# (FUZZYNAV_TEST_SUBDIR_CONSUMER).
set(subdir_build "${CMAKE_CURRENT_BINARY_DIR}/consumer-subdir-build")
set(subdir_master_build "${CMAKE_CURRENT_BINARY_DIR}/consumer-subdir-master-build")

set(subdir_args
  -S "${PROJECT_SOURCE_DIR}/tests/consumer_subdir"
  -G "${CMAKE_GENERATOR}"
  "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DFUZZYNAV_SOURCE=${PROJECT_SOURCE_DIR}")
if(CMAKE_MAKE_PROGRAM)
  list(APPEND subdir_args "-DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}")
endif()
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND subdir_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()
if(Python3_EXECUTABLE)
  list(APPEND subdir_args "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}")
endif()

# --fresh: a new cache every run (a build type left in it would hide the check); the object
# files stay, so a rerun only rebuilds what changed.
add_test(NAME consumer_subdir.configure
         COMMAND ${CMAKE_COMMAND} --fresh ${subdir_args} -B "${subdir_build}"
                 "-DCMAKE_BUILD_TYPE=")
set_tests_properties(consumer_subdir.configure PROPERTIES
  FIXTURES_SETUP consumer_subdir_configured
  PASS_REGULAR_EXPRESSION "consumer_subdir: CMAKE_BUILD_TYPE '' left as it was")

# Two compilers at once: PROCESSORS tells `ctest -j2` that this test fills the machine.
add_test(NAME consumer_subdir.build
         COMMAND ${CMAKE_COMMAND} --build "${subdir_build}" --parallel 2)
set_tests_properties(consumer_subdir.build PROPERTIES
  FIXTURES_REQUIRED consumer_subdir_configured
  FIXTURES_SETUP consumer_subdir_built
  PROCESSORS 2
  TIMEOUT 1800)

add_test(NAME consumer_subdir.run COMMAND "${subdir_build}/consumer_subdir")
set_tests_properties(consumer_subdir.run PROPERTIES
  FIXTURES_REQUIRED consumer_subdir_built
  PASS_REGULAR_EXPRESSION "consumer_subdir: OK")

add_test(NAME consumer_subdir.configure_master
         COMMAND ${CMAKE_COMMAND} --fresh ${subdir_args} -B "${subdir_master_build}"
                 -DCMAKE_BUILD_TYPE=Debug -DFUZZYNAV_MASTER_PROJECT=ON
                 -DCONSUMER_CONFIGURE_ONLY=ON)
set_tests_properties(consumer_subdir.configure_master PROPERTIES
  PASS_REGULAR_EXPRESSION "consumer_subdir: CMAKE_BUILD_TYPE 'Debug' left as it was")

foreach(t IN ITEMS configure build run configure_master)
  set_property(TEST consumer_subdir.${t} APPEND PROPERTY LABELS consumer)
endforeach()
