// SPDX-License-Identifier: MIT
#pragma once
// A user's own nail law, written as a user would write it (examples only, not part of the
// library): examples/custom_law.cpp checks it and runs the shear wall with it,
// examples/bench_custom_law.cpp times it against the built-in trilinear law (docs/extending.md
// sections 1 and 1.7).
//
// Foschi's exponential curve for a nailed joint, which many timber models use in
// place of a trilinear envelope,
//
//     P(d) = (P0 + K1 d) (1 - exp(-K0 d / P0))          0 <= d <= Dpeak
//     P(d) = linear from (Dpeak, P(Dpeak)) to (Dfail, Pfail)   Dpeak < d < Dfail
//     d >= Dfail: the joint breaks
//
// (K0 the initial stiffness, K1 the asymptotic stiffness of the rising branch, P0 its
// intercept.) With CN50-like values it passes through Table 1's points: K0 = P1/D1 =
// 1.25 kN/mm, K1 = (P2 - P1)/(D2 - D1) = 69.4 N/mm, P0 = P1 - K1 D1 = 708 N, so that the
// rising branch tends to the trilinear law's second branch and reaches P2 = 1.75 kN at
// D2 = 15 mm; then down to P3 = 1.25 kN at D3 = 25 mm, as the trilinear default. The knee is
// smooth instead of sharp: at D1 the curve carries 490 N, not 750.
//

#include <edem/concepts.hpp>
#include <edem/detail/require.hpp>

#include <algorithm>
#include <cmath>

// A law is a plain struct (the Law concept of edem/concepts.hpp; a missing member is named
// in the compiler's message). The library composes it with a kinematics into a spring type,
// `edem::spring<edem::slip, foschi_nail>` for a nail, and keeps every spring of that type in
// one contiguous store: the params and the state of each spring in arrays, next to its
// nodes. What the store does for you, so the law need not:
// - it remembers fracture. evaluate() only reports the moment of breaking (broken = true);
//   the store sets its broken flag, reports the fracture event, and from then on drops the
//   spring's force. The law keeps no "broken" flag of its own;
// - it calls evaluate() for every spring in every step, broken ones included (on a copy of
//   their history, whose result it throws away), so that the loop over the springs has no
//   branch and can be vectorised.
// What that asks of the law, for a vectorisable kernel: evaluate() without early returns
// or loops (write selects, `c ? a : b`, as below: the compiler turns them into blends);
// no exceptions, no allocation, and an answer for every d, NaN included. params and state
// are trivially copyable aggregates of scalars (the checkpoint writes their fields one by
// one, so every field's value must be the whole history: no pointers, no caches that could
// be recomputed). Units are the kinematics': slip d in m, force in N.
struct foschi_nail {
  template <class S>
  struct params {
    S p0;      ///< N, intercept of the asymptote of the rising branch
    S k0;      ///< N/m, initial stiffness
    S k1;      ///< N/m, stiffness of the asymptote
    S d_peak;  ///< m, end of the rising branch
    S d_fail;  ///< m, slip at which the joint breaks
    S p_fail;  ///< N, load at d_fail (the descending branch ends there)
  };
  template <class S>
  struct state {};  // no history: the law is nonlinear elastic until it breaks

  static constexpr bool can_break = true;

  template <class S>
  static void validate(const params<S>& p) {
    edem::detail::require_positive("foschi P0 [N]", p.p0);
    edem::detail::require_positive("foschi K0 [N/m]", p.k0);
    edem::detail::require_non_negative("foschi K1 [N/m]", p.k1);
    edem::detail::require_positive("foschi Dpeak [m]", p.d_peak);
    edem::detail::require(p.d_fail > p.d_peak, "foschi Dfail [m]", p.d_fail,
                          "a value > Dpeak = " + edem::detail::show(p.d_peak));
    edem::detail::require_non_negative("foschi Pfail [N]", p.p_fail);
  }
  /// dP/dd at d = 0: used for the damping coefficients.
  template <class S>
  static S initial_stiffness(const params<S>& p) {
    return p.k0;
  }
  /// The largest |dP/dd| anywhere: bounds the stable time step. On the rising branch the
  /// slope is K1 + (K0 - K1 + K1 K0 d / P0) exp(-K0 d / P0), at most K0; the descent's is
  /// (P(Dpeak) - Pfail) / (Dfail - Dpeak), smaller for any sensible nail.
  template <class S>
  static S max_stiffness(const params<S>& p) {
    using std::abs;
    return std::max(p.k0, abs(rising(p, p.d_peak) - p.p_fail) / (p.d_fail - p.d_peak));
  }

  template <class S>
  static S rising(const params<S>& p, S d) {
    using std::exp;
    return (p.p0 + p.k1 * d) * (S(1) - exp(-p.k0 * d / p.p0));
  }

  template <class S>
  static edem::law_response<S> evaluate(const params<S>& p, state<S>&, S d) {
    using std::abs;
    const S a = abs(d);
    const S peak = rising(p, p.d_peak);
    const S up = rising(p, std::min(a, p.d_peak));
    const S down = peak + (p.p_fail - peak) * (a - p.d_peak) / (p.d_fail - p.d_peak);
    const S P = a <= p.d_peak ? up : down;
    const bool breaks = a >= p.d_fail;
    return {breaks ? S(0) : (d < S(0) ? -P : P), breaks};
  }

  /// Stored energy of a monotonic path from the virgin state, integral of P over [0, |d|]
  /// (optional: with it the law satisfies LawWithEnergy, so model::spring_energy() and the
  /// energy checks work). The rising branch in closed form, with a = K0 / P0:
  /// P0 d + K1 d^2 / 2 + (P0 + K1 d) e^(-a d) / a + K1 e^(-a d) / a^2 - P0 / a - K1 / a^2.
  template <class S>
  static S energy(const params<S>& p, const state<S>&, S d) {
    using std::abs;
    using std::exp;
    const S x = std::min(abs(d), p.d_peak);
    const S a = p.k0 / p.p0;
    const S e = exp(-a * x);
    const S rise = p.p0 * x + p.k1 * x * x / S(2) + (p.p0 + p.k1 * x) * e / a + p.k1 * e / (a * a) -
                   p.p0 / a - p.k1 / (a * a);
    const S beyond = std::max(abs(d) - p.d_peak, S(0));
    const S peak = rising(p, p.d_peak);
    const S down_to = peak + (p.p_fail - peak) * beyond / (p.d_fail - p.d_peak);
    return abs(d) >= p.d_fail ? S(0) : rise + (peak + down_to) * beyond / S(2);
  }
};

/// CN50-like values through Table 1's points (see the comment at the top).
inline foschi_nail::params<double> cn50_foschi(double d_fail = 0.025) {
  const double k0 = 750.0 / 0.6e-3, k1 = (1750.0 - 750.0) / (15.0e-3 - 0.6e-3);
  return {750.0 - k1 * 0.6e-3, k0, k1, 15.0e-3, d_fail, 1250.0};
}
