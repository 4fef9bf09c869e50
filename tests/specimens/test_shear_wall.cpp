// SPDX-License-Identifier: MIT
// Plywood-sheathed shear wall (specimens/shear_wall.hpp, docs/method.md sections 6.3 and 7).
#include <doctest/doctest.h>

#include <edem/specimens/shear_wall.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace {

using edem::specimens::shear_wall;
using edem::specimens::shear_wall_params;

bool is_corner(double x, double y, const shear_wall_params& p) {
  const double tol = 1e-9;
  const bool cx = std::abs(x) < tol || std::abs(x - p.width) < tol;
  const bool cy = std::abs(y) < tol || std::abs(y - p.height) < tol;
  return cx && cy;
}

/// The reduced wall of the run tests. What it changes against the full wall:
/// - nails every 300 mm instead of 150 mm (24 nails instead of 46), panel cells and frame
///   particles every 300 mm: a third of the particles, the same nail law (D3 = 25 mm);
///   the wall is about 2/3 as strong (fewer nails) and fails in the same way;
/// - drive 150 mm at 50 mm/s instead of 200 mm at 10 mm/s (3e5 steps instead of 2e6):
///   the nails start failing at ~135 mm, so the drive cannot be much shorter; the faster
///   drive raises the particle-damping drag (C v) about fivefold, to ~0.4 kN, which shifts
///   the load curve up by about that much (checked below to stay small against Pmax).
shear_wall_params reduced() {
  shear_wall_params p;
  p.nail_spacing = 0.300;
  p.cell = 0.300;
  p.member_spacing = 0.300;
  p.max_displacement = 0.150;  // m (also passed to run_shear_wall below)
  p.rate = 0.050;
  p.record_interval = 2e-4;
  return p;
}

/// The reduced run, done once for all the test cases below (doctest would re-run a test
/// case per SUBCASE).
const edem::specimens::shear_wall_result& reduced_run() {
  static const edem::specimens::shear_wall_result r =
      edem::specimens::run_shear_wall(reduced(), 0.150);
  return r;
}

}  // namespace

TEST_CASE("shear wall: builder counts of the full wall, by hand") {
  const shear_wall_params p;  // defaults: 900 x 2500 mm, nails every 150 mm
  shear_wall w(p);
  // nails: ceil(900/150) = 6 intervals on sill and beam, ceil(2500/150) = 17 on each column,
  // corners once: 2 (6 + 17) = 46 (perimeter 6.8 m / 150 mm = 45.3, rounded up per side)
  CHECK(w.nails().size() == 46);
  CHECK(w.model().springs<shear_wall::nail_spring>().size() == 46);
  for (const auto& n : w.nails()) {
    const double x = n.position[0], y = n.position[1];
    const bool on_edge = std::abs(x) < 1e-9 || std::abs(x - p.width) < 1e-9 || std::abs(y) < 1e-9 ||
                         std::abs(y - p.height) < 1e-9;
    CHECK(on_edge);
  }
  int corners = 0;
  for (const auto& n : w.nails()) corners += is_corner(n.position[0], n.position[1], p) ? 1 : 0;
  CHECK(corners == 4);
  // panel: grid lines through the nails: 7 x 18 nodes
  CHECK(w.panel().nx() == 6);
  CHECK(w.panel().ny() == 17);
  // frame: 7 + 7 + 18 + 18 particles, panel 126, loading point 1, tie-rod anchor 1
  CHECK(w.sill().nodes.size() == 7);
  CHECK(w.beam().nodes.size() == 7);
  CHECK(w.left_column().nodes.size() == 18);
  CHECK(w.right_column().nodes.size() == 18);
  CHECK(w.particle_count() == 50 + 126 + 1 + 1);
  // normal springs: frame 6 + 6 + 17 + 17, panel 6*18 + 7*17 + 2*6*17, rod 1
  CHECK(w.model().springs<shear_wall::normal>().size() == 46 + (108 + 119 + 204) + 1);
  // rotational: one per interior frame particle
  CHECK(w.model().springs<shear_wall::rotational>().size() == 5 + 5 + 16 + 16);
  // four C120 joints, each an axial and a shear spring, and a bearing at each column end
  CHECK(w.joints().size() == 4);
  CHECK(w.model().springs<shear_wall::joint_axial>().size() == 4);
  CHECK(w.model().springs<shear_wall::joint_shear>().size() == 4);
  CHECK(w.model().springs<shear_wall::bearing_spring>().size() == 4);
  // A is the beam's particle at the top-left corner; the loading rod and the tie-rod hold it
  CHECK(w.node_a() == w.beam().first());
  const auto& rod = w.model().springs<shear_wall::normal>().nodes[w.loading_spring()];
  CHECK(rod[0] == w.node_a());
  CHECK(rod[1] == w.loading_point());
  REQUIRE(w.model().springs<shear_wall::tie_rod_spring>().size() == 1);
  CHECK(w.model().springs<shear_wall::tie_rod_spring>().nodes[w.tie_rod_left()][1] == w.node_a());
  // an M16 rod, E 210 GPa, from 50 mm below the sill's centre-line to A: E A / L by hand
  CHECK(w.tie_rod_stiffness() ==
        doctest::Approx(210e9 * 3.14159265358979 * 0.016 * 0.016 / 4 / 2.55).epsilon(1e-12));
  // dt = 1e-5 s is stable for the default wall; 2e6 steps to 200 mm at 10 mm/s
  CHECK(w.stable_dt() > 1e-5);
  CHECK_FALSE(w.dt_reduced());
  CHECK(w.dt() == doctest::Approx(1e-5));
  CHECK(w.total_steps() == 2000000);
}

TEST_CASE("shear wall: reduced wall, the load rises from zero") {
  const auto& r = reduced_run();
  REQUIRE(r.load.size() > 100);
  CHECK(r.nails == 24);  // 2 (ceil(900/300) + ceil(2500/300)) = 2 (3 + 9)
  CHECK(r.steps == 300000);
  {
    CHECK(r.load.front() == doctest::Approx(0.0));
    CHECK(r.displacement.front() == doctest::Approx(0.0));
    auto load_at = [&](double d) {
      for (std::size_t k = 0; k < r.displacement.size(); ++k)
        if (r.displacement[k] >= d) return r.load[k];
      return r.load.back();
    };
    const double P5 = load_at(0.005), P20 = load_at(0.020), P60 = load_at(0.060);
    CHECK(P5 > 0.0);
    CHECK(P20 > P5);
    CHECK(P60 > P20);
    // the damping drag is small against the load (it adds C v to what the rod supplies)
    const double Pmax = *std::max_element(r.load.begin(), r.load.end());
    CHECK(r.max_drag < 0.2 * Pmax);
  }
}

TEST_CASE("shear wall: reduced wall, nails fail, starting at a panel corner, in time order") {
  const shear_wall_params p = reduced();
  const auto& r = reduced_run();
  {
    REQUIRE(!r.failures.empty());
    CHECK(r.failures.front().is_nail);
    CHECK(is_corner(r.failures.front().x, r.failures.front().y, p));
    for (std::size_t k = 0; k < r.failures.size(); ++k) {
      CHECK(r.failures[k].order == static_cast<int>(k) + 1);
      if (k > 0) CHECK(r.failures[k].time >= r.failures[k - 1].time);
    }
    // the failure spreads along the edges from that corner: the second failure is a
    // neighbour of the first (one nail spacing away) or another corner
    if (r.failures.size() > 1) {
      const auto& a = r.failures[0];
      const auto& b = r.failures[1];
      const double dist = std::hypot(a.x - b.x, a.y - b.y);
      CHECK((dist <= p.nail_spacing + 1e-9 || is_corner(b.x, b.y, p)));
    }
    for (const auto& f : r.failures)
      if (f.is_nail) CHECK(f.id < r.nails);
  }
}

TEST_CASE("shear wall: reduced wall, characteristic values are finite and ordered") {
  const shear_wall_params p = reduced();
  const auto& r = reduced_run();
  {
    const auto c = edem::specimens::evaluate(r, p);
    for (const double v : {c.Pmax, c.Py, c.dy, c.K, c.Pu, c.du, c.dv, c.mu, c.Ds, c.P0})
      CHECK(std::isfinite(v));
    CHECK(c.Py > 0.0);
    CHECK(c.Py < c.Pu);
    CHECK(c.Pu <= c.Pmax);
    CHECK(c.dy < c.du);
    CHECK(c.dv <= c.du);
    CHECK(c.mu >= 1.0);
    CHECK(c.Ds > 0.0);
    CHECK(c.Ds <= 1.0);
    REQUIRE(c.P_1_150.has_value());
    CHECK(*c.P_1_150 <= c.Pmax);
  }
}
