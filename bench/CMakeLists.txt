# SPDX-License-Identifier: MIT
file(GLOB edem_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(NOT edem_bench_sources)
  message(STATUS "edem: no bench/*.cpp yet, edem_bench not built")
  return()
endif()

add_executable(edem_bench ${edem_bench_sources})
target_link_libraries(edem_bench PRIVATE edem::edem benchmark::benchmark_main)
if(EDEM_HAVE_OPENMP)
  target_link_libraries(edem_bench PRIVATE OpenMP::OpenMP_CXX)
endif()
edem_target_warnings(edem_bench)
edem_target_speed(edem_bench)
if(EDEM_NATIVE)
  target_compile_options(edem_bench PRIVATE -march=native)
endif()

# examples/bench_custom_law.cpp: a user law (examples/foschi_nail.hpp) timed against the
# built-in trilinear nail law with edem/testing/benchmark.hpp (docs/extending.md section 1.7).
add_executable(bench_custom_law "${PROJECT_SOURCE_DIR}/examples/bench_custom_law.cpp")
target_link_libraries(bench_custom_law PRIVATE edem::edem benchmark::benchmark_main)
edem_target_warnings(bench_custom_law)
edem_target_speed(bench_custom_law)
if(EDEM_NATIVE)
  target_compile_options(bench_custom_law PRIVATE -march=native)
endif()
add_test(NAME bench.custom_law_smoke COMMAND bench_custom_law --benchmark_min_time=0.01)
set_tests_properties(bench.custom_law_smoke PROPERTIES LABELS bench)

# bench/pile_data: writes BM_contact_pile's settled pile as a LAMMPS data file and the law
# as LAMMPS variables, for bench/contact_pile.lmp (bench/README.md, "Contact versus LAMMPS").
add_executable(contact_pile_data "${CMAKE_CURRENT_SOURCE_DIR}/pile_data/contact_pile_data.cpp")
target_link_libraries(contact_pile_data PRIVATE edem::edem)
edem_target_warnings(contact_pile_data)
edem_target_speed(contact_pile_data)
if(EDEM_NATIVE)
  target_compile_options(contact_pile_data PRIVATE -march=native)
endif()

# Not a measurement: just proves every benchmark runs (Google Benchmark 1.7: seconds),
# without the n = 500 lattices (1.5e6 springs each: minutes to build in a Debug build) and
# the contact piles (their untimed settling is 18000 steps of 8000 or 32000 spheres).
add_test(NAME bench.smoke COMMAND edem_bench --benchmark_min_time=0.01
                                  "--benchmark_filter=-/500|BM_contact_pile")
set_tests_properties(bench.smoke PROPERTIES LABELS bench)
