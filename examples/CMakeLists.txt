# SPDX-License-Identifier: MIT
# Each examples/<stem>.cpp is a program named <stem>; examples/support/ holds what they share
# (the edem_examples_support target, defined by the top-level CMakeLists.txt: headers for the
# examples only, not part of the library, with CLI11 for the command lines).
# bench_custom_law.cpp is a Google Benchmark program: bench/CMakeLists.txt builds it.
file(GLOB edem_example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER edem_example_sources EXCLUDE REGEX "/bench_custom_law\\.cpp$")
foreach(src IN LISTS edem_example_sources)
  get_filename_component(stem "${src}" NAME_WE)
  add_executable(${stem} "${src}")
  target_link_libraries(${stem} PRIVATE edem::edem edem_examples_support)
  edem_target_warnings(${stem})
  edem_target_speed(${stem})
endforeach()

# wall_ida runs its cases on std::threads, and over MPI ranks when MPI is found (Debian:
# libopenmpi-dev openmpi-bin); without MPI it is the same program without mpirun support.
if(TARGET wall_ida)
  find_package(Threads REQUIRED)
  target_link_libraries(wall_ida PRIVATE Threads::Threads)
  if(EDEM_USE_MPI)
    find_package(MPI COMPONENTS CXX)
  endif()
  if(MPI_CXX_FOUND)
    target_link_libraries(wall_ida PRIVATE MPI::MPI_CXX)
    target_compile_definitions(wall_ida PRIVATE EDEM_EXAMPLE_WITH_MPI=1)
  endif()
endif()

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

# The house of examples/house_collapse.cpp at its defaults: it must collapse and write its
# outputs (about 20 s on 2 cores; docs/members_3d.md section 4).
if(TARGET house_collapse)
  add_test(NAME demo.house_collapse
    COMMAND house_collapse --out "${PROJECT_BINARY_DIR}/results/house_collapse")
  add_test(NAME demo.house_collapse.outputs
    COMMAND ${CMAKE_COMMAND} -DOUT=${PROJECT_BINARY_DIR}/results/house_collapse
            -P ${PROJECT_SOURCE_DIR}/tests/specimens/check_house_collapse.cmake)
  set_tests_properties(demo.house_collapse PROPERTIES LABELS demo FIXTURES_SETUP demo_house)
  set_tests_properties(demo.house_collapse.outputs PROPERTIES LABELS demo FIXTURES_REQUIRED demo_house)
  # the same house with its walls as nailed plywood panels (--walls nailed)
  add_test(NAME demo.house_collapse.nailed
    COMMAND house_collapse --walls nailed --out "${PROJECT_BINARY_DIR}/results/house_collapse_nailed")
  add_test(NAME demo.house_collapse.nailed.outputs
    COMMAND ${CMAKE_COMMAND} -DOUT=${PROJECT_BINARY_DIR}/results/house_collapse_nailed -DWALLS=nailed
            -P ${PROJECT_SOURCE_DIR}/tests/specimens/check_house_collapse.cmake)
  set_tests_properties(demo.house_collapse.nailed PROPERTIES LABELS demo FIXTURES_SETUP demo_house_nailed)
  set_tests_properties(demo.house_collapse.nailed.outputs PROPERTIES LABELS demo
                       FIXTURES_REQUIRED demo_house_nailed)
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

# examples.refusals: bad options and files are refused (exit code 2) naming the option or
# file and the value, before any --out folder is made; a completed run with undefined
# characteristic values exits with 3; --resume on a finished run says so
# (tests/robustness/refusals.cmake). Label examples: it runs in the test preset (seconds).
set(_refusal_examples shear_wall cyclic_wall wall_earthquake response_spectrum wall_ida four_point_bending)
set(_refusal_args "")
set(_refusal_ok ON)
foreach(example IN LISTS _refusal_examples)
  if(NOT TARGET ${example})
    set(_refusal_ok OFF)
  endif()
  string(TOUPPER ${example} _var)
  list(APPEND _refusal_args -D${_var}=$<TARGET_FILE:${example}>)
endforeach()
if(_refusal_ok)
  add_test(NAME examples.refusals
    COMMAND ${CMAKE_COMMAND} ${_refusal_args} -DOUT=${PROJECT_BINARY_DIR}/results/refusals
            -P ${PROJECT_SOURCE_DIR}/tests/robustness/refusals.cmake)
  set_tests_properties(examples.refusals PROPERTIES LABELS examples TIMEOUT 300)
endif()

# tools/plot_results.py on the demo's and the resume checks' outputs (the figures users draw).
# Needs a Python with matplotlib and pandas (Debian's python3-matplotlib python3-pandas are
# for /usr/bin/python3, which is looked at first).
find_program(EDEM_PLOT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT EDEM_PLOT_PYTHON)
  find_program(EDEM_PLOT_PYTHON NAMES python3)
endif()
set(_edem_have_plots OFF)
if(EDEM_PLOT_PYTHON)
  execute_process(COMMAND ${EDEM_PLOT_PYTHON} -c "import matplotlib, pandas"
                  RESULT_VARIABLE _edem_plot_rc OUTPUT_QUIET ERROR_QUIET)
  if(_edem_plot_rc EQUAL 0)
    set(_edem_have_plots ON)
  endif()
endif()
if(_edem_have_plots AND TARGET shear_wall AND TARGET cyclic_wall AND TARGET wall_earthquake)
  set(_r ${PROJECT_BINARY_DIR}/results)
  add_test(NAME demo.plots
    COMMAND ${CMAKE_COMMAND} -DPYTHON=${EDEM_PLOT_PYTHON}
            -DSCRIPT=${PROJECT_SOURCE_DIR}/tools/plot_results.py
            "-DCASES=${_r}/shear_wall=load_angle,failure_map;${_r}/resume_check/cyclic_wall/A=hysteresis,cycle_energy,failure_map;${_r}/resume_check/wall_earthquake/A=drift,failure_map"
            -P ${PROJECT_SOURCE_DIR}/tests/robustness/plot_smoke.cmake)
  set_tests_properties(demo.plots PROPERTIES LABELS demo
    FIXTURES_REQUIRED "demo_wall;resume_cyclic_wall;resume_wall_earthquake")
  set_tests_properties(demo.resume.cyclic_wall PROPERTIES FIXTURES_SETUP resume_cyclic_wall)
  set_tests_properties(demo.resume.wall_earthquake PROPERTIES FIXTURES_SETUP resume_wall_earthquake)
else()
  message(STATUS "demo.plots not registered: no python3 with matplotlib and pandas (Debian: python3-matplotlib python3-pandas)")
endif()

# ensemble.wall_ida.*: examples/wall_ida on a tiny suite gives the same rows on 1 and 2
# threads, from job-array halves and on 2 MPI ranks, and a killed run loses only the cases in
# flight; mpi.wall_ida: hunt-and-fill on 3 ranks (tests/ensemble/wall_ida_check.cmake). They
# are not unit tests (they run the example several times), hence their own labels.
if(TARGET wall_ida)
  set(_wall_ida_mpi "")
  if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
    set(_wall_ida_mpi -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DNP_FLAG=${MPIEXEC_NUMPROC_FLAG})
  endif()
  set(_wall_ida_modes determinism kill records)
  if(_wall_ida_mpi)
    list(APPEND _wall_ida_modes mpi)
  endif()
  foreach(mode IN LISTS _wall_ida_modes)
    set(name ensemble.wall_ida.${mode})
    set(label ensemble)
    if(mode STREQUAL "mpi")
      set(name mpi.wall_ida)
      set(label mpi)
    endif()
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DEXE=$<TARGET_FILE:wall_ida> ${_wall_ida_mpi}
              -DOUT=${PROJECT_BINARY_DIR}/results/wall_ida_check/${mode}
              -P ${PROJECT_SOURCE_DIR}/tests/ensemble/wall_ida_check.cmake)
    set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT 300)
  endforeach()
  if(_wall_ida_mpi)
    set_tests_properties(ensemble.wall_ida.determinism PROPERTIES LABELS "ensemble;mpi")
  endif()
endif()
