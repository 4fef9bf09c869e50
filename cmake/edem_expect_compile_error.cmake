# SPDX-License-Identifier: MIT
#
# ctest driver for tests/static/must_fail_*.cpp:
#
#   cmake -DSOURCE=<file.cpp> -P edem_expect_compile_error.cmake -- <compiler> <args...>
#
# Passes only if the compiler command FAILS and its output matches the regex declared in
# the first line of SOURCE:   // expect-error: <regex>
# (ctest's PASS_REGULAR_EXPRESSION alone would ignore the exit code.) The regex is re-read
# here rather than passed on the command line, so it may contain any character, and an
# edit takes effect without re-running cmake.

set(command "")
set(seen_dashes FALSE)
math(EXPR last_arg "${CMAKE_ARGC} - 1")
foreach(i RANGE ${last_arg})
  if(seen_dashes)
    list(APPEND command "${CMAKE_ARGV${i}}")
  elseif(CMAKE_ARGV${i} STREQUAL "--")
    set(seen_dashes TRUE)
  endif()
endforeach()
if(NOT SOURCE OR NOT command)
  message(FATAL_ERROR "usage: cmake -DSOURCE=<file> -P ${CMAKE_CURRENT_LIST_FILE} -- <compiler command>")
endif()

file(READ "${SOURCE}" head LIMIT 4096)
if(NOT head MATCHES "^// expect-error: ([^\r\n]+)")
  message(FATAL_ERROR "${SOURCE}: first line must be `// expect-error: <regex>`")
endif()
set(expected "${CMAKE_MATCH_1}")

execute_process(COMMAND ${command}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output)

if(status EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled, but it must not.\nCompiler output:\n${output}")
endif()
if(NOT output MATCHES "${expected}")
  message(FATAL_ERROR
    "${SOURCE} failed to compile as required, but not with the expected error.\n"
    "expected regex: ${expected}\nCompiler output:\n${output}")
endif()
message(STATUS "failed to compile as expected (matched: ${expected})")
