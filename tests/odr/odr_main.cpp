// SPDX-License-Identifier: MIT
// One program, two translation units instantiating the same edem::model type, one built
// with -fopenmp and one without (detail/parallel.hpp): each must keep its own instantiation
// (edem::omp::model vs edem::serial::model), so the OpenMP unit really runs its parallel
// step and the serial one its serial step, and both give the same bits.
#include "odr_model.hpp"

#include <cstdio>
#include <cstring>

int main() {
  const auto a = odr_test::run_with_openmp();
  const auto b = odr_test::run_serial();
  int failures = 0;
  const auto check = [&](bool ok, const char* what) {
    if (!ok) {
      std::printf("FAILED: %s\n", what);
      ++failures;
    }
  };
  check(a.openmp, "the OpenMP unit sees _OPENMP");
  check(!b.openmp, "the serial unit does not");
  check(a.model_type != b.model_type, "the two units instantiate distinct model types");
  check(a.x.size() == b.x.size() && !a.x.empty(), "both ran the lattice");
  check(a.x.size() == b.x.size() &&
            std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(double)) == 0,
        "bit-identical positions on 2 threads and serially");
  std::printf("omp unit: %s\nserial unit: %s\n", a.model_type.c_str(), b.model_type.c_str());
  return failures == 0 ? 0 : 1;
}
