// SPDX-License-Identifier: MIT
// Hysteresis rules on one spring under cyclic displacement histories: the loops the rules
// define (turning points and branch values computed by hand from the tables, in kN and mm),
// dissipated energy per cycle (integral of P dd around the loop) equal to the area of the
// hand-built loop polygon and positive, reversal on the descending branch, fracture at D3
// and no force after it.
#include "law_test_support.hpp"

#include <edem/laws/pentalinear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using law_test::c120_kN;
using law_test::cn50_kN;
using law_test::find;

/// Evaluates law L along a path given in mm; returns P in kN per sample, 0 from the first
/// fracture report on (as the spring store does: it evaluates a broken spring no more).
template <class L, class S>
std::vector<double> run(const typename L::template params<S>& p, const std::vector<double>& mm,
                        std::size_t* broke_at = nullptr) {
  typename L::template state<S> st{};
  std::vector<double> out;
  bool broken = false;
  for (std::size_t i = 0; i < mm.size(); ++i) {
    if (broken) {
      out.push_back(0.0);
      continue;
    }
    const auto r = L::evaluate(p, st, static_cast<S>(mm[i] * 1e-3));
    broken = r.broken;
    if (r.broken && broke_at) *broke_at = i;
    out.push_back(static_cast<double>(r.force) * 1e-3);
  }
  return out;
}

template <class S>
doctest::Approx kN(double v) {
  return doctest::Approx(v).epsilon(std::is_same_v<S, float> ? 2e-4 : 1e-9).scale(1e-3);
}

}  // namespace

TEST_CASE_TEMPLATE("slip_pinching: loops of a signed nail joint (CN50)", S, float, double) {
  using L = edem::trilinear_with<edem::slip_pinching>;
  const auto p = edem::paper::cn50<S>();
  const double k0 = 0.75 / 0.6;  // kN/mm
  // 0 -> 10 -> -5 -> 10 -> -5 -> 10 -> 20 (descending) -> -12 -> 26 (fracture at 25) -> 10
  const auto d = law_test::path({0, 10, -5, 10, -5, 10, 20, -12, 26, 10}, 0.01);
  std::size_t broke = 0;
  const auto P = run<L, S>(p, d, &broke);
  auto at = [&](double x, std::size_t from) {
    const std::size_t i = find(d, x, from);
    REQUIRE(i < d.size());
    return i;
  };
  // turning points and zero-force points, by hand
  const double A = cn50_kN(10), B5 = cn50_kN(5), P20 = cn50_kN(20), P12 = cn50_kN(12);
  const double g1 = 10 - A / k0;    // unloading from (10, A) reaches zero force
  const double g2 = -5 + B5 / k0;   // unloading from (-5, -B5)
  const double g3 = 20 - P20 / k0;  // unloading from the descending branch at 20 mm
  const double g4 = -12 + P12 / k0;
  CHECK(g1 == doctest::Approx(10 - 1.4027777777777777 / 1.25));
  CHECK(g3 == doctest::Approx(18.8));

  std::size_t i = at(10, 0);  // first loading: on the envelope
  CHECK(P[at(5, 0)] == kN<S>(cn50_kN(5)));
  CHECK(P[i] == kN<S>(A));
  CHECK(P[at(9.5, i)] == kN<S>(k0 * (9.5 - g1)));  // unloading with the initial stiffness
  CHECK(P[at(5, i)] == kN<S>(0));                  // gap, other side virgin: zero force
  CHECK(P[at(0, i)] == kN<S>(0));
  CHECK(P[at(-3, i)] == kN<S>(-cn50_kN(3)));  // virgin negative side: envelope
  i = at(-5, i);
  CHECK(P[i] == kN<S>(-B5));
  CHECK(P[at(-4.5, i)] == kN<S>(k0 * (-4.5 - g2)));  // unloading
  // reloading from (g2, 0) towards the largest excursion (10, A)
  CHECK(P[at(0, i)] == kN<S>(A * (0 - g2) / (10 - g2)));
  CHECK(P[at(5, i)] == kN<S>(A * (5 - g2) / (10 - g2)));
  const std::size_t c2 = at(10, i);  // second arrival at 10: start of the stable cycle
  CHECK(P[c2] == kN<S>(A));
  // down-going reload towards (-5, -B5) from (g1, 0)
  CHECK(P[at(0, c2)] == kN<S>(-B5 * (g1 - 0) / (g1 + 5)));
  const std::size_t c2_low = at(-5, c2);
  CHECK(P[c2_low] == kN<S>(-B5));
  const std::size_t c3 = at(10, c2_low);
  CHECK(P[c3] == kN<S>(A));
  // dissipated energy of the cycle c2 -> c3 = area of the polygon (A, g1, -5, g2)
  const double loop = law_test::work(d, P, c2, c3);  // kN mm = J
  const double area = -law_test::shoelace({{10, A}, {g1, 0}, {-5, -B5}, {g2, 0}});
  CHECK(area > 0);
  CHECK(loop == doctest::Approx(area).epsilon(std::is_same_v<S, float> ? 1e-3 : 1e-5));
  // on to the descending branch and a reversal there
  CHECK(P[at(15, c3)] == kN<S>(1.75));
  i = at(20, c3);
  CHECK(P[i] == kN<S>(1.5));
  CHECK(P[at(19.4, i)] == kN<S>(k0 * (19.4 - g3)));  // = 0.75
  CHECK(P[at(19.4, i)] == kN<S>(0.75));
  CHECK(P[at(10, i)] == kN<S>(-B5 * (g3 - 10) / (g3 + 5)));  // towards (-5, -B5) from (g3, 0)
  CHECK(P[at(-5, i)] == kN<S>(-B5));
  CHECK(P[at(-8, i)] == kN<S>(-cn50_kN(8)));  // past the old excursion: envelope
  i = at(-12, i);
  CHECK(P[i] == kN<S>(-P12));
  CHECK(P[at(-11, i)] == kN<S>(k0 * (-11 - g4)));
  CHECK(P[at(0, i)] == kN<S>(P20 * (0 - g4) / (20 - g4)));  // towards (20, P20)
  CHECK(P[at(20, i)] == kN<S>(P20));                        // rejoins the descending branch
  CHECK(P[at(22, i)] == kN<S>(1.4));
  CHECK(P[at(24.99, i)] == kN<S>(cn50_kN(24.99)));
  // fracture at the first sample at or past D3 = 25 mm, then nothing
  CHECK(static_cast<S>(d[broke] * 1e-3) >= p.d3);
  CHECK(static_cast<S>(d[broke - 1] * 1e-3) < p.d3);
  CHECK(d[broke] == doctest::Approx(25.0).epsilon(1e-3));
  for (std::size_t j = broke; j < d.size(); ++j) CHECK(P[j] == 0.0);
}

TEST_CASE_TEMPLATE("slip_pinching: a slip joint (d >= 0) has a zero-force gap", S, float, double) {
  using L = edem::trilinear_with<edem::slip_pinching>;
  const auto p = edem::paper::cn50<S>();
  const double k0 = 0.75 / 0.6;
  const auto d = law_test::path({0, 10, 0, 10, 0, 10}, 0.01);
  const auto P = run<L, S>(p, d);
  const double A = cn50_kN(10), g1 = 10 - A / k0;
  for (const double x : P) CHECK(x >= 0.0);           // never negative for d >= 0
  const std::size_t c1 = find(d, 10, find(d, 0, 1));  // second arrival at 10
  const std::size_t c2 = find(d, 10, find(d, 0, c1));
  CHECK(P[find(d, 5, c1)] == kN<S>(0));                  // unloading: gap
  CHECK(P[find(d, 5, find(d, 0, c1))] == kN<S>(A / 2));  // reloading: secant towards (10, A)
  // triangle (10, A), (g1, 0), (0, 0): dissipated A g1 / 2 per cycle
  const double loop = law_test::work(d, P, c1, c2);
  CHECK(loop == doctest::Approx(A * g1 / 2).epsilon(std::is_same_v<S, float> ? 1e-3 : 1e-5));
  CHECK(loop > 0);
}

TEST_CASE_TEMPLATE("elastic_unloading: loops of a frame joint (C120, tension/compression)", S,
                   float, double) {
  using L = edem::pentalinear_with<edem::elastic_unloading>;
  const auto p = edem::paper::c120<S>();
  const double kt = 3.2 / 0.5, kc = 12.0 / 2.0;              // initial stiffnesses, kN/mm
  const double k2t = (8.5 - 3.2) / 12.5, k2c = 13.0 / 14.0;  // second slopes
  auto lower = [&](double x) { return std::min(0.0, -12.0 + k2c * (x + 2.0)); };  // -d < D4
  auto upper = [&](double x) { return std::max(0.0, 3.2 + k2t * (x - 0.5)); };    // d < D1
  // 0 -> 8 -> -1 -> 8 -> 14 (descending) -> -10 -> 19 (fracture at 18) -> 5
  const auto d = law_test::path({0, 8, -1, 8, 14, -10, 19, 5}, 0.01);
  std::size_t broke = 0;
  const auto P = run<L, S>(p, d, &broke);
  auto at = [&](double x, std::size_t from) {
    const std::size_t i = find(d, x, from);
    REQUIRE(i < d.size());
    return i;
  };
  const double A = c120_kN(8);   // 6.38
  const double o1 = 8 - A / kt;  // plastic offset after loading to 8 mm
  const double D = lower(-1);    // compression yield reached at -1 mm (post-yield line)
  const double o2 = -1 - D / kc;
  const double o3 = 14 - c120_kN(14) / kt;
  const double E10 = c120_kN(-10);  // -19.43
  const double o4 = -10 - E10 / kc;

  const std::size_t a1 = at(8, 0);
  CHECK(P[a1] == kN<S>(A));
  CHECK(P[at(7.5, a1)] == kN<S>(kt * (7.5 - o1)));  // elastic unloading, k+ above zero force
  CHECK(P[at(6.5, a1)] == kN<S>(kc * (6.5 - o1)));  // k- below zero force
  CHECK(P[at(0, a1)] == kN<S>(lower(0)));           // yielding in compression (kinematic)
  const std::size_t m1 = at(-1, a1);
  CHECK(P[m1] == kN<S>(D));
  CHECK(P[at(0, m1)] == kN<S>(kc * (0 - o2)));  // reloading elastically, plastic offset kept
  CHECK(P[at(1, m1)] == kN<S>(kt * (1 - o2)));
  CHECK(P[at(2, m1)] == kN<S>(c120_kN(2)));  // back on the envelope
  const std::size_t a2 = at(8, m1);
  CHECK(P[a2] == kN<S>(A));
  // the closed cycle a1 -> a2, a hand-built hexagon
  const double dc = (kc * o1 - 12.0 + 2.0 * k2c) / (kc - k2c);  // elastic line meets L
  const double df = (kt * o2 + 3.2 - 0.5 * k2t) / (kt - k2t);   // elastic line meets envelope
  CHECK(dc == doctest::Approx(6.2854).epsilon(1e-4));
  CHECK(df == doctest::Approx(1.4052).epsilon(1e-4));
  const double area =
      -law_test::shoelace({{8, A}, {o1, 0}, {dc, lower(dc)}, {-1, D}, {o2, 0}, {df, c120_kN(df)}});
  const double loop = law_test::work(d, P, a1, a2);
  CHECK(area > 0);
  // sampling every 0.01 mm cuts the loop's corners: <= h^2 dk / 8 = 6e-5 J at each of 4 kinks
  CHECK(loop == doctest::Approx(area).epsilon(std::is_same_v<S, float> ? 1e-3 : 1e-5));
  // reversal on the descending branch at 14 mm
  const std::size_t t = at(14, a2);
  CHECK(P[t] == kN<S>(8.0));
  CHECK(P[at(13.5, t)] == kN<S>(kt * (13.5 - o3)));
  CHECK(P[at(12, t)] == kN<S>(0));  // the compression bound has not reached zero yet
  CHECK(P[at(10, t)] == kN<S>(lower(10)));
  CHECK(P[at(0, t)] == kN<S>(lower(0)));
  CHECK(P[at(-2, t)] == kN<S>(-12.0));
  const std::size_t m2 = at(-10, t);
  CHECK(P[m2] == kN<S>(E10));  // compression envelope
  CHECK(P[at(-8, m2)] == kN<S>(kc * (-8 - o4)));
  CHECK(P[at(-6.6, m2)] == kN<S>(upper(-6.6)));  // tension bound: post-yield line
  CHECK(P[at(0, m2)] == kN<S>(upper(0)));
  CHECK(P[at(5, m2)] == kN<S>(c120_kN(5)));
  CHECK(P[at(17.9, m2)] == kN<S>(c120_kN(17.9)));
  CHECK(static_cast<S>(d[broke] * 1e-3) >= p.d3);
  CHECK(static_cast<S>(d[broke - 1] * 1e-3) < p.d3);
  CHECK(d[broke] == doctest::Approx(18.0).epsilon(1e-3));
  for (std::size_t j = broke; j < d.size(); ++j) CHECK(P[j] == 0.0);
}

TEST_CASE("hysteresis: pentalinear slip_pinching uses each side's own stiffness") {
  using L = edem::pentalinear_with<edem::slip_pinching>;
  const auto p = edem::paper::c120<double>();
  const auto d = law_test::path({0, 5, -5, 5}, 0.01);
  const auto P = run<L, double>(p, d);
  const double A = c120_kN(5), B = c120_kN(-5);  // 5.108, -14.786
  const double gp = 5 - A / 6.4, gm = -5 - B / 6.0;
  const std::size_t a = find(d, 5);
  CHECK(P[find(d, 4.5, a)] == kN<double>(6.4 * (4.5 - gp)));
  CHECK(P[find(d, 4, a)] == kN<double>(0));  // past gp = 4.20 mm: zero force
  CHECK(P[find(d, 0, a)] == kN<double>(0));  // compression side virgin: gap to the origin
  const std::size_t b = find(d, -5, a);
  CHECK(P[b] == kN<double>(B));
  CHECK(P[find(d, -4, b)] == kN<double>(6.0 * (-4 - gm)));
  CHECK(P[find(d, 0, b)] == kN<double>(A * (0 - gm) / (5 - gm)));
}

TEST_CASE("hysteresis: rules reject an envelope above the initial-stiffness line") {
  // P2 > k0 D2: a stiffening envelope (fine for monotonic, not for unloading rules)
  const edem::trilinear::params<double> stiffening{1e-3, 100, 2e-3, 300, 3e-3, 300};
  CHECK_NOTHROW(edem::trilinear::validate(stiffening));
  CHECK_THROWS_WITH_AS(edem::trilinear_with<edem::slip_pinching>::validate(stiffening),
                       doctest::Contains("slip_pinching"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(edem::trilinear_with<edem::elastic_unloading>::validate(stiffening),
                       doctest::Contains("P2"), std::invalid_argument);
  CHECK_NOTHROW(edem::trilinear_with<edem::slip_pinching>::validate(edem::paper::cn50<double>()));
  CHECK_NOTHROW(edem::pentalinear_with<edem::elastic_unloading>::validate(
      edem::paper::s_hd20<double>(edem::continuation::extend)));
}
