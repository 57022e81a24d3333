add_executable(example_tipper tipper.cpp)
fuzzynav_target_options(example_tipper)
target_link_libraries(example_tipper PRIVATE fuzzynav::fuzzy)
target_compile_definitions(example_tipper PRIVATE FUZZYNAV_RULES_DIR="${PROJECT_SOURCE_DIR}/rules")
if(FUZZYNAV_BUILD_TESTS)
  add_test(NAME example_tipper COMMAND example_tipper)
endif()

if(TARGET fuzzynav_uav)
  add_executable(example_uav_fig9a uav_fig9a.cpp)
  fuzzynav_target_options(example_uav_fig9a)
  target_link_libraries(example_uav_fig9a PRIVATE fuzzynav::uav)
  target_compile_definitions(example_uav_fig9a PRIVATE FUZZYNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(FUZZYNAV_BUILD_TESTS)
    add_test(NAME example_uav_fig9a COMMAND example_uav_fig9a)
    set_tests_properties(example_uav_fig9a PROPERTIES
                         PASS_REGULAR_EXPRESSION "fig9a: [0-9]+ samples, collision no")
  endif()
endif()

# The Python twins of the two examples, against the package the build tree assembles
# (bindings/). Not in sanitizer builds: an instrumented extension cannot be loaded into an
# uninstrumented interpreter.
if(FUZZYNAV_BUILD_TESTS AND TARGET fuzzynav_python AND NOT FUZZYNAV_SANITIZE)
  set(example_python_env "PYTHONPATH=${FUZZYNAV_PYTHON_DIR}" "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME example_py_tipper
           COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/tipper.py")
  add_test(NAME example_py_uav_fig9a
           COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/uav_fig9a.py")
  set_tests_properties(example_py_tipper example_py_uav_fig9a PROPERTIES
                       ENVIRONMENT "${example_python_env}" LABELS python)
  set_tests_properties(example_py_uav_fig9a PROPERTIES
                       PASS_REGULAR_EXPRESSION "fig9a: [0-9]+ samples, collision no")
endif()
