// SPDX-License-Identifier: MIT
#pragma once
/// Particle viscous damping, docs/method.md section 2: m a + C v = F with C = 2 h sqrt(m k).
///
/// The paper does not say which spring constant k is; edem takes for each particle the sum
/// over its attached springs of the initial stiffness that spring presents at that node
/// (the largest eigenvalue of the spring's D x D diagonal block of its initial stiffness
/// matrix: k for axial and slip springs, Ks/|arm|^2 at the ends of an angular spring).
/// For one particle on one spring this makes h the fraction of critical damping.
/// The coefficient acts on absolute velocity (a dashpot to the ground): it damps rigid
/// motion as well, which is what the paper's quasi-static runs rely on to converge.

#include "../detail/require.hpp"
#include "../model/damping_coefficients.hpp"  // the coefficients the model computes for it

#include <cmath>

namespace edem {

struct particle_viscous {
  template <class S>
  struct params {
    S h;  ///< -, damping factor (fraction of critical for a single particle on its springs)
  };
  static constexpr bool per_particle = true;
  static constexpr bool per_spring = false;
  template <class S>
  static void validate(const params<S>& p) {
    detail::require_non_negative("particle viscous damping factor h", p.h);
  }
  /// C [N s/m] of a particle of mass m [kg] whose springs present stiffness k [N/m].
  template <class S>
  static S particle_coefficient(const params<S>& p, S m, S k) {
    using std::sqrt;
    return S(2) * p.h * sqrt(m * k);
  }
};

}  // namespace edem
