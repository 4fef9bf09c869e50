// SPDX-License-Identifier: MIT
// Physics validation 2: a damped single oscillator against its closed-form solution, and
// the observed order of convergence of both integrators.
//
// One particle (mass m) on a linear axial spring (k) to a fixed particle, moving along x
// only (its y is fixed). Particle viscous damping with factor h: the library's coefficient
// is C = 2 h sqrt(m k) (the particle has one spring, whose initial stiffness at the node is
// k), so the damping ratio is zeta = C / (2 sqrt(m k)) = h. With w = sqrt(k/m),
// wd = w sqrt(1 - zeta^2) and u = x - L0 the displacement from rest:
//     u(t) = e^{-zeta w t} (u0 cos(wd t) + ((v0 + zeta w u0) / wd) sin(wd t)).
//
// Order window. Both schemes are second order: e(dt) = a dt^2 (1 + beta dt + ...) at a
// fixed time T, where the scheme's errors are series in w dt, so beta ~ w. The observed
// order is log2(e(dt)/e(dt/2)) = 2 + log2((1 + beta dt)/(1 + beta dt/2)) ~ 2 + beta dt/(2 ln 2):
// with w dt <= 0.072 at the coarsest step (T/200) the shift is <~ 0.05, inside [1.9, 2.1]
// (if the expansion is in (w dt)^2 only, as it turns out, the shift is ~ 0.003).
// T is chosen near a zero crossing of u(t), where the phase error (the dominant one) has its
// full weight, so a is not accidentally small. Rounding (~ 1e-16 per step, ~ 1e-13 after
// 1600 steps) is 7 orders below the smallest error measured.

#include "physics_util.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>

namespace {

using axial_spring = edem::spring<edem::axial, edem::linear>;

constexpr double mass = 2.0;                      // kg
constexpr double omega = 2.0 * 3.14159265358979;  // rad/s (period ~ 1 s)
constexpr double stiff = mass * omega * omega;    // N/m
constexpr double zeta = 0.1;                      // damping factor h < 1
constexpr double L0 = 1.0;                        // m
constexpr double u0 = 0.1;                        // m
constexpr double v0 = 0.5;                        // m/s
constexpr double T = 2.3;                         // s

double exact_u(double t) {
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);
  return std::exp(-zeta * omega * t) *
         (u0 * std::cos(wd * t) + ((v0 + zeta * omega * u0) / wd) * std::sin(wd * t));
}

enum class start { consistent, naive };

/// Displacement at T after n_steps steps of dt = T / n_steps.
template <class Integrator>
double simulate(std::uint64_t n_steps, start how, double* damping_coefficient = nullptr) {
  using model = edem::model<double, 2, edem::particle_viscous, Integrator, axial_spring>;
  const double dt = T / static_cast<double>(n_steps);
  model m(dt, {zeta});
  m.add_particle({0.0, 0.0}, 5.0);
  const auto i = m.add_particle({L0, 0.0}, mass);
  m.template add<axial_spring>({0, i}, {stiff});
  m.fix(0);
  m.fix(i, 1);
  m.set_position(i, {L0 + u0, 0.0});
  if constexpr (std::is_same_v<Integrator, edem::central_difference>) {
    // The stored velocity is v(-1/2). Leapfrog is second order as a map of the pair
    // (x(n), v(n-1/2)); starting it from v(-1/2) = v0 instead of the true
    // v(-dt/2) = v0 - (dt/2) a(0) + O(dt^2) is an O(dt) error in the initial data, which
    // is carried (not damped out) to time T: the whole run is then only first order.
    const double C = 2.0 * zeta * std::sqrt(mass * stiff);
    const double a0 = (-stiff * u0 - C * v0) / mass;
    m.set_velocity(i, {how == start::consistent ? v0 - 0.5 * dt * a0 : v0, 0.0});
  } else {
    m.set_velocity(i, {v0, 0.0});  // velocity Verlet stores v(0)
  }
  m.run(n_steps);
  if (damping_coefficient)
    *damping_coefficient = m.particles().damping[static_cast<std::size_t>(i)];
  CHECK(m.time() == doctest::Approx(T).epsilon(1e-12));
  return m.particles().x[2] - L0;
}

template <class Integrator>
std::array<double, 3> observed_orders(start how, std::array<double, 4>& errors) {
  constexpr std::array<std::uint64_t, 4> steps = {200, 400, 800, 1600};
  for (std::size_t j = 0; j < steps.size(); ++j)
    errors[j] = std::abs(simulate<Integrator>(steps[j], how) - exact_u(T));
  std::array<double, 3> order{};
  for (std::size_t j = 0; j + 1 < steps.size(); ++j)
    order[j] = std::log2(errors[j] / errors[j + 1]);
  return order;
}

}  // namespace

TEST_CASE("physics: particle viscous coefficient of a single oscillator is 2 h sqrt(m k)") {
  double C = 0.0;
  simulate<edem::central_difference>(200, start::consistent, &C);
  // Same formula evaluated independently; the two roundings differ by a few ulp.
  CHECK(C == doctest::Approx(2.0 * zeta * std::sqrt(mass * stiff)).epsilon(1e-14));
  CHECK(C / (2.0 * std::sqrt(mass * stiff)) == doctest::Approx(zeta).epsilon(1e-14));
}

TEST_CASE(
    "physics: damped oscillator, central difference is second order with v(-1/2) = v0 - dt/2 a0") {
  std::array<double, 4> e{};
  const auto order = observed_orders<edem::central_difference>(start::consistent, e);
  MESSAGE("central difference errors at dt, dt/2, dt/4, dt/8: " << e[0] << " " << e[1] << " "
                                                                << e[2] << " " << e[3]);
  MESSAGE("error ratios " << e[0] / e[1] << " " << e[1] / e[2] << " " << e[2] / e[3] << "; orders "
                          << order[0] << " " << order[1] << " " << order[2]);
  for (double q : order) {
    CHECK(q >= 1.9);
    CHECK(q <= 2.1);
  }
  // Size at the finest step: leapfrog's frequency is w (1 + (w dt)^2/24 + ...), a phase
  // error of (w T)(w dt)^2/24 rad at T, times the amplitude envelope A(T) of the exact
  // solution. The damped scheme adds an amplitude error that is O(zeta) of that (zeta = 0.1)
  // and the remainder is O((w dt)^2) of it: a factor 2 covers both.
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);
  const double envelope =
      std::exp(-zeta * omega * T) * std::hypot(u0, (v0 + zeta * omega * u0) / wd);
  const double w_dt = omega * T / 1600.0;
  const double phase_estimate = envelope * (omega * T) * w_dt * w_dt / 24.0;
  MESSAGE("finest error " << e[3] << " = " << e[3] / phase_estimate
                          << " x the phase-error estimate");
  CHECK(e[3] <= 2.0 * phase_estimate);
}

TEST_CASE(
    "physics: damped oscillator, central difference started with v(-1/2) = v0 is first order") {
  // The counter-example of the comment in simulate(): the same run from the naive start.
  // e = a dt + b dt^2 gives log2 ratio = 1 + O(w dt) ~ 1 +- 0.1 for w dt <= 0.08.
  std::array<double, 4> e{};
  const auto order = observed_orders<edem::central_difference>(start::naive, e);
  MESSAGE("naive start: orders " << order[0] << " " << order[1] << " " << order[2]);
  for (double q : order) {
    CHECK(q >= 0.9);
    CHECK(q <= 1.1);
  }
}

TEST_CASE("physics: damped oscillator, velocity Verlet (v(0) given) is second order") {
  std::array<double, 4> e{};
  const auto order = observed_orders<edem::velocity_verlet>(start::consistent, e);
  MESSAGE("velocity Verlet errors at dt, dt/2, dt/4, dt/8: " << e[0] << " " << e[1] << " " << e[2]
                                                             << " " << e[3]);
  MESSAGE("error ratios " << e[0] / e[1] << " " << e[1] / e[2] << " " << e[2] / e[3] << "; orders "
                          << order[0] << " " << order[1] << " " << order[2]);
  for (double q : order) {
    CHECK(q >= 1.9);
    CHECK(q <= 2.1);
  }
  // Eliminating v(n) from the documented kick-drift-kick formulas gives
  //     w(n) = [(1 - a) w(n-1) + dt F(n)/m] / (1 + a),  w(n) = v(n+1/2), a = C dt / 2m,
  // i.e. exactly the central-difference recursion, and w(0) = v0 + dt/2 a(0) is what
  // central difference computes from v(-1/2) = v0 - dt/2 a(0). So the damped positions of
  // the two schemes agree to rounding (not just to O(dt^2), as the header of
  // velocity_verlet.hpp says). Rounding: ~ 1e-16 relative per step, 1600 steps, u ~ 0.1.
  for (std::uint64_t n : {200u, 1600u}) {
    const double diff = std::abs(simulate<edem::velocity_verlet>(n, start::consistent) -
                                 simulate<edem::central_difference>(n, start::consistent));
    MESSAGE(n << " steps: |x_VV(T) - x_CD(T)| = " << diff << " m");
    CHECK(diff <= 1e-12);
  }
}
