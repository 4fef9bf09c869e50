// SPDX-License-Identifier: MIT
#pragma once
/// Nonlinear joint laws as envelope x hysteresis rule (docs/architecture.md section 1: "Hysteresis
/// (unloading/reloading rules) is its own policy, composed into a nonlinear law").
///
///     hysteretic<Envelope, Rule>      e.g. hysteretic<trilinear_envelope, slip_pinching>
///
/// **Envelope** (trilinear_envelope, pentalinear_envelope, piecewise_linear_envelope): the
/// monotonic curve of the paper, given as two one-sided backbones (backbone.hpp): the
/// positive side for d > 0 (tension, or slip) and the negative side for d < 0 (compression),
/// both in magnitudes. E(d) denotes the signed envelope: E(d) = P+(d) for d >= 0,
/// E(d) = -P-(-d) for d < 0. k+ and k- are the initial stiffnesses P1/D1 of the two sides.
///
/// **Fracture** is decided here, the same for every rule, by the paper's maximum-deformation
/// criterion (docs/method.md section 4, the paper's Eq. 7): the spring breaks in the first
/// evaluation whose deformation reaches a side's fracture limit, d >= D3 (positive side) or
/// -d >= limit of the negative side (if that side breaks). Since the largest excursion so far
/// is the running maximum of d, "the maximum excursion reaching D3" and "d >= D3 now" are the
/// same event. Every evaluation at or past a limit returns {0, broken = true}; the spring
/// store records the first in its broken flag, the only record of a broken spring, and from
/// then on drops whatever the law returns for it (docs/architecture.md section 3.3).
///
/// **Rules** (a plain struct: nested `state<S>` (trivially copyable history), `static
/// constexpr bool elastic`, `validate(positive, negative)` and
/// `S force(positive, negative, state<S>&, S d)`, which may update the state; a user rule
/// written the same way composes with every envelope):
///
/// - `monotonic`: P = E(d). Nonlinear elastic on the envelope: unloading retraces the
///   envelope, nothing is dissipated before fracture. Exactly the paper's (monotonic) tests.
///   The only rule with a stored energy E(d) = integral of E over [0, d].
///
/// - `elastic_unloading`: elastoplastic with the envelope as the bound (kinematic type).
///   The elastic line through the plastic offset d0 (the state):
///   P*(d) = k+ (d - d0) for d >= d0, k- (d - d0) for d < d0. The force is P*(d) clamped to
///   [L(d), U(d)]; when clamped, d0 moves so that the elastic line passes through the new
///   point (the plastic offset is kept, no drift). The bounds:
///       U(d) = P+(d)                          for d >= D1+  (the envelope)
///       U(d) = max(0, P1+ + k2+ (d - D1+))    for d <  D1+  (the post-yield line extended)
///       L(d) = -P-(-d)                        for d <= -D1-
///       L(d) = min(0, -(P1- + k2- (-d - D1-))) for d > -D1-
///   (k2 = slope of the second segment). For a bilinear envelope this is exactly bilinear
///   kinematic hardening. Unloading from the envelope goes down the initial stiffness; reloading
///   goes back up the same line and continues along the envelope where it meets it. A reversal
///   on the descending branch unloads from the reached point (d_r, E(d_r)); reloading rejoins the
///   envelope at d_r and goes on descending. Crossing zero force, the line continues with the
///   other side's initial stiffness until it meets the other side's bound; where that bound
///   is still clamped at zero (the compression bound L(d) only turns negative below
///   d = P1-/k2- - D1-, 10.9 mm for C120), the force stays zero while d moves on: a gap, as a
///   hold-down's permanent elongation gives before the column end bears again. Needs a signed
///   deformation (axial, axial_component, shear_component): with `slip` (d = |s| >= 0) the
///   negative forces it produces near d = 0 have no direction; use slip_pinching there.
///
/// - `slip_pinching`: pinched, peak-oriented slip model of nailed joints. Unloading follows
///   the initial stiffness down to zero force; from that zero-force point the joint travels
///   across the gap along the straight line towards the largest past excursion point on the
///   envelope of the other side, (d_min, E(d_min)) or (d_max, E(d_max)): with little force
///   (the line is flat: its slope is that point's force over the gap width), exactly zero
///   when the other side is still virgin (then the target is the origin: a pure zero-force
///   gap, which is what a `slip` joint, d = |s| >= 0, always sees). Past that point it
///   continues along the envelope. A reversal anywhere (on the envelope, on the reloading line
///   or in the gap) unloads with the initial stiffness again. State: d_max >= 0, d_min <= 0,
///   the offset d0 of the current initial-stiffness line (as in elastic_unloading), and the
///   two zero-force anchors a_up, a_dn the reloading lines start from. In formulas, the force
///   is the elastic line P*(d) clamped to [L(d), U(d)] with
///       U(d) = P+(d)                                            for d >= d_max
///       U(d) = max(0, P+(d_max) (d - a_up) / (d_max - a_up))    for d <  d_max
///       L(d) = -P-(-d)                                          for d <= d_min
///       L(d) = min(0, -P-(-d_min) (a_dn - d) / (a_dn - d_min))  for d >  d_min
///   (a degenerate line, anchor at its target, is zero force). Clamping to U sets
///   d0 = d - U/k+ and a_dn = d0 (the point from which a later down-going reload starts);
///   clamping to L sets d0 = d - L/k- and a_up = d0. A reversal on the descending branch at
///   d_r: unloading from (d_r, E(d_r)) with k+ to zero force at d_r - E(d_r)/k+, and the next
///   positive reloading line aims at (d_r, E(d_r)) (the largest excursion), rejoining the
///   descending envelope there. Loops between fixed extremes enclose a positive area
///   (dissipation per cycle > 0) because the down-going path lies below the up-going one.
///   Inside the extremes the force may exceed the virgin envelope at small |d| after a
///   reversed plastic excursion (a bent nail pushed back through zero slip), as in other
///   peak-oriented models; outside them it is the envelope.
///
/// **Energy**: only `monotonic` laws provide `energy()` (they satisfy LawWithEnergy, so
/// `model::spring_energy` works). Hysteretic laws are path dependent: the stored energy is
/// not a function of d, so they deliberately do not state one (a model that contains them
/// cannot call spring_energy; compute dissipated work from force and deformation histories).
/// `envelope_energy(p, d)` is always available: the energy of a monotonic path from the
/// virgin state, which every rule follows on first loading.
///
/// Units as the kinematics: d in m (or rad), P in N (or N m), stiffness in N/m.

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "backbone.hpp"

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <limits>
#include <string>

namespace edem {

namespace detail {
/// Unloading rules start from the initial-stiffness line: they need the envelope on or below
/// it, P_k <= k0 D_k at every point and an extended last slope <= k0 (true for every
/// softening envelope such as the paper's; a stiffening envelope is rejected here).
template <class B>
void require_below_initial_line(const char* rule, const char* side, const B& b) {
  const auto k0 = b.initial_stiffness();
  for (std::size_t k = 1; k < b.n; ++k) {
    require(b.p[k] <= k0 * b.d[k],
            std::string(rule) + ": envelope (" + side + " side) P" + std::to_string(k + 1) + " [N]",
            b.p[k],
            "<= P1/D1 * D" + std::to_string(k + 1) + " = " + show(k0 * b.d[k]) +
                " (the envelope must not rise above the initial-stiffness line)");
  }
  if (b.past == continuation::extend) {
    require(b.slope(b.n) <= k0,
            std::string(rule) + ": envelope (" + side + " side) extended last slope [N/m]",
            b.slope(b.n), "<= the initial stiffness P1/D1 = " + show(k0));
  }
}
}  // namespace detail

/// Envelopes and rules are checked by the Envelope and HysteresisRule concepts
/// (concepts.hpp), with a readable message for a missing member (detail::check_rule).

/// Nonlinear elastic on the envelope (no hysteresis): the paper's monotonic tests.
struct monotonic {
  static constexpr const char* name = "monotonic";
  static constexpr bool elastic = true;  ///< force is a function of d: has a stored energy
  template <class S>
  struct state {};

  template <class Pos, class Neg>
  static void validate(const Pos&, const Neg&) {}

  template <class S, class Pos, class Neg>
  static S force(const Pos& pos, const Neg& neg, state<S>&, S d) {
    return d >= S(0) ? pos.force(d) : -neg.force(-d);
  }
};

/// Elastoplastic unloading/reloading along the initial stiffness, envelope as the bound
/// (kinematic type); see the file comment for the exact bounds.
struct elastic_unloading {
  static constexpr const char* name = "elastic_unloading";
  static constexpr bool elastic = false;
  template <class S>
  struct state {
    S offset = S(0);  ///< m, plastic offset d0: where the current elastic line has P = 0
  };

  template <class Pos, class Neg>
  static void validate(const Pos& pos, const Neg& neg) {
    detail::require_below_initial_line("elastic_unloading", "positive", pos);
    detail::require_below_initial_line("elastic_unloading", "negative", neg);
  }

  template <class S, class Pos>
  static S upper(const Pos& pos, S d) {
    if (d >= pos.d[0]) return pos.force(d);
    return std::max(S(0), pos.post_yield_line(d));
  }
  template <class S, class Neg>
  static S lower(const Neg& neg, S d) {
    if (-d >= neg.d[0]) return -neg.force(-d);
    return std::min(S(0), -neg.post_yield_line(-d));
  }

  template <class S, class Pos, class Neg>
  static S force(const Pos& pos, const Neg& neg, state<S>& st, S d) {
    const S kp = pos.initial_stiffness();
    const S kn = neg.initial_stiffness();
    const S trial = d >= st.offset ? kp * (d - st.offset) : kn * (d - st.offset);
    const S hi = upper<S>(pos, d);
    const S lo = lower<S>(neg, d);
    if (trial > hi) {
      st.offset = d - hi / kp;  // hi >= 0: on the positive branch of the elastic line
      return hi;
    }
    if (trial < lo) {
      st.offset = d - lo / kn;  // lo <= 0
      return lo;
    }
    return trial;
  }
};

/// Pinched peak-oriented slip model: unload with the initial stiffness to zero force, then
/// reload along the line towards the other side's largest past excursion point on its
/// envelope (zero force while that side is virgin); see the file comment for the formulas.
struct slip_pinching {
  static constexpr const char* name = "slip_pinching";
  static constexpr bool elastic = false;
  template <class S>
  struct state {
    S d_max = S(0);      ///< m, largest positive excursion so far (>= 0)
    S d_min = S(0);      ///< m, largest negative excursion so far (<= 0)
    S offset = S(0);     ///< m, zero-force point d0 of the current initial-stiffness line
    S anchor_up = S(0);  ///< m, zero-force start a_up of the line towards (d_max, P+(d_max))
    S anchor_dn = S(0);  ///< m, zero-force start a_dn of the line towards (d_min, -P-(-d_min))
  };

  template <class Pos, class Neg>
  static void validate(const Pos& pos, const Neg& neg) {
    detail::require_below_initial_line("slip_pinching", "positive", pos);
    detail::require_below_initial_line("slip_pinching", "negative", neg);
  }

  template <class S, class Pos>
  static S upper(const Pos& pos, const state<S>& st, S d) {
    if (d >= st.d_max) return pos.force(d);
    if (!(st.d_max > st.anchor_up)) return S(0);
    const S line = pos.force(st.d_max) * (d - st.anchor_up) / (st.d_max - st.anchor_up);
    return std::max(S(0), line);
  }
  template <class S, class Neg>
  static S lower(const Neg& neg, const state<S>& st, S d) {
    if (d <= st.d_min) return -neg.force(-d);
    if (!(st.anchor_dn > st.d_min)) return S(0);
    const S line = -neg.force(-st.d_min) * (st.anchor_dn - d) / (st.anchor_dn - st.d_min);
    return std::min(S(0), line);
  }

  template <class S, class Pos, class Neg>
  static S force(const Pos& pos, const Neg& neg, state<S>& st, S d) {
    st.d_max = std::max(st.d_max, d);
    st.d_min = std::min(st.d_min, d);
    const S kp = pos.initial_stiffness();
    const S kn = neg.initial_stiffness();
    const S trial = d >= st.offset ? kp * (d - st.offset) : kn * (d - st.offset);
    const S hi = upper<S>(pos, st, d);
    const S lo = lower<S>(neg, st, d);
    if (trial > hi) {
      st.offset = d - hi / kp;
      st.anchor_dn = st.offset;
      return hi;
    }
    if (trial < lo) {
      st.offset = d - lo / kn;
      st.anchor_up = st.offset;
      return lo;
    }
    return trial;
  }
};

/// A joint law: envelope `Env` with hysteresis rule `Rule` (monotonic by default).
/// The params are the envelope's; the state is the rule's history.
template <class Env, class Rule = monotonic>
struct hysteretic {
  using envelope = Env;
  using rule = Rule;

  template <class S>
  using params = typename Env::template params<S>;

  template <class S>
  struct state {
    typename Rule::template state<S> history{};  ///< the rule's unloading/reloading history
  };

  static constexpr bool can_break = Env::can_break;

  template <class S>
  static void validate(const params<S>& p) {
    static_assert(detail::check_rule<Rule, Env, S>(),
                  "edem::hysteretic: Env is not an envelope or Rule not a hysteresis rule");
    Env::validate(p);
    Rule::validate(Env::positive(p), Env::negative(p));
  }

  /// dP/dd at d = 0: the larger of the two sides' initial stiffnesses (N/m); used for the
  /// damping coefficient, where the stiffer side is the conservative choice.
  template <class S>
  static S initial_stiffness(const params<S>& p) {
    return std::max(Env::positive(p).initial_stiffness(), Env::negative(p).initial_stiffness());
  }

  /// Largest |dP/dd| anywhere (N/m): all envelope segments, incl. descending ones and the
  /// continuation. Unloading/reloading uses the initial stiffnesses, which are included.
  template <class S>
  static S max_stiffness(const params<S>& p) {
    return std::max(Env::positive(p).max_abs_slope(), Env::negative(p).max_abs_slope());
  }

  template <class S>
  static law_response<S> evaluate(const params<S>& p, state<S>& st, S d) {
    const auto pos = Env::positive(p);
    const auto neg = Env::negative(p);
    if constexpr (can_break) {
      if (d >= pos.fracture_limit() || -d >= neg.fracture_limit()) return {S(0), true};
    }
    return {Rule::force(pos, neg, st.history, d), false};
  }

  /// The signed envelope E(d) (the monotonic force from the virgin state; N).
  /// At or past a fracture limit it is the limit point's force, which a law never returns.
  template <class S>
  static S envelope_force(const params<S>& p, S d) {
    return d >= S(0) ? Env::positive(p).force(d) : -Env::negative(p).force(-d);
  }

  /// Energy of a monotonic path from the virgin state to d, integral of E over [0, d] (J);
  /// zero at or past a fracture limit (the spring is gone).
  template <class S>
  static S envelope_energy(const params<S>& p, S d) {
    const auto pos = Env::positive(p);
    const auto neg = Env::negative(p);
    if (d >= pos.fracture_limit() || -d >= neg.fracture_limit()) return S(0);
    return d >= S(0) ? pos.energy(d) : neg.energy(-d);
  }

  /// Stored energy (J), only for the path-independent `monotonic` rule (see file comment).
  template <class S>
  static S energy(const params<S>& p, const state<S>&, S d) requires(Rule::elastic) {
    return envelope_energy(p, d);
  }
};

}  // namespace edem
