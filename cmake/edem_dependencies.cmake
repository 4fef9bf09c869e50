# SPDX-License-Identifier: MIT
#
# Finds edem's dependencies. Included (not a function) from the root CMakeLists.txt, so the
# imported targets and doctest's CMAKE_MODULE_PATH entry are visible in the subdirectories.

find_package(Eigen3 3.4 CONFIG QUIET)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR
    "edem needs Eigen >= 3.4 (Eigen3Config.cmake not found). "
    "On Debian/Ubuntu: install Debian package libeigen3-dev. "
    "Elsewhere set Eigen3_DIR or CMAKE_PREFIX_PATH to Eigen's installation.")
endif()

# Tagged releases; only used with EDEM_FETCH_DEPS=ON on a machine that has internet.
if(EDEM_FETCH_DEPS)
  include(FetchContent)
  FetchContent_Declare(doctest SYSTEM
    GIT_REPOSITORY https://github.com/doctest/doctest.git
    GIT_TAG v2.4.11
    GIT_SHALLOW TRUE)
  FetchContent_Declare(benchmark SYSTEM
    GIT_REPOSITORY https://github.com/google/benchmark.git
    GIT_TAG v1.8.3
    GIT_SHALLOW TRUE)
endif()

if(EDEM_BUILD_TESTS)
  find_package(doctest CONFIG QUIET)
  if(NOT doctest_FOUND)
    if(EDEM_FETCH_DEPS)
      set(DOCTEST_NO_INSTALL ON CACHE BOOL "" FORCE)
      FetchContent_MakeAvailable(doctest)
      # doctest_discover_tests() lives in doctest.cmake, next to doctest's own scripts.
      list(APPEND CMAKE_MODULE_PATH "${doctest_SOURCE_DIR}/scripts/cmake")
    else()
      message(FATAL_ERROR
        "doctest not found: install Debian package doctest-dev, "
        "or configure with -DEDEM_BUILD_TESTS=OFF (or -DEDEM_FETCH_DEPS=ON to download it).")
    endif()
  endif()
endif()

if(EDEM_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG QUIET)
  if(NOT benchmark_FOUND)
    if(EDEM_FETCH_DEPS)
      set(BENCHMARK_ENABLE_TESTING OFF CACHE BOOL "" FORCE)
      set(BENCHMARK_ENABLE_INSTALL OFF CACHE BOOL "" FORCE)
      set(BENCHMARK_ENABLE_WERROR OFF CACHE BOOL "" FORCE)
      FetchContent_MakeAvailable(benchmark)
    else()
      message(FATAL_ERROR
        "Google Benchmark not found: install Debian package libbenchmark-dev, "
        "or configure with -DEDEM_BUILD_BENCHMARKS=OFF (or -DEDEM_FETCH_DEPS=ON to download it).")
    endif()
  endif()
endif()

# OpenMP is for tests and benchmarks only; the public `edem` target does not depend on it.
set(EDEM_HAVE_OPENMP OFF)
if(EDEM_USE_OPENMP AND (EDEM_BUILD_TESTS OR EDEM_BUILD_BENCHMARKS))
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    set(EDEM_HAVE_OPENMP ON)
  endif()
endif()
