# SPDX-License-Identifier: MIT
# A user's project that consumes an INSTALLED edem (CMAKE_PREFIX_PATH points at the prefix).
cmake_minimum_required(VERSION 3.25)
project(edem_find_package_consumer LANGUAGES CXX)

find_package(edem 0.1 CONFIG REQUIRED)

# the same consumer program for both ways of getting edem
add_executable(edem_consumer ${CMAKE_CURRENT_SOURCE_DIR}/../consumer.cpp)
target_link_libraries(edem_consumer PRIVATE edem::edem)
