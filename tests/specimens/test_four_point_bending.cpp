// SPDX-License-Identifier: MIT
// Four-point bending specimen (docs/method.md section 6.1) against closed forms:
// - Euler-Bernoulli d_EB = P a (3 l^2 - 4 a^2) / (48 E I), numbers by hand;
// - the uniform chain's exact deflection by virtual work (trapezoidal rule of M m / E I):
//   d_chain = (E I / (L Ks)) (d_EB + L^2 P a / (12 E I)). With Ks = E I / L the chain is
//   softer than the continuum by 4 L^2 / (3 l^2 - 4 a^2) = (36/23) / n^2 at the third points,
//   i.e. +0.483 % at the default spacing (n = 18). That is the discretisation part of the
//   error; the rest is the geometric nonlinearity of a finite deflection (the chain is
//   solved in its deformed shape: about -0.04 % at 10 kN, deflection l/109) and the
//   convergence tolerance of the damped run (1e-7).
// - the step response of the (dominant) first mode with damping ratio zeta: overshoot
//   exp(-zeta pi / sqrt(1 - zeta^2)) = 16.3 % at zeta = 0.5.
#include <doctest/doctest.h>

#include <edem/specimens/four_point_bending.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace {
using bending_params = edem::specimens::four_point_bending_params<double>;
}

TEST_CASE("four-point bending: closed forms, numbers by hand") {
  const double I = 0.1 * 0.1 * 0.1 * 0.1 / 12;  // 8.333e-6 m^4, E I = 62500 N m^2
  // 10 kN, a = 0.6, l = 1.8: 1e4 * 0.6 * (9.72 - 1.44) / (48 * 62500) = 0.01656 m
  CHECK(edem::specimens::four_point_deflection_eb(1e4, 0.6, 1.8, 7.5e9, I) ==
        doctest::Approx(0.01656).epsilon(1e-12));
  // + L^2 P a / (12 E I) = 0.01 * 1e4 * 0.6 / 750000 = 8e-5 m
  CHECK(
      edem::specimens::four_point_deflection_chain(1e4, 0.6, 1.8, 7.5e9, I, 0.1, 7.5e9 * I / 0.1) ==
      doctest::Approx(0.01664).epsilon(1e-12));
  CHECK(edem::specimens::four_point_kb_exact(0.6, 1.8, I, 0.1) ==
        doctest::Approx(I / 0.1 * (1 + 36.0 / (23.0 * 324.0))).epsilon(1e-12));
}

TEST_CASE("four-point bending: default specimen within 2 % of Euler-Bernoulli") {
  const bending_params p;  // 10 x 10 cm, 7.5 GPa, span 1.8 m, a = 0.6 m, 10 kN, spacing 0.1 m
  edem::specimens::four_point_bending<double> s(p);
  const auto r = s.run();
  CHECK(r.converged);
  CHECK(r.segments == 18);
  CHECK(r.uniform);
  CHECK(r.deflection_theory == doctest::Approx(0.01656).epsilon(1e-12));
  CAPTURE(r.rel_error);
  CHECK(std::abs(r.rel_error) < 0.02);
  // the discretisation part: +36/(23 n^2) = +0.483 %, less the small geometric effect
  const double disc = 36.0 / (23.0 * 18 * 18);
  CHECK(r.rel_error == doctest::Approx(disc).epsilon(0.15));
  CHECK(r.rel_error < disc);
  // first-mode step response: overshoot 16.3 % at zeta = 0.5 (higher modes and the
  // particle-wise damping shift it a little)
  const double peak = *std::max_element(r.history_deflection.begin(), r.history_deflection.end());
  CHECK(peak / r.deflection - 1 ==
        doctest::Approx(std::exp(-0.5 * std::numbers::pi / std::sqrt(0.75))).epsilon(0.15));
  CHECK(r.history_deflection.front() == 0.0);
  CHECK(r.history_deflection.back() == r.deflection);
}

TEST_CASE("four-point bending: the chain matches its closed form at small deflection") {
  for (const double spacing : {0.1, 0.05, 0.15}) {
    bending_params p;
    p.load = 100.0;  // N: deflection 0.17 mm, geometric effects ~ 1e-8
    p.spacing = spacing;
    const auto r = edem::specimens::run_four_point_bending(p);
    CAPTURE(spacing);
    CHECK(r.converged);
    REQUIRE(r.uniform);
    CHECK(r.deflection == doctest::Approx(r.deflection_chain).epsilon(2e-6));
    const double n = 1.8 / spacing;
    CHECK(r.rel_error == doctest::Approx(36.0 / (23.0 * n * n)).epsilon(2e-3));
  }
}

TEST_CASE("four-point bending: kb calibration recovers the chain's exact kb") {
  bending_params p;
  p.load = 100.0;
  const auto c = edem::specimens::calibrate_kb(p, {6e9, 9e9}, {0.9, 1.1});
  CHECK(c.trials.size() == 4);
  for (const auto& t : c.trials) CHECK(t.converged);
  CHECK(c.kb_analytic == doctest::Approx(8.333333e-6 / 0.1).epsilon(1e-6));
  CHECK(c.kb == doctest::Approx(c.kb_exact).epsilon(1e-5));
  CHECK(c.kb / c.kb_analytic == doctest::Approx(1 + 36.0 / (23.0 * 324.0)).epsilon(1e-5));
  // at the default 10 kN the geometric stiffening lowers the fitted kb by ~0.04 %
}

TEST_CASE("four-point bending: bad parameters are rejected with the value named") {
  bending_params p;
  p.shear_span = 0.9;
  try {
    edem::specimens::four_point_bending<double> s(p);
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    CHECK(msg.find("shear span a") != std::string::npos);
    CHECK(msg.find("0.9") != std::string::npos);
  }
  p = bending_params{};
  p.load = -1;
  CHECK_THROWS_AS(edem::specimens::four_point_bending<double>{p}, std::invalid_argument);
  p = bending_params{};
  p.spacing = 2.0;
  CHECK_THROWS_AS(edem::specimens::four_point_bending<double>{p}, std::invalid_argument);
}
