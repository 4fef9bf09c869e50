// SPDX-License-Identifier: MIT
#pragma once
/// Supports of a model (docs/architecture.md section 3): fixed and prescribed coordinates
/// and one-sided rollers, applied after the integration (and, for integrators whose forces
/// are evaluated at the end of the step, before the forces too).

#include "../detail/require.hpp"
#include "particles.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace edem {

/// Which side of a one-sided roller is forbidden.
enum class roller_side {
  below_max,  ///< coordinate may not exceed the bound (blocks upward motion for y)
  above_min,  ///< coordinate may not fall below the bound
};

namespace detail {

template <class S, int D>
class constraint_set {
 public:
  /// Fixes coordinate k of particle i at `value` [m].
  void fix(index_t i, int k, S value) {
    check_not_driven(i, k, "fix");
    m_fixed.push_back({i, k, value});
  }
  void add_roller(index_t i, int k, S bound, roller_side side) {
    detail::require_finite("roller bound [m]", bound);
    m_rollers.push_back({i, k, bound, side});
  }
  void prescribe(index_t i, int k, std::function<S(S)> displacement) {
    check_not_driven(i, k, "prescribe");
    detail::require(static_cast<bool>(displacement), "prescribed displacement function", "empty",
                    "a callable u(t) [m]");
    m_prescribed.push_back({i, k, std::move(displacement)});
  }

  /// Fixed, prescribed (at t + dt, velocity the step's mean) and rollers, in that order.
  void apply(particle_set<S, D>& p, S t, S dt) const {
    const S t_next = t + dt;
    for (const auto& d : m_fixed) {
      const std::size_t r = p.offset(d.i) + static_cast<std::size_t>(d.k);
      p.x[r] = d.value;
      p.v[r] = S(0);
    }
    for (const auto& d : m_prescribed) {
      const std::size_t r = p.offset(d.i) + static_cast<std::size_t>(d.k);
      const S u1 = d.u(t_next);
      p.v[r] = (u1 - d.u(t)) / dt;
      p.x[r] = p.x0[r] + u1;
    }
    for (const auto& c : m_rollers) {
      const std::size_t r = p.offset(c.i) + static_cast<std::size_t>(c.k);
      const bool past = c.side == roller_side::below_max ? p.x[r] > c.bound : p.x[r] < c.bound;
      if (past) {
        p.x[r] = c.bound;
        p.v[r] = S(0);
      }
    }
  }

  /// Driven coordinates at time t (x0 + u(t)), before the forces.
  void apply_prescribed_motion(particle_set<S, D>& p, S t) const {
    for (const auto& d : m_prescribed) {
      const std::size_t r = p.offset(d.i) + static_cast<std::size_t>(d.k);
      p.x[r] = p.x0[r] + d.u(t);
    }
  }

  /// 1 for every fixed or prescribed coordinate of the flat arrays of n_values values.
  [[nodiscard]] std::vector<std::uint8_t> constrained_dofs(std::size_t n_values) const {
    std::vector<std::uint8_t> c(n_values, 0);
    for (const auto& d : m_fixed)
      c[particle_set<S, D>::offset(d.i) + static_cast<std::size_t>(d.k)] = 1;
    for (const auto& d : m_prescribed)
      c[particle_set<S, D>::offset(d.i) + static_cast<std::size_t>(d.k)] = 1;
    return c;
  }

  /// True if every prescribed coordinate is finite.
  [[nodiscard]] bool prescribed_finite(const particle_set<S, D>& p) const {
    for (const auto& d : m_prescribed)
      if (!detail::is_finite(p.x[p.offset(d.i) + static_cast<std::size_t>(d.k)])) return false;
    return true;
  }

  /// put(kind, particle, coordinate, value): 'f' fixed (the position), 'p' prescribed (0),
  /// 'r' / 'R' roller below_max / above_min (the bound), in the order they were added.
  template <class Put>
  void describe(Put& put) const {
    for (const auto& d : m_fixed) put('f', d.i, d.k, d.value);
    for (const auto& d : m_prescribed) put('p', d.i, d.k, S(0));
    for (const auto& r : m_rollers)
      put(r.side == roller_side::below_max ? 'r' : 'R', r.i, r.k, r.bound);
  }

 private:
  struct fixed_dof {
    index_t i;
    int k;
    S value;
  };
  struct roller {
    index_t i;
    int k;
    S bound;
    roller_side side;
  };
  struct prescribed_dof {
    index_t i;
    int k;
    std::function<S(S)> u;
  };

  /// A coordinate is either fixed or prescribed, once: a second rule would silently win.
  void check_not_driven(index_t i, int k, const char* action) const {
    const auto taken = [&](const auto& list) {
      return std::any_of(list.begin(), list.end(),
                         [&](const auto& d) { return d.i == i && d.k == k; });
    };
    detail::require(!taken(m_fixed) && !taken(m_prescribed),
                    std::string(action) + ": coordinate " + std::to_string(k) + " of particle", i,
                    "a coordinate that is not already fixed or prescribed");
  }

  std::vector<fixed_dof> m_fixed;
  std::vector<roller> m_rollers;
  std::vector<prescribed_dof> m_prescribed;
};

}  // namespace detail
}  // namespace edem
