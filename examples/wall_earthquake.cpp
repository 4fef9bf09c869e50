// SPDX-License-Identifier: MIT
// The shear wall of examples/shear_wall.cpp carrying a storey mass, shaken at its base by a
// ground-motion record (uniform base excitation in relative coordinates,
// loading/ground_motion.hpp): top drift history, failure sequence, collapse.
//
//   wall_earthquake [RECORD --format at2|knet|jma|plain [--units U] [--component ns|ew|ud]]
//                   [--pga-g A] [--top-mass-kg M] [--h H] [--quiet-s T] [--out DIR] ...
//
// Options (--help shows the defaults): the record RECORD, --format, --units, --component,
// --pga-g, --noise-s and --seed (the synthetic record), --quiet-s; the wall --top-mass-kg,
// --h (particle damping), --d3-mm, --cell-mm, --spacing-mm, --nail-spacing-mm (larger
// values: a quick, coarse wall); --collapse-angle-inv N, --sample-ms, --vtk-every N (0: no
// snapshots); --checkpoint-every N and --resume (below); --out DIR. Each numeric option has
// its range (--help); a value out of range, or a RECORD that is not a readable file of its
// --format, is refused naming it before anything is written (exit code 2).
//
// Without RECORD: a synthetic record (filtered noise, seed 1, 20 s) scaled to 1.2 g; on the
// default wall it peaks at 1/23 rad and no nail fails (raise --pga-g to drive it further). A
// RECORD runs as read, at its own scale; --pga-g A scales either record to A g. --format,
// --units and --component describe a RECORD and are refused without one.
//
// Model (specimens/shear_wall.hpp): the loading rod is removed, tie-rods (hold-downs) at
// both top corners, the CN50 nails with the pinched slip hysteresis (trilinear_with<
// slip_pinching>) since the wall is loaded both ways, and a storey mass `--top-mass-kg`
// (default 2000 kg) spread evenly over the beam particles. 2000 kg is an assumption for the
// demo: the seismic mass tributary to one 0.9 m wall segment of a light timber storey
// (about 10 m2 of floor and roof at ~2 kN/m2 seismic weight). Only the horizontal record
// is applied; no gravity load (no P-delta: the 2-D wall model carries none). Particle
// viscous damping acts on the relative velocity (relative coordinates).
//
// Damping: the default h = 0.00036, not the quasi-static tests' 0.01. particle_viscous takes
// each particle's k as the sum of its (large, local) spring stiffnesses, so the damping ratio
// of the wall's sway mode is some hundred times h: measured from the free vibration after a
// one-cycle sine pulse (0.1 g over 0.3 s, sway amplitude ~1/290 rad, period 0.41 s with
// 2000 kg), the logarithmic decrement over five cycles gives 4.9 % of critical at
// h = 0.00036, 4.2 % at h = 0.0003, 1.7 % at h = 0.0001, and the mode is over-damped (no
// oscillation) at h = 0.01. 5 % is the usual design value; the nails' hysteresis adds to it
// at larger amplitudes.
//
// Collapse criterion (documented choice): the wall is reported collapsed when its peak top
// drift angle |drift| / height reaches 1 / `--collapse-angle-inv` (default 1/10 rad, a
// common collapse limit of shaking-table studies of Japanese timber houses; the evaluation
// limit of the static test is 1/15 rad) or when every nail has failed. The run stops early
// at twice the collapse angle, tested every 10000 steps (the model without P-delta means
// nothing further). Residual drift: the
// mean drift over the last second of the run (the record is followed by `--quiet-s` s of
// zero acceleration, default 5 s, so the wall settles).
//
// Writes to --out DIR (default results/wall_earthquake/):
//   drift.csv      time_s, ground_accel_m_per_s2, drift_mm, drift_angle_rad (A = the top
//                  beam's left end, relative to the ground)
//   failures.csv   order, time_s, drift_mm, kind, id, member, x_m, y_m
//   summary.json   peak drift, residual drift, time of first failure, collapsed, criterion,
//                  record, run data
//   drift.svg      drift angle and (scaled) ground acceleration against time
//   wall.pvd + vtk/wall_*.vtp  snapshots every --vtk-every steps (0: none)
//   checkpoint.edem  with --checkpoint-every N: the run's state every N steps (atomic)
//
// Restart: `--checkpoint-every N` saves the complete state (model, drift samples, failures,
// peak drift, snapshot bookkeeping, every option but --checkpoint-every and a fingerprint of
// the record as applied) to DIR/checkpoint.edem every N steps, atomically; the record's
// position is the model's time. `--resume` (a flag; same --out and the same options, else it
// stops with an error naming the options that differ, or the record data if the file
// changed) loads it and continues: drift.csv, failures.csv and wall.pvd are rewritten up to
// the checkpoint and continued, so a run killed at any point and resumed gives the same files
// as an unbroken run (ctest demo.resume.wall_earthquake checks it).
#include <edem_examples/example_main.hpp>
#include <edem_examples/record_options.hpp>
#include <edem_examples/wall_run.hpp>

#include <edem/io/atomic_file.hpp>
#include <edem/io/csv.hpp>
#include <edem/io/ground_motion.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/loading/ground_motion.hpp>
#include <edem/loading/synthetic.hpp>
#include <edem/specimens/shear_wall.hpp>
#include <edem_examples/cli.hpp>
#include <edem_examples/json.hpp>
#include <edem_examples/svg.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

namespace ld = edem::loading;
namespace eio = edem::io;
using wall_type = edem::specimens::basic_shear_wall<edem::trilinear_with<edem::slip_pinching>>;
using edem::specimens::shear_wall_failure;
using edem::specimens::shear_wall_params;
using edem::specimens::shear_wall_sample;

struct record_options {
  std::optional<std::filesystem::path> record;
  std::optional<eio::record_format> format;
  std::optional<ld::accel_unit> unit;
  eio::jma_component component = eio::jma_component::ns;
  std::string format_text, unit_text, component_text = "ns";  // as given (run settings)
};

/// Everything of the run that is not in the model: restored on --resume. (The record's
/// position is the model's time.)
struct run_record {
  std::vector<shear_wall_sample> samples;  // the drift history (displacement: A's drift)
  std::vector<shear_wall_failure> failures;
  edem_examples::snapshot_state snapshots;
  double peak = 0, t_peak = 0;  // m, s: the largest |drift| so far and when
  /// The fields in the checkpoint, in order (edem_examples::record_writer / record_reader).
  template <class IO>
  void fields(IO& io) {
    io.samples(samples).failures(failures).snapshots(snapshots).value(peak).value(t_peak);
  }
};

/// A fingerprint of the record as applied (after scaling): a resumed run must shake the wall
/// with the same one, also when the record file was changed in between.
std::string record_fingerprint(const ld::ground_motion& g) {
  edem::io::blob_writer w;
  w.put_vector(g.time).put_vector(g.accel);
  char hex[24];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(edem::io::ckpt_detail::fnv1a64_of(w.bytes())));
  return hex;
}

int run(int argc, char** argv) {
  bool resume = false;
  record_options ro;
  std::string record_text;
  shear_wall_params p;
  double pga_g = 0.0, quiet = 5.0, collapse_inv = 10.0, sample_ms = 5.0;
  double top_mass = 2000.0, d3_mm = p.nail_d3 * 1e3, noise_s = 20.0;
  double cell_mm = p.cell * 1e3, spacing_mm = p.member_spacing * 1e3,
         nail_mm = p.nail_spacing * 1e3;
  p.damping_h = 0.00036;  // ~5 % of critical in the sway mode (see the file comment)
  int vtk_every = 100000, seed = 1, checkpoint_every = 0;
  using edem_examples::cli;
  cli cli("wall_earthquake",
          "Shear wall with a storey mass under a ground-motion record (relative\n"
          "coordinates, uniform base excitation). RECORD with --format, --units and\n"
          "--component selects a record file; without RECORD a synthetic filtered-noise record.",
          "results/wall_earthquake");
  cli.positional("RECORD", record_text, "ground-motion record file (default: the synthetic record)")
      .text("format", ro.format_text, "format of RECORD: at2|knet|jma|plain", "FORMAT")
      .text("units", ro.unit_text,
            "acceleration unit of RECORD: g|gal|m/s^2 (default: the format's)", "UNIT")
      .text("component", ro.component_text, "component of a JMA RECORD: ns|ew|ud", "ns|ew|ud")
      .option("pga-g", pga_g,
              "scale the record to this PGA [g] (0: a RECORD as read, the synthetic one at 1.2 g)",
              cli::at_least(0))
      .option("top-mass-kg", top_mass, "storey mass on the beam [kg]", cli::at_least(0))
      .option(
          "h", p.damping_h, "particle viscous damping factor h [-]",
          cli::within(0, 1).because("h = 1 is critical damping of a particle on its own springs"))
      .option("quiet-s", quiet, "zero acceleration appended after the record [s]", cli::at_least(0))
      .option("collapse-angle-inv", collapse_inv, "collapse at drift angle 1/N rad",
              cli::at_least(1).because("a collapse angle of at most 1 rad"))
      .option("sample-ms", sample_ms, "drift sampling interval [ms]", cli::greater(0))
      .option("d3-mm", d3_mm, "CN50 nail fracture slip D3 [mm]", cli::greater(0))
      .option("cell-mm", cell_mm, "panel lattice cell size (largest side) [mm]", cli::greater(0))
      .option("spacing-mm", spacing_mm, "frame particle spacing (largest) [mm]", cli::greater(0))
      .option("nail-spacing-mm", nail_mm, "nail spacing along the panel edges (largest) [mm]",
              cli::greater(0))
      .option("noise-s", noise_s, "duration of the synthetic record [s]", cli::greater(0))
      .option("seed", seed, "seed of the synthetic record", cli::at_least(0))
      .option("vtk-every", vtk_every, "VTK snapshot every N steps (0: none)", cli::at_least(0))
      .option("checkpoint-every", checkpoint_every,
              "save the run's state to OUT/checkpoint.edem every N steps (0: never)",
              cli::at_least(0))
      .flag("resume", resume, "continue the run in OUT from OUT/checkpoint.edem (same options)")
      .epilog(
          "A RECORD that is not a readable file of its --format is refused naming it (exit code "
          "2).\n");
  if (!cli.parse(argc, argv)) return 0;
  if (!record_text.empty()) ro.record = record_text;
  if (cli.given("format"))
    ro.format = edem_examples::parse_word("--format", ro.format_text, eio::parse_record_format);
  if (cli.given("units"))
    ro.unit = edem_examples::parse_word("--units", ro.unit_text, ld::parse_accel_unit);
  if (cli.given("component")) ro.component = edem_examples::parse_jma_component(ro.component_text);

  ld::ground_motion g;
  if (ro.record) {
    if (!ro.format)
      throw std::invalid_argument("a RECORD needs --format (at2, knet, jma or plain)");
    g = edem_examples::read_input("RECORD", *ro.record, [&] {
      return eio::read_ground_motion(*ro.record, *ro.format, ro.unit, ro.component);
    });
  } else {
    if (ro.format || ro.unit || cli.given("component"))
      throw std::invalid_argument(
          "--format, --units and --component describe a RECORD file, and no RECORD was given "
          "(the synthetic record is used without one)");
    g = ld::filtered_noise(0.3 * ld::standard_gravity, noise_s, 0.01,
                           static_cast<std::uint64_t>(seed));
    if (pga_g == 0) pga_g = 1.2;  // the demo's synthetic record
  }
  if (pga_g > 0) g = ld::scaled_to_pga(std::move(g), pga_g * ld::standard_gravity);
  const double t_record_end = g.time.back();

  p.nail_d3 = d3_mm * 1e-3;
  p.cell = cell_mm * 1e-3;
  p.member_spacing = spacing_mm * 1e-3;
  p.nail_spacing = nail_mm * 1e-3;
  p.loading_rod = false;
  p.tie_rod_right = true;
  p.top_mass = top_mass;
  p.duration = t_record_end + quiet;
  p.rate = 1.0;  // samples every record_interval / rate seconds
  p.record_interval = sample_ms * 1e-3;
  const auto out = cli.out();
  edem_examples::run_settings settings;  // every option but --checkpoint-every
  settings.add("RECORD", ro.record ? ro.record->string() : "(synthetic)")
      .add("--format", ro.format_text)
      .add("--units", ro.unit_text)
      .add("--component", ro.component_text)
      .add("--pga-g", pga_g)
      .add("--noise-s", noise_s)
      .add("--seed", seed)
      .add("--quiet-s", quiet)
      .add("record data (fingerprint of the samples applied)", record_fingerprint(g))
      .add("--top-mass-kg", top_mass)
      .add("--h", p.damping_h)
      .add("--collapse-angle-inv", collapse_inv)
      .add("--sample-ms", sample_ms)
      .add("--d3-mm", d3_mm)
      .add("--cell-mm", cell_mm)
      .add("--spacing-mm", spacing_mm)
      .add("--nail-spacing-mm", nail_mm)
      .add("--vtk-every", vtk_every);
  const edem_examples::checkpointing ckpt(out, checkpoint_every, resume,
                                          "edem examples/wall_earthquake run record v2", settings);
  const auto clock0 = std::chrono::steady_clock::now();

  // everything is checked before OUT is created
  wall_type wall(p);
  if (!ckpt.check_resume()) {
    std::printf("wall_earthquake: %s\n", ckpt.finished_message().c_str());
    return edem_examples::exit_ok;
  }
  eio::ensure_directory(out);
  const auto ag = ld::acceleration_function(g);
  wall.model().set_ground_acceleration([ag](double t) { return edem::vec<double, 2>(ag(t), 0.0); });
  const std::uint64_t total = wall.total_steps();
  const double H = p.height, collapse = 1.0 / collapse_inv;
  run_record rec;
  if (ckpt.resuming()) {
    ckpt.resume(wall.model(), rec);
    edem_examples::report_resume(ckpt.file(), wall.model(), rec.samples.size(), rec.failures.size(),
                                 rec.snapshots.times.size());
  }
  std::fprintf(
      stderr,
      "wall earthquake: %s, %zu samples, PGA %.3f g, %.1f s + %.1f s quiet; storey mass %.0f kg; "
      "%zu particles, dt %.3g s, %llu steps\n",
      g.name.c_str(), g.time.size(), ld::pga(g) / ld::standard_gravity, ld::duration(g), quiet,
      top_mass, wall.particle_count(), wall.dt(), static_cast<unsigned long long>(total));

  // the files; a resumed run first writes them again up to the checkpoint
  eio::csv_writer drift_csv(out / "drift.csv",
                            {"time_s", "ground_accel_m_per_s2", "drift_mm", "drift_angle_rad"});
  const auto drift_row = [&](const shear_wall_sample& s) {
    drift_csv.row(s.time, ag(s.time), s.displacement * 1e3, s.angle);
  };
  for (const auto& s : rec.samples) drift_row(s);
  drift_csv.flush();
  edem_examples::failure_log fail_csv(
      out / "failures.csv", "order,time_s,drift_mm,kind,id,member,x_m,y_m", false, rec.failures);
  edem_examples::vtk_series<wall_type> vtk(out, vtk_every, rec.snapshots);

  edem_examples::progress progress(total, 10, wall.model().step_count(), clock0);
  auto on_sample = [&](const wall_type& w, const shear_wall_sample& s) {
    rec.samples.push_back(s);
    drift_row(s);
    if (std::abs(s.displacement) > rec.peak) {
      rec.peak = std::abs(s.displacement);
      rec.t_peak = s.time;
    }
    vtk.on_sample(w, s.step);
    if (progress.due(s.step))
      std::fprintf(stderr,
                   "  %3.0f %%  t %6.2f s  drift %8.2f mm  failures %zu  (%.1f s, ETA %.1f s)\n",
                   progress.percent(s.step), s.time, s.displacement * 1e3, rec.failures.size(),
                   progress.seconds(), progress.eta(s.step));
  };
  auto on_failure = [&](const wall_type&, const shear_wall_failure& f) { fail_csv.add(f); };
  // the run stops early at twice the collapse angle, tested every `chunk` steps
  const std::uint64_t chunk = 10000;
  const std::uint64_t start_step = wall.model().step_count();
  const std::uint64_t steps = ckpt.run(wall, on_sample, on_failure, drift_csv, rec, chunk,
                                       [&] { return rec.peak / H >= 2 * collapse; });
  const bool stopped = wall.model().step_count() < total;
  vtk.finish(wall);  // the final shape
  drift_csv.close();
  fail_csv.close();
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();

  const auto& failures = rec.failures;
  const double peak = rec.peak, t_peak = rec.t_peak;
  const edem_examples::sample_columns recorded(rec.samples);
  const auto &t = recorded.time, &drift = recorded.displacement;
  std::size_t nails_failed = 0;
  for (const auto& f : failures) nails_failed += f.is_nail ? 1 : 0;
  const bool collapsed = peak / H >= collapse || nails_failed == wall.nails().size();
  double residual = 0;
  std::size_t nres = 0;
  const double t_end = t.empty() ? 0 : t.back();
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_end - 1.0) {
      residual += drift[k];
      ++nres;
    }
  if (nres > 0) residual /= static_cast<double>(nres);

  edem_examples::json_object s;
  s.set("test", "shear wall with storey mass under uniform base excitation (relative coordinates)");
  s.set("record", g.name)
      .set("record_pga_g", ld::pga(g) / ld::standard_gravity)
      .set("record_duration_s", ld::duration(g))
      .set("quiet_s", quiet)
      .set("synthetic", !ro.record.has_value());
  s.set("peak_drift_mm", peak * 1e3)
      .set("peak_drift_angle_rad", peak / H)
      .set("time_of_peak_drift_s", t_peak)
      .set("residual_drift_mm", residual * 1e3)
      .set("residual_drift_angle_rad", residual / H)
      .set("residual_definition", "mean drift over the last 1 s of the run");
  if (!failures.empty())
    s.set("time_of_first_failure_s", failures.front().time);
  else
    s.set_null("time_of_first_failure_s");
  s.set("n_failures", failures.size())
      .set("nails_failed", nails_failed)
      .set("nails", wall.nails().size());
  s.set("collapsed", collapsed)
      .set("collapse_criterion", "peak drift angle >= " + std::to_string(collapse) + " rad (1/" +
                                     std::to_string(collapse_inv) + "), or every nail failed")
      .set("stopped_early_at_twice_collapse_angle", stopped);
  std::vector<edem_examples::json_object> fl;
  for (const auto& f : failures) {
    edem_examples::json_object j;
    j.set("order", f.order)
        .set("kind", f.kind())
        .set("id", f.id)
        .set("x_m", f.x)
        .set("y_m", f.y)
        .set("time_s", f.time);
    fl.push_back(j);
  }
  s.set("failures", fl);
  s.set("steps", wall.model().step_count())
      .set("steps_this_run", steps)
      .set("resumed_from_step", start_step)
      .set("elapsed_s", elapsed)
      .set("dt_s", wall.dt())
      .set("stable_dt_s", wall.stable_dt())
      .set("particles", wall.particle_count())
      .set("top_mass_kg", top_mass)
      .set("damping_h", p.damping_h)
      .set("nail_law", "trilinear envelope (CN50) + slip_pinching")
      .set("tie_rods", "both columns")
      .set("formulation",
           "relative coordinates: -m a_g on every particle, supports fixed, damping on relative "
           "velocity");
  s.save(out / "summary.json");

  {
    std::vector<double> ang, gs, gacc;
    double gmax = 0;
    for (const double tk : t) {
      gacc.push_back(ag(tk));
      gmax = std::max(gmax, std::abs(gacc.back()));
    }
    double dmax = 0;
    for (const double d : drift) dmax = std::max(dmax, std::abs(d) / H);
    for (std::size_t k = 0; k < t.size(); ++k) {
      ang.push_back(drift[k] / H);
      gs.push_back(gmax > 0 && dmax > 0 ? gacc[k] / gmax * dmax : 0.0);
    }
    edem_examples::svg_plot plot("Shear wall under ground motion: top drift angle", "time [s]",
                                 "drift angle [rad]");
    plot.add_series("ground acceleration (scaled to the plot)", t, gs,
                    {.colour = "#bbbbbb", .line_width = 1.0});
    plot.add_series("drift angle", t, ang, {.colour = "#0072b2", .line_width = 1.5});
    for (const auto& f : failures) {
      const auto it = std::lower_bound(t.begin(), t.end(), f.time);
      const std::size_t k =
          std::min<std::size_t>(static_cast<std::size_t>(it - t.begin()), t.size() - 1);
      plot.annotate(f.time, ang[k], "", "#e69f00");
    }
    plot.add_hline(collapse, "collapse", "#d55e00");
    plot.add_hline(-collapse, "", "#d55e00");
    plot.set_legend(edem_examples::legend_position::bottom_right);
    plot.save(out / "drift.svg");
  }
  std::printf(
      "wall earthquake: %llu steps, %.1f s wall-clock; peak drift %.1f mm (1/%.0f rad) at %.2f s, "
      "residual %.1f mm; %zu failures (first at %s s); collapsed: %s\n",
      static_cast<unsigned long long>(steps), elapsed, peak * 1e3, peak > 0 ? H / peak : 0.0,
      t_peak, residual * 1e3, failures.size(),
      failures.empty() ? "-" : std::to_string(failures.front().time).c_str(),
      collapsed ? "yes" : "no");
  std::printf("  wrote %s/{drift.csv, failures.csv, summary.json, drift.svg%s}\n",
              out.string().c_str(), vtk ? ", wall.pvd, vtk/" : "");
  ckpt.mark_finished(wall.model());
  return edem_examples::exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  return edem_examples::guarded_main("wall_earthquake", argc, argv, run);
}
