// SPDX-License-Identifier: MIT
// Degenerate geometry in a running model: coincident nodes in an axial spring, straight and
// folded angle springs (theta = pi, theta near 0 and near 2 pi, folded back onto itself),
// zero slip in a nail. Each gives finite forces (checked against hand values) or a clear
// error at build time; a model made of them runs 1e4 steps without a non-finite value.
#include <doctest/doctest.h>

#include <edem/edem.hpp>

#include "../support/expect_error.hpp"

#include <cmath>
#include <numbers>

namespace {

using V = edem::vec<double, 2>;
using axial_spring = edem::spring<edem::axial, edem::linear>;
using angular_spring = edem::spring<edem::angular, edem::linear>;
using slip_spring = edem::spring<edem::slip, edem::linear>;
using joint_spring = edem::spring<edem::axial_component, edem::linear>;
using model_t = edem::model<double, 2, edem::no_damping, edem::central_difference, axial_spring,
                            angular_spring, slip_spring, joint_spring>;

bool all_finite(const std::vector<double>& v) {
  for (const double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

/// Three particles A, B (vertex), C with C at angle theta from BA, arms of 1 m and 2 m.
model_t angle_model(double theta, double theta0, double k) {
  model_t m(1e-4);
  m.add_particle(V(1, 0), 1.0);
  m.add_particle(V(0, 0), 1.0);
  m.add_particle(V(2 * std::cos(theta), 2 * std::sin(theta)), 1.0);
  m.add<angular_spring>({0, 1, 2}, {k}, edem::angular::from_angle(theta0));
  return m;
}

}  // namespace

TEST_CASE(
    "degenerate: axial spring with coincident nodes is refused at build, finite when nodes meet in "
    "a run") {
  model_t m(1e-4);
  m.add_particle(V(0, 0), 1.0);
  m.add_particle(V(0, 0), 1.0);
  edem_test::expect_error<std::invalid_argument>(
      [&] {
        m.add<axial_spring>({0, 1}, {100.0});
      },
      {"axial spring rest length L0", "must not coincide"});
  // explicit rest length: the spring exists with coincident nodes; no direction, no force
  m.add<axial_spring>({0, 1}, {100.0}, {0.5});
  m.evaluate_forces();
  CHECK(m.particles().f == std::vector<double>{0, 0, 0, 0});
  // nodes driven through each other: finite throughout, the spring acts again past the meeting
  m.set_velocity(0, V(1, 0));
  m.set_velocity(1, V(-1, 0));
  m.set_position(0, V(-0.25, 0));
  m.set_position(1, V(0.25, 0));
  for (int n = 0; n < 10000; ++n) {
    m.step();
    REQUIRE(all_finite(m.particles().x));
    REQUIRE(all_finite(m.particles().f));
  }
  // energy of the undamped pair stays bounded: |v| never exceeds the initial 1 m/s plus the
  // spring's potential release k (L0)^2 / 2 = 12.5 J -> |v| <= sqrt(1 + 12.5) < 3.7 m/s
  for (const double v : m.particles().v) CHECK(std::abs(v) < 3.7);
}

TEST_CASE("degenerate: straight angle spring (theta = pi) at rest has no force") {
  const double pi = std::numbers::pi;
  auto m = angle_model(pi, pi, 50.0);
  m.evaluate_forces();
  // cos(pi) and sin(pi) are rounded: the residual deformation is ~1e-16 rad, M ~ 50e-16 N m
  for (const double f : m.particles().f) CHECK(std::abs(f) < 1e-13);
  CHECK(std::abs(m.springs<angular_spring>().force[0]) < 1e-13);
}

TEST_CASE("degenerate: folded angle spring, theta near 0 and near 2 pi, forces by hand") {
  const double pi = std::numbers::pi;
  const double k = 50.0, theta0 = pi / 2;
  for (const double eps : {1e-3, 1e-9, 0.0}) {
    for (const double sign : {1.0, -1.0}) {
      CAPTURE(eps);
      CAPTURE(sign);
      // theta = +eps (just open) or -eps (= 2 pi - eps, folded past the arm)
      auto m = angle_model(sign * eps, theta0, k);
      m.evaluate_forces();
      const double d = sign * eps - theta0;  // in (-pi, pi]: no wrap
      const double M = k * d;
      CHECK(m.springs<angular_spring>().force[0] == doctest::Approx(M).epsilon(1e-12));
      // |F_A| = |M| / |a| (|a| = 1 m), |F_C| = |M| / |c| (|c| = 2 m), F_B = -(F_A + F_C)
      const auto& p = m.particles();
      CHECK(p.force(0).norm() == doctest::Approx(std::abs(M)).epsilon(1e-12));
      CHECK(p.force(2).norm() == doctest::Approx(std::abs(M) / 2).epsilon(1e-12));
      CHECK((p.force(0) + p.force(1) + p.force(2)).norm() < 1e-12 * std::abs(M));
    }
  }
}

TEST_CASE("degenerate: angle spring folded back onto itself (d = pi) is finite and pushes back") {
  const double pi = std::numbers::pi;
  // rest straight (theta0 = pi), C folded onto A's arm (theta = 0): the deformation is at the
  // wrap +-pi, the energy's discontinuity; either way round, |M| = k pi
  auto m = angle_model(0.0, pi, 50.0);
  m.evaluate_forces();
  CHECK(std::abs(m.springs<angular_spring>().force[0]) ==
        doctest::Approx(50.0 * pi).epsilon(1e-12));
  CHECK(all_finite(m.particles().f));
  // and it runs: 1e4 steps at 0.9 of the stable step, never NaN
  m.set_dt(0.9 * m.stable_dt());
  for (int n = 0; n < 10000; ++n) m.step();
  CHECK(all_finite(m.particles().x));
  CHECK(all_finite(m.particles().v));
}

TEST_CASE(
    "degenerate: angle spring with a zero-length arm is refused at build, finite when an arm "
    "collapses") {
  model_t m(1e-4);
  m.add_particle(V(0, 0), 1.0);
  m.add_particle(V(0, 0), 1.0);
  m.add_particle(V(1, 0), 1.0);
  edem_test::expect_error<std::invalid_argument>(
      [&] {
        m.add<angular_spring>({0, 1, 2}, {1.0});
      },
      {"angular spring arm |A - B|", "must not coincide"});
  m.add<angular_spring>({0, 1, 2}, {1.0}, edem::angular::from_angle(1.0));
  m.evaluate_forces();
  CHECK(all_finite(m.particles().f));
  CHECK(m.particles().force(0).isZero());  // no direction for the collapsed arm
}

TEST_CASE("degenerate: nail at exactly zero slip has zero force, tiny slips give k s") {
  const double k = 2.0e6;
  model_t m(1e-5);
  m.add_particle(V(0.3, 0.7), 0.1);
  m.add_particle(V(0.3, 0.7), 0.1);
  m.add<slip_spring>({0, 1}, {k});
  m.evaluate_forces();
  CHECK(m.particles().f == std::vector<double>{0, 0, 0, 0});
  CHECK(std::isfinite(m.stable_dt()));
  CHECK(m.stable_dt() > 0);
  // the isotropic zero-slip stiffness: omega_max = sqrt(2 k (1/m + 1/m)) by hand (Gershgorin
  // row sum 2k per coordinate, 1/m each) -> stable dt = 2 / sqrt(2 k / 0.1) (one node's row)
  CHECK(m.stable_dt() == doctest::Approx(2.0 / std::sqrt(2.0 * k / 0.1)).epsilon(1e-12));
  for (const double s : {1e-6, 1e-12, 1e-150, 1e-300, 0.0}) {
    CAPTURE(s);
    m.set_position(1, V(0.3 + s, 0.7 - s));
    m.evaluate_forces();
    REQUIRE(all_finite(m.particles().f));
    // force on j: -k s (vector), exact for a linear law; below ~1e-154 the slip's squared
    // norm underflows, the slip counts as zero and the force is 0 (it is < 1e-144 N anyway)
    // (the slip actually stored is the rounded difference of the positions, not s itself)
    const V slip = m.particles().position(1) - m.particles().position(0);
    const V expect = -k * slip;
    CHECK((m.particles().force(1) - expect).norm() <= 1e-12 * expect.norm() + 1e-140);
  }
}

TEST_CASE("degenerate: joint component between coincident nodes needs an explicit axis") {
  model_t m(1e-5);
  m.add_particle(V(1, 1), 1.0);
  m.add_particle(V(1, 1), 1.0);
  edem_test::expect_error<std::invalid_argument>(
      [&] {
        m.add<joint_spring>({0, 1}, {1e5});
      },
      {"axial_component node distance", "local_axes"});
  m.add<joint_spring>({0, 1}, {1e5}, edem::local_axes::axial<double, 2>(V(0, 1)));
  m.evaluate_forces();
  CHECK(m.particles().f == std::vector<double>{0, 0, 0, 0});
  edem_test::expect_error<std::invalid_argument>(
      [&] { (void)edem::local_axes::axial<double, 2>(V(0, 0)); }, {"local_axes member axis"});
}
