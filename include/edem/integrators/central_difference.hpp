// SPDX-License-Identifier: MIT
#pragma once
/// Central difference (leapfrog), docs/method.md section 2. Velocities live at half steps:
///
///     v(n+1/2) = [ (1 - C dt/2m) v(n-1/2) + dt F(n)/m ] / (1 + C dt/2m)
///     x(n+1)   = x(n) + dt v(n+1/2)
///
/// The damping term is the average of v(n-1/2) and v(n+1/2), so damping never limits the
/// stable step: stability needs dt < 2/omega_max only. Second order in dt. The initial
/// velocity given by the user is taken as v(-1/2).

#include "../model/particles.hpp"

#include <cstddef>

namespace edem {

struct central_difference {
  static constexpr const char* name = "central_difference";
  /// Forces are evaluated at the start-of-step positions x(n).
  static constexpr bool forces_at_end = false;
  static constexpr bool has_before_forces = false;  ///< before_forces does nothing

  template <bool Damped, class S, int D>
  static void before_forces(particle_set<S, D>&, S) {}
  template <bool Damped, class S, int D>
  static void before_forces(particle_set<S, D>&, S, std::size_t, std::size_t) {}

  template <bool Damped, class S, int D>
  static void after_forces(particle_set<S, D>& p, S dt) {
    after_forces<Damped>(p, dt, 0, p.mass.size());
  }
  /// The same for particles [begin, end) (the model splits the particles over threads).
  template <bool Damped, class S, int D>
  static void after_forces(particle_set<S, D>& p, S dt, std::size_t begin, std::size_t end) {
    S* __restrict x = p.x.data();
    S* __restrict v = p.v.data();
    const S* __restrict f = p.f.data();
    for (std::size_t i = begin; i < end; ++i) {
      const S dt_m = dt * p.inv_mass[i];
      if constexpr (Damped) {
        const S a = p.damping[i] * dt_m / S(2);
        const S inv = S(1) / (S(1) + a);
        for (std::size_t k = i * D; k < i * D + D; ++k) {
          v[k] = ((S(1) - a) * v[k] + dt_m * f[k]) * inv;
          x[k] += dt * v[k];
        }
      } else {
        for (std::size_t k = i * D; k < i * D + D; ++k) {
          v[k] += dt_m * f[k];
          x[k] += dt * v[k];
        }
      }
    }
  }
};

}  // namespace edem
