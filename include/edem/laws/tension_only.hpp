// SPDX-License-Identifier: MIT
#pragma once
/// `tension_only<Law>`: the wrapped law on the tension side, nothing in compression.
///
/// For parts that carry pull but not push: a steel tie-rod (it buckles or slides in its
/// holes), a metal clamp or strap between a column end and a sill, whose compression goes
/// through the wood's own bearing (laws/bearing.hpp) instead. With d the elongation
/// (`axial`, `axial_component`; tension d > 0):
///
///     P(d) = max(0, L(max(d, 0)))
///
/// The wrapped law L only ever sees d+ = max(d, 0): its history evolves as it would for a
/// part that is slack in compression, and its fracture (e.g. trilinear at D3) is reported
/// as its own. A hysteretic L that would push back on unloading to d+ = 0 (negative force)
/// is cut at zero. Energy, where L has one: E(d) = E_L(max(d, 0)), whose derivative is the
/// force above. Stiffnesses are L's (the tension side's), units are L's.
///
/// Branch-free (a max and a select), so a kernel over many springs vectorises whenever L's
/// evaluation does.

#include "../concepts.hpp"

#include <algorithm>

namespace edem {

template <class Law>
struct tension_only {
  using wrapped = Law;
  static constexpr const char* name = "tension_only";

  template <class S>
  using params = typename Law::template params<S>;
  template <class S>
  using state = typename Law::template state<S>;

  static constexpr bool can_break = Law::can_break;

  template <class S>
  static void validate(const params<S>& p) {
    Law::validate(p);
  }
  template <class S>
  static S initial_stiffness(const params<S>& p) {
    return Law::initial_stiffness(p);
  }
  template <class S>
  static S max_stiffness(const params<S>& p) {
    return Law::max_stiffness(p);
  }
  template <class S>
  static law_response<S> evaluate(const params<S>& p, state<S>& st, S d) {
    const law_response<S> r = Law::evaluate(p, st, std::max(d, S(0)));
    return {std::max(r.force, S(0)), r.broken};
  }
  template <class S>
  static S energy(const params<S>& p, const state<S>& st, S d) requires LawWithEnergy<Law, S> {
    return Law::energy(p, st, std::max(d, S(0)));
  }
};

}  // namespace edem
