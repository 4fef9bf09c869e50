// SPDX-License-Identifier: MIT
// The model's state mutators (docs/architecture.md section 2): each one's effect, its
// refusal of bad input (the message names the value and what was expected), and that a
// changed mass reaches the derived data (damping coefficient, stable-dt check) on the next
// step, against closed-form values.
#include <doctest/doctest.h>

#include <edem/edem.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace {
using normal = edem::spring<edem::axial, edem::linear>;
using V = edem::vec<double, 2>;
using undamped = edem::model<double, 2, edem::no_damping, edem::central_difference, normal>;
using viscous = edem::model<double, 2, edem::particle_viscous, edem::central_difference, normal>;
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_value = std::numeric_limits<double>::infinity();

/// The message of the std::invalid_argument that f throws ("" if it throws none).
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

/// Two particles 1 m apart, 2 kg and 3 kg, one spring of k = 1e4 N/m.
template <class Model>
void two_masses(Model& m) {
  m.add_particle(V(0, 0), 2.0);
  m.add_particle(V(1, 0), 3.0);
  m.template add<normal>({0, 1}, {1.0e4});
}
}  // namespace

TEST_CASE("mutators: set_position moves a particle and leaves x0, bad input is refused") {
  undamped m(1e-4);
  two_masses(m);
  m.set_position(1, V(1.25, -0.5));
  CHECK(m.particles().position(1) == V(1.25, -0.5));
  CHECK(m.particles().x0[2] == 1.0);  // the prescribed-motion reference stays
  CHECK(m.particles().position(0) == V(0, 0));
  m.evaluate_forces();  // the spring sees the new geometry: stretched by sqrt(1.8125) - 1
  const double L = std::sqrt(1.25 * 1.25 + 0.25);
  CHECK(m.particles().force(1).norm() == doctest::Approx(1.0e4 * (L - 1.0)).epsilon(1e-12));

  const std::string far = refusal([&] { m.set_position(2, V(0, 0)); });
  CHECK(contains(far, "particle index = 2: expected an index in [0, 2)"));
  CHECK(contains(refusal([&] { m.set_position(-1, V(0, 0)); }), "particle index = -1"));
  const std::string bad = refusal([&] { m.set_position(0, V(nan_value, 0)); });
  CHECK(contains(bad, "particle position [m] = (nan, 0): expected finite coordinates"));
  CHECK(m.particles().position(0) == V(0, 0));  // a refused call changes nothing
}

TEST_CASE("mutators: set_velocity sets the velocity the next step starts from") {
  undamped m(1e-3);
  m.add_particle(V(0, 0), 2.0);  // free, no force: x1 = x0 + dt v(1/2)
  m.add_particle(V(1, 0), 3.0);
  m.set_velocity(0, V(2.0, -4.0));
  CHECK(m.particles().velocity(0) == V(2.0, -4.0));
  m.step();
  CHECK(m.particles().position(0)[0] == doctest::Approx(2.0e-3).epsilon(1e-14));
  CHECK(m.particles().position(0)[1] == doctest::Approx(-4.0e-3).epsilon(1e-14));
  CHECK(m.particles().position(1) == V(1, 0));

  CHECK(contains(refusal([&] { m.set_velocity(5, V(0, 0)); }),
                 "particle index = 5: expected an index in [0, 2)"));
  CHECK(contains(refusal([&] { m.set_velocity(1, V(0, inf_value)); }),
                 "particle velocity [m/s] = (0, inf): expected finite components"));
}

TEST_CASE("mutators: set_mass and add_mass set mass and inverse mass, bad masses are refused") {
  undamped m(1e-4);
  two_masses(m);
  m.set_mass(0, 4.0);
  CHECK(m.particles().mass[0] == 4.0);
  CHECK(m.particles().inv_mass[0] == 0.25);
  m.add_mass(1, 1.0);
  CHECK(m.particles().mass[1] == 4.0);
  CHECK(m.particles().inv_mass[1] == 0.25);
  m.add_mass(1, -3.5);  // a negative addition is fine while the mass stays positive
  CHECK(m.particles().mass[1] == 0.5);
  CHECK(m.particles().inv_mass[1] == 2.0);

  for (const double bad : {0.0, -1.0, nan_value, inf_value}) {
    CAPTURE(bad);
    CHECK(contains(refusal([&] { m.set_mass(0, bad); }), "particle mass [kg] = "));
    CHECK(contains(refusal([&] { m.set_mass(0, bad); }), ": expected a finite value > 0"));
  }
  CHECK(contains(refusal([&] { m.set_mass(0, -1.0); }), "particle mass [kg] = -1: expected"));
  CHECK(contains(refusal([&] { m.set_mass(2, 1.0); }), "particle index = 2"));
  CHECK(contains(refusal([&] { m.add_mass(1, -0.5); }),
                 "particle mass after adding -0.5 kg [kg] = 0: expected a finite value > 0"));
  CHECK(contains(refusal([&] { m.add_mass(1, nan_value); }),
                 "added particle mass [kg] = nan: expected a finite value"));
  CHECK(contains(refusal([&] { m.add_mass(-1, 1.0); }), "particle index = -1"));
  CHECK(m.particles().mass[0] == 4.0);  // refused calls changed nothing
  CHECK(m.particles().mass[1] == 0.5);
}

TEST_CASE("mutators: a mass changed between steps changes C = 2 h sqrt(m k) on the next step") {
  const double h = 0.05, k = 1.0e4;
  viscous m(1e-4, {h});
  two_masses(m);
  m.fix(0);
  m.step();
  const auto& c = m.particles().damping;
  CHECK(c[1] == doctest::Approx(2 * h * std::sqrt(3.0 * k)).epsilon(1e-14));
  m.set_mass(1, 12.0);
  m.step();
  CHECK(c[1] == doctest::Approx(2 * h * std::sqrt(12.0 * k)).epsilon(1e-14));
  m.add_mass(1, 4.0);
  m.step();
  CHECK(c[1] == doctest::Approx(2 * h * std::sqrt(16.0 * k)).epsilon(1e-14));
  CHECK(c[0] == doctest::Approx(2 * h * std::sqrt(2.0 * k)).epsilon(1e-14));  // unchanged
}

TEST_CASE("mutators: a lighter mass makes the next step refuse a dt beyond 2 / sqrt(k / m)") {
  // one unknown (particle 1's x, its y fixed; particle 0 fixed): omega = sqrt(k / m) exactly
  const double k = 1.0e4;
  undamped m(0.02);  // below 2 / sqrt(k / 3) = 0.0346 s, above 2 / sqrt(k / 0.5) = 0.0141 s
  two_masses(m);
  m.fix(0);
  m.fix(1, 1);
  m.step();
  CHECK(m.stable_dt() == doctest::Approx(2.0 / std::sqrt(k / 3.0)).epsilon(1e-14));
  m.set_mass(1, 0.5);
  CHECK(m.stable_dt() == doctest::Approx(2.0 / std::sqrt(k / 0.5)).epsilon(1e-14));
  CHECK_THROWS_AS(m.step(), std::domain_error);
  m.set_mass(1, 3.0);
  CHECK_NOTHROW(m.step());
}

TEST_CASE("mutators: a spring added between steps reaches the damping of the next step") {
  // the model's own add() marks it for a rebuild: node 1 then sees k1 + k2
  const double h = 0.05, k1 = 1.0e4, k2 = 3.0e4;
  viscous m(1e-4, {h});
  two_masses(m);
  m.add_particle(V(2, 0), 1.0);
  m.step();
  CHECK(m.particles().damping[1] == doctest::Approx(2 * h * std::sqrt(3.0 * k1)).epsilon(1e-14));
  m.add<normal>({1, 2}, {k2});
  m.step();
  CHECK(m.particles().damping[1] ==
        doctest::Approx(2 * h * std::sqrt(3.0 * (k1 + k2))).epsilon(1e-14));
  CHECK(m.particles().damping[2] == doctest::Approx(2 * h * std::sqrt(1.0 * k2)).epsilon(1e-14));
}
