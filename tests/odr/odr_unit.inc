// SPDX-License-Identifier: MIT
// The body both units of edem_odr_test compile (odr_omp.cpp with OpenMP, odr_serial.cpp
// without): the same source, hence the same model type as written.
#include "odr_model.hpp"

#include <typeinfo>

namespace {
using normal = edem::spring<edem::axial, edem::linear>;
using rotational = edem::spring<edem::angular, edem::linear>;
using lattice =
    edem::model<double, 2, edem::mass_proportional, edem::central_difference, normal, rotational>;
}  // namespace

namespace odr_test {
result ODR_TEST_ENTRY() {
  lattice m(0.002, {0.001});
  edem::specimens::build_benchmark_lattice(m, 60);  // > 8192 springs: threads run
  m.set_threads(2);
  m.run(50);
  result r;
  r.x = m.particles().x;
  r.model_type = typeid(lattice).name();
  r.openmp = edem::detail::have_openmp;
  r.step_threads = m.threads();
  return r;
}
}  // namespace odr_test
