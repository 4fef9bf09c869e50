// SPDX-License-Identifier: MIT
// The shear wall's additions for cyclic and ground-motion runs (specimens/shear_wall.hpp):
// a displacement history drives the loading point exactly, the second tie-rod makes the
// reversed elastic response symmetric (mirror symmetry of the wall: pushing A to the left is
// pulling B to the right), pinched nails dissipate energy in a loop while the monotonic
// trilinear ones give back almost all of it, and the ground-motion set-up (no rod, storey
// mass) has the mass and the step count it says.
#include <edem/analysis/cyclic_envelope.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/loading/protocol.hpp>
#include <edem/specimens/shear_wall.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using edem::specimens::shear_wall_params;
using pinched_wall = edem::specimens::basic_shear_wall<edem::trilinear_with<edem::slip_pinching>>;

shear_wall_params coarse() {
  shear_wall_params p;
  p.nail_spacing = 0.300;
  p.cell = 0.300;
  p.member_spacing = 0.300;
  p.rate = 0.050;
  p.record_interval = 2e-4;
  p.tie_rod_right = true;
  p.dt = 5e-5;  // s, the coarse wall's stable limit is 6.7e-5 s: 5x fewer steps than 1e-5
  return p;
}

struct loop_result {
  std::vector<double> t, d, P, drive;
  double expected_max_drive_error = 0;
};

template <class Wall>
loop_result one_cycle(const shear_wall_params& base, double amplitude) {
  shear_wall_params p = base;
  const edem::loading::cyclic_history u(
      edem::loading::protocol{"one", {{amplitude, 1}}, p.rate, 0});
  p.drive = u.function();
  p.duration = u.duration();
  Wall w(p);
  loop_result r;
  w.run(
      [&](const Wall&, const edem::specimens::shear_wall_sample& s) {
        r.t.push_back(s.time);
        r.d.push_back(s.displacement);
        r.P.push_back(s.load);
        r.drive.push_back(s.drive);
        r.expected_max_drive_error =
            std::max(r.expected_max_drive_error, std::abs(s.drive - u(s.time)));
      },
      {});
  return r;
}

}  // namespace

TEST_CASE("shear wall driven by a cyclic history with tie-rods on both columns") {
  const double A = 2.5 / 450;  // m, the first amplitude of the Japanese protocol
  const auto pin = one_cycle<pinched_wall>(coarse(), A);
  // the loading point follows the history to round-off
  CHECK(pin.expected_max_drive_error < 1e-12);
  REQUIRE(pin.t.size() > 100);
  CHECK(std::abs(pin.t.back() - 4 * A / 0.05) <= 5.0001e-5);  // the run ends within one step
  const double pmax = *std::max_element(pin.P.begin(), pin.P.end());
  const double pmin = *std::min_element(pin.P.begin(), pin.P.end());
  CHECK(pmax > 500.0);
  CHECK(-pmin == doctest::Approx(pmax).epsilon(0.05));  // mirror symmetry of the wall
  const auto e = edem::first_cycle_envelope(pin.d, pin.P);
  CHECK(e.first_cycles_positive == 1);
  CHECK(e.first_cycles_negative == 1);
  // loop energy: pinched nails dissipate more than the trilinear (elastic envelope) ones;
  // both include the same particle damping drag
  const auto tri = one_cycle<edem::specimens::shear_wall>(coarse(), A);
  const double e_pin = edem::cumulative_work(pin.d, pin.P).back();
  const double e_tri = edem::cumulative_work(tri.d, tri.P).back();
  CAPTURE(e_pin);
  CAPTURE(e_tri);
  CHECK(e_tri > 0);
  CHECK(e_pin > e_tri);
}

TEST_CASE("shear wall ground-motion set-up without rod and with storey mass") {
  shear_wall_params p = coarse();
  const edem::specimens::shear_wall plain(p);
  p.loading_rod = false;
  p.top_mass = 1500;
  p.duration = 0.01;
  pinched_wall w(p);
  CHECK(w.particle_count() + 1 == plain.particle_count());
  double m0 = 0, m1 = 0;
  for (const double m : plain.model().particles().mass) m0 += m;
  for (const double m : w.model().particles().mass) m1 += m;
  CHECK(m1 == doctest::Approx(m0 - p.rod_point_mass + 1500).epsilon(1e-12));
  CHECK(w.total_steps() == static_cast<std::uint64_t>(std::ceil(0.01 / w.dt() - 1e-9)));
  w.model().set_ground_acceleration([](double) { return edem::vec<double, 2>(3.0, 0.0); });
  w.run({}, {});
  const auto s = w.sample();
  CHECK(s.load == 0.0);
  CHECK(s.drive == 0.0);
  CHECK(s.displacement < 0.0);  // the ground accelerates to +x: the wall lags behind
  CHECK(std::isfinite(s.displacement));
  shear_wall_params bad = coarse();
  bad.loading_rod = false;
  CHECK_THROWS_AS(pinched_wall{bad}, std::invalid_argument);  // no duration
}
