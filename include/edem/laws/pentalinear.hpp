// SPDX-License-Identifier: MIT
#pragma once
/// Pentalinear frame-joint law, docs/method.md sections 3 and 4 (the paper's Fig. 8 and
/// Table 2: S-HD20 hold-down, CPT corner fastener, C120 clamp between column and sill/beam).
///
/// Sign convention: d = elongation of the joint (tension positive, as `axial` and
/// `axial_component` measure it); P > 0 is tension.
///
/// Tension side (d > 0, the metal fastener), as the trilinear envelope:
///
///     0  <= d <= D1 : P = P1 d / D1
///     D1 <  d <= D2 : linear from (D1,P1) to (D2,P2)      (P2 >= P1)
///     D2 <  d <  D3 : linear from (D2,P2) to (D3,P3)      (descending allowed)
///     d  >= D3      : broken for good (fracture at D3, docs/method.md section 4)
///
/// Compression side (d < 0, embedment of the wood; D4, P4, D5, P5 given as magnitudes):
///
///     0  <= -d <= D4 : P = -P4 (-d) / D4
///     D4 <  -d <= D5 : linear from (-D4,-P4) to (-D5,-P5)  (P5 >= P4)
///     -d >  D5       : `beyond_d5` = continuation::hold   -> P = -P5 (the paper is silent)
///                                    continuation::extend -> the last slope continues
///
/// Compression never breaks (continuation::fracture is rejected for it).
///
/// Energy: E(d) = integral of P over [0, d] (>= 0 on both sides), closed form per segment,
/// zero once broken. Default rule `monotonic` (envelope only); see hysteresis.hpp for
/// `pentalinear_with<elastic_unloading>` and `pentalinear_with<slip_pinching>`, whose
/// tension and compression sides use their own initial stiffnesses P1/D1 and P4/D4.
///
/// Units: D in m, P in N.

#include "../detail/require.hpp"
#include "backbone.hpp"
#include "hysteresis.hpp"

#include <cstddef>
#include <limits>

namespace edem {

struct pentalinear_envelope {
  static constexpr const char* name = "pentalinear";
  static constexpr bool can_break = true;

  template <class S>
  struct params {
    S d1;  ///< m, tension: end of the initial branch
    S p1;  ///< N, tension load at D1
    S d2;  ///< m, tension: end of the second branch
    S p2;  ///< N, tension load at D2
    S d3;  ///< m, tension: fracture elongation
    S p3;  ///< N, tension load at D3
    S d4;  ///< m, compression (magnitude): end of the initial embedment branch
    S p4;  ///< N, compression load (magnitude) at D4
    S d5;  ///< m, compression (magnitude): end of the second embedment branch
    S p5;  ///< N, compression load (magnitude) at D5
    continuation beyond_d5 = continuation::hold;  ///< compression past D5: hold or extend
  };

  template <class S>
  static backbone<S, 3> positive(const params<S>& p) {
    return {{p.d1, p.d2, p.d3}, {p.p1, p.p2, p.p3}, 3, continuation::fracture};
  }
  template <class S>
  static backbone<S, 2> negative(const params<S>& p) {
    return {{p.d4, p.d5}, {p.p4, p.p5}, 2, p.beyond_d5};
  }

  template <class S>
  static void validate(const params<S>& p) {
    detail::validate_backbone("pentalinear tension", positive(p), 3);
    detail::require(p.beyond_d5 == continuation::hold || p.beyond_d5 == continuation::extend,
                    "pentalinear beyond_d5", to_string(p.beyond_d5),
                    "continuation::hold or continuation::extend (compression never breaks)");
    // The compression points are named D4, D5, P4, P5 as in the paper.
    const backbone<S, 2> c = negative(p);
    detail::require_positive("pentalinear compression D4 [m]", c.d[0]);
    detail::require(detail::is_finite(c.d[1]) && c.d[1] > c.d[0], "pentalinear compression D5 [m]",
                    c.d[1], "a finite value > D4 = " + detail::show(c.d[0]));
    detail::require_positive("pentalinear compression P4 [N]", c.p[0]);
    detail::require(detail::is_finite(c.p[1]) && c.p[1] >= c.p[0], "pentalinear compression P5 [N]",
                    c.p[1],
                    "a finite value >= P4 = " + detail::show(c.p[0]) +
                        " (the embedment branch may not descend)");
  }
};

/// Pentalinear law, envelope only (the paper's monotonic behaviour).
using pentalinear = hysteretic<pentalinear_envelope, monotonic>;

/// Pentalinear law with a hysteresis rule: pentalinear_with<elastic_unloading>, ...
template <class Rule>
using pentalinear_with = hysteretic<pentalinear_envelope, Rule>;

}  // namespace edem
