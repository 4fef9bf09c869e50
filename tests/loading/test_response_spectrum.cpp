// SPDX-License-Identifier: MIT
// Response spectrum utility (analysis/response_spectrum.hpp) against closed forms:
// undamped step (D = 2 a0 / w^2, the dynamic amplification factor 2), the damped sine
// transient's peak (closed form maximised on a fine grid), the T = 0 limit (PGA), and input
// validation.
#include <edem/analysis/response_spectrum.hpp>
#include <edem/loading/ground_motion.hpp>
#include <edem/loading/synthetic.hpp>

#include "../support/expect_error.hpp"
#include "sdof_reference.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ld = edem::loading;
using edem_sdof::pi;

TEST_CASE("response spectrum of an undamped step is twice the static displacement") {
  const double a0 = 2.0;
  const auto g = ld::uniform_record("step", 0.01, std::vector<double>(1001, a0));
  const std::vector<double> periods{0.5, 1.0, 2.0};
  const auto sp = edem::response_spectrum(g, periods, 0.0);
  REQUIRE(sp.size() == 3);
  for (const auto& p : sp) {
    const double w = 2 * pi / p.period;
    CAPTURE(p.period);
    CHECK(p.D == doctest::Approx(2 * a0 / (w * w)).epsilon(1e-9));
    CHECK(p.PSV == doctest::Approx(w * p.D).epsilon(1e-14));
    CHECK(p.PSA == doctest::Approx(2 * a0).epsilon(1e-9));
    CHECK(p.peak_absolute_acceleration == doctest::Approx(2 * a0).epsilon(1e-9));
  }
}

TEST_CASE("response spectrum of a sine record matches the closed-form peak") {
  const double W = 2 * pi / 0.4, A = 3.0, z = 0.05;
  const auto g = ld::sine(A, 0.4, 8.0, 0.002);
  const std::vector<double> periods{0.0, 0.2, 0.4, 0.8, 1.6};
  const auto sp = edem::response_spectrum(g, periods, z);
  CHECK(sp[0].D == 0.0);
  CHECK(sp[0].PSA == doctest::Approx(A).epsilon(1e-6));
  for (std::size_t k = 1; k < sp.size(); ++k) {
    const double w = 2 * pi / periods[k];
    double peak = 0;
    for (double t = 0; t <= 8.0; t += 2e-5)
      peak = std::max(peak, std::abs(edem_sdof::sine(w, z, A, W, t)));
    CAPTURE(periods[k]);
    CHECK(sp[k].D == doctest::Approx(peak).epsilon(1e-3));
    CHECK(sp[k].PSA == doctest::Approx(w * w * peak).epsilon(1e-3));
  }
  // at resonance after 20 input cycles the peak approaches the steady amplitude A/(2 z w^2)
  const double wr = 2 * pi / 0.4;
  CHECK(sp[2].D < A / (2 * z * wr * wr));
  CHECK(sp[2].D > 0.95 * A / (2 * z * wr * wr) * (1 - std::exp(-z * wr * 8.0)));
}

TEST_CASE("response spectrum input validation") {
  const auto g = ld::uniform_record("r", 0.01, {0.0, 1.0, 0.0});
  using edem_test::expect_error;
  expect_error<std::invalid_argument>(
      [&] { (void)edem::response_spectrum(g, std::vector<double>{-1.0}, 0.05); },
      {"period[0]", "-1"});
  expect_error<std::invalid_argument>(
      [&] {
        (void)edem::response_spectrum(g, std::vector<double>{1.0, std::nan("")}, 0.05);
      },
      {"period[1]"});
  expect_error<std::invalid_argument>(
      [&] { (void)edem::response_spectrum(g, std::vector<double>{1.0}, 1.0); }, {"zeta", "[0, 1)"});
  expect_error<std::invalid_argument>(
      [&] { (void)edem::response_spectrum(g, std::vector<double>{}, 0.05); }, {"period count"});
}
