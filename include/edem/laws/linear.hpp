// SPDX-License-Identifier: MIT
#pragma once
/// Linear elastic law, docs/method.md section 3: P = k d, energy E = k d^2 / 2.
///
/// Units follow the kinematics: k in N/m for axial and slip springs (P in N, d in m),
/// in N m/rad for angular springs (P is the moment M, d = theta - theta0 in rad).
/// Never breaks.

#include "../concepts.hpp"
#include "../detail/require.hpp"

namespace edem {

struct linear {
  template <class S>
  struct params {
    S k;  ///< N/m (axial, slip) or N m/rad (angular)
  };
  template <class S>
  struct state {};

  static constexpr bool can_break = false;

  template <class S>
  static void validate(const params<S>& p) {
    detail::require_positive("linear law stiffness k", p.k);
  }
  template <class S>
  static S initial_stiffness(const params<S>& p) {
    return p.k;
  }
  template <class S>
  static S max_stiffness(const params<S>& p) {
    return p.k;
  }
  template <class S>
  static law_response<S> evaluate(const params<S>& p, state<S>&, S d) {
    return {p.k * d, false};
  }
  template <class S>
  static S energy(const params<S>& p, const state<S>&, S d) {
    return p.k * d * d / S(2);
  }
};

}  // namespace edem
