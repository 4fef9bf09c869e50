// SPDX-License-Identifier: MIT
// Physics validation 4 and 6: the stable time step.
//
// 4. The Gershgorin estimate `omega_max_estimate()` against the exact highest frequency of
//    small systems, the scheme's real limit dt = 2/omega_max (just above it the run blows
//    up, just below it stays bounded), and the refusal of a dt above `stable_dt()`.
// 6. An unstable run ends with `edem::nonfinite_state` naming the step and the particle.
//
// Exact omega_max: K by central finite differences of the model's forces
// (edem_physics::fd_stiffness, accurate to ~4e-11 relative with h = 1e-5 L), restricted to
// the free coordinates, and Eigen's SelfAdjointEigenSolver on M^-1/2 K M^-1/2.
//
// Lower bound. Gershgorin's theorem bounds every eigenvalue of M^-1 K by its largest
// absolute row sum, and the library's row sums (sum over springs of |K_e| row sums) are
// >= those of the assembled K: so omega_est >= omega_exact exactly; the 1e-9 margin covers
// the finite-difference error of the reference only.
//
// Upper bound 2 (the brief's). It is not a theorem for arbitrary systems (Gershgorin can be
// loose by a factor growing with the number of neighbours), but for these small systems the
// ratio is known: (a) two free particles of masses m1 < m2 on one spring: exact
// w^2 = k (1/m1 + 1/m2), estimate 2k/m1 at 45 degrees and at most (1 + sqrt 2) k / m1 at
// other angles (row sum 2k |n_x| (|n_x| + |n_y|) <= (1 + sqrt 2) k), so
// ratio <= sqrt((1 + sqrt 2) / (1 + m1/m2)) = 1.35 for m2 = 3 m1 (at 30 degrees:
// sqrt(2 * 0.866 * 1.366 / (4/3)) = 1.332); (b) a uniform fixed-end chain has its top mode
// the zig-zag, w^2 -> 4k/m, and the estimate is 4k/m (ratio -> 1); the alternating masses and
// graded stiffnesses below make it 1.21; (c), (d) are measured: 1.66 and 1.25 (see the
// MESSAGE). The bound 2 holds for all four with a margin of >= 20 %.
//
// Bounded run just below the limit. For a linear system each mode obeys
// x(n+1) = 2 c x(n) - x(n-1), c = 1 - (w dt)^2/2, so |x(n)| <= A with
// A^2 = (x0^2 + x1^2 - 2 c x0 x1) / (1 - c^2). From rest (v(-1/2) = 0) x1 = (2c - 1) x0 and
// A^2 = 2 x0^2 / (1 + c); the largest factor is the top mode's. In the M-norm (modes are
// M-orthonormal) ||u(n)||_M <= B ||u(0)||_M, B = sqrt(2 / (2 - (w_max dt)^2 / 2)),
// B = 5.025 at w_max dt = 1.96. The 1-D chain is exactly linear; the 2-D systems are linear
// up to relative O(|u|/L) <= 5e-6 (amplitude <= B * 1e-6 L); 1e-3 of slack allows that term
// two orders of magnitude of accumulation over the run. Just above (w dt = 2.04) the top mode
// has the real multiplier lambda = 1 - (w dt)^2/2 - sqrt(((w dt)^2/2 - 1)^2 - 1) = -1.49:
// from a random start it grows by 1e3 within ~ 20 steps (plus a few for its projection).

#include "physics_util.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using axial_spring = edem::spring<edem::axial, edem::linear>;
using angular_spring = edem::spring<edem::angular, edem::linear>;
using model = edem::model<double, 2, edem::no_damping, edem::central_difference, axial_spring,
                          angular_spring>;
using edem::index_t;

using edem_physics::flat_dof;

struct system_case {
  const char* name;
  std::function<model()> build;
  std::vector<std::size_t> fixed;  ///< flat indices of the coordinates the builder fixed
  bool exactly_linear;
};

std::vector<system_case> systems() {
  std::vector<system_case> out;
  // (a) two free particles, unequal masses, one spring at 30 degrees
  out.push_back(
      {"2-particle spring",
       [] {
         model m(1e-6);
         m.add_particle({0.0, 0.0}, 1.0);
         m.add_particle({std::cos(0.5235987755982988), std::sin(0.5235987755982988)}, 3.0);
         m.add<axial_spring>({0, 1}, {1.0e4});
         return m;
       },
       {},
       false});
  // (b) fixed-end chain along x, 4 free particles, varied masses and stiffnesses, y fixed
  out.push_back({"chain",
                 [] {
                   model m(1e-6);
                   for (int i = 0; i < 6; ++i) m.add_particle({1.0 * i, 0.0}, 1.0 + 0.5 * (i % 2));
                   for (int s = 0; s < 5; ++s)
                     m.add<axial_spring>({s, s + 1}, {1.0e4 * (1.0 + 0.1 * s)});
                   m.fix(0);
                   m.fix(5);
                   for (int i = 1; i < 5; ++i) m.fix(i, 1);
                   return m;
                 },
                 {flat_dof<2>(0, 0), flat_dof<2>(0, 1), flat_dof<2>(5, 0), flat_dof<2>(5, 1),
                  flat_dof<2>(1, 1), flat_dof<2>(2, 1), flat_dof<2>(3, 1), flat_dof<2>(4, 1)},
                 true});
  // (c) 2-D triangle of axial springs, pinned at 0, roller (y fixed) at 1
  out.push_back({"triangle",
                 [] {
                   model m(1e-6);
                   m.add_particle({0.0, 0.0}, 1.0);
                   m.add_particle({1.0, 0.0}, 2.0);
                   m.add_particle({0.5, 0.8660254037844386}, 1.5);
                   m.add<axial_spring>({0, 1}, {1.0e4});
                   m.add<axial_spring>({1, 2}, {2.0e4});
                   m.add<axial_spring>({2, 0}, {1.5e4});
                   m.fix(0);
                   m.fix(1, 1);
                   return m;
                 },
                 {flat_dof<2>(0, 0), flat_dof<2>(0, 1), flat_dof<2>(1, 1)},
                 false});
  // (d) three nodes, bent at B: two axial springs and a rotational spring at B; A fixed
  out.push_back({"3-node angular + axial",
                 [] {
                   model m(1e-6);
                   m.add_particle({0.0, 0.0}, 1.0);
                   m.add_particle({1.0, 0.2}, 1.2);
                   m.add_particle({2.0, 0.0}, 0.8);
                   m.add<axial_spring>({0, 1}, {1.0e4});
                   m.add<axial_spring>({1, 2}, {1.0e4});
                   m.add<angular_spring>({0, 1, 2}, {3.0e3});
                   m.fix(0);
                   return m;
                 },
                 {flat_dof<2>(0, 0), flat_dof<2>(0, 1)},
                 false});
  return out;
}

double exact_omega(model& m, const std::vector<std::size_t>& fixed) {
  const auto free = edem_physics::free_dofs(m.particles().x.size(), fixed);
  return edem_physics::omega_max_exact(m, free, 1e-5);
}

/// M-norm of the displacement from `rest` on the free coordinates.
double m_norm(const model& m, const std::vector<double>& rest,
              const std::vector<std::size_t>& free) {
  double s = 0.0;
  for (std::size_t r : free) {
    const double u = m.particles().x[r] - rest[r];
    s += m.particles().mass[r / 2] * u * u;
  }
  return std::sqrt(s);
}

/// Random displacement of amplitude 1e-6 m on the free coordinates, zero velocity.
void perturb(model& m, const std::vector<std::size_t>& free, std::uint64_t seed) {
  edem_physics::splitmix rng(seed);
  for (std::size_t r : free) {
    const auto [i, k] = edem_physics::split_dof<2>(r);
    auto x = m.particles().position(i);
    x[k] += 1e-6 * rng.symmetric();
    m.set_position(i, x);
  }
}

}  // namespace

TEST_CASE(
    "physics: Gershgorin omega_max_estimate is an upper bound within 2x of the exact omega_max") {
  for (const auto& sc : systems()) {
    model m = sc.build();
    const double exact = exact_omega(m, sc.fixed);
    const double estimate = m.omega_max_estimate();
    MESSAGE(std::string(sc.name) << ": omega exact " << exact << " rad/s, Gershgorin " << estimate
                                 << ", ratio " << estimate / exact << "; stable_dt "
                                 << m.stable_dt() << " s vs 2/omega " << 2.0 / exact << " s");
    CHECK(estimate >= exact * (1.0 - 1e-9));
    CHECK(estimate <= 2.0 * exact);
    CHECK(m.stable_dt() == doctest::Approx(2.0 / estimate).epsilon(1e-15));
  }
  // Closed form for (a): exact w^2 = k (1/m1 + 1/m2) (the only non-rigid mode).
  model m = systems()[0].build();
  CHECK(exact_omega(m, {}) == doctest::Approx(std::sqrt(1.0e4 * (1.0 + 1.0 / 3.0))).epsilon(1e-9));
}

TEST_CASE(
    "physics: central difference blows up just above dt = 2/omega_max and stays bounded just "
    "below") {
  const double wdt_hi = 1.02 * 2.0, wdt_lo = 0.98 * 2.0;
  const double B = std::sqrt(2.0 / (2.0 - wdt_lo * wdt_lo / 2.0));
  for (const auto& sc : systems()) {
    double exact = 0.0;
    {
      model m = sc.build();
      exact = exact_omega(m, sc.fixed);
    }
    const auto free = [&] {
      model m = sc.build();
      return edem_physics::free_dofs(m.particles().x.size(), sc.fixed);
    }();

    // just above the limit: grows without bound
    {
      model m = sc.build();
      const std::vector<double> rest = m.particles().x;
      perturb(m, free, 7);
      m.set_dt(wdt_hi / exact);
      m.allow_unstable_dt();
      const double u0 = m_norm(m, rest, free);
      double growth = 0.0;
      std::uint64_t steps = 0;
      bool threw = false;
      try {
        while (steps < 1000 && growth < 1e3) {
          m.step();
          ++steps;
          growth = m_norm(m, rest, free) / u0;
        }
      } catch (const edem::nonfinite_state&) {
        threw = true;
      }
      MESSAGE(std::string(sc.name)
              << ": dt = 1.02 * 2/omega: amplitude x" << growth << " after " << steps << " steps"
              << std::string(threw ? " (nonfinite_state)" : ""));
      CHECK((threw || growth >= 1e3));
      CHECK(steps <= 200);
    }
    // just below the limit: bounded by B ||u0||_M
    {
      model m = sc.build();
      const std::vector<double> rest = m.particles().x;
      perturb(m, free, 7);
      m.set_dt(wdt_lo / exact);
      m.allow_unstable_dt();  // 0.98 * 2/omega_exact is above the conservative stable_dt()
      const double u0 = m_norm(m, rest, free);
      double max_ratio = 0.0;
      for (int n = 0; n < 20000; ++n) {
        m.step();
        max_ratio = std::max(max_ratio, m_norm(m, rest, free) / u0);
      }
      MESSAGE(std::string(sc.name) << ": dt = 0.98 * 2/omega: max ||u||_M / ||u0||_M = "
                                   << max_ratio << " over 2e4 steps (linear bound " << B << ")");
      CHECK(max_ratio <= B * (sc.exactly_linear ? 1.0 + 1e-9 : 1.0 + 1e-3));
    }
  }
}

TEST_CASE("physics: a dt above stable_dt() is refused with std::domain_error naming the dt") {
  // System (a) with k = 2^14 N/m: the Gershgorin estimate is ~ sqrt(1.2 * 2 k / m1), stable
  // dt ~ 0.0101 s. Dyadic dt values print exactly, so the message can be matched literally.
  auto build = [](double dt) {
    model m(dt);
    m.add_particle({0.0, 0.0}, 1.0);
    m.add_particle({std::cos(0.5235987755982988), std::sin(0.5235987755982988)}, 3.0);
    m.add<axial_spring>({0, 1}, {16384.0});
    return m;
  };
  const double too_big = 0.015625;  // 2^-6
  const double fine = 0.0078125;    // 2^-7
  {
    model m = build(too_big);
    REQUIRE(m.stable_dt() < too_big);
    REQUIRE(m.stable_dt() > fine);
    bool threw = false;
    try {
      m.step();
    } catch (const std::domain_error& e) {
      threw = true;
      const std::string what = e.what();
      MESSAGE("message: " << what);
      CHECK(what.find("0.015625") != std::string::npos);
      CHECK(m.step_count() == 0);
    }
    CHECK(threw);
    // the same model with a stable dt runs
    m.set_dt(fine);
    CHECK_NOTHROW(m.step());
  }
  {
    model m = build(fine);
    CHECK_NOTHROW(m.run(10));
    // dt changed to an unstable value mid-run is refused at the next step
    m.set_dt(too_big);
    CHECK_THROWS_AS(m.step(), std::domain_error);
    CHECK(m.step_count() == 10);
  }
}

TEST_CASE("physics: an unstable run throws nonfinite_state naming the step and the particle") {
  // Particles 0 and 2 fixed; 1 on a soft spring to 0 (stable), 3 on a stiff spring to 2 with
  // w dt = 3 (leapfrog multiplier 1 - 9/2 - sqrt((9/2 - 1)^2 - 1) = -6.85 per step). The
  // first non-finite position must be particle 3's, in the step that produced it.
  using chain = edem::model<double, 2, edem::no_damping, edem::central_difference, axial_spring>;
  const double dt = 1e-3, w_stiff = 3.0 / dt, w_soft = 0.1 / dt;
  chain m(dt);
  m.add_particle({0.0, 0.0}, 1.0);
  m.add_particle({1.0, 0.0}, 1.0);
  m.add_particle({0.0, 5.0}, 1.0);
  m.add_particle({1.0, 5.0}, 2.0);
  m.add<axial_spring>({0, 1}, {w_soft * w_soft * 1.0});
  m.add<axial_spring>({2, 3}, {w_stiff * w_stiff * 2.0});
  m.fix(0);
  m.fix(2);
  m.allow_unstable_dt();
  m.set_position(1, m.particles().position(1) + edem::vec<double, 2>(1e-3, 0.0));
  m.set_position(3, m.particles().position(3) + edem::vec<double, 2>(1e-3, 0.0));

  auto all_finite = [&] {
    for (double x : m.particles().x)
      if (!std::isfinite(x)) return false;
    return true;
  };
  bool threw = false;
  std::uint64_t steps_before = 0;
  try {
    for (int n = 0; n < 100000; ++n) {
      REQUIRE(all_finite());  // the state before each step is finite ...
      steps_before = m.step_count();
      m.step();  // ... so the step that throws is the one that made it non-finite
    }
  } catch (const edem::nonfinite_state& e) {
    threw = true;
    MESSAGE("nonfinite_state: step " << e.step << ", particle " << e.particle << ": "
                                     << std::string(e.what()));
    CHECK(e.step == steps_before);
    CHECK(m.step_count() == steps_before + 1);
    CHECK(e.particle == 3);
    CHECK_FALSE(std::isfinite(m.particles().position(3).norm()));
    CHECK(std::isfinite(m.particles().position(1).norm()));
    const std::string what = e.what();
    CHECK(what.find("step " + std::to_string(e.step)) != std::string::npos);
    CHECK(what.find("particle 3") != std::string::npos);
    // It cannot have happened before the amplitude could overflow a double's square root
    // (~1.3e154, where |x|^2 overflows): growth 6.85 per step from 1e-3 needs more than
    // ln(1.3e157) / ln(6.85) = 188 steps.
    CHECK(e.step > 150);
  }
  CHECK(threw);
}
