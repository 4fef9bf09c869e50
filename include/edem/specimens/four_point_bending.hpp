// SPDX-License-Identifier: MIT
#pragma once
/// Four-point bending of a timber member (docs/method.md sections 5 and 6.1): the calibration of
/// the rotational spring, Ks = kb MOE, against Euler-Bernoulli.
///
/// **Geometry (default).** 10 x 10 cm section, span l = 18 h = 1.8 m, two loads P/2 at the
/// third points (a = l/3 = 6 h from each support): the layout of EN 408's four-point bending
/// test for the global modulus of elasticity (span 18 h, load points a third of the span
/// apart; cited from memory, no standard could be consulted offline). Every value is a
/// parameter. The chain spans the supports only (an overhang
/// carries no moment and does not change the deflection); supports are a pin at x = 0 and a
/// roller at x = l; the loads act at chain particles (the builder puts particles at a, l/2
/// and l - a whatever the spacing).
///
/// **References.** Mid-span deflection of the continuum (P = total load):
///
///     d_EB = P a (3 l^2 - 4 a^2) / (48 E I)
///
/// and of the uniform chain (spacing L, rotational springs Ks), exact for this statically
/// determinate chain by virtual work (see build/frame_member.hpp):
///
///     d_chain = (E I / (L Ks)) (d_EB + L^2 P a / (12 E I))
///
/// so with Ks = E I / L the chain is softer than the continuum by the relative amount
/// 4 L^2 / (3 l^2 - 4 a^2) (= (36/23)/n^2 at the third points: +0.48 % at n = 18 segments,
/// +1.09 % at n = 12), and the kb that reproduces d_EB exactly is
/// kb* = (I / L) (1 + 4 L^2 / (3 l^2 - 4 a^2)): the discretisation part of the error, known in
/// closed form, which the calibration recovers.
///
/// **Run.** The load is applied at t = 0 (or ramped over `ramp_time`) and held; the damped
/// explicit dynamics settle on the static solution, as in the paper's Fig. 5a. Damping is
/// particle viscous (C = 2 h sqrt(m k)); h is chosen so the first bending mode has the
/// damping ratio `zeta` (C is proportional to h, so the model's own C at h = 1 gives h):
/// the default 0.5 shows the decaying oscillation and settles in a few periods.
/// Converged when the mid-span deflection's spread over the last `window` (default two
/// periods of the first mode) is below `tolerance` x its mean.

#include "../build/frame_member.hpp"
#include "../damping/particle_viscous.hpp"
#include "../detail/parallel.hpp"
#include "../detail/require.hpp"
#include "../integrators/central_difference.hpp"
#include "../kinematics/angular.hpp"
#include "../kinematics/axial.hpp"
#include "../laws/linear.hpp"
#include "../model/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace edem::specimens {
EDEM_PARALLEL_NAMESPACE_BEGIN  // holds models (detail/parallel.hpp)

    template <class S = double>
    struct four_point_bending_params {
  S moe = S(7.5e9);          ///< Pa, modulus of elasticity
  S width = S(0.1);          ///< m, section width b
  S depth = S(0.1);          ///< m, section depth h
  S span = S(1.8);           ///< m, l (18 h)
  S shear_span = S(0.6);     ///< m, a: support to load point (l / 3)
  S load = S(10e3);          ///< N, total load P (P/2 at each load point)
  S density = S(450);        ///< kg/m^3 (mass only sets the dynamics, not the converged state)
  S spacing = S(0.1);        ///< m, largest particle spacing (0.1 m: 18 segments)
  S kb = S(0);               ///< m^3, Ks = kb MOE; 0: Ks = E I / L
  S zeta = S(0.5);           ///< -, damping ratio of the first bending mode
  S dt = S(0);               ///< s, time step; 0: dt_safety x the stable limit
  S dt_safety = S(0.9);      ///< -, fraction of the (Gershgorin) stable time step
  S ramp_time = S(0);        ///< s, load ramp; 0: step load
  S tolerance = S(1e-7);     ///< -, relative spread of the deflection for convergence
  S window = S(0);           ///< s, convergence window; 0: two first-mode periods
  S max_time = S(5);         ///< s, simulated time limit
  S record_interval = S(0);  ///< s, history sampling; 0: a fortieth of a first-mode period
};

/// Closed form: Euler-Bernoulli mid-span deflection [m] for total load P [N] split over
/// two points at a [m] from the supports of span l [m]; E [Pa], I [m^4].
template <class S>
S four_point_deflection_eb(S P, S a, S l, S E, S I) {
  return P * a * (S(3) * l * l - S(4) * a * a) / (S(48) * E * I);
}

/// Closed form: mid-span deflection [m] of the uniform chain with spacing L [m] and
/// rotational springs Ks [N m/rad] (load points and mid-span at particles).
template <class S>
S four_point_deflection_chain(S P, S a, S l, S E, S I, S L, S Ks) {
  return (E * I / (L * Ks)) *
         (four_point_deflection_eb(P, a, l, E, I) + L * L * P * a / (S(12) * E * I));
}

/// The kb [m^3] for which the uniform chain reproduces Euler-Bernoulli exactly.
template <class S>
S four_point_kb_exact(S a, S l, S I, S L) {
  return (I / L) * (S(1) + S(4) * L * L / (S(3) * l * l - S(4) * a * a));
}

template <class S = double>
struct four_point_bending_result {
  S deflection{};         ///< m, converged mid-span deflection (downwards > 0)
  S deflection_theory{};  ///< m, Euler-Bernoulli d_EB
  S deflection_chain{};   ///< m, closed form of the uniform chain (NaN if not uniform)
  S rel_error{};          ///< -, (deflection - d_EB) / d_EB
  bool converged = false;
  std::uint64_t steps = 0;
  S time{};              ///< s, simulated
  S dt{};                ///< s
  S damping_h{};         ///< -, particle viscous h used
  S omega1{};            ///< rad/s, first bending mode estimate
  S kn{};                ///< N/m, normal spring of a segment (the first)
  S ks{};                ///< N m/rad, rotational spring (the first)
  S kb{};                ///< m^3, Ks / MOE
  S spacing{};           ///< m, largest segment length
  bool uniform = false;  ///< all segments equal (the chain closed form applies)
  std::size_t segments = 0;
  S inertia{};                        ///< m^4
  S area{};                           ///< m^2
  std::vector<S> history_time;        ///< s
  std::vector<S> history_deflection;  ///< m
};

/// The specimen: model, member and the particles that matter.
template <class S = double>
class four_point_bending {
 public:
  using normal = spring<axial, linear>;
  using rotational = spring<angular, linear>;
  using model_type = edem::model<S, 2, particle_viscous, central_difference, normal, rotational>;

  explicit four_point_bending(const four_point_bending_params<S>& p)
      : m_params(p), m_model(S(1e-12), {S(1)}) {
    using detail::require;
    using detail::require_positive;
    require_positive("four-point bending span [m]", p.span);
    require_positive("four-point bending shear span a [m]", p.shear_span);
    require(p.shear_span < p.span / S(2), "four-point bending shear span a [m]", p.shear_span,
            "a < span / 2 = " + detail::show(p.span / S(2)) + " m (two distinct load points)");
    require_positive("four-point bending load [N]", p.load);
    require_positive("four-point bending damping ratio zeta", p.zeta);
    require_positive("four-point bending dt safety factor", p.dt_safety);
    require(p.dt_safety <= S(1), "four-point bending dt safety factor", p.dt_safety, "<= 1");
    require_positive("four-point bending tolerance", p.tolerance);
    require_positive("four-point bending max_time [s]", p.max_time);
    require(detail::is_finite(p.ramp_time) && p.ramp_time >= S(0),
            "four-point bending ramp time [s]", p.ramp_time, ">= 0");

    build::frame_member_spec<S> s;
    s.start = {S(0), S(0)};
    s.end = {p.span, S(0)};
    s.width = p.width;
    s.depth = p.depth;
    s.moe = p.moe;
    s.density = p.density;
    s.spacing = p.spacing;
    s.kb = p.kb;
    s.through = {{p.shear_span, S(0)}, {p.span / S(2), S(0)}, {p.span - p.shear_span, S(0)}};
    m_member = build::add_frame_member<normal, rotational>(m_model, s);
    m_mid = m_member.node_at({p.span / S(2), S(0)});
    m_load_left = m_member.node_at({p.shear_span, S(0)});
    m_load_right = m_member.node_at({p.span - p.shear_span, S(0)});

    m_model.fix(m_member.first());    // pin
    m_model.fix(m_member.last(), 1);  // roller
    const S ramp = p.ramp_time;
    std::function<S(S)> factor;
    if (ramp > S(0)) factor = [ramp](S t) { return t < ramp ? t / ramp : S(1); };
    m_model.add_load(m_load_left, {S(0), -p.load / S(2)}, factor);
    m_model.add_load(m_load_right, {S(0), -p.load / S(2)}, factor);

    // first bending mode of the continuum, scaled by the chain's actual Ks / (E I / L)
    const S I = m_member.inertia(), A = m_member.area();
    const S L = max_segment();
    using std::sqrt;
    const S ks_ratio = m_member.ks.front() * L / (p.moe * I);
    const S pi = pi_v<S>;
    m_omega1 = (pi / p.span) * (pi / p.span) * sqrt(p.moe * I / (p.density * A)) * sqrt(ks_ratio);

    // damping: C is proportional to h; the model's C at h = 1 on the mid-span particle
    m_model.evaluate_forces();
    const auto mid = static_cast<std::size_t>(m_mid);
    const S c1 = m_model.particles().damping[mid];
    const S h = p.zeta * S(2) * m_model.particles().mass[mid] * m_omega1 / c1;
    m_model.set_damping({h});
    m_model.set_dt(p.dt > S(0) ? p.dt : p.dt_safety * m_model.stable_dt());
  }

  [[nodiscard]] model_type& sim() { return m_model; }
  [[nodiscard]] const model_type& sim() const { return m_model; }
  [[nodiscard]] const build::frame_member<S>& member() const { return m_member; }
  [[nodiscard]] index_t mid_node() const { return m_mid; }
  [[nodiscard]] S omega1() const { return m_omega1; }

  /// Current mid-span deflection [m], downwards positive.
  [[nodiscard]] S deflection() const { return S(0) - m_model.particles().position(m_mid)[1]; }

  /// Runs to convergence (or max_time) and reports.
  four_point_bending_result<S> run() {
    const auto& p = m_params;
    using std::abs;
    four_point_bending_result<S> r;
    const S pi = pi_v<S>;
    const S period = S(2) * pi / m_omega1;
    const S window = p.window > S(0) ? p.window : S(2) * period;
    const S rec = p.record_interval > S(0) ? p.record_interval : period / S(40);
    const S dt = m_model.dt();
    const auto every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(rec / dt));
    const auto max_steps = static_cast<std::uint64_t>(p.max_time / dt) + 1;
    const auto window_samples =
        std::max<std::size_t>(2, static_cast<std::size_t>(window / (static_cast<S>(every) * dt)));

    r.history_time.push_back(m_model.time());
    r.history_deflection.push_back(deflection());
    while (m_model.step_count() < max_steps) {
      for (std::uint64_t k = 0; k < every; ++k) m_model.step();
      r.history_time.push_back(m_model.time());
      r.history_deflection.push_back(deflection());
      const std::size_t n = r.history_deflection.size();
      if (m_model.time() <= p.ramp_time + window || n < window_samples) continue;
      const auto first = r.history_deflection.end() - static_cast<std::ptrdiff_t>(window_samples);
      const auto [lo, hi] = std::minmax_element(first, r.history_deflection.end());
      const S mean = (*lo + *hi) / S(2);
      if (*hi - *lo <= p.tolerance * abs(mean)) {
        r.converged = true;
        break;
      }
    }

    const S E = p.moe, I = m_member.inertia();
    r.deflection = deflection();
    r.deflection_theory = four_point_deflection_eb(p.load, p.shear_span, p.span, E, I);
    r.rel_error = (r.deflection - r.deflection_theory) / r.deflection_theory;
    r.steps = m_model.step_count();
    r.time = m_model.time();
    r.dt = dt;
    r.damping_h = m_model.damping().h;
    r.omega1 = m_omega1;
    r.kn = m_member.kn.front();
    r.ks = m_member.ks.front();
    r.kb = r.ks / E;
    r.spacing = max_segment();
    r.segments = m_member.segment_count();
    r.inertia = I;
    r.area = m_member.area();
    r.uniform = uniform();
    r.deflection_chain =
        r.uniform ? four_point_deflection_chain(p.load, p.shear_span, p.span, E, I, r.spacing, r.ks)
                  : std::numeric_limits<S>::quiet_NaN();
    return r;
  }

 private:
  [[nodiscard]] S max_segment() const {
    S L = S(0);
    for (std::size_t k = 0; k + 1 < m_member.stations.size(); ++k)
      L = std::max(L, m_member.stations[k + 1] - m_member.stations[k]);
    return L;
  }
  [[nodiscard]] bool uniform() const {
    using std::abs;
    const S L = max_segment();
    for (std::size_t k = 0; k + 1 < m_member.stations.size(); ++k)
      if (abs(m_member.stations[k + 1] - m_member.stations[k] - L) > S(1e-9) * L) return false;
    for (const S ks : m_member.ks)
      if (abs(ks - m_member.ks.front()) > S(1e-12) * ks) return false;
    return true;
  }

  four_point_bending_params<S> m_params;
  model_type m_model;
  build::frame_member<S> m_member;
  index_t m_mid = build::no_node;
  index_t m_load_left = build::no_node;
  index_t m_load_right = build::no_node;
  S m_omega1{};
};

/// Builds and runs one specimen.
template <class S>
four_point_bending_result<S> run_four_point_bending(const four_point_bending_params<S>& p) {
  four_point_bending<S> specimen(p);
  return specimen.run();
}

/// One trial of the kb calibration.
template <class S = double>
struct kb_trial {
  S moe;         ///< Pa
  S kb;          ///< m^3, Ks = kb MOE used
  S deflection;  ///< m, converged mid-span deflection
  bool converged;
};

/// Result of the kb calibration (docs/method.md section 5).
template <class S = double>
struct kb_calibration {
  S kb{};           ///< m^3, fitted: the chain then reproduces Euler-Bernoulli's deflection
  S kb_analytic{};  ///< m^3, I / L (Ks = E I / L of docs/method.md section 3)
  S kb_exact{};     ///< m^3, closed form for the uniform chain (four_point_kb_exact)
  S slope{};        ///< 1/m^2 (N/m per Pa m^3): least-squares P/d = slope kb MOE
  std::vector<kb_trial<S>> trials;
};

/// Calibrates kb the way the paper does, with Euler-Bernoulli as the "test": for every MOE
/// in `moes` [Pa] and every trial kb = factor x I / L, run the specimen to convergence and
/// fit the load-deflection stiffness P/d = slope x kb x MOE by least squares through the
/// origin (linear springs: the chain's stiffness is exactly proportional to Ks); the
/// calibrated kb makes it equal to the Euler-Bernoulli stiffness P / d_EB.
template <class S>
kb_calibration<S> calibrate_kb(four_point_bending_params<S> p, const std::vector<S>& moes,
                               const std::vector<S>& factors) {
  detail::require(!moes.empty(), "kb calibration MOE count", moes.size(), "at least one");
  detail::require(!factors.empty(), "kb calibration trial count", factors.size(), "at least one");
  kb_calibration<S> c;
  S sxy = S(0), sxx = S(0);
  for (const S E : moes) {
    p.moe = E;
    p.kb = S(0);
    four_point_bending<S> probe(p);  // the analytic kb = I / L of this spacing
    const S kb0 = probe.member().ks.front() / E;
    for (const S f : factors) {
      p.kb = f * kb0;
      const auto r = run_four_point_bending(p);
      c.trials.push_back({E, p.kb, r.deflection, r.converged});
      const S x = p.kb * E;
      const S y = p.load / r.deflection;
      sxy += x * y;
      sxx += x * x;
    }
    c.kb_analytic = kb0;
    c.kb_exact = four_point_kb_exact(p.shear_span, p.span, probe.member().inertia(),
                                     probe.member().stations[1] - probe.member().stations[0]);
  }
  c.slope = sxy / sxx;
  const S I = p.width * p.depth * p.depth * p.depth / S(12);
  // P / d_EB = slope kb E  =>  kb = 48 I / (a (3 l^2 - 4 a^2) slope)
  c.kb = S(48) * I /
         (p.shear_span * (S(3) * p.span * p.span - S(4) * p.shear_span * p.shear_span) * c.slope);
  return c;
}

EDEM_PARALLEL_NAMESPACE_END
}  // namespace edem::specimens
