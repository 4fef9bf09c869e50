# SPDX-License-Identifier: MIT
# A user's project that vendors edem's source tree (EDEM_SOURCE_DIR) with add_subdirectory().
cmake_minimum_required(VERSION 3.25)
project(edem_add_subdirectory_consumer LANGUAGES CXX)

if(NOT EDEM_SOURCE_DIR)
  message(FATAL_ERROR "pass -DEDEM_SOURCE_DIR=<edem source tree>")
endif()
add_subdirectory(${EDEM_SOURCE_DIR} edem)

# As a subproject edem must not build its tests/examples/benchmarks nor impose its flags.
if(TARGET edem_tests OR EDEM_BUILD_TESTS OR EDEM_BUILD_EXAMPLES OR EDEM_BUILD_BENCHMARKS)
  message(FATAL_ERROR "edem's own targets leaked into the parent project")
endif()
# ... nor install its headers into the parent project's package.
if(EDEM_INSTALL)
  message(FATAL_ERROR "edem installs itself as a subproject (EDEM_INSTALL is ON)")
endif()
get_target_property(_edem_options edem INTERFACE_COMPILE_OPTIONS)
if(_edem_options)
  message(FATAL_ERROR "edem imposes compile options on its users: ${_edem_options}")
endif()

# the same consumer program for both ways of getting edem
add_executable(edem_consumer ${CMAKE_CURRENT_SOURCE_DIR}/../consumer.cpp)
target_link_libraries(edem_consumer PRIVATE edem::edem)
