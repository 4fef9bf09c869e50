// SPDX-License-Identifier: MIT
// The model both translation units of edem_odr_test build: a lattice large enough to step
// on two threads (above default_parallel_min_springs), run for a few steps.
#pragma once

#include <edem/edem.hpp>
#include <edem/specimens/benchmark_lattice.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace odr_test {

struct result {
  std::vector<double> x;   ///< positions after the run
  std::string model_type;  ///< typeid name of the model type this unit instantiated
  bool openmp = false;     ///< whether this unit was compiled with OpenMP
  int step_threads = 0;    ///< threads requested
};

result run_with_openmp();  // odr_omp.cpp, compiled with -fopenmp
result run_serial();       // odr_serial.cpp, compiled without

}  // namespace odr_test
