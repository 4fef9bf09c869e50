// SPDX-License-Identifier: MIT
#pragma once
/// What the shear-wall examples (shear_wall, cyclic_wall, wall_earthquake) share, examples
/// only: VTK snapshots of the wall, the failure log, progress lines, and the pieces of a run
/// that `--checkpoint-every N` saves and `--resume` continues.
///
/// A checkpointed run: the model's state goes to OUT/checkpoint.edem (io/checkpoint.hpp),
/// together with the run record in the checkpoint's user blob: everything of the run that is
/// not in the model (recorded curve samples, failures, snapshot bookkeeping, ...) and the
/// settings that define the run. On --resume the settings are compared with the command
/// line's before the model is touched (run_settings::require_same_as), then the model and
/// the record are restored and the output files rewritten from the record up to the
/// checkpoint and continued, so a killed and resumed run writes the same files as an
/// unbroken one. A checkpointed run that finished leaves OUT/checkpoint.finished: --resume
/// then says so and rewrites nothing.
///
/// Record layout: put_string(tag), the settings, what the example writes, then the record's
/// own length as a u64, so that it can be found at the end of the checkpoint file (the user
/// blob ends the payload) without restoring a model.

#include <edem/io/atomic_file.hpp>
#include <edem/io/checkpoint.hpp>
#include <edem/io/csv.hpp>
#include <edem/io/vtk.hpp>
#include <edem/model/progress.hpp>
#include <edem/specimens/shear_wall.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace edem_examples {

using edem::specimens::shear_wall_failure;
using edem::specimens::shear_wall_sample;

/// Recorded samples as columns, for the evaluation and the plots.
struct sample_columns {
  std::vector<double> time, displacement, angle, actual_angle, rocking, load, drive, drag;
  explicit sample_columns(const std::vector<shear_wall_sample>& samples) {
    for (const auto& s : samples) {
      time.push_back(s.time);
      displacement.push_back(s.displacement);
      angle.push_back(s.angle);
      actual_angle.push_back(s.actual_angle);
      rocking.push_back(s.rocking);
      load.push_back(s.load);
      drive.push_back(s.drive);
      drag.push_back(s.drag);
    }
  }
};

// ---------------------------------------------------------------- snapshots

/// One VTK snapshot: all particles, all two-node springs (normal, nails, joint components).
template <class Wall>
void write_vtk(const Wall& w, const std::filesystem::path& file) {
  const auto& m = w.model();
  const auto& pt = m.particles();
  std::vector<std::array<std::size_t, 2>> lines;
  std::vector<int> kind, broken;
  std::vector<double> force;
  auto add_store = [&](const auto& st, int k) {
    for (std::size_t s = 0; s < st.size(); ++s) {
      lines.push_back(
          {static_cast<std::size_t>(st.nodes[s][0]), static_cast<std::size_t>(st.nodes[s][1])});
      kind.push_back(k);
      broken.push_back(st.broken[s] ? 1 : 0);
      force.push_back(st.force[s]);
    }
  };
  add_store(m.template springs<typename Wall::normal>(), 0);
  add_store(m.template springs<typename Wall::nail_spring>(), 1);
  add_store(m.template springs<typename Wall::joint_axial>(), 2);
  add_store(m.template springs<typename Wall::joint_shear>(), 3);
  std::vector<double> disp(pt.x.size());
  for (std::size_t r = 0; r < pt.x.size(); ++r) disp[r] = pt.x[r] - pt.x0[r];
  edem::io::vtk_polydata vtp(pt.x, 2);
  vtp.set_lines(lines);
  vtp.add_point_vectors("displacement", disp, 2);
  vtp.add_line_ints("spring_kind",
                    kind);  // 0 member/panel/rod, 1 nail, 2 joint axial, 3 joint shear
  vtp.add_line_ints("broken", broken);
  vtp.add_line_scalars("force", force);
  vtp.save(file);
}

/// The snapshot bookkeeping a resumed run continues from.
struct snapshot_state {
  std::vector<double> times;    ///< s, of the snapshots written (vtk/wall_0000.vtp, ...)
  std::uint64_t next_step = 0;  ///< the first sample at or after this step takes the next one
  std::uint64_t last_step = std::numeric_limits<std::uint64_t>::max();  ///< of the last one
};

/// OUT/wall.pvd + OUT/vtk/wall_NNNN.vtp: a snapshot at the first sample, then at the first
/// sample every `every` steps after the previous due step, and of the final shape.
template <class Wall>
class vtk_series {
 public:
  /// `every` 0: no snapshots. The ones `state` already has (a resumed run) are listed in
  /// wall.pvd again; their files are those the interrupted run wrote.
  vtk_series(const std::filesystem::path& out, int every, snapshot_state& state)
      : m_dir(out / "vtk"),
        m_every(static_cast<std::uint64_t>(std::max(every, 0))),
        m_state(&state) {
    if (m_every == 0) return;
    edem::io::ensure_directory(m_dir);
    m_pvd.emplace(out / "wall.pvd");
    for (std::size_t k = 0; k < state.times.size(); ++k)
      m_pvd->add(state.times[k], m_dir / name(k));
  }

  [[nodiscard]] explicit operator bool() const { return m_every > 0; }

  /// At every curve sample: a snapshot when one is due.
  void on_sample(const Wall& w, std::uint64_t step) {
    if (m_every == 0 || step < m_state->next_step) return;
    take(w);
    m_state->next_step += m_every;
  }

  /// At the end: the final shape, unless the last sample took it.
  void finish(const Wall& w) {
    if (m_every > 0 && m_state->last_step != w.model().step_count()) take(w);
  }

 private:
  static std::string name(std::size_t k) {
    char s[32];
    std::snprintf(s, sizeof s, "wall_%04zu.vtp", k);
    return s;
  }
  void take(const Wall& w) {
    const auto file = m_dir / name(m_state->times.size());
    write_vtk(w, file);
    m_pvd->add(w.model().time(), file);
    m_state->times.push_back(w.model().time());
    m_state->last_step = w.model().step_count();
  }

  std::filesystem::path m_dir;
  std::uint64_t m_every;
  snapshot_state* m_state;
  std::optional<edem::io::pvd_collection> m_pvd;
};

// ---------------------------------------------------------------- failures, progress

/// The failures of a run: the list (part of the run record) and failures.csv, numbered from
/// 1 over the whole run (a resumed wall numbers its own from 1). failures.csv has a text
/// column (kind), so it is written directly, not by io::csv_writer; each line is flushed at
/// once, so a killed run leaves it complete but for the line being written.
class failure_log {
 public:
  /// Columns: order, time_s, displacement (header's name), [load_kN,] kind, id, member, x_m,
  /// y_m (member: the frame member a nail goes into, or the joint's name). A
  /// resumed run's `list` holds the failures up to the checkpoint: they are written first.
  failure_log(std::filesystem::path path, std::string_view header, bool with_load,
              std::vector<shear_wall_failure>& list)
      : m_path(std::move(path)),
        m_out(m_path, std::ios::out | std::ios::trunc | std::ios::binary),
        m_with_load(with_load),
        m_list(&list) {
    if (!m_out) throw std::runtime_error("cannot open " + m_path.string());
    m_out << header << '\n';
    for (const auto& f : list) write(f);
    m_out << std::flush;
  }

  /// At every failure the wall reports.
  void add(const shear_wall_failure& wall_failure) {
    shear_wall_failure f = wall_failure;
    f.order = static_cast<int>(m_list->size()) + 1;
    m_list->push_back(f);
    write(f);
    m_out << std::flush;
  }

  void close() {
    m_out.close();
    if (!m_out) throw std::runtime_error("writing " + m_path.string() + " failed");
  }

 private:
  void write(const shear_wall_failure& f) {
    char line[200];
    if (m_with_load)
      std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%.17g,%s,%zu,%s,%.17g,%.17g\n", f.order,
                    f.time, f.displacement * 1e3, f.load * 1e-3, f.kind(), f.id, f.member.c_str(),
                    f.x, f.y);
    else
      std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%s,%zu,%s,%.17g,%.17g\n", f.order, f.time,
                    f.displacement * 1e3, f.kind(), f.id, f.member.c_str(), f.x, f.y);
    m_out << line;
  }

  std::filesystem::path m_path;
  std::ofstream m_out;
  bool m_with_load;
  std::vector<shear_wall_failure>* m_list;
};

/// When to print a progress line: at the first sample at or after every `parts`-th of the
/// run's steps (counted from step 0, so a resumed run prints at the same points); the
/// percentage, elapsed time and ETA of the line from an edem::progress_clock.
class progress {
 public:
  progress(std::uint64_t total, std::uint64_t parts, std::uint64_t step_now,
           std::chrono::steady_clock::time_point start)
      : m_clock(total, step_now, start), m_part(std::max<std::uint64_t>(1, total / parts)) {
    while (m_next < step_now) m_next += m_part;
  }
  /// True (once) when a line is due at `step`.
  bool due(std::uint64_t step) {
    if (step < m_next) return false;
    m_next += m_part;
    return true;
  }
  [[nodiscard]] double percent(std::uint64_t step) const { return m_clock.percent(step); }
  /// s of wall-clock time since `start`.
  [[nodiscard]] double seconds() const { return m_clock.elapsed(); }
  /// s of wall-clock time left at `step`: the time per step of this run so far (a resumed
  /// run counts from the step it resumed at) times the steps left; 0 before the first step.
  [[nodiscard]] double eta(std::uint64_t step) const { return m_clock.eta(step); }

 private:
  edem::progress_clock m_clock;
  std::uint64_t m_part, m_next = 0;
};

// ---------------------------------------------------------------- refusals before a run

/// The shortest drive accepted: a monotonic or cyclic drive reaching its largest displacement
/// in fewer steps than this is refused. The wall's nails slip through their envelope in
/// some ten thousand steps at the defaults (200 mm in 2e6 steps); far fewer steps mean a
/// drive of more than ~0.2 mm per step, a shock that the quasi-static evaluation (docs/
/// method.md section 7) cannot read.
inline constexpr std::uint64_t min_drive_steps = 1000;

/// Refuses (std::invalid_argument, exit code 2) a drive at `rate_mm` [mm/s] whose `steps` to
/// the largest displacement are fewer than min_drive_steps, naming the option and the value.
inline void require_enough_steps(double rate_mm, std::uint64_t steps, double dt) {
  if (steps >= min_drive_steps) return;
  char msg[400];
  std::snprintf(
      msg, sizeof msg,
      "--rate-mm-per-s: %g is too fast: the drive reaches its largest displacement in %llu "
      "steps of %.3g s, expected >= %llu (a quasi-static drive; lower the rate)",
      rate_mm, static_cast<unsigned long long>(steps), dt,
      static_cast<unsigned long long>(min_drive_steps));
  throw std::invalid_argument(msg);
}

/// The particle-damping drag accepted, as a fraction of drag_reference_load: 10 %. The
/// estimate below is the steady drag during the drive: 0.153 kN at the defaults (h 0.01,
/// 10 mm/s; measured 0.151 kN, 1.3 % of the default wall's Pmax of 11.5 kN), with short peaks
/// of 0.60 kN as nails fail. 10 % admits h 0.01 up to ~75 mm/s (50 mm/s is the resume checks'
/// and cyclic_wall's fast rate) and refuses a drag that is a visible part of the load.
inline constexpr double max_drag_fraction = 0.10;
inline constexpr double drag_reference_load = 11.5e3;  ///< N, Pmax of the default wall

/// The drag sum_i C_i v_x,i of the particle dashpots (specimens/shear_wall.hpp) estimated
/// before the run: the wall shearing as a whole at the drive speed `rate` [m/s], each
/// particle moving at rate * y / H (the sill at rest, the beam at the drive speed). Builds
/// the damping coefficients now (model::prepare(), as the first step would).
template <class Wall>
double estimated_drag(Wall& w, double rate) {
  w.model().prepare();
  const auto& pt = w.model().particles();
  const double H = w.params().height;
  double drag = 0;
  for (decltype(pt.size()) i = 0; i < pt.size(); ++i) {
    const double y = pt.position(i)[1];
    drag += pt.damping[static_cast<std::size_t>(i)] * rate * std::clamp(y / H, 0.0, 1.0);
  }
  return drag;
}

/// Refuses a damping factor `h` that makes the estimated drag exceed max_drag_fraction of
/// drag_reference_load at the drive speed `rate_mm` [mm/s], naming both options.
template <class Wall>
void require_small_drag(Wall& w, double h, double rate_mm) {
  const double drag = estimated_drag(w, rate_mm * 1e-3);
  if (drag <= max_drag_fraction * drag_reference_load) return;
  char msg[500];
  std::snprintf(
      msg, sizeof msg,
      "--h: %g with --rate-mm-per-s %g: the particle-damping drag would be about %.3g kN, "
      "more than %.0f %% of the wall's load (%.3g kN, Pmax of the default wall): the "
      "damping, not the wall, would carry the load; lower --h or --rate-mm-per-s",
      h, rate_mm, drag * 1e-3, max_drag_fraction * 100, drag_reference_load * 1e-3);
  throw std::invalid_argument(msg);
}

// ---------------------------------------------------------------- run settings

/// The options that define a run, by name ("--rate-mm-per-s"), with their values as text
/// (numbers in the shortest form that reads back the same): saved in the run record and
/// compared on --resume.
class run_settings {
 public:
  run_settings& add(std::string option, double value) {
    std::array<char, 32> s{};
    const auto r = std::to_chars(s.data(), s.data() + s.size(), value);
    return add(std::move(option), std::string(s.data(), r.ptr));
  }
  run_settings& add(std::string option, int value) {
    return add(std::move(option), std::to_string(value));
  }
  run_settings& add(std::string option, std::string value) {
    m_items.emplace_back(std::move(option), std::move(value));
    return *this;
  }

  void put(edem::io::blob_writer& w) const {
    w.put<std::uint64_t>(m_items.size());
    for (const auto& [option, value] : m_items) w.put_string(option).put_string(value);
  }
  static run_settings get(edem::io::blob_reader& r) {
    run_settings s;
    const auto n = r.get<std::uint64_t>("settings count");
    if (n > r.remaining()) throw edem::io::checkpoint_error("run record: bad settings count");
    for (std::uint64_t k = 0; k < n; ++k) {
      std::string option = r.get_string("setting name");
      s.add(std::move(option), r.get_string("setting value"));
    }
    return s;
  }

  /// Throws std::invalid_argument naming every option whose value differs from the one the
  /// checkpoint `file` was written with (`saved`).
  void require_same_as(const run_settings& saved, const std::filesystem::path& file) const {
    std::string diff;
    const auto note = [&](const std::string& what) { diff += (diff.empty() ? "" : ", ") + what; };
    for (const auto& [option, value] : m_items) {
      const auto* v = saved.find(option);
      if (!v)
        note(option + " (not in the checkpoint)");
      else if (*v != value)
        note(option + " " + *v + " (given: " + value + ")");
    }
    for (const auto& [option, value] : saved.m_items)
      if (!find(option)) note(option + " " + value + " (not an option of this run)");
    if (!diff.empty())
      throw std::invalid_argument("--resume: " + file.string() + " was written with " + diff +
                                  ": resume with the options of the interrupted run");
  }

 private:
  [[nodiscard]] const std::string* find(const std::string& option) const {
    for (const auto& [o, v] : m_items)
      if (o == option) return &v;
    return nullptr;
  }
  std::vector<std::pair<std::string, std::string>> m_items;
};

// ---------------------------------------------------------------- run record

/// An example's run record lists its fields once, for writing and reading alike:
///
///     struct run_record {
///       std::vector<shear_wall_sample> samples;  std::vector<double> power;  double peak = 0;
///       template <class IO> void fields(IO& io) {
///       io.samples(samples).columns({&power}).value(peak); }
///     };

/// Writes a run record (see the file comment): the tag and the settings, the fields, its length.
class record_writer {
 public:
  record_writer(std::string_view tag, const run_settings& settings) {
    m_w.put_string(tag);
    settings.put(m_w);
  }
  record_writer& samples(const std::vector<shear_wall_sample>& ss) {
    m_w.put<std::uint64_t>(ss.size());
    for (const auto& s : ss)
      m_w.put(s.step)
          .put(s.time)
          .put(s.displacement)
          .put(s.angle)
          .put(s.load)
          .put(s.drive)
          .put(s.drag)
          .put(s.left_foot_v)
          .put(s.right_foot_v)
          .put(s.rocking)
          .put(s.actual_angle)
          .put(s.tie_rod_left)
          .put(s.tie_rod_right);
    return *this;
  }
  /// Columns of values recorded with the samples (of the same length).
  record_writer& columns(std::initializer_list<const std::vector<double>*> cols) {
    for (const auto* c : cols) m_w.put_vector(*c);
    return *this;
  }
  record_writer& failures(const std::vector<shear_wall_failure>& fs) {
    m_w.put<std::uint64_t>(fs.size());
    for (const auto& f : fs)
      m_w.put(f.order)
          .put(f.step)
          .put(f.time)
          .put(f.displacement)
          .put(f.load)
          .put(f.is_nail)
          .put<std::uint64_t>(f.id)
          .put(f.x)
          .put(f.y)
          .put(f.deformation)
          .put_string(f.member)
          .put(f.actual_angle);
    return *this;
  }
  record_writer& snapshots(const snapshot_state& s) {
    m_w.put_vector(s.times).put(s.next_step).put(s.last_step);
    return *this;
  }
  template <class T>
  record_writer& value(const T& v) {
    m_w.put(v);
    return *this;
  }
  [[nodiscard]] std::string finish() {
    const std::uint64_t n = m_w.bytes().size();
    m_w.put(n);
    return m_w.bytes();
  }

 private:
  edem::io::blob_writer m_w;
};

/// Reads a run record back, in the order it was written; every inconsistency throws
/// io::checkpoint_error naming the file.
class record_reader {
 public:
  /// `bytes`: the whole record (load_checkpoint's user blob, or peek()'s).
  record_reader(std::string bytes, std::string_view tag, std::filesystem::path file)
      : m_bytes(std::move(bytes)),
        m_file(std::move(file)),
        m_r(body(), m_file.string() + " (run record)") {
    if (m_r.get_string("tag") != tag)
      fail(
          "holds no run record of this program (another example, or another version of its "
          "record)");
    m_settings = run_settings::get(m_r);
  }
  record_reader(const record_reader&) = delete;
  record_reader& operator=(const record_reader&) = delete;

  /// The record at the end of the checkpoint `file`, found without restoring a model.
  static std::string peek(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::in | std::ios::binary);
    if (!in)
      throw edem::io::checkpoint_error("checkpoint '" + file.string() + "': cannot open the file");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto fail = [&] {
      throw edem::io::checkpoint_error(
          "checkpoint '" + file.string() +
          "': no run record at its end (not written by an example, or damaged)");
    };
    const std::size_t size = bytes.size();
    if (size < edem::io::checkpoint_header_size + 16) fail();
    const auto n = u64_at(bytes, size - 8);
    if (n > size - edem::io::checkpoint_header_size - 16) fail();
    const std::size_t begin = size - 8 - static_cast<std::size_t>(n);
    if (u64_at(bytes, begin - 8) != n + 8) fail();  // the user blob's length, in front of it
    return bytes.substr(begin);
  }

  [[nodiscard]] const run_settings& settings() const { return m_settings; }

  record_reader& samples(std::vector<shear_wall_sample>& ss) {
    const auto n = m_r.get<std::uint64_t>("sample count");
    if (n > m_r.remaining()) fail("bad sample count");
    ss.resize(static_cast<std::size_t>(n));
    for (auto& s : ss) {
      s.step = m_r.get<std::uint64_t>("sample step");
      s.time = m_r.get<double>("sample time");
      s.displacement = m_r.get<double>("sample displacement");
      s.angle = m_r.get<double>("sample angle");
      s.load = m_r.get<double>("sample load");
      s.drive = m_r.get<double>("sample drive");
      s.drag = m_r.get<double>("sample drag");
      s.left_foot_v = m_r.get<double>("sample left foot");
      s.right_foot_v = m_r.get<double>("sample right foot");
      s.rocking = m_r.get<double>("sample rocking");
      s.actual_angle = m_r.get<double>("sample actual angle");
      s.tie_rod_left = m_r.get<double>("sample left tie-rod");
      s.tie_rod_right = m_r.get<double>("sample right tie-rod");
    }
    return *this;
  }
  record_reader& columns(std::initializer_list<std::vector<double>*> cols) {
    std::optional<std::size_t> n;
    for (auto* c : cols) {
      *c = m_r.get_vector<double>("recorded column");
      if (n && *n != c->size()) fail("recorded columns of different lengths");
      n = c->size();
    }
    return *this;
  }
  record_reader& failures(std::vector<shear_wall_failure>& fs) {
    const auto n = m_r.get<std::uint64_t>("failure count");
    if (n > m_r.remaining()) fail("bad failure count");
    fs.clear();
    for (std::uint64_t k = 0; k < n; ++k) {
      shear_wall_failure f;
      f.order = m_r.get<int>("failure order");
      f.step = m_r.get<std::uint64_t>("failure step");
      f.time = m_r.get<double>("failure time");
      f.displacement = m_r.get<double>("failure displacement");
      f.load = m_r.get<double>("failure load");
      f.is_nail = m_r.get<bool>("failure kind");
      f.id = static_cast<std::size_t>(m_r.get<std::uint64_t>("failure id"));
      f.x = m_r.get<double>("failure x");
      f.y = m_r.get<double>("failure y");
      f.deformation = m_r.get<double>("failure deformation");
      f.member = m_r.get_string("failure member");
      f.actual_angle = m_r.get<double>("failure actual angle");
      fs.push_back(f);
    }
    return *this;
  }
  record_reader& snapshots(snapshot_state& s) {
    s.times = m_r.get_vector<double>("snapshot times");
    s.next_step = m_r.get<std::uint64_t>("next snapshot step");
    s.last_step = m_r.get<std::uint64_t>("last snapshot step");
    return *this;
  }
  template <class T>
  record_reader& value(T& v) {
    v = m_r.get<T>("run record value");
    return *this;
  }
  /// After the last field: nothing may be left.
  void finish() {
    if (m_r.remaining() != 0) fail(std::to_string(m_r.remaining()) + " bytes left over");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw edem::io::checkpoint_error("checkpoint '" + m_file.string() + "': run record: " + what);
  }

 private:
  static std::uint64_t u64_at(const std::string& bytes, std::size_t at) {
    return edem::io::blob_reader(std::string_view(bytes).substr(at, 8))
        .get<std::uint64_t>("length");
  }
  [[nodiscard]] std::string_view body() const {
    const std::string_view b(m_bytes);
    if (b.size() < 8 || u64_at(m_bytes, b.size() - 8) != b.size() - 8)
      throw edem::io::checkpoint_error("checkpoint '" + m_file.string() +
                                       "': run record: bad length");
    return b.substr(0, b.size() - 8);
  }

  std::string m_bytes;
  std::filesystem::path m_file;
  edem::io::blob_reader m_r;
  run_settings m_settings;
};

// ---------------------------------------------------------------- checkpointing

/// `--checkpoint-every N` and `--resume` of a run writing to OUT: OUT/checkpoint.edem, its
/// run record named `tag` (the example and the version of its record) with `settings`.
class checkpointing {
 public:
  checkpointing(const std::filesystem::path& out, int every, bool resume, std::string_view tag,
                run_settings settings)
      : m_file(out / "checkpoint.edem"),
        m_every(static_cast<std::uint64_t>(std::max(every, 0))),
        m_resume(resume),
        m_tag(tag),
        m_settings(std::move(settings)) {
    if (every < 0) throw std::invalid_argument("option '--checkpoint-every': expected >= 0");
  }

  [[nodiscard]] bool resuming() const { return m_resume; }
  [[nodiscard]] const std::filesystem::path& file() const { return m_file; }
  /// OUT/checkpoint.finished: written when a checkpointed run has finished (all its files
  /// written), removed when a new run starts in OUT; --resume then has nothing to do.
  [[nodiscard]] std::filesystem::path finished_file() const {
    return m_file.parent_path() / "checkpoint.finished";
  }

  /// --resume, before anything is created or written: refuses (std::invalid_argument) a
  /// missing checkpoint or one written with other settings (naming each option that
  /// differs). Returns false if the run in OUT has finished: nothing to resume; the caller
  /// says so and stops, rewriting nothing. Without --resume: true.
  [[nodiscard]] bool check_resume() const {
    if (!m_resume) return true;
    if (!std::filesystem::exists(m_file))
      throw std::invalid_argument(
          "--resume: there is no " + m_file.string() +
          " (a run with --checkpoint-every N and the same --out writes it)");
    if (std::filesystem::exists(finished_file())) return false;
    m_settings.require_same_as(record_reader(record_reader::peek(m_file), m_tag, m_file).settings(),
                               m_file);
    return true;
  }

  /// The message of a --resume on a finished run (the caller prints it and exits with 0).
  [[nodiscard]] std::string finished_message() const {
    std::string line;
    std::ifstream in(finished_file());
    std::getline(in, line);
    return "--resume: the run in " + m_file.parent_path().string() + " has finished (" + line +
           "): nothing to resume, no file rewritten (run without --resume to start it again)";
  }

  /// --resume: restores `model` and `record` (its fields(), see record_writer) from the
  /// checkpoint (check_resume() has checked it first).
  template <class Model, class Record>
  void resume(Model& model, Record& record) const {
    record_reader in(edem::io::load_checkpoint(model, m_file), m_tag, m_file);
    record.fields(in);
    in.finish();
  }

  /// At the end of a checkpointed run, after its last file: writes finished_file().
  template <class Model>
  void mark_finished(const Model& m) const {
    if (m_every == 0) return;
    char line[120];
    std::snprintf(line, sizeof line, "finished at step %llu, t %.6g s\n",
                  static_cast<unsigned long long>(m.step_count()), m.time());
    edem::io::write_file_atomic(finished_file(), line);
  }

  /// Runs `wall` on to its last step, saving the checkpoint (model and `record`) every N
  /// steps short of the last, `curve` flushed first. With `stop_every` > 0, stop() is asked
  /// every stop_every steps (and at the last) whether to end the run there. Returns the
  /// number of steps taken.
  template <class Wall, class OnSample, class OnFailure, class Record>
  std::uint64_t run(Wall& wall, const OnSample& on_sample, const OnFailure& on_failure,
                    edem::io::csv_writer& curve, Record& record, std::uint64_t stop_every = 0,
                    const std::function<bool()>& stop = {}) const {
    const std::uint64_t total = wall.total_steps();
    std::uint64_t steps = 0;
    if (!m_resume) std::filesystem::remove(finished_file());  // a new run in OUT
    while (wall.model().step_count() < total) {
      const std::uint64_t k = wall.model().step_count();
      std::uint64_t next = total;
      for (const auto s : {m_every, stop_every})
        if (s > 0) next = std::min(next, (k / s + 1) * s);
      steps += wall.run(on_sample, on_failure, next - k);
      const std::uint64_t now = wall.model().step_count();
      if (stop_every > 0 && (now % stop_every == 0 || now == total) && stop()) break;
      curve.flush();
      if (m_every > 0 && now % m_every == 0 && now < total) {
        record_writer w(m_tag, m_settings);
        record.fields(w);
        edem::io::save_checkpoint(wall.model(), m_file, w.finish());
      }
    }
    return steps;
  }

 private:
  std::filesystem::path m_file;
  std::uint64_t m_every;
  bool m_resume;
  std::string m_tag;
  run_settings m_settings;
};

/// The line a resumed run prints first (tests/robustness/example_resume.cmake reads it).
template <class Model>
void report_resume(const std::filesystem::path& file, const Model& m, std::size_t samples,
                   std::size_t failures, std::size_t snapshots) {
  std::printf("resumed from %s at step %llu (t %.6g s, %zu samples, %zu failures, %zu snapshots)\n",
              file.string().c_str(), static_cast<unsigned long long>(m.step_count()), m.time(),
              samples, failures, snapshots);
  std::fflush(stdout);
}

}  // namespace edem_examples
