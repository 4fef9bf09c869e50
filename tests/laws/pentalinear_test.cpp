// SPDX-License-Identifier: MIT
// Pentalinear law (C120 clamp, Table 2): tension branches and fracture at D3, compression
// (embedment) branches with both continuations past D5, continuity, energy, validation.
#include <edem/laws/pentalinear.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace {

template <class S>
edem::pentalinear::params<S> c120_si(edem::continuation past = edem::continuation::hold) {
  // Table 2 row C120 written out in SI by hand
  return {S(0.5e-3), S(3200),  S(13e-3), S(8500),  S(18e-3), S(6000),
          S(2e-3),   S(12000), S(16e-3), S(25000), past};
}

// d is exact in S when it came from S (float -> double -> float is exact)
template <class S>
double force(const edem::pentalinear::params<S>& p, double d) {
  edem::pentalinear::state<S> st{};
  const auto r = edem::pentalinear::evaluate(p, st, static_cast<S>(d));
  REQUIRE_FALSE(r.broken);
  return static_cast<double>(r.force);
}

}  // namespace

TEST_CASE_TEMPLATE("pentalinear: tension branches (C120)", S, float, double) {
  const auto p = c120_si<S>();
  CHECK(force(p, 0.0) == 0.0);
  CHECK(force(p, 0.25e-3) == doctest::Approx(1600.0).epsilon(1e-5));  // 3200 * 0.25/0.5
  CHECK(force(p, 0.5e-3) == doctest::Approx(3200.0).epsilon(1e-5));   // D1
  CHECK(force(p, 6.75e-3) == doctest::Approx(5850.0).epsilon(1e-5));  // 3200 + 5300 * 6.25/12.5
  CHECK(force(p, 13e-3) == doctest::Approx(8500.0).epsilon(1e-5));    // D2
  CHECK(force(p, 15.5e-3) == doctest::Approx(7250.0).epsilon(1e-5));  // 8500 - 2500 * 2.5/5
  CHECK(force(p, std::nextafter(p.d3, S(0))) == doctest::Approx(6000.0).epsilon(1e-5));
}

TEST_CASE_TEMPLATE("pentalinear: fracture at D3 in tension only", S, float, double) {
  const auto p = c120_si<S>();
  using law = edem::pentalinear;
  law::state<S> st{};
  CHECK_FALSE(law::evaluate(p, st, std::nextafter(p.d3, S(0))).broken);
  const auto r = law::evaluate(p, st, p.d3);
  CHECK(r.broken);
  CHECK(r.force == S(0));
  // past D3 too (the store records the first report; the law keeps no broken flag)
  const auto again = law::evaluate(p, st, S(2) * p.d3);
  CHECK(again.broken);
  CHECK(again.force == S(0));
  // compression never breaks, however far
  for (const auto past : {edem::continuation::hold, edem::continuation::extend}) {
    const auto q = c120_si<S>(past);
    law::state<S> c{};
    for (const S d : {S(-0.018), S(-0.1), S(-1.0)}) CHECK_FALSE(law::evaluate(q, c, d).broken);
    CHECK(law::evaluate(q, c, S(-1.0)).force < S(0));
  }
}

TEST_CASE_TEMPLATE("pentalinear: compression branches and both continuations", S, float, double) {
  const auto hold = c120_si<S>(edem::continuation::hold);
  const auto ext = c120_si<S>(edem::continuation::extend);
  for (const auto* p : {&hold, &ext}) {
    CHECK(force(*p, -1e-3) == doctest::Approx(-6000.0).epsilon(1e-5));    // -12000 * 1/2
    CHECK(force(*p, -2e-3) == doctest::Approx(-12000.0).epsilon(1e-5));   // D4
    CHECK(force(*p, -9e-3) == doctest::Approx(-18500.0).epsilon(1e-5));   // 12000 + 13000 * 7/14
    CHECK(force(*p, -16e-3) == doctest::Approx(-25000.0).epsilon(1e-5));  // D5
  }
  // hold: P5 from D5 on
  CHECK(force(hold, -20e-3) == doctest::Approx(-25000.0).epsilon(1e-5));
  CHECK(force(hold, -100e-3) == doctest::Approx(-25000.0).epsilon(1e-5));
  // extend: the last slope 13000 N / 14 mm continues
  CHECK(force(ext, -30e-3) == doctest::Approx(-(25000.0 + 13000.0)).epsilon(1e-5));  // 14 mm more
  CHECK(force(ext, -100e-3) == doctest::Approx(-(25000.0 + 13000.0 / 14.0 * 84.0)).epsilon(1e-5));
}

TEST_CASE_TEMPLATE("pentalinear: continuity at every breakpoint", S, float, double) {
  const S inf = std::numeric_limits<S>::infinity();
  for (const auto past : {edem::continuation::hold, edem::continuation::extend}) {
    const auto p = c120_si<S>(past);
    struct bp {
      S d;
      double P;
    };
    const bp points[] = {{p.d1, 3200}, {p.d2, 8500}, {S(0), 0}, {-p.d4, -12000}, {-p.d5, -25000}};
    for (const auto& b : points) {
      CAPTURE(static_cast<double>(b.d));
      const double left = force(p, std::nextafter(b.d, -inf));
      const double right = force(p, std::nextafter(b.d, inf));
      const double at = force(p, b.d);
      CHECK(at == doctest::Approx(b.P).epsilon(1e-6));
      // one ulp of d changes P by at most max slope 6.4e6 N/m times the ulp
      const double ulp = std::abs(static_cast<double>(std::nextafter(b.d, inf) - b.d)) + 1e-300;
      CHECK(std::abs(left - at) <= 6.4e6 * ulp * 4 + 1e-6 * std::abs(b.P));
      CHECK(std::abs(right - at) <= 6.4e6 * ulp * 4 + 1e-6 * std::abs(b.P));
    }
  }
}

TEST_CASE_TEMPLATE("pentalinear: energy and stiffness", S, float, double) {
  using law = edem::pentalinear;
  const auto hold = c120_si<S>(edem::continuation::hold);
  const auto ext = c120_si<S>(edem::continuation::extend);
  const law::state<S> st{};
  const double e4 = 12000.0 * 2e-3 / 2;                    // 12 J
  const double e5 = e4 + (12000.0 + 25000.0) / 2 * 14e-3;  // 271 J
  const double e1 = 3200.0 * 0.5e-3 / 2;                   // 0.8 J
  const double e2 = e1 + (3200.0 + 8500.0) / 2 * 12.5e-3;  // 73.925 J
  auto E = [&](const law::params<S>& p, double d) {
    return static_cast<double>(law::energy(p, st, static_cast<S>(d)));
  };
  CHECK(E(hold, -2e-3) == doctest::Approx(e4).epsilon(1e-5));
  CHECK(E(hold, -16e-3) == doctest::Approx(e5).epsilon(1e-5));
  CHECK(E(hold, -20e-3) == doctest::Approx(e5 + 25000.0 * 4e-3).epsilon(1e-5));
  CHECK(E(ext, -20e-3) ==
        doctest::Approx(e5 + (25000.0 + 25000.0 + 13000.0 / 14.0 * 4.0) / 2 * 4e-3).epsilon(1e-5));
  CHECK(E(hold, 0.5e-3) == doctest::Approx(e1).epsilon(1e-5));
  CHECK(E(hold, 13e-3) == doctest::Approx(e2).epsilon(1e-5));
  CHECK(E(hold, 18e-3) == 0.0);  // broken
  CHECK(static_cast<double>(law::initial_stiffness(hold)) ==
        doctest::Approx(6.4e6).epsilon(1e-6));  // max(P1/D1, P4/D4) = max(6.4e6, 6e6)
  CHECK(static_cast<double>(law::max_stiffness(hold)) == doctest::Approx(6.4e6).epsilon(1e-6));
}

TEST_CASE("pentalinear: bad parameters throw, naming the parameter") {
  using P = edem::pentalinear::params<double>;
  const P good{
      0.5e-3, 3200, 13e-3, 8500, 18e-3, 6000, 2e-3, 12000, 16e-3, 25000, edem::continuation::hold};
  CHECK_NOTHROW(edem::pentalinear::validate(good));
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  struct bad_case {
    P p;
    const char* names;
  };
  auto with = [&](auto f) {
    P p = good;
    f(p);
    return p;
  };
  const bad_case cases[] = {
      {with([](P& p) { p.d1 = 0; }), "pentalinear tension D1"},
      {with([](P& p) { p.p1 = -1; }), "pentalinear tension P1"},
      {with([](P& p) { p.d2 = 0.4e-3; }), "pentalinear tension D2"},
      {with([](P& p) { p.p2 = 3000; }), "pentalinear tension P2"},
      {with([](P& p) { p.d3 = 13e-3; }), "pentalinear tension D3"},
      {with([](P& p) { p.p3 = nan; }), "pentalinear tension P3"},
      {with([](P& p) { p.d4 = 0; }), "pentalinear compression D4"},
      {with([](P& p) { p.d4 = nan; }), "pentalinear compression D4"},
      {with([](P& p) { p.p4 = 0; }), "pentalinear compression P4"},
      {with([](P& p) { p.d5 = 2e-3; }), "pentalinear compression D5"},
      {with([](P& p) { p.p5 = 11000; }), "pentalinear compression P5"},  // would descend
      {with([](P& p) { p.p5 = nan; }), "pentalinear compression P5"},
      {with([](P& p) { p.beyond_d5 = edem::continuation::fracture; }), "pentalinear beyond_d5"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.names);
    CHECK_THROWS_WITH_AS(edem::pentalinear::validate(c.p), doctest::Contains(c.names),
                         std::invalid_argument);
  }
}
