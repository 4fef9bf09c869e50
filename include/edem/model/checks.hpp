// SPDX-License-Identifier: MIT
#pragma once
/// Input checks of the model's building API: particle, coordinate and spring indices.

#include "../detail/require.hpp"
#include "../math/vector.hpp"

#include <cstddef>
#include <string>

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

}  // namespace edem::detail
