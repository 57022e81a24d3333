# Regression inputs of the fuzzers and hostile-size tests (issue #7): see fuzz/README.md
# and docs/limits.md. Built with the project's compiler (gcc), in the release and asan
# runs alike: the asan run (.ci/run) replays every input under the sanitizers.
if(NOT TARGET fuzzynav_uav)
  message(STATUS "tests/hardening needs the UAV library (FUZZYNAV_BUILD_UAV): not built")
  return()
endif()

# The harness bodies of fuzz/targets.cpp, as the fuzzers run them.
add_library(fuzzynav_fuzz_checks STATIC ${PROJECT_SOURCE_DIR}/fuzz/targets.cpp)
fuzzynav_target_options(fuzzynav_fuzz_checks)
target_include_directories(fuzzynav_fuzz_checks
  PUBLIC ${PROJECT_SOURCE_DIR}/fuzz
  PRIVATE ${PROJECT_SOURCE_DIR}/fuzzy/src)
target_link_libraries(fuzzynav_fuzz_checks PUBLIC fuzzynav::fuzzy fuzzynav::uav)

# Replays fuzz/corpus/<harness>/ (the seeds) and regressions/<harness>/ (every input
# a fuzzer found).
fuzzynav_add_test(test_fuzz_replay test_fuzz_replay.cpp LIBS fuzzynav_fuzz_checks)
target_compile_definitions(test_fuzz_replay PRIVATE
  FUZZYNAV_FUZZ_SEEDS="${PROJECT_SOURCE_DIR}/fuzz/corpus"
  FUZZYNAV_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions")

fuzzynav_add_test(test_hostile_sizes test_hostile_sizes.cpp LIBS fuzzynav_fuzz_checks)
fuzzynav_add_test(test_hostile_scenario test_hostile_scenario.cpp LIBS fuzzynav::uav)
