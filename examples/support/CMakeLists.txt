# SPDX-License-Identifier: MIT
# What the example programs share and the library does not offer (examples only, never
# installed): SVG plots, JSON summaries, the command-line parser, main()'s error handling and
# the shear-wall examples' run records (VTK snapshots, failure log, checkpoint/resume).
# Included as <edem_examples/...>; tests/examples_support/ tests it through this target.
add_library(edem_examples_support INTERFACE)
target_include_directories(edem_examples_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(edem_examples_support INTERFACE edem::edem)

# The command lines (edem_examples/cli.hpp) are parsed by CLI11, header-only (Debian:
# libcli11-dev, which ships CLI11Config.cmake); the library itself does not use it. The
# examples cannot do without it; the tests of the support headers skip the parser's cases
# when <CLI/CLI.hpp> is missing.
find_package(CLI11 2.0 CONFIG)
if(CLI11_FOUND)
  target_link_libraries(edem_examples_support INTERFACE CLI11::CLI11)
elseif(EDEM_BUILD_EXAMPLES)
  message(FATAL_ERROR "edem's examples need CLI11 (<CLI/CLI.hpp>, CLI11Config.cmake) for their "
                      "command lines: install it (Debian: apt-get install libcli11-dev), point "
                      "CMAKE_PREFIX_PATH at it, or configure with -DEDEM_BUILD_EXAMPLES=OFF")
endif()
