// SPDX-License-Identifier: MIT
#pragma once
/// Vector types, index type and small numeric helpers shared by the whole library.
///
/// edem works in SI units throughout (m, kg, s, N, rad). The scalar type is a template
/// parameter everywhere: nothing below assumes `double`.

#include "../detail/format.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace edem {

/// Fixed-size column vector of the model's dimension.
template <class S, int D>
using vec = Eigen::Matrix<S, D, 1>;

/// Particle index. 32 bits: two billion particles is far past any timber model, and the
/// topology arrays (read in every step) are half the size of 64-bit indices.
using index_t = std::int32_t;

template <class S>
inline constexpr S pi_v = static_cast<S>(3.141592653589793238462643383279502884L);

namespace detail {

/// A vector for a message: "(x, y)", each coordinate as show() writes a number
/// (detail/format.hpp).
template <class S, int D>
std::string show(const vec<S, D>& v) {
  std::string out = "(";
  for (int k = 0; k < D; ++k) {
    if (k) out += ", ";
    out += show(v[k]);
  }
  return out + ")";
}

template <class S>
bool is_finite(S value) {
  using std::isfinite;
  return isfinite(value);
}

template <class S, int D>
bool is_finite(const vec<S, D>& v) {
  for (int k = 0; k < D; ++k)
    if (!is_finite(v[k])) return false;
  return true;
}

/// 2-D cross product (z component of a x b).
template <class S>
S cross2(const vec<S, 2>& a, const vec<S, 2>& b) {
  return a[0] * b[1] - a[1] * b[0];
}

/// perp(v) = (-v_y, v_x): v rotated by +90 degrees.
template <class S>
vec<S, 2> perp(const vec<S, 2>& v) {
  return vec<S, 2>(-v[1], v[0]);
}

}  // namespace detail
}  // namespace edem
