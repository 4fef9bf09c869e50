// SPDX-License-Identifier: MIT
// Trilinear law: every branch at hand-computed points (CN50, Table 1 with D3 = 25 mm),
// continuity at the breakpoints, exact fracture at D3, the antisymmetric negative side, and
// parameter validation.
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace {

template <class S>
edem::trilinear::params<S> cn50_si() {
  // written out by hand in SI (N, m), not through edem::paper
  return {S(0.6e-3), S(750), S(15e-3), S(1750), S(25e-3), S(1250)};
}

template <class S>
S eval(const edem::trilinear::params<S>& p, S d) {
  edem::trilinear::state<S> st{};
  const auto r = edem::trilinear::evaluate(p, st, d);
  REQUIRE_FALSE(r.broken);
  return r.force;
}

template <class S>
double tol(double magnitude) {
  return 8 * static_cast<double>(std::numeric_limits<S>::epsilon()) * magnitude;
}

}  // namespace

TEST_CASE_TEMPLATE("trilinear: each branch at hand-computed points (CN50)", S, float, double) {
  const auto p = cn50_si<S>();
  struct point {
    double d, P;
  };
  // P1 d / D1 on the first branch; P1 + (P2-P1)(d-D1)/(D2-D1) on the second;
  // P2 + (P3-P2)(d-D2)/(D3-D2) on the descending third.
  const point points[] = {
      {0.0, 0.0},
      {0.3e-3, 375.0},   // 750 * 0.3/0.6
      {0.6e-3, 750.0},   // D1
      {7.8e-3, 1250.0},  // 750 + 1000 * 7.2/14.4
      {10.0e-3, 750.0 + 1000.0 * 9.4 / 14.4},
      {15.0e-3, 1750.0},  // D2
      {20.0e-3, 1500.0},  // 1750 - 500 * 5/10
      {24.0e-3, 1300.0},  // 1750 - 500 * 9/10
  };
  for (const auto& pt : points) {
    CAPTURE(pt.d);
    const S f = eval(p, static_cast<S>(pt.d));
    CHECK(static_cast<double>(f) == doctest::Approx(pt.P).epsilon(1e-5));
  }
}

TEST_CASE_TEMPLATE("trilinear: continuous at D1 and D2 (left and right limits)", S, float, double) {
  const auto p = cn50_si<S>();
  const S inf = std::numeric_limits<S>::infinity();
  const S D[] = {p.d1, p.d2};
  const double P[] = {750.0, 1750.0};
  for (int k = 0; k < 2; ++k) {
    CAPTURE(k);
    const double left = static_cast<double>(eval(p, std::nextafter(D[k], S(0))));
    const double at = static_cast<double>(eval(p, D[k]));
    const double right = static_cast<double>(eval(p, std::nextafter(D[k], inf)));
    CHECK(at == doctest::Approx(P[k]).epsilon(1e-6));
    // one ulp of d moves P by at most k1 * ulp(D): the jump must be of that order only
    const double ulp = static_cast<double>(std::nextafter(D[k], inf) - D[k]);
    CHECK(std::abs(left - at) <= 1.25e6 * ulp * 2 + tol<S>(P[k]));
    CHECK(std::abs(right - at) <= 1.25e6 * ulp * 2 + tol<S>(P[k]));
  }
  // the value at D3 from the left: P3
  const double below = static_cast<double>(eval(p, std::nextafter(p.d3, S(0))));
  CHECK(below == doctest::Approx(1250.0).epsilon(1e-5));
}

TEST_CASE_TEMPLATE("trilinear: fracture exactly at D3, broken for good", S, float, double) {
  const auto p = cn50_si<S>();
  using law = edem::trilinear;
  {
    law::state<S> st{};
    const auto r = law::evaluate(p, st, std::nextafter(p.d3, S(0)));
    CHECK_FALSE(r.broken);
    CHECK(r.force > S(1249));
  }
  {
    law::state<S> st{};
    const auto r = law::evaluate(p, st, p.d3);  // at D3: broken
    CHECK(r.broken);
    CHECK(r.force == S(0));
    CHECK(law::energy(p, st, p.d3) == S(0));
    // reported again past D3 (the store keeps the first report; the law no broken flag)
    const auto again = law::evaluate(p, st, S(0.030));
    CHECK(again.broken);
    CHECK(again.force == S(0));
    CHECK(law::energy(p, st, S(0.030)) == S(0));
  }
  {
    law::state<S> st{};
    CHECK(law::evaluate(p, st, S(0.040)).broken);  // far past D3 at once
  }
}

TEST_CASE_TEMPLATE("trilinear: antisymmetric for negative d (axial use)", S, float, double) {
  const auto p = cn50_si<S>();
  for (const double d : {0.3e-3, 0.6e-3, 7.8e-3, 15e-3, 20e-3, 24.9e-3}) {
    CAPTURE(d);
    const S x = static_cast<S>(d);
    CHECK(eval(p, -x) == -eval(p, x));
    CHECK(edem::trilinear::envelope_energy(p, -x) == edem::trilinear::envelope_energy(p, x));
  }
  edem::trilinear::state<S> st{};
  CHECK_FALSE(edem::trilinear::evaluate(p, st, -std::nextafter(p.d3, S(0))).broken);
  CHECK(edem::trilinear::evaluate(p, st, -p.d3).broken);  // |d| >= D3 breaks in compression too
}

TEST_CASE_TEMPLATE("trilinear: energy in closed form, stiffness bounds", S, float, double) {
  const auto p = cn50_si<S>();
  using law = edem::trilinear;
  const law::state<S> st{};
  // E(D1) = P1 D1 / 2; E(D2) = E(D1) + (P1 + P2)(D2 - D1)/2; E(20 mm) adds (P2 + P(20))/2 * 5 mm
  const double e1 = 750.0 * 0.6e-3 / 2;
  const double e2 = e1 + (750.0 + 1750.0) / 2 * 14.4e-3;
  const double e20 = e2 + (1750.0 + 1500.0) / 2 * 5e-3;
  CHECK(static_cast<double>(law::energy(p, st, p.d1)) == doctest::Approx(e1).epsilon(1e-5));
  CHECK(static_cast<double>(law::energy(p, st, p.d2)) == doctest::Approx(e2).epsilon(1e-5));
  CHECK(static_cast<double>(law::energy(p, st, S(0.020))) == doctest::Approx(e20).epsilon(1e-5));
  CHECK(law::energy(p, st, S(0)) == S(0));
  CHECK(law::energy(p, st, p.d3) == S(0));  // a monotonic path to D3 breaks it
  CHECK(static_cast<double>(law::initial_stiffness(p)) == doctest::Approx(1.25e6).epsilon(1e-6));
  CHECK(static_cast<double>(law::max_stiffness(p)) == doctest::Approx(1.25e6).epsilon(1e-6));
  // a steep descending branch dominates the stable-step bound
  auto steep = p;
  steep.p3 = S(50);
  steep.d3 = S(15.1e-3);  // slope (50 - 1750) / 0.1 mm = -1.7e7 N/m
  CHECK(static_cast<double>(law::max_stiffness(steep)) == doctest::Approx(1.7e7).epsilon(1e-4));
}

TEST_CASE("trilinear: bad parameters throw, naming the parameter") {
  using P = edem::trilinear::params<double>;
  const P good{0.6e-3, 750, 15e-3, 1750, 25e-3, 1250};
  CHECK_NOTHROW(edem::trilinear::validate(good));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct bad_case {
    P p;
    const char* names;
  };
  const bad_case cases[] = {
      {{0.0, 750, 15e-3, 1750, 25e-3, 1250}, "trilinear D1"},
      {{-1e-3, 750, 15e-3, 1750, 25e-3, 1250}, "trilinear D1"},
      {{nan, 750, 15e-3, 1750, 25e-3, 1250}, "trilinear D1"},
      {{0.6e-3, 0.0, 15e-3, 1750, 25e-3, 1250}, "trilinear P1"},
      {{0.6e-3, -750, 15e-3, 1750, 25e-3, 1250}, "trilinear P1"},
      {{0.6e-3, inf, 15e-3, 1750, 25e-3, 1250}, "trilinear P1"},
      {{0.6e-3, 750, 0.6e-3, 1750, 25e-3, 1250}, "trilinear D2"},  // D2 == D1
      {{0.6e-3, 750, 0.5e-3, 1750, 25e-3, 1250}, "trilinear D2"},
      {{0.6e-3, 750, nan, 1750, 25e-3, 1250}, "trilinear D2"},
      {{0.6e-3, 750, 15e-3, 700, 25e-3, 1250}, "trilinear P2"},  // 2nd branch descends
      {{0.6e-3, 750, 15e-3, 0.0, 25e-3, 1250}, "trilinear P2"},
      {{0.6e-3, 750, 15e-3, 1750, 15e-3, 1250}, "trilinear D3"},  // D3 == D2
      {{0.6e-3, 750, 15e-3, 1750, inf, 1250}, "trilinear D3"},
      {{0.6e-3, 750, 15e-3, 1750, 25e-3, 0.0}, "trilinear P3"},
      {{0.6e-3, 750, 15e-3, 1750, 25e-3, nan}, "trilinear P3"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.names);
    CHECK_THROWS_WITH_AS(edem::trilinear::validate(c.p), doctest::Contains(c.names),
                         std::invalid_argument);
  }
  // P2 == P1 (a plateau) and P3 > P2 (no softening) are allowed
  CHECK_NOTHROW(edem::trilinear::validate(P{0.6e-3, 750, 15e-3, 750, 25e-3, 1250}));
  CHECK_NOTHROW(edem::trilinear::validate(P{0.6e-3, 750, 15e-3, 1750, 25e-3, 1800}));
}
