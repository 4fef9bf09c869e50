// SPDX-License-Identifier: MIT
// Plywood-sheathed shear wall, tie-rod set-up (METHOD.md sections 6.3 and 7).
//
// A 900 x 2500 mm (centre-line) timber frame, one 8.9 mm plywood panel nailed with CN50
// every 150 mm along its edges, C120 clamps at the four column ends, sill fixed, the upward
// movement of the top-left particle A blocked (tie-rod), A pulled to the right through a
// loading rod whose far end is driven at 10 mm/s to 200 mm (specimens/shear_wall.hpp).
//
// Writes to --out DIR (default results/shear_wall/):
//   curve.csv     time_s, displacement_mm, angle_rad, load_kN, drag_kN  (incremental, flushed)
//   failures.csv  order, time_s, displacement_mm, kind (nail/joint), id, x_m, y_m (flushed)
//   summary.json  characteristic values (METHOD.md 7), failures, run data, every parameter
//   curve.svg     load vs shear angle with Pmax, Py, Pu and du marked
//   failures.svg  wall outline, nails coloured and numbered by failure order
//   vtk/wall_*.vtp + wall.pvd  snapshots (particles, springs, broken flags)
//   checkpoint.edem  with --checkpoint-every N: the run's state every N steps (atomic)
//
// Restart: `--checkpoint-every N` saves the complete state (model, recorded curve, failures,
// snapshot list) to DIR/checkpoint.edem every N steps, atomically. `--resume` (same --out and
// the same options) loads it and continues: curve.csv and failures.csv are rewritten up to
// the checkpoint and continued, so a run killed at any point and resumed gives the same files
// as an unbroken run (the model's state is restored bit for bit, io/checkpoint.hpp).
#include <edem/detail/cli.hpp>
#include <edem/io/atomic_file.hpp>
#include <edem/io/checkpoint.hpp>
#include <edem/io/csv.hpp>
#include <edem/io/json.hpp>
#include <edem/io/svg.hpp>
#include <edem/io/vtk.hpp>
#include <edem/specimens/shear_wall.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <fstream>
#include <limits>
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

/// One VTK snapshot: all particles, all two-node springs (normal, nails, joint components).
void write_vtk(const shear_wall& w, const std::filesystem::path& file) {
  const auto& m = w.model();
  const auto& pt = m.particles();
  std::vector<std::array<std::size_t, 2>> lines;
  std::vector<int> kind, broken;
  std::vector<double> force;
  auto add_store = [&](const auto& st, int k) {
    for (std::size_t s = 0; s < st.size(); ++s) {
      lines.push_back({static_cast<std::size_t>(st.nodes[s][0]),
                       static_cast<std::size_t>(st.nodes[s][1])});
      kind.push_back(k);
      broken.push_back(st.broken[s] ? 1 : 0);
      force.push_back(st.force[s]);
    }
  };
  add_store(m.springs<shear_wall::normal>(), 0);
  add_store(m.springs<shear_wall::nail_spring>(), 1);
  add_store(m.springs<shear_wall::joint_axial>(), 2);
  add_store(m.springs<shear_wall::joint_shear>(), 3);
  std::vector<double> disp(pt.x.size());
  for (std::size_t r = 0; r < pt.x.size(); ++r) disp[r] = pt.x[r] - pt.x0[r];
  edem::io::vtk_polydata vtp(pt.x, 2);
  vtp.set_lines(lines);
  vtp.add_point_vectors("displacement", disp, 2);
  vtp.add_line_ints("spring_kind", kind);  // 0 member/panel/rod, 1 nail, 2 joint axial, 3 joint shear
  vtp.add_line_ints("broken", broken);
  vtp.add_line_scalars("force", force);
  vtp.save(file);
}

void write_failures_svg(const shear_wall& w, const std::vector<shear_wall_failure>& failures,
                        const std::filesystem::path& file) {
  const auto& p = w.params();
  edem::io::svg_canvas c(520.0, 1100.0);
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
      c.marker(q[0], q[1], 7.0, {.stroke = "#000000", .fill = edem::io::colour_map(t)});
      const bool side = q[1] > 1e-9 && q[1] < H - 1e-9;  // on a column: label beside it
      const double dx = side ? (q[0] < W / 2 ? -0.04 : 0.04) : 0.0;
      const double dy = side ? -0.012 : (q[1] < H / 2 ? -0.06 : 0.04);
      c.text(q[0] + dx, q[1] + dy, std::to_string(order[k]),
             {.size = 11.0, .anchor = side ? (q[0] < W / 2 ? "end" : "start") : "middle",
              .bold = true});
    }
  }
  for (const auto& f : failures)
    if (!f.is_nail)
      c.text(f.x, f.y + 0.05, "J" + std::to_string(f.order), {.size = 12.0, .colour = "#d55e00", .anchor = "middle", .bold = true});
  c.text(W / 2, -0.12, "white: intact nail; colour and number: failure order",
         {.size = 10.0, .anchor = "middle"});
  c.text(W / 2, -0.2, "(J: frame joint); dashed: final frame shape (true scale)",
         {.size = 10.0, .anchor = "middle"});
  if (failures.size() > 1) c.set_colour_bar("failure order", 1.0, n);
  c.save(file);
}

/// Everything of the run that is not in the model: checked or restored on --resume.
struct run_record {
  std::vector<double> settings;  // the options that define the run (must match on resume)
  std::vector<double> t, d, ang, P, drag;
  std::vector<shear_wall_failure> failures;
  std::vector<double> snap_times;
  int snapshot = 0;
  std::uint64_t next_vtk = 0, last_snap_step = std::numeric_limits<std::uint64_t>::max();
};

constexpr std::string_view blob_tag = "edem examples/shear_wall run record v1";

std::string to_blob(const run_record& r) {
  edem::io::blob_writer w;
  w.put_string(blob_tag).put_vector(r.settings);
  w.put_vector(r.t).put_vector(r.d).put_vector(r.ang).put_vector(r.P).put_vector(r.drag);
  w.put<std::uint64_t>(r.failures.size());
  for (const auto& f : r.failures)
    w.put(f.order).put(f.step).put(f.time).put(f.displacement).put(f.load).put(f.is_nail)
        .put<std::uint64_t>(f.id).put(f.x).put(f.y).put(f.deformation);
  w.put_vector(r.snap_times).put(r.snapshot).put(r.next_vtk).put(r.last_snap_step);
  return w.bytes();
}

run_record from_blob(std::string_view bytes, const std::string& file) {
  edem::io::blob_reader b(bytes, file + " (run record)");
  if (b.get_string("tag") != blob_tag)
    throw edem::io::checkpoint_error("checkpoint '" + file + "' was not written by this example");
  run_record r;
  r.settings = b.get_vector<double>("settings");
  r.t = b.get_vector<double>("curve time");
  r.d = b.get_vector<double>("curve displacement");
  r.ang = b.get_vector<double>("curve angle");
  r.P = b.get_vector<double>("curve load");
  r.drag = b.get_vector<double>("curve drag");
  const auto nf = b.get<std::uint64_t>("failure count");
  if (nf > b.remaining()) throw edem::io::checkpoint_error("checkpoint '" + file + "': bad failure count");
  for (std::uint64_t k = 0; k < nf; ++k) {
    shear_wall_failure f;
    f.order = b.get<int>("failure order");
    f.step = b.get<std::uint64_t>("failure step");
    f.time = b.get<double>("failure time");
    f.displacement = b.get<double>("failure displacement");
    f.load = b.get<double>("failure load");
    f.is_nail = b.get<bool>("failure kind");
    f.id = static_cast<std::size_t>(b.get<std::uint64_t>("failure id"));
    f.x = b.get<double>("failure x");
    f.y = b.get<double>("failure y");
    f.deformation = b.get<double>("failure deformation");
    r.failures.push_back(f);
  }
  r.snap_times = b.get_vector<double>("snapshot times");
  r.snapshot = b.get<int>("snapshot count");
  r.next_vtk = b.get<std::uint64_t>("next snapshot step");
  r.last_snap_step = b.get<std::uint64_t>("last snapshot step");
  const std::size_t n = r.t.size();
  if (r.d.size() != n || r.ang.size() != n || r.P.size() != n || r.drag.size() != n ||
      b.remaining() != 0 || r.snap_times.size() != static_cast<std::size_t>(std::max(r.snapshot, 0)))
    throw edem::io::checkpoint_error("checkpoint '" + file + "': inconsistent run record");
  return r;
}

std::string failure_line(const shear_wall_failure& f) {
  char line[160];
  std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%s,%zu,%.17g,%.17g\n", f.order, f.time,
                f.displacement * 1e3, f.kind(), f.id, f.x, f.y);
  return line;
}

/// Removes `--resume` (a flag: the shared parser takes only valued options) from argv.
bool take_flag(int& argc, char** argv, std::string_view flag) {
  bool found = false;
  int k = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == flag) {
      found = true;
    } else {
      argv[k++] = argv[i];
    }
  }
  argc = k;
  return found;
}

int run(int argc, char** argv) {
  const bool resume = take_flag(argc, argv, "--resume");
  shear_wall_params p;
  double d3_mm = p.nail_d3 * 1e3, cell_mm = p.cell * 1e3, spacing_mm = p.member_spacing * 1e3;
  double nail_mm = p.nail_spacing * 1e3, max_disp_mm = p.max_displacement * 1e3;
  double rate_mm = p.rate * 1e3;
  int vtk_every = 100000;
  int checkpoint_every = 0;
  edem::detail::cli cli("shear_wall",
                        "Plywood-sheathed shear wall (tie-rod set-up), monotonic loading:\n"
                        "load vs displacement, failure sequence, characteristic values.",
                        "results/shear_wall");
  cli.option("d3-mm", d3_mm, "CN50 nail fracture slip D3 [mm] (assumption, see params/paper.hpp)")
      .option("h", p.damping_h, "particle viscous damping factor h [-]")
      .option("cell-mm", cell_mm, "panel lattice cell size (largest side) [mm]")
      .option("spacing-mm", spacing_mm, "frame particle spacing (largest) [mm]")
      .option("nail-spacing-mm", nail_mm, "nail spacing along the panel edges (largest) [mm]")
      .option("max-disp-mm", max_disp_mm, "drive of the loading point [mm]")
      .option("rate-mm-per-s", rate_mm, "drive speed [mm/s]")
      .option("vtk-every", vtk_every, "VTK snapshot every N steps (0: none)")
      .option("checkpoint-every", checkpoint_every,
              "save the run's state to OUT/checkpoint.edem every N steps (0: never); "
              "--resume (a flag) continues from it");
  if (!cli.parse(argc, argv)) return 0;
  p.nail_d3 = d3_mm * 1e-3;
  p.cell = cell_mm * 1e-3;
  p.member_spacing = spacing_mm * 1e-3;
  p.nail_spacing = nail_mm * 1e-3;
  p.max_displacement = max_disp_mm * 1e-3;
  p.rate = rate_mm * 1e-3;
  if (vtk_every < 0) throw std::invalid_argument("option '--vtk-every': expected >= 0");
  if (checkpoint_every < 0) throw std::invalid_argument("option '--checkpoint-every': expected >= 0");

  const auto out = cli.out();
  edem::io::ensure_directory(out);
  const auto clock0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();

  shear_wall wall(p);
  const std::uint64_t total = wall.total_steps();
  const auto ckpt_path = out / "checkpoint.edem";
  run_record rec;
  rec.settings = {d3_mm, p.damping_h, cell_mm, spacing_mm, nail_mm, max_disp_mm, rate_mm,
                  static_cast<double>(vtk_every)};
  if (resume) {
    run_record saved = from_blob(edem::io::load_checkpoint(wall.model(), ckpt_path), ckpt_path.string());
    if (saved.settings != rec.settings)
      throw std::invalid_argument("--resume: " + ckpt_path.string() +
                                  " was written with other options (--d3-mm, --h, --cell-mm, "
                                  "--spacing-mm, --nail-spacing-mm, --max-disp-mm, "
                                  "--rate-mm-per-s, --vtk-every): give the same ones");
    rec = std::move(saved);
    std::printf("resumed from %s at step %llu (t %.4f s, %zu samples, %zu failures)\n",
                ckpt_path.string().c_str(), static_cast<unsigned long long>(wall.model().step_count()),
                wall.model().time(), rec.t.size(), rec.failures.size());
  }
  std::printf("shear wall: %.0f x %.0f mm (centre-lines), %zu particles, %zu nails, %zu joints\n",
              p.width * 1e3, p.height * 1e3, wall.particle_count(), wall.nails().size(),
              wall.joints().size());
  std::printf("dt %.3g s (stable limit %.3g s%s), %llu steps to %.0f mm at %.1f mm/s, h %.3g\n",
              wall.dt(), wall.stable_dt(), wall.dt_reduced() ? ", dt REDUCED to 0.9 x limit" : "",
              static_cast<unsigned long long>(total), p.max_displacement * 1e3, p.rate * 1e3,
              p.damping_h);

  edem::io::csv_writer curve_csv(out / "curve.csv",
                                 {"time_s", "displacement_mm", "angle_rad", "load_kN", "drag_kN"});
  // failures.csv has a text column (kind), so it is written directly, one flushed line each
  std::ofstream fail_csv(out / "failures.csv", std::ios::out | std::ios::trunc);
  if (!fail_csv) throw std::runtime_error("cannot open " + (out / "failures.csv").string());
  fail_csv << "order,time_s,displacement_mm,kind,id,x_m,y_m\n";
  for (std::size_t k = 0; k < rec.t.size(); ++k)  // a resumed run: the rows up to the checkpoint
    curve_csv.row(rec.t[k], rec.d[k] * 1e3, rec.ang[k], rec.P[k] * 1e-3, rec.drag[k] * 1e-3);
  curve_csv.flush();
  for (const auto& f : rec.failures) fail_csv << failure_line(f);
  fail_csv << std::flush;
  const auto vtk_dir = out / "vtk";
  std::optional<edem::io::pvd_collection> pvd;
  auto snap_name = [](int k) {
    char name[32];
    std::snprintf(name, sizeof name, "wall_%04d.vtp", k);
    return std::string(name);
  };
  if (vtk_every > 0) {
    edem::io::ensure_directory(vtk_dir);
    pvd.emplace(out / "wall.pvd");
    for (int k = 0; k < rec.snapshot; ++k)  // resumed: the snapshots written before
      pvd->add(rec.snap_times[static_cast<std::size_t>(k)], vtk_dir / snap_name(k));
  }
  int& snapshot = rec.snapshot;
  std::uint64_t& next_vtk = rec.next_vtk;
  std::uint64_t& last_snap_step = rec.last_snap_step;
  auto snap = [&](const shear_wall& w) {
    const std::string name = snap_name(snapshot++);
    write_vtk(w, vtk_dir / name);
    pvd->add(w.model().time(), vtk_dir / name);
    rec.snap_times.push_back(w.model().time());
    last_snap_step = w.model().step_count();
  };

  std::vector<double>& t = rec.t;
  std::vector<double>& d = rec.d;
  std::vector<double>& ang = rec.ang;
  std::vector<double>& P = rec.P;
  std::vector<double>& drag = rec.drag;
  std::uint64_t next_progress = 0;
  const std::uint64_t tenth = std::max<std::uint64_t>(1, total / 10);
  while (next_progress < wall.model().step_count()) next_progress += tenth;
  auto on_sample = [&](const shear_wall& w, const shear_wall_sample& s) {
    t.push_back(s.time);
    d.push_back(s.displacement);
    ang.push_back(s.angle);
    P.push_back(s.load);
    drag.push_back(s.drag);
    curve_csv.row(s.time, s.displacement * 1e3, s.angle, s.load * 1e-3, s.drag * 1e-3);
    if (pvd && s.step >= next_vtk) {
      snap(w);
      next_vtk += static_cast<std::uint64_t>(vtk_every);
    }
    if (s.step >= next_progress) {
      next_progress += tenth;
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
      std::printf("  %3.0f %%  t %6.2f s  A %7.2f mm  load %6.3f kN  drag %5.3f kN  failures %zu  (%.1f s)\n",
                  100.0 * static_cast<double>(s.step) / static_cast<double>(total), s.time,
                  s.displacement * 1e3, s.load * 1e-3, s.drag * 1e-3, rec.failures.size(), el);
      std::fflush(stdout);
    }
  };
  const std::size_t failures_before = rec.failures.size();  // > 0 on a resumed run
  auto on_failure = [&](const shear_wall&, const shear_wall_failure& wf) {
    shear_wall_failure f = wf;
    f.order += static_cast<int>(failures_before);  // the wall numbers from 1 since its build
    rec.failures.push_back(f);
    fail_csv << failure_line(f) << std::flush;
  };
  const std::uint64_t start_step = wall.model().step_count();
  if (checkpoint_every == 0) {
    wall.run(on_sample, on_failure);
  } else {
    const auto every = static_cast<std::uint64_t>(checkpoint_every);
    while (wall.model().step_count() < total) {
      const std::uint64_t k = wall.model().step_count();
      const std::uint64_t next = std::min(total, (k / every + 1) * every);
      wall.run(on_sample, on_failure, next - k);
      curve_csv.flush();
      if (wall.model().step_count() < total)
        edem::io::save_checkpoint(wall.model(), ckpt_path, to_blob(rec));
    }
  }
  const std::uint64_t steps = wall.model().step_count() - start_step;
  if (pvd && last_snap_step != wall.model().step_count()) snap(wall);  // final shape
  curve_csv.close();
  fail_csv.close();
  if (!fail_csv) throw std::runtime_error("writing failures.csv failed");
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const auto& failures = rec.failures;
  double max_drag = 0;
  for (const double v : drag) max_drag = std::max(max_drag, std::abs(v));

  // ----- summary
  edem::io::json_object s;
  s.set("test", "plywood-sheathed shear wall, tie-rod set-up, monotonic loading (METHOD.md 6.3)");
  std::string error;
  std::optional<edem::characteristic_values> cv;
  try {
    edem::specimens::shear_wall_result r;
    r.displacement = d;
    r.load = P;
    cv = edem::specimens::evaluate(r, p);
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (cv) {
    const auto& c = *cv;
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
    if (c.P_1_150) s.set("P1_150_kN", *c.P_1_150 * 1e-3); else s.set_null("P1_150_kN");
    if (c.P_1_120) s.set("P1_120_kN", *c.P_1_120 * 1e-3); else s.set_null("P1_120_kN");
    s.set("P0_kN", c.P0 * 1e-3)
        .set("P0_from", std::string(edem::to_string(c.P0_from)))
        .set("wall_ratio", c.wall_ratio)
        .set("cut_at_ultimate_angle", c.cut_at_ultimate_angle);
  } else {
    s.set("error", "characteristic values could not be evaluated: " + error);
  }
  // the same on load - drag: what the wall itself carries (particle damping acts on
  // absolute velocity, so the rod also pushes the drag sum C_i v_x,i): a diagnostic only
  try {
    edem::specimens::shear_wall_result r;
    r.displacement = d;
    for (std::size_t k = 0; k < P.size(); ++k) r.load.push_back(P[k] - drag[k]);
    const auto c = edem::specimens::evaluate(r, p);
    edem::io::json_object dc;
    dc.set("note", "characteristic values of (load - damping drag): the wall without the drag")
        .set("Pmax_kN", c.Pmax * 1e-3).set("Py_kN", c.Py * 1e-3).set("Pu_kN", c.Pu * 1e-3)
        .set("Ds", c.Ds);
    if (c.P_1_150) dc.set("P1_150_kN", *c.P_1_150 * 1e-3);
    s.set("drag_corrected", dc);
  } catch (const std::exception& e) {
    s.set("drag_corrected_error", std::string(e.what()));
  }
  s.set("n_failures", failures.size());
  if (!failures.empty()) {
    const auto& f = failures.front();
    edem::io::json_object ff;
    ff.set("kind", f.kind()).set("id", f.id).set("x_m", f.x).set("y_m", f.y)
        .set("time_s", f.time).set("displacement_mm", f.displacement * 1e3).set("load_kN", f.load * 1e-3);
    s.set("first_failure", ff);
  } else {
    s.set_null("first_failure");
  }
  std::vector<edem::io::json_object> fl;
  for (const auto& f : failures) {
    edem::io::json_object o;
    o.set("order", f.order).set("kind", f.kind()).set("id", f.id)
        .set("x_m", f.x).set("y_m", f.y).set("time_s", f.time)
        .set("displacement_mm", f.displacement * 1e3).set("load_kN", f.load * 1e-3);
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
  edem::io::json_object par;
  par.set("width_m", p.width).set("height_m", p.height).set("dimensions", "centre-lines")
      .set("member_width_m", p.member_width).set("member_depth_m", p.member_depth)
      .set("moe_Pa", p.moe).set("timber_density_kg_m3", p.timber_density)
      .set("member_spacing_m", p.member_spacing).set("panel_thickness_m", p.panel_thickness)
      .set("panel_shear_modulus_Pa", p.panel_shear_modulus).set("panel_density_kg_m3", p.panel_density)
      .set("cell_m", p.cell).set("nail_spacing_m", p.nail_spacing).set("nail", "CN50 (Table 1)")
      .set("nail_d3_m", p.nail_d3).set("joint", "C120 (Table 2), pentalinear axial + linear shear")
      .set("joint_shear_stiffness_N_per_m", p.joint_shear_stiffness)
      .set("embedment_beyond_d5", p.embedment_extend ? "extend" : "hold")
      .set("rod_stiffness_N_per_m", p.rod_stiffness).set("rod_length_m", p.rod_length)
      .set("rod_point_mass_kg", p.rod_point_mass).set("rate_m_per_s", p.rate)
      .set("max_displacement_m", p.max_displacement).set("dt_requested_s", p.dt)
      .set("damping", "particle_viscous").set("damping_h", p.damping_h)
      .set("record_interval_m", p.record_interval).set("vtk_every_steps", vtk_every);
  s.set("parameters", par);
  s.save(out / "summary.json");

  // ----- plots
  {
    std::vector<double> P_kN;
    for (const double v : P) P_kN.push_back(v * 1e-3);
    edem::io::svg_plot plot("Shear wall: load vs shear deformation angle",
                            "shear deformation angle [rad]", "load [kN]");
    plot.add_series("simulation", ang, P_kN, {.colour = "#0072b2"});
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
    for (const auto& f : failures) plot.annotate(f.displacement / p.height, f.load * 1e-3, "", "#e69f00");
    plot.set_legend(edem::io::legend_position::bottom_right);
    plot.save(out / "curve.svg");
  }
  write_failures_svg(wall, failures, out / "failures.svg");

  // ----- table
  std::printf("\n  %llu steps, %.2f s wall, %.2f s CPU; %zu failures; max damping drag %.3f kN\n",
              static_cast<unsigned long long>(steps), elapsed, cpu, failures.size(), max_drag * 1e-3);
  if (!failures.empty())
    std::printf("  first failure: %s %zu at (%.3f, %.3f) m, A at %.2f mm, load %.3f kN\n",
                failures.front().kind(), failures.front().id, failures.front().x, failures.front().y,
                failures.front().displacement * 1e3, failures.front().load * 1e-3);
  if (cv) {
    const auto& c = *cv;
    std::printf("\n  characteristic values (METHOD.md 7)\n");
    std::printf("  Pmax   %8.3f kN  at %7.2f mm\n", c.Pmax * 1e-3, c.d_Pmax * 1e3);
    std::printf("  Py     %8.3f kN  dy %7.2f mm   K %.4f kN/mm\n", c.Py * 1e-3, c.dy * 1e3, c.K * 1e-6);
    std::printf("  Pu     %8.3f kN  dv %7.2f mm   du %7.2f mm (%s)\n", c.Pu * 1e-3, c.dv * 1e3,
                c.du * 1e3, std::string(edem::to_string(c.du_from)).c_str());
    std::printf("  mu     %8.3f     Ds %.3f\n", c.mu, c.Ds);
    if (c.P_1_150) std::printf("  P1/150 %8.3f kN\n", *c.P_1_150 * 1e-3);
    if (c.P_1_120) std::printf("  P1/120 %8.3f kN\n", *c.P_1_120 * 1e-3);
    std::printf("  P0     %8.3f kN  (%s)   wall ratio %.3f\n", c.P0 * 1e-3,
                std::string(edem::to_string(c.P0_from)).c_str(), c.wall_ratio);
  } else {
    std::fprintf(stderr, "shear_wall: characteristic values could not be evaluated: %s\n", error.c_str());
  }
  std::printf("\n  wrote %s/{summary.json, curve.csv, failures.csv, curve.svg, failures.svg%s}\n",
              out.string().c_str(), pvd ? ", wall.pvd, vtk/" : "");
  return cv ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "shear_wall: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shear_wall: error: %s\n", e.what());
    return 1;
  }
}
