// SPDX-License-Identifier: MIT
#pragma once
/// A branch-free four-quadrant arctangent for the rotational spring's hot loop.
///
/// `rational_atan2(y, x)` reduces (|y|, |x|) to t = min/max in [0, 1], then to
/// |t| <= tan(pi/8) by atan(t) = pi/4 + atan((t - 1)/(t + 1)), and evaluates atan on that
/// interval with the degree-4/degree-5 rational approximation of the Cephes mathematical
/// library (S. L. Moshier, atan.c, coefficients P0..P4, Q0..Q4; its stated relative error on
/// the interval is about 1e-16). The octant is restored with selects, not branches, so a
/// compiler can keep the loop that calls it straight-line (and vectorise it).
///
/// Accuracy, measured by tests/unit/test_atan2.cpp against std::atan2 on 10^6 random points:
/// absolute error <= 4.5e-16 rad over (-pi, pi] in double (2 ulp of pi), relative error
/// <= 3e-16 for |theta| < 0.5 (where a deformed straight member's angle sits); float
/// <= 5e-7 rad. Signs follow std::atan2: atan2(+-0, x<0) = +-pi, atan2(0, 0) = 0.
/// Non-finite input gives a non-finite or meaningless result (the model's finite-state
/// check reports it); it never traps.

#include <cmath>
#include <numbers>

namespace edem {

template <class S>
[[nodiscard]] inline S rational_atan2(S y, S x) {
  using std::abs;
  const S ax = abs(x);
  const S ay = abs(y);
  const bool swap = ay > ax;  // |angle| > pi/4: evaluate atan(x/y) and reflect
  const S num = swap ? ax : ay;
  const S den = swap ? ay : ax;
  const bool upper = num > S(0.41421356237309504880) * den;  // t > tan(pi/8)
  const S n2 = upper ? num - den : num;
  const S d2 = upper ? num + den : den;
  const S t = n2 / (d2 > S(0) ? d2 : S(1));  // 0/1 at the origin
  const S z = t * t;
  const S p = (((S(-8.750608600031904122785e-1) * z + S(-1.615753718733365076637e1)) * z +
                S(-7.500855792314704667340e1)) *
                   z +
               S(-1.228866684490136173410e2)) *
                  z +
              S(-6.485021904942025371773e1);
  const S q = ((((z + S(2.485846490142306297962e1)) * z + S(1.650270098316988542046e2)) * z +
                S(4.328810604912902668951e2)) *
                   z +
               S(4.853903996359136964868e2)) *
                  z +
              S(1.945506571482613964425e2);
  S r = t + t * z * p / q;
  constexpr S pi = std::numbers::pi_v<S>;
  r = upper ? r + pi / S(4) : r;
  r = swap ? pi / S(2) - r : r;
  r = x < S(0) ? pi - r : r;
  return std::copysign(r, y);
}

/// Angle evaluation policies for the rotational spring (kinematics/angular.hpp).
struct libm_atan2 {
  static constexpr const char* name = "std::atan2";
  template <class S>
  static S eval(S y, S x) {
    using std::atan2;
    return atan2(y, x);
  }
};
struct rational_atan2_policy {
  static constexpr const char* name = "rational atan2";
  template <class S>
  static S eval(S y, S x) {
    return rational_atan2(y, x);
  }
};

}  // namespace edem
