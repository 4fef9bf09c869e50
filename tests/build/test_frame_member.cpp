// SPDX-License-Identifier: MIT
// Frame member builder: particle and spring counts counted by hand, Kn = E A / L0 and
// Ks = 2 E I / (L1 + L2) (= E I / L) evaluated by hand, total mass = density x volume,
// shared and reused particles, and every bad input rejected with its value named.
#include <doctest/doctest.h>

#include "../support/expect_error.hpp"

#include <edem/build/frame_member.hpp>
#include <edem/edem.hpp>

#include <initializer_list>
#include <numeric>
#include <stdexcept>
#include <string>

namespace {
using normal = edem::spring<edem::axial, edem::linear>;
using rotational = edem::spring<edem::angular, edem::linear>;
using frame_model =
    edem::model<double, 2, edem::particle_viscous, edem::central_difference, normal, rotational>;
using V = edem::vec<double, 2>;

using edem_test::expect_error;

edem::build::frame_member_spec<double> timber(V a, V b, double spacing) {
  edem::build::frame_member_spec<double> s;
  s.start = a;
  s.end = b;
  s.width = 0.1;    // m
  s.depth = 0.12;   // m
  s.moe = 7.5e9;    // Pa
  s.density = 450;  // kg/m^3
  s.spacing = spacing;
  return s;
}

double total_mass(const frame_model& m) {
  const auto& ms = m.particles().mass;
  return std::accumulate(ms.begin(), ms.end(), 0.0);
}
}  // namespace

TEST_CASE("frame member: uniform chain, counts, Kn, Ks and masses by hand") {
  frame_model m(1e-6, {0.05});
  const auto mem = edem::build::add_frame_member(m, timber(V(0, 0), V(1, 0), 0.25));
  // 1 m at 0.25 m: 4 segments, 5 particles, 4 normal springs, 3 rotational springs
  CHECK(mem.nodes.size() == 5);
  CHECK(m.particles().size() == 5);
  CHECK(m.springs<normal>().size() == 4);
  CHECK(m.springs<rotational>().size() == 3);
  CHECK(mem.segment_count() == 4);
  const double A = 0.1 * 0.12, I = 0.1 * 0.12 * 0.12 * 0.12 / 12;  // m^2, m^4
  CHECK(mem.area() == doctest::Approx(A).epsilon(1e-15));
  CHECK(mem.inertia() == doctest::Approx(1.44e-5).epsilon(1e-14));
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(m.springs<normal>().params[mem.normal_springs[k]].k ==
          doctest::Approx(7.5e9 * A / 0.25).epsilon(1e-14));  // 3.6e8 N/m
  }
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(m.springs<rotational>().params[mem.rotational_springs[k]].k ==
          doctest::Approx(7.5e9 * I / 0.25).epsilon(1e-14));  // 432000 N m/rad
    CHECK(m.springs<rotational>().nodes[mem.rotational_springs[k]][1] == mem.nodes[k + 1]);
  }
  // tributary masses: half cells at the ends
  const double cell = 450 * A * 0.25;  // kg
  CHECK(m.particles().mass[0] == doctest::Approx(cell / 2).epsilon(1e-14));
  CHECK(m.particles().mass[2] == doctest::Approx(cell).epsilon(1e-14));
  CHECK(m.particles().mass[4] == doctest::Approx(cell / 2).epsilon(1e-14));
  CHECK(total_mass(m) == doctest::Approx(450 * A * 1.0).epsilon(1e-14));
  CHECK(mem.mass == doctest::Approx(450 * A * 1.0).epsilon(1e-14));
  // positions
  CHECK(m.particles().position(mem.nodes[3])[0] == doctest::Approx(0.75));
  CHECK(m.particles().position(mem.last())[0] == 1.0);
}

TEST_CASE("frame member: spacing rounds up to equal segments, oblique axis, count mode") {
  frame_model m(1e-6, {0.05});
  // 0.9 m at 0.2 m: 4.5 -> 5 segments of 0.18 m
  const auto a = edem::build::add_frame_member(m, timber(V(0, 0), V(0.9, 0), 0.2));
  CHECK(a.segment_count() == 5);
  CHECK(a.stations[1] == doctest::Approx(0.18));
  // exact multiple (1.8 / 0.1 is 17.999... in floating point): 18 segments, not 19
  const auto b = edem::build::add_frame_member(m, timber(V(0, 1), V(1.8, 1), 0.1));
  CHECK(b.segment_count() == 18);
  // oblique member (3-4-5 triangle): 5 m at 1 m
  const auto c = edem::build::add_frame_member(m, timber(V(0, 0), V(3, 4), 1.0));
  CHECK(c.segment_count() == 5);
  CHECK(m.particles().position(c.nodes[1])[0] == doctest::Approx(0.6));
  CHECK(m.particles().position(c.nodes[1])[1] == doctest::Approx(0.8));
  // count mode
  auto s = timber(V(0, 2), V(1.2, 2), 0.0);
  s.segments = 6;
  s.through = {V(0.4, 2)};
  const auto d = edem::build::add_frame_member(m, s);
  CHECK(d.segment_count() == 6);
  CHECK(d.node_at(V(0.4, 2)) == d.nodes[2]);
  // total mass: rho A (0.9 + 1.8 + 5 + 1.2)
  CHECK(total_mass(m) == doctest::Approx(450 * 0.012 * 8.9).epsilon(1e-13));
}

TEST_CASE("frame member: through points become particles, Ks from the mean arm") {
  frame_model m(1e-6, {0.05});
  auto s = timber(V(0, 0), V(1, 0), 0.25);
  s.through = {V(0.1, 0), V(1.0, 0), V(0.1 + 1e-8, 0)};  // an end and a near-duplicate merge
  const auto mem = edem::build::add_frame_member(m, s);
  // stations: 0 | 0.1 | then 0.9 m at 0.25 -> 4 x 0.225: 0.325 0.55 0.775 1.0
  REQUIRE(mem.nodes.size() == 6);
  CHECK(mem.stations[1] == doctest::Approx(0.1));
  CHECK(mem.stations[2] == doctest::Approx(0.325));
  CHECK(mem.stations[5] == 1.0);
  CHECK(m.springs<normal>().size() == 5);
  CHECK(m.springs<rotational>().size() == 4);
  const double E = 7.5e9, A = 0.012, I = 1.44e-5;
  CHECK(mem.kn[0] == doctest::Approx(E * A / 0.1));
  CHECK(mem.kn[1] == doctest::Approx(E * A / 0.225));
  CHECK(mem.ks[0] == doctest::Approx(2 * E * I / (0.1 + 0.225)));  // vertex at 0.1
  CHECK(mem.ks[1] == doctest::Approx(E * I / 0.225));              // uniform part
  CHECK(mem.node_at(V(0.1, 0)) == mem.nodes[1]);
  CHECK(mem.node_at(V(0.2, 0)) == edem::build::no_node);
  CHECK(m.particles().mass[static_cast<std::size_t>(mem.nodes[1])] ==
        doctest::Approx(450 * A * (0.1 + 0.225) / 2));
  CHECK(total_mass(m) == doctest::Approx(450 * A * 1.0).epsilon(1e-14));
}

TEST_CASE("frame member: calibrated kb gives Ks = kb MOE") {
  frame_model m(1e-6, {0.05});
  auto s = timber(V(0, 0), V(1, 0), 0.25);
  s.kb = 6.0e-5;  // m^3
  const auto mem = edem::build::add_frame_member(m, s);
  for (const double ks : mem.ks) CHECK(ks == doctest::Approx(6.0e-5 * 7.5e9));
}

TEST_CASE("frame member: members share a corner particle or meet at coincident particles") {
  frame_model m(1e-6, {0.05});
  const auto sill = edem::build::add_frame_member(m, timber(V(0, 0), V(1, 0), 0.25));  // 5
  auto cs = timber(V(1, 0), V(1, 1), 0.5);
  cs.start_node = sill.last();                               // pinned corner: shared particle
  const auto column = edem::build::add_frame_member(m, cs);  // 3 nodes, 2 new
  CHECK(column.first() == sill.last());
  CHECK(m.particles().size() == 7);
  CHECK(m.springs<rotational>().size() == 3 + 1);  // no spring across the members
  // the shared particle got both tributary masses
  CHECK(m.particles().mass[static_cast<std::size_t>(sill.last())] ==
        doctest::Approx(450 * 0.012 * (0.125 + 0.25)));
  CHECK(total_mass(m) == doctest::Approx(450 * 0.012 * 2.0).epsilon(1e-14));

  // a joint: own particle at the sill node under the column's foot
  auto ss = timber(V(0, 2), V(1, 2), 0.25);
  ss.through = {V(0.3, 2)};
  const auto sill2 = edem::build::add_frame_member(m, ss);
  const auto col2 = edem::build::add_frame_member(m, timber(V(0.3, 2), V(0.3, 3), 0.5));
  const auto under = sill2.node_at(V(0.3, 2));
  REQUIRE(under != edem::build::no_node);
  CHECK(under != col2.first());
  CHECK((m.particles().position(under) - m.particles().position(col2.first())).norm() == 0.0);
  // both ends reused
  auto bs = timber(V(0, 2), V(0, 0), 0.5);
  bs.start_node = sill2.first();
  bs.end_node = sill.first();
  const auto brace = edem::build::add_frame_member(m, bs);
  CHECK(brace.first() == sill2.first());
  CHECK(brace.last() == sill.first());
  CHECK(brace.nodes.size() == 5);
}

TEST_CASE("frame member: points_on_segment picks the nail points of one member") {
  const std::vector<V> pts{V(0, 0), V(0.5, 0), V(0.5, 0.5), V(1, 0), V(1.2, 0)};
  const auto on = edem::build::points_on_segment<double>(V(0, 0), V(1, 0), pts);
  CHECK(on.size() == 3);
}

TEST_CASE("frame member: bad input is rejected with the value named, nothing added") {
  frame_model m(1e-6, {0.05});
  auto ok = timber(V(0, 0), V(1, 0), 0.25);
  auto bad = ok;
  bad.width = -0.1;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"section width", "-0.1", "> 0"});
  bad = ok;
  bad.depth = 0;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"section depth", "= 0"});
  bad = ok;
  bad.moe = -7.5e9;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"MOE", "-7.5e+09"});
  bad = ok;
  bad.density = 0;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"density", "= 0"});
  bad = ok;
  bad.end = bad.start;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"length", "= 0"});
  bad = ok;
  bad.spacing = 1.5;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"spacing", "1.5", "smaller than the member length 1"});
  bad = ok;
  bad.spacing = -0.25;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"spacing", "-0.25"});
  bad = ok;
  bad.segments = 4;  // and spacing 0.25: both given
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"spacing", "exactly one", "segments = 4"});
  bad = ok;
  bad.spacing = 0;
  bad.segments = 1;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"segments", "= 1", "at least 2"});
  bad = ok;
  bad.spacing = 0;
  bad.segments = 4;
  bad.through = {V(0.375, 0)};
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"through point station", "= 0.375", "use `spacing`"});
  bad = ok;
  bad.through = {V(0.5, 0.01)};
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"through point", "(0.5, 0.01", "on the member axis"});
  bad = ok;
  bad.through = {V(1.5, 0)};
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"through point", "(1.5, 0)"});
  bad = ok;
  bad.kb = -1e-5;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"kb", "-1e-05"});
  bad = ok;
  bad.start_node = 3;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"start_node", "= 3", "[0, 0)"});
  CHECK(m.particles().size() == 0);  // nothing was added by the failed calls
  const auto p = m.add_particle(V(0.5, 0.5), 1.0);
  bad = ok;
  bad.start_node = p;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); },
                                      {"start_node", "= 0", "a particle at (0, 0)", "(0.5, 0.5)"});
  bad = ok;
  bad.start = V(0.5, 0.5);
  bad.end = V(0.5, 0.5 + 1.0);
  bad.start_node = p;
  bad.end_node = p;
  expect_error<std::invalid_argument>([&] { edem::build::add_frame_member(m, bad); }, {"end_node"});
  CHECK(m.particles().size() == 1);
  CHECK(m.springs<normal>().size() == 0);
}
