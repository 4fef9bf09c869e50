# SPDX-License-Identifier: MIT
# Each examples/<stem>.cpp is a program named <stem>; examples/common/ holds what they share
# (headers for the examples only, not part of the library).
file(GLOB edem_example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src IN LISTS edem_example_sources)
  get_filename_component(stem "${src}" NAME_WE)
  add_executable(${stem} "${src}")
  target_include_directories(${stem} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/common")
  target_link_libraries(${stem} PRIVATE edem::edem)
  edem_target_warnings(${stem})
  edem_target_speed(${stem})
endforeach()

# `demo`: the showcase the README's demo preset runs; the shear wall once it exists.
if(TARGET shear_wall)
  add_test(NAME demo COMMAND shear_wall --out "${PROJECT_BINARY_DIR}/results/shear_wall")
elseif(TARGET quickstart)
  add_test(NAME demo COMMAND quickstart)
endif()
if(TEST demo)
  set_tests_properties(demo PROPERTIES LABELS demo)
endif()

# demo.resume.<example>: a killed and resumed run of a reduced case gives the same files as an
# unbroken one (tests/robustness/example_resume.cmake). Labelled demo: each runs its example
# about twice, so it belongs with the examples' workflow, not the unit tests (nor under the
# sanitizers).
foreach(example IN ITEMS shear_wall cyclic_wall wall_earthquake)
  if(TARGET ${example})
    add_test(NAME demo.resume.${example}
      COMMAND ${CMAKE_COMMAND} -DEXAMPLE=${example} -DEXE=$<TARGET_FILE:${example}>
              -DOUT=${PROJECT_BINARY_DIR}/results/resume_check/${example}
              -P ${PROJECT_SOURCE_DIR}/tests/robustness/example_resume.cmake)
    set_tests_properties(demo.resume.${example} PROPERTIES LABELS demo)
  endif()
endforeach()
