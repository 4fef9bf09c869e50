// SPDX-License-Identifier: MIT
#pragma once
/// `breakable<Law>`: the same constitutive law, declared as one that can break.
///
/// The adapter only sets `can_break = true` and forwards the wrapped law's fracture reports:
/// the store then runs its fracture branch for these springs (bench/bench_core.cpp measures
/// its cost on a lattice of breakable<linear>). A spring need not be declared breakable to
/// be removed with a partner (model::link_fracture): the spring store honours the broken flag
/// of every spring, whatever its law, and that flag is the only record of a broken spring.
///
/// Force, stiffness, energy, history and units are exactly the wrapped law's.

#include "../concepts.hpp"

namespace edem {

template <class Law>
struct breakable {
  using wrapped = Law;

  template <class S>
  using params = typename Law::template params<S>;

  template <class S>
  using state = typename Law::template state<S>;

  static constexpr bool can_break = true;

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
    return Law::evaluate(p, st, d);
  }
  template <class S>
  static S energy(const params<S>& p, const state<S>& st, S d) requires LawWithEnergy<Law, S> {
    return Law::energy(p, st, d);
  }
};

}  // namespace edem
