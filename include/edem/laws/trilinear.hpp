// SPDX-License-Identifier: MIT
#pragma once
/// Trilinear joint law with fracture, docs/method.md sections 3 and 4 (the paper's Fig. 7 and
/// Table 1: CN50 nailed joints; also the tension side of Table 2's frame joints).
///
/// Envelope through the origin and (D1,P1), (D2,P2), (D3,P3), for the magnitude a = |d|:
///
///     0  <= a <= D1 : P = P1 a / D1
///     D1 <  a <= D2 : linear from (D1,P1) to (D2,P2)      (P2 >= P1: may not descend)
///     D2 <  a <  D3 : linear from (D2,P2) to (D3,P3)      (descending allowed: P3 < P2)
///     a  >= D3      : broken for good (fracture, docs/method.md section 4)
///
/// Just below D3 the spring is intact and carries (almost) P3; the first evaluation with
/// a >= D3 returns {0, broken = true} and the spring never carries force again, even if the
/// deformation returns below D3.
///
/// Sign convention: d is the kinematics' deformation, P > 0 opposes it (a positive P pulls
/// the nodes together for `axial`, restores the slip for `slip`).
/// - With `slip` (nails) d = |slip| >= 0: only the positive side is used.
/// - With `axial` (or `axial_component`) d may be negative (shortening). The envelope is
///   **antisymmetric**: P(-a) = -P(a), and the spring also breaks at d <= -D3 (|d| >= D3).
///   A joint whose compression side differs (wood embedment) is `pentalinear`.
///
/// Energy: E(d) = integral of P over [0, d], closed form per segment, symmetric in d; zero
/// once broken. With the default `monotonic` rule the law is nonlinear elastic on this
/// envelope (unloading retraces it); `trilinear_with<elastic_unloading>` and
/// `trilinear_with<slip_pinching>` add the hysteresis rules of hysteresis.hpp (no energy()).
///
/// Units: D in m, P in N (for an angular use: rad and N m).

#include "../detail/require.hpp"
#include "backbone.hpp"
#include "hysteresis.hpp"

#include <cstddef>

namespace edem {

/// The trilinear envelope (antisymmetric, fracture at |d| >= D3).
struct trilinear_envelope {
  static constexpr const char* name = "trilinear";
  static constexpr bool can_break = true;

  template <class S>
  struct params {
    S d1;  ///< m, end of the initial (elastic) branch
    S p1;  ///< N, load at D1
    S d2;  ///< m, end of the second branch (peak for the paper's data)
    S p2;  ///< N, load at D2
    S d3;  ///< m, fracture displacement (maximum displacement of the joint test)
    S p3;  ///< N, load at D3 on the (descending) third branch
  };

  template <class S>
  static backbone<S, 3> positive(const params<S>& p) {
    return {{p.d1, p.d2, p.d3}, {p.p1, p.p2, p.p3}, 3, continuation::fracture};
  }
  template <class S>
  static backbone<S, 3> negative(const params<S>& p) {
    return positive(p);
  }

  template <class S>
  static void validate(const params<S>& p) {
    detail::validate_backbone("trilinear", positive(p), 3);  // only the 3rd branch descends
  }
};

/// Trilinear law, envelope only (the paper's monotonic behaviour).
using trilinear = hysteretic<trilinear_envelope, monotonic>;

/// Trilinear law with a hysteresis rule: trilinear_with<slip_pinching>, ...
template <class Rule>
using trilinear_with = hysteretic<trilinear_envelope, Rule>;

}  // namespace edem
