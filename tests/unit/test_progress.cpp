// SPDX-License-Identifier: MIT
// The progress observer, its clock and observe_all (model/progress.hpp).
#include <edem/damping/none.hpp>
#include <edem/integrators/central_difference.hpp>
#include <edem/kinematics/axial.hpp>
#include <edem/laws/linear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/model/model.hpp>
#include <edem/model/progress.hpp>
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

#include <chrono>
#include <sstream>
#include <string>
#include <vector>

namespace {
using rod = edem::spring<edem::axial, edem::trilinear>;
using two = edem::model<double, 2, edem::no_damping, edem::central_difference, rod>;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
}  // namespace

TEST_CASE("progress_clock: percentage, elapsed time and ETA against hand values") {
  using namespace std::chrono_literals;
  const auto t0 = std::chrono::steady_clock::time_point{} + 100s;  // any fixed instant
  edem::progress_clock c(1000, 200, t0);
  CHECK(c.total_steps() == 1000);
  CHECK(c.first_step() == 200);
  CHECK(c.start() == t0);
  CHECK(c.percent(250) == 25.0);
  CHECK(c.elapsed(t0 + 4s) == 4.0);
  // steps 200 to 400 in 8 s: 0.04 s a step, 600 steps left -> 24 s
  CHECK(c.eta(400, 8.0) == doctest::Approx(24.0).epsilon(1e-15));
  CHECK(c.eta(1000, 8.0) == 0.0);  // finished
  CHECK(c.eta(1200, 8.0) == 0.0);  // past the end
  CHECK(c.eta(200, 8.0) == 0.0);   // nothing done yet to extrapolate from
  CHECK(c.eta(150, 8.0) == 0.0);
  // the first step learnt later: 400 steps in 8 s, 600 left -> 12 s
  c.set_first_step(0);
  CHECK(c.eta(400, 8.0) == doctest::Approx(12.0).epsilon(1e-15));
  // eta(step) reads the clock: started 10 s ago at step 0, 50 of 100 steps done -> 10 s
  const edem::progress_clock now(100, 0, std::chrono::steady_clock::now() - 10s);
  CHECK(now.eta(50) == doctest::Approx(10.0).epsilon(0.02));
  CHECK(now.elapsed() == doctest::Approx(10.0).epsilon(0.02));
}

TEST_CASE("progress: a line every N steps with the fraction done, and at the end") {
  two m(1e-4);
  const auto a = m.add_particle({0, 0}, 1.0), b = m.add_particle({0.1, 0}, 1.0);
  m.add<rod>({a, b}, edem::paper::cn50<double>());
  m.fix(a);
  std::ostringstream out;
  edem::progress_printer p(out, {.total_steps = 100, .every_steps = 30, .label = "two"});
  m.run(100, p);
  const auto l = lines_of(out.str());
  REQUIRE(l.size() == 4);  // steps 30, 60, 90 and the last, 100
  CHECK(p.lines() == 4);
  CHECK(l[0].rfind("two: step 30/100 (30.0 %), t = 0.003 s", 0) == 0);
  CHECK(l[3].rfind("two: step 100/100 (100.0 %), t = 0.01 s", 0) == 0);
  CHECK(l[3].find("ETA 0.0 s") != std::string::npos);
  // without a total: no percentage, no ETA
  std::ostringstream out2;
  edem::progress_printer q(out2, {.every_steps = 50});
  m.run(100, q);
  const auto l2 = lines_of(out2.str());
  REQUIRE(l2.size() == 2);
  CHECK(l2[0].rfind("run: step 150, t = 0.015 s", 0) == 0);
  CHECK(l2[0].find("ETA") == std::string::npos);
}

TEST_CASE("observe_all: every observer sees every call") {
  two m(1e-5);
  const auto a = m.add_particle({0, 0}, 1.0), b = m.add_particle({0.1, 0}, 1.0);
  m.add<rod>({a, b}, edem::paper::cn50<double>());
  m.fix(a);
  m.prescribe_velocity(b, 0, 1.0);  // 1 m/s: D3 = 25 mm after 2500 steps
  std::ostringstream out;
  edem::progress_printer p(out, {.total_steps = 3000, .every_steps = 1000});
  edem::fracture_recorder<double> rec;
  auto both = edem::observe_all(p, rec);
  m.run(3000, both);
  CHECK(p.lines() == 3);
  REQUIRE(rec.events.size() == 1);
  CHECK(rec.events[0].step + 1 >= 2500);
  CHECK(rec.events[0].step <= 2501);
}
