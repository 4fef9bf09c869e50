// SPDX-License-Identifier: MIT
// Property tests over seeded random valid models: 2-D jittered lattices with random masses,
// axial and angular linear springs, random initial velocities and nodal loads.
//
// 1. Momentum balance (undamped, free-floating, constant nodal loads F_k): the leapfrog
//    gives sum m v(n+1/2) = sum m v(-1/2) + (n+1) dt sum F_k exactly, because the internal
//    forces of every spring sum to zero; only rounding remains.
// 2. Energy balance with particle viscous damping (central difference). From the update
//    m (v+ - v-) = dt (f - C vbar), vbar = (v- + v+)/2, dotted with vbar:
//        KE(v+) - KE(v-) = dt F_ext . vbar - dt C |vbar|^2 - dt grad U(x_n) . vbar,
//    and dt vbar = (x_{n+1} - x_{n-1})/2, so with the half-step energy
//        E_{n+1/2} = KE(v_{n+1/2}) + (U(x_n) + U(x_{n+1}))/2
//    the balance  E_end - E_start = W_ext - D  holds up to the trapezoidal error of
//    grad U . (x_{n+1} - x_{n-1})/2 against (U(x_{n+1}) - U(x_{n-1}))/2. For a quadratic U
//    that error telescopes to boundary terms (b K b - a K a)/4 with b, a one step's
//    displacement: |.| <= (omega_max dt)^2 KE_max / 2. Geometric nonlinearity adds third-order
//    terms per step. Stated tolerance: |E_end - E_start - W + D| <= 2e-3 (E_max + W_abs + D)
//    at dt = 0.1 stable_dt (omega dt <= 0.2, so the boundary terms are <= 0.02 KE_max).
//    Measured: |residual| / scale = 0.003e-3 .. 0.14e-3 for the seeds below (0.5e-3 at
//    dt = 0.2 stable_dt, i.e. it scales with dt^2 as derived), D / scale = 0.15 .. 0.21.
// 3. No NaN after 1e4 steps at dt = stable_dt() (the Gershgorin bound itself), and the
//    energy of the damped, unloaded model does not grow beyond the leapfrog's half-step
//    kinetic-energy offset (see the bound at the check).
// 4. A dt made unstable on purpose is refused with std::domain_error naming dt and the
//    limit; forced past the check (allow_unstable_dt) at 3x the limit the run stops with
//    nonfinite_state naming the step and the particle, never with silent NaN.
#include <doctest/doctest.h>

#include <edem/detail/splitmix64.hpp>
#include <edem/edem.hpp>

#include "../support/expect_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace {

using V = edem::vec<double, 2>;
using axial_spring = edem::spring<edem::axial, edem::linear>;
using angular_spring = edem::spring<edem::angular, edem::linear>;
template <class Damping>
using lattice =
    edem::model<double, 2, Damping, edem::central_difference, axial_spring, angular_spring>;

/// splitmix64: deterministic with every standard library.
struct rng {
  std::uint64_t s;
  std::uint64_t next() { return edem::detail::splitmix64_next(s); }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
};

struct random_model_spec {
  bool fix_left = false;  ///< fix the left column (else free-floating)
  bool loads = false;     ///< random constant nodal loads on the right column
  double speed = 0.1;     ///< m/s, amplitude of the random initial velocities
  bool small = false;     ///< at most 4 x 3 particles (for the long runs)
};

/// nx x ny jittered grid (3..6 x 2..4) (spacing 0.1 m +- 20 %), masses 0.5..2 kg; axial springs
/// along rows, columns and one diagonal per cell (k 0.5e4..2e4 N/m), angular springs along each row
/// (k 5..20 N m/rad). Returns the loads applied (for the balances).
template <class M>
std::vector<std::pair<edem::index_t, V>> build_random(M& m, std::uint64_t seed,
                                                      const random_model_spec& spec) {
  rng r{seed};
  const int nx = 3 + static_cast<int>(r.next() % (spec.small ? 2 : 4));
  const int ny = 2 + static_cast<int>(r.next() % (spec.small ? 2 : 3));
  auto id = [&](int i, int j) { return static_cast<edem::index_t>(j * nx + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.add_particle(V(0.1 * i + r.uniform(-0.02, 0.02), 0.1 * j + r.uniform(-0.02, 0.02)),
                     r.uniform(0.5, 2.0));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx)
        m.template add<axial_spring>({id(i, j), id(i + 1, j)}, {r.uniform(0.5e4, 2e4)});
      if (j + 1 < ny)
        m.template add<axial_spring>({id(i, j), id(i, j + 1)}, {r.uniform(0.5e4, 2e4)});
      if (i + 1 < nx && j + 1 < ny)
        m.template add<axial_spring>({id(i, j), id(i + 1, j + 1)}, {r.uniform(0.5e4, 2e4)});
      if (i > 0 && i + 1 < nx)
        m.template add<angular_spring>({id(i - 1, j), id(i, j), id(i + 1, j)},
                                       {r.uniform(5.0, 20.0)});
    }
  for (edem::index_t i = 0; i < m.particles().size(); ++i)
    m.set_velocity(i, V(r.uniform(-spec.speed, spec.speed), r.uniform(-spec.speed, spec.speed)));
  if (spec.fix_left)
    for (int j = 0; j < ny; ++j) m.fix(id(0, j));
  std::vector<std::pair<edem::index_t, V>> loads;
  if (spec.loads)
    for (int j = 0; j < ny; ++j) {
      const V F(r.uniform(-50.0, 50.0), r.uniform(-50.0, 50.0));
      m.add_load(id(nx - 1, j), F);
      loads.emplace_back(id(nx - 1, j), F);
    }
  return loads;
}

template <class M>
V momentum(const M& m) {
  const auto& p = m.particles();
  V s = V::Zero();
  for (edem::index_t i = 0; i < p.size(); ++i)
    s += p.mass[static_cast<std::size_t>(i)] * p.velocity(i);
  return s;
}

bool finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

TEST_CASE("property: random free lattices, momentum changes by exactly the load impulse") {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CAPTURE(seed);
    lattice<edem::no_damping> m(1.0);
    const auto loads = build_random(m, seed, {.fix_left = false, .loads = true});
    m.set_dt(0.5 * m.stable_dt());
    V F = V::Zero();
    for (const auto& l : loads) F += l.second;
    const V p0 = momentum(m);
    double scale = 0;  // sum m |v| + dt sum |f|, the size of the terms that are rounded
    constexpr int steps = 1000;
    for (int n = 1; n <= steps; ++n) {
      m.step();
      double s = 0;
      const auto& p = m.particles();
      for (edem::index_t i = 0; i < p.size(); ++i)
        s +=
            p.mass[static_cast<std::size_t>(i)] * p.velocity(i).norm() + m.dt() * p.force(i).norm();
      scale = std::max(scale, s);
    }
    const V expect = p0 + static_cast<double>(steps) * m.dt() * F;
    // per step each component rounds by <= ~4 eps of the scale (see test_momentum.cpp)
    CHECK((momentum(m) - expect).norm() <= 4.0 * eps * scale * steps);
    CHECK((momentum(m) - p0).norm() > 0.1 * (expect - p0).norm());  // the loads did act
  }
}

TEST_CASE("property: random damped lattices, energy in = stored + dissipated within 2e-3") {
  for (std::uint64_t seed = 11; seed <= 14; ++seed) {
    CAPTURE(seed);
    lattice<edem::particle_viscous> m(1.0, {0.05});
    const auto loads = build_random(m, seed, {.fix_left = true, .loads = true, .speed = 0.2});
    m.set_dt(0.1 * m.stable_dt());
    const double dt = m.dt();
    const auto& p = m.particles();
    const std::size_t n = p.v.size();
    std::vector<double> v_before(n);
    // E_{1/2} after the first step
    double U_prev = m.spring_energy();  // U(x_0)
    m.step();
    double U_now = m.spring_energy();
    const double E_start = m.kinetic_energy() + 0.5 * (U_prev + U_now);
    double W = 0, W_abs = 0, D = 0, E_max = E_start;
    constexpr int steps = 1500;
    for (int k = 0; k < steps; ++k) {
      v_before = p.v;
      m.step();
      for (std::size_t r = 0; r < n; ++r) {
        const double vbar = 0.5 * (v_before[r] + p.v[r]);
        D += dt * p.damping[r / 2] * vbar * vbar;
      }
      for (const auto& l : loads)
        for (int c = 0; c < 2; ++c) {
          const std::size_t r = static_cast<std::size_t>(l.first) * 2 + static_cast<std::size_t>(c);
          const double w = dt * l.second[c] * 0.5 * (v_before[r] + p.v[r]);
          W += w;
          W_abs += std::abs(w);
        }
      U_prev = U_now;
      U_now = m.spring_energy();
      E_max = std::max(E_max, m.kinetic_energy() + 0.5 * (U_prev + U_now));
    }
    const double E_end = m.kinetic_energy() + 0.5 * (U_prev + U_now);
    const double residual = E_end - E_start - W + D;
    const double scale = E_max + W_abs + D;
    CAPTURE(residual);
    CAPTURE(scale);
    CHECK(std::abs(residual) <= 2e-3 * scale);
    CHECK(D > 0.01 * scale);  // the damping did dissipate: the balance is not trivially 0
  }
}

TEST_CASE(
    "property: random lattices run 1e4 steps at dt = stable_dt() with no NaN and no energy "
    "growth") {
  for (std::uint64_t seed = 21; seed <= 23; ++seed) {
    CAPTURE(seed);
    lattice<edem::particle_viscous> m(1.0, {0.02});
    build_random(m, seed, {.fix_left = true, .loads = false, .speed = 0.5, .small = true});
    m.set_dt(m.stable_dt());
    const double E0 = m.kinetic_energy() + m.spring_energy();
    double E_max = 0;
    for (int k = 1; k <= 10000; ++k) {
      m.step();
      if (k % 10 == 0) E_max = std::max(E_max, m.kinetic_energy() + m.spring_energy());
    }
    CHECK(finite(m.particles().x));
    CHECK(finite(m.particles().v));
    CHECK(finite(m.particles().f));
    // damped and unloaded: the energy can only fall, up to the leapfrog's half-step
    // kinetic-energy offset (at most c/(1-c) with c = (omega dt)^2/4 <= 1/4 at the Gershgorin
    // dt, since omega_max <= its estimate): E <= E0 / (1 - 1/4) * (1 + 1/3) < 1.8 E0
    CHECK(E_max <= 1.8 * E0);
    CHECK(m.kinetic_energy() + m.spring_energy() < E0);  // and it did decay overall
  }
}

TEST_CASE(
    "property: a dt made unstable on purpose is refused, forced it stops with a clear error") {
  for (std::uint64_t seed = 31; seed <= 34; ++seed) {
    CAPTURE(seed);
    lattice<edem::no_damping> m(1.0);
    build_random(m, seed, {.fix_left = true, .loads = false});
    const double limit = m.stable_dt();
    m.set_dt(1.01 * limit);
    edem_test::expect_error<std::domain_error>(
        [&] { m.step(); }, {"time step dt", "exceeds the stable limit", "reduce dt"});
    CHECK(m.step_count() == 0);
    m.set_dt(3.0 * limit);
    m.allow_unstable_dt();
    bool stopped = false;
    try {
      for (int k = 0; k < 10000; ++k) m.step();
    } catch (const edem::nonfinite_state& e) {
      stopped = true;
      const std::string msg = e.what();
      CAPTURE(msg);
      CHECK(msg.find("non-finite state in step " + std::to_string(e.step)) != std::string::npos);
      CHECK(msg.find("particle " + std::to_string(e.particle)) != std::string::npos);
      CHECK(e.particle >= 0);
      CHECK(e.particle < m.particles().size());
    }
    CHECK(stopped);
  }
}
