// SPDX-License-Identifier: MIT
#pragma once
/// No damping: the undamped explicit scheme (energy is conserved up to the integrator's
/// bounded oscillation).

namespace edem {

struct no_damping {
  template <class S>
  struct params {};
  static constexpr bool per_particle = false;
  static constexpr bool per_spring = false;
  template <class S>
  static void validate(const params<S>&) {}
};

}  // namespace edem
