// SPDX-License-Identifier: MIT
// The rational arctangent of the rotational spring (math/atan2.hpp) against std::atan2,
// the independent reference: 10^6 seeded points over all four quadrants and small angles,
// signs and special values, float and double. The bounds are the ones the header states.
#include <edem/math/atan2.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

TEST_CASE("rational_atan2 is within 2 ulp of pi of std::atan2 over all quadrants") {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double max_abs = 0.0;
  double max_rel_small = 0.0;
  for (int n = 0; n < 1000000; ++n) {
    double x = u(rng), y = u(rng);
    if (n % 3 == 0) y *= 1e-3;  // near the x axis: the straight member's case
    if (n % 7 == 0) x *= 1e-6;  // near the y axis
    const double ref = std::atan2(y, x);
    const double got = edem::rational_atan2(y, x);
    max_abs = std::max(max_abs, std::abs(got - ref));
    if (std::abs(ref) < 0.5 && ref != 0.0)
      max_rel_small = std::max(max_rel_small, std::abs(got - ref) / std::abs(ref));
  }
  CAPTURE(max_abs);
  CAPTURE(max_rel_small);
  CHECK(max_abs <= 4.5e-16);
  CHECK(max_rel_small <= 3.0e-16);
}

TEST_CASE("rational_atan2 in float is within 5e-7 rad of std::atan2") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  float max_abs = 0.0f;
  for (int n = 0; n < 200000; ++n) {
    const float x = u(rng), y = u(rng);
    max_abs = std::max(max_abs, std::abs(edem::rational_atan2(y, x) - std::atan2(y, x)));
  }
  CAPTURE(max_abs);
  CHECK(max_abs <= 5e-7f);
}

TEST_CASE("rational_atan2 follows std::atan2 at axes, signed zeros and the origin") {
  const double pi = std::numbers::pi;
  CHECK(edem::rational_atan2(0.0, 1.0) == 0.0);
  CHECK(edem::rational_atan2(0.0, -1.0) == doctest::Approx(pi).epsilon(1e-16));
  CHECK(edem::rational_atan2(-0.0, -1.0) == doctest::Approx(-pi).epsilon(1e-16));
  CHECK(std::signbit(edem::rational_atan2(-0.0, 1.0)));
  CHECK(edem::rational_atan2(1.0, 0.0) == doctest::Approx(pi / 2).epsilon(1e-16));
  CHECK(edem::rational_atan2(-1.0, 0.0) == doctest::Approx(-pi / 2).epsilon(1e-16));
  CHECK(edem::rational_atan2(0.0, 0.0) == 0.0);
  CHECK(edem::rational_atan2(1.0, 1.0) == doctest::Approx(pi / 4).epsilon(1e-16));
  CHECK(edem::rational_atan2(-1.0, -1.0) == doctest::Approx(-3 * pi / 4).epsilon(1e-16));
  // scale invariance: the angle of (y, x) does not depend on the length
  CHECK(edem::rational_atan2(3e-200, 4e-200) == edem::rational_atan2(3.0, 4.0));
  CHECK(std::isnan(edem::rational_atan2(std::numeric_limits<double>::quiet_NaN(), 1.0)));
}
