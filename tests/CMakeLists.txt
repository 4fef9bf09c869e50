# SPDX-License-Identifier: MIT
include(doctest)  # doctest_discover_tests(); found via doctest's CMake package directory

# ---------------------------------------------------------------- unit tests
# Every tests/**/*.cpp except main.cpp and the static/, package/ and odr/ trees (built separately).
file(GLOB_RECURSE _edem_all_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
set(edem_test_sources "")
foreach(src IN LISTS _edem_all_test_sources)
  file(RELATIVE_PATH rel "${CMAKE_CURRENT_SOURCE_DIR}" "${src}")
  if(NOT rel STREQUAL "main.cpp" AND NOT rel MATCHES "^(static|package|odr)/")
    list(APPEND edem_test_sources "${src}")
  endif()
endforeach()

add_executable(edem_tests main.cpp ${edem_test_sources})
find_package(Threads REQUIRED)  # the ensemble runner's std::thread workers
# edem_examples_support: tests/examples_support/ tests the examples' own headers (JSON, SVG,
# command line), which are not part of the library.
target_link_libraries(edem_tests PRIVATE edem::edem edem_examples_support doctest::doctest Threads::Threads)
if(EDEM_HAVE_OPENMP)
  target_link_libraries(edem_tests PRIVATE OpenMP::OpenMP_CXX)
endif()
edem_target_warnings(edem_tests)
edem_target_speed(edem_tests)
# Every test file includes Eigen, doctest and most of edem: parse them once. main.cpp is
# left out because it must define DOCTEST_CONFIG_IMPLEMENT before doctest.h (it has its own
# main: a filtered run that matches no test case fails).
target_precompile_headers(edem_tests PRIVATE <doctest/doctest.h> <edem/edem.hpp>)
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
# Unity build (EDEM_UNITY_TESTS, default ON): the test files are compiled in batches of
# EDEM_UNITY_BATCH, so a model type several tests use is instantiated and optimised once per
# batch instead of once per file. A test file's helpers are therefore visible to the other
# files of its batch: names in a test's anonymous namespace must not collide with another
# test's (the dev preset builds without unity and catches a file that leans on a neighbour).
option(EDEM_UNITY_TESTS "Compile edem_tests as a unity build (batches of test files)" ON)
set(EDEM_UNITY_BATCH 8 CACHE STRING "Test files per unity batch (EDEM_UNITY_TESTS)")
if(EDEM_UNITY_TESTS)
  set_target_properties(edem_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${EDEM_UNITY_BATCH})
endif()

# One ctest test per TEST_CASE, listed after each build (no re-configure for new cases).
# OMP_WAIT_POLICY=PASSIVE: ctest runs tests side by side on few cores, and a spinning
# OpenMP thread would then take the core its partner needs to reach the next barrier.
doctest_discover_tests(edem_tests PROPERTIES LABELS unit ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

# ---------------------------------------------------------------- the documents' code
# docs/snippets/: the extensions shown in docs/extending.md (a law, a kinematics, a damping
# policy, an integrator, an observer) with their tests, built with our warnings and run; the
# same program checks that every code block the documents take from a snippet file is that
# file's text, so the documents cannot drift from code that compiles.
add_executable(docs_snippets "${PROJECT_SOURCE_DIR}/docs/snippets/snippets_test.cpp")
target_include_directories(docs_snippets PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/laws")
target_link_libraries(docs_snippets PRIVATE edem::edem doctest::doctest)
target_compile_definitions(docs_snippets PRIVATE "EDEM_DOCS_DIR=\"${PROJECT_SOURCE_DIR}/docs\"")
edem_target_warnings(docs_snippets)
edem_target_speed(docs_snippets)
add_test(NAME docs.snippets COMMAND docs_snippets)
set_tests_properties(docs.snippets PROPERTIES LABELS docs)

# ---------------------------------------------------------------- OpenMP and serial in one program
# odr/: the same model type instantiated in a unit built with OpenMP and in one without,
# linked together (detail/parallel.hpp's inline namespaces keep the two apart).
if(EDEM_HAVE_OPENMP)
  add_executable(edem_odr_test odr/odr_main.cpp odr/odr_omp.cpp odr/odr_serial.cpp)
  target_link_libraries(edem_odr_test PRIVATE edem::edem ${OpenMP_CXX_LIBRARIES})
  set_source_files_properties(odr/odr_omp.cpp PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
  edem_target_warnings(edem_odr_test)
  edem_target_speed(edem_odr_test)
  # Unoptimised: nothing is inlined, so each unit's copy of every inline function reaches the
  # linker, which is where an ODR clash between the two settings would show; -O0 is also
  # several times quicker to build than the presets' optimised flags, and 50 steps run in
  # a fraction of a second.
  target_compile_options(edem_odr_test PRIVATE -O0 -g0)
  add_test(NAME odr.openmp_and_serial COMMAND edem_odr_test)
  set_tests_properties(odr.openmp_and_serial PROPERTIES LABELS unit ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()

# ---------------------------------------------------------------- compile-time checks
add_subdirectory(static)

# ---------------------------------------------------------------- package consumers
# Checks that edem works for users: installed + find_package(), and add_subdirectory().
# Eigen3_DIR is handed on so the consumers find the same Eigen as this build.
set(edem_package_prefix "${PROJECT_BINARY_DIR}/package-prefix")
set(edem_consumer_options
  "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DEigen3_DIR=${Eigen3_DIR}")

# The installed package (only when edem installs: EDEM_INSTALL). The prefix is emptied first
# so that a file a previous version installed cannot hide a missing one or pass for a stray.
if(EDEM_INSTALL)
  add_test(NAME package.clean_prefix COMMAND ${CMAKE_COMMAND} -E rm -rf "${edem_package_prefix}")
  set_tests_properties(package.clean_prefix PROPERTIES
    LABELS package
    FIXTURES_SETUP edem_prefix_clean)

  add_test(NAME package.install
    COMMAND ${CMAKE_COMMAND} --install "${PROJECT_BINARY_DIR}" --prefix "${edem_package_prefix}")
  set_tests_properties(package.install PROPERTIES
    LABELS package
    FIXTURES_REQUIRED edem_prefix_clean
    FIXTURES_SETUP edem_installed)

  # The library's headers, docs/ and LICENSE are installed; the examples' own headers are not.
  add_test(NAME package.installed_files
    COMMAND ${CMAKE_COMMAND} "-DPREFIX=${edem_package_prefix}"
            "-DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}" "-DDOCDIR=${CMAKE_INSTALL_DOCDIR}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/package/check_installed.cmake")
  set_tests_properties(package.installed_files PROPERTIES
    LABELS package
    FIXTURES_REQUIRED edem_installed)

  add_test(NAME package.find_package
    COMMAND ${CMAKE_CTEST_COMMAND}
      --build-and-test
        "${CMAKE_CURRENT_SOURCE_DIR}/package/find_package"
        "${CMAKE_CURRENT_BINARY_DIR}/package/find_package"
      --build-generator ${CMAKE_GENERATOR}
      --build-makeprogram ${CMAKE_MAKE_PROGRAM}
      --build-options ${edem_consumer_options} "-DCMAKE_PREFIX_PATH=${edem_package_prefix}"
      --test-command edem_consumer)
  set_tests_properties(package.find_package PROPERTIES
    LABELS package
    FIXTURES_REQUIRED edem_installed)
endif()

add_test(NAME package.add_subdirectory
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test
      "${CMAKE_CURRENT_SOURCE_DIR}/package/add_subdirectory"
      "${CMAKE_CURRENT_BINARY_DIR}/package/add_subdirectory"
    --build-generator ${CMAKE_GENERATOR}
    --build-makeprogram ${CMAKE_MAKE_PROGRAM}
    --build-options ${edem_consumer_options} "-DEDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    --test-command edem_consumer)
set_tests_properties(package.add_subdirectory PROPERTIES LABELS package)
