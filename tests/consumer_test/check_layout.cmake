# cmake -DPREFIX=<dir> -DFILES=<a|b|...> -P check_layout.cmake: fails naming every
# file missing from the install prefix.
string(REPLACE "|" ";" files "${FILES}")
set(missing "")
foreach(f IN LISTS files)
  if(NOT EXISTS "${PREFIX}/${f}")
    list(APPEND missing "${f}")
  endif()
endforeach()
if(missing)
  list(JOIN missing "\n  " text)
  message(FATAL_ERROR "missing from ${PREFIX}:\n  ${text}")
endif()
message(STATUS "install layout OK (${PREFIX})")
