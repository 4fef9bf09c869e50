# SPDX-License-Identifier: MIT
#
# Compile-time checks of edem's concepts.
#   must_compile_*.cpp  compiled into an object library: the build fails if one does not compile.
#   must_fail_*.cpp     each is a ctest test that passes only if the file does NOT compile and
#                       the compiler output matches the regex in its first line:
#                         // expect-error: <regex>

file(GLOB edem_must_compile CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/must_compile_*.cpp")
file(GLOB edem_must_fail CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/must_fail_*.cpp")

if(edem_must_compile)
  add_library(edem_static_checks OBJECT ${edem_must_compile})
  target_link_libraries(edem_static_checks PRIVATE edem::edem)
  edem_target_warnings(edem_static_checks)
  # Only compiled, never linked or run: optimising and debug information would be wasted work.
  target_compile_options(edem_static_checks PRIVATE -O0 -g0)
endif()

# The compiler is run by hand (not through a target) so a failure is a test result, not a
# broken build. Only syntax/semantic analysis is needed, hence -fsyntax-only.
set(edem_syntax_only_command ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
    "-I${PROJECT_SOURCE_DIR}/include")
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
foreach(dir IN LISTS _eigen_includes)
  list(APPEND edem_syntax_only_command -isystem "${dir}")
endforeach()

foreach(src IN LISTS edem_must_fail)
  # Checked here too, so a missing declaration is reported at configure time.
  file(STRINGS "${src}" first_line LIMIT_COUNT 1)
  if(NOT first_line MATCHES "^// expect-error: .")
    message(FATAL_ERROR "${src}: first line must be `// expect-error: <regex>`")
  endif()
  get_filename_component(stem "${src}" NAME_WE)
  add_test(NAME static.${stem}
    COMMAND ${CMAKE_COMMAND} "-DSOURCE=${src}"
            -P "${PROJECT_SOURCE_DIR}/cmake/edem_expect_compile_error.cmake"
            -- ${edem_syntax_only_command} "${src}")
  set_tests_properties(static.${stem} PROPERTIES LABELS static)
endforeach()
