// SPDX-License-Identifier: MIT
// Hunt-and-fill intensity levels: the sequence worked out by hand for a record that
// collapses from a known level on, the bracket it ends with, the budget and bad options.
#include <doctest/doctest.h>

#include "../support/expect_error.hpp"

#include <edem/analysis/hunt_fill.hpp>

#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace {

/// Runs hunt-and-fill against a structure that collapses at and above `capacity`.
std::vector<edem::hunt_fill_run> run_all(double capacity, const edem::hunt_fill_options& o) {
  std::vector<edem::hunt_fill_run> runs;
  while (const auto next = edem::hunt_fill_next(runs, o))
    runs.push_back({*next, *next >= capacity});
  return runs;
}

}  // namespace

TEST_CASE("hunt-and-fill: the levels of a record collapsing from 1.234 on, by hand") {
  edem::hunt_fill_options o;
  o.first = 0.25;
  o.step = 0.25;
  o.step_increase = 0.125;
  o.max_runs = 12;
  o.tolerance = 0.05;
  o.fill_tolerance = 0.1;
  const auto runs = run_all(1.234, o);
  // hunt: 0.25, 0.5, 0.5 + 0.25 + 0.125 = 0.875, 0.875 + 0.25 + 0.25 = 1.375 (collapses);
  // bracket (0.875, 1.375]: 1.125 (stands), 1.25 (collapses), 1.1875 (stands): the bracket
  // (1.1875, 1.25] is 0.0625 = 0.05 * 1.25 wide, done; fill the largest gap between the
  // standing levels 0.25 0.5 0.875 1.125 1.1875 above the first: 0.5-0.875 -> 0.6875, then
  // the first of the 0.25 gaps (0.25-0.5) -> 0.375, then 0.875-1.125 -> 1.0, then gaps of
  // 0.1875 (> 0.1 * 1.25): 0.5-0.6875 -> 0.59375, 0.6875-0.875 -> 0.78125: 12 runs, the budget.
  const std::vector<double> expected{0.25,   0.5,    0.875, 1.375, 1.125,   1.25,
                                     1.1875, 0.6875, 0.375, 1.0,   0.59375, 0.78125};
  REQUIRE(runs.size() == expected.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    CAPTURE(k);
    CHECK(runs[k].level == expected[k]);
  }
}

TEST_CASE("hunt-and-fill: the bracket holds the capacity and is as narrow as asked") {
  edem::hunt_fill_options o;
  o.max_runs = 30;
  o.tolerance = 0.02;
  for (const double cap : {0.07, 0.33, 1.0, 2.71, 9.5}) {
    CAPTURE(cap);
    const auto runs = run_all(cap, o);
    CHECK(runs.size() <= 30);
    double lo = 0, hi = std::numeric_limits<double>::infinity();
    for (const auto& r : runs) {
      if (r.collapsed)
        hi = std::min(hi, r.level);
      else
        lo = std::max(lo, r.level);
    }
    REQUIRE(hi < std::numeric_limits<double>::infinity());
    CHECK(lo < cap);
    CHECK(hi >= cap);
    CHECK(hi - lo <= o.tolerance * hi);
  }
}

TEST_CASE("hunt-and-fill: a record that never collapses uses the budget hunting") {
  edem::hunt_fill_options o;
  o.max_runs = 5;
  const auto runs = run_all(1e9, o);
  REQUIRE(runs.size() == 5);
  // 0.2, 0.4, 0.7, 1.1, 1.6 (steps 0.2, 0.3, 0.4, 0.5)
  const double expected[] = {0.2, 0.4, 0.7, 1.1, 1.6};
  for (std::size_t k = 0; k < 5; ++k)
    CHECK(runs[k].level == doctest::Approx(expected[k]).epsilon(1e-12));
  for (const auto& r : runs) CHECK_FALSE(r.collapsed);
}

TEST_CASE("hunt-and-fill: a collapse at the first level is bisected towards zero") {
  edem::hunt_fill_options o;
  o.first = 1.0;
  o.tolerance = 0.1;
  const auto runs = run_all(0.3, o);
  REQUIRE(runs.size() >= 3);
  CHECK(runs[1].level == 0.5);
  CHECK(runs[2].level == 0.25);
}

TEST_CASE("hunt-and-fill: bad options are refused") {
  edem::hunt_fill_options o;
  o.first = 0;
  edem_test::expect_error<std::invalid_argument>([&] { (void)edem::hunt_fill_next({}, o); },
                                                 {"first level"});
  o = {};
  o.max_runs = 0;
  edem_test::expect_error<std::invalid_argument>([&] { (void)edem::hunt_fill_next({}, o); },
                                                 {"max runs"});
  o = {};
  o.tolerance = 1.5;
  edem_test::expect_error<std::invalid_argument>([&] { (void)edem::hunt_fill_next({}, o); },
                                                 {"tolerance"});
}
