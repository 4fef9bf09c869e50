// SPDX-License-Identifier: MIT
// The plywood-sheathed shear wall of examples/shear_wall.cpp under the Japanese reversed
// cyclic protocol (loading/protocol.hpp): three cycles at 1/450, 1/300, 1/200, 1/150, 1/100,
// 1/75, 1/50 rad, then a push to 1/15 rad, the loading point driven at a constant speed.
//
// Set-up changes against the monotonic test (specimens/shear_wall.hpp): a tie-rod on both
// top corners (pushing to the left lifts the right column), and by default the CN50 nails with
// the pinched slip hysteresis (trilinear_with<slip_pinching>, laws/hysteresis.hpp) on the
// paper's trilinear envelope, so each loop dissipates energy (`--hysteresis 0`: the paper's
// nonlinear elastic trilinear, which dissipates only by damping and fracture).
//
// Rate: 10 mm/s by default, the monotonic test's (docs/method.md); the whole protocol is ~2.0 m of
// drive, ~198 s simulated, ~2e7 steps: a few minutes. `--rate-mm-per-s 50` is 5 times
// faster; the dynamics stay quasi-static (the wall's sway period is ~0.03 s against a
// 0.5 s quarter cycle at the smallest amplitude), but the particle-damping drag (absolute
// velocity, see shear_wall.hpp) grows with the rate: `drag_kN` in curve.csv shows it, and
// the energies are split into damping and hysteretic parts. `--amplitudes N` keeps only the first N
// amplitude steps for a short run.
//
// Options (--help shows the defaults): the protocol --rate-mm-per-s, --amplitudes N (1..7),
// --cycles N (per amplitude), --final-angle-inv N (push to 1/N rad, 0: none); the wall
// --hysteresis 1|0, --h (particle damping), --d3-mm, --cell-mm, --spacing-mm,
// --nail-spacing-mm (larger values: a quick, coarse wall); --record-mm (drive between curve
// samples); --checkpoint-every N and --resume (below); --out DIR. Each numeric option has its
// range (--help); refused before anything is written (exit code 2): a value out of range, a
// protocol reaching its largest amplitude in fewer than 1000 steps, and an --h whose
// particle-damping drag, estimated from h, the particles' masses and stiffnesses and the
// drive rate (examples/support/edem_examples/wall_run.hpp), exceeds 10 % of the default wall's Pmax
// (11.5 kN). Exit codes: 0; 2; 3 when neither side has characteristic values on the actual
// angle (a run too short to find them); 1 other errors.
//
// Writes to --out DIR (default results/cyclic_wall/):
//   curve.csv      time_s, drive_mm, displacement_mm, angle_rad, load_kN, drag_kN,
//                  rocking_rad, actual_angle_rad
//   cycles.csv     cycle, step, repetition, amplitude_mm, angle_rad, t_begin_s, t_end_s,
//                  energy_J (loop area: integral of load dA over the cycle, the energy the
//                  loading rod put in), energy_damping_J (integral of sum C_i |v_i|^2 dt,
//                  what the particle dashpots took, trapezoidal over the samples),
//                  energy_hysteretic_J (the difference: nails, joints, fracture),
//                  peak_load_pos_kN, peak_load_neg_kN  (the push is the last row)
//   failures.csv   order, time_s, displacement_mm, load_kN, kind, id, member, x_m, y_m
//   envelope.csv   side (+1/-1), displacement_mm, load_kN: the first-cycle envelopes of the
//                  top displacement, signed
//   summary.json   characteristic values of each side (negative side as positive numbers) on
//                  the actual shear deformation angle, and under "apparent_angle" on the
//                  apparent one,
//                  failure sequence, energies, run data and parameters
//   hysteresis.svg load vs shear angle with both envelopes
//   checkpoint.edem  with --checkpoint-every N: the run's state every N steps (atomic)
//
// Restart: `--checkpoint-every N` saves the complete state (model, recorded samples and
// dashpot power, failures, every option but --checkpoint-every) to DIR/checkpoint.edem every
// N steps, atomically; the protocol's position is the model's time, and cycles, energies and
// envelopes are evaluated from the samples at the end. `--resume` (a flag; same --out and
// the same options, else it stops with an error naming the options that differ) loads it and
// continues: curve.csv and failures.csv are rewritten up to the checkpoint and continued, so
// a run killed at any point and resumed gives the same files as an unbroken run (ctest
// demo.resume.cyclic_wall checks it).
#include <edem_examples/example_main.hpp>
#include <edem_examples/wall_run.hpp>

#include <edem/analysis/cyclic_envelope.hpp>
#include <edem/io/atomic_file.hpp>
#include <edem/io/csv.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/loading/protocol.hpp>
#include <edem/specimens/shear_wall.hpp>
#include <edem_examples/cli.hpp>
#include <edem_examples/json.hpp>
#include <edem_examples/svg.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using edem::specimens::shear_wall_failure;
using edem::specimens::shear_wall_params;
using edem::specimens::shear_wall_sample;

edem_examples::json_object cv_json(const edem::characteristic_values& c) {
  edem_examples::json_object s;
  s.set("Pmax_kN", c.Pmax * 1e-3)
      .set("d_Pmax_mm", c.d_Pmax * 1e3)
      .set("Py_kN", c.Py * 1e-3)
      .set("dy_mm", c.dy * 1e3)
      .set("K_kN_per_mm", c.K * 1e-6)
      .set("Pu_kN", c.Pu * 1e-3)
      .set("du_mm", c.du * 1e3)
      .set("du_from", std::string(edem::to_string(c.du_from)))
      .set("dv_mm", c.dv * 1e3)
      .set("mu", c.mu)
      .set("Ds", c.Ds);
  if (c.P_1_150)
    s.set("P1_150_kN", *c.P_1_150 * 1e-3);
  else
    s.set_null("P1_150_kN");
  if (c.P_1_120)
    s.set("P1_120_kN", *c.P_1_120 * 1e-3);
  else
    s.set_null("P1_120_kN");
  s.set("P0_kN", c.P0 * 1e-3)
      .set("P0_from", std::string(edem::to_string(c.P0_from)))
      .set("wall_ratio", c.wall_ratio);
  return s;
}

struct options {
  shear_wall_params p;
  edem::loading::protocol protocol;
  bool hysteresis = true;
  edem_examples::run_settings settings;  // the options that define the run (--resume checks them)
  int checkpoint_every = 0;
  bool resume = false;
};

/// Everything of the run that is not in the model: restored on --resume. (The protocol's
/// position is the model's time; envelopes and energies are evaluated from the samples.)
struct run_record {
  std::vector<shear_wall_sample> samples;  // the curve
  std::vector<double> dpow;                // W, power of the particle dashpots at each sample
  std::vector<shear_wall_failure> failures;
  /// The fields in the checkpoint, in order (edem_examples::record_writer / record_reader).
  template <class IO>
  void fields(IO& io) {
    io.samples(samples).columns({&dpow}).failures(failures);
  }
};

template <class Wall>
int run_wall(const options& o, const std::filesystem::path& out) {
  const auto& p = o.p;
  const edem::loading::cyclic_history history(o.protocol);
  const auto clock0 = std::chrono::steady_clock::now();
  const edem_examples::checkpointing ckpt(out, o.checkpoint_every, o.resume,
                                          "edem examples/cyclic_wall run record v2", o.settings);
  // everything is checked before OUT is created
  Wall wall(p);
  const std::uint64_t total = wall.total_steps();
  if (!ckpt.check_resume()) {
    std::printf("cyclic_wall: %s\n", ckpt.finished_message().c_str());
    return edem_examples::exit_ok;
  }
  {
    // the steps to the largest amplitude of the protocol at the drive speed
    double peak = 0;
    for (const auto& st : o.protocol.steps) peak = std::max(peak, st.amplitude);
    peak = std::max(peak, o.protocol.final_push);
    edem_examples::require_enough_steps(
        p.rate * 1e3, static_cast<std::uint64_t>(peak / p.rate / wall.dt()), wall.dt());
  }
  edem_examples::require_small_drag(wall, p.damping_h, p.rate * 1e3);
  edem::io::ensure_directory(out);
  run_record rec;
  if (ckpt.resuming()) {
    ckpt.resume(wall.model(), rec);
    edem_examples::report_resume(ckpt.file(), wall.model(), rec.samples.size(), rec.failures.size(),
                                 0);
  }
  std::fprintf(stderr,
               "cyclic wall: %zu particles, %zu nails (%s), protocol %s: %zu cycles + push, "
               "%.0f mm of drive at %.1f mm/s = %.1f s, dt %.3g s, %llu steps\n",
               wall.particle_count(), wall.nails().size(),
               o.hysteresis ? "slip_pinching hysteresis" : "trilinear, no hysteresis",
               o.protocol.name.c_str(),
               history.cycles().size() - (o.protocol.final_push > 0 ? 1 : 0),
               history.duration() * p.rate * 1e3, p.rate * 1e3, history.duration(), wall.dt(),
               static_cast<unsigned long long>(total));

  // the files; a resumed run first writes them again up to the checkpoint
  edem::io::csv_writer curve(out / "curve.csv",
                             {"time_s", "drive_mm", "displacement_mm", "angle_rad", "load_kN",
                              "drag_kN", "rocking_rad", "actual_angle_rad"});
  const auto curve_row = [&](const shear_wall_sample& s) {
    curve.row(s.time, s.drive * 1e3, s.displacement * 1e3, s.angle, s.load * 1e-3, s.drag * 1e-3,
              s.rocking, s.actual_angle);
  };
  for (const auto& s : rec.samples) curve_row(s);
  curve.flush();
  edem_examples::failure_log fail_csv(out / "failures.csv",
                                      "order,time_s,displacement_mm,load_kN,kind,id,member,x_m,y_m",
                                      true, rec.failures);
  edem_examples::progress progress(total, 20, wall.model().step_count(), clock0);
  auto on_sample = [&](const Wall& w, const shear_wall_sample& s) {
    rec.samples.push_back(s);
    {  // power of the particle dashpots, sum C_i |v_i|^2 [W] (the driven loading point excluded)
      const auto& pt = w.model().particles();
      double pw = 0;
      for (edem::index_t i = 0; i < pt.size(); ++i)
        if (i != w.loading_point())
          pw += pt.damping[static_cast<std::size_t>(i)] * pt.velocity(i).squaredNorm();
      rec.dpow.push_back(pw);
    }
    curve_row(s);
    if (progress.due(s.step))
      std::fprintf(stderr,
                   "  %3.0f %%  t %7.2f s  A %8.2f mm  load %7.3f kN  failures %zu  (%.1f s, ETA "
                   "%.1f s)\n",
                   progress.percent(s.step), s.time, s.displacement * 1e3, s.load * 1e-3,
                   rec.failures.size(), progress.seconds(), progress.eta(s.step));
  };
  auto on_failure = [&](const Wall&, const shear_wall_failure& f) { fail_csv.add(f); };
  const std::uint64_t start_step = wall.model().step_count();
  const std::uint64_t steps = ckpt.run(wall, on_sample, on_failure, curve, rec);
  curve.close();
  fail_csv.close();
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();

  const auto& failures = rec.failures;
  const auto& dpow = rec.dpow;
  const edem_examples::sample_columns recorded(rec.samples);
  const auto &t = recorded.time, &d = recorded.displacement, &ang = recorded.angle,
             &P = recorded.load, &drag = recorded.drag;

  // ----- cycles and energies
  const auto W = edem::cumulative_work(d, P);
  const auto Wd = edem::cumulative_work(t, dpow);  // integral of power dt
  edem::io::csv_writer cyc(out / "cycles.csv",
                           {"cycle", "step", "repetition", "amplitude_mm", "angle_rad", "t_begin_s",
                            "t_end_s", "energy_J", "energy_damping_J", "energy_hysteretic_J",
                            "peak_load_pos_kN", "peak_load_neg_kN"});
  std::vector<double> cyc_index, cyc_energy, cyc_hyst;
  double total_energy = 0, total_hyst = 0;
  for (std::size_t c = 0; c < history.cycles().size(); ++c) {
    const auto& ci = history.cycles()[c];
    const double e = edem::work_between(t, W, ci.t_begin, ci.t_end);
    const double ed = edem::work_between(t, Wd, ci.t_begin, ci.t_end);
    double pmax = 0, pmin = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= ci.t_begin && t[k] <= ci.t_end) {
        pmax = std::max(pmax, P[k]);
        pmin = std::min(pmin, P[k]);
      }
    cyc.row(static_cast<double>(c + 1), static_cast<double>(ci.step),
            static_cast<double>(ci.repetition), ci.amplitude * 1e3, ci.amplitude / p.height,
            ci.t_begin, ci.t_end, e, ed, e - ed, pmax * 1e-3, pmin * 1e-3);
    if (!ci.push) {
      cyc_index.push_back(static_cast<double>(c + 1));
      cyc_energy.push_back(e);
      cyc_hyst.push_back(e - ed);
      total_energy += e;
      total_hyst += e - ed;
    }
  }
  cyc.close();

  // ----- envelopes and characteristic values of each side
  edem::wall_evaluation_options eo;
  eo.height = p.height;
  eo.length = p.width;
  // on the actual shear deformation angle (rocking removed, the paper's evaluation) and, for
  // comparison, on the apparent one; the displacement-type values are angle x height
  std::vector<double> d_actual(recorded.actual_angle.size());
  for (std::size_t k = 0; k < d_actual.size(); ++k)
    d_actual[k] = recorded.actual_angle[k] * p.height;
  const auto cv = edem::evaluate_cyclic_wall(d_actual, P, eo);
  const auto cv_apparent = edem::evaluate_cyclic_wall(d, P, eo);
  {
    std::vector<std::vector<double>> cols(3);  // column-major, as write_csv_atomic wants
    const auto add = [&](const edem::curve& c, double sign) {
      for (std::size_t k = 0; k < c.displacement.size(); ++k) {
        cols[0].push_back(sign);
        cols[1].push_back(sign * c.displacement[k] * 1e3);
        cols[2].push_back(sign * c.load[k] * 1e-3);
      }
    };
    add(cv.envelope.positive, 1.0);
    add(cv.envelope.negative, -1.0);
    edem::io::write_csv_atomic(out / "envelope.csv", {"side", "displacement_mm", "load_kN"}, cols);
  }

  edem_examples::json_object s;
  s.set("test",
        "plywood-sheathed shear wall, reversed cyclic loading (Japanese protocol), "
        "tie-rods on both columns");
  s.set("nail_law", o.hysteresis ? "trilinear envelope + slip_pinching hysteresis (CN50)"
                                 : "trilinear (nonlinear elastic envelope, CN50)");
  const auto sides = [&](edem_examples::json_object& o,
                         const edem::cyclic_characteristic_values& c) {
    if (c.positive)
      o.set("positive", cv_json(*c.positive));
    else
      o.set("positive_error", c.positive_error);
    if (c.negative)
      o.set("negative", cv_json(*c.negative));
    else
      o.set("negative_error", c.negative_error);
  };
  s.set("evaluated_on", edem::specimens::to_string(edem::specimens::shear_angle::actual));
  sides(s, cv);
  {
    edem_examples::json_object a;
    a.set("evaluated_on", edem::specimens::to_string(edem::specimens::shear_angle::apparent));
    sides(a, cv_apparent);
    s.set("apparent_angle", a);
  }
  s.set("negative_note", "negative side evaluated mirrored: values are magnitudes");
  s.set("first_cycles_positive", cv.envelope.first_cycles_positive)
      .set("first_cycles_negative", cv.envelope.first_cycles_negative);
  s.set("energy_cycles_J", cyc_energy)
      .set("energy_total_cycles_J", total_energy)
      .set("energy_hysteretic_cycles_J", cyc_hyst)
      .set("energy_hysteretic_total_J", total_hyst);
  std::vector<edem_examples::json_object> fl;
  for (const auto& f : failures) {
    edem_examples::json_object j;
    j.set("order", f.order)
        .set("kind", f.kind())
        .set("id", f.id)
        .set("x_m", f.x)
        .set("y_m", f.y)
        .set("time_s", f.time)
        .set("displacement_mm", f.displacement * 1e3)
        .set("load_kN", f.load * 1e-3);
    fl.push_back(j);
  }
  s.set("n_failures", failures.size()).set("failures", fl);
  std::vector<double> amps;
  std::vector<double> cycles;
  for (const auto& st : o.protocol.steps) {
    amps.push_back(st.amplitude);
    cycles.push_back(st.cycles);
  }
  edem_examples::json_object pr;
  pr.set("name", o.protocol.name)
      .set("amplitudes_m", amps)
      .set("cycles", cycles)
      .set("rate_m_per_s", o.protocol.rate)
      .set("final_push_m", o.protocol.final_push)
      .set("duration_s", history.duration())
      .set("source",
           "three cycles at 1/450..1/50 rad, push to 1/15 rad (HOWTEC/JHPA reversed cyclic test)");
  s.set("protocol", pr);
  double max_drag = 0;
  for (const double v : drag) max_drag = std::max(max_drag, std::abs(v));
  s.set("steps", wall.model().step_count())
      .set("steps_this_run", steps)
      .set("resumed_from_step", start_step)
      .set("elapsed_s", elapsed)
      .set("dt_s", wall.dt())
      .set("stable_dt_s", wall.stable_dt())
      .set("particles", wall.particle_count())
      .set("nails", wall.nails().size())
      .set("max_damping_drag_kN", max_drag * 1e-3)
      .set("samples", t.size());
  edem_examples::json_object par;
  par.set("width_m", p.width)
      .set("height_m", p.height)
      .set("cell_m", p.cell)
      .set("member_spacing_m", p.member_spacing)
      .set("nail_spacing_m", p.nail_spacing)
      .set("nail_d3_m", p.nail_d3)
      .set("damping_h", p.damping_h)
      .set("rate_m_per_s", p.rate)
      .set("record_interval_m", p.record_interval)
      .set("rod_stiffness_N_per_m", p.rod_stiffness);
  s.set("parameters", par);
  s.save(out / "summary.json");

  // ----- plot
  {
    std::vector<double> P_kN;
    for (const double v : P) P_kN.push_back(v * 1e-3);
    edem_examples::svg_plot plot("Shear wall, reversed cyclic loading (Japanese protocol)",
                                 "shear deformation angle [rad]", "load [kN]");
    plot.add_series("simulation", ang, P_kN, {.colour = "#0072b2", .line_width = 1.0});
    std::vector<double> ex, ey;
    for (std::size_t k = 0; k < cv.envelope.positive.displacement.size(); ++k) {
      ex.push_back(cv.envelope.positive.displacement[k] / p.height);
      ey.push_back(cv.envelope.positive.load[k] * 1e-3);
    }
    plot.add_series("first-cycle envelope (+)", ex, ey, {.colour = "#d55e00", .line_width = 2.5});
    ex.clear();
    ey.clear();
    for (std::size_t k = 0; k < cv.envelope.negative.displacement.size(); ++k) {
      ex.push_back(-cv.envelope.negative.displacement[k] / p.height);
      ey.push_back(-cv.envelope.negative.load[k] * 1e-3);
    }
    plot.add_series("first-cycle envelope (-)", ex, ey, {.colour = "#009e73", .line_width = 2.5});
    if (cv.positive)
      plot.annotate(cv.positive->gamma_Pmax, cv.positive->Pmax * 1e-3, "Pmax+", "#d55e00");
    if (cv.negative)
      plot.annotate(-cv.negative->gamma_Pmax, -cv.negative->Pmax * 1e-3, "Pmax-", "#009e73");
    for (const auto& f : failures)
      plot.annotate(f.displacement / p.height, f.load * 1e-3, "", "#e69f00");
    plot.set_legend(edem_examples::legend_position::bottom_right);
    plot.save(out / "hysteresis.svg");
  }

  std::printf(
      "cyclic wall: %llu steps, %.1f s wall-clock; %zu failures; %zu cycles: input %.1f J, "
      "of which hysteretic %.1f J (the rest particle damping)\n",
      static_cast<unsigned long long>(steps), elapsed, failures.size(), cyc_energy.size(),
      total_energy, total_hyst);
  const auto show = [&](const char* side, const std::optional<edem::characteristic_values>& c,
                        const std::string& err) {
    if (c)
      std::printf(
          "  %s side: Pmax %.3f kN at %.1f mm, Py %.3f kN, Pu %.3f kN, mu %.2f, Ds %.3f, P0 %.3f "
          "kN\n",
          side, c->Pmax * 1e-3, c->d_Pmax * 1e3, c->Py * 1e-3, c->Pu * 1e-3, c->mu, c->Ds,
          c->P0 * 1e-3);
    else
      std::printf("  %s side: not evaluated: %s\n", side, err.c_str());
  };
  std::printf("  on the actual shear deformation angle:\n");
  show("positive", cv.positive, cv.positive_error);
  show("negative", cv.negative, cv.negative_error);
  std::printf("  on the apparent angle:\n");
  show("positive", cv_apparent.positive, cv_apparent.positive_error);
  show("negative", cv_apparent.negative, cv_apparent.negative_error);
  std::printf(
      "  wrote %s/{curve.csv, cycles.csv, failures.csv, envelope.csv, summary.json, "
      "hysteresis.svg}\n",
      out.string().c_str());
  ckpt.mark_finished(wall.model());
  // exit code 3: neither side has characteristic values on the actual angle (too short a run)
  return cv.positive || cv.negative ? edem_examples::exit_ok : edem_examples::exit_undefined;
}

int run(int argc, char** argv) {
  bool resume = false;
  shear_wall_params p;
  double d3_mm = p.nail_d3 * 1e3, cell_mm = p.cell * 1e3, spacing_mm = p.member_spacing * 1e3;
  double nail_mm = p.nail_spacing * 1e3, rate_mm = p.rate * 1e3,
         record_mm = p.record_interval * 1e3;
  double final_inv = 15;
  int amplitudes = 7, cycles = 3, hysteresis = 1, checkpoint_every = 0;
  using edem_examples::cli;
  cli cli("cyclic_wall",
          "Plywood-sheathed shear wall under the Japanese reversed cyclic protocol:\n"
          "hysteresis curve, first-cycle envelopes and characteristic values of\n"
          "each side, energy per cycle, failure sequence.",
          "results/cyclic_wall");
  cli.option("rate-mm-per-s", rate_mm, "drive speed of the loading point [mm/s]", cli::greater(0))
      .option("amplitudes", amplitudes, "number of amplitude steps kept, 1..7 (1/450 .. 1/50 rad)",
              cli::within(1, 7))
      .option("cycles", cycles, "cycles per amplitude (0: the push only)", cli::at_least(0))
      .option("final-angle-inv", final_inv, "final push to 1/N rad (0: no push)", cli::at_least(0))
      .option("hysteresis", hysteresis, "1: slip_pinching nails, 0: trilinear (no hysteresis)",
              cli::within(0, 1))
      .option(
          "h", p.damping_h, "particle viscous damping factor h [-]",
          cli::within(0, 1).because("h = 1 is critical damping of a particle on its own springs"))
      .option("d3-mm", d3_mm, "CN50 nail fracture slip D3 [mm]", cli::greater(0))
      .option("cell-mm", cell_mm, "panel lattice cell size (largest side) [mm]", cli::greater(0))
      .option("spacing-mm", spacing_mm, "frame particle spacing (largest) [mm]", cli::greater(0))
      .option("nail-spacing-mm", nail_mm, "nail spacing along the panel edges (largest) [mm]",
              cli::greater(0))
      .option("record-mm", record_mm, "drive between curve samples [mm]", cli::greater(0))
      .option("checkpoint-every", checkpoint_every,
              "save the run's state to OUT/checkpoint.edem every N steps (0: never)",
              cli::at_least(0))
      .flag("resume", resume, "continue the run in OUT from OUT/checkpoint.edem (same options)")
      .epilog(
          "Refused before the run (exit code 2): --final-angle-inv between 0 and 1, a protocol "
          "whose\n"
          "largest amplitude is reached in fewer than 1000 steps (--rate-mm-per-s too high), and "
          "an\n"
          "--h whose particle-damping drag, estimated from h, the masses and stiffnesses and the\n"
          "drive rate, exceeds 10 % of the default wall's Pmax (11.5 kN); at the defaults it is\n"
          "about 1 % (examples/support/edem_examples/wall_run.hpp).\n");
  if (!cli.parse(argc, argv)) return 0;
  if (!(final_inv == 0 || final_inv >= 1))
    throw std::invalid_argument(
        "--final-angle-inv: " + cli::show(final_inv) +
        " is out of range: expected 0 (no push) or >= 1 (a push to at most 1 rad)");
  p.nail_d3 = d3_mm * 1e-3;
  p.cell = cell_mm * 1e-3;
  p.member_spacing = spacing_mm * 1e-3;
  p.nail_spacing = nail_mm * 1e-3;
  p.rate = rate_mm * 1e-3;
  p.record_interval = record_mm * 1e-3;
  p.tie_rod_right = true;

  options o;
  o.protocol = edem::loading::japanese_reversed_cyclic(p.height, p.rate,
                                                       final_inv > 0 ? 1.0 / final_inv : 0.0);
  o.protocol.steps.resize(static_cast<std::size_t>(amplitudes));
  for (auto& st : o.protocol.steps) st.cycles = cycles;
  edem::loading::validate(o.protocol);
  const edem::loading::cyclic_history history(o.protocol);
  p.drive = history.function();
  p.duration = history.duration();
  o.p = p;
  o.hysteresis = hysteresis == 1;
  o.settings.add("--rate-mm-per-s", rate_mm)
      .add("--amplitudes", amplitudes)
      .add("--cycles", cycles)
      .add("--final-angle-inv", final_inv)
      .add("--hysteresis", hysteresis)
      .add("--h", p.damping_h)
      .add("--d3-mm", d3_mm)
      .add("--cell-mm", cell_mm)
      .add("--spacing-mm", spacing_mm)
      .add("--nail-spacing-mm", nail_mm)
      .add("--record-mm", record_mm);
  o.checkpoint_every = checkpoint_every;
  o.resume = resume;

  const auto out = cli.out();
  if (o.hysteresis)
    return run_wall<edem::specimens::basic_shear_wall<edem::trilinear_with<edem::slip_pinching>>>(
        o, out);
  return run_wall<edem::specimens::shear_wall>(o, out);
}

}  // namespace

int main(int argc, char** argv) {
  return edem_examples::guarded_main("cyclic_wall", argc, argv, run);
}
