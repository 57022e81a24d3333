# cmake -DEXE=<fuzzy> -DCASE=<case.cmake> -P run_cli.cmake
#
# Runs one CLI case and checks it. CASE (written by tests/cli/CMakeLists.txt) sets:
#   ARGS          the command-line arguments
#   STDIN         a file fed to stdin (optional; otherwise stdin is empty)
#   EXIT          the expected exit status (0 when unset)
#   STDOUT_REGEX  regular expressions stdout must match, each
#   STDERR_REGEX  regular expressions stderr must match, each
#   STDOUT_LINES  lines stdout must contain, each exactly (whole line)
#   STDOUT_FILE   a file stdout must equal byte for byte
#   STDOUT_EMPTY  TRUE when nothing may be printed on stdout
cmake_minimum_required(VERSION 3.25)
include("${CASE}")
if(NOT DEFINED EXIT)
  set(EXIT 0)
endif()
if(NOT DEFINED STDIN OR STDIN STREQUAL "")
  set(STDIN "${CMAKE_CURRENT_LIST_DIR}/data/empty.csv")
endif()

execute_process(COMMAND "${EXE}" ${ARGS}
                INPUT_FILE "${STDIN}"
                RESULT_VARIABLE status
                OUTPUT_VARIABLE out
                ERROR_VARIABLE err)

set(problems "")
if(NOT status STREQUAL "${EXIT}")
  list(APPEND problems "exit status ${status}, expected ${EXIT}")
endif()
foreach(re IN LISTS STDOUT_REGEX)
  if(NOT out MATCHES "${re}")
    list(APPEND problems "stdout does not match '${re}'")
  endif()
endforeach()
foreach(re IN LISTS STDERR_REGEX)
  if(NOT err MATCHES "${re}")
    list(APPEND problems "stderr does not match '${re}'")
  endif()
endforeach()
if(STDOUT_LINES)
  string(REPLACE ";" "\\;" escaped "${out}")
  string(REPLACE "\n" ";" out_lines "${escaped}")
  foreach(line IN LISTS STDOUT_LINES)
    list(FIND out_lines "${line}" found)
    if(found EQUAL -1)
      list(APPEND problems "stdout has no line '${line}'")
    endif()
  endforeach()
endif()
if(DEFINED STDOUT_FILE)
  file(READ "${STDOUT_FILE}" expected)
  if(NOT out STREQUAL expected)
    list(APPEND problems "stdout differs from ${STDOUT_FILE}:\n${expected}")
  endif()
endif()
if(STDOUT_EMPTY AND NOT out STREQUAL "")
  list(APPEND problems "stdout should be empty")
endif()

if(problems)
  list(JOIN ARGS " " command_line)
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "fuzzy ${command_line} < ${STDIN}\n  ${text}\n"
                      "--- exit status: ${status}\n--- stdout:\n${out}\n--- stderr:\n${err}")
endif()
