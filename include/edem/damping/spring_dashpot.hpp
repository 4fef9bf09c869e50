// SPDX-License-Identifier: MIT
#pragma once
/// Spring dashpot damping: each spring gets a dashpot in parallel acting on the rate of
/// its own deformation, P_damp = c dd/dt with c = 2 h sqrt(m_eff k0), where k0 is the law's
/// initial stiffness and m_eff = 1 / sum_nodes (w_node / m_node) is the effective mass of
/// the spring's deformation mode (w_node = largest eigenvalue of the node's block of the
/// unit-stiffness matrix; 1 for both nodes of an axial or slip spring, giving
/// m_eff = m_i m_j / (m_i + m_j)). Only relative motion is damped: rigid motion is not.
///
/// dd/dt is evaluated with the velocities available when forces are computed (the half
/// step behind for central difference), which keeps the scheme explicit.

#include "../detail/require.hpp"
#include "../model/damping_coefficients.hpp"  // the coefficients the model computes for it

#include <cmath>

namespace edem {

struct spring_dashpot {
  template <class S>
  struct params {
    S h;  ///< -, damping factor (fraction of critical of each spring's own mode)
  };
  static constexpr bool per_particle = false;
  static constexpr bool per_spring = true;
  template <class S>
  static void validate(const params<S>& p) {
    detail::require_non_negative("spring dashpot damping factor h", p.h);
  }
  /// c of a spring with effective mass m_eff [kg] and initial stiffness k0.
  template <class S>
  static S spring_coefficient(const params<S>& p, S m_eff, S k0) {
    using std::sqrt;
    return S(2) * p.h * sqrt(m_eff * k0);
  }
};

}  // namespace edem
