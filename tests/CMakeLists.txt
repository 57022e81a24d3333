find_package(GTest REQUIRED)
include(GoogleTest)
find_package(Python3 COMPONENTS Interpreter)

add_subdirectory(fuzzy)
add_subdirectory(cli)
add_subdirectory(golden)
add_subdirectory(consumer_test)
