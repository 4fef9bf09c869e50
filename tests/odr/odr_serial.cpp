// SPDX-License-Identifier: MIT
// Compiled without OpenMP (tests/CMakeLists.txt).
#define ODR_TEST_ENTRY run_serial
#include "odr_unit.inc"
