// SPDX-License-Identifier: MIT
// Gravity, nodal loads, one-sided rollers and prescribed motion against hand solutions.
#include <doctest/doctest.h>

#include <edem/edem.hpp>

#include <cmath>

namespace {
using normal = edem::spring<edem::axial, edem::linear>;
using free_model = edem::model<double, 2, edem::no_damping, edem::central_difference, normal>;
using V = edem::vec<double, 2>;
}  // namespace

TEST_CASE("constraints: free fall under gravity is exact for the leapfrog scheme") {
  // constant acceleration: with v(-1/2) = v0 - g dt/2 the central-difference positions are
  // x_n = x0 + v0 t_n + g t_n^2 / 2 exactly (the scheme integrates quadratics exactly);
  // a spring-free particle needs a spring type in the model but none in use
  const double dt = 0.01, g = -9.81, v0 = 2.0;
  free_model m(dt);
  const auto p = m.add_particle(V(0, 10), 3.0);
  m.set_gravity(V(0, g));
  m.set_velocity(p, V(0, v0 - g * dt / 2));
  for (int n = 1; n <= 200; ++n) {
    m.step();
    const double t = n * dt;
    CHECK(m.particles().position(p)[1] ==
          doctest::Approx(10 + v0 * t + g * t * t / 2).epsilon(1e-12));
  }
  CHECK(m.particles().position(p)[0] == 0.0);
}

TEST_CASE("constraints: a nodal load with a time factor accelerates as F(t)/m") {
  // F(t) = F0 * t: v(t) = F0 t^2 / (2 m) is the exact velocity; the half-step velocity
  // v(n+1/2) = sum_k dt F(t_k)/m = F0 dt^2 n (n + 1) / (2 m) from v(-1/2) = 0 (hand sum)
  const double dt = 0.01, F0 = 4.0, mass = 2.0;
  free_model m(dt);
  const auto p = m.add_particle(V(0, 0), mass);
  m.add_load(p, V(F0, 0), [](double t) { return t; });
  const int steps = 100;
  m.run(steps);
  const double n = steps - 1;  // last force evaluated at t = (steps - 1) dt
  CHECK(m.particles().velocity(p)[0] ==
        doctest::Approx(F0 * dt * dt * n * (n + 1) / (2 * mass)).epsilon(1e-12));
}

TEST_CASE("constraints: loads added during a run act from the next step, in either assembly") {
  // 600 free particles (three of the buffered assembly's 256-particle blocks); after 50
  // steps a constant load on particle 550, then loads on particles 3 and 550 again (added
  // out of particle order, in other blocks: the buffered assembly applies each block's loads
  // from the list sorted by particle). From the step after each add, v grows by F dt / m
  // per step (hand sum); every other particle stays at rest.
  auto check = [](auto& m, edem::assembly a) {
    const double dt = 0.01, F0 = 3.0, F1 = -5.0, mass = 2.0;
    for (int i = 0; i < 600; ++i) m.add_particle(V(i, 0), mass);
    m.set_assembly(a);
    m.run(50);
    m.add_load(550, V(F0, 0));
    m.run(10);
    m.add_load(3, V(0, F1));
    m.add_load(550, V(F0, 0));  // a second load on the same particle adds
    m.run(20);
    CHECK(m.particles().velocity(550)[0] ==
          doctest::Approx(F0 * dt * (10 + 2 * 20) / mass).epsilon(1e-12));
    CHECK(m.particles().velocity(3)[1] == doctest::Approx(F1 * dt * 20 / mass).epsilon(1e-12));
    CHECK(m.particles().velocity(3)[0] == 0.0);
    double others = 0;
    for (int i = 0; i < 600; ++i)
      if (i != 3 && i != 550) others += m.particles().velocity(i).norm();
    CHECK(others == 0.0);
  };
  for (const auto a : {edem::assembly::buffered, edem::assembly::scatter}) {
    CAPTURE(static_cast<int>(a));
    free_model cd(0.01);  // central difference: forces at the start of each step
    check(cd, a);
    // velocity Verlet: a step kicks with (F(t) + F(t + dt)) / 2, F(t) formed at the end of
    // the previous step, so a load added between steps must enter that F(t) too
    edem::model<double, 2, edem::no_damping, edem::velocity_verlet, normal> vv(0.01);
    check(vv, a);
  }
}

TEST_CASE("constraints: a one-sided roller stops a falling particle and lets it leave") {
  free_model m(0.01);
  const auto p = m.add_particle(V(0, 1), 1.0);
  m.set_gravity(V(0, -9.81));
  m.add_roller(p, 1, 0.0, edem::roller_side::above_min);  // may not go below y = 0
  m.run(200);  // falls 1 m in 0.45 s, then rests on the roller
  CHECK(m.particles().position(p)[1] == 0.0);
  CHECK(m.particles().velocity(p)[1] == 0.0);
  // pulled upwards, it leaves the roller freely
  m.set_gravity(V(0, 9.81));
  m.run(10);
  CHECK(m.particles().position(p)[1] > 0.0);
}

TEST_CASE("constraints: prescribed motion drives a node and its reaction is the spring force") {
  // node b is driven at 1 mm/s; node a is fixed; the spring's tension equals k * u(t)
  // because both nodes follow prescribed positions exactly
  const double k = 1000.0, dt = 1e-3;
  free_model m(dt);
  const auto a = m.add_particle(V(0, 0), 1.0);
  const auto b = m.add_particle(V(1, 0), 1.0);
  const auto s = m.add<normal>({a, b}, {k});
  m.fix(a);
  m.prescribe_velocity(b, 0, 1e-3);
  m.fix(b, 1);
  m.run(500);
  const double t = m.time();
  CHECK(m.particles().position(b)[0] == doctest::Approx(1 + 1e-3 * t).epsilon(1e-14));
  CHECK(m.particles().velocity(b)[0] == doctest::Approx(1e-3).epsilon(1e-9));
  // the last force was evaluated at t - dt
  CHECK(m.springs<normal>().force[s] == doctest::Approx(k * 1e-3 * (t - dt)).epsilon(1e-9));
}
