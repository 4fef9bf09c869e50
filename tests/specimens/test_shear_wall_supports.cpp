// SPDX-License-Identifier: MIT
// The shear wall's supports and evaluation (specimens/shear_wall.hpp, docs/shear_wall.md):
// moment equilibrium of the wall above the sill, the tie-rod against the roller, the rocking
// and the actual shear deformation angle, any nail law.
#include <doctest/doctest.h>

#include <edem/laws/linear.hpp>
#include <edem/specimens/shear_wall.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

namespace {

using edem::specimens::basic_shear_wall;
using edem::specimens::shear_wall;
using edem::specimens::shear_wall_params;
using edem::specimens::shear_wall_sample;
using v2 = edem::vec<double, 2>;

/// The coarse wall of these tests: nails, cells and frame particles every 300 mm, driven at
/// 50 mm/s (a third of the particles, 2e4 steps per 10 mm of drive).
shear_wall_params coarse(double drive_m) {
  shear_wall_params p;
  p.nail_spacing = 0.300;
  p.cell = 0.300;
  p.member_spacing = 0.300;
  p.rate = 0.050;
  p.record_interval = 2e-4;
  p.max_displacement = drive_m;
  return p;
}

/// Force [N] that spring s of store `st` puts on its node `a`: -P dd/dx_a.
template <class Store>
v2 nodal_force(const Store& st, const edem::particle_set<double, 2>& pt, std::size_t s,
               std::size_t a) {
  using K = typename Store::kinematics;
  const auto m = K::template measure<double, 2>(st.reference[s], st.gather(pt.x, s));
  return -st.force[s] * m.gradient[a];
}

double cross(const v2& r, const v2& f) { return r[0] * f[1] - r[1] * f[0]; }

template <class Wall>
shear_wall_sample drive(Wall& w) {
  shear_wall_sample last;
  w.run([&](const Wall&, const shear_wall_sample& s) { last = s; }, {});
  return last;
}

}  // namespace

TEST_CASE("shear wall: moment equilibrium of the wall above the sill, V H = N B + nails + rod") {
  // Free body: columns, beam and panel (everything but the sill, the tie-rod anchor and the
  // loading point). Moments about the left column's foot, from the spring forces that cross
  // into the body, each from its own store: the loading rod at A, the tie-rod at A, the
  // bearings and clamps at the column feet, the nails into the sill. The damping drag
  // (particle viscous, on absolute velocity) also acts on the body; inertia is negligible in
  // this quasi-static drive. Premise: the wall is loaded well past its knee, no failure yet.
  const shear_wall_params p = coarse(0.040);
  shear_wall w(p);
  const shear_wall_sample s = drive(w);
  REQUIRE(w.failures().empty());
  REQUIRE(s.load > 3e3);
  const auto& m = w.model();
  const auto& pt = m.particles();
  const v2 ref = pt.position(w.left_column().first());
  const auto at = [&](edem::index_t i) { return v2(pt.position(i) - ref); };

  // the load: the loading rod's force on A, and the tie-rod's
  const auto& normal = m.springs<shear_wall::normal>();
  const v2 rod_force = nodal_force(normal, pt, w.loading_spring(), 0);
  const double M_load = cross(at(w.node_a()), rod_force);
  const auto& ties = m.springs<shear_wall::tie_rod_spring>();
  const double M_tie = cross(at(w.node_a()), nodal_force(ties, pt, w.tie_rod_left(), 1));
  // the feet: clamp (axial, shear) and bearing on the column end (node 1 of each)
  double M_feet = 0, N_right = 0;
  for (std::size_t j = 0; j < 2; ++j) {  // bottom-left, bottom-right
    const auto& jt = w.joints()[j];
    const edem::index_t foot = jt.column_node;
    const v2 f = nodal_force(m.springs<shear_wall::joint_axial>(), pt, jt.springs.axial, 1) +
                 nodal_force(m.springs<shear_wall::joint_shear>(), pt, jt.springs.shear, 1) +
                 nodal_force(m.springs<shear_wall::bearing_spring>(), pt, jt.bearing, 1);
    M_feet += cross(at(foot), f);
    if (j == 1) N_right = f[1];
  }
  // the nails into the sill: force on their panel node (node 0 of the slip spring)
  const auto& nails = m.springs<shear_wall::nail_spring>();
  double M_nails = 0;
  for (const auto& n : w.nails())
    if (n.member == 0) M_nails += cross(at(n.panel_node), nodal_force(nails, pt, n.spring, 0));
  // drag: -C_i v_i on every particle of the body
  std::vector<bool> outside(static_cast<std::size_t>(pt.size()), false);
  for (const auto i : w.sill().nodes) outside[static_cast<std::size_t>(i)] = true;
  outside[static_cast<std::size_t>(w.loading_point())] = true;
  outside[static_cast<std::size_t>(ties.nodes[w.tie_rod_left()][0])] = true;
  double M_drag = 0;
  for (edem::index_t i = 0; i < pt.size(); ++i)
    if (!outside[static_cast<std::size_t>(i)])
      M_drag += cross(at(i), -pt.damping[static_cast<std::size_t>(i)] * pt.velocity(i));

  const double VH = s.load * p.height;
  CAPTURE(VH);
  CAPTURE(M_load);
  CAPTURE(M_tie);
  CAPTURE(M_feet);
  CAPTURE(M_nails);
  CAPTURE(M_drag);
  // the load's moment is V H (A moves little in y); the bearing of the right foot carries the
  // overturning as N B; together the terms balance to 2 % of V H
  CHECK(-M_load == doctest::Approx(VH).epsilon(0.01));
  CHECK(N_right > 0.5 * VH / p.width);
  CHECK(std::abs(M_load + M_tie + M_feet + M_nails + M_drag) < 0.02 * VH);
}

TEST_CASE(
    "shear wall: the tie-rod follows the column, the roller lifts its foot by H gamma^2 / 2") {
  // To see the kinematics alone the other vertical compliances are made stiff: a thick rod
  // and stiff bearings (the defaults add the rod's stretch and the embedment under it to the
  // foot's lift: docs/shear_wall.md). The full wall, driven at 20 mm/s to just past 1/20 rad.
  shear_wall_params p;
  p.rate = 0.020;
  p.record_interval = 2e-4;
  p.tie_rod_diameter = 0.10;
  p.bearing_e90 *= 100;
  p.max_displacement = 0.1252;
  double lift_rod = 0, lift_roller = 0, gamma = 0;
  {
    shear_wall w(p);
    REQUIRE(w.tie_rod_left() != shear_wall::npos);
    const auto s = drive(w);
    lift_rod = s.left_foot_v;
    gamma = s.angle;
    REQUIRE(w.failures().empty());  // premise: still intact at 1/20 rad
  }
  p.tie_rod = edem::specimens::wall_tie_rod::roller;
  {
    shear_wall w(p);
    REQUIRE(w.tie_rod_left() == shear_wall::npos);
    lift_roller = drive(w).left_foot_v;
  }
  REQUIRE(gamma > 0.049);
  CHECK(lift_rod < 0.6e-3);
  // the roller holds the column top at y = H as the column tilts: the foot rises ~H gamma^2/2
  CHECK(lift_roller > 0.8 * p.height * gamma * gamma / 2);
  CHECK(lift_roller > lift_rod + 2e-3);
}

TEST_CASE("shear wall: no rocking with rigid supports, gamma0 = gamma, rocking removed otherwise") {
  shear_wall_params p = coarse(0.040);
  {
    shear_wall_params r = p;  // rigid clamps, bearings, tie-rod and members
    r.clamp.p1 *= 100;
    r.clamp.p2 *= 100;
    r.clamp.p3 *= 100;
    r.bearing_e90 *= 100;
    r.tie_rod_diameter = 0.10;
    r.moe *= 10;
    shear_wall w(r);
    const auto s = drive(w);
    REQUIRE(s.angle > 0.015);
    CHECK(s.actual_angle == doctest::Approx(s.angle).epsilon(0.01));
  }
  // the defaults: gamma0 = gamma - (v_left - v_right) / B, from the feet by hand
  shear_wall w(p);
  const auto s = drive(w);
  const auto& pt = w.model().particles();
  const auto vy = [&](edem::index_t i) { return pt.x[pt.offset(i) + 1] - pt.x0[pt.offset(i) + 1]; };
  const double theta = (vy(w.left_column().first()) - vy(w.right_column().first())) / p.width;
  CHECK(s.rocking == doctest::Approx(theta).epsilon(1e-12));
  CHECK(s.actual_angle == doctest::Approx(s.angle - theta).epsilon(1e-12));
  CHECK(theta > 0);  // the wall rocks with the load: left foot up, right foot down
  CHECK(vy(w.right_column().first()) < 0);
}

TEST_CASE("shear wall: any nail law, with its own parameters") {
  // linear nails with CN50's initial stiffness: no fracture, and the load at a small drive is
  // the same as with the trilinear law below its first knee (the same stiffness there)
  shear_wall_params p = coarse(0.001);
  basic_shear_wall<edem::linear> lin(p, {0.75e3 / 0.6e-3});
  const auto a = drive(lin);
  shear_wall tri(p);
  const auto b = drive(tri);
  CHECK(a.load > 0);
  CHECK(a.load == doctest::Approx(b.load).epsilon(0.05));
  CHECK(lin.nail_parameters().k == doctest::Approx(1.25e6));
}
