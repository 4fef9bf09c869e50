// SPDX-License-Identifier: MIT
// Your own spring law, from scratch to the shear wall (docs/extending.md, "A law").
//
// The law: Foschi's exponential curve for a nailed joint, in examples/foschi_nail.hpp (the
// struct foschi_nail, shared with examples/bench_custom_law.cpp, which times it), with
// CN50-like values through Table 1's points (cn50_foschi()). The file comment there has
// the formula.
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

#include "foschi_nail.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

/// The formula, written again from the comment of foschi_nail.hpp (kN and mm), not through
/// the law.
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
