# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)

# include/edem/version.hpp is the single place the version is written.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/edem/version.hpp" _edem_version_defines
     REGEX "^#define EDEM_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+")
foreach(_part IN ITEMS MAJOR MINOR PATCH)
  if(NOT _edem_version_defines MATCHES "EDEM_VERSION_${_part} +([0-9]+)")
    message(FATAL_ERROR "EDEM_VERSION_${_part} not found in include/edem/version.hpp")
  endif()
  set(_edem_version_${_part} "${CMAKE_MATCH_1}")
endforeach()

project(edem
  VERSION ${_edem_version_MAJOR}.${_edem_version_MINOR}.${_edem_version_PATCH}
  DESCRIPTION "Extended Distinct Element Method for timber structures (header-only)"
  LANGUAGES CXX)

# Everything but the library itself is for edem's own developers: when edem is pulled in
# with add_subdirectory() none of it is built unless asked for.
option(EDEM_BUILD_TESTS "Build edem's tests" ${PROJECT_IS_TOP_LEVEL})
option(EDEM_BUILD_EXAMPLES "Build edem's examples" ${PROJECT_IS_TOP_LEVEL})
option(EDEM_BUILD_BENCHMARKS "Build edem's benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(EDEM_FETCH_DEPS "Download doctest / Google Benchmark when they are not installed (needs internet)" OFF)
option(EDEM_USE_OPENMP "Use OpenMP in edem's tests and benchmarks when it is found" ON)
option(EDEM_NATIVE "Build the benchmarks with -march=native (not portable)" OFF)
option(EDEM_WARNINGS_AS_ERRORS "Add -Werror to edem's own tests, examples and benchmarks" ON)
option(EDEM_BUILD_FUZZERS "Build edem's libFuzzer targets (clang only; see fuzz/)" OFF)
option(EDEM_SOAK "Register the long soak run (minutes) as a ctest test labelled soak" OFF)
option(EDEM_USE_MPI "Build examples/wall_ida with MPI (ensemble/mpi.hpp) when MPI is found" ON)
# A project that pulls edem in with add_subdirectory() installs its own package, not edem's
# headers: edem's install rules are on by default only when edem is the top-level project.
option(EDEM_INSTALL "Install edem's headers, CMake package, documentation and licence" ${PROJECT_IS_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(edem_warnings)
include(edem_dependencies)

# ---------------------------------------------------------------- the library
add_library(edem INTERFACE)
add_library(edem::edem ALIAS edem)
target_compile_features(edem INTERFACE cxx_std_20)
target_include_directories(edem INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# An imported target, so its headers are SYSTEM and our -Wconversion etc. skip them.
target_link_libraries(edem INTERFACE Eigen3::Eigen)

# ---------------------------------------------------------------- installation
if(EDEM_INSTALL)
  include(CMakePackageConfigHelpers)
  # Header-only: nothing architecture-specific, so the package goes under DATADIR.
  set(EDEM_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/edem")

  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # The documentation the headers' comments cite (docs/method.md, docs/architecture.md, ...)
  # and the licence, which the MIT terms ask to ship with copies of the headers.
  install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(TARGETS edem EXPORT edemTargets)
  install(EXPORT edemTargets NAMESPACE edem:: DESTINATION ${EDEM_INSTALL_CMAKEDIR})

  configure_package_config_file(cmake/edemConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/edemConfig.cmake"
    INSTALL_DESTINATION ${EDEM_INSTALL_CMAKEDIR})
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/edemConfigVersion.cmake"
    COMPATIBILITY SameMajorVersion
    ARCH_INDEPENDENT)
  install(FILES
    "${CMAKE_CURRENT_BINARY_DIR}/edemConfig.cmake"
    "${CMAKE_CURRENT_BINARY_DIR}/edemConfigVersion.cmake"
    DESTINATION ${EDEM_INSTALL_CMAKEDIR})
endif()

# ---------------------------------------------------------------- our own targets
if(EDEM_BUILD_TESTS OR EDEM_BUILD_EXAMPLES OR EDEM_BUILD_BENCHMARKS OR EDEM_BUILD_FUZZERS OR EDEM_SOAK)
  enable_testing()
endif()
if(EDEM_BUILD_TESTS OR EDEM_BUILD_EXAMPLES)
  # The examples' support headers (not installed): the examples use them, tests test them.
  add_subdirectory(examples/support)
endif()
if(EDEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(EDEM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(EDEM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(EDEM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(EDEM_SOAK)
  add_subdirectory(tests/robustness/soak)
endif()
