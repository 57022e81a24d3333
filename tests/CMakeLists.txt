find_package(GTest REQUIRED)
include(GoogleTest)
# Debian's Python serves the Debian python3-* packages the tests use (numpy);
# another python3 may come first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)

add_subdirectory(fuzzy)
if(TARGET fuzzynav_uav)
  add_subdirectory(uav)
endif()
add_subdirectory(cli)
add_subdirectory(interop)
add_subdirectory(golden)
add_subdirectory(consumer_test)
