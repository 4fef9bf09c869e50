// SPDX-License-Identifier: MIT
// The paper's parameter sets (params/paper.hpp) in SI against Tables 1 and 2 (written here in
// N and m by hand), the CN50 D3 default and its override, and the compression continuation.
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

#include <stdexcept>

namespace {
void check_row(const edem::pentalinear::params<double>& p, const double (&P)[5],
               const double (&D)[5]) {
  CHECK(p.p1 == doctest::Approx(P[0]));
  CHECK(p.p2 == doctest::Approx(P[1]));
  CHECK(p.p3 == doctest::Approx(P[2]));
  CHECK(p.p4 == doctest::Approx(P[3]));
  CHECK(p.p5 == doctest::Approx(P[4]));
  CHECK(p.d1 == doctest::Approx(D[0]));
  CHECK(p.d2 == doctest::Approx(D[1]));
  CHECK(p.d3 == doctest::Approx(D[2]));
  CHECK(p.d4 == doctest::Approx(D[3]));
  CHECK(p.d5 == doctest::Approx(D[4]));
}
}  // namespace

TEST_CASE_TEMPLATE("paper: CN50 (Table 1) in SI, D3 default and override", S, float, double) {
  const auto p = edem::paper::cn50<S>();
  CHECK(static_cast<double>(p.p1) == doctest::Approx(750.0));
  CHECK(static_cast<double>(p.p2) == doctest::Approx(1750.0));
  CHECK(static_cast<double>(p.p3) == doctest::Approx(1250.0));
  CHECK(static_cast<double>(p.d1) == doctest::Approx(0.0006));
  CHECK(static_cast<double>(p.d2) == doctest::Approx(0.015));
  CHECK(static_cast<double>(p.d3) == doctest::Approx(0.025));  // the documented assumption
  CHECK(edem::paper::cn50_d3_default_mm == 25.0);
  CHECK(static_cast<double>(edem::paper::cn50<S>(S(0.03)).d3) == doctest::Approx(0.03));
  CHECK_THROWS_WITH_AS(edem::paper::cn50<S>(S(0.015)), doctest::Contains("trilinear D3"),
                       std::invalid_argument);  // must lie past D2
}

TEST_CASE("paper: frame joints (Table 2) in SI") {
  check_row(edem::paper::s_hd20<double>(), {21.5e3, 41.4e3, 40.0e3, 12.0e3, 25.0e3},
            {5.19e-3, 25.0e-3, 40.0e-3, 2.0e-3, 16.0e-3});
  check_row(edem::paper::cpt<double>(), {8.16e3, 14.2e3, 10.0e3, 12.0e3, 25.0e3},
            {0.69e-3, 10.0e-3, 30.0e-3, 2.0e-3, 16.0e-3});
  check_row(edem::paper::c120<double>(), {3.2e3, 8.5e3, 6.0e3, 12.0e3, 25.0e3},
            {0.5e-3, 13.0e-3, 18.0e-3, 2.0e-3, 16.0e-3});
  CHECK(edem::paper::c120<double>().beyond_d5 == edem::continuation::hold);
  CHECK(edem::paper::cpt<double>(edem::continuation::extend).beyond_d5 ==
        edem::continuation::extend);
  CHECK_THROWS_WITH_AS(edem::paper::s_hd20<double>(edem::continuation::fracture),
                       doctest::Contains("beyond_d5"), std::invalid_argument);
  CHECK(edem::paper::table_kN<double>(1.25) == 1250.0);
  CHECK(edem::paper::table_mm<double>(15.0) == doctest::Approx(0.015));
}
