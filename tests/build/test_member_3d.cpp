// SPDX-License-Identifier: MIT
// 3-D members (kinematics/frame_rotation.hpp, build/member_3d.hpp): the rotation springs'
// forces against finite differences of their energy, exact angles of single-axis rotations,
// and the static response of built members against closed forms:
//
//  * cantilever, clamp at x = 0 (a ghost segment and the half-cell clamp springs 2 E I / L),
//    n segments of length L, tip load P: the chain's deflection is exactly
//    P l^3 / (3 E I) (1 + 1 / (2 n^2)) (the planar chain's virtual-work sum, tests/physics/
//    test_beam_static.cpp, now about either section axis), l = n L;
//  * the same cantilever under a tip torque T: n - 1 torsion springs G J / L and the clamp's
//    2 G J / L in series twist the last segment's frame by T (l - L/2) / (G J), which is
//    Saint-Venant torsion at that segment's middle;
//  * a portal frame, fixed bases, rigid corners, column height h, beam span b, load H at the
//    beam: sway in its plane by slope-deflection, Delta = H h^2 (2a + 3c) / (4a (3a + 18c))
//    with a = E I_c / h, c = E I_b / b (H h^3 / (24 E I_c) for a rigid beam, H h^3 / (6 E I_c)
//    for a pinned one); out of its plane the beam turns about its own axis without twisting,
//    so under H/2 on each column top the columns are two cantilevers: the chain's
//    Delta = (H/2) h^3 / (3 E I) (1 + 1 / (2 n^2)).
// The static responses are the linear solutions K u = F of the model itself, K by central
// differences of its forces (physics_util.hpp), so they test exactly what a step computes.

#include "../physics/physics_util.hpp"

#include <edem/build/member_3d.hpp>
#include <edem/edem.hpp>
#include <edem/testing/conformance.hpp>

#include <doctest/doctest.h>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace {

using edem::index_t;
using m3_rod = edem::spring<edem::axial, edem::linear>;
using m3_twist = edem::spring<edem::member_torsion, edem::linear>;
using m3_bend_y = edem::spring<edem::member_bending_y, edem::linear>;
using m3_bend_z = edem::spring<edem::member_bending_z, edem::linear>;
using m3_model = edem::model<double, 3, edem::no_damping, edem::central_difference, m3_rod,
                             m3_twist, m3_bend_y, m3_bend_z>;
using v3 = edem::vec<double, 3>;

/// A timber-like section 60 x 120 mm (y by z), E 10 GPa, G 0.6 GPa.
edem::build::member_3d_spec<double> m3_spec(const v3& a, const v3& b, const v3& up, int n) {
  edem::build::member_3d_spec<double> s;
  s.start = a;
  s.end = b;
  s.up = up;
  s.section = edem::build::rectangle_section_3d(0.06, 0.12);
  s.moe = 10e9;
  s.shear_modulus = 0.6e9;
  s.density = 450;
  s.segments = n;
  return s;
}

/// The free coordinates: those a step does not put back after a push.
std::vector<std::size_t> m3_free_dofs(const m3_model& m) {
  const auto& p = m.particles();
  m3_model probe = m;
  for (std::size_t r = 0; r < p.x.size(); ++r)
    edem_physics::set_position_dof(probe, r, p.x[r] + 1e-3);
  probe.step();
  std::vector<std::size_t> free;
  for (std::size_t r = 0; r < p.x.size(); ++r)
    if (probe.particles().x[r] != p.x[r]) free.push_back(r);
  return free;
}

/// Linear static displacements u (all coordinates, fixed ones 0) under nodal forces F.
Eigen::VectorXd m3_solve(m3_model& m, const std::vector<std::pair<std::size_t, double>>& loads) {
  m.prepare();
  const auto& p = m.particles();
  const std::vector<std::size_t> free = m3_free_dofs(m);
  const Eigen::MatrixXd K = edem_physics::fd_stiffness(m, free, 1e-7);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(free.size()));
  for (const auto& [dof, value] : loads) {
    const auto it = std::find(free.begin(), free.end(), dof);
    REQUIRE(it != free.end());
    f[it - free.begin()] += value;
  }
  const Eigen::VectorXd u_free = K.partialPivLu().solve(f);
  CHECK((K * u_free - f).norm() < 1e-9 * f.norm());
  Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(p.x.size()));
  for (std::size_t c = 0; c < free.size(); ++c)
    u[static_cast<Eigen::Index>(free[c])] = u_free[static_cast<Eigen::Index>(c)];
  return u;
}

std::size_t m3_dof(index_t i, int k) {
  return static_cast<std::size_t>(i) * 3 + static_cast<std::size_t>(k);
}

}  // namespace

TEST_CASE("member 3-D: rotation springs' forces are the gradient of their energy") {
  // a bent, twisted joint: J at the origin, segment a from -x, segment b towards +x+y+z
  const std::array<v3, 5> rest = {v3(0, 0, 0), v3(-0.1, 0, 0), v3(-0.1, 0.1, 0), v3(0.1, 0, 0),
                                  v3(0, 0.1, 0)};
  const std::array<v3, 5> now = {v3(0.001, -0.002, 0.001), v3(-0.1, 0.004, 0.0),
                                 v3(-0.098, 0.1, 0.012), v3(0.099, 0.011, 0.013),
                                 v3(0.003, 0.097, -0.02)};
  const edem::linear::params<double> k{2e3};
  const auto check = [&](auto kin) {
    using K = decltype(kin);
    const auto ref = K::template reference_from<double, 3>(rest);
    CHECK(std::abs(K::template measure<double, 3>(ref, rest).deformation) < 1e-15);
    const double d = K::template measure<double, 3>(ref, now).deformation;
    CAPTURE(K::name);
    CHECK(std::abs(d) > 1e-3);  // the state is deformed about every axis
    auto r = edem::testing::spring_force_is_energy_gradient<K, edem::linear, double, 3>(ref, k, now,
                                                                                        1e-7, 1e-6);
    CHECK_MESSAGE(r.ok(), r.text());
    r = edem::testing::spring_net_force_and_moment<K, edem::linear, double, 3>(ref, k, now, 1e-10);
    CHECK_MESSAGE(r.ok(), r.text());
    r = edem::testing::spring_rigid_motion_invariance<K, edem::linear, double, 3>(
        rest, k, now, v3(0.3, -2, 1), 0.7, 1e-9);
    CHECK_MESSAGE(r.ok(), r.text());
  };
  check(edem::member_torsion{});
  check(edem::member_bending_y{});
  check(edem::member_bending_z{});
}

TEST_CASE("member 3-D: the analytic gradient is the dual-number gradient of the same angle") {
  // the reference: the formula of frame_rotation.hpp evaluated in forward-mode dual numbers
  // (math/dual.hpp), an independent differentiation of the same angle
  edem_physics::splitmix rng(77);
  const auto u = [&](double lo, double hi) { return lo + (hi - lo) * (rng.symmetric() + 1) / 2; };
  const auto check = [&]<int axis>(std::integral_constant<int, axis>) {
    using K = edem::frame_rotation<axis>;
    double worst = 0;
    for (int trial = 0; trial < 200; ++trial) {
      std::array<v3, 5> rest = {v3(0, 0, 0), v3(-0.1, 0, 0), v3(-0.1, 0.1, 0), v3(0.1, 0, 0),
                                v3(0, 0.1, 0)};
      std::array<v3, 5> now;
      for (std::size_t n = 0; n < 5; ++n)
        now[n] = rest[n] + v3(u(-0.03, 0.03), u(-0.03, 0.03), u(-0.03, 0.03));
      const auto ref = K::template reference_from<double, 3>(rest);
      const auto m = K::template measure<double, 3>(ref, now);
      using T = edem::detail::dual<double, 15>;
      std::array<edem::detail::triple<T>, 5> xd;
      for (std::size_t n = 0; n < 5; ++n)
        for (std::size_t k = 0; k < 3; ++k)
          xd[n][k] = T::variable(now[n][static_cast<Eigen::Index>(k)], n * 3 + k);
      std::array<T, 9> r;
      REQUIRE(edem::detail::frame_pair_rotation(xd, r));
      const T angle = edem::detail::frame_angle<axis>(r, ref.r0);
      CHECK(m.deformation == doctest::Approx(angle.v).epsilon(1e-13));
      for (std::size_t n = 0; n < 5; ++n)
        for (std::size_t k = 0; k < 3; ++k)
          worst = std::max(worst, std::abs(m.gradient[n][static_cast<Eigen::Index>(k)] -
                                           angle.d[n * 3 + k]));
    }
    CAPTURE(K::name);
    CHECK(worst < 1e-11);  // the gradient is O(10 / m): rounding
  };
  check(std::integral_constant<int, 0>{});
  check(std::integral_constant<int, 1>{});
  check(std::integral_constant<int, 2>{});
  // a half turn of frame b about frame a's axis: the bending angle about e3 is atan2(0, 0),
  // which has no gradient; the spring gives no force (as the dual numbers do), not NaN
  const std::array<v3, 5> rest = {v3(0, 0, 0), v3(-0.1, 0, 0), v3(-0.1, 0.1, 0), v3(0.1, 0, 0),
                                  v3(0, 0.1, 0)};
  std::array<v3, 5> turned = rest;
  turned[4] = v3(0, -0.1, 0);
  const auto ref = edem::member_bending_z::reference_from<double, 3>(rest);
  const auto m = edem::member_bending_z::measure<double, 3>(ref, turned);
  CHECK(m.deformation == 0.0);
  for (const auto& g : m.gradient) CHECK(g.norm() == 0.0);
}

TEST_CASE("member 3-D: a rotation about one frame axis is measured exactly by that spring") {
  // frame a: e1 = +x, e2 = +y, e3 = +z; frame b starts aligned; rotate b's nodes about J
  const std::array<v3, 5> rest = {v3(0, 0, 0), v3(-0.2, 0, 0), v3(-0.2, 0.05, 0), v3(0.2, 0, 0),
                                  v3(0, 0.05, 0)};
  for (int axis = 0; axis < 3; ++axis)
    for (const double angle : {-1.2, -0.3, 0.05, 0.8, 2.5}) {
      const Eigen::Matrix3d rot = Eigen::AngleAxisd(angle, v3::Unit(axis)).toRotationMatrix();
      auto now = rest;
      now[3] = rot * rest[3];
      now[4] = rot * rest[4];
      const auto angle_of = [&](auto kin) {
        using K = decltype(kin);
        return K::template measure<double, 3>(K::template reference_from<double, 3>(rest), now)
            .deformation;
      };
      const double got[3] = {angle_of(edem::member_torsion{}), angle_of(edem::member_bending_y{}),
                             angle_of(edem::member_bending_z{})};
      CAPTURE(axis);
      CAPTURE(angle);
      for (int k = 0; k < 3; ++k)
        CHECK(got[k] == doctest::Approx(k == axis ? angle : 0.0).epsilon(1e-12).scale(1));
    }
}

TEST_CASE("member 3-D: a cantilever bends about both axes and twists as the closed forms") {
  const double l = 1.2, P = 200, T = 50;
  for (const int n : {8, 16}) {
    m3_model m(1e-6);
    const auto s = m3_spec(v3(0, 0, 0), v3(l, 0, 0), v3(0, 1, 0), n);  // local y = y, z = z
    const auto beam = edem::build::add_member_3d<m3_rod, m3_twist, m3_bend_y, m3_bend_z>(m, s);
    edem::build::clamp_3d<m3_twist, m3_bend_y, m3_bend_z>(m, beam, false, s);
    const index_t tip = beam.last();
    const double E = s.moe, G = s.shear_modulus, L = l / n;
    const double discrete = 1 + 1.0 / (2.0 * n * n);
    // tip load along y: bending about local z (I_z); along z: about local y (I_y)
    const auto uy = m3_solve(m, {{m3_dof(tip, 1), P}});
    const auto uz = m3_solve(m, {{m3_dof(tip, 2), P}});
    const double dy = uy[static_cast<Eigen::Index>(m3_dof(tip, 1))];
    const double dz = uz[static_cast<Eigen::Index>(m3_dof(tip, 2))];
    const double eb_y = P * l * l * l / (3 * E * s.section.iz),
                 eb_z = P * l * l * l / (3 * E * s.section.iy);
    CAPTURE(n);
    CHECK(dy == doctest::Approx(eb_y * discrete).epsilon(1e-6));
    CHECK(dz == doctest::Approx(eb_z * discrete).epsilon(1e-6));
    // the calibration report says what the model does: its ratio, its springs' kb
    const auto cal = edem::build::calibrate(s);
    CHECK(dy == doctest::Approx(eb_y * cal.cantilever_ratio).epsilon(1e-6));
    const auto& bz = m.springs<m3_bend_z>();
    const auto& by = m.springs<m3_bend_y>();
    CHECK(bz.params[0].k == doctest::Approx(cal.kb_z * E).epsilon(1e-14));
    CHECK(by.params[0].k == doctest::Approx(cal.kb_y * E).epsilon(1e-14));
    CHECK(m.springs<m3_twist>().params[0].k == doctest::Approx(cal.torsion).epsilon(1e-14));
    CHECK(m.particles().mass[static_cast<std::size_t>(beam.orientation[0])] ==
          doctest::Approx(cal.arm_mass_fraction * s.density * s.section.area * L).epsilon(1e-12));
    CHECK(dy == doctest::Approx(eb_y).epsilon(0.01));
    CHECK(dz == doctest::Approx(eb_z).epsilon(0.01));
    CHECK(std::abs(uy[static_cast<Eigen::Index>(m3_dof(tip, 2))]) < 1e-9 * dy);  // no coupling
    // tip torque as a couple on the last segment: +F z on its orientation particle, -F z on
    // its first node, F = T / arm
    const index_t q = beam.orientation.back(), base = beam.nodes[beam.nodes.size() - 2];
    const double arm = edem::build::member_arm(s);
    const auto ut = m3_solve(m, {{m3_dof(q, 2), T / arm}, {m3_dof(base, 2), -T / arm}});
    const double twist = (ut[static_cast<Eigen::Index>(m3_dof(q, 2))] -
                          ut[static_cast<Eigen::Index>(m3_dof(base, 2))]) /
                         arm;
    CHECK(twist == doctest::Approx(T * (l - L / 2) / (G * s.section.j)).epsilon(1e-6));
  }
}

TEST_CASE("member 3-D: a cantilever's first bending and torsion frequencies are the continuum's") {
  // Euler-Bernoulli: omega_1 = 1.8751^2 sqrt(E I / (rho A l^4)) about each axis;
  // Saint-Venant: omega_1 = (pi / 2) sqrt(G J / (rho I_p)) / l. The lumped chain's masses
  // (the orientation particles carry the rotary inertia about the axis) must give them.
  const double l = 1.2;
  m3_model m(1e-6);
  const auto s = m3_spec(v3(0, 0, 0), v3(l, 0, 0), v3(0, 1, 0), 24);
  const auto beam = edem::build::add_member_3d<m3_rod, m3_twist, m3_bend_y, m3_bend_z>(m, s);
  edem::build::clamp_3d<m3_twist, m3_bend_y, m3_bend_z>(m, beam, false, s);
  m.prepare();
  const auto free = m3_free_dofs(m);
  const Eigen::VectorXd w = edem_physics::frequencies(edem_physics::fd_stiffness(m, free, 1e-7),
                                                      edem_physics::dof_masses(m, free));
  const double rho = s.density, A = s.section.area;
  const double beta = 1.8751040687;
  const double expected[3] = {
      beta * beta * std::sqrt(s.moe * s.section.iz / (rho * A)) / (l * l),  // about z (weak)
      beta * beta * std::sqrt(s.moe * s.section.iy / (rho * A)) / (l * l),  // about y
      M_PI / 2 * std::sqrt(s.shear_modulus * s.section.j / (rho * (s.section.iy + s.section.iz))) /
          l};
  for (const double want : expected) {
    double nearest = 0;
    for (Eigen::Index k = 0; k < w.size(); ++k)
      if (std::abs(w[k] - want) < std::abs(nearest - want)) nearest = w[k];
    CAPTURE(want);
    CHECK(nearest == doctest::Approx(want).epsilon(0.01));
  }
  CHECK(w[0] == doctest::Approx(expected[0]).epsilon(0.01));  // the weak axis comes first
}

TEST_CASE("member 3-D: a portal frame sways as slope-deflection gives, in and out of plane") {
  const double h = 2.7, b = 3.6, H = 1000;
  double previous_error = 1;
  for (const int n : {8, 16, 32}) {
    m3_model m(1e-6);
    // columns along z (local y = x), the beam along x (local y = z): in-plane bending of
    // all three is about their local z = global +-y
    const auto sl = m3_spec(v3(0, 0, 0), v3(0, 0, h), v3(1, 0, 0), n);
    const auto left = edem::build::add_member_3d<m3_rod, m3_twist, m3_bend_y, m3_bend_z>(m, sl);
    auto sr = m3_spec(v3(b, 0, 0), v3(b, 0, h), v3(1, 0, 0), n);
    const auto right = edem::build::add_member_3d<m3_rod, m3_twist, m3_bend_y, m3_bend_z>(m, sr);
    auto sb = m3_spec(v3(0, 0, h), v3(b, 0, h), v3(0, 0, 1), n);
    sb.start_node = left.last();
    sb.end_node = right.last();
    const auto beam = edem::build::add_member_3d<m3_rod, m3_twist, m3_bend_y, m3_bend_z>(m, sb);
    edem::build::add_rigid_joint_3d<m3_twist, m3_bend_y, m3_bend_z>(m, left, true, sl, beam, false,
                                                                    sb);
    edem::build::add_rigid_joint_3d<m3_twist, m3_bend_y, m3_bend_z>(m, right, true, sr, beam, true,
                                                                    sb);
    edem::build::clamp_3d<m3_twist, m3_bend_y, m3_bend_z>(m, left, false, sl);
    edem::build::clamp_3d<m3_twist, m3_bend_y, m3_bend_z>(m, right, false, sr);
    const index_t top = left.last();
    const double a = sl.moe * sl.section.iz / h, c = sb.moe * sb.section.iz / b;
    const auto ux = m3_solve(m, {{m3_dof(top, 0), H}});
    const double sway = (ux[static_cast<Eigen::Index>(m3_dof(left.last(), 0))] +
                         ux[static_cast<Eigen::Index>(m3_dof(right.last(), 0))]) /
                        2;
    const double hand = H * h * h * (2 * a + 3 * c) / (4 * a * (3 * a + 18 * c));
    const double error = std::abs(sway / hand - 1);
    // out of plane, H/2 on each column top: the beam turns about its axis untwisted (a
    // load on one top only would also yaw the beam against the columns' torsion)
    const auto uy =
        m3_solve(m, {{m3_dof(left.last(), 1), H / 2}, {m3_dof(right.last(), 1), H / 2}});
    const double out = uy[static_cast<Eigen::Index>(m3_dof(top, 1))];
    const double cantilevers =
        H / 2 * h * h * h / (3 * sl.moe * sl.section.iy) * (1 + 1.0 / (2.0 * n * n));
    CAPTURE(n);
    CAPTURE(error);
    CHECK(error < previous_error);  // converges
    if (n >= 16) CHECK(error < 0.01);
    CHECK(out == doctest::Approx(cantilevers).epsilon(1e-6));
    previous_error = error;
  }
}
