// expect-error: edem integrator: missing `template <bool Damped, class S, int D> static void
// after_forces SPDX-License-Identifier: MIT An integrator without after_forces() is rejected with a
// message naming the missing member.
#include <edem/edem.hpp>

struct half_integrator {
  static constexpr bool forces_at_end = false;
  static constexpr bool has_before_forces = false;
};

int main() {
  edem::model<double, 2, edem::no_damping, half_integrator, edem::spring<edem::axial, edem::linear>>
      m(1e-4);
  m.run(1);
}
