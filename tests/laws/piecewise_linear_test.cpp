// SPDX-License-Identifier: MIT
// Generic piecewise-linear law: branches (incl. a descending middle segment), the three
// continuations past the last point, closed-form energy, agreement with the trilinear law on
// the same points, capacity limits and validation.
#include <edem/laws/piecewise_linear.hpp>
#include <edem/laws/trilinear.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace {

using env = edem::piecewise_linear_envelope;
using law = edem::piecewise_linear;

// points (mm, N): (1, 100), (3, 200), (4, 150) descending, (6, 250)
template <class S>
law::params<S> four_points(edem::continuation past) {
  return env::from_points<S>(
      {{S(1e-3), S(100)}, {S(3e-3), S(200)}, {S(4e-3), S(150)}, {S(6e-3), S(250)}}, past);
}

template <class S>
double force(const law::params<S>& p, double d) {
  law::state<S> st{};
  const auto r = law::evaluate(p, st, static_cast<S>(d));
  REQUIRE_FALSE(r.broken);
  return static_cast<double>(r.force);
}

}  // namespace

TEST_CASE("piecewise_linear: params are trivially copyable, fixed capacity 8") {
  static_assert(std::is_trivially_copyable_v<law::params<double>>);
  static_assert(std::is_trivially_copyable_v<law::state<double>>);
  static_assert(env::capacity == 8);
  static_assert(edem::LawWithEnergy<law, float> && edem::LawWithEnergy<law, double>);
}

TEST_CASE_TEMPLATE("piecewise_linear: every segment and continuation", S, float, double) {
  const auto hold = four_points<S>(edem::continuation::hold);
  const auto ext = four_points<S>(edem::continuation::extend);
  const auto frac = four_points<S>(edem::continuation::fracture);
  for (const auto* p : {&hold, &ext, &frac}) {
    CHECK(force(*p, 0.0) == 0.0);
    CHECK(force(*p, 0.5e-3) == doctest::Approx(50.0).epsilon(1e-5));  // 100 * 0.5
    CHECK(force(*p, 1e-3) == doctest::Approx(100.0).epsilon(1e-5));
    CHECK(force(*p, 2e-3) == doctest::Approx(150.0).epsilon(1e-5));      // 100 + 100 * 1/2
    CHECK(force(*p, 3.5e-3) == doctest::Approx(175.0).epsilon(1e-5));    // descending: 200 - 25
    CHECK(force(*p, 5e-3) == doctest::Approx(200.0).epsilon(1e-5));      // 150 + 100 * 1/2
    CHECK(force(*p, -3.5e-3) == doctest::Approx(-175.0).epsilon(1e-5));  // antisymmetric
  }
  CHECK(force(hold, 8e-3) == doctest::Approx(250.0).epsilon(1e-5));
  CHECK(force(ext, 8e-3) == doctest::Approx(350.0).epsilon(1e-5));  // slope 100 N / 2 mm
  CHECK(force(frac, std::nextafter(frac.d[3], S(0))) == doctest::Approx(250.0).epsilon(1e-5));
  law::state<S> st{};
  CHECK(law::evaluate(frac, st, frac.d[3]).broken);
  // past D_n too, with zero force (the store keeps the spring broken from the first report;
  // the law keeps no broken flag)
  const auto past = law::evaluate(frac, st, S(2) * frac.d[3]);
  CHECK(past.broken);
  CHECK(past.force == S(0));
  law::state<S> st2{};
  CHECK(law::evaluate(frac, st2, -frac.d[3]).broken);
  law::state<S> st3{};
  CHECK_FALSE(law::evaluate(hold, st3, S(1)).broken);  // hold and extend never break
  CHECK_FALSE(law::evaluate(ext, st3, S(-1)).broken);
}

TEST_CASE_TEMPLATE("piecewise_linear: exact values at the points, continuity", S, float, double) {
  const auto p = four_points<S>(edem::continuation::hold);
  const S inf = std::numeric_limits<S>::infinity();
  const double P[] = {100, 200, 150, 250};
  for (std::size_t k = 0; k < 4; ++k) {
    CAPTURE(k);
    CHECK(force(p, p.d[k]) == P[k]);  // the interpolation returns P_k exactly at D_k
    const double ulp = static_cast<double>(std::nextafter(p.d[k], inf) - p.d[k]);
    CHECK(std::abs(force(p, std::nextafter(p.d[k], S(0))) - P[k]) <= 1e5 * ulp * 2 + 1e-4);
    CHECK(std::abs(force(p, std::nextafter(p.d[k], inf)) - P[k]) <= 1e5 * ulp * 2 + 1e-4);
  }
}

TEST_CASE_TEMPLATE("piecewise_linear: energy in closed form", S, float, double) {
  const auto hold = four_points<S>(edem::continuation::hold);
  const auto ext = four_points<S>(edem::continuation::extend);
  const law::state<S> st{};
  auto E = [&](const law::params<S>& p, double d) {
    return static_cast<double>(law::energy(p, st, static_cast<S>(d)));
  };
  // trapezoids: 0.05, +0.3, +0.175, +0.4 J
  CHECK(E(hold, 1e-3) == doctest::Approx(0.05).epsilon(1e-5));
  CHECK(E(hold, 3e-3) == doctest::Approx(0.35).epsilon(1e-5));
  CHECK(E(hold, 3.5e-3) == doctest::Approx(0.35 + (200.0 + 175.0) / 2 * 0.5e-3).epsilon(1e-5));
  CHECK(E(hold, 4e-3) == doctest::Approx(0.525).epsilon(1e-5));
  CHECK(E(hold, 6e-3) == doctest::Approx(0.925).epsilon(1e-5));
  CHECK(E(hold, 8e-3) == doctest::Approx(1.425).epsilon(1e-5));
  CHECK(E(ext, 8e-3) == doctest::Approx(1.525).epsilon(1e-5));
  CHECK(E(hold, -6e-3) == doctest::Approx(0.925).epsilon(1e-5));
  CHECK(static_cast<double>(law::max_stiffness(hold)) == doctest::Approx(1e5).epsilon(1e-6));
  CHECK(static_cast<double>(law::initial_stiffness(hold)) == doctest::Approx(1e5).epsilon(1e-6));
}

TEST_CASE("piecewise_linear: agrees with trilinear on the same points") {
  const edem::trilinear::params<double> t{0.6e-3, 750, 15e-3, 1750, 25e-3, 1250};
  const auto p = env::from_points<double>({{0.6e-3, 750}, {15e-3, 1750}, {25e-3, 1250}});
  for (double d = -0.0249; d < 0.0249; d += 1.3e-4) {
    edem::trilinear::state<double> a{};
    law::state<double> b{};
    CHECK(edem::trilinear::evaluate(t, a, d).force ==
          doctest::Approx(law::evaluate(p, b, d).force).epsilon(1e-12));
    CHECK(edem::trilinear::energy(t, a, d) == doctest::Approx(law::energy(p, b, d)).epsilon(1e-12));
  }
}

TEST_CASE("piecewise_linear: one point and eight points") {
  const auto one = env::from_points<double>({{1e-3, 100}}, edem::continuation::extend);
  CHECK(force(one, 5e-3) == doctest::Approx(500.0));  // a linear law
  const auto one_hold = env::from_points<double>({{1e-3, 100}}, edem::continuation::hold);
  CHECK(force(one_hold, 5e-3) == doctest::Approx(100.0));  // elastic-perfectly plastic envelope
  const auto eight = env::from_points<double>({{1e-3, 10},
                                               {2e-3, 20},
                                               {3e-3, 25},
                                               {4e-3, 30},
                                               {5e-3, 32},
                                               {6e-3, 30},
                                               {7e-3, 20},
                                               {8e-3, 10}});
  CHECK_NOTHROW(law::validate(eight));
  CHECK(force(eight, 7.5e-3) == doctest::Approx(15.0));
  law::state<double> st{};
  CHECK(law::evaluate(eight, st, 8e-3).broken);
}

TEST_CASE("piecewise_linear: bad parameters throw, naming the parameter") {
  using P = law::params<double>;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(law::validate(P{}), doctest::Contains("piecewise_linear number of points"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(env::from_points<double>({{1e-3, 1},
                                                 {2e-3, 1},
                                                 {3e-3, 1},
                                                 {4e-3, 1},
                                                 {5e-3, 1},
                                                 {6e-3, 1},
                                                 {7e-3, 1},
                                                 {8e-3, 1},
                                                 {9e-3, 1}}),
                       doctest::Contains("number of points"), std::invalid_argument);
  struct bad_case {
    P p;
    const char* names;
  };
  const bad_case cases[] = {
      {env::from_points<double>({{0.0, 100}, {2e-3, 200}}), "piecewise_linear D1"},
      {env::from_points<double>({{nan, 100}, {2e-3, 200}}), "piecewise_linear D1"},
      {env::from_points<double>({{1e-3, 100}, {1e-3, 200}}), "piecewise_linear D2"},
      {env::from_points<double>({{1e-3, 100}, {2e-3, 200}, {1.5e-3, 300}}), "piecewise_linear D3"},
      {env::from_points<double>({{1e-3, 0.0}, {2e-3, 200}}), "piecewise_linear P1"},
      {env::from_points<double>({{1e-3, 100}, {2e-3, -5}}), "piecewise_linear P2"},
      {env::from_points<double>({{1e-3, 100}, {2e-3, nan}}), "piecewise_linear P2"},
      // a descending segment may not be extended past the last point
      {env::from_points<double>({{1e-3, 100}, {2e-3, 50}}, edem::continuation::extend),
       "piecewise_linear P2"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.names);
    CHECK_THROWS_WITH_AS(law::validate(c.p), doctest::Contains(c.names), std::invalid_argument);
  }
  P too_many = env::from_points<double>({{1e-3, 100}});
  too_many.n = 9;
  CHECK_THROWS_WITH_AS(law::validate(too_many), doctest::Contains("number of points"),
                       std::invalid_argument);
  // descending segments are fine with hold and fracture
  CHECK_NOTHROW(law::validate(env::from_points<double>({{1e-3, 100}, {2e-3, 50}})));
  CHECK_NOTHROW(
      law::validate(env::from_points<double>({{1e-3, 100}, {2e-3, 50}}, edem::continuation::hold)));
}
