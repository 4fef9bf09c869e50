// SPDX-License-Identifier: MIT
#pragma once
/// Forward-mode dual numbers with N partial derivatives: a value and its gradient carried
/// through + - * /, sqrt and atan2 by the chain rule. A long formula of node positions
/// written once, as a template, gets its exact gradient (to rounding) from it: the tests use
/// it as the reference for frame_rotation's hand-derived gradient
/// (kinematics/frame_rotation.hpp, tests/build/test_member_3d.cpp), and a new kinematics
/// can start from it before its gradient is derived by hand.

#include <array>
#include <cmath>
#include <cstddef>

namespace edem::detail {

template <class S, std::size_t N>
struct dual {
  S v{};                 ///< the value
  std::array<S, N> d{};  ///< its partial derivatives

  dual() = default;
  explicit dual(S value) : v(value) {}
  /// Independent variable number `k` with value `value` (derivative 1 in slot k).
  static dual variable(S value, std::size_t k) {
    dual x(value);
    x.d[k] = S(1);
    return x;
  }

  dual& operator+=(const dual& o) {
    v += o.v;
    for (std::size_t k = 0; k < N; ++k) d[k] += o.d[k];
    return *this;
  }
  dual& operator-=(const dual& o) {
    v -= o.v;
    for (std::size_t k = 0; k < N; ++k) d[k] -= o.d[k];
    return *this;
  }
  friend dual operator+(dual a, const dual& b) { return a += b; }
  friend dual operator-(dual a, const dual& b) { return a -= b; }
  friend dual operator-(dual a) {
    a.v = -a.v;
    for (auto& x : a.d) x = -x;
    return a;
  }
  friend dual operator*(const dual& a, const dual& b) {
    dual r(a.v * b.v);
    for (std::size_t k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
    return r;
  }
  friend dual operator*(dual a, S s) {
    a.v *= s;
    for (auto& x : a.d) x *= s;
    return a;
  }
  friend dual operator*(S s, dual a) { return a * s; }
  friend dual operator/(const dual& a, const dual& b) {
    const S inv = S(1) / b.v;
    dual r(a.v * inv);
    for (std::size_t k = 0; k < N; ++k) r.d[k] = (a.d[k] - r.v * b.d[k]) * inv;
    return r;
  }
  friend dual sqrt(const dual& a) {
    using std::sqrt;
    dual r(sqrt(a.v));
    const S half_inv = r.v > S(0) ? S(1) / (S(2) * r.v) : S(0);
    for (std::size_t k = 0; k < N; ++k) r.d[k] = a.d[k] * half_inv;
    return r;
  }
  /// atan2(y, x): d = (x dy - y dx) / (x^2 + y^2); zero gradient at the origin.
  friend dual atan2(const dual& y, const dual& x) {
    using std::atan2;
    dual r(atan2(y.v, x.v));
    const S rr = x.v * x.v + y.v * y.v;
    const S inv = rr > S(0) ? S(1) / rr : S(0);
    for (std::size_t k = 0; k < N; ++k) r.d[k] = (x.v * y.d[k] - y.v * x.d[k]) * inv;
    return r;
  }
};

/// The value of a scalar or a dual (for code templated on either).
template <class S>
S value_of(S s) {
  return s;
}
template <class S, std::size_t N>
S value_of(const dual<S, N>& s) {
  return s.v;
}

}  // namespace edem::detail
