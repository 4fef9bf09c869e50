// expect-error: the rotational spring is planar
// SPDX-License-Identifier: MIT
#include <edem/edem.hpp>

int main() {
  edem::model<double, 3, edem::no_damping, edem::central_difference,
              edem::spring<edem::angular, edem::linear>>
      m(1e-4);
  m.add<edem::spring<edem::angular, edem::linear>>({0, 1, 2}, {1.0});
}
