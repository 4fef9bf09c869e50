// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Monotonic ("skeleton", first-excursion) envelope of a load-displacement record, so that a
/// noisy or cyclic record can go through the evaluation of analysis/characteristic_values.hpp,
/// which needs a non-decreasing displacement.
///
/// The envelope keeps the first sample and then a sample only when its displacement strictly
/// exceeds every displacement before it: the curve traced each time the specimen goes further
/// than it has ever been. Reloading branches inside already visited displacements are dropped;
/// the loads of the kept samples are not smoothed or changed. The result therefore has a
/// strictly increasing displacement and is a subsequence of the input.
///
/// The negative side is evaluated as a positive one: `negative_side` negates displacement and
/// load and takes the same envelope, so the excursions towards negative displacement come out
/// as a positive curve (report its values with a minus sign if you want the signed ones).
///
/// Standard library only. The functions are unit-agnostic; edem passes m and N.

#include "../detail/format.hpp"

#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace edem {

/// A sampled load-displacement curve, one load per displacement.
struct curve {
  std::vector<double> displacement;  ///< m
  std::vector<double> load;          ///< N
};

namespace detail::envelope_impl {

/// Same length, non-empty, all finite; throws std::invalid_argument naming the culprit.
inline void validate(std::span<const double> displacement, std::span<const double> load,
                     const char* function) {
  const std::string where = std::string("edem::") + function + ": ";
  if (displacement.size() != load.size()) {
    throw std::invalid_argument(where + "displacement has " + std::to_string(displacement.size()) +
                                " samples but load has " + std::to_string(load.size()) +
                                ": expected the same length");
  }
  if (displacement.empty()) {
    throw std::invalid_argument(where + "0 samples: expected at least 1");
  }
  for (std::size_t i = 0; i < displacement.size(); ++i) {
    if (!std::isfinite(displacement[i])) {
      throw std::invalid_argument(where + "displacement[" + std::to_string(i) +
                                  "] = " + show(displacement[i]) + ": expected a finite value");
    }
    if (!std::isfinite(load[i])) {
      throw std::invalid_argument(where + "load[" + std::to_string(i) + "] = " + show(load[i]) +
                                  ": expected a finite value");
    }
  }
}

/// The envelope of (sign * d, sign * P), sign = +1 or -1.
inline curve running_max_envelope(std::span<const double> displacement,
                                  std::span<const double> load, double sign) {
  curve out;
  out.displacement.push_back(sign * displacement[0]);
  out.load.push_back(sign * load[0]);
  double reached = sign * displacement[0];  // m, furthest displacement so far
  for (std::size_t i = 1; i < displacement.size(); ++i) {
    const double d = sign * displacement[i];
    if (d > reached) {
      reached = d;
      out.displacement.push_back(d);
      out.load.push_back(sign * load[i]);
    }
  }
  return out;
}

}  // namespace detail::envelope_impl

/// Positive-side monotonic envelope: the first sample, then every sample whose displacement
/// strictly exceeds all earlier displacements. Throws std::invalid_argument when the spans
/// differ in length, are empty, or hold a non-finite value.
[[nodiscard]] inline curve monotonic_envelope(std::span<const double> displacement,
                                              std::span<const double> load) {
  detail::envelope_impl::validate(displacement, load, "monotonic_envelope");
  return detail::envelope_impl::running_max_envelope(displacement, load, 1.0);
}

/// Negative-side envelope, mirrored to positive: monotonic_envelope(-displacement, -load).
/// Same validation as monotonic_envelope.
[[nodiscard]] inline curve negative_side(std::span<const double> displacement,
                                         std::span<const double> load) {
  detail::envelope_impl::validate(displacement, load, "negative_side");
  return detail::envelope_impl::running_max_envelope(displacement, load, -1.0);
}

}  // namespace edem
