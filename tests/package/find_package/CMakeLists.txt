# SPDX-License-Identifier: MIT
# A user's project that consumes an INSTALLED edem (CMAKE_PREFIX_PATH points at the prefix).
cmake_minimum_required(VERSION 3.25)
project(edem_find_package_consumer LANGUAGES CXX)

find_package(edem 0.1 CONFIG REQUIRED)

add_executable(edem_consumer main.cpp)
target_link_libraries(edem_consumer PRIVATE edem::edem)
