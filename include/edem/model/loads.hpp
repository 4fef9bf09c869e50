// SPDX-License-Identifier: MIT
#pragma once
/// Loads of a model (docs/architecture.md section 3): nodal forces with optional time
/// factors, gravity and a uniform ground acceleration (relative coordinates). The
/// assemblies add them block by block after the spring forces, loads in particle order.

#include "../detail/require.hpp"
#include "particles.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace edem::detail {

template <class S, int D>
class load_set {
 public:
  using vector = vec<S, D>;

  void add(index_t i, const vector& force, std::function<S(S)> factor) {
    detail::require(detail::is_finite(force), "nodal load [N]", force, "finite components");
    m_loads.push_back({i, force, std::move(factor)});
    m_dirty = true;  // both assemblies take the loads sorted by particle
  }
  void set_gravity(const vector& g) {
    detail::require(detail::is_finite(g), "gravity [m/s^2]", g, "finite components");
    m_gravity = g;
    m_has_gravity = !g.isZero();
  }
  void set_ground_acceleration(std::function<vector(S)> a_g) { m_ground = std::move(a_g); }
  [[nodiscard]] bool has_ground_acceleration() const { return static_cast<bool>(m_ground); }
  [[nodiscard]] bool has_body_force() const { return m_has_gravity || static_cast<bool>(m_ground); }
  [[nodiscard]] bool dirty() const { return m_dirty; }

  /// The loads in particle order (stable), for the assemblies' particle blocks.
  void sort() {
    m_order.resize(m_loads.size());
    for (std::size_t n = 0; n < m_loads.size(); ++n) m_order[n] = n;
    std::stable_sort(m_order.begin(), m_order.end(),
                     [&](std::size_t a, std::size_t b) { return m_loads[a].i < m_loads[b].i; });
    m_particle.resize(m_loads.size());
    for (std::size_t n = 0; n < m_loads.size(); ++n)
      m_particle[n] = static_cast<std::size_t>(m_loads[m_order[n]].i);
    m_now.assign(m_loads.size(), vector::Zero());
    m_dirty = false;
  }

  /// Re-sorts after loads were added; for integrators whose force f(t) starts the step
  /// (add_to_forces), adds the new loads at time t to the particles' forces, as a full
  /// force evaluation at t would.
  void sort_new(particle_set<S, D>& p, S t, bool add_to_forces) {
    const std::size_t known = m_order.size();  // the loads of the last sort
    sort();
    if (!add_to_forces) return;
    for (std::size_t n = known; n < m_loads.size(); ++n) {
      const auto& l = m_loads[n];
      const S factor = l.factor ? l.factor(t) : S(1);
      Eigen::Map<vector>(p.f.data() + p.offset(l.i)) += factor * l.force;
    }
  }

  /// Body force per unit mass [m/s^2] at time t: gravity minus the ground acceleration.
  [[nodiscard]] vector body_acceleration(S t) const {
    vector g = m_has_gravity ? m_gravity : vector::Zero();
    if (m_ground) {
      const vector a = m_ground(t);
      if (!detail::is_finite(a))
        throw std::domain_error("ground acceleration at t = " + detail::show(t) + " s is " +
                                detail::show(a) + ": expected finite components");
      g -= a;
    }
    return g;
  }

  /// Evaluates the loads' time functions at t (user code: before the parallel phase).
  void evaluate(S t) {
    for (std::size_t n = 0; n < m_order.size(); ++n) {
      const auto& l = m_loads[m_order[n]];
      m_now[n] = l.factor ? vector(l.factor(t) * l.force) : l.force;
    }
  }

  /// Particles [b, e) of one block, after their spring forces: body forces m g (when
  /// `body`), then the block's nodal loads (in the order they were added).
  void add_to_block(particle_set<S, D>& p, std::size_t b, std::size_t e, bool body,
                    const vector& g) const {
    S* f = p.f.data();
    if (body)
      for (std::size_t j = b; j < e; ++j)
        for (int k = 0; k < D; ++k) f[j * D + static_cast<std::size_t>(k)] += p.mass[j] * g[k];
    // loads of this block: m_particle is sorted (stable) by particle
    const auto first = std::lower_bound(m_particle.begin(), m_particle.end(), b);
    for (auto it = first; it != m_particle.end() && *it < e; ++it) {
      const auto n_load = static_cast<std::size_t>(it - m_particle.begin());
      for (int k = 0; k < D; ++k) f[*it * D + static_cast<std::size_t>(k)] += m_now[n_load][k];
    }
  }

  /// put(kind, particle, coordinate, value): every nodal load component ('l', or 'L' with
  /// a time factor: the force) in the order added, gravity ('g', particle -1), and 'a'
  /// (-1, -1, 1 or 0) for whether a ground acceleration is set.
  template <class Put>
  void describe(Put& put) const {
    for (const auto& l : m_loads)
      for (int k = 0; k < D; ++k) put(l.factor ? 'L' : 'l', l.i, k, l.force[k]);
    for (int k = 0; k < D; ++k) put('g', index_t(-1), k, m_gravity[k]);
    put('a', index_t(-1), -1, m_ground ? S(1) : S(0));
  }

 private:
  struct nodal_load {
    index_t i;
    vector force;
    std::function<S(S)> factor;
  };
  std::vector<nodal_load> m_loads;
  bool m_dirty = false;
  bool m_has_gravity = false;
  vector m_gravity = vector::Zero();
  std::function<vector(S)> m_ground;
  std::vector<std::size_t> m_order;     ///< loads sorted (stably) by particle
  std::vector<std::size_t> m_particle;  ///< their particles, ascending
  std::vector<vector> m_now;            ///< their forces at the current step [N]
};

}  // namespace edem::detail
