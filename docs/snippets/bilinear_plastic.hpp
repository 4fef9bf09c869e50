// SPDX-License-Identifier: MIT
#pragma once
// docs/extending.md, "Adding a law": a complete user law written outside the library.
// The code between the [law] markers is shown in the document verbatim (docs_snippets checks).

#include <edem/concepts.hpp>
#include <edem/detail/require.hpp>

#include <algorithm>
#include <cmath>

namespace mylib {

// [law]
/// Bilinear elastic-plastic law with kinematic hardening that breaks at |d| >= du.
///
///     yield lines   U(d) =  py + kh (d - dy),   L(d) = -py + kh (d + dy),   dy = py / k
///     force         P = clamp(k (d - d0), L(d), U(d))    d0: plastic offset (the history)
///     history       when P was clamped, d0 = d - P / k (the elastic line through the point)
///     fracture      the first evaluation with |d| >= du returns {0, broken = true}
///
/// Sign: P > 0 opposes d > 0 (tension for axial springs). Units as the kinematics: d in m,
/// P in N, k and kh in N/m (for an angular spring: rad, N m, N m/rad).
struct bilinear_plastic {
  template <class S>
  struct params {
    S k;   ///< N/m, elastic stiffness
    S py;  ///< N, yield force
    S kh;  ///< N/m, hardening stiffness after yield, 0 <= kh < k
    S du;  ///< m, ultimate deformation: the spring breaks when |d| reaches it
  };
  template <class S>
  struct state {
    S offset = S(0);  ///< m, plastic offset d0: where the current elastic line has P = 0
  };

  static constexpr bool can_break = true;

  template <class S>
  static void validate(const params<S>& p) {
    using edem::detail::require;
    edem::detail::require_positive("bilinear_plastic k [N/m]", p.k);
    edem::detail::require_positive("bilinear_plastic py [N]", p.py);
    require(edem::detail::is_finite(p.kh) && p.kh >= S(0) && p.kh < p.k,
            "bilinear_plastic kh [N/m]", p.kh, "a value in [0, k)");
    require(edem::detail::is_finite(p.du) && p.du > p.py / p.k, "bilinear_plastic du [m]",
            p.du, "a finite value > the yield deformation py / k");
  }

  /// dP/dd at d = 0 [N/m]: sets the damping coefficients.
  template <class S>
  static S initial_stiffness(const params<S>& p) {
    return p.k;
  }
  /// Largest |dP/dd| anywhere [N/m]: bounds the stable time step (unloading is elastic).
  template <class S>
  static S max_stiffness(const params<S>& p) {
    return p.k;
  }

  /// Straight-line code: selects (min, max, ?:) instead of branches, no early return.
  template <class S>
  static edem::law_response<S> evaluate(const params<S>& p, state<S>& st, S d) {
    using std::abs;
    const S dy = p.py / p.k;
    const S upper = p.py + p.kh * (d - dy);
    const S lower = -p.py + p.kh * (d + dy);
    const S trial = p.k * (d - st.offset);
    const S force = std::min(std::max(trial, lower), upper);
    st.offset = force == trial ? st.offset : d - force / p.k;  // unchanged while elastic
    const bool breaks = abs(d) >= p.du;  // false for NaN: the model's finite check reports it
    return {breaks ? S(0) : force, breaks};
  }
};
// [law]

}  // namespace mylib
