# SPDX-License-Identifier: MIT
# libFuzzer targets: every fuzz/fuzz_*.cpp is a program of the same name, built with
# -fsanitize=fuzzer,address,undefined (clang only). Adding a target = adding one file
# (with its seed corpus in fuzz/corpus/<name without fuzz_>/). `ctest -L fuzz` replays
# each corpus once (a regression check, seconds); .ci/fuzz runs the fuzzers for real.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "EDEM_BUILD_FUZZERS needs clang (libFuzzer); this is ${CMAKE_CXX_COMPILER_ID}. "
                      "Use the `fuzz` preset (CMAKE_CXX_COMPILER=clang++).")
endif()

set(EDEM_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                    -fno-omit-frame-pointer -g -O1)
file(GLOB edem_fuzz_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp")
foreach(src IN LISTS edem_fuzz_sources)
  get_filename_component(name "${src}" NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" short "${name}")
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE edem::edem)
  target_compile_options(${name} PRIVATE ${EDEM_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${EDEM_FUZZ_FLAGS})
  edem_target_warnings(${name})
  set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short}")
  if(IS_DIRECTORY "${corpus}")
    add_test(NAME fuzz.${short}.corpus COMMAND ${name} -runs=0 "${corpus}")
    set_tests_properties(fuzz.${short}.corpus PROPERTIES LABELS fuzz)
  endif()
endforeach()
