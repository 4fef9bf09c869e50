// expect-error: edem damping policy: per_particle is set but `static S particle_coefficient
// SPDX-License-Identifier: MIT
// A damping policy that declares particle coefficients but forgets particle_coefficient()
// is rejected with a message naming the missing member.
#include <edem/edem.hpp>

struct forgetful_damping {
  template <class S>
  struct params {
    S h;
  };
  static constexpr bool per_particle = true;
  static constexpr bool per_spring = false;
  template <class S>
  static void validate(const params<S>&) {}
};

int main() {
  edem::model<double, 2, forgetful_damping, edem::central_difference,
              edem::spring<edem::axial, edem::linear>>
      m(1e-4, {0.01});
  m.run(1);
}
