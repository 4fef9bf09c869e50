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
/// The gradient comes from the formula by forward-mode dual numbers (math/dual.hpp), exact to
/// rounding; a degenerate frame (zero-length segment, arm along the axis) gives no force.
/// D = 3 only.

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "../math/dual.hpp"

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

/// Frame [e1 e2 e3] from an axis and an arm (any vector off the axis); false if degenerate.
template <class T>
bool member_frame(const triple<T>& axis, const triple<T>& arm, std::array<triple<T>, 3>& e) {
  using std::sqrt;
  const T aa = dot3(axis, axis);
  if (!(value_of(aa) > 0)) return false;
  const T inv_a = T(1) / sqrt(aa);
  e[0] = {axis[0] * inv_a, axis[1] * inv_a, axis[2] * inv_a};
  const T along = dot3(arm, e[0]);
  const triple<T> normal = {arm[0] - along * e[0][0], arm[1] - along * e[0][1],
                            arm[2] - along * e[0][2]};
  const T nn = dot3(normal, normal);
  // an arm within ~1e-6 rad of the axis is degenerate (its direction is rounding noise)
  if (!(value_of(nn) > 1e-12 * value_of(dot3(arm, arm)))) return false;
  const T inv_n = T(1) / sqrt(nn);
  e[1] = {normal[0] * inv_n, normal[1] * inv_n, normal[2] * inv_n};
  e[2] = cross3(e[0], e[1]);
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
    using T = detail::dual<S, 15>;
    std::array<detail::triple<T>, 5> xd;
    for (std::size_t n = 0; n < 5; ++n)
      for (std::size_t k = 0; k < 3; ++k)
        xd[n][k] = T::variable(x[n][static_cast<Eigen::Index>(k)], n * 3 + k);
    measurement<S, D, 5> m;
    std::array<T, 9> r;
    if (!detail::frame_pair_rotation(xd, r)) {
      m.deformation = S(0);
      for (auto& g : m.gradient) g.setZero();
      return m;
    }
    const T angle = detail::frame_angle<Axis>(r, ref.r0);
    m.deformation = angle.v;
    for (std::size_t n = 0; n < 5; ++n)
      for (std::size_t k = 0; k < 3; ++k)
        m.gradient[n][static_cast<Eigen::Index>(k)] = angle.d[n * 3 + k];
    return m;
  }

  /// Small-displacement stiffness at x: k g g^T.
  template <class S, int D>
  static Eigen::Matrix<S, 5 * D, 5 * D> stiffness_matrix(const reference<S, D>& ref,
                                                         const std::array<vec<S, D>, 5>& x, S k) {
    const auto m = measure(ref, x);
    Eigen::Matrix<S, 5 * D, 1> g;
    g << m.gradient[0], m.gradient[1], m.gradient[2], m.gradient[3], m.gradient[4];
    return k * g * g.transpose();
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
