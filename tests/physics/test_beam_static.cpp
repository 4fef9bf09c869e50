// SPDX-License-Identifier: MIT
// Physics validation 3: static bending of particle chains (axial + rotational springs,
// Ks = E I / L) found by damped dynamic relaxation, against Euler-Bernoulli and against the
// exact solution of the discrete chain.
//
// Exact discrete solution (virtual work). Pin + roller supports, or a clamp, make the chain
// statically determinate: the moment at each interior node i is M_i = P m_i, where m_i is
// the bending moment of a unit load at the loaded point, from equilibrium alone. A
// rotational spring turns a moment M_i into a kink (relative rotation of the two segments)
// phi_i = M_i / Ks_i, and the deflection under the load is, by virtual work with that same
// unit load, delta = sum_i m_i phi_i = P sum_i m_i^2 / Ks_i (axial springs carry no force
// at first order: no axial reaction can build up).
//
// Simply supported, span l = n L, load P at mid-span (n even, k = n/2), x_i = i L:
// m_i = min(x_i, l - x_i)/2, Ks = E I / L:
//     delta_n = (P L / E I) [ 2 sum_{i=1}^{k-1} (i L/2)^2 + (k L/2)^2 ]
//             = (P L^3 / E I) (2 k^3 + k) / 12 = P l^3 / (48 E I) (1 + 2 / n^2).
// So the chain converges to Euler-Bernoulli from above like 2/n^2 (2 %, 0.5 %, 0.125 %).
//
// Cantilever, clamp at x = 0, load P at the tip x = l = n L: m_i = l - x_i. The clamp is a
// fixed ghost particle at x = -L and a rotational spring (ghost, 0, 1) of stiffness Ks0.
// A rotational spring lumps the bending flexibility of one cell of length L centred on its
// node; at the clamp only the half cell [0, L/2] belongs to the member, so the consistent
// clamp spring is the half-cell one, Ks0 = E I / (L/2) = 2 E I / L:
//     delta_n = (P / E I) [ L sum_{j=1}^{n-1} (j L)^2 + (L/2) l^2 ]
//             = (P L^3 / E I) (2 n^3 + n) / 6 = P l^3 / (3 E I) (1 + 1 / (2 n^2)).
// A full-cell clamp spring (Ks0 = E I / L) counts the clamp's cell twice and gives
// P l^3/(3 E I) (1 + 3/(2n) + 1/(2n^2)): first-order convergence, 7.6 % too flexible at
// n = 20. (Fixing the first two particles instead makes the first cell rigid:
// (1 - 3/(2n) + 1/(2n^2)), first order too stiff.) Both clamp springs are tested below.
//
// Tolerances. (a) Residual: relaxation stops when max |F| on the free coordinates is
// below r = max(1e-8 P, 64 eps k_axial l). The second term is the rounding floor: positions
// near |x| ~ l are known to eps l, an axial spring of stiffness k = E A / L turns that into a
// force noise ~ 3 eps l k per spring (difference, norm), two springs per node: ~ 6 eps l k;
// 64 leaves a margin of ~10 (for the stiff n = 40 cantilever, P = 100 N, the floor is
// ~ 1e-8 P and the residual was seen to stall at 6.5e-8 P). The displacement error is
// K^-1 F; each flexibility entry under the load is at most delta/P and bending/axial do not
// couple at first order, so the error is at most (number of transverse DOFs) r delta/P,
// <= 41 * 4.3e-7 delta ~ 2e-5 delta in the worst case here (n = 40 cantilever). (b) Geometric
// nonlinearity: the relative correction to the linear deflection is of the order of the
// squared member rotation, (P l^2/(16 E I))^2 ~ 1e-6 (simply supported, P = 1 kN) and
// (P l^2/(2 E I))^2 ~ 6e-7 (cantilever, P = 100 N). Both are far below the 1e-4 allowed
// against the discrete solution.

#include "physics_util.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace {

using beam_model =
    edem::model<double, 2, edem::particle_viscous, edem::central_difference,
                edem::spring<edem::axial, edem::linear>, edem::spring<edem::angular, edem::linear>>;
using normal = edem::spring<edem::axial, edem::linear>;
using rotational = edem::spring<edem::angular, edem::linear>;
using edem::index_t;
using edem_physics::flat_dof;

constexpr double E = 7.5e9, b = 0.1, hgt = 0.1, span = 1.0, rho = 450.0;  // Pa, m, m, m, kg/m^3
constexpr double A = b * hgt, I = b * hgt * hgt * hgt / 12.0;

constexpr double residual_rel = 1e-8;  // max |F| / P at convergence, see (a) above
constexpr double discrete_tol = 1e-4;  // relative, vs the exact discrete deflection

struct relaxation {
  double deflection;  ///< m, downward deflection under the load
  std::uint64_t steps;
  double residual;   ///< max |F| / P on the free coordinates at the end
  double tolerance;  ///< residual / P required, (a) above
};

/// Damped dynamic relaxation to the static state. The answer does not depend on the masses
/// or the damping, only the speed does: the mass-proportional-like particle damping is set
/// so that C/m = 2 omega_1 at the loaded node (the fundamental is about critically damped;
/// all modes then decay at least like e^{-omega_1 t}), omega_1 from the continuous beam.
relaxation relax(beam_model& m, const std::vector<std::size_t>& fixed_dofs, index_t loaded,
                 double P, double omega_1) {
  m.set_dt(0.9 * m.stable_dt());
  m.evaluate_forces();  // builds the damping coefficients for the current h (= 1)
  const auto r = static_cast<std::size_t>(loaded);
  const double sqrt_k_over_m = m.particles().damping[r] / (2.0 * m.particles().mass[r]);
  m.set_damping({omega_1 / sqrt_k_over_m});

  const auto free = edem_physics::free_dofs(m.particles().x.size(), fixed_dofs);
  const double k_axial = m.springs<normal>().params[0].k;
  relaxation out{0.0, 0, 0.0,
                 std::max(residual_rel, 64.0 * edem_physics::eps * k_axial * span / P)};
  constexpr std::uint64_t chunk = 200, max_steps = 400000;
  while (out.steps < max_steps) {
    m.run(chunk);
    out.steps += chunk;
    m.evaluate_forces();
    double fmax = 0.0;
    for (std::size_t d : free) fmax = std::max(fmax, std::abs(m.particles().f[d]));
    out.residual = fmax / P;
    if (out.residual < out.tolerance) break;
  }
  out.deflection = -m.particles().x[flat_dof<2>(loaded, 1)];
  return out;
}

relaxation simply_supported(int n, double P) {
  const double L = span / n;
  beam_model m(1.0, {1.0});
  for (int i = 0; i <= n; ++i)
    m.add_particle({i * L, 0.0}, rho * A * L * (i == 0 || i == n ? 0.5 : 1.0));
  for (int i = 0; i < n; ++i) m.add<normal>({i, i + 1}, {E * A / L});
  for (int i = 1; i < n; ++i) m.add<rotational>({i - 1, i, i + 1}, {E * I / L});
  m.fix(0);     // pin
  m.fix(n, 1);  // roller
  m.add_load(n / 2, {0.0, -P});
  const double omega_1 =
      (std::numbers::pi / span) * (std::numbers::pi / span) * std::sqrt(E * I / (rho * A));
  return relax(m, {flat_dof<2>(0, 0), flat_dof<2>(0, 1), flat_dof<2>(n, 1)}, n / 2, P, omega_1);
}

/// Cantilever along +x clamped at x = 0 through a ghost particle and a clamp spring of
/// stiffness clamp_factor * E I / L (2: half cell, 1: full cell), tip load P.
relaxation cantilever(int n, double P, double clamp_factor) {
  const double L = span / n;
  beam_model m(1.0, {1.0});
  for (int i = 0; i <= n; ++i)
    m.add_particle({i * L, 0.0}, rho * A * L * (i == 0 || i == n ? 0.5 : 1.0));
  const index_t ghost = m.add_particle({-L, 0.0}, rho * A * L);
  for (int i = 0; i < n; ++i) m.add<normal>({i, i + 1}, {E * A / L});
  for (int i = 1; i < n; ++i) m.add<rotational>({i - 1, i, i + 1}, {E * I / L});
  m.add<rotational>({ghost, 0, 1}, {clamp_factor * E * I / L});
  m.fix(0);
  m.fix(ghost);
  m.add_load(n, {0.0, -P});
  const double beta = 1.8751040687;  // first root of 1 + cos(x) cosh(x) = 0
  const double omega_1 = (beta / span) * (beta / span) * std::sqrt(E * I / (rho * A));
  return relax(m,
               {flat_dof<2>(0, 0), flat_dof<2>(0, 1), flat_dof<2>(ghost, 0), flat_dof<2>(ghost, 1)},
               n, P, omega_1);
}

}  // namespace

TEST_CASE("physics: simply supported chain converges to P l^3/(48 E I) like 2/n^2") {
  constexpr double P = 1000.0;  // N
  const double eb = P * span * span * span / (48.0 * E * I);
  const std::array<int, 3> ns = {10, 20, 40};
  std::array<double, 3> err{};
  for (std::size_t j = 0; j < ns.size(); ++j) {
    const int n = ns[j];
    const double L = span / n;
    const double k = n / 2.0;
    const double discrete = P * L * L * L / (E * I) * (2.0 * k * k * k + k) / 12.0;
    const relaxation r = simply_supported(n, P);
    err[j] = (r.deflection - eb) / eb;
    MESSAGE("n = " << n << ": deflection " << r.deflection * 1e3 << " mm after " << r.steps
                   << " steps (residual " << r.residual << " P); vs Euler-Bernoulli "
                   << 100.0 * err[j] << " %; vs discrete " << (r.deflection - discrete) / discrete);
    REQUIRE(r.residual < r.tolerance);
    CHECK(std::abs(r.deflection - discrete) <= discrete_tol * discrete);
  }
  CHECK(std::abs(err[2]) < 0.01);
  // Each error is 2/n^2 within discrete_tol (plus 2/n^2 * discrete_tol, negligible), so the
  // ratio of successive errors lies in [(e1 - t)/(e2 + t), (e1 + t)/(e2 - t)] around 4.
  for (std::size_t j = 0; j + 1 < ns.size(); ++j) {
    const double e1 = 2.0 / (ns[j] * ns[j]), e2 = 2.0 / (ns[j + 1] * ns[j + 1]);
    const double t = discrete_tol * 1.03;
    const double ratio = err[j] / err[j + 1];
    MESSAGE("error ratio n = " << ns[j] << " -> " << ns[j + 1] << ": " << ratio);
    CHECK(ratio >= (e1 - t) / (e2 + t));
    CHECK(ratio <= (e1 + t) / (e2 - t));
  }
}

TEST_CASE(
    "physics: cantilever with a half-cell clamp spring converges to P l^3/(3 E I) like 1/(2 n^2)") {
  constexpr double P = 100.0;  // N (small, see (b): keeps the rotations ~ 1e-3 rad)
  const double eb = P * span * span * span / (3.0 * E * I);
  const std::array<int, 3> ns = {10, 20, 40};
  std::array<double, 3> err{};
  for (std::size_t j = 0; j < ns.size(); ++j) {
    const int n = ns[j];
    const double L = span / n;
    const double nn = n;
    const double discrete = P * L * L * L / (E * I) * (2.0 * nn * nn * nn + nn) / 6.0;
    const relaxation r = cantilever(n, P, 2.0);
    err[j] = (r.deflection - eb) / eb;
    MESSAGE("cantilever n = " << n << ": tip " << r.deflection * 1e3 << " mm after " << r.steps
                              << " steps (residual " << r.residual << " P); vs Euler-Bernoulli "
                              << 100.0 * err[j] << " %; vs discrete "
                              << (r.deflection - discrete) / discrete);
    REQUIRE(r.residual < r.tolerance);
    CHECK(std::abs(r.deflection - discrete) <= discrete_tol * discrete);
  }
  CHECK(std::abs(err[2]) < 0.01);
  for (std::size_t j = 0; j + 1 < ns.size(); ++j) {
    const double e1 = 0.5 / (ns[j] * ns[j]), e2 = 0.5 / (ns[j + 1] * ns[j + 1]);
    const double t = discrete_tol * 1.01;
    const double ratio = err[j] / err[j + 1];
    MESSAGE("cantilever error ratio n = " << ns[j] << " -> " << ns[j + 1] << ": " << ratio);
    CHECK(ratio >= (e1 - t) / (e2 + t));
    CHECK(ratio <= (e1 + t) / (e2 - t));
  }
}

TEST_CASE(
    "physics: cantilever with a full-cell clamp spring matches its own (first-order) discrete "
    "solution") {
  constexpr double P = 100.0;
  constexpr int n = 20;
  const double L = span / n;
  const double nn = n;
  const double eb = P * span * span * span / (3.0 * E * I);
  const double discrete = P * L * L * L / (E * I) * (2.0 * nn * nn * nn + 3.0 * nn * nn + nn) / 6.0;
  const relaxation r = cantilever(n, P, 1.0);
  MESSAGE("full-cell clamp, n = 20: vs Euler-Bernoulli " << 100.0 * (r.deflection - eb) / eb
                                                         << " % (3/(2n) = 7.5 %)");
  REQUIRE(r.residual < r.tolerance);
  CHECK(std::abs(r.deflection - discrete) <= discrete_tol * discrete);
}
