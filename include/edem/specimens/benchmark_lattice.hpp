// SPDX-License-Identifier: MIT
#pragma once
/// The benchmark lattice (issue "Benchmarks and a fast core loop"), so that timings compare
/// with the reference figures: n x n particles at unit spacing, each perturbed by a uniform
/// offset in [-0.02, 0.02] (seeded), unit masses; axial springs between horizontal and
/// vertical neighbours (k = 100 N/m, L0 = 1 m) and along both diagonals of every cell
/// (k = 50 N/m, L0 = sqrt 2 m); angle springs (Ks = 10 N m/rad, theta0 = pi) at every
/// interior particle along its row and along its column. The damping (C/m = 0.001 1/s)
/// and dt (0.002 s) of the benchmark are the model's, chosen by the caller.

#include "../kinematics/angular.hpp"
#include "../kinematics/axial.hpp"
#include "../laws/linear.hpp"
#include "../model/model.hpp"

#include <cmath>
#include <cstdint>
#include <random>

namespace edem::specimens {

/// Fills an empty model with the lattice. The model must contain
/// spring<axial, linear> and spring<angular, linear>. Returns the number of springs.
template <class Model>
std::size_t build_benchmark_lattice(Model& m, int n, std::uint32_t seed = 42) {
  using S = typename Model::scalar;
  using V = typename Model::vector;
  using normal = spring<axial, linear>;
  using rotational = spring<angular, linear>;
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
  std::size_t count = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n) m.template add<normal>({id(i, j), id(i + 1, j)}, {k_edge}, {l_edge}), ++count;
      if (j + 1 < n) m.template add<normal>({id(i, j), id(i, j + 1)}, {k_edge}, {l_edge}), ++count;
      if (i + 1 < n && j + 1 < n) {
        m.template add<normal>({id(i, j), id(i + 1, j + 1)}, {k_diag}, {l_diag});
        m.template add<normal>({id(i + 1, j), id(i, j + 1)}, {k_diag}, {l_diag});
        count += 2;
      }
    }
  const auto straight = angular::from_angle<S>(pi_v<S>);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i > 0 && i + 1 < n)
        m.template add<rotational>({id(i - 1, j), id(i, j), id(i + 1, j)}, {S(10)}, straight), ++count;
      if (j > 0 && j + 1 < n)
        m.template add<rotational>({id(i, j - 1), id(i, j), id(i, j + 1)}, {S(10)}, straight), ++count;
    }
  return count;
}

}  // namespace edem::specimens
