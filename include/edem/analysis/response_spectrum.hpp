// SPDX-License-Identifier: MIT
#pragma once
/// Linear single-degree-of-freedom response to a ground acceleration by the piecewise-exact
/// recurrence of Nigam and Jennings (1969, "Calculation of response spectra from
/// strong-motion earthquake records", BSSA 59(2)), and response spectra built on it.
///
/// The oscillator, per unit mass, in relative displacement u [m]:
///
///     u'' + 2 zeta w u' + w^2 u = -a_g(t),     w = 2 pi / T,  u(0) = u'(0) = 0.
///
/// With a_g linear between samples the solution over each step is exact, and the step is the
/// linear map [u, v](i+1) = A [u, v](i) + B [a_g(i), a_g(i+1)], whose coefficients are the
/// closed-form ones of Nigam-Jennings (written as in Chopra, Dynamics of Structures, Table
/// 5.2.1, for p = -a_g and k = w^2). They hold for 0 <= zeta < 1. The recurrence is exact at
/// the samples for any step; to catch a peak between samples, each record step is split into
/// ceil(dt / (T / n)) equal parts (the input stays the same linear ramp), n =
/// `min_substeps_per_period` (default 100), so the peak is sampled at least n times per
/// period: a peak missed between samples is then under-estimated by at most
/// 1 - cos(pi / n) = 0.05 % (1.2 % with n = 20).
///
/// Spectra: D = max |u| [m], pseudo-velocity PSV = w D [m/s], pseudo-acceleration
/// PSA = w^2 D [m/s^2]; also the peak absolute acceleration max |u'' + a_g| =
/// max |2 zeta w u' + w^2 u| [m/s^2]. The response is that to the record only (no free
/// vibration afterwards: append zeros to the record for that). T = 0 is accepted: a rigid
/// oscillator, D = PSV = 0 and PSA = peak absolute acceleration = PGA.

#include "../detail/require.hpp"
#include "../loading/ground_motion.hpp"
#include "../math/vector.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace edem {

/// Time history of a linear SDOF under a record: at the record's sample times.
struct sdof_response {
  std::vector<double> time;               ///< s (the record's)
  std::vector<double> displacement;       ///< m, relative
  std::vector<double> velocity;           ///< m/s, relative
  double peak_displacement = 0;           ///< m, max |u| (incl. substeps)
  double time_of_peak = 0;                ///< s
  double peak_velocity = 0;               ///< m/s, max |u'| (incl. substeps)
  double peak_absolute_acceleration = 0;  ///< m/s^2, max |u'' + a_g| (incl. substeps)
};

namespace detail::nigam_jennings_impl {

/// The 2 x 4 step matrix for step h.
struct coefficients {
  double a11, a12, b11, b12;  // u(i+1) = a11 u + a12 v + b11 ag(i) + b12 ag(i+1)
  double a21, a22, b21, b22;  // v(i+1) = ...
};

inline coefficients make(double w, double z, double h) {
  const double s1 = std::sqrt(1 - z * z);
  const double wd = w * s1;
  const double e = std::exp(-z * w * h);
  const double sn = std::sin(wd * h), cs = std::cos(wd * h);
  const double k = w * w;
  coefficients c{};
  c.a11 = e * (z / s1 * sn + cs);
  c.a12 = e * sn / wd;
  c.a21 = -e * w / s1 * sn;
  c.a22 = e * (cs - z / s1 * sn);
  // Chopra Table 5.2.1 C, D, C', D' for a unit load ramp; p = -a_g, so B = -(C, D) / k-scaled
  const double C = (2 * z / (w * h) +
                    e * (((1 - 2 * z * z) / (wd * h) - z / s1) * sn - (1 + 2 * z / (w * h)) * cs)) /
                   k;
  const double Dc =
      (1 - 2 * z / (w * h) + e * ((2 * z * z - 1) / (wd * h) * sn + 2 * z / (w * h) * cs)) / k;
  const double Cp = (-1 / h + e * ((w / s1 + z / (h * s1)) * sn + cs / h)) / k;
  const double Dp = (1 - e * (z / s1 * sn + cs)) / (k * h);
  c.b11 = -C;
  c.b12 = -Dc;
  c.b21 = -Cp;
  c.b22 = -Dp;
  return c;
}

}  // namespace detail::nigam_jennings_impl

/// Response of the SDOF of period T [s] (> 0) and damping ratio zeta in [0, 1) to the
/// (validated) record, from rest. `min_substeps_per_period` sets the peak sampling (>= 1).
[[nodiscard]] inline sdof_response nigam_jennings(const loading::ground_motion& g, double period,
                                                  double zeta, int min_substeps_per_period = 100) {
  loading::validate(g);
  detail::require_positive("SDOF period T [s]", period);
  detail::require(std::isfinite(zeta) && zeta >= 0 && zeta < 1, "SDOF damping ratio zeta", zeta,
                  "a value in [0, 1)");
  detail::require(min_substeps_per_period >= 1 && min_substeps_per_period <= 10000,
                  "substeps per period", min_substeps_per_period, "1..10000");
  const double w = 2 * pi_v<double> / period;
  const double h_max = period / min_substeps_per_period;
  sdof_response r;
  r.time = g.time;
  r.displacement.assign(g.time.size(), 0.0);
  r.velocity.assign(g.time.size(), 0.0);
  r.peak_absolute_acceleration = std::abs(g.accel[0]);
  double u = 0, v = 0;
  double last_h = -1;
  int last_n = 0;
  detail::nigam_jennings_impl::coefficients c{};
  for (std::size_t i = 0; i + 1 < g.time.size(); ++i) {
    const double dt = g.time[i + 1] - g.time[i];
    const int n = std::max(1, static_cast<int>(std::ceil(dt / h_max - 1e-9)));
    const double h = dt / n;
    if (n != last_n || std::abs(h - last_h) > 1e-12 * h) {
      c = detail::nigam_jennings_impl::make(w, zeta, h);
      last_h = h;
      last_n = n;
    }
    const double a0 = g.accel[i], a1 = g.accel[i + 1];
    for (int s = 0; s < n; ++s) {
      const double p0 = a0 + (a1 - a0) * s / n, p1 = a0 + (a1 - a0) * (s + 1) / n;
      const double un = c.a11 * u + c.a12 * v + c.b11 * p0 + c.b12 * p1;
      const double vn = c.a21 * u + c.a22 * v + c.b21 * p0 + c.b22 * p1;
      u = un;
      v = vn;
      if (std::abs(u) > r.peak_displacement) {
        r.peak_displacement = std::abs(u);
        r.time_of_peak = g.time[i] + (s + 1) * h;
      }
      r.peak_velocity = std::max(r.peak_velocity, std::abs(v));
      r.peak_absolute_acceleration =
          std::max(r.peak_absolute_acceleration, std::abs(2 * zeta * w * v + w * w * u));
    }
    r.displacement[i + 1] = u;
    r.velocity[i + 1] = v;
  }
  return r;
}

/// One ordinate of a response spectrum.
struct spectrum_point {
  double period = 0;                      ///< s
  double D = 0;                           ///< m, peak relative displacement
  double PSV = 0;                         ///< m/s, w D
  double PSA = 0;                         ///< m/s^2, w^2 D
  double peak_absolute_acceleration = 0;  ///< m/s^2
  double peak_relative_velocity = 0;      ///< m/s
};

/// Response spectrum of the record over `periods` [s] (each >= 0; T = 0: the rigid limit) at
/// damping ratio zeta in [0, 1).
[[nodiscard]] inline std::vector<spectrum_point> response_spectrum(const loading::ground_motion& g,
                                                                   std::span<const double> periods,
                                                                   double zeta) {
  loading::validate(g);
  detail::require(!periods.empty(), "response spectrum period count", periods.size(), ">= 1");
  std::vector<spectrum_point> out;
  for (std::size_t k = 0; k < periods.size(); ++k) {
    const double T = periods[k];
    detail::require(std::isfinite(T) && T >= 0 && T <= 1e4,
                    "response spectrum period[" + std::to_string(k) + "] [s]", T, "in [0, 1e4]");
    spectrum_point p;
    p.period = T;
    if (T == 0) {
      p.PSA = p.peak_absolute_acceleration = loading::pga(g);
    } else {
      const auto r = nigam_jennings(g, T, zeta);
      const double w = 2 * pi_v<double> / T;
      p.D = r.peak_displacement;
      p.PSV = w * p.D;
      p.PSA = w * w * p.D;
      p.peak_absolute_acceleration = r.peak_absolute_acceleration;
      p.peak_relative_velocity = r.peak_velocity;
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace edem
