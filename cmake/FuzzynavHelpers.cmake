# Warnings and sanitizers for fuzzynav's own targets (never global flags).
function(fuzzynav_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wno-sign-conversion)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      # GCC 12 at -O3 reports std::string copies as overlapping memcpy
      # (GCC bug 105329, a false positive); do not let it break -Werror builds.
      target_compile_options(${target} PRIVATE -Wno-restrict)
    endif()
    if(FUZZYNAV_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
  if(FUZZYNAV_SANITIZE)
    # float-cast-overflow (a double too large for the integer it is cast to) is not in
    # GCC's `undefined` group; it is how a FIS rule index of 1e123 went wrong (docs/limits.md).
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined,float-cast-overflow
                                             -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined,float-cast-overflow)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # The instrumentation makes GCC's -Wmaybe-uninitialized report
      # std::variant copies that are initialised (false positives at -O2).
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()
  if(FUZZYNAV_TSAN)
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=thread)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC 12 warns that TSan does not instrument atomic_thread_fence
      # (std::shared_ptr's control block); not a finding in this code.
      target_compile_options(${target} PRIVATE -Wno-tsan)
    endif()
  endif()
endfunction()

# fuzzynav_add_test(NAME SOURCES... [LIBS libs...]): a GoogleTest executable run by ctest.
function(fuzzynav_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${ARG_UNPARSED_ARGUMENTS})
  fuzzynav_target_options(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBS})
  # The tests' shared helpers: "common/seed.hpp" (FUZZYNAV_SEED).
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE
    FUZZYNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FUZZYNAV_RULES_DIR="${PROJECT_SOURCE_DIR}/rules")
  # NO_PRETTY_VALUES: a parameterised test is named by its suite's name generator alone, not
  # with gtest's "# GetParam() = <bytes>" (heap addresses that change between builds).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS unit)
endfunction()
