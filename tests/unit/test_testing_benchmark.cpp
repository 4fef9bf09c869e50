// SPDX-License-Identifier: MIT
// edem/testing/benchmark.hpp without timing anything: what a kernel pass computes (one
// store's forces, added to the particles' forces), the counts a timing reports (springs,
// passes, fractures) and its per-spring arithmetic, against values worked out by hand.
#include <edem/damping/none.hpp>
#include <edem/integrators/central_difference.hpp>
#include <edem/kinematics/axial.hpp>
#include <edem/laws/linear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/model/model.hpp>
#include <edem/params/paper.hpp>
#include <edem/testing/benchmark.hpp>

#include <doctest/doctest.h>

namespace testing_benchmark {

using bar = edem::spring<edem::axial, edem::linear>;
using joint = edem::spring<edem::axial, edem::trilinear>;
using two_stores = edem::model<double, 2, edem::no_damping, edem::central_difference, bar, joint>;

/// a - b a linear bar (k = 100 N/m, L0 = 1 m), b - c a CN50 trilinear joint (L0 = 1 m).
two_stores make(double bar_stretch, double joint_stretch) {
  two_stores m(1e-3);
  const auto a = m.add_particle({0.0, 0.0}, 1.0);
  const auto b = m.add_particle({1.0, 0.0}, 1.0);
  const auto c = m.add_particle({2.0, 0.0}, 1.0);
  m.add<bar>({a, b}, {100.0});
  m.add<joint>({b, c}, edem::paper::cn50<double>());
  m.set_position(b, {1.0 + bar_stretch, 0.0});
  m.set_position(c, {2.0 + bar_stretch + joint_stretch, 0.0});
  return m;
}

TEST_CASE("testing::spring_count: the springs of every store") {
  auto m = make(0.0, 0.0);
  CHECK(edem::testing::spring_count(m) == 2u);
}

TEST_CASE("testing::kernel_pass: one store's forces, added to the particles' forces") {
  // bar stretched by 10 mm: 1 N pulling a and b together; joint stretched by 0.3 mm, on
  // CN50's first branch (D1 = 0.6 mm, P1 = 750 N): 375 N pulling b and c together
  auto m = make(0.01, 0.3e-3);
  m.evaluate_forces();
  const auto f = m.particles().f;  // both stores: a +1, b -1 + 375, c -375 (x components)
  CHECK(f[0] == doctest::Approx(1.0));
  CHECK(f[2] == doctest::Approx(-1.0 + 375.0));
  CHECK(f[4] == doctest::Approx(-375.0));
  CHECK(edem::testing::kernel_pass<bar>(m) == 0u);  // the bar's forces once more, no fracture
  CHECK(m.particles().f[0] == doctest::Approx(2.0));
  CHECK(m.particles().f[2] == doctest::Approx(-2.0 + 375.0));
  CHECK(m.particles().f[4] == doctest::Approx(-375.0));
  CHECK(m.particles().f[1] == 0.0);
  CHECK(m.particles().f[3] == 0.0);
}

TEST_CASE("testing::kernel_pass: a spring breaking in a pass is counted") {
  auto m = make(0.0, 10e-3);
  m.evaluate_forces();
  CHECK(edem::testing::kernel_pass<joint>(m) == 0u);
  m.set_position(2, {2.0 + 26e-3, 0.0});  // past D3 = 25 mm
  CHECK(edem::testing::kernel_pass<joint>(m) == 1u);
  CHECK(edem::testing::kernel_pass<joint>(m) == 1u);  // broken once: no second record
}

TEST_CASE("testing::time_kernel and time_step: the counts of a timing") {
  auto m = make(0.005, 5e-3);
  const auto k = edem::testing::time_kernel<joint>(m, 7);
  CHECK(k.springs == 1u);
  CHECK(k.passes == 7u);
  CHECK(k.broken == 0u);
  CHECK(k.seconds >= 0.0);
  // the joint pulled apart at 1 m/s, dt 1 ms: d grows by 1 mm a step and reaches D3 = 25 mm
  // within 25 steps, inside the 40 timed steps after the untimed one; the bar is held
  auto s = make(0.0, 5e-3);
  s.fix(0);
  s.fix(1);
  s.prescribe_velocity(2, 0, 1.0);
  s.fix(2, 1);
  const auto t = edem::testing::time_step(s, 40);
  CHECK(t.springs == 2u);
  CHECK(t.passes == 40u);
  CHECK(t.broken == 1u);
  CHECK(s.broken_count() == 1u);
}

TEST_CASE("testing::timing::ns_per_spring: seconds over passes times springs") {
  edem::testing::timing t;
  CHECK(t.ns_per_spring() == 0.0);  // nothing timed
  t.springs = 4;
  t.passes = 1000;
  t.seconds = 2e-3;  // 2 ms for 4000 spring evaluations: 500 ns each
  CHECK(t.ns_per_spring() == doctest::Approx(500.0));
}

}  // namespace testing_benchmark
