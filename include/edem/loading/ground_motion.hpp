// SPDX-License-Identifier: MIT
#pragma once
/// A ground-acceleration record a_g(t) [m/s^2] and uniform base excitation of a model.
///
///     auto rec = edem::io::read_ground_motion("RSN1_X.AT2", edem::io::record_format::at2);
///     rec = edem::loading::scaled_to_pga(rec, 0.4 * edem::loading::standard_gravity);
///     model.set_ground_acceleration(edem::loading::ground_acceleration<double, 2>(rec, 0));
///
/// **Formulation (the default, and the only one wired here).** Relative coordinates: the
/// model's positions and velocities are relative to the ground, every particle gets the
/// inertial force -m a_g(t) (model::set_ground_acceleration), fixed supports stay fixed (they
/// move with the ground) and particle damping acts on the relative velocity. Why the
/// default: the supports need no prescribed motion, there is no large rigid-body offset of
/// the whole model (a record's ground displacement reaches tens of cm, drift in the integrated
/// displacement even more) that would pollute the round-off of the small spring deformations,
/// the reported drift is directly the relative one, and the particle viscous damping (a
/// dashpot to the ground) damps relative and not rigid motion, which is what a structural
/// damping ratio means. The alternative, prescribing the base displacement (absolute
/// coordinates), needs the doubly integrated, baseline-corrected record; `ground_displacement`
/// integrates the linearly interpolated record exactly (velocity trapezoidal, displacement
/// cubic per step; no baseline correction) for that use via model::prescribe on the
/// supports. It is not the recommended path: particle damping then acts on absolute
/// velocity, and the drift is a small difference of large numbers. (Undamped, the two agree:
/// tests/loading/test_sdof_base_excitation.cpp, 2e-4 in peak drift.)
///
/// **Interpolation.** a_g(t) is linear between samples; before the first sample and after
/// the last it is 0 (the ground at rest), so a run may go on past the record (free vibration).
///
/// Units: s, m/s^2 (SI) inside; `accel_unit` converts g (standard gravity 9.80665 m/s^2), gal
/// (cm/s^2 = 0.01 m/s^2) and m/s^2 explicitly.

#include "../detail/require.hpp"
#include "../math/vector.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace edem::loading {

inline constexpr double standard_gravity = 9.80665;  ///< m/s^2 (CGPM 1901)

/// Acceleration units of a record file.
enum class accel_unit { g, gal, m_per_s2 };

/// Factor to m/s^2.
[[nodiscard]] constexpr double to_si(accel_unit u) noexcept {
  switch (u) {
    case accel_unit::g:
      return standard_gravity;
    case accel_unit::gal:
      return 0.01;
    case accel_unit::m_per_s2:
      return 1.0;
  }
  return 1.0;
}

[[nodiscard]] constexpr std::string_view to_string(accel_unit u) noexcept {
  switch (u) {
    case accel_unit::g:
      return "g";
    case accel_unit::gal:
      return "gal";
    case accel_unit::m_per_s2:
      return "m/s^2";
  }
  return "?";
}

/// "g", "gal" (or "cm/s^2", "cm/s2"), "m/s^2" (or "m/s2", "mps2", "si"); throws otherwise.
[[nodiscard]] inline accel_unit parse_accel_unit(std::string_view s) {
  std::string l;
  for (const char c : s) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (l == "g") return accel_unit::g;
  if (l == "gal" || l == "cm/s^2" || l == "cm/s2") return accel_unit::gal;
  if (l == "m/s^2" || l == "m/s2" || l == "mps2" || l == "si") return accel_unit::m_per_s2;
  throw std::invalid_argument("acceleration unit '" + std::string(s) +
                              "': expected one of g, gal, m/s^2");
}

/// A sampled ground acceleration: time [s] strictly increasing, accel [m/s^2] finite.
struct ground_motion {
  std::string name;           ///< file name or generator
  std::vector<double> time;   ///< s
  std::vector<double> accel;  ///< m/s^2
};

/// Throws std::invalid_argument unless sizes match, >= 2 samples, time finite and strictly
/// increasing, accel finite.
inline void validate(const ground_motion& g) {
  using detail::require;
  const std::string w = "ground motion '" + g.name + "'";
  require(g.time.size() == g.accel.size(), w + " sample count (time)", g.time.size(),
          "as many as accelerations (" + std::to_string(g.accel.size()) + ")");
  require(g.time.size() >= 2, w + " sample count", g.time.size(), "at least 2");
  for (std::size_t k = 0; k < g.time.size(); ++k) {
    detail::require_finite(w + " time[" + std::to_string(k) + "] [s]", g.time[k]);
    detail::require_finite(w + " accel[" + std::to_string(k) + "] [m/s^2]", g.accel[k]);
    if (k > 0)
      require(g.time[k] > g.time[k - 1], w + " time[" + std::to_string(k) + "] [s]", g.time[k],
              "> time[" + std::to_string(k - 1) + "] = " + detail::show(g.time[k - 1]));
  }
}

/// Uniformly sampled record from a step dt [s] and values [m/s^2], starting at t0.
[[nodiscard]] inline ground_motion uniform_record(std::string name, double dt,
                                                  std::vector<double> accel, double t0 = 0) {
  detail::require_positive("ground motion '" + name + "' time step [s]", dt);
  ground_motion g;
  g.name = std::move(name);
  g.accel = std::move(accel);
  g.time.resize(g.accel.size());
  for (std::size_t k = 0; k < g.time.size(); ++k) g.time[k] = t0 + static_cast<double>(k) * dt;
  validate(g);
  return g;
}

/// Peak ground acceleration max |a| [m/s^2].
[[nodiscard]] inline double pga(const ground_motion& g) {
  double p = 0;
  for (const double a : g.accel) p = std::max(p, std::abs(a));
  return p;
}

[[nodiscard]] inline double duration(const ground_motion& g) {
  return g.time.empty() ? 0.0 : g.time.back() - g.time.front();
}

/// The record times a finite factor.
[[nodiscard]] inline ground_motion scaled(ground_motion g, double factor) {
  detail::require_finite("ground motion scale factor", factor);
  for (double& a : g.accel) a *= factor;
  return g;
}

/// The record scaled so that its PGA is `target` [m/s^2] (> 0); throws if its PGA is 0.
[[nodiscard]] inline ground_motion scaled_to_pga(ground_motion g, double target) {
  detail::require_positive("target PGA [m/s^2]", target);
  const double p = pga(g);
  detail::require(p > 0, "PGA of ground motion '" + g.name + "' [m/s^2]", p,
                  "> 0 to scale to a target PGA");
  return scaled(std::move(g), target / p);
}

/// Linear interpolation of a validated record: 0 outside [time.front(), time.back()].
class interpolated_record {
 public:
  explicit interpolated_record(ground_motion g) : m_g(std::move(g)) {
    validate(m_g);
    const double n = static_cast<double>(m_g.time.size() - 1);
    const double dt = (m_g.time.back() - m_g.time.front()) / n;
    m_uniform = true;
    for (std::size_t k = 0; k < m_g.time.size() && m_uniform; ++k)
      m_uniform =
          std::abs(m_g.time[k] - (m_g.time.front() + static_cast<double>(k) * dt)) <= 1e-9 * dt;
    m_dt = dt;
  }
  [[nodiscard]] double operator()(double t) const {
    const auto& T = m_g.time;
    if (!(t >= T.front() && t <= T.back())) return 0.0;  // also NaN
    std::size_t j;
    if (m_uniform) {
      j = std::min(static_cast<std::size_t>((t - T.front()) / m_dt), T.size() - 2);
      // rounding of the index: step to the segment actually containing t
      while (j > 0 && T[j] > t) --j;
      while (j + 2 < T.size() && T[j + 1] < t) ++j;
    } else {
      j = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin());
      j = j == 0 ? 0 : std::min(j - 1, T.size() - 2);
    }
    const double w = (t - T[j]) / (T[j + 1] - T[j]);
    return m_g.accel[j] + w * (m_g.accel[j + 1] - m_g.accel[j]);
  }
  [[nodiscard]] const ground_motion& record() const { return m_g; }
  [[nodiscard]] bool uniform() const { return m_uniform; }

 private:
  ground_motion m_g;
  double m_dt = 0;
  bool m_uniform = false;
};

/// a_g(t) as a scalar function [m/s^2] (shares the data; copyable).
[[nodiscard]] inline std::function<double(double)> acceleration_function(ground_motion g) {
  auto r = std::make_shared<const interpolated_record>(std::move(g));
  return [r](double t) { return (*r)(t); };
}

/// For model::set_ground_acceleration: the record along coordinate `direction` (0 = x),
/// times `factor`; the other components are 0.
template <class S, int D>
[[nodiscard]] std::function<vec<S, D>(S)> ground_acceleration(ground_motion g, int direction = 0,
                                                              double factor = 1.0) {
  detail::require(direction >= 0 && direction < D, "ground motion direction", direction,
                  "0.." + std::to_string(D - 1));
  detail::require_finite("ground motion factor", factor);
  auto r = std::make_shared<const interpolated_record>(std::move(g));
  return [r, direction, factor](S t) {
    vec<S, D> a = vec<S, D>::Zero();
    a[direction] = static_cast<S>(factor * (*r)(static_cast<double>(t)));
    return a;
  };
}

/// Ground velocity and displacement from rest, exact for the linearly interpolated record
/// (no baseline correction): for the absolute-coordinate (prescribed base displacement)
/// formulation only.
struct ground_kinematics {
  std::vector<double> time, velocity, displacement;  ///< s, m/s, m
};
[[nodiscard]] inline ground_kinematics ground_displacement(const ground_motion& g) {
  validate(g);
  ground_kinematics k{g.time, std::vector<double>(g.time.size(), 0.0),
                      std::vector<double>(g.time.size(), 0.0)};
  for (std::size_t i = 1; i < g.time.size(); ++i) {
    const double h = g.time[i] - g.time[i - 1];
    k.velocity[i] = k.velocity[i - 1] + 0.5 * h * (g.accel[i] + g.accel[i - 1]);
    // exact for linear acceleration
    k.displacement[i] = k.displacement[i - 1] + h * k.velocity[i - 1] +
                        h * h * (2 * g.accel[i - 1] + g.accel[i]) / 6;
  }
  return k;
}

}  // namespace edem::loading
