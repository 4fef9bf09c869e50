// SPDX-License-Identifier: MIT
// The wall examples' progress lines: when a line is due, and the time left, computed by hand
// from a start time set back by a known amount.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdint>

#include <edem_examples/wall_run.hpp>

namespace {
using wall_progress = edem_examples::progress;

std::chrono::steady_clock::time_point seconds_ago(double s) {
  return std::chrono::steady_clock::now() -
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
             std::chrono::duration<double>(s));
}
}  // namespace

TEST_CASE("wall progress: a line at the first sample at or after every tenth of the run") {
  wall_progress p(1000, 10, 0, std::chrono::steady_clock::now());
  CHECK(p.due(5));  // the first sample: step 0 is a tenth too
  CHECK_FALSE(p.due(99));
  CHECK(p.due(100));
  CHECK_FALSE(p.due(150));  // once per tenth
  CHECK(p.due(230));        // the sample after 200
  CHECK(p.due(300));
  CHECK(p.percent(250) == doctest::Approx(25.0));
  wall_progress resumed(1000, 10, 450, std::chrono::steady_clock::now());
  CHECK_FALSE(resumed.due(460));  // the points stay those of a run from step 0
  CHECK(resumed.due(500));
}

TEST_CASE("wall progress: time left = elapsed per step of this run x steps left") {
  // started 10 s ago at step 0: 50 of 100 steps done, 50 left -> about 10 s
  const wall_progress p(100, 10, 0, seconds_ago(10.0));
  CHECK(p.eta(50) == doctest::Approx(10.0).epsilon(0.02));
  CHECK(p.eta(75) == doctest::Approx(10.0 / 75.0 * 25.0).epsilon(0.02));
  CHECK(p.eta(100) == 0.0);  // finished
  CHECK(p.eta(0) == 0.0);    // nothing to extrapolate from yet
  // resumed at step 40, 10 s ago: 20 steps in 10 s, 40 left -> about 20 s
  const wall_progress r(100, 10, 40, seconds_ago(10.0));
  CHECK(r.eta(60) == doctest::Approx(20.0).epsilon(0.02));
  CHECK(r.eta(40) == 0.0);
}
