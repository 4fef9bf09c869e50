// SPDX-License-Identifier: MIT
#pragma once
/// Relative rotation of two member frames in 3-D, one component per spring type: torsion
/// and bending about the two section axes of a 3-D member (docs/members_3d.md).
///
/// edem's particles are points without rotation. A 3-D member carries its section's
/// orientation in auxiliary particles: each segment has one, offset from the axis along the
/// section's local y axis (build/member_3d.hpp). A segment's frame is
///
///     e1 = along the segment,  e2 = the offset's part normal to e1 (local y),  e3 = e1 x e2,
///
/// and a rotational spring joins two frames that meet at a node J. Nodes (J, A, QA, B, QB):
/// frame a has e1 along A -> J and its arm QA, frame b has e1 along J -> B and its arm QB
/// (the arm's normal part does not depend on where along the axis it is measured, so QA may
/// sit at either end of its segment). With F = [e1 e2 e3], R = Fa^T Fb is frame b seen in
/// frame a, R0 its value at rest, and the incremental rotation in frame a is dR = R R0^T.
/// The deformation of `frame_rotation<Axis>` is its angle about frame a's axis `Axis`:
///
///     Axis 0 (torsion, about e1): atan2(dR21 - dR12, dR11 + dR22)
///     Axis 1 (bending about e2):  atan2(dR02 - dR20, dR00 + dR22)
///     Axis 2 (bending about e3):  atan2(dR10 - dR01, dR00 + dR11)
///
/// Each is exactly the angle of a rotation about that one axis, and to second order the
/// component of any small rotation. The same springs make a rigid (or, with a joint law,
/// semi-rigid) corner between two members meeting at J at any angle: R0 holds the angle.
/// The gradient is analytic (reverse mode by hand through atan2, the two rows of R the
/// angle needs and both frames: frame_angle_gradient); the same formula in forward-mode dual
/// numbers (math/dual.hpp, frame_angle) is the tests' reference. A degenerate frame
/// (zero-length segment, arm along the axis) gives no force.
/// D = 3 only.

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "../math/dual.hpp"
#include "detail/gradient_stiffness.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace edem {

namespace detail {

template <class T>
using triple = std::array<T, 3>;

template <class T>
T dot3(const triple<T>& a, const triple<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
triple<T> cross3(const triple<T>& a, const triple<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class T>
triple<T> minus3(const triple<T>& a, const triple<T>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

/// A segment frame [e1 e2 e3] with what its adjoint needs.
template <class T>
struct frame_parts {
  std::array<triple<T>, 3> e;
  triple<T> arm;
  T along;  ///< arm . e1
  T inv_u;  ///< 1 / |axis|
  T inv_n;  ///< 1 / |arm's normal part|
};

/// The frame from an axis and an arm (any vector off the axis), with the parts kept for the
/// adjoint; false if degenerate. T: a scalar or a dual number.
template <class T>
bool member_frame_parts(const triple<T>& axis, const triple<T>& arm, frame_parts<T>& f) {
  using std::sqrt;
  const T aa = dot3(axis, axis);
  if (!(value_of(aa) > 0)) return false;
  f.inv_u = T(1) / sqrt(aa);
  f.e[0] = {axis[0] * f.inv_u, axis[1] * f.inv_u, axis[2] * f.inv_u};
  f.arm = arm;
  f.along = dot3(arm, f.e[0]);
  const triple<T> normal = {arm[0] - f.along * f.e[0][0], arm[1] - f.along * f.e[0][1],
                            arm[2] - f.along * f.e[0][2]};
  const T nn = dot3(normal, normal);
  // an arm within ~1e-6 rad of the axis is degenerate (its direction is rounding noise)
  if (!(value_of(nn) > 1e-12 * value_of(dot3(arm, arm)))) return false;
  f.inv_n = T(1) / sqrt(nn);
  f.e[1] = {normal[0] * f.inv_n, normal[1] * f.inv_n, normal[2] * f.inv_n};
  f.e[2] = cross3(f.e[0], f.e[1]);
  return true;
}

/// Frame [e1 e2 e3] alone (member_frame_parts without the parts).
template <class T>
bool member_frame(const triple<T>& axis, const triple<T>& arm, std::array<triple<T>, 3>& e) {
  frame_parts<T> f;
  if (!member_frame_parts(axis, arm, f)) return false;
  e = f.e;
  return true;
}

/// R = Fa^T Fb (row-major) of the nodes (J, A, QA, B, QB); false if a frame is degenerate.
template <class T>
bool frame_pair_rotation(const std::array<triple<T>, 5>& x, std::array<T, 9>& r) {
  std::array<triple<T>, 3> ea, eb;
  if (!member_frame(minus3(x[0], x[1]), minus3(x[2], x[0]), ea)) return false;
  if (!member_frame(minus3(x[3], x[0]), minus3(x[4], x[0]), eb)) return false;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r[i * 3 + j] = dot3(ea[i], eb[j]);
  return true;
}

/// The angle about axis `Axis` of dR = R R0^T (see the top of the file).
template <int Axis, class T, class S>
T frame_angle(const std::array<T, 9>& r, const std::array<S, 9>& r0) {
  using std::atan2;
  const auto dr = [&](std::size_t i, std::size_t j) {
    return r[i * 3] * r0[j * 3] + r[i * 3 + 1] * r0[j * 3 + 1] + r[i * 3 + 2] * r0[j * 3 + 2];
  };
  if constexpr (Axis == 0) return atan2(dr(2, 1) - dr(1, 2), dr(1, 1) + dr(2, 2));
  if constexpr (Axis == 1) return atan2(dr(0, 2) - dr(2, 0), dr(0, 0) + dr(2, 2));
  if constexpr (Axis == 2) return atan2(dr(1, 0) - dr(0, 1), dr(0, 0) + dr(1, 1));
}

/// Reverse mode through member_frame_parts: from g[i] = d(angle)/d(e_i) to the gradients
/// with respect to the axis (g_axis) and the arm (g_arm).
template <class S>
void member_frame_adjoint(const frame_parts<S>& f, std::array<triple<S>, 3> g, triple<S>& g_axis,
                          triple<S>& g_arm) {
  const auto axpy = [](triple<S>& y, S a, const triple<S>& x) {
    y[0] += a * x[0];
    y[1] += a * x[1];
    y[2] += a * x[2];
  };
  // e3 = e1 x e2
  const triple<S> c1 = cross3(f.e[1], g[2]);
  const triple<S> c2 = cross3(g[2], f.e[0]);
  axpy(g[0], S(1), c1);
  axpy(g[1], S(1), c2);
  // e2 = n / |n|
  triple<S> gn = g[1];
  axpy(gn, -dot3(g[1], f.e[1]), f.e[1]);
  gn = {gn[0] * f.inv_n, gn[1] * f.inv_n, gn[2] * f.inv_n};
  // n = arm - (arm . e1) e1
  g_arm = gn;
  axpy(g_arm, -dot3(gn, f.e[0]), f.e[0]);
  axpy(g[0], -dot3(f.e[0], gn), f.arm);
  axpy(g[0], -f.along, gn);
  // e1 = u / |u|
  g_axis = g[0];
  axpy(g_axis, -dot3(g[0], f.e[0]), f.e[0]);
  g_axis = {g_axis[0] * f.inv_u, g_axis[1] * f.inv_u, g_axis[2] * f.inv_u};
}

/// The angle about axis `Axis` of dR = R R0^T at the nodes x = (J, A, QA, B, QB) and its
/// gradient (analytic: the chain rule through atan2, R's two rows it needs, and both
/// frames); false, with no gradient, if a frame is degenerate. The value is computed as
/// frame_angle computes it; the gradient agrees with the dual-number one to rounding
/// (tests/build/test_member_3d.cpp).
template <int Axis, class S>
bool frame_angle_gradient(const std::array<triple<S>, 5>& x, const std::array<S, 9>& r0,
                          S& angle, std::array<triple<S>, 5>& grad) {
  using std::atan2;
  frame_parts<S> fa, fb;
  if (!member_frame_parts(minus3(x[0], x[1]), minus3(x[2], x[0]), fa)) return false;
  if (!member_frame_parts(minus3(x[3], x[0]), minus3(x[4], x[0]), fb)) return false;
  constexpr std::size_t p = (Axis + 1) % 3, q = (Axis + 2) % 3;
  std::array<S, 3> rp, rq;  // rows p and q of R = Fa^T Fb
  for (std::size_t k = 0; k < 3; ++k) {
    rp[k] = dot3(fa.e[p], fb.e[k]);
    rq[k] = dot3(fa.e[q], fb.e[k]);
  }
  const auto dr = [&](const std::array<S, 3>& row, std::size_t j) {
    return row[0] * r0[j * 3] + row[1] * r0[j * 3 + 1] + row[2] * r0[j * 3 + 2];
  };
  const S sn = dr(rq, p) - dr(rp, q);
  const S cs = dr(rp, p) + dr(rq, q);
  angle = atan2(sn, cs);
  const S r2 = sn * sn + cs * cs;
  if (!(r2 > S(0))) {  // a half turn about another axis: the angle has no gradient (as atan2's
    for (auto& g : grad) g = {S(0), S(0), S(0)};  // dual: zero, not NaN)
    return true;
  }
  const S w = S(1) / r2;
  // d(angle)/d(r_pk) = alpha_k, d(angle)/d(r_qk) = beta_k
  std::array<S, 3> alpha, beta;
  for (std::size_t k = 0; k < 3; ++k) {
    alpha[k] = w * (-cs * r0[q * 3 + k] - sn * r0[p * 3 + k]);
    beta[k] = w * (cs * r0[p * 3 + k] - sn * r0[q * 3 + k]);
  }
  std::array<triple<S>, 3> ga{}, gb{};
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t c = 0; c < 3; ++c) {
      ga[p][c] += alpha[k] * fb.e[k][c];
      ga[q][c] += beta[k] * fb.e[k][c];
      gb[k][c] = alpha[k] * fa.e[p][c] + beta[k] * fa.e[q][c];
    }
  triple<S> ua, arm_a, ub, arm_b;
  member_frame_adjoint(fa, ga, ua, arm_a);
  member_frame_adjoint(fb, gb, ub, arm_b);
  for (std::size_t c = 0; c < 3; ++c) {
    grad[0][c] = ua[c] - arm_a[c] - ub[c] - arm_b[c];  // J
    grad[1][c] = -ua[c];                              // A
    grad[2][c] = arm_a[c];                            // QA
    grad[3][c] = ub[c];                               // B
    grad[4][c] = arm_b[c];                            // QB
  }
  return true;
}

}  // namespace detail

template <int Axis>
struct frame_rotation {
  static_assert(Axis >= 0 && Axis <= 2, "edem::frame_rotation: Axis is 0, 1 or 2");
  static constexpr int arity = 5;
  static constexpr const char* name = Axis == 0   ? "frame_rotation_torsion"
                                      : Axis == 1 ? "frame_rotation_bending_y"
                                                  : "frame_rotation_bending_z";

  template <class S, int D>
  struct reference {
    std::array<S, 9> r0;  ///< -, R0 = Fa^T Fb at rest, row-major
  };

  template <class S, int D>
  static reference<S, D> reference_from(const std::array<vec<S, D>, 5>& x) {
    static_assert(D == 3, "edem::frame_rotation: 3-D members only (D == 3)");
    reference<S, D> ref{};
    const bool ok = detail::frame_pair_rotation(triples(x), ref.r0);
    detail::require(ok, "frame_rotation spring: degenerate frame at node J", x[0],
                    "segments of non-zero length and arms off the member axis");
    return ref;
  }

  template <class S, int D>
  static void validate(const reference<S, D>& ref) {
    using std::abs;
    S worst = S(0);
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        S rr = S(0);
        for (std::size_t k = 0; k < 3; ++k) rr += ref.r0[i * 3 + k] * ref.r0[j * 3 + k];
        worst = std::max(worst, abs(rr - (i == j ? S(1) : S(0))));
      }
    detail::require(detail::is_finite(worst) && worst < S(1e3) * std::numeric_limits<S>::epsilon(),
                    "frame_rotation reference: largest entry of |R0 R0^T - I|", worst,
                    "a rotation matrix (0 to rounding)");
  }

  template <class S, int D>
  static measurement<S, D, 5> measure(const reference<S, D>& ref,
                                      const std::array<vec<S, D>, 5>& x) {
    static_assert(D == 3, "edem::frame_rotation: 3-D members only (D == 3)");
    measurement<S, D, 5> m;
    std::array<detail::triple<S>, 5> g;
    S angle = S(0);
    if (!detail::frame_angle_gradient<Axis>(triples(x), ref.r0, angle, g)) {
      m.deformation = S(0);
      for (auto& v : m.gradient) v.setZero();
      return m;
    }
    m.deformation = angle;
    for (std::size_t n = 0; n < 5; ++n)
      for (std::size_t k = 0; k < 3; ++k) m.gradient[n][static_cast<Eigen::Index>(k)] = g[n][k];
    return m;
  }

  /// Small-displacement stiffness at x: k g g^T.
  template <class S, int D>
  static Eigen::Matrix<S, 5 * D, 5 * D> stiffness_matrix(const reference<S, D>& ref,
                                                         const std::array<vec<S, D>, 5>& x, S k) {
    return detail::gradient_stiffness<S, D>(measure(ref, x).gradient, k);
  }

 private:
  template <class S, int D>
  static std::array<detail::triple<S>, 5> triples(const std::array<vec<S, D>, 5>& x) {
    std::array<detail::triple<S>, 5> t;
    for (std::size_t n = 0; n < 5; ++n)
      for (std::size_t k = 0; k < 3; ++k) t[n][k] = x[n][static_cast<Eigen::Index>(k)];
    return t;
  }
};

/// Torsion and bending about the section's local y and z axes (docs/members_3d.md).
using member_torsion = frame_rotation<0>;
using member_bending_y = frame_rotation<1>;
using member_bending_z = frame_rotation<2>;

}  // namespace edem
