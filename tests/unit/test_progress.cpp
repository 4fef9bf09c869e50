// SPDX-License-Identifier: MIT
// The progress observer and observe_all (model/progress.hpp).
#include <edem/damping/none.hpp>
#include <edem/integrators/central_difference.hpp>
#include <edem/kinematics/axial.hpp>
#include <edem/laws/linear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/model/model.hpp>
#include <edem/model/progress.hpp>
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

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
