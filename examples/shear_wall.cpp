// SPDX-License-Identifier: MIT
// Plywood-sheathed shear wall, tie-rod set-up (docs/method.md sections 6 and 7,
// docs/shear_wall.md).
//
// A 900 x 2500 mm (centre-line) timber frame, one 8.9 mm plywood panel nailed with CN50
// every 150 mm along its edges, C120 clamps (tension) and wood bearings (compression) at the
// four column ends, sill fixed, the top-left corner A held down by a tie-rod pinned to an
// anchor below it and pulled to the right through a loading rod whose far end is driven at
// 10 mm/s to 200 mm (specimens/shear_wall.hpp).
//
// Options (--help shows the defaults): --d3-mm, --h (particle damping), --bearing
// (embedment | table2), --bearing-e90-mpa, --tie-rod (rod | roller), --tie-rod-diameter-mm,
// --load-at (beam | column-top), --cell-mm, --spacing-mm, --nail-spacing-mm (the wall's
// discretisation: larger values give a quick, coarse wall), --max-disp-mm, --rate-mm-per-s
// (the drive), --vtk-every N (0: no snapshots), --checkpoint-every N and --resume (below),
// --out DIR. Each numeric option has its range (--help); refused before anything is
// written (exit code 2): a value out of range, a drive to --max-disp-mm in fewer than 1000
// steps, and an --h whose particle-damping drag, estimated from h, the particles' masses and
// stiffnesses and the drive rate (examples/support/edem_examples/wall_run.hpp), exceeds 10 % of the
// default wall's Pmax (11.5 kN; at the defaults the estimate is 0.153 kN, the run's steady
// drag 0.151 kN). Exit codes: 0, 2,
// 3 if the characteristic values are undefined (a drive too short to find them), 1 other
// errors.
//
// Writes to --out DIR (default results/shear_wall/):
//   curve.csv     time_s, displacement_mm, angle_rad, load_kN, drag_kN, left_foot_v_mm,
//                 right_foot_v_mm, rocking_rad, actual_angle_rad, tie_rod_kN
//                 (incremental, flushed; angle_rad is the apparent angle)
//   failures.csv  order, time_s, displacement_mm, kind (nail/joint), id, member, x_m, y_m
//   summary.json  characteristic values (docs/method.md 7) on the actual shear deformation
//                 angle (top level) and on the apparent one ("apparent_angle"), failures, run
//                 data, every parameter
//   curve.svg     load vs both shear angles, Pmax, Py, Pu and du marked on the actual one
//   failures.svg  wall outline, nails coloured and numbered by failure order
//   vtk/wall_*.vtp + wall.pvd  snapshots (particles, springs, broken flags)
//   checkpoint.edem  with --checkpoint-every N: the run's state every N steps (atomic)
//
// Restart: `--checkpoint-every N` saves the complete state (model, recorded curve, failures,
// snapshot bookkeeping, every option but --checkpoint-every) to DIR/checkpoint.edem every
// N steps, atomically. `--resume` (a flag; same --out and the same options, else it stops
// with an error naming the options that differ) loads it and continues: curve.csv,
// failures.csv and wall.pvd are rewritten up to the checkpoint and continued, so a run killed
// at any point and resumed gives the same files as an unbroken run (the model's state is
// restored bit for bit, io/checkpoint.hpp; ctest demo.resume.shear_wall checks it).
#include <edem_examples/example_main.hpp>
#include <edem_examples/wall_run.hpp>

#include <edem/io/atomic_file.hpp>
#include <edem/io/csv.hpp>
#include <edem/specimens/shear_wall.hpp>
#include <edem_examples/cli.hpp>
#include <edem_examples/json.hpp>
#include <edem_examples/svg.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using edem::specimens::shear_wall;
using edem::specimens::shear_wall_failure;
using edem::specimens::shear_wall_params;
using edem::specimens::shear_wall_sample;

void write_failures_svg(const shear_wall& w, const std::vector<shear_wall_failure>& failures,
                        const std::filesystem::path& file) {
  const auto& p = w.params();
  edem_examples::svg_canvas c(520.0, 1100.0);
  c.set_title("Shear wall: nail failure order (" + std::to_string(failures.size()) + " of " +
              std::to_string(w.nails().size() + w.joints().size()) + " fasteners)");
  const double W = p.width, H = p.height;
  const std::vector<double> ox{0, W, W, 0}, oy{0, 0, H, H};
  c.polygon(ox, oy, {.stroke = "#8b5a2b", .stroke_width = 6.0, .fill = "#f5f0e6"});
  // final shape of the frame members (true scale), dashed
  const auto& pt = w.model().particles();
  for (const auto* mem : {&w.sill(), &w.beam(), &w.left_column(), &w.right_column()}) {
    std::vector<double> mx, my;
    for (const auto i : mem->nodes) {
      mx.push_back(pt.position(i)[0]);
      my.push_back(pt.position(i)[1]);
    }
    c.polyline(mx, my, {.stroke = "#0072b2", .stroke_width = 2.0, .dashed = true});
  }
  std::vector<int> order(w.nails().size(), 0);
  for (const auto& f : failures)
    if (f.is_nail) order[f.id] = f.order;
  const double n = static_cast<double>(std::max<std::size_t>(failures.size(), 1));
  for (std::size_t k = 0; k < w.nails().size(); ++k) {
    const auto& q = w.nails()[k].position;
    if (order[k] == 0) {
      c.marker(q[0], q[1], 4.0, {.stroke = "#000000", .fill = "#ffffff"});
    } else {
      const double t = n > 1 ? (order[k] - 1) / (n - 1) : 0.0;
      c.marker(q[0], q[1], 7.0, {.stroke = "#000000", .fill = edem_examples::colour_map(t)});
      const bool side = q[1] > 1e-9 && q[1] < H - 1e-9;  // on a column: label beside it
      const double dx = side ? (q[0] < W / 2 ? -0.04 : 0.04) : 0.0;
      const double dy = side ? -0.012 : (q[1] < H / 2 ? -0.06 : 0.04);
      c.text(q[0] + dx, q[1] + dy, std::to_string(order[k]),
             {.size = 11.0,
              .anchor = side ? (q[0] < W / 2 ? "end" : "start") : "middle",
              .bold = true});
    }
  }
  for (const auto& f : failures)
    if (!f.is_nail)
      c.text(f.x, f.y + 0.05, "J" + std::to_string(f.order),
             {.size = 12.0, .colour = "#d55e00", .anchor = "middle", .bold = true});
  c.text(W / 2, -0.12, "white: intact nail; colour and number: failure order",
         {.size = 10.0, .anchor = "middle"});
  c.text(W / 2, -0.2, "(J: frame joint); dashed: final frame shape (true scale)",
         {.size = 10.0, .anchor = "middle"});
  if (failures.size() > 1) c.set_colour_bar("failure order", 1.0, n);
  c.save(file);
}

/// Everything of the run that is not in the model: restored on --resume.
struct run_record {
  std::vector<shear_wall_sample> samples;  // the curve
  std::vector<shear_wall_failure> failures;
  edem_examples::snapshot_state snapshots;
  /// The fields in the checkpoint, in order (edem_examples::record_writer / record_reader).
  template <class IO>
  void fields(IO& io) {
    io.samples(samples).failures(failures).snapshots(snapshots);
  }
};

int run(int argc, char** argv) {
  bool resume = false;
  shear_wall_params p;
  double d3_mm = p.nail_d3 * 1e3, cell_mm = p.cell * 1e3, spacing_mm = p.member_spacing * 1e3;
  double nail_mm = p.nail_spacing * 1e3, max_disp_mm = p.max_displacement * 1e3;
  double rate_mm = p.rate * 1e3;
  int vtk_every = 100000;
  int checkpoint_every = 0;
  std::string bearing = "embedment", tie_rod = "rod", load_at = "beam";
  double e90_mpa = p.bearing_e90 * 1e-6, rod_d_mm = p.tie_rod_diameter * 1e3;
  using edem_examples::cli;
  cli cli("shear_wall",
          "Plywood-sheathed shear wall (tie-rod set-up), monotonic loading:\n"
          "load vs displacement, failure sequence, characteristic values.",
          "results/shear_wall");
  cli.option("d3-mm", d3_mm, "CN50 nail fracture slip D3 [mm] (assumption, see params/paper.hpp)",
             cli::greater(0))
      .option(
          "h", p.damping_h, "particle viscous damping factor h [-]",
          cli::within(0, 1).because("h = 1 is critical damping of a particle on its own springs"))
      .option("bearing", bearing,
              "column-end bearing: from the timber, or Table 2's compression side",
              {"embedment", "table2"})
      .option("bearing-e90-mpa", e90_mpa, "E90 of sill and beam for the embedment bearing [MPa]",
              cli::greater(0))
      .option("tie-rod", tie_rod, "uplift restraint of A: pinned rod, or roller at fixed height",
              {"rod", "roller"})
      .option("tie-rod-diameter-mm", rod_d_mm, "steel tie-rod diameter [mm]", cli::greater(0))
      .option("load-at", load_at, "particle of the top-left corner that is loaded and held",
              {"beam", "column-top"})
      .option("cell-mm", cell_mm, "panel lattice cell size (largest side) [mm]", cli::greater(0))
      .option("spacing-mm", spacing_mm, "frame particle spacing (largest) [mm]", cli::greater(0))
      .option("nail-spacing-mm", nail_mm, "nail spacing along the panel edges (largest) [mm]",
              cli::greater(0))
      .option("max-disp-mm", max_disp_mm, "drive of the loading point [mm]", cli::greater(0))
      .option("rate-mm-per-s", rate_mm, "drive speed [mm/s]", cli::greater(0))
      .option("vtk-every", vtk_every, "VTK snapshot every N steps (0: none)", cli::at_least(0))
      .option("checkpoint-every", checkpoint_every,
              "save the run's state to OUT/checkpoint.edem every N steps (0: never)",
              cli::at_least(0))
      .flag("resume", resume, "continue the run in OUT from OUT/checkpoint.edem (same options)")
      .epilog(
          "Refused before the run (exit code 2): a drive reaching --max-disp-mm in fewer than "
          "1000\n"
          "steps (--rate-mm-per-s too high), and an --h whose particle-damping drag, estimated\n"
          "from h, the masses and stiffnesses and the drive rate, exceeds 10 % of the default\n"
          "wall's Pmax (11.5 kN); at the defaults it is 0.15 kN "
          "(examples/support/edem_examples/wall_run.hpp).\n");
  if (!cli.parse(argc, argv)) return 0;
  p.nail_d3 = d3_mm * 1e-3;
  p.cell = cell_mm * 1e-3;
  p.member_spacing = spacing_mm * 1e-3;
  p.nail_spacing = nail_mm * 1e-3;
  p.max_displacement = max_disp_mm * 1e-3;
  p.rate = rate_mm * 1e-3;
  p.bearing = bearing == "table2" ? edem::specimens::wall_bearing::table2
                                  : edem::specimens::wall_bearing::embedment;
  p.bearing_e90 = e90_mpa * 1e6;
  p.tie_rod = tie_rod == "roller" ? edem::specimens::wall_tie_rod::roller
                                  : edem::specimens::wall_tie_rod::rod;
  p.tie_rod_diameter = rod_d_mm * 1e-3;
  p.load_at_column_top = load_at == "column-top";

  const auto out = cli.out();
  edem_examples::run_settings settings;  // every option but --checkpoint-every
  settings.add("--d3-mm", d3_mm)
      .add("--h", p.damping_h)
      .add("--cell-mm", cell_mm)
      .add("--spacing-mm", spacing_mm)
      .add("--nail-spacing-mm", nail_mm)
      .add("--max-disp-mm", max_disp_mm)
      .add("--rate-mm-per-s", rate_mm)
      .add("--vtk-every", vtk_every)
      .add("--bearing", bearing)
      .add("--bearing-e90-mpa", e90_mpa)
      .add("--tie-rod", tie_rod)
      .add("--tie-rod-diameter-mm", rod_d_mm)
      .add("--load-at", load_at);
  const edem_examples::checkpointing ckpt(out, checkpoint_every, resume,
                                          "edem examples/shear_wall run record v3", settings);
  const auto clock0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();

  // everything is checked before OUT is created
  shear_wall wall(p);
  const std::uint64_t total = wall.total_steps();
  if (!ckpt.check_resume()) {
    std::printf("shear_wall: %s\n", ckpt.finished_message().c_str());
    return edem_examples::exit_ok;
  }
  edem_examples::require_enough_steps(rate_mm, total, wall.dt());
  edem_examples::require_small_drag(wall, p.damping_h, rate_mm);
  edem::io::ensure_directory(out);
  run_record rec;
  if (ckpt.resuming()) {
    ckpt.resume(wall.model(), rec);
    edem_examples::report_resume(ckpt.file(), wall.model(), rec.samples.size(), rec.failures.size(),
                                 rec.snapshots.times.size());
  }
  std::printf("shear wall: %.0f x %.0f mm (centre-lines), %zu particles, %zu nails, %zu joints\n",
              p.width * 1e3, p.height * 1e3, wall.particle_count(), wall.nails().size(),
              wall.joints().size());
  std::printf("dt %.3g s (stable limit %.3g s%s), %llu steps to %.0f mm at %.1f mm/s, h %.3g\n",
              wall.dt(), wall.stable_dt(), wall.dt_reduced() ? ", dt REDUCED to 0.9 x limit" : "",
              static_cast<unsigned long long>(total), p.max_displacement * 1e3, p.rate * 1e3,
              p.damping_h);

  // the files; a resumed run first writes them again up to the checkpoint
  edem::io::csv_writer curve_csv(
      out / "curve.csv",
      {"time_s", "displacement_mm", "angle_rad", "load_kN", "drag_kN", "left_foot_v_mm",
       "right_foot_v_mm", "rocking_rad", "actual_angle_rad", "tie_rod_kN"});
  const auto curve_row = [&](const shear_wall_sample& s) {
    curve_csv.row(s.time, s.displacement * 1e3, s.angle, s.load * 1e-3, s.drag * 1e-3,
                  s.left_foot_v * 1e3, s.right_foot_v * 1e3, s.rocking, s.actual_angle,
                  s.tie_rod_left * 1e-3);
  };
  for (const auto& s : rec.samples) curve_row(s);
  curve_csv.flush();
  edem_examples::failure_log fail_csv(out / "failures.csv",
                                      "order,time_s,displacement_mm,kind,id,member,x_m,y_m", false,
                                      rec.failures);
  edem_examples::vtk_series<shear_wall> vtk(out, vtk_every, rec.snapshots);

  edem_examples::progress progress(total, 10, wall.model().step_count(), clock0);
  auto on_sample = [&](const shear_wall& w, const shear_wall_sample& s) {
    rec.samples.push_back(s);
    curve_row(s);
    vtk.on_sample(w, s.step);
    if (progress.due(s.step)) {
      std::printf(
          "  %3.0f %%  t %6.2f s  A %7.2f mm  load %6.3f kN  drag %5.3f kN  failures %zu  (%.1f "
          "s, ETA %.1f s)\n",
          progress.percent(s.step), s.time, s.displacement * 1e3, s.load * 1e-3, s.drag * 1e-3,
          rec.failures.size(), progress.seconds(), progress.eta(s.step));
      std::fflush(stdout);
    }
  };
  auto on_failure = [&](const shear_wall&, const shear_wall_failure& f) { fail_csv.add(f); };
  const std::uint64_t start_step = wall.model().step_count();
  const std::uint64_t steps = ckpt.run(wall, on_sample, on_failure, curve_csv, rec);
  vtk.finish(wall);  // the final shape
  curve_csv.close();
  fail_csv.close();
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const auto& failures = rec.failures;
  const edem_examples::sample_columns recorded(rec.samples);
  const auto &d = recorded.displacement, &ang = recorded.angle, &P = recorded.load,
             &drag = recorded.drag;
  double max_drag = 0;
  for (const double v : drag) max_drag = std::max(max_drag, std::abs(v));

  // ----- summary: the characteristic values on the actual shear deformation angle (the
  // paper's evaluation) at the top level, the same set on the apparent angle beside them
  edem_examples::json_object s;
  s.set("test",
        "plywood-sheathed shear wall, tie-rod set-up, monotonic loading (docs/method.md 6.3)");
  const auto values = [&](edem_examples::json_object& o, const edem::characteristic_values& c) {
    o.set("Pmax_kN", c.Pmax * 1e-3)
        .set("d_Pmax_mm", c.d_Pmax * 1e3)
        .set("gamma_Pmax_rad", c.gamma_Pmax)
        .set("Py_kN", c.Py * 1e-3)
        .set("dy_mm", c.dy * 1e3)
        .set("gamma_y_rad", c.gamma_y)
        .set("K_kN_per_mm", c.K * 1e-6)
        .set("Pu_kN", c.Pu * 1e-3)
        .set("du_mm", c.du * 1e3)
        .set("gamma_u_rad", c.gamma_u)
        .set("du_from", std::string(edem::to_string(c.du_from)))
        .set("dv_mm", c.dv * 1e3)
        .set("mu", c.mu)
        .set("Ds", c.Ds);
    if (c.P_1_150)
      o.set("P1_150_kN", *c.P_1_150 * 1e-3);
    else
      o.set_null("P1_150_kN");
    if (c.P_1_120)
      o.set("P1_120_kN", *c.P_1_120 * 1e-3);
    else
      o.set_null("P1_120_kN");
    o.set("P0_kN", c.P0 * 1e-3)
        .set("P0_from", std::string(edem::to_string(c.P0_from)))
        .set("wall_ratio", c.wall_ratio)
        .set("cut_at_ultimate_angle", c.cut_at_ultimate_angle);
    // the construction of docs/method.md section 7.2, for plots (tools/plot_results.py)
    edem_examples::json_object k;
    k.set("d_01_mm", c.d_01 * 1e3)
        .set("P_01_kN", 0.1 * c.Pmax * 1e-3)
        .set("d_04_mm", c.d_04 * 1e3)
        .set("P_04_kN", 0.4 * c.Pmax * 1e-3)
        .set("d_09_mm", c.d_09 * 1e3)
        .set("P_09_kN", 0.9 * c.Pmax * 1e-3)
        .set("slope_I_kN_per_mm", c.slope_I * 1e-6)
        .set("slope_II_kN_per_mm", c.slope_II * 1e-6)
        .set("intercept_III_kN", c.intercept_III * 1e-3)
        .set("d_tangent_mm", c.d_tangent * 1e3)
        .set("d_I_III_mm", c.d_I_III * 1e3);
    o.set("construction", k);
  };
  using edem::specimens::shear_angle;
  const auto evaluate = [&](shear_angle on,
                            std::string& error) -> std::optional<edem::characteristic_values> {
    try {
      return edem::specimens::evaluate_on_angle(
          on == shear_angle::actual ? recorded.actual_angle : ang, P, p);
    } catch (const std::exception& e) {
      error = e.what();
      return std::nullopt;
    }
  };
  std::string error, error_apparent;
  const std::optional<edem::characteristic_values> cv = evaluate(shear_angle::actual, error);
  const std::optional<edem::characteristic_values> cv_apparent =
      evaluate(shear_angle::apparent, error_apparent);
  s.set("evaluated_on", edem::specimens::to_string(shear_angle::actual));
  if (cv)
    values(s, *cv);
  else
    s.set("error", "characteristic values could not be evaluated: " + error);
  {
    edem_examples::json_object a;
    a.set("evaluated_on", edem::specimens::to_string(shear_angle::apparent));
    if (cv_apparent)
      values(a, *cv_apparent);
    else
      a.set("error", "characteristic values could not be evaluated: " + error_apparent);
    s.set("apparent_angle", a);
  }
  // the same on load - drag: what the wall itself carries (particle damping acts on
  // absolute velocity, so the rod also pushes the drag sum C_i v_x,i): a diagnostic only
  try {
    std::vector<double> carried(P.size());
    for (std::size_t k = 0; k < P.size(); ++k) carried[k] = P[k] - drag[k];
    const auto c = edem::specimens::evaluate_on_angle(recorded.actual_angle, carried, p);
    edem_examples::json_object dc;
    dc.set("note",
           "characteristic values of (load - damping drag) on the actual angle: the wall without "
           "the drag")
        .set("Pmax_kN", c.Pmax * 1e-3)
        .set("Py_kN", c.Py * 1e-3)
        .set("Pu_kN", c.Pu * 1e-3)
        .set("Ds", c.Ds);
    if (c.P_1_150) dc.set("P1_150_kN", *c.P_1_150 * 1e-3);
    s.set("drag_corrected", dc);
  } catch (const std::exception& e) {
    s.set("drag_corrected_error", std::string(e.what()));
  }
  {
    double rock_peak = 0, lift = 0, sink = 0, rod = 0;
    std::size_t at_peak = 0;
    for (std::size_t k = 0; k < rec.samples.size(); ++k) {
      const auto& q = rec.samples[k];
      if (q.load > rec.samples[at_peak].load) at_peak = k;
      lift = std::max(lift, q.left_foot_v);
      sink = std::min(sink, q.right_foot_v);
      rod = std::max(rod, q.tie_rod_left);
    }
    if (!rec.samples.empty()) rock_peak = rec.samples[at_peak].rocking;
    edem_examples::json_object r;
    r.set("rocking_at_Pmax_rad", rock_peak)
        .set("rocking_over_apparent_angle_at_Pmax",
             rec.samples.empty() || rec.samples[at_peak].angle == 0.0
                 ? 0.0
                 : rock_peak / rec.samples[at_peak].angle)
        .set("max_left_foot_lift_mm", lift * 1e3)
        .set("max_right_foot_sink_mm", -sink * 1e3)
        .set("max_tie_rod_kN", rod * 1e-3);
    s.set("rocking", r);
  }
  s.set("n_failures", failures.size());
  if (!failures.empty()) {
    const auto& f = failures.front();
    edem_examples::json_object ff;
    ff.set("kind", f.kind())
        .set("id", f.id)
        .set("x_m", f.x)
        .set("y_m", f.y)
        .set("time_s", f.time)
        .set("displacement_mm", f.displacement * 1e3)
        .set("load_kN", f.load * 1e-3);
    s.set("first_failure", ff);
  } else {
    s.set_null("first_failure");
  }
  std::vector<edem_examples::json_object> fl;
  for (const auto& f : failures) {
    edem_examples::json_object o;
    o.set("order", f.order)
        .set("kind", f.kind())
        .set("id", f.id)
        .set("x_m", f.x)
        .set("y_m", f.y)
        .set("time_s", f.time)
        .set("displacement_mm", f.displacement * 1e3)
        .set("load_kN", f.load * 1e-3);
    fl.push_back(o);
  }
  s.set("failures", fl);
  s.set("steps", wall.model().step_count())
      .set("steps_this_run", steps)
      .set("resumed_from_step", start_step)
      .set("elapsed_s", elapsed)
      .set("cpu_s", cpu)
      .set("dt_s", wall.dt())
      .set("stable_dt_s", wall.stable_dt())
      .set("dt_reduced", wall.dt_reduced())
      .set("particles", wall.particle_count())
      .set("nails", wall.nails().size())
      .set("panel_cells_x", wall.panel().nx())
      .set("panel_cells_y", wall.panel().ny())
      .set("max_damping_drag_kN", max_drag * 1e-3)
      .set("final_load_kN", P.empty() ? 0.0 : P.back() * 1e-3)
      .set("final_displacement_mm", d.empty() ? 0.0 : d.back() * 1e3);
  edem_examples::json_object par;
  par.set("width_m", p.width)
      .set("height_m", p.height)
      .set("dimensions", "centre-lines")
      .set("member_width_m", p.member_width)
      .set("member_depth_m", p.member_depth)
      .set("moe_Pa", p.moe)
      .set("timber_density_kg_m3", p.timber_density)
      .set("member_spacing_m", p.member_spacing)
      .set("panel_thickness_m", p.panel_thickness)
      .set("panel_shear_modulus_Pa", p.panel_shear_modulus)
      .set("panel_density_kg_m3", p.panel_density)
      .set("cell_m", p.cell)
      .set("nail_spacing_m", p.nail_spacing)
      .set("nail", "CN50 (Table 1)")
      .set("nail_d3_m", p.nail_d3)
      .set("joint",
           "C120 (Table 2): tension side (tension only) + linear shear; compression by the bearing")
      .set("joint_shear_stiffness_N_per_m", p.joint_shear_stiffness)
      .set("bearing", edem::specimens::to_string(p.bearing))
      .set("bearing_stiffness_N_per_m", edem::bearing::initial_stiffness(wall.bearing_parameters()))
      .set("bearing_elastic_limit_N", wall.bearing_parameters().p1)
      .set("bearing_e90_Pa", p.bearing_e90)
      .set("bearing_fc90_Pa", p.bearing_fc90)
      .set("bearing_kc90", p.bearing_kc90)
      .set("bearing_post_yield_ratio", p.bearing_post_yield_ratio)
      .set("table2_bearing_beyond_d5", p.embedment_extend ? "extend" : "hold")
      .set("tie_rod", edem::specimens::to_string(p.tie_rod))
      .set("tie_rod_diameter_m", p.tie_rod_diameter)
      .set("tie_rod_modulus_Pa", p.tie_rod_modulus)
      .set("tie_rod_stiffness_N_per_m", wall.tie_rod_stiffness())
      .set("tie_rod_anchor_y_m", p.tie_rod_anchor_y)
      .set("load_at", p.load_at_column_top ? "column-top" : "beam")
      .set("rod_stiffness_N_per_m", p.rod_stiffness)
      .set("rod_length_m", p.rod_length)
      .set("rod_point_mass_kg", p.rod_point_mass)
      .set("rate_m_per_s", p.rate)
      .set("max_displacement_m", p.max_displacement)
      .set("dt_requested_s", p.dt)
      .set("damping", "particle_viscous")
      .set("damping_h", p.damping_h)
      .set("record_interval_m", p.record_interval)
      .set("vtk_every_steps", vtk_every);
  s.set("parameters", par);
  s.save(out / "summary.json");

  // ----- plots
  {
    std::vector<double> P_kN;
    for (const double v : P) P_kN.push_back(v * 1e-3);
    edem_examples::svg_plot plot("Shear wall: load vs shear deformation angle",
                                 "shear deformation angle [rad]", "load [kN]");
    plot.add_series("actual angle (rocking removed)", recorded.actual_angle, P_kN,
                    {.colour = "#0072b2"});
    plot.add_series("apparent angle", ang, P_kN, {.colour = "#999999", .dashed = true});
    if (cv) {
      const auto& c = *cv;
      const double H = p.height;
      plot.annotate(c.gamma_Pmax, c.Pmax * 1e-3, "Pmax", "#d55e00");
      plot.annotate(c.gamma_y, c.Py * 1e-3, "Py", "#009e73");
      const std::vector<double> bx{0.0, c.dv / H, c.du / H}, by{0.0, c.Pu * 1e-3, c.Pu * 1e-3};
      plot.add_series("equal-area bilinear (Pu)", bx, by, {.colour = "#cc79a7", .dashed = true});
      plot.annotate(c.gamma_v, c.Pu * 1e-3, "Pu", "#cc79a7");
      plot.add_vline(c.gamma_u, "du", "#666666");
    }
    for (const auto& f : failures) plot.annotate(f.actual_angle, f.load * 1e-3, "", "#e69f00");
    plot.set_legend(edem_examples::legend_position::bottom_right);
    plot.save(out / "curve.svg");
  }
  write_failures_svg(wall, failures, out / "failures.svg");

  // ----- table
  std::printf("\n  %llu steps, %.2f s wall, %.2f s CPU; %zu failures; max damping drag %.3f kN\n",
              static_cast<unsigned long long>(steps), elapsed, cpu, failures.size(),
              max_drag * 1e-3);
  if (!failures.empty())
    std::printf("  first failure: %s %zu at (%.3f, %.3f) m, A at %.2f mm, load %.3f kN\n",
                failures.front().kind(), failures.front().id, failures.front().x,
                failures.front().y, failures.front().displacement * 1e3,
                failures.front().load * 1e-3);
  if (cv && cv_apparent) {
    const auto& c = *cv;
    const auto& a = *cv_apparent;
    std::printf("\n  characteristic values (docs/method.md 7)   actual angle   apparent angle\n");
    std::printf("  Pmax [kN]                               %8.3f        %8.3f\n", c.Pmax * 1e-3,
                a.Pmax * 1e-3);
    std::printf("  gamma at Pmax [rad]                     %8.4f        %8.4f\n", c.gamma_Pmax,
                a.gamma_Pmax);
    std::printf("  Py [kN]                                 %8.3f        %8.3f\n", c.Py * 1e-3,
                a.Py * 1e-3);
    std::printf("  Pu [kN]                                 %8.3f        %8.3f\n", c.Pu * 1e-3,
                a.Pu * 1e-3);
    std::printf("  mu / Ds                           %6.3f / %.3f  %6.3f / %.3f\n", c.mu, c.Ds,
                a.mu, a.Ds);
    if (c.P_1_150 && a.P_1_150)
      std::printf("  P1/150 [kN]                             %8.3f        %8.3f\n",
                  *c.P_1_150 * 1e-3, *a.P_1_150 * 1e-3);
    if (c.P_1_120 && a.P_1_120)
      std::printf("  P1/120 [kN]                             %8.3f        %8.3f\n",
                  *c.P_1_120 * 1e-3, *a.P_1_120 * 1e-3);
    std::printf("  P0 [kN] / wall ratio              %6.3f / %.3f  %6.3f / %.3f  (P0 from %s)\n",
                c.P0 * 1e-3, c.wall_ratio, a.P0 * 1e-3, a.wall_ratio,
                std::string(edem::to_string(c.P0_from)).c_str());
  } else {
    std::fprintf(stderr, "shear_wall: characteristic values could not be evaluated: %s\n",
                 (cv ? error_apparent : error).c_str());
  }
  std::printf("\n  wrote %s/{summary.json, curve.csv, failures.csv, curve.svg, failures.svg%s}\n",
              out.string().c_str(), vtk ? ", wall.pvd, vtk/" : "");
  ckpt.mark_finished(wall.model());
  return cv && cv_apparent ? edem_examples::exit_ok : edem_examples::exit_undefined;
}

}  // namespace

int main(int argc, char** argv) {
  return edem_examples::guarded_main("shear_wall", argc, argv, run);
}
