// SPDX-License-Identifier: MIT
#pragma once
/// The benchmark lattice (docs/architecture.md section 2), so that timings compare
/// with the reference figures: n x n particles at unit spacing, each perturbed by a uniform
/// offset in [-0.02, 0.02] (seeded), unit masses; axial springs between horizontal and
/// vertical neighbours (k = 100 N/m, L0 = 1 m) and along both diagonals of every cell
/// (k = 50 N/m, L0 = sqrt 2 m); angle springs (Ks = 10 N m/rad, theta0 = pi) at every
/// interior particle along its row and along its column. The damping (C/m = 0.001 1/s)
/// and dt (0.002 s) of the benchmark are the model's, chosen by the caller.

#include "../detail/parallel.hpp"
#include "../kinematics/angular.hpp"
#include "../kinematics/axial.hpp"
#include "../laws/linear.hpp"
#include "../model/model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace edem::specimens {
EDEM_PARALLEL_NAMESPACE_BEGIN  // holds models (detail/parallel.hpp)

    /// Order in which the lattice's springs are stored (a benchmark variable: it decides how
    /// scattered the kernel's reads of particle data are).
    enum class spring_order {
      as_built,  ///< row by row, each particle's springs together (the builder's natural order)
      sorted,    ///< each store sorted by its springs' lowest node index
      shuffled,  ///< each store in a seeded random order (worst case for caches)
    };

/// Fills an empty model with the lattice. The model must contain `Normal` (axial
/// kinematics, a law with params {k}) and `Rotational` (angular kinematics, params {k});
/// the defaults are spring<axial, linear> and spring<angular, linear>. Returns the number
/// of springs.
template <class Model, class Normal = spring<axial, linear>,
          class Rotational = spring<angular, linear>>
std::size_t build_benchmark_lattice(Model& m, int n, std::uint32_t seed = 42,
                                    spring_order order = spring_order::as_built) {
  using S = typename Model::scalar;
  using V = typename Model::vector;
  detail::require(n >= 3, "benchmark lattice size n", n, ">= 3");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  auto id = [n](int i, int j) { return static_cast<index_t>(j * n + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = i + jitter(rng);
      const double y = j + jitter(rng);
      m.add_particle(V(static_cast<S>(x), static_cast<S>(y)), S(1));
    }
  const S k_edge = S(100), k_diag = S(50), l_edge = S(1);
  const S l_diag = static_cast<S>(std::sqrt(2.0));
  struct bond {
    std::array<index_t, 2> nodes;
    S k, length;
  };
  std::vector<bond> bonds;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n) bonds.push_back({{id(i, j), id(i + 1, j)}, k_edge, l_edge});
      if (j + 1 < n) bonds.push_back({{id(i, j), id(i, j + 1)}, k_edge, l_edge});
      if (i + 1 < n && j + 1 < n) {
        bonds.push_back({{id(i, j), id(i + 1, j + 1)}, k_diag, l_diag});
        bonds.push_back({{id(i + 1, j), id(i, j + 1)}, k_diag, l_diag});
      }
    }
  std::vector<std::array<index_t, 3>> angles;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i > 0 && i + 1 < n) angles.push_back({id(i - 1, j), id(i, j), id(i + 1, j)});
      if (j > 0 && j + 1 < n) angles.push_back({id(i, j - 1), id(i, j), id(i, j + 1)});
    }
  const auto lowest = [](const auto& nodes) {
    return *std::min_element(nodes.begin(), nodes.end());
  };
  if (order == spring_order::sorted) {
    std::stable_sort(bonds.begin(), bonds.end(), [&](const bond& a, const bond& b) {
      return lowest(a.nodes) < lowest(b.nodes);
    });
    std::stable_sort(angles.begin(), angles.end(),
                     [&](const auto& a, const auto& b) { return lowest(a) < lowest(b); });
  } else if (order == spring_order::shuffled) {
    std::mt19937 shuffle_rng(seed + 1);
    std::shuffle(bonds.begin(), bonds.end(), shuffle_rng);
    std::shuffle(angles.begin(), angles.end(), shuffle_rng);
  }
  for (const auto& b : bonds) m.template add<Normal>(b.nodes, {b.k}, {b.length});
  const auto straight = Rotational::kinematics::template from_angle<S>(pi_v<S>);
  for (const auto& a : angles) m.template add<Rotational>(a, {S(10)}, straight);
  return bonds.size() + angles.size();
}

EDEM_PARALLEL_NAMESPACE_END
}  // namespace edem::specimens
