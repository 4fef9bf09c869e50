// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// First-cycle envelope of a reversed cyclic load-displacement record, per side, and the
/// characteristic values (analysis/characteristic_values.hpp) of each side; dissipated energy
/// per cycle.
///
/// **First-cycle envelope.** The record is cut into excursions: maximal runs of samples
/// with displacement of one sign (d > 0 for the positive side, d < 0 for the negative one).
/// An excursion is a *first cycle* when its peak |d| exceeds the largest |d| reached on that
/// side so far by more than `repeat_tolerance` (relative, default 2 %): the second and third
/// cycles at an amplitude (which reach the same amplitude, give or take the dynamics of the
/// drive) and the smaller trailing cycles of CUREE are not. From each first-cycle excursion
/// the samples up to its peak whose |d| exceeds everything reached on that side before are
/// kept (the loading branch beyond the previous amplitude): the curve the specimen traces each
/// time it goes further than ever, on the first cycle at each new amplitude. The envelope
/// starts at the origin (0, 0), is strictly increasing in displacement and holds only record
/// samples otherwise (not smoothed). The negative side is returned mirrored to positive values
/// (as negative_side in envelope.hpp) so it goes through evaluate_wall unchanged; report its
/// values with a minus sign for the signed ones.
///
/// The tolerance matters only for repeated cycles: with 0 a third cycle that overshoots its
/// amplitude by a rounding error would add a (degraded) point. A single-sided monotonic record
/// gives the same as monotonic_envelope (plus the origin).
///
/// **Energy.** W(t) = integral of P dd along the record (trapezoidal rule), and the energy
/// dissipated in a cycle [t0, t1] is W(t1) - W(t0), W linearly interpolated in time between
/// samples: the area of the loop (J when d in m and P in N), positive for a dissipative loop.
///
/// Units: m, N, s, J. Invalid input throws std::invalid_argument naming the culprit.

#include "characteristic_values.hpp"
#include "envelope.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace edem {

struct cyclic_envelope_options {
  /// -, an excursion counts as a first cycle when its peak exceeds the side's previous
  /// maximum by more than this fraction of it. In [0, 1).
  double repeat_tolerance = 0.02;
};

/// Both sides of a cyclic record's first-cycle envelope, each as a positive curve.
struct cyclic_envelope {
  curve positive;                         ///< (d, P) for d > 0, from (0, 0)
  curve negative;                         ///< (-d, -P) for d < 0, mirrored, from (0, 0)
  std::size_t first_cycles_positive = 0;  ///< excursions that contributed
  std::size_t first_cycles_negative = 0;
};

namespace detail::cyclic_envelope_impl {

inline curve side(std::span<const double> d, std::span<const double> P, double sign, double tol,
                  std::size_t& used) {
  curve out;
  out.displacement.push_back(0.0);
  out.load.push_back(0.0);
  double reached = 0.0;
  std::size_t i = 0;
  const std::size_t n = d.size();
  while (i < n) {
    if (!(sign * d[i] > 0.0)) {
      ++i;
      continue;
    }
    std::size_t j = i, peak = i;
    while (j < n && sign * d[j] > 0.0) {
      if (sign * d[j] > sign * d[peak]) peak = j;
      ++j;
    }
    const double a = sign * d[peak];
    if (a > reached * (1.0 + tol)) {
      ++used;
      double run = reached;
      for (std::size_t k = i; k <= peak; ++k) {
        if (sign * d[k] > run) {
          run = sign * d[k];
          out.displacement.push_back(sign * d[k]);
          out.load.push_back(sign * P[k]);
        }
      }
      reached = a;
    }
    i = j;
  }
  return out;
}

}  // namespace detail::cyclic_envelope_impl

/// First-cycle envelope of both sides (see the file comment). Throws std::invalid_argument
/// for spans of different length, empty or with a non-finite value, or a bad tolerance.
[[nodiscard]] inline cyclic_envelope first_cycle_envelope(std::span<const double> displacement,
                                                          std::span<const double> load,
                                                          const cyclic_envelope_options& o = {}) {
  detail::envelope_impl::validate(displacement, load, "first_cycle_envelope");
  if (!(o.repeat_tolerance >= 0.0 && o.repeat_tolerance < 1.0))
    throw std::invalid_argument("edem::first_cycle_envelope: repeat_tolerance = " +
                                detail::show(o.repeat_tolerance) + ": expected a value in [0, 1)");
  cyclic_envelope e;
  e.positive = detail::cyclic_envelope_impl::side(displacement, load, 1.0, o.repeat_tolerance,
                                                  e.first_cycles_positive);
  e.negative = detail::cyclic_envelope_impl::side(displacement, load, -1.0, o.repeat_tolerance,
                                                  e.first_cycles_negative);
  return e;
}

/// Characteristic values of each side; a side that cannot be evaluated (too short, no yield
/// knee, ...) is empty and its error holds evaluate_wall's message.
struct cyclic_characteristic_values {
  std::optional<characteristic_values> positive;
  std::optional<characteristic_values> negative;  ///< of the mirrored side (positive numbers)
  std::string positive_error;
  std::string negative_error;
  cyclic_envelope envelope;
};

/// first_cycle_envelope, then evaluate_wall on each side with the same options.
[[nodiscard]] inline cyclic_characteristic_values evaluate_cyclic_wall(
    std::span<const double> displacement, std::span<const double> load,
    const wall_evaluation_options& options, const cyclic_envelope_options& eo = {}) {
  cyclic_characteristic_values r;
  r.envelope = first_cycle_envelope(displacement, load, eo);
  const auto one = [&](const curve& c, std::optional<characteristic_values>& v, std::string& err) {
    try {
      v = evaluate_wall(c.displacement, c.load, options);
    } catch (const std::exception& e) {
      err = e.what();
    }
  };
  one(r.envelope.positive, r.positive, r.positive_error);
  one(r.envelope.negative, r.negative, r.negative_error);
  return r;
}

/// Cumulative work W_k = integral of P dd from sample 0 to k (trapezoidal) [J].
[[nodiscard]] inline std::vector<double> cumulative_work(std::span<const double> displacement,
                                                         std::span<const double> load) {
  detail::envelope_impl::validate(displacement, load, "cumulative_work");
  std::vector<double> w(displacement.size(), 0.0);
  for (std::size_t k = 1; k < w.size(); ++k)
    w[k] = w[k - 1] + 0.5 * (load[k] + load[k - 1]) * (displacement[k] - displacement[k - 1]);
  return w;
}

/// Work between times t0 <= t1 [s] from a cumulative work record W over sample times `time`
/// (non-decreasing), W interpolated linearly in time, clamped to the record's ends.
[[nodiscard]] inline double work_between(std::span<const double> time, std::span<const double> work,
                                         double t0, double t1) {
  if (time.size() != work.size() || time.empty())
    throw std::invalid_argument("edem::work_between: time has " + std::to_string(time.size()) +
                                " samples and work " + std::to_string(work.size()) +
                                ": expected the same non-zero length");
  if (!(std::isfinite(t0) && std::isfinite(t1) && t0 <= t1))
    throw std::invalid_argument("edem::work_between: interval [" + detail::show(t0) + ", " +
                                detail::show(t1) + "]: expected finite t0 <= t1");
  const auto at = [&](double t) {
    if (t <= time.front()) return work.front();
    if (t >= time.back()) return work.back();
    const auto it = std::upper_bound(time.begin(), time.end(), t);
    const auto j = static_cast<std::size_t>(it - time.begin());
    const double a = time[j - 1], b = time[j];
    const double s = b > a ? (t - a) / (b - a) : 1.0;
    return work[j - 1] + s * (work[j] - work[j - 1]);
  };
  return at(t1) - at(t0);
}

}  // namespace edem
