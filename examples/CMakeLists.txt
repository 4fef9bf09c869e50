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
# The paper's failure sequence on the default wall, read from the demo's failures.csv.
if(TARGET shear_wall)
  set_tests_properties(demo PROPERTIES FIXTURES_SETUP demo_wall)
  add_test(NAME demo.failure_order
    COMMAND ${CMAKE_COMMAND} -DFAILURES=${PROJECT_BINARY_DIR}/results/shear_wall/failures.csv
            -P ${PROJECT_SOURCE_DIR}/tests/specimens/check_failure_order.cmake)
  set_tests_properties(demo.failure_order PROPERTIES LABELS demo FIXTURES_REQUIRED demo_wall)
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
