// SPDX-License-Identifier: MIT
// Physics validation 5: conservation of linear and angular momentum by the undamped
// central-difference scheme on a free-floating 2-D lattice (axial + angular springs).
//
// Derivation. With p = m v(n+1/2) and internal forces only:
//  * linear momentum: sum p(n+1/2) = sum p(n-1/2) + dt sum F_i(x(n)) and the internal forces
//    of every spring sum to zero (axial: -P g, +P g; angular: F_B = -(F_A + F_C)), so
//    sum m v is constant exactly; in floating point it changes only by rounding.
//  * angular momentum: L(n) = sum m x(n) x v(n-1/2) (x: 2-D cross product). Then
//      x(n+1) x p(n+1/2) = (x(n) + dt p(n+1/2)/m) x p(n+1/2) = x(n) x p(n+1/2)
//                        = x(n) x p(n-1/2) + dt x(n) x F(x(n)),
//    and sum_i x_i x F_i = 0 for the axial (central, equal and opposite) and the angular
//    spring forces (a x F_A + c x F_C = M - M = 0 about B, and they sum to zero). So the
//    leapfrog conserves L exactly, not only to O(dt^2): sum m x v with the stored pair
//    (x(n+1), v(n+1/2)) is an exact discrete invariant (so is x(n) with the averaged
//    v(n), which equals it). Only rounding remains.
//
// Rounding allowance, accumulated step by step: updating v = v + (dt/m) f and x = x + dt v
// rounds each by <= eps/2 relative (one multiply-add each, plus dt/m), and the spring forces
// cancel only to ~ eps of the magnitudes summed (F_B = -(F_A + F_C), accumulation into f).
// Per step, per component:
//     |d(sum m v)| <= 4 eps (sum_i m_i |v_i| + dt sum_s |P_s| G_s),
//     |dL|         <= 8 eps (sum_i m_i |x_i| |v_i| + dt R sum_s |P_s| G_s),
// with G_s = sum over nodes of |dd/dx|_1 of spring s (<= 2 sqrt 2 for axial,
// 2 sqrt 2 (1/|a| + 1/|c|) for angular), R = max |x_i|. Plus ~ 4 N eps for the evaluation of
// the sums at the end (N terms). The bounds are worst cases (every rounding in the same
// direction); the measured changes are ~ 1e4 x below them, at the level of a few ulp.

#include "physics_util.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using axial_spring = edem::spring<edem::axial, edem::linear>;
using angular_spring = edem::spring<edem::angular, edem::linear>;
using lattice_model = edem::model<double, 2, edem::no_damping, edem::central_difference,
                                  axial_spring, angular_spring>;
using edem::index_t;

struct totals {
  double px, py, lz, abs_p, abs_l;
};

totals sums(const lattice_model& m) {
  const auto& p = m.particles();
  totals t{0, 0, 0, 0, 0};
  for (index_t i = 0; i < p.size(); ++i) {
    const double mi = p.mass[static_cast<std::size_t>(i)];
    const auto x = p.position(i);
    const auto v = p.velocity(i);
    t.px += mi * v[0];
    t.py += mi * v[1];
    t.lz += mi * (x[0] * v[1] - x[1] * v[0]);
    t.abs_p += mi * v.norm();
    t.abs_l += mi * x.norm() * v.norm();
  }
  return t;
}

/// sum_s |P_s| G_s over both stores (see the header comment).
double force_scale(const lattice_model& m) {
  const double r2 = 2.0 * std::sqrt(2.0);
  double s = 0.0;
  const auto& ax = m.springs<axial_spring>();
  for (std::size_t k = 0; k < ax.size(); ++k) s += std::abs(ax.force[k]) * r2;
  const auto& an = m.springs<angular_spring>();
  const auto& p = m.particles();
  for (std::size_t k = 0; k < an.size(); ++k) {
    const auto& nd = an.nodes[k];
    const double la = (p.position(nd[0]) - p.position(nd[1])).norm();
    const double lc = (p.position(nd[2]) - p.position(nd[1])).norm();
    s += std::abs(an.force[k]) * r2 * (1.0 / la + 1.0 / lc);
  }
  return s;
}

}  // namespace

TEST_CASE("physics: free-floating 2-D lattice conserves linear and angular momentum") {
  using edem_physics::eps;
  constexpr int nx = 4, ny = 3;
  constexpr double a = 1.0;  // m, lattice spacing
  constexpr std::uint64_t n_steps = 10000;

  lattice_model m(1.0);
  auto id = [&](int i, int j) { return static_cast<index_t>(j * nx + i); };
  // Centred on the origin (keeps |x| and so the rounding of x cross v small), varied masses.
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.add_particle({(i - 1.5) * a, (j - 1.0) * a}, 1.0 + 0.3 * ((i + 2 * j) % 3));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) m.add<axial_spring>({id(i, j), id(i + 1, j)}, {1.0e4});
      if (j + 1 < ny) m.add<axial_spring>({id(i, j), id(i, j + 1)}, {1.2e4});
      if (i + 1 < nx && j + 1 < ny) {
        m.add<axial_spring>({id(i, j), id(i + 1, j + 1)}, {0.5e4});
        m.add<axial_spring>({id(i + 1, j), id(i, j + 1)}, {0.5e4});
      }
      if (i > 0 && i + 1 < nx)
        m.add<angular_spring>({id(i - 1, j), id(i, j), id(i + 1, j)}, {2.0e3});
      if (j > 0 && j + 1 < ny)
        m.add<angular_spring>({id(i, j - 1), id(i, j), id(i, j + 1)}, {2.0e3});
    }
  m.set_dt(0.5 * m.stable_dt());

  // Random velocities (~1 m/s: ~1 % strains) plus a rigid spin of 0.3 rad/s, so the lattice
  // turns through ~ 0.3 * t_end rad while it vibrates: finite rotations of every spring.
  edem_physics::splitmix rng(2024);
  const auto& p = m.particles();
  for (index_t i = 0; i < p.size(); ++i) {
    const auto x = p.position(i);
    m.set_velocity(i, {rng.symmetric() - 0.3 * x[1], rng.symmetric() + 0.3 * x[0]});
  }

  const totals t0 = sums(m);
  double tol_p = 0.0, tol_l = 0.0, max_dp = 0.0, max_dl = 0.0;
  for (std::uint64_t n = 0; n < n_steps; ++n) {
    m.step();
    const totals t = sums(m);
    double radius = 0.0;
    for (index_t i = 0; i < p.size(); ++i) radius = std::max(radius, p.position(i).norm());
    const double fs = force_scale(m);
    tol_p += 4.0 * eps * (t.abs_p + m.dt() * fs);
    tol_l += 8.0 * eps * (t.abs_l + m.dt() * radius * fs);
    max_dp = std::max({max_dp, std::abs(t.px - t0.px), std::abs(t.py - t0.py)});
    max_dl = std::max(max_dl, std::abs(t.lz - t0.lz));
  }
  const double n_terms = static_cast<double>(p.size());
  tol_p += 4.0 * n_terms * eps * t0.abs_p;
  tol_l += 4.0 * n_terms * eps * t0.abs_l;

  MESSAGE("dt " << m.dt() << " s, " << n_steps << " steps, rotation " << 0.3 * m.time() << " rad");
  MESSAGE("momentum: P0 = (" << t0.px << ", " << t0.py << ") kg m/s, max |dP| = " << max_dp
                             << " (rounding bound " << tol_p << ")");
  MESSAGE("angular momentum: L0 = " << t0.lz << " kg m^2/s, max |dL| = " << max_dl
                                    << " (rounding bound " << tol_l << ", relative "
                                    << max_dl / std::abs(t0.lz) << ")");
  CHECK(max_dp <= tol_p);
  CHECK(max_dl <= tol_l);
  // The bounds themselves are rounding-sized, i.e. the conservation is exact up to rounding
  // (not O(dt^2)): both stay below 1e-10 of the momenta.
  CHECK(tol_p <= 1e-10 * t0.abs_p);
  CHECK(tol_l <= 1e-10 * t0.abs_l);
}
