# SPDX-License-Identifier: MIT
# Each examples/<stem>.cpp is a program named <stem>.
file(GLOB edem_example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src IN LISTS edem_example_sources)
  get_filename_component(stem "${src}" NAME_WE)
  add_executable(${stem} "${src}")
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

# A killed and resumed shear-wall run gives the same files as an unbroken one
# (tests/robustness/example_resume.cmake). Labelled demo: it runs the example three times,
# so it belongs with the examples' workflow, not the unit tests (nor under the sanitizers).
if(TARGET shear_wall)
  add_test(NAME demo.resume
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:shear_wall>
            -DOUT=${PROJECT_BINARY_DIR}/results/resume_check
            -P ${PROJECT_SOURCE_DIR}/tests/robustness/example_resume.cmake)
  set_tests_properties(demo.resume PROPERTIES LABELS demo)
endif()
