// SPDX-License-Identifier: MIT
#pragma once
// docs/extending.md, "Adding an integrator": leapfrog with the damping force taken from the
// previous half-step velocity (explicit), a variant for comparison with central_difference,
// which averages the old and new velocities (implicit). The code between the [integrator]
// markers is shown in the document.

#include <edem/model/particles.hpp>

#include <cstddef>

namespace mylib {

// [integrator]
/// v(n+1/2) = v(n-1/2) + dt (F(n) - C v(n-1/2)) / m,   x(n+1) = x(n) + dt v(n+1/2).
/// Undamped it is central_difference operation for operation. Damped it is first order in
/// C dt / m and needs C dt / m < 2 besides dt < 2 / omega_max.
struct leapfrog_explicit_damping {
  static constexpr const char* name = "leapfrog_explicit_damping";
  static constexpr bool forces_at_end = false;      ///< forces at the start-of-step x(n)
  static constexpr bool has_before_forces = false;  ///< nothing to do before the forces

  /// Damping + integration of particles [begin, end), once their forces are complete.
  /// Damped = the damping policy has particle coefficients (p.damping[i], N s/m).
  template <bool Damped, class S, int D>
  static void after_forces(edem::particle_set<S, D>& p, S dt, std::size_t begin,
                           std::size_t end) {
    S* __restrict x = p.x.data();
    S* __restrict v = p.v.data();
    const S* __restrict f = p.f.data();
    for (std::size_t i = begin; i < end; ++i) {
      const S dt_m = dt * p.inv_mass[i];
      for (std::size_t k = i * D; k < i * D + D; ++k) {
        if constexpr (Damped)
          v[k] += dt_m * (f[k] - p.damping[i] * v[k]);
        else
          v[k] += dt_m * f[k];
        x[k] += dt * v[k];
      }
    }
  }
};
// [integrator]

}  // namespace mylib
