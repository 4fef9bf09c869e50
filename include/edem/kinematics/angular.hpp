// SPDX-License-Identifier: MIT
#pragma once
/// Three-node rotational (bending) spring, docs/method.md section 3. Planar (D = 2) only.
///
/// Nodes (A, B, C) with vertex B; a = x_A - x_B, c = x_C - x_B. theta is the signed angle
/// from a to c, theta = atan2(a x c, a . c). The deformation is theta - theta0 wrapped
/// into (-pi, pi]; it is computed with a single atan2 of the angle relative to theta0
/// (cross and dot rotated by -theta0), which is exact near 180 degrees where a straight
/// member sits (theta0 = pi) and needs no branch for the wrap.
///
/// With E = Ks d^2 / 2 and M = Ks d: dtheta/dx_A = -perp(a)/|a|^2,
/// dtheta/dx_C = perp(c)/|c|^2, dtheta/dx_B = -(sum of those), so
/// F_A = M perp(a)/|a|^2, F_C = -M perp(c)/|c|^2, F_B = -(F_A + F_C): the forces of docs/method.md
/// section 3.3.
/// The forces have zero sum and zero moment about any point.
///
/// The angle function is a policy (math/atan2.hpp): `angular` uses the branch-free
/// `rational_atan2` (within 2 ulp of std::atan2, tested), `angular_libm` calls std::atan2.
/// They agree to rounding; the rational one is several times cheaper in the hot loop.
///
/// Degenerate states: an arm of zero length makes the angle undefined; its gradient is then
/// taken as zero (no force) instead of NaN. The wrap at d = +-pi (the member folded back
/// onto itself relative to its rest angle) is a discontinuity of the energy: the spring
/// pushes towards the nearer way round.

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "../math/atan2.hpp"
#include "detail/gradient_stiffness.hpp"

#include <Eigen/Core>

#include <cmath>

namespace edem {

template <class Angle>
struct basic_angular {
  static constexpr int arity = 3;
  /// The gradients sum to zero: node 1's force is minus the sum of the others' (the
  /// buffered assembly stores one force fewer per spring).
  static constexpr int derived_node = 1;
  static constexpr const char* name = "angular";
  using angle_policy = Angle;

  template <class S, int D>
  struct reference {
    S cos0;  ///< -, cos(theta0)
    S sin0;  ///< -, sin(theta0)
  };

  /// Rest angle from an angle in radians.
  template <class S, int D = 2>
  static reference<S, D> from_angle(S theta0) {
    using std::cos;
    using std::sin;
    detail::require_finite("angular spring rest angle theta0 [rad]", theta0);
    return {cos(theta0), sin(theta0)};
  }

  template <class S, int D>
  static reference<S, D> reference_from(const std::array<vec<S, D>, 3>& x) {
    static_assert(D == 2, "edem::angular: the rotational spring is planar (D == 2)");
    const vec<S, D> a = x[0] - x[1];
    const vec<S, D> c = x[2] - x[1];
    detail::require(a.squaredNorm() > S(0), "angular spring arm |A - B|", a.norm(),
                    "> 0 (node A must not coincide with the vertex B)");
    detail::require(c.squaredNorm() > S(0), "angular spring arm |C - B|", c.norm(),
                    "> 0 (node C must not coincide with the vertex B)");
    using std::atan2;
    return from_angle<S, D>(atan2(detail::cross2<S>(a, c), a.dot(c)));
  }

  template <class S, int D>
  static void validate(const reference<S, D>& ref) {
    using std::abs;
    const S r = ref.cos0 * ref.cos0 + ref.sin0 * ref.sin0;
    detail::require(
        detail::is_finite(r) && abs(r - S(1)) < S(16) * std::numeric_limits<S>::epsilon(),
        "angular spring reference cos^2 + sin^2", r, "1 (use angular::from_angle)");
  }

  template <class S, int D>
  static measurement<S, D, 3> measure(const reference<S, D>& ref,
                                      const std::array<vec<S, D>, 3>& x) {
    static_assert(D == 2, "edem::angular: the rotational spring is planar (D == 2)");
    // scalar element arithmetic, not Eigen expressions: Eigen's own 2-wide SIMD on a
    // single spring would stop the compiler from vectorising the loop across springs
    const S a[2] = {x[0][0] - x[1][0], x[0][1] - x[1][1]};
    const S c[2] = {x[2][0] - x[1][0], x[2][1] - x[1][1]};
    const S cr = a[0] * c[1] - a[1] * c[0];
    const S dt = a[0] * c[0] + a[1] * c[1];
    // angle of c relative to a, minus theta0: rotate (dot, cross) by -theta0
    const S d = Angle::eval(cr * ref.cos0 - dt * ref.sin0, dt * ref.cos0 + cr * ref.sin0);
    const S aa = a[0] * a[0] + a[1] * a[1];
    const S cc = c[0] * c[0] + c[1] * c[1];
    // branch-free (vectorisable): the divisors are never zero, the selects give a zero
    // gradient for an arm of zero length
    const S inv_a = aa > S(0) ? S(1) / (aa > S(0) ? aa : S(1)) : S(0);
    const S inv_c = cc > S(0) ? S(1) / (cc > S(0) ? cc : S(1)) : S(0);
    // perp(v) = (-v_y, v_x); filled element by element (vectorises across springs)
    measurement<S, D, 3> m;
    m.deformation = d;
    m.gradient[0][0] = a[1] * inv_a;
    m.gradient[0][1] = -a[0] * inv_a;
    m.gradient[2][0] = -c[1] * inv_c;
    m.gradient[2][1] = c[0] * inv_c;
    m.gradient[1][0] = -(m.gradient[0][0] + m.gradient[2][0]);
    m.gradient[1][1] = -(m.gradient[0][1] + m.gradient[2][1]);
    return m;
  }

  /// Small-displacement stiffness at x: k g g^T (the M d2theta/dx2 part vanishes at rest).
  template <class S, int D>
  static Eigen::Matrix<S, 3 * D, 3 * D> stiffness_matrix(const reference<S, D>& ref,
                                                         const std::array<vec<S, D>, 3>& x, S k) {
    return detail::gradient_stiffness<S, D>(measure(ref, x).gradient, k);
  }
};

/// The rotational spring with the fast rational arctangent (the default).
using angular = basic_angular<rational_atan2_policy>;
/// The rotational spring with std::atan2 (reference variant).
using angular_libm = basic_angular<libm_atan2>;

}  // namespace edem
