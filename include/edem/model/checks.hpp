// SPDX-License-Identifier: MIT
#pragma once
/// Input checks of the model's building API: particle, coordinate and spring indices, and
/// the stable-time-step check.

#include "../detail/require.hpp"
#include "../math/vector.hpp"

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <tuple>

namespace edem::detail {

/// Index i of one of n particles.
inline void check_particle(index_t i, index_t n, const char* what) {
  detail::require(i >= 0 && i < n, what, i, "an index in [0, " + std::to_string(n) + ")");
}
/// Coordinate k of particle i (of n).
template <int D>
void check_dof(index_t i, int k, index_t n) {
  check_particle(i, n, "constrained particle index");
  detail::require(k >= 0 && k < D, "coordinate index", k, "0.." + std::to_string(D - 1));
}
/// A spring's nodes: valid and distinct.
template <class Nodes>
void check_nodes(const Nodes& nodes, index_t n) {
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    check_particle(nodes[a], n, "spring node index");
    for (std::size_t b = 0; b < a; ++b)
      detail::require(nodes[a] != nodes[b], "spring node index (repeated)", nodes[a],
                      "distinct nodes in one spring");
  }
}
/// Index k of one of n springs of a store.
inline void check_index(std::size_t k, std::size_t n, const char* what) {
  detail::require(k < n, what, k, "an index in [0, " + std::to_string(n) + ")");
}

/// The current positions of a spring's nodes (its rest geometry when it is added).
template <class Particles, class Nodes>
auto node_positions(const Particles& p, const Nodes& nodes) {
  std::array<decltype(p.position(nodes[0])), std::tuple_size_v<Nodes>> x;
  for (std::size_t a = 0; a < nodes.size(); ++a) x[a] = p.position(nodes[a]);
  return x;
}

/// dt [s] within the stable limit 2/omega_max [s] (model::stable_dt), else std::domain_error.
template <class S>
void check_stable_dt(S dt, S limit) {
  if (dt <= limit) return;
  throw std::domain_error("time step dt = " + detail::show(dt) +
                          " s exceeds the stable limit 2/omega_max = " + detail::show(limit) +
                          " s (Gershgorin bound on the highest frequency); reduce dt, "
                          "or call allow_unstable_dt() to step anyway");
}

}  // namespace edem::detail
