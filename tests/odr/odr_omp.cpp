// SPDX-License-Identifier: MIT
// Compiled with OpenMP (tests/CMakeLists.txt).
#define ODR_TEST_ENTRY run_with_openmp
#include "odr_unit.inc"
