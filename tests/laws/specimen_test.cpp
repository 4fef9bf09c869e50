// SPDX-License-Identifier: MIT
// Joint specimens in a model (the paper's joint tests, docs/method.md section 5): a fixed node and
// a node driven by a prescribed displacement ramp, the spring force read from the store after
// every step and compared with Table 1 / Table 2 written out independently (law_test
// reference curves in kN and mm); the fracture event checked against the step where the
// deformation first reaches D3.
//
// The ramp is u(t_k) = k * du exactly (t_k = k dt with dt = 1/1024 s, a binary fraction, so
// the model's accumulated time is exact), hence the deformation in step k is known exactly.
#include "law_test_support.hpp"

#include <edem/edem.hpp>
#include <edem/laws/pentalinear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using nail = edem::spring<edem::slip, edem::trilinear>;
using clamp = edem::spring<edem::axial, edem::pentalinear>;
using cyclic_nail = edem::spring<edem::slip, edem::trilinear_with<edem::slip_pinching>>;
// one model type for all specimens (compile time)
using specimen_model =
    edem::model<double, 2, edem::no_damping, edem::central_difference, nail, clamp, cyclic_nail>;

constexpr double dt = 1.0 / 1024.0;  // s

struct spring_record {
  std::vector<double> d;  // m, deformation the forces of step k were evaluated at
  std::vector<double> P;  // N, spring force after step k
  edem::fracture_recorder<double> fractures;
  std::size_t broken_count = 0;
};

/// Runs a two-node specimen. `axis` 0: nodes coincident, node 1 driven along x (slip);
/// axis 1: node 1 at (0, L0), driven along y (axial). `path[k]` is the displacement in step k.
template <class Spring>
spring_record run_specimen(const typename Spring::law::template params<double>& p, double L0,
                           const std::vector<double>& path) {
  specimen_model m(dt);
  const int axis = L0 > 0 ? 1 : 0;
  m.add_particle({0, 0}, 1.0);
  m.add_particle({0, L0}, 1.0);
  m.add<Spring>({0, 1}, p);
  m.fix(0);
  m.fix(1, 1 - axis);
  m.prescribe(1, axis, [&path](double t) {
    const auto k = static_cast<std::size_t>(std::llround(t / dt));
    return path[std::min(k, path.size() - 1)];
  });
  spring_record r;
  for (std::size_t k = 0; k < path.size(); ++k) {
    m.step(r.fractures);
    r.d.push_back(L0 > 0 ? (L0 + path[k]) - L0 : std::abs(path[k]));
    r.P.push_back(m.springs<Spring>().force[0]);
  }
  r.broken_count = m.broken_count();
  return r;
}

std::vector<double> ramp(double du, std::size_t steps) {
  std::vector<double> u;
  for (std::size_t k = 0; k <= steps; ++k) u.push_back(static_cast<double>(k) * du);
  return u;
}

std::size_t first_at_or_past(const std::vector<double>& d, double limit) {
  for (std::size_t k = 0; k < d.size(); ++k)
    if (d[k] >= limit) return k;
  return d.size();
}

}  // namespace

TEST_CASE("specimen: CN50 nail joint driven to 40 mm slip reproduces Table 1 and breaks at D3") {
  const double du = 0.05e-3;  // 0.05 mm per step
  const auto p = edem::paper::cn50<double>();
  const auto r = run_specimen<nail>(p, 0.0, ramp(du, 800));  // 800 steps: 40 mm
  const double D3 = 25e-3;
  REQUIRE(p.d3 == doctest::Approx(D3));
  const std::size_t k_break = first_at_or_past(r.d, p.d3);
  REQUIRE(k_break < r.d.size());
  CHECK(r.d[k_break] >= D3 - 1e-15);
  CHECK(r.d[k_break - 1] < p.d3);

  // Table 1 point for point (hand values at D1, intermediate, D2, descending branch)
  CHECK(r.P[12] == doctest::Approx(750.0).epsilon(1e-9));    // 0.6 mm = D1
  CHECK(r.P[6] == doctest::Approx(375.0).epsilon(1e-9));     // 0.3 mm
  CHECK(r.P[156] == doctest::Approx(1250.0).epsilon(1e-9));  // 7.8 mm: 0.75 + 1.0 * 7.2/14.4
  CHECK(r.P[300] == doctest::Approx(1750.0).epsilon(1e-9));  // 15 mm = D2
  CHECK(r.P[400] == doctest::Approx(1500.0).epsilon(1e-9));  // 20 mm
  // every step against the independent Table 1 curve, zero from the fracture on
  for (std::size_t k = 0; k < r.d.size(); ++k) {
    CAPTURE(k);
    const double expected = k < k_break ? 1e3 * law_test::cn50_kN(r.d[k] * 1e3) : 0.0;
    CHECK(r.P[k] == doctest::Approx(expected).epsilon(1e-9).scale(1.0));
  }

  // the fracture event
  REQUIRE(r.fractures.events.size() == 1);
  const auto& e = r.fractures.events[0];
  CHECK(e.step == k_break);
  CHECK(e.time == doctest::Approx(static_cast<double>(k_break) * dt));
  CHECK(e.deformation >= D3 - 1e-15);
  CHECK(e.deformation == r.d[k_break]);
  CHECK(e.force_before == doctest::Approx(1e3 * law_test::cn50_kN(r.d[k_break - 1] * 1e3)));
  CHECK(e.force_before == doctest::Approx(1252.5).epsilon(1e-6));  // P(24.95 mm)
  CHECK(e.store == specimen_model::store_index<nail>);
  CHECK(e.nodes[0] == 0);
  CHECK(e.nodes[1] == 1);
  CHECK(r.broken_count == 1);
}

TEST_CASE("specimen: CN50 with another D3 breaks there (D3 is a parameter)") {
  const auto p = edem::paper::cn50<double>(30e-3);
  const auto r = run_specimen<nail>(p, 0.0, ramp(0.1e-3, 400));
  const std::size_t k_break = first_at_or_past(r.d, 30e-3);
  REQUIRE(r.fractures.events.size() == 1);
  CHECK(r.fractures.events[0].step == k_break);
  // descending branch now from (15, 1.75) to (30, 1.25): at 20 mm 1.75 - 0.5 * 5/15 kN
  CHECK(r.P[200] == doctest::Approx(1750.0 - 500.0 / 3.0).epsilon(1e-9));
}

TEST_CASE("specimen: C120 frame joint in tension reproduces Table 2 and breaks at D3") {
  const double L0 = 0.25;  // m, axial spring between sill node and column node
  const auto p = edem::paper::c120<double>();
  const auto r = run_specimen<clamp>(p, L0, ramp(0.05e-3, 500));  // to 25 mm
  const std::size_t k_break = first_at_or_past(r.d, 18e-3);
  REQUIRE(k_break < r.d.size());
  CHECK(r.P[10] == doctest::Approx(3200.0).epsilon(1e-9));   // 0.5 mm = D1
  CHECK(r.P[135] == doctest::Approx(5850.0).epsilon(1e-9));  // 6.75 mm
  CHECK(r.P[260] == doctest::Approx(8500.0).epsilon(1e-9));  // 13 mm = D2
  CHECK(r.P[310] == doctest::Approx(7250.0).epsilon(1e-9));  // 15.5 mm
  for (std::size_t k = 0; k < r.d.size(); ++k) {
    CAPTURE(k);
    const double expected = k < k_break ? 1e3 * law_test::c120_kN(r.d[k] * 1e3) : 0.0;
    CHECK(r.P[k] == doctest::Approx(expected).epsilon(1e-9).scale(1.0));
  }
  REQUIRE(r.fractures.events.size() == 1);
  const auto& e = r.fractures.events[0];
  CHECK(e.step == k_break);
  CHECK(e.deformation >= 18e-3 - 1e-15);
  CHECK(e.deformation == r.d[k_break]);
  CHECK(e.force_before == doctest::Approx(1e3 * law_test::c120_kN(r.d[k_break - 1] * 1e3)));
  CHECK(e.force_before == doctest::Approx(6025.0).epsilon(1e-6));  // P(17.95 mm)
  CHECK(e.store == specimen_model::store_index<clamp>);
}

TEST_CASE("specimen: C120 frame joint in compression (embedment), both continuations") {
  const double L0 = 0.25;
  for (const bool extend : {false, true}) {
    CAPTURE(extend);
    const auto p =
        edem::paper::c120<double>(extend ? edem::continuation::extend : edem::continuation::hold);
    const auto r = run_specimen<clamp>(p, L0, ramp(-0.05e-3, 600));  // to -30 mm
    CHECK(r.fractures.events.empty());
    CHECK(r.P[20] == doctest::Approx(-6000.0).epsilon(1e-9));                        // -1 mm
    CHECK(r.P[40] == doctest::Approx(-12000.0).epsilon(1e-9));                       // -2 mm = D4
    CHECK(r.P[180] == doctest::Approx(-18500.0).epsilon(1e-9));                      // -9 mm
    CHECK(r.P[320] == doctest::Approx(-25000.0).epsilon(1e-9));                      // -16 mm = D5
    CHECK(r.P[600] == doctest::Approx(extend ? -38000.0 : -25000.0).epsilon(1e-9));  // -30 mm
    for (std::size_t k = 0; k < r.d.size(); ++k) {
      CAPTURE(k);
      CHECK(
          r.P[k] ==
          doctest::Approx(1e3 * law_test::c120_kN(r.d[k] * 1e3, extend)).epsilon(1e-9).scale(1.0));
    }
  }
}

TEST_CASE("specimen: cyclic nail (slip_pinching) carries no force once broken") {
  // 0 -> 10 mm -> 2 mm -> 26 mm (fracture at 25) -> 5 mm -> 30 mm
  const auto u = law_test::path({0.0, 10e-3, 2e-3, 26e-3, 5e-3, 30e-3}, 0.1e-3);
  const auto r = run_specimen<cyclic_nail>(edem::paper::cn50<double>(), 0.0, u);
  const std::size_t k_break = first_at_or_past(r.d, 25e-3);
  REQUIRE(k_break < r.d.size());
  REQUIRE(r.fractures.events.size() == 1);
  CHECK(r.fractures.events[0].step == k_break);
  for (std::size_t k = k_break; k < r.d.size(); ++k) CHECK(r.P[k] == 0.0);
  // before it: never negative with slip kinematics, on the envelope at 10 mm
  for (std::size_t k = 0; k < k_break; ++k) CHECK(r.P[k] >= 0.0);
  const std::size_t k10 = law_test::find(u, 10e-3);
  CHECK(r.P[k10] == doctest::Approx(1e3 * law_test::cn50_kN(10.0)));
}
