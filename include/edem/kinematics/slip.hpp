// SPDX-License-Identifier: MIT
#pragma once
/// Slip kinematics for nailed joints, docs/method.md section 3.
///
/// Two nodes i (panel) and j (frame) that start coincident (or at a given offset s0).
/// Slip vector s = (x_j - x_i) - s0, deformation d = |s| >= 0, gradient dd/dx_j = s/|s|,
/// dd/dx_i = -s/|s|. The force on j is -P(d) s/|s|: always restoring, along the slip.
///
/// Near zero slip: the force P(d) s/d equals k0 s exactly when P is linear near the origin
/// (P = k0 d), so there is no loss of accuracy for small d; at d = 0 exactly the gradient is
/// taken as zero, which is the correct limit because P(0) = 0. No division by zero occurs.
///
/// The law sees only the slip magnitude: direction changes are followed exactly, and a
/// reversal through zero slip is a new excursion on the other side of the origin (a
/// hysteresis rule that needs signed slip should use per-axis joints instead).

#include "../concepts.hpp"
#include "../detail/require.hpp"

#include <Eigen/Core>

namespace edem {

struct slip {
  static constexpr int arity = 2;
  /// The gradients sum to zero: node 1's force is minus the sum of the others' (the
  /// buffered assembly stores one force fewer per spring).
  static constexpr int derived_node = 1;
  static constexpr const char* name = "slip";

  template <class S, int D>
  struct reference {
    vec<S, D> offset;  ///< m, s0 = initial x_j - x_i (zero for coincident nodes)
  };

  template <class S, int D>
  static reference<S, D> reference_from(const std::array<vec<S, D>, 2>& x) {
    return {x[1] - x[0]};
  }

  template <class S, int D>
  static void validate(const reference<S, D>& ref) {
    detail::require(detail::is_finite(ref.offset), "slip spring offset s0 [m]", ref.offset,
                    "finite components");
  }

  template <class S, int D>
  static measurement<S, D, 2> measure(const reference<S, D>& ref,
                                      const std::array<vec<S, D>, 2>& x) {
    // scalar element arithmetic and a select instead of a branch (vectorisable across
    // springs, like axial.hpp)
    S s[D];
    S sq = S(0);
    for (int k = 0; k < D; ++k) {
      s[k] = x[1][k] - x[0][k] - ref.offset[k];
      sq += s[k] * s[k];
    }
    using std::sqrt;
    const S d = sqrt(sq);
    const S inv = d > S(0) ? S(1) / (d > S(0) ? d : S(1)) : S(0);
    measurement<S, D, 2> m;
    m.deformation = d;
    for (int k = 0; k < D; ++k) {
      m.gradient[1][k] = s[k] * inv;
      m.gradient[0][k] = -(s[k] * inv);
    }
    return m;
  }

  /// At zero slip the joint is isotropic: k [I -I; -I I].
  template <class S, int D>
  static Eigen::Matrix<S, 2 * D, 2 * D> stiffness_matrix(const reference<S, D>&,
                                                         const std::array<vec<S, D>, 2>&, S k) {
    Eigen::Matrix<S, 2 * D, 2 * D> K;
    const auto I = Eigen::Matrix<S, D, D>::Identity();
    K << k * I, -k * I, -k * I, k * I;
    return K;
  }
};

}  // namespace edem
