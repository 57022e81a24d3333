# Interop: FLL/FIS/FCL readers and writers, the function term, and the
# conformance suite against fuzzylite's own examples and datasets (read at
# test time from Debian's fuzzylite package, never copied into the repo).
set(libs fuzzynav::fuzzy)
set(fallback "${CMAKE_CURRENT_BINARY_DIR}/fuzzylite-package")
set(examples_fallback "${fallback}/usr/share/doc/fuzzylite/examples")

fuzzynav_add_test(test_interop test_function.cpp test_fll.cpp test_fis_fcl.cpp
                  test_semantics.cpp LIBS ${libs})

# Not fuzzynav_add_test: its cases need the fixture below.
add_executable(test_conformance test_conformance.cpp)
fuzzynav_target_options(test_conformance)
target_link_libraries(test_conformance PRIVATE GTest::gtest GTest::gtest_main ${libs})
target_compile_definitions(test_conformance PRIVATE
  FUZZYNAV_EXAMPLES_FALLBACK="${examples_fallback}")
# fuzzylite's own command-line tool (Debian package fuzzylite), when present,
# checks that it reads the FLL fuzzynav writes.
find_program(FUZZYLITE_CLI fuzzylite)
if(FUZZYLITE_CLI)
  target_compile_definitions(test_conformance PRIVATE FUZZYNAV_FUZZYLITE_CLI="${FUZZYLITE_CLI}")
endif()

# Unpacks the package when /usr/share/doc lacks the examples (a fixture of
# every conformance case; it fails, and so do they, when that is impossible).
add_test(NAME interop.fetch_examples
         COMMAND ${CMAKE_COMMAND} "-DDEST=${fallback}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/fetch_examples.cmake")
set_tests_properties(interop.fetch_examples PROPERTIES FIXTURES_SETUP fuzzylite_examples
                                                       LABELS interop)
gtest_discover_tests(test_conformance DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
                     PROPERTIES FIXTURES_REQUIRED fuzzylite_examples LABELS interop)
