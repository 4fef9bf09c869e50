// SPDX-License-Identifier: MIT
// Every bad input of the core gives an exception that names the offending value and what
// was expected; a blown-up state stops the run naming step and particle.
#include <doctest/doctest.h>

#include "../support/expect_error.hpp"

#include <edem/edem.hpp>

#include <limits>
#include <stdexcept>
#include <string>

namespace {
using normal = edem::spring<edem::axial, edem::linear>;
using rotational = edem::spring<edem::angular, edem::linear>;
using nail = edem::spring<edem::slip, edem::linear>;
using model2 = edem::model<double, 2, edem::particle_viscous, edem::central_difference, normal,
                           rotational, nail>;
using V = edem::vec<double, 2>;
constexpr double qnan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

using edem_test::expect_error;
}  // namespace

TEST_CASE("bad particles are rejected with the value named") {
  model2 m(1e-5, {0.0});
  expect_error<std::invalid_argument>([&] { m.add_particle(V(0, 0), 0.0); },
                                      {"particle mass", "= 0", "> 0"});
  expect_error<std::invalid_argument>([&] { m.add_particle(V(0, 0), -2.5); },
                                      {"particle mass", "-2.5"});
  expect_error<std::invalid_argument>([&] { m.add_particle(V(0, 0), qnan); },
                                      {"particle mass", "nan"});
  expect_error<std::invalid_argument>([&] { m.add_particle(V(inf, 0), 1.0); },
                                      {"particle position", "inf", "finite"});
  CHECK(m.particles().size() == 0);  // nothing half-added
}

TEST_CASE("bad springs are rejected with the value named") {
  model2 m(1e-5, {0.0});
  const auto a = m.add_particle(V(0, 0), 1.0);
  const auto b = m.add_particle(V(1, 0), 1.0);
  const auto c = m.add_particle(V(2, 0), 1.0);
  const auto d = m.add_particle(V(0, 0), 1.0);  // coincides with a
  expect_error<std::invalid_argument>(
      [&] {
        m.add<normal>({a, 7}, {1.0});
      },
      {"spring node index", "7", "[0, 4)"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<normal>({-1, a}, {1.0});
      },
      {"spring node index", "-1"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<normal>({b, b}, {1.0});
      },
      {"repeated", "1", "distinct"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<rotational>({a, b, a}, {1.0});
      },
      {"repeated", "distinct"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<normal>({a, b}, {0.0});
      },
      {"stiffness k", "= 0", "> 0"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<normal>({a, b}, {-3.0});
      },
      {"stiffness k", "-3"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<normal>({a, b}, {qnan});
      },
      {"stiffness k", "nan"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<normal>({a, d}, {1.0});
      },
      {"rest length", "0", "must not coincide"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<normal>({a, b}, {1.0}, {-1.0});
      },
      {"rest length", "-1"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<rotational>({a, d, b}, {1.0});
      },
      {"arm", "must not coincide"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<rotational>({a, b, c}, {1.0}, edem::angular::from_angle(qnan));
      },
      {"theta0", "nan"});
  expect_error<std::invalid_argument>(
      [&] {
        m.add<nail>({a, d}, {1.0}, {V(qnan, 0)});
      },
      {"offset", "nan"});
  // a nail between coincident particles is fine: that is what nails are
  CHECK_NOTHROW(m.add<nail>({a, d}, {1.0}));
  CHECK(m.springs<normal>().size() == 0);
  CHECK(m.springs<rotational>().size() == 0);
  CHECK(m.springs<nail>().size() == 1);
}

TEST_CASE("bad constraints, loads, damping and dt are rejected") {
  model2 m(1e-5, {0.0});
  const auto a = m.add_particle(V(0, 0), 1.0);
  expect_error<std::invalid_argument>([&] { m.fix(3); }, {"particle index", "3"});
  expect_error<std::invalid_argument>([&] { m.fix(a, 2); }, {"coordinate index", "2", "0..1"});
  expect_error<std::invalid_argument>(
      [&] { m.add_roller(a, 1, qnan, edem::roller_side::below_max); }, {"roller bound", "nan"});
  expect_error<std::invalid_argument>([&] { m.prescribe(a, 0, {}); },
                                      {"prescribed displacement", "callable"});
  expect_error<std::invalid_argument>([&] { m.prescribe_velocity(a, 0, inf); },
                                      {"prescribed velocity", "inf"});
  m.fix(a, 0);
  expect_error<std::invalid_argument>([&] { m.fix(a, 0); }, {"fix: coordinate 0", "already fixed"});
  expect_error<std::invalid_argument>([&] { m.prescribe_velocity(a, 0, 1.0); },
                                      {"prescribe: coordinate 0", "already fixed or prescribed"});
  m.prescribe_velocity(a, 1, 1.0);
  expect_error<std::invalid_argument>([&] { m.fix(a, 1); }, {"fix: coordinate 1", "prescribed"});
  expect_error<std::invalid_argument>([&] { m.add_load(5, V(1, 0)); }, {"load particle", "5"});
  expect_error<std::invalid_argument>([&] { m.add_load(a, V(qnan, 0)); }, {"nodal load", "nan"});
  expect_error<std::invalid_argument>([&] { m.set_gravity(V(0, inf)); }, {"gravity", "inf"});
  expect_error<std::invalid_argument>([&] { m.set_damping({-0.1}); },
                                      {"damping factor h", "-0.1", ">= 0"});
  expect_error<std::invalid_argument>([&] { m.set_dt(0.0); }, {"time step dt", "0", "> 0"});
  expect_error<std::invalid_argument>([&] { m.set_dt(qnan); }, {"time step dt", "nan"});
  expect_error<std::invalid_argument>([&] { model2 bad(-1.0, {0.0}); }, {"time step dt", "-1"});
}

TEST_CASE("a dt above the stable limit throws unless the user opts out") {
  // two unit masses, k = 100 N/m, one fixed: omega = 10 rad/s; Gershgorin on the free
  // coordinates (the fixed particle's rows and columns left out) gives omega^2 <= k/m
  // exactly -> dt limit 2/sqrt(100) = 0.2 s, below dt = 0.5 s
  model2 m(0.5, {0.0});
  const auto a = m.add_particle(V(0, 0), 1.0);
  const auto b = m.add_particle(V(1, 0), 1.0);
  m.add<normal>({a, b}, {100.0});
  m.fix(a);
  CHECK(m.stable_dt() == doctest::Approx(2.0 / std::sqrt(100.0)));
  expect_error<std::domain_error>([&] { m.step(); }, {"time step dt = 0.5", "stable limit"});
  CHECK(m.step_count() == 0);
  m.allow_unstable_dt();
  CHECK_NOTHROW(m.step());
  CHECK(m.step_count() == 1);
}

TEST_CASE("a blown-up state stops the run naming step and particle") {
  model2 m(0.5, {0.0});
  const auto a = m.add_particle(V(0, 0), 1.0);
  const auto b = m.add_particle(V(1, 0), 1.0);
  m.add<normal>({a, b}, {100.0});
  m.fix(a);
  m.set_velocity(b, V(1, 0));  // b moves
  m.allow_unstable_dt();       // dt = 0.5 s, 7x the limit: amplitude grows ~ 23x per step
  try {
    m.run(100000);
    FAIL("no exception");
  } catch (const edem::nonfinite_state& e) {
    CHECK(e.particle == b);
    CHECK(e.step > 10);
    CHECK(e.step < 1000);
    const std::string msg = e.what();
    CHECK(msg.find("step " + std::to_string(e.step)) != std::string::npos);
    CHECK(msg.find("particle 1") != std::string::npos);
  }
}
