// SPDX-License-Identifier: MIT
#pragma once
// Helpers shared by the law tests: independent reference curves written from the paper's
// tables (in the tables' kN and mm, so they share no code and no unit conversion with the
// library), displacement paths, and loop areas.

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace law_test {

/// CN50 with D3 = 25 mm (the library's documented default), Table 1: P in kN of d in mm.
inline double cn50_kN(double mm) {
  const double a = std::abs(mm);
  double p = 0;
  if (a <= 0.6)
    p = 0.75 * a / 0.6;
  else if (a <= 15.0)
    p = 0.75 + (1.75 - 0.75) * (a - 0.6) / (15.0 - 0.6);
  else
    p = 1.75 + (1.25 - 1.75) * (a - 15.0) / (25.0 - 15.0);
  return mm < 0 ? -p : p;
}

/// C120 (Table 2): P in kN of d in mm, tension positive; `extend` selects the compression
/// continuation past D5 (else hold).
inline double c120_kN(double mm, bool extend = false) {
  if (mm >= 0) {
    if (mm <= 0.5) return 3.2 * mm / 0.5;
    if (mm <= 13.0) return 3.2 + (8.5 - 3.2) * (mm - 0.5) / (13.0 - 0.5);
    return 8.5 + (6.0 - 8.5) * (mm - 13.0) / (18.0 - 13.0);
  }
  const double a = -mm;
  if (a <= 2.0) return -12.0 * a / 2.0;
  if (a <= 16.0) return -(12.0 + (25.0 - 12.0) * (a - 2.0) / (16.0 - 2.0));
  if (!extend) return -25.0;
  return -(25.0 + (25.0 - 12.0) / (16.0 - 2.0) * (a - 16.0));
}

/// A displacement path through the given turning points, sampled every `step` (the turning
/// points themselves are always samples).
inline std::vector<double> path(const std::vector<double>& turning_points, double step) {
  std::vector<double> out{turning_points.front()};
  for (std::size_t k = 1; k < turning_points.size(); ++k) {
    const double a = turning_points[k - 1];
    const double b = turning_points[k];
    const auto n = static_cast<std::size_t>(std::ceil(std::abs(b - a) / step));
    for (std::size_t i = 1; i <= n; ++i)
      out.push_back(i == n ? b : a + (b - a) * static_cast<double>(i) / static_cast<double>(n));
  }
  return out;
}

/// Work done on the spring, sum of trapezoids of P dd.
inline double work(const std::vector<double>& d, const std::vector<double>& P, std::size_t from,
                   std::size_t to) {
  double w = 0;
  for (std::size_t i = from + 1; i <= to; ++i) w += (P[i] + P[i - 1]) / 2 * (d[i] - d[i - 1]);
  return w;
}

/// Signed area of a polygon (shoelace); clockwise in the (d, P) plane is negative.
inline double shoelace(const std::vector<std::pair<double, double>>& v) {
  double a = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % v.size()];
    a += p.first * q.second - q.first * p.second;
  }
  return a / 2;
}

/// Index of the first sample equal to x (within 1e-12) at or after `from`.
inline std::size_t find(const std::vector<double>& d, double x, std::size_t from = 0) {
  for (std::size_t i = from; i < d.size(); ++i)
    if (std::abs(d[i] - x) < 1e-12) return i;
  return d.size();
}

}  // namespace law_test
