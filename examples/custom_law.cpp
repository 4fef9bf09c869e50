// SPDX-License-Identifier: MIT
// Your own spring law, from scratch to the shear wall (docs/extending.md, "A law").
//
// The law: Foschi's exponential curve for a nailed joint, which many timber models use in
// place of a trilinear envelope,
//
//     P(d) = (P0 + K1 d) (1 - exp(-K0 d / P0))          0 <= d <= Dpeak
//     P(d) = linear from (Dpeak, P(Dpeak)) to (Dfail, Pfail)   Dpeak < d < Dfail
//     d >= Dfail: the joint breaks
//
// (K0 the initial stiffness, K1 the asymptotic stiffness of the rising branch, P0 its
// intercept.) With CN50-like values it passes through Table 1's points: K0 = P1/D1 =
// 1.25 kN/mm, K1 = (P2 - P1)/(D2 - D1) = 69.4 N/mm, P0 = P1 - K1 D1 = 708 N, so that the
// rising branch tends to the trilinear law's second branch and reaches P2 = 1.75 kN at
// D2 = 15 mm; then down to P3 = 1.25 kN at D3 = 25 mm, as the trilinear default. The knee is
// smooth instead of sharp: at D1 the curve carries 490 N, not 750.
//
// What the program does: checks the law against the formula, runs the library's conformance
// checks on it (edem/testing/conformance.hpp, what a user's own test calls), drives it in a
// two-particle model (one nail) and compares the spring force with the formula at every step and
// the step it breaks at, then builds the paper's shear wall with this nail law and prints its
// characteristic values. Options: --max-disp-mm (the wall's drive, default 200), --out DIR
// (the wall's curve.csv).
#include <edem_examples/example_main.hpp>

#include <edem/concepts.hpp>
#include <edem/damping/none.hpp>
#include <edem/integrators/central_difference.hpp>
#include <edem/io/atomic_file.hpp>
#include <edem/io/csv.hpp>
#include <edem/kinematics/slip.hpp>
#include <edem/laws/linear.hpp>
#include <edem/model/model.hpp>
#include <edem/specimens/shear_wall.hpp>
#include <edem/testing/conformance.hpp>
#include <edem_examples/cli.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

// ---------------------------------------------------------------- the law
//
// A law is a plain struct (the Law concept of edem/concepts.hpp; a missing member is named
// in the compiler's message). The library composes it with a kinematics into a spring type,
// `edem::spring<edem::slip, foschi_nail>` for a nail, and keeps every spring of that type in
// one contiguous store: the params and the state of each spring in arrays, next to its
// nodes. What the store does for you, so the law need not:
// - it remembers fracture. evaluate() only reports the moment of breaking (broken = true);
//   the store sets its broken flag, reports the fracture event, and from then on drops the
//   spring's force. The law keeps no "broken" flag of its own;
// - it calls evaluate() for every spring in every step, broken ones included (on a copy of
//   their history, whose result it throws away), so that the loop over the springs has no
//   branch and can be vectorised.
// What that asks of the law, for a vectorisable kernel: evaluate() without early returns
// or loops (write selects, `c ? a : b`, as below: the compiler turns them into blends);
// no exceptions, no allocation, and an answer for every d, NaN included. params and state
// are trivially copyable aggregates of scalars (the checkpoint writes their fields one by
// one, so every field's value must be the whole history: no pointers, no caches that could
// be recomputed). Units are the kinematics': slip d in m, force in N.
struct foschi_nail {
  template <class S>
  struct params {
    S p0;      ///< N, intercept of the asymptote of the rising branch
    S k0;      ///< N/m, initial stiffness
    S k1;      ///< N/m, stiffness of the asymptote
    S d_peak;  ///< m, end of the rising branch
    S d_fail;  ///< m, slip at which the joint breaks
    S p_fail;  ///< N, load at d_fail (the descending branch ends there)
  };
  template <class S>
  struct state {};  // no history: the law is nonlinear elastic until it breaks

  static constexpr bool can_break = true;

  template <class S>
  static void validate(const params<S>& p) {
    edem::detail::require_positive("foschi P0 [N]", p.p0);
    edem::detail::require_positive("foschi K0 [N/m]", p.k0);
    edem::detail::require_non_negative("foschi K1 [N/m]", p.k1);
    edem::detail::require_positive("foschi Dpeak [m]", p.d_peak);
    edem::detail::require(p.d_fail > p.d_peak, "foschi Dfail [m]", p.d_fail,
                          "a value > Dpeak = " + edem::detail::show(p.d_peak));
    edem::detail::require_non_negative("foschi Pfail [N]", p.p_fail);
  }
  /// dP/dd at d = 0: used for the damping coefficients.
  template <class S>
  static S initial_stiffness(const params<S>& p) {
    return p.k0;
  }
  /// The largest |dP/dd| anywhere: bounds the stable time step. On the rising branch the
  /// slope is K1 + (K0 - K1 + K1 K0 d / P0) exp(-K0 d / P0), at most K0; the descent's is
  /// (P(Dpeak) - Pfail) / (Dfail - Dpeak), smaller for any sensible nail.
  template <class S>
  static S max_stiffness(const params<S>& p) {
    using std::abs;
    return std::max(p.k0, abs(rising(p, p.d_peak) - p.p_fail) / (p.d_fail - p.d_peak));
  }

  template <class S>
  static S rising(const params<S>& p, S d) {
    using std::exp;
    return (p.p0 + p.k1 * d) * (S(1) - exp(-p.k0 * d / p.p0));
  }

  template <class S>
  static edem::law_response<S> evaluate(const params<S>& p, state<S>&, S d) {
    using std::abs;
    const S a = abs(d);
    const S peak = rising(p, p.d_peak);
    const S up = rising(p, std::min(a, p.d_peak));
    const S down = peak + (p.p_fail - peak) * (a - p.d_peak) / (p.d_fail - p.d_peak);
    const S P = a <= p.d_peak ? up : down;
    const bool breaks = a >= p.d_fail;
    return {breaks ? S(0) : (d < S(0) ? -P : P), breaks};
  }

  /// Stored energy of a monotonic path from the virgin state, integral of P over [0, |d|]
  /// (optional: with it the law satisfies LawWithEnergy, so model::spring_energy() and the
  /// energy checks work). The rising branch in closed form, with a = K0 / P0:
  /// P0 d + K1 d^2 / 2 + (P0 + K1 d) e^(-a d) / a + K1 e^(-a d) / a^2 - P0 / a - K1 / a^2.
  template <class S>
  static S energy(const params<S>& p, const state<S>&, S d) {
    using std::abs;
    using std::exp;
    const S x = std::min(abs(d), p.d_peak);
    const S a = p.k0 / p.p0;
    const S e = exp(-a * x);
    const S rise = p.p0 * x + p.k1 * x * x / S(2) + (p.p0 + p.k1 * x) * e / a + p.k1 * e / (a * a) -
                   p.p0 / a - p.k1 / (a * a);
    const S beyond = std::max(abs(d) - p.d_peak, S(0));
    const S peak = rising(p, p.d_peak);
    const S down_to = peak + (p.p_fail - peak) * beyond / (p.d_fail - p.d_peak);
    return abs(d) >= p.d_fail ? S(0) : rise + (peak + down_to) * beyond / S(2);
  }
};

/// CN50-like values through Table 1's points (see the file comment).
foschi_nail::params<double> cn50_foschi(double d_fail = 0.025) {
  const double k0 = 750.0 / 0.6e-3, k1 = (1750.0 - 750.0) / (15.0e-3 - 0.6e-3);
  return {750.0 - k1 * 0.6e-3, k0, k1, 15.0e-3, d_fail, 1250.0};
}

namespace {

/// The formula, written again from the file comment (kN and mm), not through the law.
double formula_N(double mm) {
  const double K0 = 0.75 / 0.6, K1 = 1.0 / 14.4, P0 = 0.75 - K1 * 0.6;  // kN/mm, kN
  const auto up = [&](double x) { return (P0 + K1 * x) * (1 - std::exp(-K0 * x / P0)); };
  const double x = std::abs(mm);
  const double kN = x <= 15.0 ? up(x) : up(15.0) + (1.25 - up(15.0)) * (x - 15.0) / 10.0;
  return 1e3 * kN;
}

int run(int argc, char** argv) {
  double max_disp_mm = 200;
  edem_examples::cli cli("custom_law",
                         "A user nail law (Foschi's curve) from scratch: checked against its\n"
                         "formula, in a one-nail model, and in the paper's shear wall.",
                         "results/custom_law");
  cli.option("max-disp-mm", max_disp_mm, "drive of the wall's loading point [mm]",
             edem_examples::cli::greater(0));
  if (!cli.parse(argc, argv)) return 0;
  const auto law = cn50_foschi();
  foschi_nail::validate(law);
  static_assert(edem::Law<foschi_nail, double> && edem::LawWithEnergy<foschi_nail, double>);

  // 1. the law against the formula
  double worst = 0;
  for (double mm = 0; mm < 25.0; mm += 0.01) {
    foschi_nail::state<double> st;
    const double P = foschi_nail::evaluate(law, st, mm * 1e-3).force;
    worst = std::max(worst, std::abs(P - formula_N(mm)) / std::max(1.0, formula_N(mm)));
  }
  std::printf("law against its formula, 0..25 mm every 0.01 mm: largest relative difference %.2g\n",
              worst);
  if (worst > 1e-12) throw std::runtime_error("the law does not match its formula");

  // 1b. the library's conformance checks (edem/testing/conformance.hpp), as a user's own
  // test of the law would call them: zero at rest, force = dE/dd inside both branches, the
  // formula along a path through the fracture, fracture between 24.9 and 25.1 mm, and the
  // law inside a nail spring (zero net force, force = -dE/dx, rigid-motion invariance)
  {
    namespace et = edem::testing;
    et::report r = et::law_zero_at_rest<foschi_nail>(law);
    r += et::law_force_is_energy_gradient<foschi_nail>(law, {0.1e-3, 3e-3, 12e-3, 18e-3, -7e-3},
                                                       1e-7, 1e-6);
    r += et::law_follows<foschi_nail>(
        law, edem::monotonic_path<double>(30e-3, 0.05e-3),
        [](double d) { return formula_N(d * 1e3); }, 1e-12, 1e-9);
    r += et::law_breaks_between<foschi_nail>(law, 24.9e-3, 25.1e-3, 0.05e-3);
    using V = edem::vec<double, 2>;
    const std::array<V, 2> rest{V(0.2, 0.3), V(0.2, 0.3)}, x{V(0.2, 0.3), V(0.205, 0.296)};
    const auto ref = edem::slip::reference_from<double, 2>(rest);
    r += et::spring_net_force_and_moment<edem::slip, foschi_nail, double, 2>(ref, law, x);
    r += et::spring_force_is_energy_gradient<edem::slip, foschi_nail, double, 2>(ref, law, x, 1e-8,
                                                                                 1e-5);
    r += et::spring_rigid_motion_invariance<edem::slip, foschi_nail, double, 2>(rest, law, x,
                                                                                V(1.0, -2.0), 0.9);
    if (!r.ok()) throw std::runtime_error("conformance checks failed:\n" + r.text());
    std::printf("edem::testing conformance checks of the law: all passed\n");
  }

  // 2. one nail between a fixed particle and one driven at 10 mm/s
  using nail = edem::spring<edem::slip, foschi_nail>;
  using one_nail = edem::model<double, 2, edem::no_damping, edem::central_difference, nail>;
  one_nail m(1e-5);
  const auto a = m.add_particle({0.0, 0.0}, 1.0);
  const auto b = m.add_particle({0.0, 0.0}, 1.0);
  m.add<nail>({a, b}, law);
  m.fix(a);
  m.prescribe_velocity(b, 0, 0.010);
  m.fix(b, 1);
  edem::fracture_recorder<double> broke;
  double worst_model = 0;
  while (broke.events.empty() && m.step_count() < 4000000) {
    // the force a step stores is the law's at the positions the step started from
    // (central difference: forces at x(n), then the update to x(n+1))
    const double slip_mm = (m.particles().position(b)[0] - m.particles().position(a)[0]) * 1e3;
    m.step(broke);
    if (broke.events.empty())
      worst_model =
          std::max(worst_model, std::abs(m.springs<nail>().force[0] - formula_N(slip_mm)) /
                                    std::max(1.0, formula_N(slip_mm)));
  }
  if (broke.events.empty()) throw std::runtime_error("the one-nail model did not break");
  const auto& e = broke.events.front();
  // the slip reaches Dfail = 25 mm after 25 mm / (10 mm/s) / 1e-5 s = 250000 steps
  const bool on_time = e.step + 1 >= 250000 && e.step <= 250001;
  if (worst_model > 1e-12 || !on_time)
    throw std::runtime_error("the one-nail model departs from the formula or breaks off time");
  std::printf(
      "one-nail model: force against the formula at every step, largest relative difference "
      "%.2g; broke in step %llu at a slip of %.4f mm (Dfail 25 mm, 10 mm/s, dt 1e-5 s)\n",
      worst_model, static_cast<unsigned long long>(e.step), e.deformation * 1e3);

  // 3. the paper's wall with this nail law: the wall takes any law with its own parameters
  edem::specimens::shear_wall_params p;
  p.max_displacement = max_disp_mm * 1e-3;
  const auto out = cli.out();
  edem::io::ensure_directory(out);
  edem::io::csv_writer curve(out / "curve.csv", {"displacement_mm", "actual_angle_rad", "load_kN"});
  const auto r = edem::specimens::run_shear_wall<foschi_nail>(
      p, law, [&](const auto&, const edem::specimens::shear_wall_sample& s) {
        curve.row(s.displacement * 1e3, s.actual_angle, s.load * 1e-3);
      });
  curve.close();
  std::printf("shear wall with Foschi nails: %llu steps, %zu failures",
              static_cast<unsigned long long>(r.steps), r.failures.size());
  if (!r.failures.empty())
    std::printf(", the first at (%.2f, %.2f) m at %.1f mm", r.failures.front().x,
                r.failures.front().y, r.failures.front().displacement * 1e3);
  std::printf("\n");
  try {
    const auto c = edem::specimens::evaluate(r, p);  // on the actual shear deformation angle
    std::printf("  Pmax %.3f kN, Py %.3f kN, Pu %.3f kN, Ds %.3f", c.Pmax * 1e-3, c.Py * 1e-3,
                c.Pu * 1e-3, c.Ds);
    if (c.P_1_150) std::printf(", P1/150 %.3f kN", *c.P_1_150 * 1e-3);
    std::printf(" (actual shear deformation angle)\n");
  } catch (const std::exception& ex) {
    std::printf("  characteristic values not evaluated: %s\n", ex.what());
  }
  std::printf("  wrote %s/curve.csv\n", out.string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return edem_examples::guarded_main("custom_law", argc, argv, run);
}
