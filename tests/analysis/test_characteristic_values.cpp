// SPDX-License-Identifier: MIT
// Characteristic values of a wall (docs/method.md section 7) and the monotonic envelope.
// Every expected value is derived by hand in the comments, as a closed form of the curve's
// parameters; nothing here was copied from the code's output.

#include <edem/analysis/characteristic_values.hpp>
#include <edem/analysis/envelope.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

/// Relative comparison without doctest's default absolute floor (scale 1), since our
/// displacements are of order 1e-2 m.
doctest::Approx rel(double expected, double tolerance = 1e-12) {
  return doctest::Approx(expected).epsilon(tolerance).scale(0.0);
}

/// Runs f, expects an exception of type E, returns its message ("" if none was thrown).
template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

bool mentions(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}

/// The number that follows `name` in the message (messages write numbers as their
/// shortest round-trip text, detail/format.hpp); NaN if `name` is not there.
double number_after(const std::string& message, const std::string& name) {
  const auto at = message.find(name);
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::stod(message.substr(at + name.size()));
}

struct polyline_input {
  std::vector<double> d;  // m
  std::vector<double> p;  // N
};

/// Every finite double of a result, for "nothing is NaN" checks and for comparisons.
std::vector<double> all_fields(const edem::characteristic_values& r) {
  return {r.Pmax,        r.d_Pmax,       r.gamma_Pmax,
          r.d_01,        r.d_04,         r.d_09,
          r.slope_I,     r.slope_II,     r.intercept_III,
          r.d_tangent,   r.d_I_III,      r.Py,
          r.dy,          r.gamma_y,      r.K,
          r.du,          r.gamma_u,      r.area,
          r.Pu,          r.dv,           r.gamma_v,
          r.mu,          r.Ds,           r.P_specific,
          r.P0_yield,    r.P0_ductility, r.P0_max_load,
          r.P0_specific, r.P0,           r.wall_ratio};
}

/// Closed-form equal-area bilinear for hand derivations: S = Pu du - Pu^2 / (2 K).
struct bilinear_expect {
  double Pu, dv, mu, Ds;
};
bilinear_expect equal_area(double S, double K, double du) {
  const double Pu = K * (du - std::sqrt(du * du - 2.0 * S / K));
  const double dv = Pu / K;
  const double mu = du / dv;
  return {Pu, dv, mu, 1.0 / std::sqrt(2.0 * mu - 1.0)};
}

}  // namespace

TEST_CASE("characteristic values: bilinear curve with a linear drop (closed form)") {
  // Curve: O=(0,0) -> knee (dy0, Py0) with slope k0 -> peak (dp, Pm) with slope k1 < k0
  //        -> linear drop with slope -k2 to (de, Pe).
  const double k0 = 1.0e6;                  // N/m
  const double dy0 = 0.010;                 // m
  const double Py0 = k0 * dy0;              // N   = 10 000
  const double k1 = 1.0e5;                  // N/m
  const double dp = 0.070;                  // m
  const double Pm = Py0 + k1 * (dp - dy0);  // N   = 16 000
  const double k2 = 5.0e4;                  // N/m
  const double de = 0.150;                  // m
  const double Pe = Pm - k2 * (de - dp);    // N   = 12 000
  const double H = 2.4, L = 0.91;           // m
  const std::vector<double> d{0.0, dy0, dp, de};
  const std::vector<double> p{0.0, Py0, Pm, Pe};
  const auto r = edem::evaluate_wall(d, p, {.height = H, .length = L});

  // Pmax is the peak vertex.
  CHECK(r.Pmax == rel(Pm));
  CHECK(r.d_Pmax == rel(dp));
  CHECK(r.gamma_Pmax == rel(dp / H));
  // 0.1 Pm = 1600 and 0.4 Pm = 6400 are below Py0: both on the first segment P = k0 d,
  // so line I is that segment: d01 = 0.1 Pm / k0, d04 = 0.4 Pm / k0, slope_I = k0.
  CHECK(r.d_01 == rel(0.1 * Pm / k0));
  CHECK(r.d_04 == rel(0.4 * Pm / k0));
  CHECK(r.slope_I == rel(k0));
  // 0.9 Pm = 14 400 > Py0: on the second segment, d09 = dy0 + (0.9 Pm - Py0) / k1 = 0.054.
  const double d09 = dy0 + (0.9 * Pm - Py0) / k1;
  CHECK(r.d_09 == rel(d09));
  const double s2 = 0.5 * Pm / (d09 - 0.4 * Pm / k0);  // chord across the knee
  CHECK(r.slope_II == rel(s2));
  REQUIRE(k1 < s2);
  REQUIRE(s2 < k0);
  // With k1 < s2 < k0, P - s2 d rises on segment 1 and falls on segment 2: line III touches
  // at the knee, intercept Py0 - s2 dy0. Line I (P = k0 d) also passes the knee, so
  // I and III meet at the knee: Py = Py0, dy = dy0, K = k0.
  CHECK(r.d_tangent == rel(dy0));
  CHECK(r.intercept_III == rel(Py0 - s2 * dy0));
  CHECK(r.d_I_III == rel(dy0));
  CHECK(r.Py == rel(Py0));
  CHECK(r.dy == rel(dy0));
  CHECK(r.gamma_y == rel(dy0 / H));
  CHECK(r.K == rel(k0));
  // du: Pm - k2 (du - dp) = 0.8 Pm -> du = dp + 0.2 Pm / k2 = 0.134 m (< de, < H/15 = 0.16).
  const double du = dp + 0.2 * Pm / k2;
  CHECK(r.du == rel(du));
  CHECK(r.du_from == edem::ultimate_criterion::load_drop);
  CHECK_FALSE(r.cut_at_ultimate_angle);
  // S = triangle + trapezoid + trapezoid = 50 + 780 + 921.6 = 1751.6 J.
  const double S =
      0.5 * Py0 * dy0 + 0.5 * (Py0 + Pm) * (dp - dy0) + 0.5 * (Pm + 0.8 * Pm) * (du - dp);
  CHECK(S == rel(1751.6, 1e-12));  // the hand arithmetic of the line above
  CHECK(r.area == rel(S));
  const auto b = equal_area(S, k0, du);  // Pu ~ 13 780 N, mu ~ 9.72, Ds ~ 0.233
  CHECK(r.Pu == rel(b.Pu, 1e-10));
  CHECK(r.dv == rel(b.dv, 1e-10));
  CHECK(r.gamma_v == rel(b.dv / H, 1e-10));
  CHECK(r.mu == rel(b.mu, 1e-10));
  CHECK(r.Ds == rel(b.Ds, 1e-10));
  // The bilinear has the same area: Pu du - Pu^2 / (2K) = S.
  CHECK(r.Pu * r.du - r.Pu * r.Pu / (2.0 * r.K) == rel(S, 1e-10));
  // 1/150 rad -> 0.016 m and 1/120 rad -> 0.020 m, both on segment 2.
  REQUIRE(r.P_1_150.has_value());
  REQUIRE(r.P_1_120.has_value());
  CHECK(*r.P_1_150 == rel(Py0 + k1 * (H / 150.0 - dy0)));  // 10 600 N
  CHECK(*r.P_1_120 == rel(Py0 + k1 * (H / 120.0 - dy0)));  // 11 000 N
  CHECK(r.P_specific == rel(*r.P_1_150));
  // Candidates: Py = 10 000, 0.2 Pu sqrt(2 mu - 1) ~ 11 838, 2/3 Pm = 10 667, P1/150 = 10 600.
  CHECK(r.P0_yield == rel(Py0));
  CHECK(r.P0_ductility == rel(0.2 * b.Pu * std::sqrt(2.0 * b.mu - 1.0), 1e-10));
  CHECK(r.P0_max_load == rel(2.0 / 3.0 * Pm));
  CHECK(r.P0_specific == rel(10600.0));
  CHECK(r.P0_from == edem::p0_criterion::yield_load);
  CHECK(r.P0 == rel(Py0));
  CHECK(r.wall_ratio == rel(Py0 / (1960.0 * L)));  // 10 000 / (1960 * 0.91) ~ 5.61

  SUBCASE("alpha scales P0 and the wall ratio only") {
    const auto ra = edem::evaluate_wall(d, p, {.height = H, .length = L, .alpha = 0.75});
    CHECK(ra.P0 == rel(0.75 * Py0));
    CHECK(ra.wall_ratio == rel(0.75 * Py0 / (1960.0 * L)));
    CHECK(ra.Py == rel(r.Py));
  }
  SUBCASE("the angle form gives the same values") {
    std::vector<double> gamma(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) gamma[i] = d[i] / H;
    const auto rg = edem::evaluate_wall_angle(gamma, p, {.height = H, .length = L});
    const auto a = all_fields(r), g = all_fields(rg);
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(g[i] == rel(a[i], 1e-12));
  }
  SUBCASE("a first sample off the origin is joined to the origin") {
    // Dropping the origin sample leaves the same polyline (0,0) -> (dy0,Py0) -> ...
    const std::vector<double> d2{dy0, dp, de}, p2{Py0, Pm, Pe};
    CHECK_THROWS_AS((void)edem::evaluate_wall(d2, p2, {.height = H, .length = L}),
                    std::domain_error);  // ... but load[0] = Py0 is not near zero
    // With a sample at 0.05 Py0 on the first segment instead, it is the same curve.
    const std::vector<double> d3{0.05 * dy0, dy0, dp, de}, p3{0.05 * Py0, Py0, Pm, Pe};
    const auto r3 = edem::evaluate_wall(d3, p3, {.height = H, .length = L});
    const auto a = all_fields(r), g = all_fields(r3);
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(g[i] == rel(a[i], 1e-12));
  }
}

TEST_CASE("characteristic values: trilinear curve, line I not a segment of the curve") {
  // O -> A=(a,Pa) slope kA -> B=(b,Pb) slope kB -> peak (p,Pm) slope kC -> drop slope -kD.
  const double kA = 2.0e6, a = 0.002, Pa = kA * a;               // N/m, m, N = 4 000
  const double kB = 5.0e5, b = 0.012, Pb = Pa + kB * (b - a);    // N = 9 000
  const double kC = 1.0e5, pk = 0.060, Pm = Pb + kC * (pk - b);  // N = 13 800
  const double kD = 3.0e5, e = 0.080, Pe = Pm - kD * (e - pk);   // N = 7 800
  const double H = 2.5, L = 1.82;                                // m
  const std::vector<double> d{0.0, a, b, pk, e};
  const std::vector<double> p{0.0, Pa, Pb, Pm, Pe};
  const auto r = edem::evaluate_wall(d, p, {.height = H, .length = L});

  CHECK(r.Pmax == rel(Pm));
  CHECK(r.d_Pmax == rel(pk));
  // 0.1 Pm = 1 380 < Pa: on OA, d01 = 0.1 Pm / kA = 0.00069.
  // 0.4 Pm = 5 520 in (Pa, Pb): on AB, d04 = a + (0.4 Pm - Pa) / kB = 0.00504.
  // 0.9 Pm = 12 420 > Pb: on B-peak, d09 = b + (0.9 Pm - Pb) / kC = 0.0462.
  const double d01 = 0.1 * Pm / kA;
  const double d04 = a + (0.4 * Pm - Pa) / kB;
  const double d09 = b + (0.9 * Pm - Pb) / kC;
  CHECK(d01 == rel(0.00069, 1e-12));
  CHECK(d04 == rel(0.00504, 1e-12));
  CHECK(d09 == rel(0.0462, 1e-12));
  CHECK(r.d_01 == rel(d01));
  CHECK(r.d_04 == rel(d04));
  CHECK(r.d_09 == rel(d09));
  const double s1 = 0.3 * Pm / (d04 - d01);  // ~ 951 724 N/m, between kA and kB
  const double s2 = 0.5 * Pm / (d09 - d04);  // ~ 167 638 N/m, between kB and kC
  CHECK(r.slope_I == rel(s1, 1e-12));
  CHECK(r.slope_II == rel(s2, 1e-12));
  REQUIRE(kC < s2);
  REQUIRE(s2 < kB);
  // P - s2 d increases along AB (kB > s2) and decreases after B (kC < s2): tangent at B.
  const double c3 = Pb - s2 * b;
  CHECK(r.d_tangent == rel(b));
  CHECK(r.intercept_III == rel(c3, 1e-12));
  // I: P = 0.1 Pm + s1 (d - d01);  III: P = c3 + s2 d.
  // d_int = (c3 - 0.1 Pm + s1 d01) / (s1 - s2) ~ 0.0079903 m, Py = c3 + s2 d_int ~ 8 328 N.
  const double d_int = (c3 - 0.1 * Pm + s1 * d01) / (s1 - s2);
  const double Py = c3 + s2 * d_int;
  CHECK(r.d_I_III == rel(d_int, 1e-11));
  CHECK(r.Py == rel(Py, 1e-11));
  // Py lies in (Pa, Pb): the curve first reaches it on AB, dy = a + (Py - Pa) / kB.
  REQUIRE(Py > Pa);
  REQUIRE(Py < Pb);
  const double dy = a + (Py - Pa) / kB;  // ~ 0.0106556 m
  CHECK(r.dy == rel(dy, 1e-11));
  const double K = Py / dy;  // ~ 781 540 N/m
  CHECK(r.K == rel(K, 1e-11));
  // du = pk + 0.2 Pm / kD = 0.0692 m.
  const double du = pk + 0.2 * Pm / kD;
  CHECK(r.du == rel(du));
  CHECK(r.du_from == edem::ultimate_criterion::load_drop);
  // S = 4 + 65 + 547.2 + 114.264 = 730.464 J.
  const double S = 0.5 * Pa * a + 0.5 * (Pa + Pb) * (b - a) + 0.5 * (Pb + Pm) * (pk - b) +
                   0.5 * (Pm + 0.8 * Pm) * (du - pk);
  CHECK(S == rel(730.464, 1e-12));
  CHECK(r.area == rel(S, 1e-12));
  const auto bl = equal_area(S, K, du);  // Pu ~ 11 855 N, mu ~ 4.56, Ds ~ 0.351
  CHECK(r.Pu == rel(bl.Pu, 1e-9));
  CHECK(r.dv == rel(bl.dv, 1e-9));
  CHECK(r.mu == rel(bl.mu, 1e-9));
  CHECK(r.Ds == rel(bl.Ds, 1e-9));
  // 1/150 rad -> 0.016667 m, 1/120 rad -> 0.020833 m: both on B-peak.
  REQUIRE(r.P_1_150.has_value());
  REQUIRE(r.P_1_120.has_value());
  CHECK(*r.P_1_150 == rel(Pb + kC * (H / 150.0 - b)));  // ~ 9 467 N
  CHECK(*r.P_1_120 == rel(Pb + kC * (H / 120.0 - b)));  // ~ 9 883 N
  // Candidates: Py ~ 8 328, 0.2 Pu sqrt(2 mu - 1) ~ 6 758, 2/3 Pm = 9 200, P1/150 ~ 9 467:
  // the ductility term governs.
  const double ductility = 0.2 * bl.Pu * std::sqrt(2.0 * bl.mu - 1.0);
  CHECK(r.P0_ductility == rel(ductility, 1e-9));
  CHECK(r.P0_from == edem::p0_criterion::ductility);
  CHECK(r.P0 == rel(ductility, 1e-9));
  CHECK(r.wall_ratio == rel(ductility / (1960.0 * L), 1e-9));
}

TEST_CASE("characteristic values: invariant to resampling the same polyline") {
  // The trilinear curve of the previous case.
  const std::vector<double> d{0.0, 0.002, 0.012, 0.060, 0.080};
  const std::vector<double> p{0.0, 4000.0, 9000.0, 13800.0, 7800.0};
  const edem::wall_evaluation_options o{.height = 2.5, .length = 1.82};
  const auto coarse = edem::evaluate_wall(d, p, o);

  auto dense = [&](std::size_t pieces, bool duplicates) {
    polyline_input out;
    for (std::size_t s = 0; s + 1 < d.size(); ++s) {
      for (std::size_t k = 0; k < pieces; ++k) {
        const double t = static_cast<double>(k) / static_cast<double>(pieces);
        out.d.push_back(d[s] + t * (d[s + 1] - d[s]));
        out.p.push_back(p[s] + t * (p[s + 1] - p[s]));
        if (duplicates && k % 3 == 1) {  // a repeated sample: a zero-length segment
          out.d.push_back(out.d.back());
          out.p.push_back(out.p.back());
        }
      }
    }
    out.d.push_back(d.back());
    out.p.push_back(p.back());
    return out;
  };
  for (const std::size_t pieces : {2u, 7u, 50u, 1000u}) {
    for (const bool duplicates : {false, true}) {
      CAPTURE(pieces);
      CAPTURE(duplicates);
      const auto fine = dense(pieces, duplicates);
      const auto r = edem::evaluate_wall(fine.d, fine.p, o);
      const auto a = all_fields(coarse), b = all_fields(r);
      for (std::size_t i = 0; i < a.size(); ++i) {
        CAPTURE(i);
        CHECK(b[i] == rel(a[i], 1e-9));
      }
      CHECK(r.P0_from == coarse.P0_from);
      CHECK(r.du_from == coarse.du_from);
      CHECK(r.P_1_120.value() == rel(coarse.P_1_120.value(), 1e-9));
    }
  }
}

TEST_CASE("characteristic values: a curve that never falls to 0.8 Pmax") {
  // O -> (dy0, Py0) slope k0 -> peak (dp, Pm) -> slow decline to (de, Pe), de beyond H/15.
  const double dy0 = 0.010, Py0 = 12000.0, k0 = Py0 / dy0;  // m, N, N/m
  const double dp = 0.070, Pm = 16000.0, k1 = (Pm - Py0) / (dp - dy0);
  const double de = 0.300, Pe = 14500.0;
  const double H = 2.4, L = 0.91;
  const double d_lim = H / 15.0;  // 0.16 m
  const auto decline = [&](double x) { return Pm + (Pe - Pm) * (x - dp) / (de - dp); };

  SUBCASE("record beyond 1/15 rad: du is the limit, the curve is cut there") {
    const std::vector<double> d{0.0, dy0, dp, de}, p{0.0, Py0, Pm, Pe};
    const auto r = edem::evaluate_wall(d, p, {.height = H, .length = L});
    REQUIRE(decline(d_lim) > 0.8 * Pm);  // 15 413 N > 12 800 N: no drop before the limit
    CHECK(r.du == rel(d_lim));
    CHECK(r.gamma_u == rel(1.0 / 15.0));
    CHECK(r.du_from == edem::ultimate_criterion::ultimate_angle);
    CHECK(r.cut_at_ultimate_angle);
    CHECK(r.Pmax == rel(Pm));
    // Knee as in the bilinear case (0.4 Pm = 6 400 < Py0 < 0.9 Pm = 14 400).
    CHECK(r.Py == rel(Py0));
    CHECK(r.dy == rel(dy0));
    CHECK(r.K == rel(k0));
    // S = 60 + 840 + (16 000 + 15 413.04) / 2 * 0.09 = 2 313.587 J.
    const double S = 0.5 * Py0 * dy0 + 0.5 * (Py0 + Pm) * (dp - dy0) +
                     0.5 * (Pm + decline(d_lim)) * (d_lim - dp);
    CHECK(r.area == rel(S, 1e-12));
    const auto b = equal_area(S, k0, d_lim);
    CHECK(r.Pu == rel(b.Pu, 1e-10));
    CHECK(r.mu == rel(b.mu, 1e-10));
    CHECK(r.Ds == rel(b.Ds, 1e-10));
    // Candidates: Py = 12 000, ductility ~ 14 900, 2/3 Pm = 10 667,
    // P1/150 = Py0 + k1 (0.016 - dy0) = 12 400: 2/3 Pmax governs.
    CHECK(r.P0_specific == rel(Py0 + k1 * (H / 150.0 - dy0)));
    CHECK(r.P0_from == edem::p0_criterion::max_load);
    CHECK(r.P0 == rel(2.0 / 3.0 * Pm));
  }
  SUBCASE("record ending exactly at 1/15 rad: du is the limit, nothing cut") {
    const std::vector<double> d{0.0, dy0, dp, d_lim}, p{0.0, Py0, Pm, decline(d_lim)};
    const auto r = edem::evaluate_wall(d, p, {.height = H, .length = L});
    CHECK(r.du == rel(d_lim));
    CHECK(r.du_from == edem::ultimate_criterion::ultimate_angle);
    CHECK_FALSE(r.cut_at_ultimate_angle);
  }
  SUBCASE("record ending before 1/15 rad: du is the last displacement, flagged") {
    const double end = 0.120;
    const std::vector<double> d{0.0, dy0, dp, end}, p{0.0, Py0, Pm, decline(end)};
    const auto r = edem::evaluate_wall(d, p, {.height = H, .length = L});
    CHECK(r.du == rel(end));
    CHECK(r.du_from == edem::ultimate_criterion::end_of_curve);
    CHECK_FALSE(r.cut_at_ultimate_angle);
    const double S =
        0.5 * Py0 * dy0 + 0.5 * (Py0 + Pm) * (dp - dy0) + 0.5 * (Pm + decline(end)) * (end - dp);
    CHECK(r.area == rel(S, 1e-12));
  }
  SUBCASE("a peak beyond 1/15 rad: Pmax is taken on the curve cut at the limit") {
    // Hardening all the way to 0.3 m: the cut curve's maximum is the load at the limit.
    const double P_end = 20000.0;
    const std::vector<double> d{0.0, dy0, 0.300}, p{0.0, Py0, P_end};
    const auto r = edem::evaluate_wall(d, p, {.height = H, .length = L});
    const double P_lim = Py0 + (P_end - Py0) * (d_lim - dy0) / (0.300 - dy0);
    CHECK(r.cut_at_ultimate_angle);
    CHECK(r.Pmax == rel(P_lim));
    CHECK(r.d_Pmax == rel(d_lim));
    CHECK(r.du == rel(d_lim));
    CHECK(r.du_from == edem::ultimate_criterion::ultimate_angle);
  }
}

TEST_CASE("characteristic values: a plateau at Pmax, d_Pmax is its first point") {
  // O -> (0.01, 10 000) slope 1e6 -> (0.03, 14 000) slope 2e5 -> plateau to (0.06, 14 000)
  //   -> (0.08, 10 000) slope -2e5.
  // Pm = 14 000, first reached at 0.03 m. 0.1 Pm = 1 400, 0.4 Pm = 5 600 on the first
  // segment (s1 = 1e6); 0.9 Pm = 12 600 on the second: d09 = 0.01 + 2 600 / 2e5 = 0.023,
  // s2 = 7 000 / (0.023 - 0.0056) = 402 298.85 in (2e5, 1e6): tangent at the knee,
  // Py = 10 000, dy = 0.01. du: 14 000 - 2e5 (du - 0.06) = 11 200 -> du = 0.074.
  // S = 50 + 240 + 420 + (14 000 + 11 200) / 2 * 0.014 = 886.4 J.
  const std::vector<double> d{0.0, 0.01, 0.03, 0.06, 0.08};
  const std::vector<double> p{0.0, 10000.0, 14000.0, 14000.0, 10000.0};
  const auto r = edem::evaluate_wall(d, p, {.height = 2.4, .length = 0.91});
  CHECK(r.Pmax == rel(14000.0));
  CHECK(r.d_Pmax == rel(0.03));
  CHECK(r.d_09 == rel(0.023, 1e-12));
  CHECK(r.slope_II == rel(7000.0 / (0.023 - 0.0056), 1e-12));
  CHECK(r.Py == rel(10000.0));
  CHECK(r.dy == rel(0.01));
  CHECK(r.du == rel(0.074, 1e-12));
  CHECK(r.area == rel(886.4, 1e-12));
}

TEST_CASE("characteristic values: late knee, P at 1/150 rad governs, 1/120 rad unreached") {
  SUBCASE("P1/150 governs") {
    // O -> (0.03, 12 000) slope 4e5 -> peak (0.09, 16 000) -> (0.12, 15 000), H = 2.4.
    const std::vector<double> d{0.0, 0.03, 0.09, 0.12}, p{0.0, 12000.0, 16000.0, 15000.0};
    const auto r = edem::evaluate_wall(d, p, {.height = 2.4, .length = 0.91});
    // 1/150 rad -> 0.016 m on the first segment: 4e5 * 0.016 = 6 400 N, below Py = 12 000
    // and 2/3 Pmax = 10 667; 1/120 rad -> 0.02 m: 8 000 N.
    CHECK(r.P_specific == rel(6400.0));
    CHECK(r.P_1_120.value() == rel(8000.0));
    CHECK(r.P0_from == edem::p0_criterion::specific_angle);
    CHECK(r.P0 == rel(6400.0));
    CHECK(r.wall_ratio == rel(6400.0 / (1960.0 * 0.91)));
  }
  SUBCASE("record stopping between 1/150 and 1/120 rad") {
    // O -> (0.002, 8 000) -> peak (0.008, 10 000) -> (0.018, 7 000); H = 2.4:
    // 1/150 rad = 0.016 m is reached, 1/120 rad = 0.020 m is not.
    const std::vector<double> d{0.0, 0.002, 0.008, 0.018}, p{0.0, 8000.0, 10000.0, 7000.0};
    const auto r = edem::evaluate_wall(d, p, {.height = 2.4, .length = 0.91});
    CHECK_FALSE(r.P_1_120.has_value());
    REQUIRE(r.P_1_150.has_value());
    // Drop slope 3 000 / 0.01 = 3e5 N/m: P(0.016) = 10 000 - 3e5 * 0.008 = 7 600 N.
    CHECK(*r.P_1_150 == rel(7600.0, 1e-12));
    // du: 10 000 - 3e5 (du - 0.008) = 8 000 -> du = 0.008 + 2 000 / 3e5.
    CHECK(r.du == rel(0.008 + 2000.0 / 3.0e5, 1e-12));
    // With the specific angle at 1/100 rad (0.024 m) the P0 candidate is missing: error.
    const std::string m = message_of<std::domain_error>([&] {
      (void)edem::evaluate_wall(d, p, {.height = 2.4, .length = 0.91, .specific_angle = 0.01});
    });
    CHECK(mentions(m, "specific angle 0.01 rad"));
  }
}

TEST_CASE("characteristic values: clear errors") {
  const edem::wall_evaluation_options o{.height = 2.4, .length = 0.91};
  const std::vector<double> d{0.0, 0.010, 0.070, 0.150};
  const std::vector<double> p{0.0, 10000.0, 16000.0, 12000.0};
  REQUIRE_NOTHROW((void)edem::evaluate_wall(d, p, o));

  SUBCASE("too short") {
    const std::vector<double> d2{0.0, 0.01}, p2{0.0, 1000.0};
    REQUIRE_THROWS_AS((void)edem::evaluate_wall(d2, p2, o), std::invalid_argument);
    const auto m = message_of<std::invalid_argument>([&] { (void)edem::evaluate_wall(d2, p2, o); });
    CHECK(mentions(m, "2 samples"));
    CHECK(mentions(m, "at least 3"));
  }
  SUBCASE("mismatched lengths") {
    const std::vector<double> p3{0.0, 10000.0, 16000.0};
    REQUIRE_THROWS_AS((void)edem::evaluate_wall(d, p3, o), std::invalid_argument);
    const auto m = message_of<std::invalid_argument>([&] { (void)edem::evaluate_wall(d, p3, o); });
    CHECK(mentions(m, "displacement has 4 samples but load has 3"));
  }
  SUBCASE("NaN and infinity") {
    auto pn = p;
    pn[2] = std::numeric_limits<double>::quiet_NaN();
    REQUIRE_THROWS_AS((void)edem::evaluate_wall(d, pn, o), std::invalid_argument);
    const auto m = message_of<std::invalid_argument>([&] { (void)edem::evaluate_wall(d, pn, o); });
    CHECK(mentions(m, "load[2] = "));
    CHECK(mentions(m, "nan"));
    auto di = d;
    di[1] = std::numeric_limits<double>::infinity();
    const auto mi = message_of<std::invalid_argument>([&] { (void)edem::evaluate_wall(di, p, o); });
    CHECK(mentions(mi, "displacement[1] = inf"));
  }
  SUBCASE("no peak: all zero") {
    const std::vector<double> z(4, 0.0);
    REQUIRE_THROWS_AS((void)edem::evaluate_wall(d, z, o), std::domain_error);
    const auto m = message_of<std::domain_error>([&] { (void)edem::evaluate_wall(d, z, o); });
    CHECK(mentions(m, "Pmax = 0 N"));
  }
  SUBCASE("line I not steeper than line II (concave-up start)") {
    // O -> (0.01, 1 000) -> (0.02, 5 000) -> (0.03, 10 000) -> (0.04, 9 000): Pm = 10 000.
    // 0.1 Pm at 0.01; 0.4 Pm at 0.01 + 3000/4000 * 0.01 = 0.0175 -> s1 = 3000 / 0.0075
    // = 400 000 N/m; 0.9 Pm at 0.02 + 4000/5000 * 0.01 = 0.028 -> s2 = 5000 / 0.0105
    // = 476 190.48 N/m > s1.
    const std::vector<double> dc{0.0, 0.01, 0.02, 0.03, 0.04};
    const std::vector<double> pc{0.0, 1000.0, 5000.0, 10000.0, 9000.0};
    REQUIRE_THROWS_AS((void)edem::evaluate_wall(dc, pc, o), std::domain_error);
    const auto m = message_of<std::domain_error>([&] { (void)edem::evaluate_wall(dc, pc, o); });
    CHECK(number_after(m, "s1 = ") == doctest::Approx(400000.0).epsilon(1e-12));
    CHECK(number_after(m, "s2 = ") == doctest::Approx(5000.0 / 0.0105).epsilon(1e-12));
  }
  SUBCASE("a straight line has no knee, even when rounding makes s1 a hair above s2") {
    const std::vector<double> dl{0.0, 0.01, 0.02, 0.05}, pl{0.0, 1000.0, 2000.0, 5000.0};
    REQUIRE_THROWS_AS((void)edem::evaluate_wall(dl, pl, o), std::domain_error);
    // P = k d sampled at awkward points: in exact arithmetic s1 = s2 = k; in double (x86-64
    // SSE) s1 - s2 = +2.3e-10 N/m, which an exact "s1 > s2" test would let through to a
    // meaningless intersection of two coincident lines.
    const double k = 1097184.8082302655;
    const double x1 = 0.010325573613681655, x2 = 0.013888062569127776, x3 = 0.064840088342391466;
    const std::vector<double> dk{0.0, x1, x2, x3}, pk{0.0, k * x1, k * x2, k * x3};
    const edem::wall_evaluation_options ok{.height = 2.4, .length = 0.91, .specific_angle = 0.001};
    const auto m = message_of<std::domain_error>([&] { (void)edem::evaluate_wall(dk, pk, ok); });
    CHECK(mentions(m, "is not steeper than line II"));
  }
  SUBCASE("negative height and other options") {
    const edem::wall_evaluation_options bad{.height = -2.5, .length = 0.91};
    REQUIRE_THROWS_AS((void)edem::evaluate_wall(d, p, bad), std::invalid_argument);
    const auto m = message_of<std::invalid_argument>([&] { (void)edem::evaluate_wall(d, p, bad); });
    CHECK(mentions(m, "options.height = -2.5"));
    const auto ml = message_of<std::invalid_argument>(
        [&] { (void)edem::evaluate_wall(d, p, {.height = 2.4, .length = 0.0}); });
    CHECK(mentions(ml, "options.length = 0"));
    const auto ms = message_of<std::invalid_argument>([&] {
      (void)edem::evaluate_wall(d, p, {.height = 2.4, .length = 0.91, .specific_angle = 0.1});
    });
    CHECK(mentions(ms, "options.specific_angle = 0.1"));
  }
  SUBCASE("decreasing displacement") {
    const std::vector<double> dd{0.0, 0.010, 0.005, 0.150};
    const auto m = message_of<std::invalid_argument>([&] { (void)edem::evaluate_wall(dd, p, o); });
    CHECK(mentions(m, "displacement[2] = 0.005"));
    CHECK(mentions(m, "monotonic_envelope"));
    const std::vector<double> dn{-0.001, 0.010, 0.070, 0.150};
    const auto mn = message_of<std::invalid_argument>([&] { (void)edem::evaluate_wall(dn, p, o); });
    CHECK(mentions(mn, "displacement[0] = -0.001"));
  }
  SUBCASE("curve not starting near zero load") {
    const std::vector<double> ps{5000.0, 10000.0, 16000.0, 12000.0};
    const auto m = message_of<std::domain_error>([&] { (void)edem::evaluate_wall(d, ps, o); });
    CHECK(mentions(m, "load[0] = 5000"));
  }
  SUBCASE("no equal-area bilinear: more area up to du than the elastic triangle") {
    // The bilinear needs S <= K du^2 / 2 (its area with Pu = K du). That fails when du is
    // close to dy and the curve runs above the secant O-(dy, Py) before dy: a very stiff
    // start, line I with a positive intercept, the peak just after the yield point and a
    // vertical drop there.
    // O -> A0=(0.0001, 1 000) -> A=(0.0011, 4 000) -> B=(0.0029, 9 000)
    //   -> peak (0.00312, 10 000) -> (0.00312, 0).
    // Pm = 10 000. 0.1 Pm at A0: d01 = 0.0001; 0.4 Pm at A: d04 = 0.0011;
    //   s1 = 3 000 / 0.001 = 3e6. 0.9 Pm at B: d09 = 0.0029, s2 = 5 000 / 0.0018 = 2.7778e6.
    // P - s2 d: A 944.4, B 944.4, peak 10 000 - s2 * 0.00312 = 1 333.33 (largest): line III
    //   P = 1 333.33 + s2 d. Line I: P = 1 000 + 3e6 (d - 0.0001).
    //   Meet at 222 222.2 d = 633.33 -> d = 0.00285, Py = 700 + 3e6 * 0.00285 = 9 250 N.
    // 9 250 > 9 000: reached on B-peak (slope 1 000 / 0.00022 = 4.5455e6):
    //   dy = 0.0029 + 250 / 4.5455e6 = 0.002955, K = 9 250 / 0.002955 = 3.1302e6 N/m.
    // du = 0.00312 (the vertical drop through 0.8 Pm).
    // S = 0.05 + 2.5 + 11.7 + 2.09 = 16.34 J > K du^2 / 2 = 3.1302e6 * 9.7344e-6 / 2
    //   = 15.24 J: du^2 - 2 S / K < 0.
    const std::vector<double> db{0.0, 0.0001, 0.0011, 0.0029, 0.00312, 0.00312};
    const std::vector<double> pb{0.0, 1000.0, 4000.0, 9000.0, 10000.0, 0.0};
    const edem::wall_evaluation_options ob{.height = 2.4, .length = 0.91, .specific_angle = 0.001};
    REQUIRE_THROWS_AS((void)edem::evaluate_wall(db, pb, ob), std::domain_error);
    const auto m = message_of<std::domain_error>([&] { (void)edem::evaluate_wall(db, pb, ob); });
    CHECK(mentions(m, "du^2 - 2 S / K"));
    CHECK(mentions(m, "9.7344e-06"));  // du^2, m^2
  }
}

TEST_CASE("characteristic values: line III touching at the peak, Py on a later segment") {
  // The soft toe also checks that the tangent search starts at the 0.4 Pmax point: from the
  // origin, P - s2 d = 0 there would beat every later vertex and put line III through O.
  // O -> A=(0.002, 1 000) slope 5e5 (a soft toe) -> B=(0.0025, 5 000) slope 8e6
  //   -> C=(0.0045, 9 000) slope 2e6 -> peak (0.0046, 10 000) slope 1e7 -> (0.0046, 0).
  // Pm = 10 000: 0.1 Pm at A: d01 = 0.002; 0.4 Pm on AB: d04 = 0.002 + 3 000 / 8e6
  //   = 0.002375, s1 = 3 000 / 0.000375 = 8e6 (line I is AB).
  // 0.9 Pm at C: d09 = 0.0045, s2 = 5 000 / 0.002125 = 2 352 941.18 N/m.
  // P - s2 d: at d04 -1 588.24; B -882.35; C -1 588.24; peak 10 000 - 10 823.53 = -823.53,
  //   the largest: line III touches at the peak, c3 = Pm - s2 * 0.0046.
  // I: P = 1 000 + 8e6 (d - 0.002). I = III at d = (c3 - 1 000 + 16 000) / (8e6 - s2)
  //   = 0.00251042, Py = 1 000 + 8e6 * 0.00051042 = 5 083.33 N: on BC (slope 2e6),
  //   dy = 0.0025 + 83.33 / 2e6. du = 0.0046 (vertical drop).
  // S = 1 + 1.5 + 14 + 0.95 = 17.45 J (< K du^2 / 2 ~ 21.5 J: the bilinear exists).
  // The record stops at 0.0046 m < 1/150 rad * 2.4 m: the specific angle is set to 0.0015.
  const std::vector<double> d{0.0, 0.002, 0.0025, 0.0045, 0.0046, 0.0046};
  const std::vector<double> p{0.0, 1000.0, 5000.0, 9000.0, 10000.0, 0.0};
  const auto r =
      edem::evaluate_wall(d, p, {.height = 2.4, .length = 0.91, .specific_angle = 0.0015});
  const double s2 = 5000.0 / 0.002125;
  const double c3 = 10000.0 - s2 * 0.0046;
  const double d_int = (c3 - 1000.0 + 8.0e6 * 0.002) / (8.0e6 - s2);
  const double Py = 1000.0 + 8.0e6 * (d_int - 0.002);
  CHECK(r.slope_I == rel(8.0e6, 1e-12));
  CHECK(r.slope_II == rel(s2, 1e-12));
  CHECK(r.d_tangent == rel(0.0046));
  CHECK(r.intercept_III == rel(c3, 1e-11));
  CHECK(r.d_I_III == rel(d_int, 1e-11));
  CHECK(r.Py == rel(Py, 1e-11));
  CHECK(r.Py == rel(5083.33333, 1e-6));
  CHECK(r.dy == rel(0.0025 + (Py - 5000.0) / 2.0e6, 1e-11));
  CHECK(r.du == rel(0.0046));
  CHECK(r.area == rel(17.45, 1e-12));
  CHECK_FALSE(r.P_1_150.has_value());
  // 0.0015 rad * 2.4 m = 0.0036 m, on BC: 5 000 + 2e6 * (0.0036 - 0.0025) = 7 200 N.
  CHECK(r.P_specific == rel(5000.0 + 2.0e6 * (0.0015 * 2.4 - 0.0025), 1e-12));
}

TEST_CASE("monotonic envelope of a hand-made cyclic curve") {
  // Cycles to +-2, then to +4 and -5. Load roughly 10 N per unit with hysteresis.
  const std::vector<double> d{0, 1, 2, 1, 0, -1, -2, -1, 0, 1, 2, 3, 4, 3, 0, -3, -4, -5, 0};
  const std::vector<double> p{0,  10, 18, 8,  -2, -11, -19, -9,  1, 9,
                              15, 22, 26, 16, -4, -24, -30, -33, 0};
  // Positive side: a sample is kept when d exceeds every earlier d: indices 0, 1, 2 (the
  // first excursion), then 11 (d = 3) and 12 (d = 4); the reloading to 1 and 2 (indices
  // 9, 10) is inside visited ground and dropped.
  const auto pos = edem::monotonic_envelope(d, p);
  CHECK(pos.displacement == std::vector<double>{0, 1, 2, 3, 4});
  CHECK(pos.load == std::vector<double>{0, 10, 18, 22, 26});
  // Negative side, mirrored: -d exceeds earlier -d at indices 0, 5, 6, 15, 16, 17.
  const auto neg = edem::negative_side(d, p);
  CHECK(neg.displacement == std::vector<double>{0, 1, 2, 3, 4, 5});
  CHECK(neg.load == std::vector<double>{0, 11, 19, 24, 30, 33});

  // Errors name the culprit.
  const std::vector<double> shorter{0, 1};
  const auto m =
      message_of<std::invalid_argument>([&] { (void)edem::monotonic_envelope(d, shorter); });
  CHECK(mentions(m, "19 samples but load has 2"));
  auto pn = p;
  pn[4] = std::numeric_limits<double>::quiet_NaN();
  const auto mn = message_of<std::invalid_argument>([&] { (void)edem::negative_side(d, pn); });
  CHECK(mentions(mn, "load[4] = nan"));
  const std::vector<double> empty;
  CHECK_THROWS_AS((void)edem::monotonic_envelope(empty, empty), std::invalid_argument);

  SUBCASE("a cyclic record evaluates as its envelope") {
    // Scale to a wall: x mm and kN, envelope (0,0),(1,10),(2,18),(3,22),(4,26) (mm, kN)...
    // then the evaluation of the cyclic record's envelope equals that of the hand envelope.
    std::vector<double> dm(d.size()), pn2(p.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      dm[i] = d[i] * 0.01;  // m
      pn2[i] = p[i] * 1e3;  // N
    }
    const edem::wall_evaluation_options o{.height = 2.4, .length = 0.91};
    const auto from_record = edem::evaluate_wall(edem::monotonic_envelope(dm, pn2), o);
    const std::vector<double> he{0, 0.01, 0.02, 0.03, 0.04}, hp{0, 10e3, 18e3, 22e3, 26e3};
    const auto from_hand = edem::evaluate_wall(he, hp, o);
    const auto a = all_fields(from_hand), b = all_fields(from_record);
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(b[i] == rel(a[i], 1e-12));
  }
}

TEST_CASE("characteristic values: random robustness (never NaN, only the two exceptions)") {
  std::mt19937 rng(20240607u);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  const double special[] = {0.0,
                            -0.0,
                            1e-300,
                            -1e-300,
                            1e300,
                            -1e300,
                            std::numeric_limits<double>::max(),
                            std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity()};

  int evaluated = 0, rejected = 0, plausible_ok = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    polyline_input c;
    edem::wall_evaluation_options o{.height = uniform(0.5, 5.0), .length = uniform(0.3, 4.0)};
    const int kind = trial % 5;
    if (kind == 0) {  // anything goes
      const int n = pick(9);
      for (int i = 0; i < n; ++i) {
        c.d.push_back(uniform(-0.1, 0.3));
        c.p.push_back(uniform(-2e4, 2e4));
      }
      if (pick(2) == 0) std::sort(c.d.begin(), c.d.end());
      if (!c.d.empty() && pick(3) == 0) c.d[0] = 0.0;
    } else if (kind == 1 || kind == 2) {  // plausible wall curves: rise, peak, decline, noise
      const int n = 3 + pick(60);
      const double d0 = uniform(0.002, 0.05);   // m
      const double Pm = uniform(1e3, 5e4);      // N
      const double d_end = uniform(0.02, 0.4);  // m
      const double soft = uniform(0.0, 8.0);    // decline rate after the peak
      double x = 0.0;
      for (int i = 0; i < n; ++i) {
        const double y =
            Pm * (1.0 - std::exp(-x / d0)) * std::exp(-soft * std::max(0.0, x - 2 * d0)) +
            uniform(-0.02, 0.02) * Pm * (i > 0 ? 1.0 : 0.0);
        c.d.push_back(x);
        c.p.push_back(y);
        x += uniform(0.0, 2.0) * d_end / n;
      }
    } else if (kind == 3) {  // special values sprinkled into a plausible curve
      const int n = 3 + pick(8);
      for (int i = 0; i < n; ++i) {
        c.d.push_back(0.01 * i);
        c.p.push_back(1e4 * std::min(1.0, 0.4 * i) - (i > 4 ? 3e3 * (i - 4) : 0.0));
      }
      const int hits = 1 + pick(3);
      for (int h = 0; h < hits; ++h) {
        const double v = special[pick(static_cast<int>(std::size(special)))];
        if (pick(2) == 0) {
          c.d[static_cast<std::size_t>(pick(n))] = v;
        } else {
          c.p[static_cast<std::size_t>(pick(n))] = v;
        }
      }
      if (pick(4) == 0) o.height = special[pick(static_cast<int>(std::size(special)))];
      if (pick(6) == 0) o.alpha = special[pick(static_cast<int>(std::size(special)))];
      if (pick(6) == 0) o.ultimate_angle = special[pick(static_cast<int>(std::size(special)))];
      if (pick(6) == 0) o.length = special[pick(static_cast<int>(std::size(special)))];
    } else {  // extreme magnitudes, and cyclic records through the envelope
      const double sd = std::pow(10.0, uniform(-300.0, 300.0));
      const double sp = std::pow(10.0, uniform(-300.0, 300.0));
      o.height = std::pow(10.0, uniform(-300.0, 300.0));
      const int n = 3 + pick(30);
      std::vector<double> rd, rp;
      for (int i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / n;
        rd.push_back(sd * t * std::sin(12.0 * t) * (1.0 + uniform(-0.1, 0.1)));
        rp.push_back(sp * std::sin(12.0 * t) * std::exp(-t) + uniform(-0.05, 0.05) * sp);
      }
      try {
        const auto env =
            (pick(2) == 0) ? edem::monotonic_envelope(rd, rp) : edem::negative_side(rd, rp);
        c.d = env.displacement;
        c.p = env.load;
      } catch (const std::invalid_argument&) {
        c.d = rd;
        c.p = rp;
      }
    }

    bool other_exception = false;
    try {
      const auto r = edem::evaluate_wall(c.d, c.p, o);
      ++evaluated;
      if (kind == 1 || kind == 2) ++plausible_ok;
      for (const double v : all_fields(r)) {
        CAPTURE(trial);
        REQUIRE(std::isfinite(v));
      }
      if (r.P_1_150) REQUIRE(std::isfinite(*r.P_1_150));
      if (r.P_1_120) REQUIRE(std::isfinite(*r.P_1_120));
      // Properties that hold on every evaluable curve (see the header's derivations).
      CAPTURE(trial);
      CHECK(r.Pmax > 0.0);
      CHECK(r.Py > 0.0);
      CHECK(r.Py <= r.Pmax);
      CHECK(r.dy <= r.d_Pmax);
      CHECK(r.d_Pmax <= r.du);
      CHECK(r.dv <= r.du * (1.0 + 1e-12));
      CHECK(r.mu >= 1.0);
      CHECK(r.Ds > 0.0);
      CHECK(r.Ds <= 1.0);
      CHECK(r.P0 <= o.alpha * r.Py * (1.0 + 1e-15));
    } catch (const std::invalid_argument&) {
      ++rejected;
    } catch (const std::domain_error&) {
      ++rejected;
    } catch (...) {
      other_exception = true;
    }
    CAPTURE(trial);
    CHECK_FALSE(other_exception);
  }
  INFO("evaluated " << evaluated << ", rejected " << rejected);
  CHECK(evaluated + rejected == 1500);
  CHECK(plausible_ok > 100);  // the loop does exercise the success path
}
