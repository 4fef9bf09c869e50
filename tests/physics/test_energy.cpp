// SPDX-License-Identifier: MIT
// Physics validation 1: energy behaviour of the undamped central-difference (leapfrog)
// scheme on a linear mass-spring chain.
//
// The chain: particles on the x axis, joined by axial linear springs, moving along x only
// (every y is fixed, and the end particles are fixed). Along x, d = |x_j - x_i| - L0 =
// (x_j - x_i) - L0 as long as no spring inverts, so the system is exactly linear:
// M u'' = -K u with K assembled by hand below.
//
// Derivation of the bound. In modal coordinates (M-orthonormal modes, frequency w) the
// leapfrog step is v+ = v- - dt w^2 x, x' = x + dt v+, with v- = v(n-1/2), v+ = v(n+1/2).
// It conserves exactly, mode by mode,
//     Q = (1/2) v- v+ + (1/2) w^2 x(n)^2
// (expand Q(n+1) - Q(n) with the two update formulas: all terms cancel). Summed over modes,
// Q = (1/2) sum_i m_i v-_i v+_i + U(x(n)) in physical coordinates (the modal transform is
// M-orthogonal). The energy with the averaged velocity v(n) = (v- + v+)/2 is
//     E = (1/2) ((v- + v+)/2)^2 + (1/2) w^2 x^2 = Q + ((v+ - v-)/2)^2 / 2
//       = Q + dt^2 w^4 x^2 / 8 = Q + c U,     c = (w dt)^2 / 4,   U = (1/2) w^2 x^2.
// So E(n) - E(0) = sum_modes c_j (U_j(n) - U_j(0)), and with 0 <= U_j <= E_j,
// E_j = Q_j + c_j U_j <= Q_j / (1 - c_j):
//     |E(n) - E(0)| / E(0) <= c_max / (1 - c_max),     c_max = (omega_max dt)^2 / 4.
// (The brief's c_max alone is reached from a state of pure potential energy; starting from
// pure kinetic energy the deviation can reach c/(1-c), so c/(1-c) is the rigorous bound.
// With omega_max dt = 0.2 here the two differ by 1 %.)
//
// Rounding allowance: every step rounds each x and v update once (relative eps/2 each) and
// the energy is a quadratic form of them, so each step can change Q by at most ~ 4 eps Q
// relative in the worst (non-cancelling) case; over N steps that is 4 N eps. Evaluating a
// sum of 2 x 20 terms costs another ~ 40 eps (64 eps allowed).

#include "physics_util.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using chain_model = edem::model<double, 2, edem::no_damping, edem::central_difference,
                                edem::spring<edem::axial, edem::linear>>;
using axial_spring = edem::spring<edem::axial, edem::linear>;

}  // namespace

TEST_CASE("physics: undamped linear chain, leapfrog energy bounded by (w dt)^2/4, no drift") {
  using edem_physics::eps;
  constexpr int n_particles = 10;
  constexpr int n_springs = n_particles - 1;
  constexpr std::uint64_t n_steps = 100000;

  // Non-uniform masses and stiffnesses, so that the modes are not the textbook sines.
  std::vector<double> mass(n_particles), k(n_springs), pos(n_particles);
  for (int i = 0; i < n_particles; ++i) {
    mass[static_cast<std::size_t>(i)] = 1.0 + 0.25 * (i % 3);    // kg
    pos[static_cast<std::size_t>(i)] = 1.0 * i + 0.1 * (i % 2);  // m
  }
  for (int s = 0; s < n_springs; ++s)
    k[static_cast<std::size_t>(s)] = 100.0 * (1.0 + 0.2 * s);  // N/m

  // Hand-assembled K on the x coordinates of the free particles 1..8 (springs s joins
  // particles s and s+1); exact omega_max from Eigen.
  constexpr int n_free = n_particles - 2;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n_free, n_free);
  Eigen::VectorXd M(n_free);
  for (int i = 1; i <= n_free; ++i) {
    const auto r = static_cast<Eigen::Index>(i - 1);
    K(r, r) = k[static_cast<std::size_t>(i - 1)] + k[static_cast<std::size_t>(i)];
    if (i < n_free) K(r, r + 1) = K(r + 1, r) = -k[static_cast<std::size_t>(i)];
    M[r] = mass[static_cast<std::size_t>(i)];
  }
  const double omega_max = edem_physics::frequencies(K, M).maxCoeff();
  const double dt = 0.2 / omega_max;  // omega_max dt = 0.2
  const double c_max = omega_max * dt * omega_max * dt / 4.0;
  const double bound = c_max / (1.0 - c_max);
  const double rounding = (4.0 * static_cast<double>(n_steps) + 64.0) * eps;

  chain_model m(dt);
  for (int i = 0; i < n_particles; ++i)
    m.add_particle({pos[static_cast<std::size_t>(i)], 0.0}, mass[static_cast<std::size_t>(i)]);
  for (int s = 0; s < n_springs; ++s)
    m.add<axial_spring>({s, s + 1}, {k[static_cast<std::size_t>(s)]});
  m.fix(0);
  m.fix(n_particles - 1);
  for (int i = 1; i < n_particles - 1; ++i) m.fix(i, 1);

  // Random initial displacement and half-step velocity v(-1/2) of the free particles.
  edem_physics::splitmix rng(12345);
  const auto& p = m.particles();
  for (int i = 1; i < n_particles - 1; ++i) {
    const auto r = static_cast<std::size_t>(2 * i);
    edem_physics::set_position_dof(m, r, p.x[r] + 0.02 * rng.symmetric());
    edem_physics::set_velocity_dof(m, r, 0.2 * rng.symmetric());  // m/s, ~ w * 0.02 m
  }

  const std::size_t n_dofs = p.v.size();
  std::vector<double> v_minus(n_dofs);
  std::vector<double> E(n_steps), Q(n_steps);
  for (std::uint64_t n = 0; n < n_steps; ++n) {
    const double U = m.spring_energy();  // U(x(n))
    v_minus = p.v;                       // v(n-1/2)
    m.step();                            // -> x(n+1), v(n+1/2)
    double ke_avg = 0.0, ke_q = 0.0;
    for (std::size_t r = 0; r < n_dofs; ++r) {
      const double mr = p.mass[r / 2];
      const double va = 0.5 * (v_minus[r] + p.v[r]);
      ke_avg += 0.5 * mr * va * va;
      ke_q += 0.5 * mr * v_minus[r] * p.v[r];
    }
    E[n] = ke_avg + U;
    Q[n] = ke_q + U;
  }

  // Linearity precondition: no spring can have stretched by more than sqrt(2 E / k_min),
  // which must stay well below the rest lengths (~1 m) for d = x_j - x_i - L0 to hold.
  const double k_min = *std::min_element(k.begin(), k.end());
  REQUIRE(std::sqrt(2.0 * E[0] * (1.0 + bound) / k_min) < 0.5);

  double max_dev = 0.0, max_q_dev = 0.0;
  for (std::uint64_t n = 0; n < n_steps; ++n) {
    max_dev = std::max(max_dev, std::abs(E[n] - E[0]) / E[0]);
    max_q_dev = std::max(max_q_dev, std::abs(Q[n] - Q[0]) / Q[0]);
  }
  constexpr std::uint64_t window = 1000;
  double mean_first = 0.0, mean_last = 0.0;
  for (std::uint64_t n = 0; n < window; ++n) {
    mean_first += E[n] / static_cast<double>(window);
    mean_last += E[n_steps - window + n] / static_cast<double>(window);
  }
  const double secular = std::abs(mean_last - mean_first) / E[0];

  MESSAGE("omega_max dt = " << omega_max * dt << ", bound c/(1-c) = " << bound
                            << ", (w dt)^2/4 = " << c_max);
  MESSAGE("max |E(n)-E(0)|/E(0) over 1e5 steps = " << max_dev << " (" << max_dev / c_max
                                                   << " of (w dt)^2/4)");
  MESSAGE("mean(E) last 1000 vs first 1000 steps: " << secular
                                                    << "; modified energy Q drift: " << max_q_dev);

  CHECK(max_dev <= bound + rounding);
  CHECK(secular <= bound + rounding);
  // The leapfrog invariant itself is conserved to rounding: the sharp statement behind
  // the bound above (a wrong update order or a first-order kick would show up here).
  CHECK(max_q_dev <= rounding);
  // The averaged-velocity energy really does oscillate at O((w dt)^2): a non-trivial
  // check that the energies above are measured at whole steps as intended.
  CHECK(max_dev > 1e-3 * c_max);
}

TEST_CASE(
    "physics: leapfrog energy deviation reaches exactly (w dt)^2/4 from rest in the top mode") {
  // Sharpness of the bound above: start in the highest mode with v(0) = 0, i.e.
  // v(-1/2) = v(0) - dt/2 a(0) = +dt/2 M^-1 K u0. Then E(0) = U(0) (all potential), and
  // E(n) - E(0) = c (U(n) - U(0)) in [-c E(0), 0], reaching -c E(0) when the mode passes
  // through zero. The sampled phases advance by ~ w dt = 0.2 rad per step, so some step comes
  // within 0.1 rad of a zero crossing: min U(n) <= sin^2(0.1) U(0) = 0.01 U(0), hence
  // 0.99 c <= max |E(n) - E(0)|/E(0) <= c (+ rounding, as above).
  using edem_physics::eps;
  constexpr int n_particles = 6, n_free = n_particles - 2;
  constexpr std::uint64_t n_steps = 5000;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n_free, n_free);
  Eigen::VectorXd M(n_free);
  const double k = 100.0;
  for (int r = 0; r < n_free; ++r) {
    K(r, r) = 2.0 * k;
    if (r + 1 < n_free) K(r, r + 1) = K(r + 1, r) = -k;
    M[r] = 1.0 + 0.5 * (r % 2);
  }
  const Eigen::VectorXd s = M.cwiseSqrt().cwiseInverse();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(s.asDiagonal() * K * s.asDiagonal());
  const double omega_max = std::sqrt(es.eigenvalues()[n_free - 1]);
  const Eigen::VectorXd u0 = 0.01 * s.asDiagonal() * es.eigenvectors().col(n_free - 1);
  const double dt = 0.2 / omega_max;
  const double c = 0.01;  // (w dt)^2 / 4

  chain_model m(dt);
  for (int i = 0; i < n_particles; ++i)
    m.add_particle({1.0 * i, 0.0}, i == 0 || i == n_particles - 1 ? 1.0 : M[i - 1]);
  for (int i = 0; i + 1 < n_particles; ++i) m.add<axial_spring>({i, i + 1}, {k});
  m.fix(0);
  m.fix(n_particles - 1);
  for (int i = 1; i < n_particles - 1; ++i) m.fix(i, 1);
  const auto& p = m.particles();
  const Eigen::VectorXd a0 = -(K * u0).cwiseQuotient(M);
  for (int i = 1; i < n_particles - 1; ++i) {
    const auto r = static_cast<std::size_t>(2 * i);
    edem_physics::set_position_dof(m, r, p.x[r] + u0[i - 1]);
    edem_physics::set_velocity_dof(m, r, -0.5 * dt * a0[i - 1]);
  }
  double E0 = 0.0, max_dev = 0.0;
  std::vector<double> v_minus;
  for (std::uint64_t n = 0; n < n_steps; ++n) {
    const double U = m.spring_energy();
    v_minus = p.v;
    m.step();
    double ke = 0.0;
    for (std::size_t r = 0; r < p.v.size(); ++r) {
      const double va = 0.5 * (v_minus[r] + p.v[r]);
      ke += 0.5 * p.mass[r / 2] * va * va;
    }
    if (n == 0) E0 = ke + U;
    max_dev = std::max(max_dev, std::abs(ke + U - E0) / E0);
  }
  MESSAGE("top mode from rest: max |E(n)-E(0)|/E(0) = " << max_dev << " = " << max_dev / c
                                                        << " x (w dt)^2/4");
  CHECK(max_dev >= 0.99 * c);
  CHECK(max_dev <= c + (4.0 * static_cast<double>(n_steps) + 64.0) * eps);
}
