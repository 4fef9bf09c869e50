// SPDX-License-Identifier: MIT
// Loading protocols (loading/protocol.hpp) and the first-cycle envelope per side
// (analysis/cyclic_envelope.hpp). References: the tables as written in the standards
// (typed in here independently of the header's loops), hand-computed triangular waveforms,
// and, for the envelope, a protocol_record built from known monotonic curves (the envelope must
// give back exactly those samples, and their characteristic values).
#include <edem/analysis/cyclic_envelope.hpp>
#include <edem/loading/protocol.hpp>

#include "../support/expect_error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

namespace ld = edem::loading;

double total_duration(const ld::protocol& p) {
  double t = 0;
  for (const auto& s : p.steps) t += 4.0 * s.amplitude * s.cycles / p.rate;
  return t + p.final_push / p.rate;
}

}  // namespace

TEST_CASE("loading protocol Japanese reversed cyclic table") {
  const double H = 2.5, rate = 0.01;
  const auto p = ld::japanese_reversed_cyclic(H, rate);
  const double inv[] = {450, 300, 200, 150, 100, 75, 50};
  REQUIRE(p.steps.size() == 7);
  for (std::size_t k = 0; k < 7; ++k) {
    CHECK(p.steps[k].amplitude == doctest::Approx(H / inv[k]).epsilon(1e-14));
    CHECK(p.steps[k].cycles == 3);
  }
  CHECK(p.final_push == doctest::Approx(H / 15).epsilon(1e-14));
  const ld::cyclic_history u(p);
  CHECK(u.cycles().size() == 22);
  CHECK(u.cycles().back().push);
  CHECK(u.duration() == doctest::Approx(total_duration(p)).epsilon(1e-12));
  // by hand: 12 * H * (1/450 + ... + 1/50) / rate + H / 15 / rate
  const double sum =
      1.0 / 450 + 1.0 / 300 + 1.0 / 200 + 1.0 / 150 + 1.0 / 100 + 1.0 / 75 + 1.0 / 50;
  CHECK(u.duration() == doctest::Approx((12 * H * sum + H / 15) / rate).epsilon(1e-12));
  CHECK(u.max_amplitude() == doctest::Approx(H / 15));
  CHECK(u(1e9) == doctest::Approx(H / 15));
  // first cycle peaks at a quarter period, troughs at three quarters
  const double A = H / 450, T = 4 * A / rate;
  CHECK(u(T / 4) == doctest::Approx(A).epsilon(1e-12));
  CHECK(u(3 * T / 4) == doctest::Approx(-A).epsilon(1e-12));
  CHECK(u(T) == doctest::Approx(0).scale(1e-9));
}

TEST_CASE("loading protocol ISO 16670 and CUREE tables") {
  const double vu = 0.05;
  const auto iso = ld::iso16670(vu, 0.005);
  const double pct[] = {1.25, 2.5, 5, 7.5, 10, 20, 40, 60, 80, 100, 120};
  const int cyc[] = {1, 1, 1, 1, 1, 3, 3, 3, 3, 3, 3};
  REQUIRE(iso.steps.size() == 11);
  for (std::size_t k = 0; k < 11; ++k) {
    CHECK(iso.steps[k].amplitude == doctest::Approx(pct[k] / 100 * vu).epsilon(1e-14));
    CHECK(iso.steps[k].cycles == cyc[k]);
  }
  CHECK(ld::iso16670(vu, 0.005, 200).steps.size() == 15);

  const double D = 0.04;
  const auto cu = ld::curee_basic(D, 0.002);
  // (multiple, cycles): initiation, then primary 1 + trailing at 0.75 x primary
  const double ref[][2] = {{0.05, 6},  {0.075, 1}, {0.05625, 6}, {0.1, 1}, {0.075, 6}, {0.2, 1},
                           {0.15, 3},  {0.3, 1},   {0.225, 3},   {0.4, 1}, {0.3, 2},   {0.7, 1},
                           {0.525, 2}, {1.0, 1},   {0.75, 2},    {1.5, 1}, {1.125, 2}, {2.0, 1},
                           {1.5, 2},   {2.5, 1},   {1.875, 2}};
  REQUIRE(cu.steps.size() == 21);
  for (std::size_t k = 0; k < 21; ++k) {
    CHECK(cu.steps[k].amplitude == doctest::Approx(ref[k][0] * D).epsilon(1e-14));
    CHECK(cu.steps[k].cycles == static_cast<int>(ref[k][1]));
  }
  const auto cu3 = ld::curee_basic(D, 0.002, 3.5);
  REQUIRE(cu3.steps.size() == 25);
  CHECK(cu3.steps[24].amplitude == doctest::Approx(0.75 * 3.5 * D));
  CHECK(ld::curee_basic(D, 0.002, 0.1).steps.size() == 5);
}

TEST_CASE("loading cyclic history waveform and user protocol") {
  ld::protocol p{"mine", {{1.0, 1}, {2.0, 2}}, 0.5, 3.0};
  const ld::cyclic_history u(p);
  // step 0: 0 ->1 (2 s) -> -1 (4 s) -> 0 (2 s): 8 s; step 1: 16 s per cycle; push 6 s
  CHECK(u.duration() == doctest::Approx(8 + 32 + 6));
  CHECK(u(-1) == 0.0);
  CHECK(u(std::numeric_limits<double>::quiet_NaN()) == 0.0);
  CHECK(u(1) == doctest::Approx(0.5));
  CHECK(u(2) == doctest::Approx(1.0));
  CHECK(u(5) == doctest::Approx(-0.5));
  CHECK(u(8 + 4) == doctest::Approx(2.0));
  CHECK(u(8 + 16 + 12) == doctest::Approx(-2.0));
  CHECK(u(40 + 3) == doctest::Approx(1.5));
  CHECK(u(1000) == doctest::Approx(3.0));
  REQUIRE(u.cycles().size() == 4);
  CHECK(u.cycles()[2].step == 1);
  CHECK(u.cycles()[2].repetition == 1);
  CHECK(u.cycles()[2].t_begin == doctest::Approx(24));
  CHECK(u.cycles()[2].t_end == doctest::Approx(40));
  const auto f = u.function();
  CHECK(f(12) == doctest::Approx(2.0));
  const auto m = ld::cyclic_history(ld::monotonic(0.2, 0.01));
  CHECK(m.duration() == doctest::Approx(20));
  CHECK(m(10) == doctest::Approx(0.1));
}

TEST_CASE("loading protocol validation messages") {
  using edem_test::expect_error;
  expect_error<std::invalid_argument>([] { ld::japanese_reversed_cyclic(2.5, -1); },
                                      {"rate [m/s]", "-1", "> 0"});
  expect_error<std::invalid_argument>([] { ld::japanese_reversed_cyclic(0, 0.01); },
                                      {"wall height", "expected"});
  expect_error<std::invalid_argument>(
      [] {
        ld::cyclic_history(ld::protocol{"x", {{0.01, 0}}, 0.01, 0});
      },
      {"step 0 cycle count", "[1, 10000]"});
  expect_error<std::invalid_argument>(
      [] {
        ld::cyclic_history(ld::protocol{"x", {{std::nan(""), 1}}, 0.01, 0});
      },
      {"step 0 amplitude", "nan"});
  expect_error<std::invalid_argument>(
      [] {
        ld::cyclic_history(ld::protocol{"x", {}, 0.01, 0});
      },
      {"at least one cycle"});
  expect_error<std::invalid_argument>([] { ld::iso16670(0.05, 0.01, 10); },
                                      {"ISO 16670", "[20, 1000]"});
  expect_error<std::invalid_argument>([] { ld::curee_basic(0.05, 0.01, 0.01); }, {"CUREE"});
}

namespace {

// Two known backbones: positive f, negative (magnitudes) g, softening after a peak.
double f_pos(double d) { return 10e3 * std::tanh(d / 0.01) - 30e3 * std::max(0.0, d - 0.06); }
double g_neg(double d) { return 8e3 * std::tanh(d / 0.015); }

struct protocol_record {
  std::vector<double> t, d, P;
  void add(double dd, double pp) {
    t.push_back(static_cast<double>(t.size()));
    d.push_back(dd);
    P.push_back(pp);
  }
};

// Three cycles per amplitude; first cycle: reload linearly to the previous peak, then along
// the backbone (on the grid h); the repeats reach the amplitude with 80 % of the load.
protocol_record synthetic_cyclic(double h, const std::vector<int>& amp_steps) {
  protocol_record r;
  r.add(0, 0);
  int reached = 0;
  for (const int a : amp_steps) {
    for (int c = 0; c < 3; ++c) {
      for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? 1.0 : -1.0;
        auto env = [&](int k) { return side == 0 ? f_pos(k * h) : g_neg(k * h); };
        const int start = c == 0 ? reached : a;
        const double fac = c == 0 ? 1.0 : 0.8;
        for (int k = 1; k <= start; ++k)  // reloading (below the envelope)
          r.add(s * k * h, s * 0.5 * env(k) * k / std::max(start, 1));
        for (int k = start + 1; k <= a; ++k) r.add(s * k * h, s * fac * env(k));
        if (c > 0) r.add(s * a * h, s * 0.8 * env(a));
        for (int k = a - 1; k >= 0; --k) r.add(s * k * h, s * 0.3 * env(a) * k / a);  // unload
      }
    }
    reached = a;
  }
  return r;
}

}  // namespace

TEST_CASE("cyclic envelope gives back the first-cycle backbones per side") {
  const double h = 0.0005;
  const std::vector<int> amps{4, 8, 16, 32, 64, 128, 200};
  const auto r = synthetic_cyclic(h, amps);
  const auto e = edem::first_cycle_envelope(r.d, r.P);
  CHECK(e.first_cycles_positive == amps.size());
  CHECK(e.first_cycles_negative == amps.size());
  REQUIRE(e.positive.displacement.size() == 201);
  REQUIRE(e.negative.displacement.size() == 201);
  for (std::size_t k = 0; k <= 200; ++k) {
    CHECK(e.positive.displacement[k] == doctest::Approx(static_cast<double>(k) * h));
    CHECK(e.positive.load[k] == doctest::Approx(f_pos(static_cast<double>(k) * h)).scale(1.0));
    CHECK(e.negative.load[k] == doctest::Approx(g_neg(static_cast<double>(k) * h)).scale(1.0));
  }
  // characteristic values per side = those of the monotonic backbones themselves
  std::vector<double> md, mf, mg;
  for (int k = 0; k <= 200; ++k) {
    md.push_back(k * h);
    mf.push_back(f_pos(k * h));
    mg.push_back(g_neg(k * h));
  }
  edem::wall_evaluation_options o;
  o.height = 1.5;
  o.length = 1.0;
  const auto cv = edem::evaluate_cyclic_wall(r.d, r.P, o);
  REQUIRE(cv.positive);
  REQUIRE(cv.negative);
  const auto ref_p = edem::evaluate_wall(md, mf, o);
  const auto ref_n = edem::evaluate_wall(md, mg, o);
  CHECK(cv.positive->Pmax == doctest::Approx(ref_p.Pmax));
  CHECK(cv.positive->Py == doctest::Approx(ref_p.Py));
  CHECK(cv.positive->du == doctest::Approx(ref_p.du));
  CHECK(cv.positive->Pu == doctest::Approx(ref_p.Pu));
  CHECK(cv.negative->Pmax == doctest::Approx(ref_n.Pmax));
  CHECK(cv.negative->Py == doctest::Approx(ref_n.Py));
  CHECK(cv.negative->Ds == doctest::Approx(ref_n.Ds));
  CHECK(cv.negative->Pmax < cv.positive->Pmax);  // the sides really are different
  // with a zero tolerance the (overshoot-free) repeats still add nothing
  CHECK(edem::first_cycle_envelope(r.d, r.P, {0.0}).positive.displacement.size() == 201);
}

TEST_CASE("cyclic envelope repeat tolerance and validation") {
  // second cycle overshoots by 1 %: ignored at the default 2 %, taken at 0.5 %
  const std::vector<double> d{0, 1, 0, -1, 0, 1.01, 0, -1.01, 0};
  const std::vector<double> P{0, 5, 0, -4, 0, 3, 0, -2, 0};
  const auto e = edem::first_cycle_envelope(d, P);
  CHECK(e.positive.displacement.size() == 2);
  CHECK(e.negative.load.back() == doctest::Approx(4));
  const auto e2 = edem::first_cycle_envelope(d, P, {0.005});
  CHECK(e2.positive.displacement.size() == 3);
  CHECK(e2.positive.load.back() == doctest::Approx(3));
  using edem_test::expect_error;
  expect_error<std::invalid_argument>([&] { (void)edem::first_cycle_envelope(d, P, {1.5}); },
                                      {"repeat_tolerance", "[0, 1)"});
  const std::vector<double> bad{0, std::nan("")};
  expect_error<std::invalid_argument>(
      [&] {
        (void)edem::first_cycle_envelope(bad, std::vector<double>{0, 1});
      },
      {"displacement[1]", "finite"});
}

TEST_CASE("cyclic energy per loop equals the parallelogram area") {
  // stabilised elastic-perfectly-plastic loop: area 4 Py (A - dy)
  const double A = 0.03, dy = 0.005, Py = 2000;
  const double vx[] = {A, A - 2 * dy, -A, -A + 2 * dy, A};
  const double vy[] = {Py, -Py, -Py, Py, Py};
  std::vector<double> t, d, P;
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < 50; ++k) {
      const double w = k / 50.0;
      t.push_back(static_cast<double>(t.size()));
      d.push_back(vx[s] + w * (vx[s + 1] - vx[s]));
      P.push_back(vy[s] + w * (vy[s + 1] - vy[s]));
    }
  t.push_back(static_cast<double>(t.size()));
  d.push_back(A);
  P.push_back(Py);
  const auto W = edem::cumulative_work(d, P);
  CHECK(W.back() == doctest::Approx(4 * Py * (A - dy)).epsilon(1e-12));
  CHECK(edem::work_between(t, W, 0, t.back()) == doctest::Approx(4 * Py * (A - dy)));
  // half of the first segment (elastic unloading from +Py to 0 over dy): -Py dy / 2 ... and
  // the first half-sample interpolation
  CHECK(edem::work_between(t, W, 0, 25) == doctest::Approx(-Py * dy / 2).epsilon(1e-12));
  CHECK(edem::work_between(t, W, 0, 0.5) == doctest::Approx(0.5 * W[1]));
  edem_test::expect_error<std::invalid_argument>([&] { (void)edem::work_between(t, W, 2, 1); },
                                                 {"t0 <= t1"});
}
