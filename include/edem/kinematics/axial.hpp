// SPDX-License-Identifier: MIT
#pragma once
/// Axial (normal) spring kinematics, docs/method.md section 3.
///
/// Two nodes i, j; length L = |x_j - x_i|, deformation d = L - L0 (elongation, tension
/// positive). Gradient: dd/dx_j = n, dd/dx_i = -n with n = (x_j - x_i) / L, so a positive
/// (tensile) force pulls the nodes together. Works in any dimension.
///
/// Degenerate state: if the nodes coincide during a run (L = 0) the direction is
/// undefined; the gradient is then zero, i.e. the spring transmits no force in that step
/// rather than producing NaN. A zero initial length is rejected at construction.

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "detail/gradient_stiffness.hpp"

#include <Eigen/Core>

#include <cmath>

namespace edem {

struct axial {
  static constexpr int arity = 2;
  /// The gradients sum to zero: node 1's force is minus the sum of the others' (the
  /// buffered assembly stores one force fewer per spring).
  static constexpr int derived_node = 1;
  static constexpr const char* name = "axial";

  template <class S, int D>
  struct reference {
    S length;  ///< m, rest length L0
  };

  template <class S, int D>
  static reference<S, D> reference_from(const std::array<vec<S, D>, 2>& x) {
    const S length = (x[1] - x[0]).norm();
    detail::require(detail::is_finite(length) && length > S(0), "axial spring rest length L0",
                    length, "a finite length > 0 (the two nodes must not coincide)");
    return {length};
  }

  template <class S, int D>
  static void validate(const reference<S, D>& ref) {
    detail::require_positive("axial spring rest length L0 [m]", ref.length);
  }

  template <class S, int D>
  static measurement<S, D, 2> measure(const reference<S, D>& ref,
                                      const std::array<vec<S, D>, 2>& x) {
    // scalar element arithmetic, not Eigen expressions: Eigen's own 2-wide SIMD on a
    // single spring would stop the compiler from vectorising the loop across springs
    S delta[D];
    S sq = S(0);
    for (int k = 0; k < D; ++k) {
      delta[k] = x[1][k] - x[0][k];
      sq += delta[k] * delta[k];
    }
    using std::sqrt;
    const S length = sqrt(sq);
    // branch-free (vectorisable): the divisor is never zero, the select zeroes n at L = 0
    const S inv = length > S(0) ? S(1) / (length > S(0) ? length : S(1)) : S(0);
    measurement<S, D, 2> m;  // filled element by element: scalar stores vectorise across springs
    m.deformation = length - ref.length;
    for (int k = 0; k < D; ++k) {
      m.gradient[1][k] = delta[k] * inv;
      m.gradient[0][k] = -(delta[k] * inv);
    }
    return m;
  }

  /// Small-displacement stiffness matrix at the configuration x for generalised stiffness
  /// k (the material part k g g^T; the geometric part P/L (I - n n^T) vanishes at rest).
  template <class S, int D>
  static Eigen::Matrix<S, 2 * D, 2 * D> stiffness_matrix(const reference<S, D>& ref,
                                                         const std::array<vec<S, D>, 2>& x, S k) {
    return detail::gradient_stiffness<S, D>(measure(ref, x).gradient, k);
  }
};

}  // namespace edem
