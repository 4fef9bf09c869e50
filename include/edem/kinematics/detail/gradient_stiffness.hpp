// SPDX-License-Identifier: MIT
#pragma once
/// The material stiffness of a spring from its measurement gradient: k g g^T, with g the
/// node gradients dd/dx_node stacked into one vector of N * D entries. Shared by the
/// kinematics' stiffness_matrix(); a geometric term, where a kinematics has one, is its own.

#include "../../concepts.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>

namespace edem::detail {

template <class S, int D, std::size_t N>
Eigen::Matrix<S, static_cast<int>(N) * D, static_cast<int>(N) * D> gradient_stiffness(
    const std::array<vec<S, D>, N>& gradient, S k) {
  constexpr int n = static_cast<int>(N);
  Eigen::Matrix<S, n * D, 1> g;
  for (int a = 0; a < n; ++a) g.template segment<D>(a * D) = gradient[static_cast<std::size_t>(a)];
  return k * g * g.transpose();
}

}  // namespace edem::detail
