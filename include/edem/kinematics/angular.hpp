// SPDX-License-Identifier: MIT
#pragma once
/// Three-node rotational (bending) spring, METHOD.md section 3. Planar (D = 2) only.
///
/// Nodes (A, B, C) with vertex B; a = x_A - x_B, c = x_C - x_B. theta is the signed angle
/// from a to c, theta = atan2(a x c, a . c). The deformation is theta - theta0 wrapped
/// into (-pi, pi]; it is computed with a single atan2 of the angle relative to theta0
/// (cross and dot rotated by -theta0), which is exact near 180 degrees where a straight
/// member sits (theta0 = pi) and needs no branch for the wrap.
///
/// With E = Ks d^2 / 2 and M = Ks d: dtheta/dx_A = -perp(a)/|a|^2,
/// dtheta/dx_C = perp(c)/|c|^2, dtheta/dx_B = -(sum of those), so
/// F_A = M perp(a)/|a|^2, F_C = -M perp(c)/|c|^2, F_B = -(F_A + F_C): METHOD.md's formulas.
/// The forces have zero sum and zero moment about any point.
///
/// Degenerate states: an arm of zero length makes the angle undefined; its gradient is then
/// taken as zero (no force) instead of NaN. The wrap at d = +-pi (the member folded back
/// onto itself relative to its rest angle) is a discontinuity of the energy: the spring
/// pushes towards the nearer way round.

#include "../concepts.hpp"
#include "../detail/require.hpp"

#include <Eigen/Core>

#include <cmath>

namespace edem {

struct angular {
  static constexpr int arity = 3;
  static constexpr const char* name = "angular";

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
    detail::require(detail::is_finite(r) && abs(r - S(1)) < S(16) * std::numeric_limits<S>::epsilon(),
                    "angular spring reference cos^2 + sin^2", r, "1 (use angular::from_angle)");
  }

  template <class S, int D>
  static measurement<S, D, 3> measure(const reference<S, D>& ref,
                                      const std::array<vec<S, D>, 3>& x) {
    static_assert(D == 2, "edem::angular: the rotational spring is planar (D == 2)");
    const vec<S, D> a = x[0] - x[1];
    const vec<S, D> c = x[2] - x[1];
    const S cr = detail::cross2<S>(a, c);
    const S dt = a.dot(c);
    using std::atan2;
    // angle of c relative to a, minus theta0: rotate (dot, cross) by -theta0
    const S d = atan2(cr * ref.cos0 - dt * ref.sin0, dt * ref.cos0 + cr * ref.sin0);
    const S aa = a.squaredNorm();
    const S cc = c.squaredNorm();
    const vec<S, D> ga = aa > S(0) ? vec<S, D>(-detail::perp<S>(a) / aa) : vec<S, D>::Zero();
    const vec<S, D> gc = cc > S(0) ? vec<S, D>(detail::perp<S>(c) / cc) : vec<S, D>::Zero();
    return {d, {ga, -(ga + gc), gc}};
  }

  /// Small-displacement stiffness at x: k g g^T (the M d2theta/dx2 part vanishes at rest).
  template <class S, int D>
  static Eigen::Matrix<S, 3 * D, 3 * D> stiffness_matrix(const reference<S, D>& ref,
                                                         const std::array<vec<S, D>, 3>& x,
                                                         S k) {
    const auto m = measure(ref, x);
    Eigen::Matrix<S, 3 * D, 1> g;
    g << m.gradient[0], m.gradient[1], m.gradient[2];
    return k * g * g.transpose();
  }
};

}  // namespace edem
