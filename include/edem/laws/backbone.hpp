// SPDX-License-Identifier: MIT
#pragma once
/// One side of a piecewise-linear envelope (a "backbone" or skeleton curve), the building
/// block of the trilinear, pentalinear and generic piecewise-linear laws (docs/method.md
/// section 3.7, Figs. 7 and 8 of the paper).
///
/// Constitutive law of one side, in terms of the deformation magnitude a = |d| >= 0:
///
///     P(a) = P_1 a / D_1                                            0 <= a <= D_1
///     P(a) = [P_{k-1} (D_k - a) + P_k (a - D_{k-1})] / (D_k - D_{k-1})  D_{k-1} < a <= D_k
///     past D_n: `continuation::fracture` (broken at a >= D_n), `hold` (P = P_n) or
///               `extend` (the last segment's slope continues).
///
/// The interpolation is written as a weighted mean of the two end points so that it returns
/// P_k exactly at a = D_k: the envelope is exactly continuous at every breakpoint, even in
/// float. Energy of the side: E(a) = integral of P over [0, a], in closed form (one
/// trapezoid per segment). Units: D in m (or rad), P in N (or N m), E in J.
///
/// A backbone is a small aggregate with a fixed capacity N (std::array + count): it is
/// trivially copyable, never allocates, and the laws build theirs on the stack from their
/// named parameters in each evaluation (a handful of loads the compiler keeps in registers).

#include "../detail/require.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

namespace edem {

/// What an envelope side does past its last point.
enum class continuation : std::uint8_t {
  fracture,  ///< at or past D_last the spring breaks, for good (docs/method.md section 4)
  hold,      ///< past D_last the force stays at P_last
  extend,    ///< past D_last the force continues with the slope of the last segment
};

inline const char* to_string(continuation c) {
  switch (c) {
    case continuation::fracture:
      return "fracture";
    case continuation::hold:
      return "hold";
    case continuation::extend:
      return "extend";
  }
  return "?";
}

/// One side of an envelope through the origin and the points (d[k], p[k]), k < n.
template <class S, std::size_t N>
struct backbone {
  static_assert(N >= 1, "edem::backbone: at least one point");
  static constexpr std::size_t capacity = N;

  std::array<S, N> d{};  ///< m (or rad), D_1 < D_2 < ... < D_n, all > 0
  std::array<S, N> p{};  ///< N (or N m), P_k > 0 (descending segments where allowed)
  std::size_t n = N;     ///< number of valid points, 1..N
  continuation past = continuation::fracture;

  /// Deformation magnitude at which the side breaks: D_n, or +infinity if it never does.
  [[nodiscard]] S fracture_limit() const {
    return past == continuation::fracture ? d[n - 1] : std::numeric_limits<S>::infinity();
  }

  /// Slope of segment k [N/m]: k = 0 is origin -> point 0, k = n is the continuation.
  [[nodiscard]] S slope(std::size_t k) const {
    if (k == 0) return p[0] / d[0];
    if (k < n) return (p[k] - p[k - 1]) / (d[k] - d[k - 1]);
    return past == continuation::extend ? slope(n - 1) : S(0);
  }

  [[nodiscard]] S initial_stiffness() const { return p[0] / d[0]; }

  /// Largest |slope| over all segments and the continuation [N/m].
  [[nodiscard]] S max_abs_slope() const {
    using std::abs;
    S m = S(0);
    for (std::size_t k = 0; k <= n; ++k) {
      const S s = abs(slope(k));
      if (s > m) m = s;
    }
    return m;
  }

  /// P(a) for a >= 0 (past a fracture point: P_n, which a law never returns).
  [[nodiscard]] S force(S a) const {
    if (a <= d[0]) return p[0] * a / d[0];
    for (std::size_t k = 1; k < n; ++k) {
      if (a <= d[k]) return (p[k - 1] * (d[k] - a) + p[k] * (a - d[k - 1])) / (d[k] - d[k - 1]);
    }
    if (past == continuation::extend) return p[n - 1] + slope(n - 1) * (a - d[n - 1]);
    return p[n - 1];
  }

  /// E(a) = integral of P over [0, a], a >= 0 [J].
  [[nodiscard]] S energy(S a) const {
    if (a <= d[0]) return p[0] * a * a / (S(2) * d[0]);
    S e = p[0] * d[0] / S(2);
    for (std::size_t k = 1; k < n; ++k) {
      if (a <= d[k]) return e + (p[k - 1] + force(a)) * (a - d[k - 1]) / S(2);
      e += (p[k - 1] + p[k]) * (d[k] - d[k - 1]) / S(2);
    }
    return e + (p[n - 1] + force(a)) * (a - d[n - 1]) / S(2);
  }

  /// The second segment's line P_1 + slope(1) (a - D_1), valid for any a (also a < D_1 and
  /// a < 0): the "post-yield line" that bounds elastic unloading inside the elastic range
  /// (elastic_unloading in hysteresis.hpp).
  [[nodiscard]] S post_yield_line(S a) const { return p[0] + slope(1) * (a - d[0]); }
};

namespace detail {

/// Checks a backbone; `who` names the law and side in the message ("trilinear tension").
/// `descending_from`: index of the first segment (1-based as in the paper: segment k runs
/// from point k-1 to point k) that may descend; segments before it must not.
template <class S, std::size_t N>
void validate_backbone(const std::string& who, const backbone<S, N>& b,
                       std::size_t descending_from) {
  require(b.n >= 1 && b.n <= N, who + " number of points", b.n, "1.." + std::to_string(N));
  for (std::size_t k = 0; k < b.n; ++k) {
    const std::string dk = who + " D" + std::to_string(k + 1) + " [m]";
    const std::string pk = who + " P" + std::to_string(k + 1) + " [N]";
    if (k == 0) {
      require_positive(dk, b.d[0]);
    } else {
      require(is_finite(b.d[k]) && b.d[k] > b.d[k - 1], dk, b.d[k],
              "a finite value > D" + std::to_string(k) + " = " + show(b.d[k - 1]) +
                  " (displacements strictly increasing)");
    }
    require_positive(pk, b.p[k]);
    if (k >= 1 && k + 1 < descending_from) {
      // segment k + 1 (1-based) runs from point k to point k + 1 (1-based)
      require(b.p[k] >= b.p[k - 1], pk, b.p[k],
              "a value >= P" + std::to_string(k) + " = " + show(b.p[k - 1]) +
                  " (this branch may not descend)");
    }
  }
  if (b.past == continuation::extend && b.n >= 2) {
    require(b.p[b.n - 1] >= b.p[b.n - 2], who + " P" + std::to_string(b.n) + " [N]", b.p[b.n - 1],
            "a value >= P" + std::to_string(b.n - 1) + " = " + show(b.p[b.n - 2]) +
                " when the last slope is extended (a descending extension would reach zero "
                "and reverse the force); use continuation::hold or fracture");
  }
}

}  // namespace detail
}  // namespace edem
