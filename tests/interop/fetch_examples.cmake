# Makes fuzzylite's examples available to the conformance tests: nothing to do
# when /usr/share/doc/fuzzylite/examples holds them; otherwise (a dpkg that
# leaves /usr/share/doc out) downloads Debian's fuzzylite package and unpacks
# it under DEST. Fails when neither works, so that the tests cannot pass
# without the reference data.
#   cmake -DDEST=<dir> -P fetch_examples.cmake
file(GLOB_RECURSE installed "/usr/share/doc/fuzzylite/examples/*.fll")
if(installed)
  message(STATUS "fuzzylite examples: /usr/share/doc/fuzzylite/examples")
  return()
endif()
file(GLOB_RECURSE unpacked "${DEST}/usr/share/doc/fuzzylite/examples/*.fll")
if(unpacked)
  message(STATUS "fuzzylite examples: ${DEST}/usr/share/doc/fuzzylite/examples")
  return()
endif()
find_program(APT_GET apt-get)
find_program(DPKG dpkg)
if(NOT APT_GET OR NOT DPKG)
  message(FATAL_ERROR "fuzzylite examples missing and apt-get/dpkg not found")
endif()
file(MAKE_DIRECTORY "${DEST}")
execute_process(COMMAND "${APT_GET}" download fuzzylite WORKING_DIRECTORY "${DEST}"
                RESULT_VARIABLE rc)
file(GLOB debs "${DEST}/fuzzylite_*.deb")
if(NOT rc EQUAL 0 OR NOT debs)
  message(FATAL_ERROR "fuzzylite examples missing and 'apt-get download fuzzylite' failed")
endif()
list(GET debs 0 deb)
execute_process(COMMAND "${DPKG}" -x "${deb}" "${DEST}" RESULT_VARIABLE rc)
file(GLOB_RECURSE unpacked "${DEST}/usr/share/doc/fuzzylite/examples/*.fll")
if(NOT rc EQUAL 0 OR NOT unpacked)
  message(FATAL_ERROR "fuzzylite examples missing: 'dpkg -x ${deb}' gave no .fll files")
endif()
message(STATUS "fuzzylite examples: unpacked from ${deb}")
