// SPDX-License-Identifier: MIT
#pragma once
/// Intensity levels of an incremental dynamic analysis by hunt-and-fill (after Vamvatsikos
/// and Cornell 2004, "Applied incremental dynamic analysis", Earthquake Spectra 20(2)): for
/// one record, the next intensity to run given the runs so far, so that a fixed budget of
/// runs finds the collapse intensity and covers the curve below it.
///
/// 1. **Hunt** up with growing steps: x_1 = first, x_k = x_(k-1) + step + (k - 2) increase,
///    until a run collapses (or the budget is spent: the record is right-censored).
/// 2. **Bracket** the collapse intensity by bisection: between the highest non-collapsing
///    level below the lowest collapsing one (0 if there is none) and that lowest one, until
///    the bracket is narrower than `tolerance` times its upper end.
/// 3. **Fill** the largest gap between the levels that did not collapse (up to the bracket's
///    lower end; not below the lowest one) with its middle, while the budget lasts and the
///    largest gap is wider than `fill_tolerance` times the bracket's upper end.
///
/// The levels are whatever the caller scales by (a target PGA, Sa(T1), a scale factor), in
/// one unit. The function is pure: the same runs give the same next level, so a suite can be
/// run in rounds (one level per record per round) and a rerun retraces it exactly.

#include "../detail/require.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace edem {

struct hunt_fill_options {
  double first = 0.2;           ///< level of the first run (> 0)
  double step = 0.2;            ///< first increase of the hunt (> 0)
  double step_increase = 0.1;   ///< growth of the increase per hunt step (>= 0)
  int max_runs = 10;            ///< budget of runs per record (>= 1)
  double tolerance = 0.05;      ///< bracket width / upper end at which bisection stops (> 0)
  double fill_tolerance = 0.1;  ///< smallest gap / bracket upper end worth filling (> 0)
};

/// One run of the record: its level and whether it collapsed.
struct hunt_fill_run {
  double level = 0;
  bool collapsed = false;
};

/// Throws std::invalid_argument naming a bad option.
inline void validate(const hunt_fill_options& o) {
  detail::require_positive("hunt-and-fill first level", o.first);
  detail::require_positive("hunt-and-fill step", o.step);
  detail::require_non_negative("hunt-and-fill step increase", o.step_increase);
  detail::require(o.max_runs >= 1 && o.max_runs <= 1000, "hunt-and-fill max runs", o.max_runs,
                  "1..1000");
  detail::require(std::isfinite(o.tolerance) && o.tolerance > 0 && o.tolerance < 1,
                  "hunt-and-fill tolerance", o.tolerance, "in (0, 1)");
  detail::require(std::isfinite(o.fill_tolerance) && o.fill_tolerance > 0,
                  "hunt-and-fill fill tolerance", o.fill_tolerance, "a finite value > 0");
}

/// The next level to run after `runs` (in the order run), or nothing when the record is done
/// (budget spent, or bracket narrow and no gap worth filling). See the file comment.
[[nodiscard]] inline std::optional<double> hunt_fill_next(std::span<const hunt_fill_run> runs,
                                                          const hunt_fill_options& o) {
  validate(o);
  if (runs.size() >= static_cast<std::size_t>(o.max_runs)) return std::nullopt;
  if (runs.empty()) return o.first;
  double lowest_collapse = std::numeric_limits<double>::infinity();
  for (const auto& r : runs) {
    detail::require_positive("hunt-and-fill run level", r.level);
    if (r.collapsed) lowest_collapse = std::min(lowest_collapse, r.level);
  }
  if (!std::isfinite(lowest_collapse)) {  // hunt: the steps grow with each run
    const double k = static_cast<double>(runs.size());
    return runs.back().level + o.step + (k - 1) * o.step_increase;
  }
  std::vector<double> below{0.0};  // levels that did not collapse, below the lowest collapse
  for (const auto& r : runs)
    if (!r.collapsed && r.level < lowest_collapse) below.push_back(r.level);
  std::sort(below.begin(), below.end());
  const double top = below.back();
  if (lowest_collapse - top > o.tolerance * lowest_collapse) return 0.5 * (top + lowest_collapse);
  double gap = 0, at = 0;
  for (std::size_t k = 2; k < below.size(); ++k)  // below[0] = 0: the curve starts at the first run
    if (below[k] - below[k - 1] > gap) {
      gap = below[k] - below[k - 1];
      at = 0.5 * (below[k] + below[k - 1]);
    }
  if (gap > o.fill_tolerance * lowest_collapse) return at;
  return std::nullopt;
}

}  // namespace edem
