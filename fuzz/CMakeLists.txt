# libFuzzer harnesses (issue #7; fuzz/README.md). clang only: configure with the
# `fuzz` preset, run with scripts/fuzz.sh. The harness bodies (targets.cpp) are
# also linked by tests/hardening, which replays the seeds and the regressions
# in the ordinary gcc builds.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FUZZYNAV_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++; "
                      "the 'fuzz' preset sets it)")
endif()

set(fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
# The libraries get libFuzzer's coverage instrumentation and the sanitizers.
foreach(lib fuzzynav_support fuzzynav_fuzzy fuzzynav_uav)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${fuzz_sanitizers})
  endif()
endforeach()

add_library(fuzzynav_fuzz_targets STATIC targets.cpp)
fuzzynav_target_options(fuzzynav_fuzz_targets)
target_compile_options(fuzzynav_fuzz_targets PRIVATE -fsanitize=fuzzer-no-link ${fuzz_sanitizers})
target_include_directories(fuzzynav_fuzz_targets
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/fuzzy/src)
target_link_libraries(fuzzynav_fuzz_targets PUBLIC fuzzynav::fuzzy fuzzynav::uav)

set(FUZZYNAV_FUZZ_HARNESSES json_rulebase rule_parser function fll fis fcl scenario
    CACHE INTERNAL "The libFuzzer harnesses (fuzz/fuzz_<name>.cpp)")
foreach(name ${FUZZYNAV_FUZZ_HARNESSES})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  fuzzynav_target_options(fuzz_${name})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
  target_link_libraries(fuzz_${name} PRIVATE fuzzynav_fuzz_targets)
endforeach()
# `cmake --build --preset fuzz --target fuzzers` builds them all.
add_custom_target(fuzzers)
foreach(name ${FUZZYNAV_FUZZ_HARNESSES})
  add_dependencies(fuzzers fuzz_${name})
endforeach()
