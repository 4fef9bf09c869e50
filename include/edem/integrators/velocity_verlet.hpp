// SPDX-License-Identifier: MIT
#pragma once
/// Velocity Verlet, a variant for comparison with central difference. Positions and
/// velocities are both at whole steps (v(n), not v(n-1/2)), which makes kinetic energy
/// exact at output times. Kick-drift-kick:
///
///     v(n+1/2) = v(n) + dt/2 (F(n) - C v(n)) / m       (damping explicit in the first kick)
///     x(n+1)   = x(n) + dt v(n+1/2)
///     F(n+1)   = forces at x(n+1)
///     v(n+1)   = [v(n+1/2) + dt/2 F(n+1)/m] / (1 + C dt/2m)   (implicit in the second)
///
/// Eliminating v(n) from these formulas gives exactly the central-difference recursion for
/// v(n+1/2), with or without particle damping: the positions are those of central
/// difference started from v(-1/2) = v(0) - dt/2 a(0) (the physics tests measure 4e-16 m).
/// What differs is where velocities are known, and the start. Needs forces at the start:
/// the model evaluates them before step 0.

#include "../model/particles.hpp"

#include <cstddef>

namespace edem {

struct velocity_verlet {
  static constexpr const char* name = "velocity_verlet";
  /// Forces are evaluated at the end-of-step positions x(n+1).
  static constexpr bool forces_at_end = true;

  template <bool Damped, class S, int D>
  static void before_forces(particle_set<S, D>& p, S dt) {
    before_forces<Damped>(p, dt, 0, p.mass.size());
  }
  /// The same for particles [begin, end) (the model splits the particles over threads).
  template <bool Damped, class S, int D>
  static void before_forces(particle_set<S, D>& p, S dt, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const S h_m = dt * p.inv_mass[i] / S(2);
      for (std::size_t k = i * D; k < i * D + D; ++k) {
        if constexpr (Damped)
          p.v[k] += h_m * (p.f[k] - p.damping[i] * p.v[k]);
        else
          p.v[k] += h_m * p.f[k];
        p.x[k] += dt * p.v[k];
      }
    }
  }

  template <bool Damped, class S, int D>
  static void after_forces(particle_set<S, D>& p, S dt) {
    after_forces<Damped>(p, dt, 0, p.mass.size());
  }
  /// The same for particles [begin, end) (the model splits the particles over threads).
  template <bool Damped, class S, int D>
  static void after_forces(particle_set<S, D>& p, S dt, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const S h_m = dt * p.inv_mass[i] / S(2);
      for (std::size_t k = i * D; k < i * D + D; ++k) {
        if constexpr (Damped)
          p.v[k] = (p.v[k] + h_m * p.f[k]) / (S(1) + p.damping[i] * h_m);
        else
          p.v[k] += h_m * p.f[k];
      }
    }
  }
};

}  // namespace edem
