// SPDX-License-Identifier: MIT
// Nailing builder: nail layouts counted by hand, one nail spring per position between a
// panel particle and a coincident frame particle, member priority at corners, the linear
// CN50 nail force k s by hand, and bad positions rejected with nothing added.
#include <doctest/doctest.h>

#include "../support/expect_error.hpp"

#include <edem/build/frame_member.hpp>
#include <edem/build/nailing.hpp>
#include <edem/build/panel.hpp>
#include <edem/edem.hpp>

#include <initializer_list>
#include <stdexcept>
#include <string>

namespace {
using normal = edem::spring<edem::axial, edem::linear>;
using rotational = edem::spring<edem::angular, edem::linear>;
using nail_spring = edem::spring<edem::slip, edem::linear>;
using wall_model = edem::model<double, 2, edem::particle_viscous, edem::central_difference, normal,
                               rotational, nail_spring>;
using V = edem::vec<double, 2>;

/// CN50 initial stiffness P1 / D1 = 0.75 kN / 0.6 mm (docs/method.md section 5, Table 1) [N/m].
constexpr double k_cn50 = 0.75e3 / 0.6e-3;

using edem_test::expect_error;

edem::build::frame_member_spec<double> timber(V a, V b, const std::vector<V>& nails) {
  edem::build::frame_member_spec<double> s;
  s.start = a;
  s.end = b;
  s.width = 0.1;
  s.depth = 0.1;
  s.moe = 7.5e9;
  s.density = 450;
  s.spacing = 0.1;
  s.through = edem::build::points_on_segment(a, b, nails);
  return s;
}

edem::build::panel_spec<double> plywood(double w, double h, const std::vector<V>& nails) {
  edem::build::panel_spec<double> p;
  p.width = w;
  p.height = h;
  p.thickness = 0.009;
  p.shear_modulus = 0.5e9;
  p.density = 550;
  p.cell = 0.05;
  p.through = nails;
  return p;
}
}  // namespace

TEST_CASE("nailing: layouts at a largest spacing, counted by hand") {
  using edem::build::nail_positions_along;
  // 2.4 m at 150 mm: 16 intervals, 17 nails
  const auto a = nail_positions_along<double>(V(0, 0), V(0, 2.4), 0.15);
  CHECK(a.size() == 17);
  CHECK(a[1][1] == doctest::Approx(0.15));
  CHECK(a.back()[1] == 2.4);
  // 2.5 m at 150 mm: 16.7 -> 17 intervals of 147.06 mm, 18 nails
  const auto b = nail_positions_along<double>(V(0, 0), V(0, 2.5), 0.15);
  CHECK(b.size() == 18);
  CHECK(b[1][1] == doctest::Approx(2.5 / 17));
  // 0.9 x 2.4 rectangle: 6 + 16 + 6 + 16 intervals = 44 nails, corners once
  const auto c = edem::build::perimeter_nail_positions<double>(V(0, 0), V(0.9, 2.4), 0.15);
  CHECK(c.size() == 44);
  CHECK(c[0] == V(0, 0));
  CHECK(c[6] == V(0.9, 0));
  CHECK(c[22] == V(0.9, 2.4));
  expect_error<std::invalid_argument>(
      [] { nail_positions_along<double>(V(0, 0), V(1, 0), -0.125); }, {"nail spacing", "= -0.125"});
  expect_error<std::invalid_argument>([] { nail_positions_along<double>(V(1, 1), V(1, 1), 0.15); },
                                      {"nail line length", "= 0"});
  expect_error<std::invalid_argument>(
      [] { edem::build::perimeter_nail_positions<double>(V(1, 1), V(0, 2), 0.15); },
      {"upper corner", "(0, 2)"});
}

TEST_CASE("nailing: one spring per nail between coincident panel and frame particles") {
  wall_model m(1e-6, {0.05});
  // frame: sill along y = 0, column along x = 0; panel 0.6 x 0.3 over them
  const auto nails = edem::build::perimeter_nail_positions<double>(V(0, 0), V(0.6, 0.3), 0.15);
  REQUIRE(nails.size() == 4 + 2 + 4 + 2);
  std::vector<V> framed;  // the nails on the sill and the column
  for (const auto& p : nails)
    if (p[1] == 0.0 || p[0] == 0.0) framed.push_back(p);
  REQUIRE(framed.size() == 5 + 2);  // bottom 0..0.6 (5) and left 0.15, 0.3 (the corner once)
  const auto column = edem::build::add_frame_member(m, timber(V(0, 0), V(0, 0.3), framed));
  const auto sill = edem::build::add_frame_member(m, timber(V(0, 0), V(0.6, 0), framed));
  const auto sheet = edem::build::add_panel(m, plywood(0.6, 0.3, framed));
  const auto before = m.particles().size();
  const auto added = edem::build::add_nails<nail_spring>(m, framed, {k_cn50}, sheet, column, sill);
  CHECK(m.particles().size() == before);  // the builders placed all particles already
  REQUIRE(added.size() == framed.size());
  CHECK(m.springs<nail_spring>().size() == framed.size());
  for (std::size_t k = 0; k < added.size(); ++k) {
    const auto& n = added[k];
    CAPTURE(k);
    CHECK(n.spring == k);
    CHECK(n.panel_node != n.frame_node);
    CHECK(m.particles().position(n.panel_node) == framed[k]);
    CHECK(m.particles().position(n.frame_node) == framed[k]);
    CHECK(m.springs<nail_spring>().nodes[k][0] == n.panel_node);
    CHECK(m.springs<nail_spring>().nodes[k][1] == n.frame_node);
    CHECK(m.springs<nail_spring>().reference[k].offset.norm() == 0.0);
  }
  // the corner nail goes into the first member passed (the column), the others by position
  CHECK(added[0].member == 0);
  CHECK(added[0].frame_node == column.first());
  CHECK(added[1].member == 1);  // (0.15, 0) is on the sill only
  CHECK(added[1].frame_node == sill.node_at(V(0.15, 0)));
  CHECK(added.back().member == 0);
}

TEST_CASE("nailing: a linear CN50 nail pulls with k s (k = P1/D1 = 1.25e6 N/m)") {
  wall_model m(1e-6, {0.05});
  const std::vector<V> at{V(0.2, 0)};
  const auto sill = edem::build::add_frame_member(m, timber(V(0, 0), V(0.4, 0), at));
  const auto sheet = edem::build::add_panel(m, plywood(0.4, 0.2, at));
  const auto n = edem::build::add_nails<nail_spring>(m, at, {k_cn50}, sheet, sill);
  REQUIRE(n.size() == 1);
  // move the panel particle by d; the frame particle (and everything else) stays
  const V d(1e-4, -2e-4);
  m.set_position(n[0].panel_node, at[0] + d);
  m.evaluate_forces();
  const V f = m.particles().force(n[0].frame_node);
  CHECK(f[0] == doctest::Approx(k_cn50 * d[0]).epsilon(1e-9));  // 125 N
  CHECK(f[1] == doctest::Approx(k_cn50 * d[1]).epsilon(1e-9));  // -250 N
  CHECK(m.springs<nail_spring>().force[0] == doctest::Approx(k_cn50 * d.norm()).epsilon(1e-12));
}

TEST_CASE("nailing: bad positions are rejected with the position named, nothing added") {
  wall_model m(1e-6, {0.05});
  const std::vector<V> at{V(0.1, 0), V(0.3, 0)};
  const auto sill = edem::build::add_frame_member(m, timber(V(0, 0), V(0.4, 0), at));
  const auto sheet = edem::build::add_panel(m, plywood(0.4, 0.2, at));
  // (0.05, 0) is a panel node (cells of 0.05 m) but not a sill particle (0, 0.1, 0.2, ...)
  expect_error<std::invalid_argument>(
      [&] {
        edem::build::add_nails<nail_spring>(m, {V(0.1, 0), V(0.05, 0)}, {k_cn50}, sheet, sill);
      },
      {"nail position", "(0.05, 0)", "frame members", "the nearest is (0", "`through`"});
  expect_error<std::invalid_argument>(
      [&] {
        edem::build::add_nails<nail_spring>(m, {V(0.1, 0), V(0.11, 0)}, {k_cn50}, sheet, sill);
      },
      {"nail position", "(0.11", "panel lattice node", "the nearest is (0.1"});
  expect_error<std::invalid_argument>(
      [&] {
        edem::build::add_nails<nail_spring>(m, {V(0.1, 0), V(0.3, 0), V(0.1, 0)}, {k_cn50}, sheet,
                                            sill);
      },
      {"nail position", "(0.1, 0)", "repeats position 0"});
  expect_error<std::invalid_argument>(
      [&] { edem::build::add_nails<nail_spring>(m, at, {-k_cn50}, sheet, sill); },
      {"stiffness", "-1250000"});
  CHECK(m.springs<nail_spring>().size() == 0);
}

TEST_CASE("nailing: members as a list (any number of studs)") {
  wall_model m(1e-6, {0.05});
  const std::vector<V> at{V(0, 0.1), V(0.2, 0.1), V(0.4, 0.1)};
  std::vector<edem::build::frame_member<double>> studs;
  for (const double x : {0.0, 0.2, 0.4})
    studs.push_back(edem::build::add_frame_member(m, timber(V(x, 0), V(x, 0.2), at)));
  const auto sheet = edem::build::add_panel(m, plywood(0.4, 0.2, at));
  std::vector<const edem::build::frame_member<double>*> list;
  for (const auto& s : studs) list.push_back(&s);
  const auto n = edem::build::add_nails<nail_spring>(m, at, {k_cn50}, sheet, list);
  REQUIRE(n.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(n[k].member == k);
    CHECK(n[k].frame_node == studs[k].node_at(at[k]));
  }
  expect_error<std::invalid_argument>(
      [&] { edem::build::add_nails<nail_spring>(m, at, {k_cn50}, sheet, {}); },
      {"frame member count", "= 0"});
}
