// SPDX-License-Identifier: MIT
// The two-spring frame joint (laws/frame_joint.hpp) in a model: a C120 column-sill joint,
// axial force from Table 2, shear from its own law, fracture of one component at its D3
// removing the other too in the same step through the model's fracture links (either way
// round; reported and counted by broken_count()), net force zero throughout, links checked.
#include "law_test_support.hpp"

#include <edem/edem.hpp>
#include <edem/kinematics/local_axes.hpp>
#include <edem/laws/frame_joint.hpp>
#include <edem/laws/pentalinear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using joint_axial = edem::spring<edem::axial_component, edem::pentalinear>;
using joint_shear = edem::spring<edem::shear_component, edem::linear>;
using joint_shear_nl = edem::spring<edem::shear_component, edem::trilinear>;
using frame_model = edem::model<double, 2, edem::no_damping, edem::central_difference, joint_axial,
                                joint_shear, joint_shear_nl>;
constexpr double dt = 1.0 / 1024.0;

/// Sill node 0 fixed at the origin, column node 1 coincident and driven by u(k) (m).
struct joint_specimen {
  frame_model m{dt};
  std::vector<edem::vec<double, 2>> path;
  explicit joint_specimen(std::vector<edem::vec<double, 2>> u) : path(std::move(u)) {
    m.add_particle({0, 0}, 1.0);
    m.add_particle({0, 0}, 1.0);
    m.fix(0);
    for (int k = 0; k < 2; ++k)
      m.prescribe(1, k, [this, k](double t) {
        const auto i = static_cast<std::size_t>(std::llround(t / dt));
        return path[std::min(i, path.size() - 1)][k];
      });
  }
};

}  // namespace

TEST_CASE("frame joint: C120 axial + linear shear, tension fracture removes the shear spring") {
  const double ks = 2e6;  // N/m, shear stiffness of the joint (a user's choice)
  std::vector<edem::vec<double, 2>> u;
  for (int k = 0; k <= 400; ++k) u.emplace_back(-0.01e-3 * k, 0.05e-3 * k);  // to 20 mm up
  joint_specimen sp(u);
  edem::frame_joints<frame_model, joint_axial, joint_shear> joints(sp.m);
  const auto j = joints.add(0, 1, {0.0, 1.0}, edem::paper::c120<double>(), {ks});
  CHECK(j.axial == 0);
  CHECK(j.shear == 0);
  edem::fracture_recorder<double> rec;
  std::size_t k_break = 0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    sp.m.step(rec);
    const double up = u[k][1], slide = u[k][0];
    const auto& ax = sp.m.springs<joint_axial>();
    const auto& sh = sp.m.springs<joint_shear>();
    if (!ax.broken[0]) {
      CAPTURE(k);
      // axial: Table 2 at the vertical displacement; shear: t = perp((0,1)) = (-1, 0)
      CHECK(ax.force[0] == doctest::Approx(1e3 * law_test::c120_kN(up * 1e3)).epsilon(1e-9));
      CHECK(sh.force[0] == doctest::Approx(ks * (-slide)).epsilon(1e-9));
      k_break = k + 1;
    } else {
      CHECK(sh.broken[0] == 1);
      CHECK(ax.force[0] == 0.0);
      CHECK(sh.force[0] == 0.0);
    }
  }
  const std::size_t expected = [&] {
    for (std::size_t k = 0; k < u.size(); ++k)
      if (u[k][1] >= 18e-3) return k;
    return u.size();
  }();
  CHECK(k_break == expected);
  // the fracture event, and the partner's removal reported after it
  REQUIRE(rec.events.size() == 2);
  CHECK(rec.events[0].store == frame_model::store_index<joint_axial>);
  CHECK(rec.events[0].step == expected);
  CHECK(rec.events[0].deformation >= 18e-3);
  CHECK(rec.events[1].store == frame_model::store_index<joint_shear>);  // then its partner
  CHECK(rec.events[1].step == expected);
  CHECK(rec.events[1].spring == j.shear);
  // the partner's force in the step of the break (shear d = -slide = 0.01 mm per step)
  CHECK(rec.events[1].force_before ==
        doctest::Approx(ks * 0.01e-3 * static_cast<double>(expected)));
  CHECK(sp.m.broken_count() == 2);  // the partner counts like any fracture
  // after the break the column node gets no force from the joint
  sp.m.evaluate_forces();
  CHECK(sp.m.particles().force(1).norm() == 0.0);
  CHECK(sp.m.particles().force(0).norm() == 0.0);
}

TEST_CASE("frame joint: compression bearing and a trilinear shear that breaks first") {
  // press down 5 mm while sliding 30 mm: the shear component (CN50-like trilinear, D3 25 mm)
  // breaks first and takes the axial component with it
  std::vector<edem::vec<double, 2>> u;
  for (int k = 0; k <= 300; ++k) u.emplace_back(-0.1e-3 * k, -5e-3 * std::min(1.0, k / 50.0));
  joint_specimen sp(u);
  edem::frame_joints<frame_model, joint_axial, joint_shear_nl> joints(sp.m);
  joints.add(0, 1, {0.0, 1.0}, edem::paper::c120<double>(), edem::paper::cn50<double>());
  edem::fracture_recorder<double> rec;
  bool seen_break = false;
  for (std::size_t k = 0; k < u.size(); ++k) {
    sp.m.step(rec);
    const auto& ax = sp.m.springs<joint_axial>();
    const auto& sh = sp.m.springs<joint_shear_nl>();
    if (!sh.broken[0]) {
      CHECK_FALSE(ax.broken[0]);
      CHECK(ax.force[0] == doctest::Approx(1e3 * law_test::c120_kN(u[k][1] * 1e3)).epsilon(1e-9));
      CHECK(sh.force[0] == doctest::Approx(1e3 * law_test::cn50_kN(-u[k][0] * 1e3)).epsilon(1e-9));
      const edem::vec<double, 2> net = sp.m.particles().force(0) + sp.m.particles().force(1);
      CHECK(net.norm() <= 1e-9 * 3e4);
    } else {
      seen_break = true;
      CHECK(ax.broken[0] == 1);
      CHECK(ax.force[0] == 0.0);
    }
  }
  CHECK(seen_break);
  CHECK(sp.m.broken_count() == 2);
  REQUIRE(rec.events.size() == 2);
  CHECK(rec.events[0].store == frame_model::store_index<joint_shear_nl>);
  CHECK(rec.events[1].store == frame_model::store_index<joint_axial>);
  CHECK(rec.events[1].step == rec.events[0].step);  // removed in the same step
  // the axial component was bearing at -5 mm: Table 2 compression, -(12 + 13 * 3/14) kN
  CHECK(rec.events[1].force_before == doctest::Approx(1e3 * law_test::c120_kN(-5.0)).epsilon(1e-9));
}

TEST_CASE("frame joint: links are checked") {
  joint_specimen sp({edem::vec<double, 2>(0, 0)});
  edem::frame_joints<frame_model, joint_axial, joint_shear> joints(sp.m);
  CHECK_THROWS_WITH_AS(joints.link(0, 0), doctest::Contains("axial spring index"),
                       std::invalid_argument);
  joints.add(0, 1, {0.0, 1.0}, edem::paper::c120<double>(), {1e6});
  CHECK_THROWS_WITH_AS(joints.link(0, 0), doctest::Contains("already linked"),
                       std::invalid_argument);
}

TEST_CASE("model: fracture links remove linked springs in the same step, along chains") {
  // three springs from one fixed node to three free ones; 0 (pentalinear, breaks at D3 in
  // tension) is linked to 1 (linear), 1 to 2 (linear): pulling node 1 past D3 removes all
  // three in that step, reported in link order and counted
  using axial_pl = edem::spring<edem::axial, edem::pentalinear>;
  using axial_lin = edem::spring<edem::axial, edem::linear>;
  using chain_model =
      edem::model<double, 2, edem::no_damping, edem::central_difference, axial_pl, axial_lin>;
  chain_model m(dt);
  m.add_particle({0, 0}, 1.0);
  for (int i = 1; i <= 3; ++i) m.add_particle({static_cast<double>(i), 1.0}, 1.0);
  m.fix(0);
  const auto c120 = edem::paper::c120<double>();
  const auto a = m.add<axial_pl>({0, 1}, c120);
  const auto b = m.add<axial_lin>({0, 2}, {1e3});
  const auto c = m.add<axial_lin>({0, 3}, {1e3});
  m.link_fracture<axial_pl, axial_lin>(a, b);
  m.link_fracture<axial_lin, axial_lin>(b, c);
  CHECK_THROWS_AS((m.link_fracture<axial_lin, axial_lin>(c, c)), std::invalid_argument);
  CHECK_THROWS_AS((m.link_fracture<axial_pl, axial_lin>(a, 7)), std::invalid_argument);
  m.allow_unstable_dt();
  m.prescribe_velocity(1, 0, 1.0);  // along the spring's axis (1, 1) / sqrt 2: D3 in ~13 steps
  m.prescribe_velocity(1, 1, 1.0);
  m.fix(2);
  m.fix(3);
  edem::fracture_recorder<double> rec;
  std::uint64_t steps = 0;
  while (rec.events.empty() && steps < 100000) {
    m.step(rec);
    ++steps;
  }
  REQUIRE(rec.events.size() == 3);
  CHECK(rec.events[0].store == chain_model::store_index<axial_pl>);
  CHECK(rec.events[1].store == chain_model::store_index<axial_lin>);
  CHECK(rec.events[1].spring == b);
  CHECK(rec.events[2].spring == c);
  for (const auto& e : rec.events) CHECK(e.step == rec.events[0].step);
  CHECK(m.broken_count() == 3);
  CHECK(m.springs<axial_lin>().broken[b] == 1);
  CHECK(m.springs<axial_lin>().broken[c] == 1);
  CHECK(m.springs<axial_lin>().force[b] == 0.0);
}
