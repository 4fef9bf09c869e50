// SPDX-License-Identifier: MIT
#pragma once
/// Displacement histories for a driven node: monotonic ramp and reversed cyclic test
/// protocols, as data (a list of amplitude steps plus a rate) turned into a function u(t).
///
///     auto p = edem::loading::japanese_reversed_cyclic(2.5, 0.010);  // H = 2.5 m, 10 mm/s
///     edem::loading::cyclic_history u(p);                             // u(t) [m]
///     model.prescribe(node, 0, u.function());
///
/// **Waveform.** Every cycle of amplitude A goes 0 -> +A -> -A -> 0 along straight lines at
/// the constant drive speed `rate` [m/s] (a triangular wave: the displacement-controlled
/// tests below are run at a constant actuator speed). A cycle of amplitude A lasts 4 A / rate.
/// After the cycles an optional final push goes from 0 to +final_push at the same rate; the
/// displacement is then held (u(t) = last value for t past the end, u = 0 for t < 0).
///
/// **Users' own protocols.** Fill a `protocol` (amplitudes in m) or use `from_multiples`
/// with a reference displacement; `validate` checks it: every amplitude finite and > 0,
/// every cycle count in [1, 10000], rate finite and > 0, final push finite and >= 0, at least
/// one cycle or a push, at most 1e6 cycles in total.
///
/// **Tables and their sources** (amplitudes as stated; verify against the standard you test
/// to, where the text below says it is uncertain):
/// - `japanese_reversed_cyclic`: the reversed cyclic loading of the Japanese allowable-shear
///   test method for wooden shear walls, as issued by the Japan Housing and Wood Technology
///   Center (HOWTEC; the test method in its allowable-stress design guide for wooden
///   post-and-beam houses) and used in the JHPA / Building Center of Japan wall evaluations:
///   three fully reversed cycles at each apparent shear deformation angle 1/450, 1/300, 1/200,
///   1/150, 1/100, 1/75, 1/50 rad, then a monotonic push to 1/15 rad (or failure). Amplitude =
///   angle x height. The angle list is the one docs/method.md section 8.1 gives; the
///   exact edition is not checked here, and some test programmes add a 1/600 rad step: pass a
///   custom list (from_multiples) if yours differs.
/// - `iso16670`: ISO 16670:2003 (timber structures, joints made with mechanical fasteners,
///   quasi-static reversed-cyclic test method): amplitudes in per cent of the ultimate
///   displacement vu of a monotonic test: 1.25, 2.5, 5, 7.5, 10 % one cycle each, then 20,
///   40, 60, 80, 100 % and on in steps of 20 % (here up to `last_percent`, default 120 %),
///   three cycles each (the standard goes on until failure).
/// - `curee_basic`: the CUREE basic loading protocol for wood-frame shear walls (Krawinkler,
///   Parisi, Ibarra, Ayoub, Medina 2001, CUREE Publication W-02; also ASTM E2126 Method C),
///   in multiples of the reference deformation Delta (0.6 x the monotonic capacity): six
///   initiation cycles at 0.05 Delta; then primary cycles at 0.075, 0.1, 0.2, 0.3, 0.4, 0.7,
///   1.0, 1.5, 2.0, 2.5 Delta (then + 0.5 Delta each, up to `last_multiple`), each followed by
///   trailing cycles at 75 % of its amplitude: 6 after 0.075 and 0.1, 3 after 0.2 and 0.3,
///   2 after 0.4 and every larger primary. The trailing-cycle counts are as recalled from
///   the report's table (and E2126 Table 2); check them against the document before relying
///   on them for a qualification test.
/// - `monotonic`: a ramp 0 -> max at `rate`, then held.
///
/// Units: m, s, m/s. Validation throws std::invalid_argument (edem::detail::require).

#include "../detail/require.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace edem::loading {

/// `cycles` fully reversed cycles of amplitude `amplitude` [m].
struct amplitude_step {
  double amplitude = 0;  ///< m
  int cycles = 1;        ///< -, >= 1
};

/// A displacement-controlled loading protocol: data, not code.
struct protocol {
  std::string name;                   ///< for output files and messages
  std::vector<amplitude_step> steps;  ///< in order
  double rate = 0;                    ///< m/s, drive speed (constant)
  double final_push = 0;              ///< m, monotonic push after the cycles (0: none)
};

/// Throws std::invalid_argument naming the offending value (see the file comment).
inline void validate(const protocol& p) {
  using detail::require;
  detail::require_positive("protocol '" + p.name + "' rate [m/s]", p.rate);
  detail::require_non_negative("protocol '" + p.name + "' final push [m]", p.final_push);
  long long total = 0;
  for (std::size_t k = 0; k < p.steps.size(); ++k) {
    const auto& s = p.steps[k];
    const std::string at = "protocol '" + p.name + "' step " + std::to_string(k);
    detail::require_positive(at + " amplitude [m]", s.amplitude);
    require(s.cycles >= 1 && s.cycles <= 10000, at + " cycle count", s.cycles,
            "an integer in [1, 10000]");
    total += s.cycles;
  }
  require(total <= 1000000, "protocol '" + p.name + "' total cycle count", total, "at most 1e6");
  require(total > 0 || p.final_push > 0, "protocol '" + p.name + "' cycles + push", total,
          "at least one cycle or a final push > 0");
}

/// Steps given as multiples of a reference displacement [m]: amplitude = multiple x reference.
inline protocol from_multiples(std::string name, const std::vector<amplitude_step>& multiples,
                               double reference, double rate, double final_push_multiple = 0) {
  detail::require_positive("protocol '" + name + "' reference displacement [m]", reference);
  protocol p;
  p.name = std::move(name);
  p.rate = rate;
  for (const auto& s : multiples) p.steps.push_back({s.amplitude * reference, s.cycles});
  p.final_push = final_push_multiple * reference;
  validate(p);
  return p;
}

/// Monotonic ramp 0 -> max_displacement [m] at rate [m/s].
inline protocol monotonic(double max_displacement, double rate) {
  protocol p;
  p.name = "monotonic";
  p.rate = rate;
  p.final_push = max_displacement;
  detail::require_positive("monotonic max displacement [m]", max_displacement);
  validate(p);
  return p;
}

/// The Japanese reversed cyclic protocol (see the file comment): three cycles at 1/450,
/// 1/300, 1/200, 1/150, 1/100, 1/75, 1/50 rad, then a push to `final_angle` (1/15 rad;
/// 0: no push). height [m] turns angles into displacements.
inline protocol japanese_reversed_cyclic(double height, double rate,
                                         double final_angle = 1.0 / 15.0) {
  detail::require_positive("Japanese protocol wall height [m]", height);
  detail::require_non_negative("Japanese protocol final angle [rad]", final_angle);
  std::vector<amplitude_step> m;
  for (const double inv : {450.0, 300.0, 200.0, 150.0, 100.0, 75.0, 50.0})
    m.push_back({1.0 / inv, 3});
  return from_multiples("japanese_reversed_cyclic", m, height, rate, final_angle);
}

/// ISO 16670:2003 (see the file comment): vu [m] the ultimate displacement of a monotonic
/// test; three-cycle groups from 20 % up to last_percent (>= 20) in steps of 20 %.
inline protocol iso16670(double vu, double rate, double last_percent = 120.0) {
  detail::require_positive("ISO 16670 ultimate displacement vu [m]", vu);
  detail::require(std::isfinite(last_percent) && last_percent >= 20.0 && last_percent <= 1000.0,
                  "ISO 16670 last amplitude [% of vu]", last_percent, "a value in [20, 1000]");
  std::vector<amplitude_step> m;
  for (const double pc : {1.25, 2.5, 5.0, 7.5, 10.0}) m.push_back({pc / 100.0, 1});
  for (int k = 1; 20.0 * k <= last_percent + 1e-9; ++k) m.push_back({0.2 * k, 3});
  return from_multiples("iso16670", m, vu, rate);
}

/// CUREE basic protocol (see the file comment): delta [m] the reference deformation;
/// primaries up to last_multiple (>= 0.075) x delta.
inline protocol curee_basic(double delta, double rate, double last_multiple = 2.5) {
  detail::require_positive("CUREE reference deformation Delta [m]", delta);
  detail::require(std::isfinite(last_multiple) && last_multiple >= 0.075 && last_multiple <= 100.0,
                  "CUREE last primary amplitude [multiples of Delta]", last_multiple,
                  "a value in [0.075, 100]");
  std::vector<amplitude_step> m{{0.05, 6}};
  auto primary = [&](double a, int trailing) {
    m.push_back({a, 1});
    m.push_back({0.75 * a, trailing});
  };
  const double table[][2] = {{0.075, 6}, {0.1, 6}, {0.2, 3}, {0.3, 3}, {0.4, 2},
                             {0.7, 2},   {1.0, 2}, {1.5, 2}, {2.0, 2}, {2.5, 2}};
  double last = 0;
  for (const auto& row : table) {
    if (row[0] > last_multiple + 1e-12) break;
    primary(row[0], static_cast<int>(row[1]));
    last = row[0];
  }
  for (double a = last + 0.5; last >= 2.5 && a <= last_multiple + 1e-12; a += 0.5) primary(a, 2);
  return from_multiples("curee_basic", m, delta, rate);
}

/// One cycle (or the final push) of a history: for per-cycle energies and plots.
struct cycle_info {
  std::size_t step = 0;  ///< index into protocol::steps (steps.size() for the push)
  int repetition = 0;    ///< 0-based cycle number within the step
  double amplitude = 0;  ///< m
  double t_begin = 0;    ///< s
  double t_end = 0;      ///< s
  bool push = false;     ///< the final monotonic push
};

/// The piecewise linear displacement history u(t) [m] of a protocol (see the file comment).
class cyclic_history {
 public:
  explicit cyclic_history(protocol p) : m_p(std::move(p)) {
    validate(m_p);
    m_t.push_back(0.0);
    m_u.push_back(0.0);
    const auto go = [&](double target) {
      const double dt = std::abs(target - m_u.back()) / m_p.rate;
      m_t.push_back(m_t.back() + dt);
      m_u.push_back(target);
    };
    for (std::size_t k = 0; k < m_p.steps.size(); ++k) {
      const double a = m_p.steps[k].amplitude;
      for (int c = 0; c < m_p.steps[k].cycles; ++c) {
        cycle_info ci{k, c, a, m_t.back(), 0.0, false};
        go(a);
        go(-a);
        go(0.0);
        ci.t_end = m_t.back();
        m_cycles.push_back(ci);
      }
    }
    if (m_p.final_push > 0) {
      cycle_info ci{m_p.steps.size(), 0, m_p.final_push, m_t.back(), 0.0, true};
      go(m_p.final_push);
      ci.t_end = m_t.back();
      m_cycles.push_back(ci);
    }
  }

  /// u(t) [m]: 0 before t = 0, the last value after the end.
  [[nodiscard]] double operator()(double t) const {
    if (!(t > 0.0)) return 0.0;  // also NaN
    if (t >= m_t.back()) return m_u.back();
    const auto it = std::upper_bound(m_t.begin(), m_t.end(), t);
    const auto j = static_cast<std::size_t>(it - m_t.begin());  // m_t[j-1] <= t < m_t[j]
    const double t0 = m_t[j - 1], t1 = m_t[j];
    const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
    return m_u[j - 1] + w * (m_u[j] - m_u[j - 1]);
  }

  /// A copyable callable for model::prescribe (shares this history's data).
  [[nodiscard]] std::function<double(double)> function() const {
    auto self = std::make_shared<const cyclic_history>(*this);
    return [self](double t) { return (*self)(t); };
  }

  [[nodiscard]] double duration() const { return m_t.back(); }  ///< s
  [[nodiscard]] double max_amplitude() const {                  ///< m
    double a = 0;
    for (const double u : m_u) a = std::max(a, std::abs(u));
    return a;
  }
  [[nodiscard]] const protocol& source() const { return m_p; }
  [[nodiscard]] const std::vector<cycle_info>& cycles() const { return m_cycles; }
  /// Breakpoints (s, m) of the piecewise linear history.
  [[nodiscard]] const std::vector<double>& times() const { return m_t; }
  [[nodiscard]] const std::vector<double>& displacements() const { return m_u; }

 private:
  protocol m_p;
  std::vector<double> m_t, m_u;
  std::vector<cycle_info> m_cycles;
};

}  // namespace edem::loading
