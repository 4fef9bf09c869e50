// SPDX-License-Identifier: MIT
#pragma once
/// Generic piecewise-linear joint law: an N-point envelope (N <= 8), docs/method.md section 3
/// (generalises the trilinear envelope of Fig. 7; fracture as in section 4).
///
/// Envelope for the magnitude a = |d| through the origin and (D_1,P_1) ... (D_n,P_n):
///
///     0 <= a <= D_1          : P = P_1 a / D_1
///     D_{k-1} < a <= D_k     : linear from (D_{k-1},P_{k-1}) to (D_k,P_k)
///     a >= D_n (fracture)    : broken for good (the first evaluation with a >= D_n breaks)
///     a >  D_n (hold/extend) : P = P_n, or the last segment's slope continues
///
/// Validation: 1 <= n <= 8; D strictly increasing and > 0; every P > 0 and finite.
/// Descending segments are allowed anywhere after the first (which rises from the origin),
/// except that an `extend`ed last segment may not descend (the force would reach zero and
/// reverse). The hysteresis rules additionally need the envelope on or below the
/// initial-stiffness line (hysteresis.hpp).
///
/// Sign convention and negative d: as `trilinear`, P > 0 opposes d > 0, and the envelope is
/// antisymmetric, P(-a) = -P(a) (fracture also at d <= -D_n). For a different compression
/// side use `pentalinear` (or write an envelope with two backbones: see hysteresis.hpp).
///
/// Energy: E(d) = integral of P over [0, d], one trapezoid per segment (closed form), zero
/// once broken. `piecewise_linear` = envelope only (`monotonic`);
/// `piecewise_linear_with<Rule>` adds a hysteresis rule.
///
/// The points live in a fixed-capacity std::array in the params (no heap, trivially
/// copyable, contiguous in the spring store).
///
/// Units: D in m (or rad), P in N (or N m).

#include "../detail/require.hpp"
#include "backbone.hpp"
#include "hysteresis.hpp"

#include <array>
#include <cstddef>
#include <initializer_list>

namespace edem {

struct piecewise_linear_envelope {
  static constexpr const char* name = "piecewise_linear";
  static constexpr bool can_break = true;  ///< breaks when past == continuation::fracture
  static constexpr std::size_t capacity = 8;

  template <class S>
  struct params {
    std::array<S, capacity> d{};  ///< m, D_1 < ... < D_n (entries past n are ignored)
    std::array<S, capacity> p{};  ///< N, P_1 ... P_n
    std::size_t n = 0;            ///< number of points, 1..8
    continuation past = continuation::fracture;  ///< what happens past D_n
  };

  /// Params from a list of (D [m], P [N]) points: from_points<double>({{1e-3, 500.0}, ...}).
  template <class S>
  static params<S> from_points(std::initializer_list<std::array<S, 2>> points,
                               continuation past = continuation::fracture) {
    detail::require(points.size() >= 1 && points.size() <= capacity,
                    "piecewise_linear number of points", points.size(), "1..8");
    params<S> out;
    std::size_t k = 0;
    for (const auto& pt : points) {
      out.d[k] = pt[0];
      out.p[k] = pt[1];
      ++k;
    }
    out.n = k;
    out.past = past;
    return out;
  }

  template <class S>
  static backbone<S, capacity> positive(const params<S>& p) {
    return {p.d, p.p, p.n, p.past};
  }
  template <class S>
  static backbone<S, capacity> negative(const params<S>& p) {
    return positive(p);
  }

  template <class S>
  static void validate(const params<S>& p) {
    detail::validate_backbone("piecewise_linear", positive(p), 2);
  }
};

/// Piecewise-linear law, envelope only.
using piecewise_linear = hysteretic<piecewise_linear_envelope, monotonic>;

/// Piecewise-linear law with a hysteresis rule.
template <class Rule>
using piecewise_linear_with = hysteretic<piecewise_linear_envelope, Rule>;

}  // namespace edem
