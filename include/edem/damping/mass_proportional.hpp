// SPDX-License-Identifier: MIT
#pragma once
/// Mass-proportional particle damping, C_i = alpha m_i (the mass part of Rayleigh damping):
/// every mode of circular frequency omega gets the damping ratio alpha / (2 omega). Unlike
/// `particle_viscous` it does not depend on the springs, which makes it the policy of
/// choice when a damping ratio for one target frequency is wanted, and the one the
/// benchmark lattice prescribes (C/m = 0.001 1/s).

#include "../detail/require.hpp"
#include "../model/damping_coefficients.hpp"  // the coefficients the model computes for it

namespace edem {

struct mass_proportional {
  template <class S>
  struct params {
    S alpha;  ///< 1/s, C/m
  };
  static constexpr bool per_particle = true;
  static constexpr bool per_spring = false;
  template <class S>
  static void validate(const params<S>& p) {
    detail::require_non_negative("mass-proportional damping alpha = C/m [1/s]", p.alpha);
  }
  template <class S>
  static S particle_coefficient(const params<S>& p, S m, S) {
    return p.alpha * m;
  }
};

}  // namespace edem
