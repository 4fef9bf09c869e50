// SPDX-License-Identifier: MIT
#pragma once
/// `breakable<Law>`: the same constitutive law, declared as one that can break.
///
/// The law itself never reports fracture; the adapter only sets `can_break = true`, which
/// declares that its springs get removed. Use it for a component that is removed together
/// with its partner, e.g. the linear shear component of a frame joint (laws/frame_joint.hpp
/// requires the declaration of both components): spring<shear_component, breakable<linear>>.
/// (The spring store honours the broken flag of every spring, whatever its law.)
///
/// Force, stiffness, energy and units are exactly the wrapped law's; once the adapter's state
/// is marked broken it returns zero force and zero energy.

#include "../concepts.hpp"

#include <bit>

namespace edem {

template <class Law>
struct breakable {
  using wrapped = Law;

  template <class S>
  using params = typename Law::template params<S>;

  template <class S>
  struct state {
    typename Law::template state<S> inner{};  ///< the wrapped law's history
    bool broken = false;                       ///< set when a wrapped fracture was reported
  };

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
    // selects, not an early return, so that a kernel over many springs can vectorise.
    // For GCC 12's vectoriser: the flag is read as its byte (a bool read from the kernel's
    // copy of the history becomes VIEW_CONVERT<bool>(unsigned char), which it rejects), and
    // stored only when the wrapped law reports fracture (= was_broken || r.broken), so that
    // for a law that never breaks the history is left untouched and the kernel has no
    // masked, strided byte store.
    const bool was_broken = std::bit_cast<unsigned char>(st.broken) != 0;
    auto inner = st.inner;
    const law_response<S> r = Law::evaluate(p, inner, d);
    st.inner = was_broken ? st.inner : inner;
    if (r.broken) st.broken = true;
    return {was_broken ? S(0) : r.force, !was_broken && r.broken};
  }
  template <class S>
  static S energy(const params<S>& p, const state<S>& st, S d)
    requires LawWithEnergy<Law, S>
  {
    return st.broken ? S(0) : Law::energy(p, st.inner, d);
  }
};

}  // namespace edem
