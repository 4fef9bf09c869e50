// SPDX-License-Identifier: MIT
// Two-rail shear test of a plywood panel (docs/method.md sections 5 and 6.2).
//
// The panel is a lattice of particles joined horizontally, vertically and along both
// diagonals of every cell (build/panel.hpp); in pure shear only the diagonals work and the
// lattice relation is G t = kd for square cells. The shear zone between the rails is
// clamped by them: one rail fixed, the other pushed parallel to the rails (ramp, then hold);
// the damped dynamics settle. As in the test, the shear strain is read in the middle of the
// zone (plane fit of particle displacements), where the panel is in pure shear; the stress
// there is the shear force across horizontal cuts of that region. Then:
//
//   1. one run at the given G: G_sim = tau_mid / gamma_mid vs the input G, and the test's
//      nominal reading F / (length t) / gamma (history.csv, shear_history.svg,
//      stress_strain.csv / .svg, deformed_shape.svg);
//   2. the kg calibration: three G x three trial kg, least squares G_sim = slope kg G,
//      kg = 1 / slope (kg_fit.csv), compared with the lattice relation kg = t.
//
// Output directory: --out DIR (default results/two_rail_shear/).
#include <edem_examples/example_main.hpp>

#include <edem/io/atomic_file.hpp>
#include <edem/io/csv.hpp>
#include <edem/specimens/two_rail_shear.hpp>
#include <edem_examples/cli.hpp>
#include <edem_examples/json.hpp>
#include <edem_examples/svg.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using specimen_params = edem::specimens::two_rail_shear_params<double>;

int run(int argc, char** argv) {
  specimen_params p;
  double G_GPa = 0.5, thickness_mm = 8.9, length_mm = 600.0, gap_mm = 150.0, cell_mm = 25.0;
  double strain_permille = 2.0;
  using edem_examples::cli;
  cli cli("two_rail_shear",
          "Two-rail shear test of a plywood panel lattice: simulated vs input shear\n"
          "modulus, and the kg calibration (diagonal spring Kn = kg G).",
          "results/two_rail_shear");
  cli.option("G_GPa", G_GPa, "panel shear modulus G [GPa]", cli::greater(0))
      .option("thickness_mm", thickness_mm, "panel thickness t [mm]", cli::greater(0))
      .option("length_mm", length_mm, "shear zone length along the rails [mm]", cli::greater(0))
      .option("gap_mm", gap_mm, "shear zone width between the rails [mm]", cli::greater(0))
      .option("cell_mm", cell_mm, "lattice cell size (largest side) [mm]", cli::greater(0))
      .option("strain_permille", strain_permille,
              "rail displacement / gap at the end of the ramp [1e-3]", cli::greater(0))
      .option("zeta", p.zeta, "damping ratio of the first shear mode [-]",
              cli::below(0, 1).because("the run converges by under-damped decay"))
      .option("density", p.density, "density [kg/m^3]", cli::greater(0));
  if (!cli.parse(argc, argv)) return 0;
  p.shear_modulus = G_GPa * 1e9;
  p.thickness = thickness_mm * 1e-3;
  p.length = length_mm * 1e-3;
  p.gap = gap_mm * 1e-3;
  p.cell = cell_mm * 1e-3;
  p.shear_strain = strain_permille * 1e-3;
  const auto out = cli.out();
  edem::io::ensure_directory(out);
  const auto clock0 = std::chrono::steady_clock::now();

  // ----- 1. the main run
  edem::specimens::two_rail_shear<double> specimen(p);
  const auto main = specimen.run();
  const double G = p.shear_modulus;
  std::vector<double> t_ms, u_mm, F_kN, gam_pm, gam_rail_pm, tau_MPa, tau_nom_MPa;
  for (std::size_t k = 0; k < main.history_time.size(); ++k) {
    t_ms.push_back(main.history_time[k] * 1e3);
    u_mm.push_back(main.history_u[k] * 1e3);
    F_kN.push_back(main.history_force[k] * 1e-3);
    gam_pm.push_back(main.history_gamma[k] * 1e3);
    gam_rail_pm.push_back(main.history_u[k] / p.gap * 1e3);
    tau_MPa.push_back(main.history_tau[k] * 1e-6);
    tau_nom_MPa.push_back(main.history_force[k] / (p.length * p.thickness) * 1e-6);
  }
  edem::io::write_csv_atomic(out / "history.csv",
                             {"t_ms", "rail_displacement_mm", "rail_force_kN", "gamma_mid_permille",
                              "tau_mid_MPa", "tau_nominal_MPa"},
                             {t_ms, u_mm, F_kN, gam_pm, tau_MPa, tau_nom_MPa});
  {
    edem_examples::svg_plot plot("Two-rail shear: shear strain history", "time t [ms]",
                                 "shear strain [1e-3]");
    plot.add_series("middle region (plane fit)", t_ms, gam_pm);
    plot.add_series("rails: u / gap", t_ms, gam_rail_pm, {.colour = "#666666", .dashed = true});
    plot.set_legend(edem_examples::legend_position::bottom_right);
    plot.save(out / "shear_history.svg");
  }
  edem::io::write_csv_atomic(
      out / "stress_strain.csv",
      {"gamma_mid_permille", "tau_mid_MPa", "tau_nominal_MPa", "tau_theory_MPa"},
      {gam_pm, tau_MPa, tau_nom_MPa, [&] {
         std::vector<double> th;
         for (const double g : gam_pm) th.push_back(G * g * 1e-3 * 1e-6);
         return th;
       }()});
  {
    const double gmax = *std::max_element(gam_pm.begin(), gam_pm.end());
    const std::vector<double> tx{0.0, gmax}, ty{0.0, G * gmax * 1e-3 * 1e-6};
    edem_examples::svg_plot plot("Two-rail shear: shear stress vs shear strain (middle region)",
                                 "shear strain gamma [1e-3]", "shear stress tau [MPa]");
    plot.add_series("theory tau = G gamma", tx, ty, {.colour = "#d55e00", .line_width = 4.0});
    plot.add_series("simulation: tau in the middle", gam_pm, tau_MPa, {.colour = "#0072b2"});
    plot.add_series("simulation: nominal F / (L t)", gam_pm, tau_nom_MPa,
                    {.colour = "#009e73", .dashed = true});
    plot.set_legend(edem_examples::legend_position::top_left);
    plot.save(out / "stress_strain.svg");
  }
  {
    // deformed lattice, displacements magnified so that the rail moves a fifth of the gap
    const auto& m = specimen.sim();
    const auto& pt = m.particles();
    const auto& st = m.springs<edem::specimens::two_rail_shear<double>::normal>();
    const double mag = 0.2 * p.gap / main.rail_displacement;
    const auto at = [&](edem::index_t n, int k) {
      const auto o = pt.offset(n) + static_cast<std::size_t>(k);
      return pt.x0[o] + mag * (pt.x[o] - pt.x0[o]);
    };
    edem_examples::svg_canvas c(900.0, 420.0);
    c.set_title("Two-rail shear: deformed lattice (displacements x " +
                std::to_string(static_cast<long>(mag)) + "), middle region in red");
    for (std::size_t s = 0; s < st.size(); ++s) {
      const auto a = st.nodes[s][0], b = st.nodes[s][1];
      c.line(at(a, 0), at(a, 1), at(b, 0), at(b, 1), {.stroke = "#0072b2", .stroke_width = 0.6});
    }
    for (const auto n : specimen.region())
      c.marker(at(n, 0), at(n, 1), 2.5, {.stroke = "none", .fill = "#d55e00"});
    c.save(out / "deformed_shape.svg");
  }

  // ----- 2. kg calibration
  const std::vector<double> moduli{0.8 * G, G, 1.2 * G};
  const std::vector<double> factors{0.9, 1.0, 1.1};
  const auto cal = edem::specimens::calibrate_kg(p, moduli, factors);
  {
    std::vector<double> c_G, c_kg, c_kd, c_Gsim, c_conv;
    for (const auto& t : cal.trials) {
      c_G.push_back(t.shear_modulus * 1e-9);
      c_kg.push_back(t.kg);
      c_kd.push_back(t.kg * t.shear_modulus);
      c_Gsim.push_back(t.g_sim * 1e-9);
      c_conv.push_back(t.converged ? 1.0 : 0.0);
    }
    edem::io::write_csv_atomic(out / "kg_fit.csv",
                               {"G_GPa", "kg_m", "kd_N_per_m", "G_sim_GPa", "converged"},
                               {c_G, c_kg, c_kd, c_Gsim, c_conv});
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();

  // ----- summary
  edem_examples::json_object s;
  s.set("test",
        "two-rail shear: bottom rail fixed, top rail pushed along the rails, "
        "strain and stress read in the middle region")
      .set("G_GPa", G_GPa)
      .set("G_sim_GPa", main.g_sim * 1e-9)
      .set("rel_error", main.rel_error)
      .set("kg", cal.kg)
      .set("kg_lattice", cal.kg_lattice)
      .set("kg_over_lattice", cal.kg / cal.kg_lattice)
      .set("thickness_m", p.thickness)
      .set("length_m", p.length)
      .set("gap_m", p.gap)
      .set("cell_x_m", main.cell_x)
      .set("cell_y_m", main.cell_y)
      .set("nx", main.nx)
      .set("ny", main.ny)
      .set("kd_N_per_m", main.kd)
      .set("kx_N_per_m", main.kx)
      .set("G_nominal_GPa", main.g_nominal * 1e-9)
      .set("rel_error_nominal", (main.g_nominal - G) / G)
      .set("G_rail_GPa", main.g_rail * 1e-9)
      .set("gamma_mid", main.gamma_mid)
      .set("tau_mid_MPa", main.tau_mid * 1e-6)
      .set("tau_nominal_MPa", main.tau_nominal * 1e-6)
      .set("rail_force_N", main.rail_force)
      .set("rail_displacement_mm", main.rail_displacement * 1e3)
      .set("converged", main.converged)
      .set("steps", main.steps)
      .set("simulated_time_s", main.time)
      .set("dt_s", main.dt)
      .set("damping_h", main.damping_h)
      .set("zeta_first_mode", p.zeta)
      .set("wall_time_s", wall_s);
  s.save(out / "summary.json");

  // ----- table
  std::printf("two-rail shear: t = %.1f mm, shear zone %.0f x %.0f mm, G = %.3f GPa\n",
              p.thickness * 1e3, p.length * 1e3, p.gap * 1e3, G * 1e-9);
  std::printf("lattice: %d x %d cells of %.2f x %.2f mm, kd %.4g N/m, kx %.4g N/m; dt %.3g s\n",
              main.nx, main.ny, main.cell_x * 1e3, main.cell_y * 1e3, main.kd, main.kx, main.dt);
  std::printf("\n  reading                         G [GPa]   rel. error\n");
  std::printf("  middle region tau / gamma     %9.5f   %+9.4f %%\n", main.g_sim * 1e-9,
              100 * main.rel_error);
  std::printf("  nominal F/(L t) / gamma_mid   %9.5f   %+9.4f %%   (end effect of the test)\n",
              main.g_nominal * 1e-9, 100 * (main.g_nominal - G) / G);
  std::printf("  nominal F/(L t) / (u/gap)     %9.5f   %+9.4f %%\n", main.g_rail * 1e-9,
              100 * (main.g_rail - G) / G);
  std::printf(
      "\n  main run: %s after %llu steps (%.4f s simulated); rail force %.3f kN at u = %.3f mm\n",
      main.converged ? "converged" : "NOT converged", static_cast<unsigned long long>(main.steps),
      main.time, main.rail_force * 1e-3, main.rail_displacement * 1e3);
  std::printf("  kg fitted  %.6e m (%.6f x lattice relation kg = t (a^2+b^2)/(2ab) = %.4e m)\n",
              cal.kg, cal.kg / cal.kg_lattice, cal.kg_lattice);
  std::printf(
      "\n  wrote %s/{summary.json, history.csv, stress_strain.csv, kg_fit.csv, *.svg} in %.2f s\n",
      out.string().c_str(), wall_s);
  return main.converged ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return edem_examples::guarded_main("two_rail_shear", argc, argv, run);
}
