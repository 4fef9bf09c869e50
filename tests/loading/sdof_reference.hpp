// SPDX-License-Identifier: MIT
#pragma once
// Closed-form responses of the linear SDOF u'' + 2 z w u' + w^2 u = -a_g(t) from rest, typed
// in from the textbook solutions (undetermined coefficients + the damped homogeneous
// solution), independent of analysis/response_spectrum.hpp.
#include <cmath>

namespace edem_sdof {

inline constexpr double pi = 3.141592653589793;

/// Homogeneous part matching u(0) = -up0, u'(0) = -vp0.
inline double homogeneous(double w, double z, double up0, double vp0, double t) {
  const double wd = w * std::sqrt(1 - z * z);
  const double c1 = -up0;
  const double c2 = (-vp0 + z * w * c1) / wd;
  return std::exp(-z * w * t) * (c1 * std::cos(wd * t) + c2 * std::sin(wd * t));
}

/// a_g = A sin(W t): the full transient from rest.
inline double sine(double w, double z, double A, double W, double t) {
  const double a = w * w - W * W, b = 2 * z * w * W, d = a * a + b * b;
  const double X = -A * a / d, Y = A * b / d;
  return X * std::sin(W * t) + Y * std::cos(W * t) + homogeneous(w, z, Y, W * X, t);
}

/// Steady-state amplitude of the sine response: A / (w^2 sqrt((1 - r^2)^2 + (2 z r)^2)).
inline double sine_steady_amplitude(double w, double z, double A, double W) {
  const double r = W / w;
  return A / (w * w * std::sqrt((1 - r * r) * (1 - r * r) + (2 * z * r) * (2 * z * r)));
}

/// a_g = a0 constant from t = 0.
inline double step(double w, double z, double a0, double t) {
  return -a0 / (w * w) + homogeneous(w, z, -a0 / (w * w), 0.0, t);
}

/// a_g = c t.
inline double ramp(double w, double z, double c, double t) {
  const double up = -(c / (w * w)) * (t - 2 * z / w);
  return up + homogeneous(w, z, 2 * z * c / (w * w * w), -c / (w * w), t);
}

}  // namespace edem_sdof
