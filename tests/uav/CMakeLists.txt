set(libs fuzzynav::uav)

fuzzynav_add_test(test_dynamics test_dynamics.cpp LIBS ${libs})
fuzzynav_add_test(test_path test_path.cpp LIBS ${libs})
fuzzynav_add_test(test_tracker test_tracker.cpp LIBS ${libs})
fuzzynav_add_test(test_obstacle test_obstacle.cpp LIBS ${libs})
fuzzynav_add_test(test_sensor test_sensor.cpp LIBS ${libs})
fuzzynav_add_test(test_uav_rulebase test_uav_rulebase.cpp LIBS ${libs})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # test_sensor counts allocations with a replaced operator new/delete (malloc/free);
  # GCC sees only the new/free pair once inlined.
  target_compile_options(test_sensor PRIVATE -Wno-mismatched-new-delete)
endif()
