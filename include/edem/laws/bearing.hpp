// SPDX-License-Identifier: MIT
#pragma once
/// Bearing: a compression-only contact spring with wood embedment, for a member end that
/// bears on another member across its grain (a column end on a sill, a column top under a
/// beam). docs/method.md section 6 and docs/shear_wall.md ("Bearing") give the wall's use.
///
/// Sign convention as `axial` / `axial_component`: d is the elongation of the pair (d < 0:
/// the two ends approach, the bearing is pressed); P > 0 would be tension, so P <= 0 always.
///
/// Envelope of the pressed depth c = -d >= 0 (two points and a continuation):
///
///     0  <= c <= D1 : B(c) = P1 c / D1                 (elastic, k = P1 / D1)
///     D1 <  c <= D2 : linear from (D1,P1) to (D2,P2)    (P2 >= P1: embedment hardens)
///     c  >  D2      : `past` = continuation::hold   -> B = P2
///                            continuation::extend -> the last slope continues
///
/// The wood keeps what it was pressed plastically: the state is that permanent set s <= 0
/// (m), the depth of the dent. The contact is open while d > s (P = 0: the end has lifted off
/// its dent); pressed again, the force follows the initial stiffness from the dent and
/// rejoins the envelope where it meets it:
///
///     P = max(k min(d - s, 0), -B(-d)),  and s = d + B(-d) / k  where the envelope governs.
///
/// First loading therefore follows the envelope. The bearing never breaks and has no stored
/// energy function (it is path dependent once pressed past D1).
///
/// The evaluation is branch-free (selects only) so that a kernel over many bearings
/// vectorises. Units: D and s in m, P in N, k in N/m.

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "backbone.hpp"

#include <algorithm>

namespace edem {

struct bearing {
  static constexpr const char* name = "bearing";

  template <class S>
  struct params {
    S d1;  ///< m, pressed depth at the end of the elastic branch
    S p1;  ///< N, bearing force (magnitude) at D1: the elastic limit
    S d2;  ///< m, pressed depth at the second point (> D1)
    S p2;  ///< N, bearing force (magnitude) at D2 (>= P1)
    continuation past = continuation::extend;  ///< beyond D2: hold P2 or extend the slope
  };

  template <class S>
  struct state {
    S set = S(0);  ///< m, permanent set (<= 0): the depth of the dent left by plastic pressing
  };

  static constexpr bool can_break = false;

  template <class S>
  static void validate(const params<S>& p) {
    detail::require_positive("bearing D1 [m]", p.d1);
    detail::require_positive("bearing P1 [N]", p.p1);
    detail::require(detail::is_finite(p.d2) && p.d2 > p.d1, "bearing D2 [m]", p.d2,
                    "a finite value > D1 = " + detail::show(p.d1));
    detail::require(
        detail::is_finite(p.p2) && p.p2 >= p.p1, "bearing P2 [N]", p.p2,
        "a finite value >= P1 = " + detail::show(p.p1) + " (the embedment branch may not descend)");
    // unloading runs along the initial stiffness, so the envelope may not rise above it
    const S k = p.p1 / p.d1;
    const S k2 = (p.p2 - p.p1) / (p.d2 - p.d1);
    detail::require(k2 <= k, "bearing second slope (P2 - P1) / (D2 - D1) [N/m]", k2,
                    "<= the initial stiffness P1 / D1 = " + detail::show(k));
    detail::require(p.past == continuation::hold || p.past == continuation::extend,
                    "bearing continuation past D2", to_string(p.past),
                    "continuation::hold or continuation::extend (a bearing never breaks)");
  }

  template <class S>
  static S initial_stiffness(const params<S>& p) {
    return p.p1 / p.d1;
  }
  template <class S>
  static S max_stiffness(const params<S>& p) {
    return p.p1 / p.d1;  // validate() keeps the second slope below it
  }

  /// Envelope magnitude B(c) for a pressed depth c >= 0 [N].
  template <class S>
  static S envelope(const params<S>& p, S c) {
    const S k = p.p1 / p.d1;
    const S k2 = (p.p2 - p.p1) / (p.d2 - p.d1);
    const S second = p.p1 + k2 * (c - p.d1);
    const S beyond = p.past == continuation::hold ? p.p2 : second;
    return c <= p.d1 ? k * c : (c <= p.d2 ? second : beyond);
  }

  template <class S>
  static law_response<S> evaluate(const params<S>& p, state<S>& st, S d) {
    const S k = p.p1 / p.d1;
    const S trial = k * std::min(d - st.set, S(0));
    const S bound = -envelope(p, std::max(-d, S(0)));
    const bool plastic = trial < bound;
    st.set = plastic ? d - bound / k : st.set;
    return {plastic ? bound : trial, false};
  }
};

}  // namespace edem
