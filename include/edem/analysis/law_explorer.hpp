// SPDX-License-Identifier: MIT
#pragma once
/// The law explorer: any law (the Law concept, concepts.hpp) driven through a history of its
/// deformation, as a slip or joint test drives a specimen, with the force (and the energy,
/// where the law states one) at every point: the curve a researcher compares with a test.
///
///     auto path = edem::reversed_cyclic_path<double>({2e-3, 5e-3, 10e-3}, 2, 1e-5);
///     auto r = edem::drive_law<edem::trilinear_with<edem::slip_pinching>>(cn50, path);
///     // r.deformation[k], r.force[k]; r.broken_at: index of the sample that broke it
///
/// What the spring store does is done here too, so the curve is the one a spring in a model
/// follows: the law's history carries over from sample to sample, and once the law has
/// reported fracture the force is zero for the rest of the path (the store's broken flag).
/// Units are the law's: m and N for nails and axial joints, rad and N m for angular springs.

#include "../concepts.hpp"
#include "../detail/require.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace edem {

/// A law's response along a deformation history.
template <class S>
struct law_curve {
  std::vector<S> deformation;  ///< m or rad, as given
  std::vector<S> force;        ///< N or N m, zero from the fracture on
  std::vector<S> energy;       ///< J, stored energy (laws with energy(); empty otherwise)
  /// Index of the sample whose evaluation broke the law, or `npos`.
  std::size_t broken_at = npos;
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
};

/// Drives `Law` with parameters `p` through the deformations `d`, from the virgin state.
template <class Law, class S = double>
law_curve<S> drive_law(const typename Law::template params<S>& p, std::span<const S> d) {
  static_assert(detail::check_law<Law, S>());
  Law::validate(p);
  law_curve<S> out;
  out.deformation.assign(d.begin(), d.end());
  out.force.reserve(d.size());
  typename Law::template state<S> st{};
  for (std::size_t k = 0; k < d.size(); ++k) {
    detail::require(detail::is_finite(d[k]), "law explorer deformation", d[k], "a finite value");
    const bool broken = out.broken_at != law_curve<S>::npos;
    auto trial = st;
    const law_response<S> r = Law::evaluate(p, trial, d[k]);
    if (!broken) st = trial;
    if (!broken && r.broken) out.broken_at = k;
    const bool now_broken = out.broken_at != law_curve<S>::npos;
    out.force.push_back(now_broken ? S(0) : r.force);
    if constexpr (LawWithEnergy<Law, S>)
      out.energy.push_back(now_broken ? S(0) : Law::energy(p, st, d[k]));
  }
  return out;
}

template <class Law, class S = double>
law_curve<S> drive_law(const typename Law::template params<S>& p, const std::vector<S>& d) {
  return drive_law<Law, S>(p, std::span<const S>(d));
}

/// A path through turning points, sampled every `step` (the turning points themselves are
/// samples): the building block of the paths below.
template <class S>
std::vector<S> path_through(const std::vector<S>& turning_points, S step) {
  detail::require_positive("law explorer path step", step);
  detail::require(!turning_points.empty(), "law explorer turning points", turning_points.size(),
                  "at least one");
  std::vector<S> out{turning_points.front()};
  for (std::size_t k = 1; k < turning_points.size(); ++k) {
    const S a = turning_points[k - 1], b = turning_points[k];
    detail::require(detail::is_finite(b), "law explorer turning point", b, "a finite value");
    using std::abs;
    using std::ceil;
    const auto n = static_cast<std::size_t>(ceil(abs(b - a) / step));
    for (std::size_t i = 1; i <= n; ++i)
      out.push_back(i == n ? b : a + (b - a) * static_cast<S>(i) / static_cast<S>(n));
  }
  return out;
}

/// 0 to `to`, every `step` (a monotonic slip test).
template <class S>
std::vector<S> monotonic_path(S to, S step) {
  return path_through<S>({S(0), to}, step);
}

/// Fully reversed cycles, `cycles` at each amplitude (0 -> +a -> -a -> ... -> 0), every `step`.
template <class S>
std::vector<S> reversed_cyclic_path(const std::vector<S>& amplitudes, int cycles, S step) {
  detail::require(cycles >= 1, "law explorer cycles per amplitude", cycles, ">= 1");
  std::vector<S> tp{S(0)};
  for (const S a : amplitudes) {
    detail::require_positive("law explorer amplitude", a);
    for (int c = 0; c < cycles; ++c) {
      tp.push_back(a);
      tp.push_back(-a);
    }
  }
  tp.push_back(S(0));
  return path_through<S>(tp, step);
}

}  // namespace edem
