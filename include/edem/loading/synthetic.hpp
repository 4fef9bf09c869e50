// SPDX-License-Identifier: MIT
#pragma once
/// Synthetic ground-acceleration records for tests and demos (no real record can be shipped).
///
/// - `sine`: a(t) = A sin(2 pi t / T) for 0 <= t <= duration.
/// - `sine_pulse`: `cycles` full sine cycles of period T, then `quiet` seconds of zeros (free
///   vibration of what it shook).
/// - `ricker`: the Ricker wavelet (second derivative of a Gaussian, "Mexican hat")
///   a(t) = A (1 - 2 pi^2 f^2 tau^2) exp(-pi^2 f^2 tau^2), tau = t - t0, peak frequency f.
/// - `filtered_noise`: Gaussian white noise through a Kanai-Tajimi ground filter (natural
///   circular frequency wg, damping zg; defaults 15.6 rad/s and 0.6, Tajimi's firm-ground
///   values), the filter's absolute acceleration output, times a Jennings-type envelope (a
///   quadratic rise over `rise` s, a plateau to `strong_end` s, then exp(-c (t - strong_end)))
///   and scaled to `pga`. The noise is std::mt19937_64 with the given seed through an own
///   Box-Muller transform, so the record is the same on every standard library (the std::
///   distributions are implementation-defined). The filter is integrated by semi-implicit
///   (symplectic) Euler with 8 substeps per sample, the noise held per sample (wg dt / 8 << 1).
///
/// Everything in SI: s, Hz, m/s^2. Sampling step dt [s] must resolve the content (checked:
/// dt <= T / 10 for sines, dt <= 1 / (10 f) for the Ricker wavelet, dt <= 2 pi / (10 wg)).

#include "../detail/require.hpp"
#include "../math/vector.hpp"
#include "ground_motion.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace edem::loading {

namespace detail_synth {
inline std::size_t sample_count(double duration, double dt, const char* who) {
  detail::require_positive(std::string(who) + " duration [s]", duration);
  detail::require_positive(std::string(who) + " time step dt [s]", dt);
  const double n = std::floor(duration / dt + 1e-9) + 1;
  detail::require(n <= 5e7, std::string(who) + " sample count", n, "at most 5e7 (duration / dt)");
  return static_cast<std::size_t>(n);
}
}  // namespace detail_synth

/// A sin(2 pi t / T) on [0, duration].
[[nodiscard]] inline ground_motion sine(double amplitude, double period, double duration,
                                        double dt) {
  detail::require_finite("sine amplitude [m/s^2]", amplitude);
  detail::require_positive("sine period [s]", period);
  detail::require(dt <= period / 10, "sine time step dt [s]", dt, "<= period / 10");
  const std::size_t n = detail_synth::sample_count(duration, dt, "sine");
  std::vector<double> a(n);
  for (std::size_t k = 0; k < n; ++k)
    a[k] = amplitude * std::sin(2 * pi_v<double> * static_cast<double>(k) * dt / period);
  return uniform_record("sine", dt, std::move(a));
}

/// `cycles` sine cycles, then `quiet` s of zero acceleration.
[[nodiscard]] inline ground_motion sine_pulse(double amplitude, double period, int cycles,
                                              double dt, double quiet = 0) {
  detail::require(cycles >= 1 && cycles <= 100000, "sine pulse cycle count", cycles, "1..100000");
  detail::require_non_negative("sine pulse quiet time [s]", quiet);
  auto g = sine(amplitude, period, period * cycles + quiet, dt);
  const double t_end = period * cycles;
  for (std::size_t k = 0; k < g.time.size(); ++k)
    if (g.time[k] > t_end * (1 + 1e-12)) g.accel[k] = 0;
  g.name = "sine_pulse";
  return g;
}

/// Ricker wavelet of peak frequency f [Hz] centred at t0 [s] (default 1.5 / f), amplitude
/// A at t0, on [0, duration].
[[nodiscard]] inline ground_motion ricker(double amplitude, double f, double duration, double dt,
                                          double t0 = -1) {
  detail::require_finite("Ricker amplitude [m/s^2]", amplitude);
  detail::require_positive("Ricker peak frequency [Hz]", f);
  detail::require(dt <= 0.1 / f, "Ricker time step dt [s]", dt, "<= 1 / (10 f)");
  if (t0 < 0) t0 = 1.5 / f;
  const std::size_t n = detail_synth::sample_count(duration, dt, "Ricker");
  std::vector<double> a(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double tau = static_cast<double>(k) * dt - t0;
    const double x = pi_v<double> * pi_v<double> * f * f * tau * tau;
    a[k] = amplitude * (1 - 2 * x) * std::exp(-x);
  }
  return uniform_record("ricker", dt, std::move(a));
}

struct filtered_noise_options {
  double wg = 15.6;         ///< rad/s, Kanai-Tajimi filter frequency
  double zg = 0.6;          ///< -, filter damping
  double rise = 2.0;        ///< s, end of the quadratic rise of the envelope
  double strong_end = 8.0;  ///< s, end of the plateau
  double decay = 0.3;       ///< 1/s, exponential decay rate after the plateau
};

/// Filtered, enveloped Gaussian noise scaled to `target_pga` [m/s^2] (see the file comment).
[[nodiscard]] inline ground_motion filtered_noise(double target_pga, double duration, double dt,
                                                  std::uint64_t seed,
                                                  const filtered_noise_options& o = {}) {
  detail::require_positive("filtered noise target PGA [m/s^2]", target_pga);
  detail::require_positive("filtered noise wg [rad/s]", o.wg);
  detail::require_non_negative("filtered noise zg", o.zg);
  detail::require(dt <= 2 * pi_v<double> / (10 * o.wg), "filtered noise time step dt [s]", dt,
                  "<= 2 pi / (10 wg)");
  detail::require_positive("filtered noise rise [s]", o.rise);
  detail::require(o.strong_end >= o.rise, "filtered noise strong_end [s]", o.strong_end, ">= rise");
  detail::require_non_negative("filtered noise decay [1/s]", o.decay);
  const std::size_t n = detail_synth::sample_count(duration, dt, "filtered noise");
  std::mt19937_64 rng(seed);
  const auto uniform01 = [&] {  // (0, 1]
    return (static_cast<double>(rng() >> 11) + 1.0) * (1.0 / 9007199254740992.0);
  };
  std::vector<double> w(n);
  for (std::size_t k = 0; k < n; k += 2) {
    const double r = std::sqrt(-2 * std::log(uniform01())), th = 2 * pi_v<double> * uniform01();
    w[k] = r * std::cos(th);
    if (k + 1 < n) w[k + 1] = r * std::sin(th);
  }
  // filter x'' + 2 zg wg x' + wg^2 x = -w(t) (w held per sample), output -(2 zg wg x' + wg^2 x)
  const int sub = 8;
  const double h = dt / sub;
  double x = 0, v = 0;
  std::vector<double> a(n);
  for (std::size_t k = 0; k < n; ++k) {
    a[k] = -(2 * o.zg * o.wg * v + o.wg * o.wg * x);
    for (int s = 0; s < sub; ++s) {  // semi-implicit Euler-Cromer (symplectic), stable here
      const double acc = -w[k] - 2 * o.zg * o.wg * v - o.wg * o.wg * x;
      v += h * acc;
      x += h * v;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    double e = 1;
    if (t < o.rise)
      e = (t / o.rise) * (t / o.rise);
    else if (t > o.strong_end)
      e = std::exp(-o.decay * (t - o.strong_end));
    a[k] *= e;
  }
  auto g = uniform_record("filtered_noise(seed " + std::to_string(seed) + ")", dt, std::move(a));
  return scaled_to_pga(std::move(g), target_pga);
}

}  // namespace edem::loading
