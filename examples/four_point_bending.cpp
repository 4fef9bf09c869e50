// SPDX-License-Identifier: MIT
// Four-point bending of a 10 x 10 cm timber member (docs/method.md sections 5 and 6.1).
//
// The member is a chain of particles with normal springs Kn = MOE A / L and rotational
// springs Ks = kb MOE. The paper calibrated kb by simulating a bending test at several Ks and
// matching the measured load-deflection curve; here the "test" is Euler-Bernoulli:
//
//   1. one run at the given MOE and load with Ks = E I / L: the damped dynamic solution
//      settles on the static deflection (history.csv, deflection_history.svg, like the
//      paper's Fig. 5a), compared with d_mid = P a (3 l^2 - 4 a^2) / (48 E I);
//   2. the same at four load levels: the load-deflection line (load_deflection.csv / .svg);
//   3. the kb calibration: three MOE x three trial kb, least squares of P/d = slope kb MOE,
//      kb = the value that reproduces Euler-Bernoulli (kb_fit.csv / .svg), compared with
//      the analytic I / L and with the chain's exact closed form.
//
// Geometry: span 18 h with the loads at the third points (EN 408's four-point layout).
// Output directory: --out DIR (default results/four_point_bending/).
#include <edem_examples/example_main.hpp>

#include <edem/io/atomic_file.hpp>
#include <edem/io/csv.hpp>
#include <edem/specimens/four_point_bending.hpp>
#include <edem_examples/cli.hpp>
#include <edem_examples/json.hpp>
#include <edem_examples/svg.hpp>

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using specimen_params = edem::specimens::four_point_bending_params<double>;

int run(int argc, char** argv) {
  specimen_params p;
  double E_GPa = 7.5, load_kN = 10.0, spacing_mm = 100.0, span_mm = 1800.0, a_mm = 600.0;
  double width_mm = 100.0, depth_mm = 100.0;
  using edem_examples::cli;
  cli cli("four_point_bending",
          "Four-point bending of a timber member as a particle chain: converged\n"
          "dynamic deflection vs Euler-Bernoulli, and the kb calibration (Ks = kb MOE).",
          "results/four_point_bending");
  cli.option("E_GPa", E_GPa, "modulus of elasticity MOE [GPa]", cli::greater(0))
      .option("load_kN", load_kN, "total load P, P/2 at each load point [kN]", cli::greater(0))
      .option("spacing_mm", spacing_mm, "largest particle spacing [mm]", cli::greater(0))
      .option("span_mm", span_mm, "span l between the supports [mm]", cli::greater(0))
      .option("a_mm", a_mm, "distance a from a support to its load point [mm]", cli::greater(0))
      .option("width_mm", width_mm, "section width b [mm]", cli::greater(0))
      .option("depth_mm", depth_mm, "section depth h [mm]", cli::greater(0))
      .option("zeta", p.zeta, "damping ratio of the first bending mode [-]",
              cli::below(0, 1).because("the run converges by under-damped decay"))
      .option("density", p.density, "density [kg/m^3]", cli::greater(0))
      .epilog(
          "Refused (exit code 2): a load point outside the span's first half (--a_mm >= --span_mm "
          "/ 2).\n");
  if (!cli.parse(argc, argv)) return 0;
  if (!(a_mm < 0.5 * span_mm))
    throw std::invalid_argument(
        "--a_mm: " + cli::show(a_mm) + " is out of range: expected < span_mm / 2 = " +
        cli::show(0.5 * span_mm) + " [mm] (both load points between the supports)");
  p.moe = E_GPa * 1e9;
  p.load = load_kN * 1e3;
  p.spacing = spacing_mm * 1e-3;
  p.span = span_mm * 1e-3;
  p.shear_span = a_mm * 1e-3;
  p.width = width_mm * 1e-3;
  p.depth = depth_mm * 1e-3;
  const auto out = cli.out();
  edem::io::ensure_directory(out);
  const auto clock0 = std::chrono::steady_clock::now();

  // ----- 1. the main run
  edem::specimens::four_point_bending<double> specimen(p);
  const auto main = specimen.run();
  {
    std::vector<double> t_ms, d_mm;
    for (std::size_t k = 0; k < main.history_time.size(); ++k) {
      t_ms.push_back(main.history_time[k] * 1e3);
      d_mm.push_back(main.history_deflection[k] * 1e3);
    }
    edem::io::write_csv_atomic(out / "history.csv", {"t_ms", "deflection_mm"}, {t_ms, d_mm});
    edem_examples::svg_plot plot("Four-point bending: mid-span deflection history", "time t [ms]",
                                 "mid-span deflection [mm]");
    plot.add_series("simulation (damped dynamics)", t_ms, d_mm);
    plot.add_hline(main.deflection_theory * 1e3, "Euler-Bernoulli", "#d55e00");
    plot.save(out / "deflection_history.svg");
  }

  // ----- 2. load levels
  const std::vector<double> fractions{0.25, 0.5, 0.75, 1.0};
  std::vector<double> lv_kN, lv_sim, lv_eb, lv_chain, lv_err;
  std::vector<edem_examples::json_object> levels;
  for (const double f : fractions) {
    specimen_params q = p;
    q.load = f * p.load;
    const auto r = edem::specimens::run_four_point_bending(q);
    lv_kN.push_back(q.load * 1e-3);
    lv_sim.push_back(r.deflection * 1e3);
    lv_eb.push_back(r.deflection_theory * 1e3);
    lv_chain.push_back(r.deflection_chain * 1e3);
    lv_err.push_back(r.rel_error);
    edem_examples::json_object o;
    o.set("load_N", q.load)
        .set("deflection_sim_mm", r.deflection * 1e3)
        .set("deflection_theory_mm", r.deflection_theory * 1e3)
        .set("rel_error", r.rel_error)
        .set("converged", r.converged);
    levels.push_back(o);
  }
  edem::io::write_csv_atomic(
      out / "load_deflection.csv",
      {"load_kN", "deflection_sim_mm", "deflection_theory_mm", "deflection_chain_mm", "rel_error"},
      {lv_kN, lv_sim, lv_eb, lv_chain, lv_err});
  {
    std::vector<double> eb_x{0.0}, eb_y{0.0};
    eb_x.push_back(lv_eb.back());
    eb_y.push_back(lv_kN.back());
    std::vector<double> sim_x{0.0}, sim_y{0.0};
    sim_x.insert(sim_x.end(), lv_sim.begin(), lv_sim.end());
    sim_y.insert(sim_y.end(), lv_kN.begin(), lv_kN.end());
    edem_examples::svg_plot plot("Four-point bending: load vs mid-span deflection",
                                 "mid-span deflection [mm]", "total load P [kN]");
    plot.add_series("Euler-Bernoulli", eb_x, eb_y, {.colour = "#d55e00", .dashed = true});
    plot.add_series("simulation (converged)", sim_x, sim_y,
                    {.colour = "#0072b2", .line = false, .markers = true, .marker_radius = 4.0});
    plot.set_legend(edem_examples::legend_position::top_left);
    plot.save(out / "load_deflection.svg");
  }

  // ----- 3. kb calibration
  const std::vector<double> moes{0.8 * p.moe, p.moe, 1.2 * p.moe};
  const std::vector<double> factors{0.9, 1.0, 1.1};
  const auto cal = edem::specimens::calibrate_kb(p, moes, factors);
  {
    std::vector<double> c_E, c_kb, c_ks, c_d, c_k, c_conv;
    for (const auto& t : cal.trials) {
      c_E.push_back(t.moe * 1e-9);
      c_kb.push_back(t.kb);
      c_ks.push_back(t.kb * t.moe);
      c_d.push_back(t.deflection * 1e3);
      c_k.push_back(p.load / t.deflection);
      c_conv.push_back(t.converged ? 1.0 : 0.0);
    }
    edem::io::write_csv_atomic(
        out / "kb_fit.csv",
        {"E_GPa", "kb_m3", "Ks_Nm_per_rad", "deflection_mm", "stiffness_N_per_m", "converged"},
        {c_E, c_kb, c_ks, c_d, c_k, c_conv});
    // stiffness per unit MOE against kb: one line through the origin for every MOE
    std::vector<double> x, y;
    for (const auto& t : cal.trials) {
      x.push_back(t.kb * 1e6);
      y.push_back(p.load / t.deflection / t.moe * 1e6);
    }
    const double kb_lo = 0.85 * cal.kb_analytic, kb_hi = 1.15 * cal.kb_analytic;
    const std::vector<double> fx{kb_lo * 1e6, kb_hi * 1e6};
    const std::vector<double> fy{cal.slope * kb_lo * 1e6, cal.slope * kb_hi * 1e6};
    const double target =
        48.0 * main.inertia /
        (p.shear_span * (3.0 * p.span * p.span - 4.0 * p.shear_span * p.shear_span));
    edem_examples::svg_plot plot("kb calibration: chain stiffness per unit MOE",
                                 "kb = Ks / MOE [cm^3]", "(P / d) / MOE [1e-6 m]");
    plot.add_series("least squares P/d = slope kb MOE", fx, fy, {.colour = "#0072b2"});
    plot.add_series("simulations (3 MOE x 3 kb, all on one line)", x, y,
                    {.colour = "#000000", .line = false, .markers = true, .marker_radius = 4.0});
    plot.add_hline(target * 1e6, "Euler-Bernoulli stiffness", "#d55e00");
    plot.annotate(cal.kb * 1e6, target * 1e6, "fitted kb", "#009e73");
    plot.set_legend(edem_examples::legend_position::bottom_right);
    plot.save(out / "kb_fit.svg");
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();

  // ----- summary
  edem_examples::json_object s;
  s.set("test", "four-point bending, span 18 h, loads at the third points (EN 408 layout)")
      .set("E_GPa", E_GPa)
      .set("width_m", p.width)
      .set("depth_m", p.depth)
      .set("span_m", p.span)
      .set("a_m", p.shear_span)
      .set("load_N", p.load)
      .set("deflection_sim_mm", main.deflection * 1e3)
      .set("deflection_theory_mm", main.deflection_theory * 1e3)
      .set("rel_error", main.rel_error)
      .set("spacing_m", main.spacing)
      .set("segments", main.segments)
      .set("I_m4", main.inertia)
      .set("A_m2", main.area)
      .set("Kn_N_per_m", main.kn)
      .set("Ks_Nm_per_rad", main.ks);
  if (main.uniform) {
    s.set("deflection_chain_mm", main.deflection_chain * 1e3)
        .set("rel_error_chain_closed_form",
             (main.deflection_chain - main.deflection_theory) / main.deflection_theory)
        .set("rel_error_vs_chain",
             (main.deflection - main.deflection_chain) / main.deflection_chain);
  } else {
    s.set_null("deflection_chain_mm");
  }
  s.set("kb", cal.kb)
      .set("kb_analytic_I_over_L", cal.kb_analytic)
      .set("kb_exact_chain", cal.kb_exact)
      .set("kb_over_analytic", cal.kb / cal.kb_analytic)
      .set("kb_fit_slope_per_m2", cal.slope)
      .set("converged", main.converged)
      .set("steps", main.steps)
      .set("simulated_time_s", main.time)
      .set("dt_s", main.dt)
      .set("damping_h", main.damping_h)
      .set("zeta_first_mode", p.zeta)
      .set("omega1_rad_per_s", main.omega1)
      .set("load_levels", levels)
      .set("wall_time_s", wall_s);
  s.save(out / "summary.json");

  // ----- table
  std::printf(
      "four-point bending: b x h = %.0f x %.0f mm, span %.0f mm, a = %.0f mm, MOE %.2f GPa\n",
      p.width * 1e3, p.depth * 1e3, p.span * 1e3, p.shear_span * 1e3, p.moe * 1e-9);
  std::printf(
      "chain: %zu segments, spacing %.1f mm, Kn %.4g N/m, Ks %.4g N m/rad, dt %.3g s, h %.4g\n",
      main.segments, main.spacing * 1e3, main.kn, main.ks, main.dt, main.damping_h);
  std::printf(
      "\n  load [kN]   sim [mm]   Euler-Bernoulli [mm]   chain closed form [mm]   rel. error\n");
  for (std::size_t k = 0; k < lv_kN.size(); ++k)
    std::printf("  %9.2f  %9.4f  %21.4f  %23.4f  %+10.3f %%\n", lv_kN[k], lv_sim[k], lv_eb[k],
                lv_chain[k], 100 * lv_err[k]);
  std::printf("\n  main run (%.2f kN): %s after %llu steps (%.3f s simulated)\n", p.load * 1e-3,
              main.converged ? "converged" : "NOT converged",
              static_cast<unsigned long long>(main.steps), main.time);
  std::printf("  kb fitted  %.5e m^3 (%.4f x I/L)\n", cal.kb, cal.kb / cal.kb_analytic);
  std::printf("  kb = I/L   %.5e m^3;  chain closed form %.5e m^3 (%.4f x I/L)\n", cal.kb_analytic,
              cal.kb_exact, cal.kb_exact / cal.kb_analytic);
  std::printf(
      "\n  wrote %s/{summary.json, history.csv, load_deflection.csv, kb_fit.csv, *.svg} "
      "in %.2f s\n",
      out.string().c_str(), wall_s);
  return main.converged ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return edem_examples::guarded_main("four_point_bending", argc, argv, run);
}
