// SPDX-License-Identifier: MIT
// The law explorer (analysis/law_explorer.hpp) against hand values and the library's laws.
#include "../laws/law_test_support.hpp"

#include <edem/analysis/law_explorer.hpp>
#include <edem/laws/hysteresis.hpp>
#include <edem/laws/linear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

TEST_CASE("law explorer: paths through turning points") {
  const auto m = edem::monotonic_path<double>(1.0, 0.25);
  REQUIRE(m.size() == 5);
  CHECK(m[2] == doctest::Approx(0.5));
  CHECK(m.back() == 1.0);
  const auto c = edem::reversed_cyclic_path<double>({1.0, 2.0}, 1, 0.5);
  // 0 -> 1 -> -1 -> 2 -> -2 -> 0: 2 + 4 + 6 + 8 + 4 steps of 0.5, plus the start
  CHECK(c.size() == 25);
  CHECK(c[2] == 1.0);
  CHECK(c[6] == -1.0);
  CHECK(c.back() == 0.0);
  CHECK_THROWS_AS(edem::monotonic_path<double>(1.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(edem::reversed_cyclic_path<double>({1.0}, 0, 0.1), std::invalid_argument);
}

TEST_CASE("law explorer: the CN50 envelope, its energy, and fracture at D3 (hand reference)") {
  const auto cn50 = edem::paper::cn50<double>();
  // every 0.2 mm: the knees at D1 = 0.6, D2 = 15 and D3 = 25 mm are samples
  const auto path = edem::monotonic_path<double>(0.030, 0.2e-3);
  const auto r = edem::drive_law<edem::trilinear>(cn50, path);
  REQUIRE(r.force.size() == path.size());
  REQUIRE(r.energy.size() == path.size());
  REQUIRE(r.broken_at != r.npos);
  CHECK(path[r.broken_at] == doctest::Approx(0.025));
  double work = 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    CAPTURE(path[k]);
    if (k >= r.broken_at) {
      CHECK(r.force[k] == 0.0);
      CHECK(r.energy[k] == 0.0);
      continue;
    }
    CHECK(r.force[k] ==
          doctest::Approx(law_test::cn50_kN(path[k] * 1e3) * 1e3).epsilon(1e-12).scale(1.0));
    if (k > 0) work += 0.5 * (r.force[k] + r.force[k - 1]) * (path[k] - path[k - 1]);
    // the trapezoids are exact on a piecewise-linear envelope sampled at its knees
    CHECK(r.energy[k] == doctest::Approx(work).epsilon(1e-9).scale(1e-9));
  }
}

TEST_CASE(
    "law explorer: history carries over (slip_pinching unloads along the initial stiffness)") {
  const auto cn50 = edem::paper::cn50<double>();
  using pinch = edem::trilinear_with<edem::slip_pinching>;
  const std::vector<double> d{0.0, 0.005, 0.0045};
  const auto r = edem::drive_law<pinch>(cn50, d);
  CHECK(r.energy.empty());  // path dependent: no energy function
  // on the envelope at 5 mm, then back 0.5 mm along k0 = P1 / D1 = 1.25 kN/mm
  const double P5 = law_test::cn50_kN(5.0) * 1e3;
  CHECK(r.force[1] == doctest::Approx(P5).epsilon(1e-12));
  CHECK(r.force[2] == doctest::Approx(P5 - 1.25e6 * 0.5e-3).epsilon(1e-12));
  CHECK(r.broken_at == r.npos);
}
