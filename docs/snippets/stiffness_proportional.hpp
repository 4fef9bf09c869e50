// SPDX-License-Identifier: MIT
#pragma once
// docs/extending.md, "Adding a damping policy": the stiffness part of Rayleigh damping as
// spring dashpots. The code between the [damping] markers is shown in the document.

#include <edem/detail/require.hpp>

namespace mylib {

// [damping]
/// Stiffness-proportional damping: a dashpot c = beta k0 in parallel with every spring
/// (k0 = the law's initial stiffness), acting on the rate of the spring's deformation.
/// A linear structure then has C = beta K, and its mode of circular frequency omega the
/// damping ratio zeta = beta omega / 2: high modes are damped most, rigid motion not at all.
struct stiffness_proportional {
  template <class S>
  struct params {
    S beta;  ///< s, c / k0
  };
  static constexpr bool per_particle = false;  ///< no particle coefficient C_i
  static constexpr bool per_spring = true;     ///< a dashpot per spring

  template <class S>
  static void validate(const params<S>& p) {
    edem::detail::require_non_negative("stiffness-proportional damping beta [s]", p.beta);
  }
  /// c [N s/m] of a spring with initial stiffness k0 [N/m]; m_eff [kg] (the effective mass
  /// of the spring's deformation mode) is not needed here.
  template <class S>
  static S spring_coefficient(const params<S>& p, S /*m_eff*/, S k0) {
    return p.beta * k0;
  }
};
// [damping]

}  // namespace mylib
