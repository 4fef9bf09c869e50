// SPDX-License-Identifier: MIT
// Closed-form checks of the model's derived data and supports: particle viscous damping on
// a node with two different springs, the stable-dt bound with a constrained neighbour, and
// the below_max roller (the mirror of the above_min case in test_constraints.cpp).
#include <doctest/doctest.h>

#include <edem/edem.hpp>

#include <cmath>

namespace {
using normal = edem::spring<edem::axial, edem::linear>;
using V = edem::vec<double, 2>;
}  // namespace

TEST_CASE(
    "damping: particle_viscous on a node with two springs k1 != k2 is 2 h sqrt(m (k1 + k2))") {
  // node 1 between nodes 0 and 2 on the x axis: each axial spring's node block is k n n^T,
  // largest eigenvalue k, so node 1 sees k1 + k2, the ends k1 and k2 (docs/method.md 2.3)
  const double h = 0.05, k1 = 3.0e5, k2 = 7.0e5, m0 = 2.0, m1 = 5.0, m2 = 0.5;
  edem::model<double, 2, edem::particle_viscous, edem::central_difference, normal> m(1e-5, {h});
  m.add_particle(V(-1, 0), m0);
  m.add_particle(V(0, 0), m1);
  m.add_particle(V(0.5, 0), m2);
  m.add<normal>({0, 1}, {k1});
  m.add<normal>({1, 2}, {k2});
  m.prepare();
  const auto& c = m.particles().damping;
  CHECK(c[1] == doctest::Approx(2 * h * std::sqrt(m1 * (k1 + k2))).epsilon(1e-14));
  CHECK(c[0] == doctest::Approx(2 * h * std::sqrt(m0 * k1)).epsilon(1e-14));
  CHECK(c[2] == doctest::Approx(2 * h * std::sqrt(m2 * k2)).epsilon(1e-14));
  CHECK(c[1] != doctest::Approx(2 * h * std::sqrt(m1 * k1)).epsilon(1e-3));  // both springs count
}

TEST_CASE(
    "stable dt: a free mass on a spring to a fixed, much lighter mass gives 2 / sqrt(k / m)") {
  // the only unknown is the free mass's x (its y is fixed too): omega = sqrt(k / m) exactly.
  // Counting the fixed mass's row would give sqrt(2 k / m_light), its column sqrt(2 k / m).
  const double k = 4.0e6, mass = 3.0, light = 1e-3;
  edem::model<double, 2, edem::no_damping, edem::central_difference, normal> m(1e-6);
  const auto a = m.add_particle(V(0, 0), light);
  const auto b = m.add_particle(V(1, 0), mass);
  m.add<normal>({a, b}, {k});
  m.fix(a);
  m.fix(b, 1);
  CHECK(m.omega_max_estimate() == doctest::Approx(std::sqrt(k / mass)).epsilon(1e-15));
  CHECK(m.stable_dt() == doctest::Approx(2.0 / std::sqrt(k / mass)).epsilon(1e-15));
}

TEST_CASE("constraints: a below_max roller stops a rising particle and lets it leave") {
  edem::model<double, 2, edem::no_damping, edem::central_difference, normal> m(0.01);
  const auto p = m.add_particle(V(0, 0), 1.0);
  m.set_gravity(V(0, 9.81));                              // "falls" upwards
  m.add_roller(p, 1, 1.0, edem::roller_side::below_max);  // may not go above y = 1
  m.run(200);  // rises 1 m in 0.45 s, then rests against the roller
  CHECK(m.particles().position(p)[1] == 1.0);
  CHECK(m.particles().velocity(p)[1] == 0.0);
  // pulled downwards, it leaves the roller freely
  m.set_gravity(V(0, -9.81));
  m.run(10);
  CHECK(m.particles().position(p)[1] < 1.0);
  CHECK(m.particles().position(p)[0] == 0.0);
}
