// SPDX-License-Identifier: MIT
#pragma once
/// Progress of a long run, for any model: an observer that prints the step, the simulated
/// time, the elapsed wall-clock time and an estimate of the time left.
///
///     edem::progress_printer progress(std::cerr, {.total_steps = 2'000'000, .label = "wall"});
///     m.run(2'000'000, progress);
///     // wall: step 400000/2000000 (20.0 %), t = 4 s, 2.1 s elapsed, ETA 8.4 s
///
/// A line is printed every `every_steps` steps when that is set (deterministic output, e.g.
/// for logs compared between runs), otherwise whenever `interval_s` of wall-clock time have
/// passed since the last line (the clock is read every 1024 steps, so the observer costs
/// nothing measurable per step), and always at `total_steps`. The ETA is the elapsed time
/// per step so far times the steps left; without `total_steps` no ETA or percentage is shown.
///
/// To observe with it and something else at once: `edem::observe_all(progress, recorder)`
/// forwards each call to every observer in turn.
///
/// A program printing lines of its own (with its own quantities) times them with a
/// `progress_clock`, the printer's: the percentage done, the elapsed time and the ETA.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <tuple>

namespace edem {

struct progress_options {
  std::uint64_t total_steps = 0;  ///< steps the run will take (0: unknown: no ETA)
  std::uint64_t every_steps = 0;  ///< a line every N steps (0: by wall-clock time instead)
  double interval_s = 10.0;       ///< s of wall-clock between lines (when every_steps is 0)
  std::string label = "run";      ///< what the line starts with
};

/// The clock of a run's progress lines: where and when the run started, how far it is, how
/// long it has taken and how long it will still take. The ETA is the elapsed time per step
/// of this run (counted from its first step, e.g. a checkpoint's) times the steps left.
class progress_clock {
 public:
  using time_point = std::chrono::steady_clock::time_point;

  /// A run to step `total_steps` (0: unknown) from step `first_step`, started at `start`.
  explicit progress_clock(std::uint64_t total_steps = 0, std::uint64_t first_step = 0,
                          time_point start = std::chrono::steady_clock::now())
      : m_total(total_steps), m_first(first_step), m_start(start) {}

  /// The run starts from `step` after all (an observer learns it at its first call).
  void set_first_step(std::uint64_t step) { m_first = step; }

  [[nodiscard]] std::uint64_t total_steps() const { return m_total; }
  [[nodiscard]] std::uint64_t first_step() const { return m_first; }
  [[nodiscard]] time_point start() const { return m_start; }

  /// % of total_steps() reached at `step` (total_steps() > 0).
  [[nodiscard]] double percent(std::uint64_t step) const {
    return 100.0 * static_cast<double>(step) / static_cast<double>(m_total);
  }
  /// s of wall-clock time from the start to `now`.
  [[nodiscard]] double elapsed(time_point now = std::chrono::steady_clock::now()) const {
    return std::chrono::duration<double>(now - m_start).count();
  }
  /// s of wall-clock time left at `step`, `elapsed` s after the start: elapsed / (step -
  /// first_step()) x (total_steps() - step); 0 at or before the first step and from
  /// total_steps() on.
  [[nodiscard]] double eta(std::uint64_t step, double elapsed) const {
    if (step <= m_first) return 0.0;
    const double left = step < m_total ? static_cast<double>(m_total - step) : 0.0;
    return elapsed / static_cast<double>(step - m_first) * left;
  }
  /// The same, now.
  [[nodiscard]] double eta(std::uint64_t step) const { return eta(step, elapsed()); }

 private:
  std::uint64_t m_total, m_first;
  time_point m_start;
};

/// Observer printing progress lines to a stream (see the file comment).
class progress_printer {
 public:
  explicit progress_printer(std::ostream& out, progress_options o = {})
      : m_out(&out), m_o(std::move(o)), m_clock(m_o.total_steps), m_last(m_clock.start()) {}

  template <class Model>
  void on_step(const Model& m) {
    const std::uint64_t k = m.step_count();
    if (!m_begun) {  // the run may start from a checkpoint
      m_clock.set_first_step(k - 1);
      m_begun = true;
    }
    bool due = k == m_o.total_steps;
    if (m_o.every_steps > 0) {
      due = due || k % m_o.every_steps == 0;
    } else if (k % 1024 == 0) {
      const auto now = std::chrono::steady_clock::now();
      due = due || std::chrono::duration<double>(now - m_last).count() >= m_o.interval_s;
    }
    if (due) print(k, static_cast<double>(m.time()));
  }

  /// Lines printed so far.
  [[nodiscard]] std::uint64_t lines() const { return m_lines; }

 private:
  void print(std::uint64_t k, double t) {
    const auto now = std::chrono::steady_clock::now();
    m_last = now;
    const double elapsed = m_clock.elapsed(now);
    char line[256];
    int n = 0;
    if (m_o.total_steps > 0) {
      n = std::snprintf(line, sizeof line,
                        "%s: step %llu/%llu (%.1f %%), t = %.6g s, %.1f s elapsed, ETA %.1f s\n",
                        m_o.label.c_str(), static_cast<unsigned long long>(k),
                        static_cast<unsigned long long>(m_o.total_steps), m_clock.percent(k), t,
                        elapsed, m_clock.eta(k, elapsed));
    } else {
      n = std::snprintf(line, sizeof line, "%s: step %llu, t = %.6g s, %.1f s elapsed\n",
                        m_o.label.c_str(), static_cast<unsigned long long>(k), t, elapsed);
    }
    if (n > 0) *m_out << line << std::flush;
    ++m_lines;
  }

  std::ostream* m_out;
  progress_options m_o;
  progress_clock m_clock;
  progress_clock::time_point m_last;  ///< of the last line (or the start)
  bool m_begun = false;
  std::uint64_t m_lines = 0;
};

/// Several observers as one: every call the model makes is forwarded to each of them that
/// has that member, in the order given. Holds references: the observers must outlive it.
template <class... Observers>
class observer_set {
 public:
  explicit observer_set(Observers&... o) : m_all(o...) {}

  template <class Model, class Event>
  void on_fracture(const Model& m, const Event& e) {
    std::apply(
        [&](auto&... o) {
          (
              [&](auto& x) {
                if constexpr (requires { x.on_fracture(m, e); }) x.on_fracture(m, e);
              }(o),
              ...);
        },
        m_all);
  }
  template <class Model>
  void on_step(const Model& m) {
    std::apply(
        [&](auto&... o) {
          (
              [&](auto& x) {
                if constexpr (requires { x.on_step(m); }) x.on_step(m);
              }(o),
              ...);
        },
        m_all);
  }

 private:
  std::tuple<Observers&...> m_all;
};

template <class... Observers>
observer_set<Observers...> observe_all(Observers&... o) {
  return observer_set<Observers...>(o...);
}

}  // namespace edem
