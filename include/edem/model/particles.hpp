// SPDX-License-Identifier: MIT
#pragma once
/// Particle elements as a structure of arrays (docs/architecture.md section 2).
///
/// Hot data (positions, velocities, forces) are flat arrays of D scalars per particle so
/// that a particle's coordinates are adjacent and each field is one contiguous block;
/// Eigen views (`positions()` ...) give them as D x N matrices. Per-particle constants
/// (mass, inverse mass, damping coefficient) are separate arrays. std::vector storage lets
/// models grow one particle at a time in amortised O(1).

#include "../detail/require.hpp"
#include "../math/vector.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace edem {

template <class S, int D>
struct particle_set {
  using matrix_view = Eigen::Map<Eigen::Matrix<S, D, Eigen::Dynamic>>;
  using const_matrix_view = Eigen::Map<const Eigen::Matrix<S, D, Eigen::Dynamic>>;

  std::vector<S> x;         ///< m, positions, D per particle
  std::vector<S> v;         ///< m/s, velocities (central difference: at the half step)
  std::vector<S> f;         ///< N, force accumulator of the current step
  std::vector<S> mass;      ///< kg
  std::vector<S> inv_mass;  ///< 1/kg
  std::vector<S> damping;   ///< N s/m, particle viscous coefficient C (0 without it)
  std::vector<S> x0;        ///< m, initial positions (reference for prescribed motion)

  [[nodiscard]] index_t size() const { return static_cast<index_t>(mass.size()); }

  index_t add(const vec<S, D>& position, S m) {
    detail::require(detail::is_finite(position), "particle position [m]", position,
                    "finite coordinates");
    detail::require_positive("particle mass [kg]", m);
    detail::require(mass.size() < static_cast<std::size_t>(std::numeric_limits<index_t>::max()),
                    "particle count", mass.size(), "fewer than 2^31 - 1 particles");
    for (int k = 0; k < D; ++k) {
      x.push_back(position[k]);
      x0.push_back(position[k]);
      v.push_back(S(0));
      f.push_back(S(0));
    }
    mass.push_back(m);
    inv_mass.push_back(S(1) / m);
    damping.push_back(S(0));
    return static_cast<index_t>(mass.size() - 1);
  }

  static std::size_t offset(index_t i) { return static_cast<std::size_t>(i) * D; }

  [[nodiscard]] vec<S, D> position(index_t i) const {
    return Eigen::Map<const vec<S, D>>(x.data() + offset(i));
  }
  [[nodiscard]] vec<S, D> velocity(index_t i) const {
    return Eigen::Map<const vec<S, D>>(v.data() + offset(i));
  }
  [[nodiscard]] vec<S, D> force(index_t i) const {
    return Eigen::Map<const vec<S, D>>(f.data() + offset(i));
  }
  void set_position(index_t i, const vec<S, D>& p) {
    Eigen::Map<vec<S, D>>(x.data() + offset(i)) = p;
  }
  void set_velocity(index_t i, const vec<S, D>& u) {
    Eigen::Map<vec<S, D>>(v.data() + offset(i)) = u;
  }

  matrix_view positions() { return matrix_view(x.data(), D, size()); }
  const_matrix_view positions() const { return const_matrix_view(x.data(), D, size()); }
  matrix_view velocities() { return matrix_view(v.data(), D, size()); }
  const_matrix_view velocities() const { return const_matrix_view(v.data(), D, size()); }
  matrix_view forces() { return matrix_view(f.data(), D, size()); }
  const_matrix_view forces() const { return const_matrix_view(f.data(), D, size()); }
};

}  // namespace edem
