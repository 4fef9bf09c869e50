# SPDX-License-Identifier: MIT
# What the example programs share and the library does not offer (examples only, never
# installed): SVG plots, JSON summaries, the command-line parser, main()'s error handling and
# the shear-wall examples' run records (VTK snapshots, failure log, checkpoint/resume).
# Included as <edem_examples/...>; tests/examples_support/ tests it through this target.
add_library(edem_examples_support INTERFACE)
target_include_directories(edem_examples_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(edem_examples_support INTERFACE edem::edem)
