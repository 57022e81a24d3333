set(libs fuzzynav::uav)

fuzzynav_add_test(test_dynamics test_dynamics.cpp LIBS ${libs})
fuzzynav_add_test(test_path test_path.cpp LIBS ${libs})
fuzzynav_add_test(test_tracker test_tracker.cpp LIBS ${libs})
fuzzynav_add_test(test_obstacle test_obstacle.cpp LIBS ${libs})
fuzzynav_add_test(test_sensor test_sensor.cpp LIBS ${libs})
fuzzynav_add_test(test_uav_rulebase test_uav_rulebase.cpp LIBS ${libs})
