// SPDX-License-Identifier: MIT
// The bearing law (laws/bearing.hpp), tension_only<Law> (laws/tension_only.hpp) and the end
// bearing derived from timber values (params/timber.hpp), against hand-computed values.
#include "law_test_support.hpp"

#include <edem/laws/bearing.hpp>
#include <edem/laws/hysteresis.hpp>
#include <edem/laws/linear.hpp>
#include <edem/laws/tension_only.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>
#include <edem/params/timber.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using edem::bearing;

/// Table 2's compression side as a bearing (12 kN at 2 mm, 25 kN at 16 mm).
bearing::params<double> table2(edem::continuation past = edem::continuation::hold) {
  return edem::paper::compression_side(edem::paper::c120<double>(past));
}

double force(const bearing::params<double>& p, bearing::state<double>& st, double d) {
  return bearing::evaluate(p, st, d).force;
}

}  // namespace

TEST_CASE("bearing: no force in tension or at rest") {
  const auto p = table2();
  bearing::state<double> st;
  CHECK(force(p, st, 0.0) == 0.0);
  CHECK(force(p, st, 1e-3) == 0.0);
  CHECK(force(p, st, 0.5) == 0.0);
  CHECK(st.set == 0.0);
  CHECK_FALSE(bearing::evaluate(p, st, -0.1).broken);  // never breaks
}

TEST_CASE("bearing: first loading follows Table 2's compression side (hand reference)") {
  for (const bool extend : {false, true}) {
    const auto p = table2(extend ? edem::continuation::extend : edem::continuation::hold);
    bearing::state<double> st;
    for (double mm = 0; mm <= 30.0; mm += 0.25) {
      CAPTURE(mm);
      // law_test::c120_kN is written from the table in kN and mm: no shared code
      const double expected = law_test::c120_kN(-mm, extend) * 1e3;
      CHECK(force(p, st, -mm * 1e-3) == doctest::Approx(expected).epsilon(1e-12).scale(1.0));
    }
  }
}

TEST_CASE("bearing: unloading leaves a permanent set, reloading returns along k (hand values)") {
  const auto p = table2();
  bearing::state<double> st;
  const double k = 12e3 / 2e-3;  // N/m
  for (double mm = 0; mm <= 10.0; mm += 0.5) force(p, st, -mm * 1e-3);
  // pressed to 10 mm: envelope 12 + 13 (10 - 2) / 14 kN, set = -10 mm + B / k
  const double B10 = (12.0 + 13.0 * 8.0 / 14.0) * 1e3;
  CHECK(force(p, st, -10e-3) == doctest::Approx(-B10).epsilon(1e-12));
  const double set = -10e-3 + B10 / k;
  CHECK(st.set == doctest::Approx(set).epsilon(1e-12));
  // unloading along k from the dent
  CHECK(force(p, st, -8e-3) == doctest::Approx(k * (-8e-3 - set)).epsilon(1e-12));
  // the end has lifted off its dent: no contact above the set, whatever it did before
  CHECK(force(p, st, set + 1e-4) == 0.0);
  CHECK(force(p, st, 5e-3) == 0.0);
  CHECK(st.set == doctest::Approx(set).epsilon(1e-12));
  // pressed again: elastic up to the old point, then the envelope again
  CHECK(force(p, st, -9e-3) == doctest::Approx(k * (-9e-3 - set)).epsilon(1e-12));
  CHECK(force(p, st, -10e-3) == doctest::Approx(-B10).epsilon(1e-9));
  const double B12 = (12.0 + 13.0 * 10.0 / 14.0) * 1e3;
  CHECK(force(p, st, -12e-3) == doctest::Approx(-B12).epsilon(1e-12));
  CHECK(st.set < set);  // pressed deeper: a deeper dent
}

TEST_CASE("bearing: parameters that the law cannot honour are refused") {
  auto p = table2();
  p.p2 = 0.5 * p.p1;  // descending
  CHECK_THROWS_AS(bearing::validate(p), std::invalid_argument);
  p = table2();
  p.d2 = p.d1;
  CHECK_THROWS_AS(bearing::validate(p), std::invalid_argument);
  p = table2();
  p.p2 = p.p1 + 2.0 * (p.p1 / p.d1) * (p.d2 - p.d1);  // second slope above the initial one
  CHECK_THROWS_AS(bearing::validate(p), std::invalid_argument);
  p = table2();
  p.past = edem::continuation::fracture;
  CHECK_THROWS_AS(bearing::validate(p), std::invalid_argument);
  p = table2();
  p.d1 = -1e-3;
  CHECK_THROWS_AS(bearing::validate(p), std::invalid_argument);
}

TEST_CASE("end bearing from timber values: EN 338 C24 and EN 1995-1-1 6.1.5 by hand") {
  const edem::timber::end_bearing_spec s;  // 100 x 100 mm end on a 100 mm deep C24 member
  const auto p = edem::timber::end_bearing(s);
  // k = E90 b l / h = 370 MPa * 0.1 * 0.1 / 0.1 = 37 MN/m
  CHECK(bearing::initial_stiffness(p) == doctest::Approx(3.7e7).epsilon(1e-12));
  // F_y = kc90 fc90 b (l + 30 mm) = 1.25 * 2.5 MPa * 0.1 * 0.13 = 40.625 kN
  CHECK(p.p1 == doctest::Approx(40625.0).epsilon(1e-12));
  // past F_y the slope is a tenth of k
  bearing::state<double> st;
  const double dy = 40625.0 / 3.7e7;
  CHECK(force(p, st, -(dy + 5e-3)) == doctest::Approx(-(40625.0 + 3.7e6 * 5e-3)).epsilon(1e-12));
  edem::timber::end_bearing_spec two = s;
  two.continuing_sides = 2;
  CHECK(edem::timber::end_bearing(two).p1 ==
        doctest::Approx(1.25 * 2.5e6 * 0.1 * 0.16).epsilon(1e-12));
  edem::timber::end_bearing_spec bad = s;
  bad.continuing_sides = 3;
  CHECK_THROWS_AS(edem::timber::end_bearing(bad), std::invalid_argument);
  bad = s;
  bad.e90 = 0;
  CHECK_THROWS_AS(edem::timber::end_bearing(bad), std::invalid_argument);
}

TEST_CASE("tension_only: the wrapped law in tension, nothing in compression") {
  using rod = edem::tension_only<edem::linear>;
  rod::state<double> st;
  const rod::params<double> k{2e7};
  CHECK(rod::evaluate(k, st, 1e-3).force == doctest::Approx(2e4));
  CHECK(rod::evaluate(k, st, -1e-3).force == 0.0);
  CHECK(rod::evaluate(k, st, 0.0).force == 0.0);
  static_assert(!rod::can_break);

  using clamp = edem::tension_only<edem::trilinear>;
  static_assert(clamp::can_break);
  const auto c = edem::paper::tension_side(edem::paper::c120<double>());
  clamp::state<double> cs;
  for (double mm = -20.0; mm < 18.0; mm += 0.25) {
    CAPTURE(mm);
    const double expected = mm > 0 ? law_test::c120_kN(mm) * 1e3 : 0.0;
    const auto r = clamp::evaluate(c, cs, mm * 1e-3);
    CHECK_FALSE(r.broken);
    CHECK(r.force == doctest::Approx(expected).epsilon(1e-12).scale(1.0));
  }
  // fracture at D3 = 18 mm in tension; a push of any size never breaks it
  clamp::state<double> fresh;
  CHECK_FALSE(clamp::evaluate(c, fresh, -0.5).broken);
  CHECK(clamp::evaluate(c, fresh, 18e-3).broken);
}

TEST_CASE("tension_only: energy derivative is the force on both sides") {
  using clamp = edem::tension_only<edem::trilinear>;
  const auto c = edem::paper::tension_side(edem::paper::c120<double>());
  const clamp::state<double> virgin{};
  for (const double d : {-5e-3, -0.3e-3, 0.2e-3, 4e-3, 15e-3}) {
    CAPTURE(d);
    const double h = 1e-6;
    const double fd = (clamp::energy(c, virgin, d + h) - clamp::energy(c, virgin, d - h)) / (2 * h);
    clamp::state<double> st;
    CHECK(fd == doctest::Approx(clamp::evaluate(c, st, d).force).epsilon(1e-6).scale(1e-3));
  }
}

TEST_CASE("tension_only: a hysteretic law that would push back is cut at zero") {
  using clamp = edem::tension_only<edem::trilinear_with<edem::slip_pinching>>;
  const auto c = edem::paper::tension_side(edem::paper::c120<double>());
  clamp::state<double> st;
  // a plastic excursion to 5 mm, then back to 0 and into compression
  for (double mm = 0; mm <= 5.0; mm += 0.1) clamp::evaluate(c, st, mm * 1e-3);
  for (double mm = 5.0; mm >= -3.0; mm -= 0.1) {
    CAPTURE(mm);
    CHECK(clamp::evaluate(c, st, mm * 1e-3).force >= 0.0);
  }
  // pulled again past the old excursion: back on the envelope
  for (double mm = -3.0; mm <= 6.0; mm += 0.1) clamp::evaluate(c, st, mm * 1e-3);
  CHECK(clamp::evaluate(c, st, 6e-3).force ==
        doctest::Approx(law_test::c120_kN(6.0) * 1e3).epsilon(1e-9));
}
