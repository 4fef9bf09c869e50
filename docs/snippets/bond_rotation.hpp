// SPDX-License-Identifier: MIT
#pragma once
// docs/extending.md, "Adding a kinematics": the rotation of a two-node bond against its rest
// direction, e.g. a semi-rigid column base (a rotational spring from a column's first segment
// to the ground). The code between the [kinematics] markers is shown in the document.

#include <edem/concepts.hpp>
#include <edem/detail/require.hpp>
#include <edem/math/atan2.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>

namespace mylib {

// [kinematics]
/// Rotation of the bond r = x_1 - x_0 from its rest direction u0 (planar, D = 2):
///
///     d = atan2(u0 x r, u0 . r)           in (-pi, pi], counter-clockwise positive [rad]
///     dd/dx_1 = perp(r) / |r|^2,  dd/dx_0 = -perp(r) / |r|^2,   perp(v) = (-v_y, v_x)
///
/// With a law P(d) (a moment, N m) the nodal forces are -P dd/dx: a couple of forces
/// P / |r| across the bond. They sum to zero; their moment, -P, is the reaction of the
/// ground (the spring's other end is the fixed direction u0, not a node). A bond of zero
/// length has no direction: its gradient is then zero (no force) instead of NaN.
struct bond_rotation {
  static constexpr int arity = 2;
  static constexpr int derived_node = 1;  ///< the gradients sum to zero (optional member)
  static constexpr const char* name = "bond_rotation";

  template <class S, int D>
  struct reference {
    S cos0;  ///< -, rest direction u0 = (cos0, sin0)
    S sin0;  ///< -
  };

  template <class S, int D>
  static reference<S, D> reference_from(const std::array<edem::vec<S, D>, 2>& x) {
    static_assert(D == 2, "mylib::bond_rotation is planar (D == 2)");
    const edem::vec<S, D> r = x[1] - x[0];
    const S length = r.norm();
    edem::detail::require(edem::detail::is_finite(length) && length > S(0),
                          "bond_rotation bond length [m]", length,
                          "a finite length > 0 (the two nodes must not coincide)");
    return {r[0] / length, r[1] / length};
  }

  template <class S, int D>
  static void validate(const reference<S, D>& ref) {
    using std::abs;
    const S n = ref.cos0 * ref.cos0 + ref.sin0 * ref.sin0;
    edem::detail::require(edem::detail::is_finite(n) &&
                              abs(n - S(1)) < S(16) * std::numeric_limits<S>::epsilon(),
                          "bond_rotation rest direction cos0^2 + sin0^2", n, "1 (a unit vector)");
  }

  template <class S, int D>
  static edem::measurement<S, D, 2> measure(const reference<S, D>& ref,
                                            const std::array<edem::vec<S, D>, 2>& x) {
    static_assert(D == 2, "mylib::bond_rotation is planar (D == 2)");
    // scalar arithmetic and selects, as the library's kinematics: vectorisable across springs
    const S r[2] = {x[1][0] - x[0][0], x[1][1] - x[0][1]};
    const S cross = ref.cos0 * r[1] - ref.sin0 * r[0];
    const S dot = ref.cos0 * r[0] + ref.sin0 * r[1];
    const S rr = r[0] * r[0] + r[1] * r[1];
    const S inv = rr > S(0) ? S(1) / (rr > S(0) ? rr : S(1)) : S(0);
    edem::measurement<S, D, 2> m;
    m.deformation = edem::rational_atan2(cross, dot);
    m.gradient[1][0] = -r[1] * inv;
    m.gradient[1][1] = r[0] * inv;
    m.gradient[0][0] = -m.gradient[1][0];
    m.gradient[0][1] = -m.gradient[1][1];
    return m;
  }

  /// Small-displacement stiffness k g g^T (the part P d2d/dx2 vanishes at rest); used for the
  /// stable time step (with the law's max_stiffness) and the damping coefficients (k = 1).
  template <class S, int D>
  static Eigen::Matrix<S, 2 * D, 2 * D> stiffness_matrix(const reference<S, D>& ref,
                                                         const std::array<edem::vec<S, D>, 2>& x,
                                                         S k) {
    const auto m = measure(ref, x);
    Eigen::Matrix<S, 2 * D, 1> g;
    g << m.gradient[0], m.gradient[1];
    return k * g * g.transpose();
  }
};
// [kinematics]

}  // namespace mylib
