// SPDX-License-Identifier: MIT
// Contact (docs/contact.md): the law against closed-form collisions, friction against the
// Coulomb block on an incline, momentum, a pile at rest, the broad phase against a brute
// force search, the Verlet skin against a list rebuilt every step, the springs' exclusion
// and its release on fracture, and thread-count independence.
//
// References, all independent of the code under test:
//  * linear spring-dashpot, free collision: restitution e for
//    zeta = -ln e / sqrt(pi^2 + ln^2 e) (the damped oscillator's half period);
//  * Hertz, undamped: contact time t_c = 2 delta_max / v0 * integral_0^1 du / sqrt(1 - u^2.5)
//    = (4/5) B(2/5, 1/2) delta_max / v0, delta_max = (5 m v0^2 / (4 k))^(2/5) (energy);
//  * a block sliding on an incline: a = g (sin theta - mu cos theta); sticking if
//    mu >= tan theta;
//  * pair lists: every pair by an O(n^2) double loop.

#include "../physics/physics_util.hpp"

#include <edem/edem.hpp>
#include <edem/io/checkpoint.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

namespace {

using edem::index_t;
using contact_rod = edem::spring<edem::axial, edem::linear>;
using contact_model3 =
    edem::model<double, 3, edem::no_damping, edem::central_difference, contact_rod>;
using contact_model2 =
    edem::model<double, 2, edem::no_damping, edem::central_difference, contact_rod>;
using vec3 = edem::vec<double, 3>;

edem::contact_params<double> contact_law(
    double kn, double e, double mu, edem::contact_normal normal = edem::contact_normal::linear) {
  edem::contact_params<double> c;
  c.normal = normal;
  c.kn = kn;
  c.restitution = e;
  c.friction = mu;
  return c;
}

/// A particle (m = 1 kg, r = 0.05 m) at speed v0 towards the ground plane z = 0; returns
/// the normal speed after it left and the time it touched [s].
std::pair<double, double> bounce(const edem::contact_params<double>& c, double v0, double dt) {
  contact_model3 m(dt);
  const index_t p = m.add_particle(vec3(0, 0, 0.0501), 1.0);
  m.enable_contact(c, 0.001);
  m.set_contact_radius(p, 0.05);
  m.add_contact_plane(vec3(0, 0, 0), vec3(0, 0, 1), c);
  m.set_velocity(p, vec3(0, 0, -v0));
  double touching = 0;
  bool left = false;
  for (int n = 0; n < 2000000 && !left; ++n) {
    m.step();
    if (m.contacts().touching_planes() > 0) touching += dt;
    left = touching > 0 && m.particles().position(p)[2] > 0.06;
  }
  REQUIRE(left);
  return {m.particles().velocity(p)[2], touching};
}

}  // namespace

TEST_CASE("contact: a particle bounces off the ground with the set restitution (linear)") {
  const double kn = 1e5;  // omega = 316 rad/s: contact ~ 10 ms, dt 1/1000 of it
  for (const double e : {0.3, 0.5, 0.8, 0.95, 1.0}) {
    const auto [v_out, t] = bounce(contact_law(kn, e, 0.0), 1.0, 1e-5);
    CAPTURE(e);
    CHECK(v_out == doctest::Approx(e).epsilon(0.01));
    // the damped half period: pi / (omega sqrt(1 - zeta^2))
    const double zeta = -std::log(e) / std::sqrt(M_PI * M_PI + std::log(e) * std::log(e));
    CHECK(t == doctest::Approx(M_PI / (std::sqrt(kn) * std::sqrt(1 - zeta * zeta))).epsilon(0.01));
  }
}

TEST_CASE("contact: two particles collide head-on with the set restitution (m_eff)") {
  for (const double ratio : {1.0, 3.0}) {  // unequal masses: the damping uses m1 m2 / (m1 + m2)
    contact_model2 m(1e-5);
    const index_t a = m.add_particle(edem::vec<double, 2>(-0.06, 0), 1.0);
    const index_t b = m.add_particle(edem::vec<double, 2>(0.06, 0), ratio);
    m.enable_contact(contact_law(1e5, 0.6, 0.0), 0.002);
    m.set_contact_radius(a, 0.05);
    m.set_contact_radius(b, 0.05);
    m.set_velocity(a, edem::vec<double, 2>(1, 0));
    m.set_velocity(b, edem::vec<double, 2>(-1, 0));
    for (int n = 0; n < 6000; ++n) m.step();
    const double v_rel = m.particles().velocity(b)[0] - m.particles().velocity(a)[0];
    CAPTURE(ratio);
    CHECK(m.contacts().touching_pairs() == 0);
    CHECK(v_rel == doctest::Approx(0.6 * 2.0).epsilon(0.01));
  }
}

TEST_CASE("contact: a mass changed after the list was built sets the damping of the next impact") {
  // the effective mass and the dashpot are cached per pair and plane contact: a mass set
  // between steps must reach them, or the restitution would follow the old mass (here the
  // dashpot of m_eff = 0.5 kg against 0.83 kg: e = 0.6 would become about 0.67)
  contact_model2 m(1e-5);
  const index_t a = m.add_particle(edem::vec<double, 2>(-0.06, 0), 1.0);
  const index_t b = m.add_particle(edem::vec<double, 2>(0.06, 0), 1.0);
  m.enable_contact(contact_law(1e5, 0.6, 0.0), 0.05);  // a skin wide enough to list them apart
  m.set_contact_radius(a, 0.05);
  m.set_contact_radius(b, 0.05);
  m.set_velocity(a, edem::vec<double, 2>(1, 0));
  m.set_velocity(b, edem::vec<double, 2>(-1, 0));
  for (int n = 0; n < 10; ++n) m.step();  // listed, not yet touching
  REQUIRE(m.contacts().pairs().size() == 1);
  REQUIRE(m.contacts().touching_pairs() == 0);
  m.set_mass(b, 5.0);
  m.set_velocity(b, edem::vec<double, 2>(-1, 0));
  for (int n = 0; n < 6000; ++n) m.step();
  const double v_rel = m.particles().velocity(b)[0] - m.particles().velocity(a)[0];
  CHECK(m.contacts().touching_pairs() == 0);
  CHECK(v_rel == doctest::Approx(0.6 * 2.0).epsilon(0.01));
}

TEST_CASE("contact: a mass changed in flight sets the damping of its next ground impact") {
  // the plane contact's dashpot is cached per particle and plane: with the 1 kg dashpot on
  // 5 kg the damping ratio would be 1/sqrt(5) of the set one and e = 0.6 would become 0.80
  contact_model3 m(1e-5);
  const index_t p = m.add_particle(vec3(0, 0, 0.06), 1.0);
  // a skin wide enough that the list is not rebuilt (which refreshes the caches) before
  // the impact: 10 mm to fall, half the skin 25 mm
  m.enable_contact(contact_law(1e5, 0.6, 0.0), 0.05);
  m.set_contact_radius(p, 0.05);
  m.add_contact_plane(vec3(0, 0, 0), vec3(0, 0, 1), contact_law(1e5, 0.6, 0.0));
  m.set_velocity(p, vec3(0, 0, -1));
  for (int n = 0; n < 10; ++n) m.step();  // the caches are built, not yet touching
  REQUIRE(m.contacts().touching_planes() == 0);
  const auto builds = m.contacts().builds();
  m.set_mass(p, 5.0);
  bool touched = false;
  for (int n = 0; n < 200000 && !(touched && m.contacts().touching_planes() == 0); ++n) {
    m.step();
    touched = touched || m.contacts().touching_planes() > 0;
  }
  REQUIRE(touched);
  CHECK(m.contacts().builds() == builds);
  CHECK(m.contacts().touching_planes() == 0);
  CHECK(m.particles().velocity(p)[2] == doctest::Approx(0.6).epsilon(0.01));
}

TEST_CASE("contact: undamped Hertzian impact lasts the closed-form contact time") {
  const double kh = 1e7, v0 = 0.5, mass = 1.0;  // F = kh delta^1.5 [N]
  const auto [v_out, t] = bounce(contact_law(kh, 1.0, 0.0, edem::contact_normal::hertz), v0, 1e-6);
  const double delta_max = std::pow(5 * mass * v0 * v0 / (4 * kh), 0.4);
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);  // B(2/5, 1/2)
  CHECK(t == doctest::Approx(0.8 * beta * delta_max / v0).epsilon(0.01));
  CHECK(v_out == doctest::Approx(v0).epsilon(1e-3));  // elastic: no energy lost
}

TEST_CASE("contact: a block on an incline slides at g (sin - mu cos) or sticks") {
  const double theta = M_PI / 6, g = 9.81, mass = 0.2, r = 0.02, kn = 2e4;
  const vec3 normal(-std::sin(theta), 0, std::cos(theta));
  const vec3 down_slope(std::cos(theta), 0, std::sin(theta));  // -down_slope points downhill
  for (const double mu : {0.0, 0.2, 0.4, 0.7}) {
    contact_model3 m(2e-5);
    const double sag = mass * g * std::cos(theta) / kn;  // static overlap
    const index_t p = m.add_particle(vec3((r - sag) * normal), mass);
    const auto c = contact_law(kn, 0.3, mu);
    m.enable_contact(c, 0.002);
    m.set_contact_radius(p, r);
    m.add_contact_plane(vec3::Zero(), normal, c);
    m.set_gravity(vec3(0, 0, -g));
    const auto along = [&] { return -m.particles().velocity(p).dot(down_slope); };
    for (int n = 0; n < 10000; ++n) m.step();  // 0.2 s: the tangential spring has yielded
    const double v1 = along();
    const vec3 x1 = m.particles().position(p);
    for (int n = 0; n < 15000; ++n) m.step();  // 0.3 s more
    const double v2 = along();
    CAPTURE(mu);
    REQUIRE(m.contacts().touching_planes() == 1);
    if (mu < std::tan(theta)) {
      const double a = g * (std::sin(theta) - mu * std::cos(theta));
      CHECK((v2 - v1) / 0.3 == doctest::Approx(a).epsilon(0.01));
    } else {
      // sticks. Gravity acts at once on an unstretched tangential spring: like a suddenly
      // applied load it overshoots (at most to twice the static stretch, undamped) and the
      // dashpot's share may slip it a little on the way; then it stays put.
      const double kt = c.tangential_stiffness_ratio * kn;
      const double stretch = mass * g * std::sin(theta) / kt;
      const double moved = -(m.particles().position(p) - vec3((r - sag) * normal)).dot(down_slope);
      CHECK(std::abs(v2) < 1e-9);
      CHECK((m.particles().position(p) - x1).norm() < 1e-4 * stretch);
      CHECK(moved > 0.99 * stretch);
      CHECK(moved < 2 * stretch);
    }
  }
}

TEST_CASE("contact: two colliding chains conserve linear momentum") {
  contact_model3 m(1e-5);
  std::vector<index_t> all;
  for (int chain = 0; chain < 2; ++chain) {
    const double x0 = chain == 0 ? -0.35 : 0.05, y0 = chain == 0 ? 0.0 : 0.03;  // off-centre
    index_t prev = -1;
    for (int k = 0; k < 3; ++k) {
      const index_t p = m.add_particle(vec3(x0 + 0.1 * k, y0, 0.01 * k), 1.0 + 0.5 * chain);
      if (prev >= 0) m.add<contact_rod>({prev, p}, {2e4});
      prev = p;
      all.push_back(p);
    }
  }
  m.enable_contact(contact_law(5e4, 0.5, 0.4), 0.01);
  for (const index_t p : all) {
    m.set_contact_radius(p, 0.05);
    m.set_velocity(p, vec3(p < 3 ? 1.0 : -1.5, p < 3 ? 0.1 : 0.0, 0));
  }
  const auto momentum = [&] {
    vec3 sum = vec3::Zero();
    double scale = 0;
    for (const index_t p : all) {
      const double mp = m.particles().mass[static_cast<std::size_t>(p)];
      sum += mp * m.particles().velocity(p);
      scale += mp * m.particles().velocity(p).norm();
    }
    return std::make_pair(sum, scale);
  };
  const auto [p0, scale] = momentum();
  std::size_t touched = 0;
  const vec3 v_before = m.particles().velocity(2);
  for (int n = 0; n < 20000; ++n) {
    m.step();
    touched = std::max(touched, m.contacts().touching_pairs());
  }
  CHECK(touched > 0);
  CHECK((m.particles().velocity(2) - v_before).norm() > 0.1);  // the collision did something
  // internal forces only: each contact force acts on both particles with opposite signs
  CHECK((momentum().first - p0).norm() < 1e-12 * scale);
}

namespace {
/// Random particles in a box, with radius 0 (no contact) for some; returns radii.
std::vector<double> scatter_particles(contact_model3& m, edem_physics::splitmix& rng, int n,
                                      double box, double r0) {
  std::vector<double> radius;
  for (int k = 0; k < n; ++k) {
    const vec3 x(box * rng.symmetric(), box * rng.symmetric(), box * rng.symmetric());
    m.add_particle(x, 1.0);
    const double r = rng.symmetric() < -0.8 ? 0.0 : r0 * (1.0 + 0.5 * rng.symmetric());
    radius.push_back(r);
  }
  return radius;
}
}  // namespace

TEST_CASE("contact: the grid finds every pair a brute-force search finds, each once") {
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    edem_physics::splitmix rng(seed);
    contact_model3 m(1e-4);
    const int n = 50 + static_cast<int>(seed * 17 % 300);
    const double box = seed % 3 == 0 ? 0.2 : 1.0;  // dense and sparse sets
    const double skin = 0.01 * static_cast<double>(seed % 5);
    const auto radius = scatter_particles(m, rng, n, box, 0.04);
    if (seed % 4 == 0) m.add_particle(vec3(1e6, -3e5, 2e4), 1.0);  // one far away
    // a few springs: their pairs are excluded
    std::set<std::pair<index_t, index_t>> joined;
    for (int k = 0; k + 1 < n; k += 7) {
      m.add<contact_rod>({k, k + 1}, {1.0});
      joined.insert({k, k + 1});
    }
    m.enable_contact(contact_law(1e3, 0.5, 0.3), skin);
    for (index_t i = 0; i < n; ++i) m.set_contact_radius(i, radius[static_cast<std::size_t>(i)]);
    if (seed % 4 == 0) m.set_contact_radius(n, 0.04);
    m.allow_unstable_dt();
    m.evaluate_forces();  // builds the list

    std::vector<edem::detail::contact_pair> expected;
    const auto& p = m.particles();
    for (index_t i = 0; i < p.size(); ++i)
      for (index_t j = i + 1; j < p.size(); ++j) {
        const double ri = m.contacts().radius(i), rj = m.contacts().radius(j);
        if (ri == 0 || rj == 0 || joined.count({i, j})) continue;
        if ((p.position(j) - p.position(i)).norm() < ri + rj + skin) expected.push_back({i, j});
      }
    CAPTURE(seed);
    CHECK(m.contacts().pairs() == expected);  // same pairs, sorted, none twice
    CHECK(!expected.empty());
  }
}

namespace {
/// A pile: particles on a jittered lattice above the ground of a box with four walls.
template <class Model>
void fill_box(Model& m, int per_side, int layers, double r, double mass, double mu,
              std::uint64_t seed) {
  edem_physics::splitmix rng(seed);
  const auto c = contact_law(2e4, 0.4, mu);
  m.enable_contact(c, 0.2 * r);
  const double pitch = 2.2 * r, half = per_side * pitch / 2;
  for (int l = 0; l < layers; ++l)
    for (int a = 0; a < per_side; ++a)
      for (int b = 0; b < per_side; ++b) {
        const vec3 x(-half + (a + 0.5) * pitch + 0.1 * r * rng.symmetric(),
                     -half + (b + 0.5) * pitch + 0.1 * r * rng.symmetric(),
                     r * 1.05 + l * pitch + 0.1 * r * rng.symmetric());
        const index_t p = m.add_particle(x, mass);
        m.set_contact_radius(p, r);
      }
  m.add_contact_plane(vec3::Zero(), vec3(0, 0, 1), c);
  for (int k = 0; k < 2; ++k)
    for (const double side : {-1.0, 1.0}) {
      vec3 normal = vec3::Zero();
      normal[k] = -side;
      m.add_contact_plane(side * half * vec3::Unit(k), normal, c);
    }
  m.set_gravity(vec3(0, 0, -9.81));
}
}  // namespace

TEST_CASE("contact: a pile comes to rest and its overlaps stop growing") {
  contact_model3 m(1e-4);  // no particle damping: the contacts' own dissipate
  const double r = 0.01, mass = 0.01;
  fill_box(m, 4, 4, r, mass, 0.5, 7);
  const double total_weight = 64 * mass * 9.81;
  const auto max_overlap = [&] {
    double worst = 0;
    const auto& c = m.contacts();
    const auto& p = m.particles();
    for (const auto& [i, j] : c.pairs())
      worst = std::max(worst, c.radius(i) + c.radius(j) - (p.position(j) - p.position(i)).norm());
    for (index_t i = 0; i < p.size(); ++i) worst = std::max(worst, r - p.position(i)[2]);
    return worst;
  };
  m.run(15000);  // 1.5 s
  const double at_rest = max_overlap();
  m.run(5000);
  const double later = max_overlap();
  CHECK(m.kinetic_energy() < 1e-6 * total_weight * r);
  CHECK(later > 0);
  CHECK(later <= at_rest * 1.01 + 1e-12);
  CHECK(later < 2 * total_weight / 2e4);        // far below the whole weight on one contact
  CHECK(m.contacts().touching_planes() >= 16);  // the bottom layer stands on the ground
}

TEST_CASE("contact: the Verlet skin gives the same bits as a list rebuilt every step") {
  // Pairs listed but apart add exactly zero, so a skin may change the list, never the forces.
  contact_model3 with_skin(1e-4), no_skin(1e-4);
  fill_box(with_skin, 3, 3, 0.01, 0.01, 0.4, 3);
  fill_box(no_skin, 3, 3, 0.01, 0.01, 0.4, 3);
  no_skin.enable_contact(no_skin.contacts().params(), 0.0);  // moved > 0: rebuilt each step
  with_skin.run(4000);
  no_skin.run(4000);
  CHECK(with_skin.contacts().builds() < 400);
  CHECK(no_skin.contacts().builds() > 3000);
  CHECK(with_skin.particles().x == no_skin.particles().x);
  CHECK(with_skin.particles().v == no_skin.particles().v);
}

TEST_CASE("contact: an intact spring's nodes do not touch, after fracture they do") {
  using fragile = edem::spring<edem::axial, edem::trilinear>;
  using model = edem::model<double, 2, edem::no_damping, edem::central_difference, fragile>;
  model m(1e-5);
  const index_t a = m.add_particle(edem::vec<double, 2>(0, 0), 1.0);
  const index_t b = m.add_particle(edem::vec<double, 2>(0.08, 0), 1.0);  // overlap 0.02 m
  // breaks at |d| >= 0.01 m; P1 = 10 N at 1 mm
  m.add<fragile>({a, b}, {0.001, 10.0, 0.005, 20.0, 0.01, 15.0});
  m.enable_contact(contact_law(1e4, 1.0, 0.0), 0.0);
  m.set_contact_radius(a, 0.05);
  m.set_contact_radius(b, 0.05);
  m.step();
  CHECK(m.contacts().touching_pairs() == 0);  // joined: no contact force
  CHECK(m.particles().velocity(a).norm() == 0.0);
  m.set_velocity(b, edem::vec<double, 2>(-2.0, 0));  // crush the spring past D3
  for (int n = 0; n < 1000 && m.broken_count() == 0; ++n) m.step();
  REQUIRE(m.broken_count() == 1);
  m.step();
  CHECK(m.contacts().touching_pairs() == 1);  // the broken spring no longer keeps them apart
  CHECK(m.contact_energy() > 0);
}

TEST_CASE("contact: pairs overlapping where they were built are excluded on request") {
  // three particles built overlapping (a joint where member ends meet), a fourth apart
  for (const bool exclude : {false, true}) {
    contact_model3 m(1e-5);
    const index_t a = m.add_particle(vec3(0, 0, 0), 1.0);
    const index_t b = m.add_particle(vec3(0.01, 0, 0), 1.0);
    const index_t c = m.add_particle(vec3(0, 0.01, 0), 1.0);
    const index_t d = m.add_particle(vec3(0.5, 0, 0), 1.0);
    m.enable_contact(contact_law(1e4, 1.0, 0.0), 0.01, exclude);
    for (const index_t i : {a, b, c, d}) m.set_contact_radius(i, 0.05);
    m.set_velocity(d, vec3(-1, 0, 0));  // d arrives later and is not excluded
    m.step();
    CAPTURE(exclude);
    CHECK(m.contacts().touching_pairs() == (exclude ? 0u : 3u));
    if (!exclude) continue;
    for (int n = 0; n < 60000 && m.contacts().touching_pairs() == 0; ++n) m.step();
    CHECK(m.contacts().touching_pairs() > 0);  // d hits b
    CHECK(m.particles().position(d)[0] < 0.2);
  }
}

TEST_CASE("contact: energy is conserved by elastic frictionless contacts (linear, Hertz)") {
  for (const auto normal : {edem::contact_normal::linear, edem::contact_normal::hertz}) {
    contact_model3 m(2e-6);
    edem_physics::splitmix rng(11);
    const auto c =
        contact_law(normal == edem::contact_normal::linear ? 2e4 : 2e6, 1.0, 0.0, normal);
    m.enable_contact(c, 0.002);
    for (int k = 0; k < 40; ++k) {
      const index_t p =
          m.add_particle(vec3(0.05 * (k % 4), 0.05 * (k / 4 % 4), 0.05 * (k / 16)), 0.01);
      m.set_contact_radius(p, 0.02);
      m.set_velocity(p, vec3(rng.symmetric(), rng.symmetric(), rng.symmetric()));
    }
    m.add_contact_plane(vec3(0, 0, -0.03), vec3(0, 0, 1), c);
    m.add_contact_plane(vec3(0, 0, 0.13), vec3(0, 0, -1), c);
    const auto energy = [&] { return m.kinetic_energy() + m.contact_energy(); };
    const double e0 = energy();
    double hits = 0, worst = 0;
    for (int n = 0; n < 50000; ++n) {  // 0.1 s: many collisions
      m.step();
      hits += static_cast<double>(m.contacts().touching_pairs());
      worst = std::max(worst, std::abs(energy() - e0));
    }
    CAPTURE(static_cast<int>(normal));
    CHECK(hits > 1000);
    // leapfrog: kinetic energy from half-step velocities is O(dt) off the true one during a
    // contact, and the error does not accumulate
    CHECK(worst < 5e-4 * e0);
  }
}

TEST_CASE("contact: results are bit-identical on 1 and 2 threads") {
  contact_model3 one(1e-4), two(1e-4);
  fill_box(one, 6, 6, 0.01, 0.01, 0.5, 5);
  fill_box(two, 6, 6, 0.01, 0.01, 0.5, 5);
  two.set_threads(2, 0);  // parallel from the first pair
  one.run(3000);
  two.run(3000);
  CHECK(one.contacts().touching_pairs() > 100);
  CHECK(one.particles().x == two.particles().x);
  CHECK(one.particles().v == two.particles().v);
}

TEST_CASE("contact: bad contact input is refused with the value and what was expected") {
  contact_model3 m(1e-4);
  const index_t p = m.add_particle(vec3::Zero(), 1.0);
  CHECK_THROWS_WITH(m.enable_contact(contact_law(-1.0, 0.5, 0.3), 0.01),
                    "contact normal stiffness kn = -1: expected a finite value > 0");
  CHECK_THROWS_WITH(m.enable_contact(contact_law(1.0, 0.0, 0.3), 0.01),
                    "contact restitution e = 0: expected 0 < e <= 1");
  CHECK_THROWS_WITH(m.enable_contact(contact_law(1.0, 0.5, -0.1), 0.01),
                    "contact friction coefficient mu = -0.1: expected a finite value >= 0");
  CHECK_THROWS_WITH(m.set_contact_radius(p, std::nan("")),
                    "contact radius [m] = nan: expected a finite value >= 0");
  CHECK_THROWS_WITH(m.set_contact_radius(3, 0.1),
                    "contact particle index = 3: expected an index in [0, 1)");
  CHECK_THROWS_WITH(m.add_contact_plane(vec3::Zero(), vec3::Zero(), contact_law(1.0, 0.5, 0.3)),
                    "contact plane normal = (0, 0, 0): expected a finite non-zero vector");
}

namespace {
/// A pile of 27 particles with a breakable chain of three of them across the top (it
/// breaks as the pile settles), on the ground in a box: contacts, histories and fracture.
template <class Model>
void build_checkpoint_pile(Model& m) {
  using fragile = edem::spring<edem::axial, edem::trilinear>;
  fill_box(m, 3, 3, 0.01, 0.01, 0.5, 9);
  const index_t n = m.particles().size();
  for (index_t k = n - 3; k + 1 < n; ++k)
    m.template add<fragile>({k, k + 1}, {1e-4, 0.5, 3e-4, 0.8, 6e-4, 0.6});
  m.set_velocity(n - 1, vec3(0.5, 2.0, 0));  // along the chain: pulls it apart
}
}  // namespace

TEST_CASE("contact: checkpoint and resume are bit-identical through contacts") {
  using fragile = edem::spring<edem::axial, edem::trilinear>;
  using model = edem::model<double, 3, edem::no_damping, edem::central_difference, fragile>;
  model straight(1e-4), first(1e-4), resumed(1e-4);
  for (model* m : {&straight, &first, &resumed}) build_checkpoint_pile(*m);
  straight.run(5000);
  first.run(2000);
  REQUIRE(first.contacts().touching_pairs() > 0);
  const std::string bytes = edem::io::checkpoint_bytes(first);
  edem::io::restore_checkpoint(resumed, bytes);
  resumed.run(3000);
  CHECK(straight.broken_count() > 0);
  CHECK(resumed.broken_count() == straight.broken_count());
  CHECK(resumed.contacts().builds() == straight.contacts().builds());
  CHECK(resumed.contacts().pairs() == straight.contacts().pairs());
  CHECK(resumed.particles().x == straight.particles().x);
  CHECK(resumed.particles().v == straight.particles().v);
  CHECK(edem::io::checkpoint_bytes(resumed) == edem::io::checkpoint_bytes(straight));

  // another contact setup is another model: refused, the model unchanged
  model other(1e-4);
  build_checkpoint_pile(other);
  other.set_contact_radius(0, 0.011);
  const std::string before = edem::io::checkpoint_bytes(other);
  CHECK_THROWS_AS(edem::io::restore_checkpoint(other, bytes), edem::io::checkpoint_error);
  CHECK(edem::io::checkpoint_bytes(other) == before);
}
