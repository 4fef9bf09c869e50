// expect-error: this spring type is not in the model's spring list
// SPDX-License-Identifier: MIT
#include <edem/edem.hpp>

int main() {
  edem::model<double, 2, edem::no_damping, edem::central_difference,
              edem::spring<edem::axial, edem::linear>>
      m(1e-4);
  m.add<edem::spring<edem::slip, edem::linear>>({0, 1}, {1.0}, {edem::vec<double, 2>::Zero()});
}
