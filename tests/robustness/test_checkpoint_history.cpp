// SPDX-License-Identifier: MIT
// Checkpoint restore includes the laws' hysteresis history (io/checkpoint.hpp): a
// two-particle nail joint with the slip_pinching rule (laws/hysteresis.hpp) driven past a
// reversal, well before fracture, saved, restored into a fresh model and run on: history
// fields equal and the continued run bit for bit equal to the unbroken one. A model whose
// history is reset after the restore (what a restore without it would give) runs on
// differently, so the comparison can fail.
#include <doctest/doctest.h>

#include <edem/edem.hpp>
#include <edem/io/checkpoint.hpp>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

namespace {

using nail = edem::spring<edem::slip, edem::trilinear_with<edem::slip_pinching>>;
using joint_model = edem::model<double, 2, edem::no_damping, edem::central_difference, nail>;
constexpr double dt = 1e-3;

/// Node 0 fixed; node 1 driven along x by u(t) = 6 mm sin(2 pi t): to 6 mm at t = 0.25 s,
/// back through 0 at 0.5 s (reversal: unloading, then pinched reloading), -6 mm at 0.75 s.
/// CN50's D3 is 25 mm: no fracture.
void build(joint_model& m) {
  m.add_particle({0, 0}, 0.01);
  m.add_particle({0, 0}, 0.01);
  m.fix(0);
  m.fix(1, 1);
  m.prescribe(1, 0, [](double t) { return 6e-3 * std::sin(2 * std::numbers::pi * t); });
  m.add<nail>({0, 1}, edem::paper::cn50<double>());
}

std::vector<double> run_forces(joint_model& m, int steps) {
  std::vector<double> out;
  for (int n = 0; n < steps; ++n) {
    m.step();
    out.push_back(m.springs<nail>().force[0]);
  }
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("checkpoint: restore includes the slip_pinching history, the run continues bit for bit") {
  joint_model ref(dt);
  build(ref);
  run_forces(ref, 600);  // t = 0.6 s: past the reversal at 0.25 s, reloading the other way
  const auto& h = ref.springs<nail>().state[0].history;
  REQUIRE(h.d_max > 5.9e-3);  // the excursion to 6 mm is remembered
  REQUIRE(h.d_max < edem::paper::cn50<double>().d3);
  REQUIRE(ref.broken_count() == 0);
  const std::string bytes = edem::io::checkpoint_bytes(ref);

  joint_model restored(dt);
  build(restored);
  edem::io::restore_checkpoint(restored, bytes);
  const auto& r = restored.springs<nail>().state[0].history;
  CHECK(r.d_max == h.d_max);
  CHECK(r.d_min == h.d_min);
  CHECK(r.offset == h.offset);
  CHECK(r.anchor_up == h.anchor_up);
  CHECK(r.anchor_dn == h.anchor_dn);

  // a restore that left the history out: the same positions, velocities and clock, but a
  // virgin history
  joint_model amnesic(dt);
  build(amnesic);
  edem::io::restore_checkpoint(amnesic, bytes);
  edem::detail::model_access::springs<nail>(amnesic).state[0] = {};

  const auto f_ref = run_forces(ref, 400);
  const auto f_restored = run_forces(restored, 400);
  const auto f_amnesic = run_forces(amnesic, 400);
  CHECK(same_bits(f_ref, f_restored));
  CHECK(restored.particles().x == ref.particles().x);
  CHECK(edem::io::checkpoint_bytes(restored) == edem::io::checkpoint_bytes(ref));
  CHECK_FALSE(same_bits(f_ref, f_amnesic));  // the history matters: the check can fail
}
