// SPDX-License-Identifier: MIT
// Incremental dynamic analysis (IDA) of the shear wall of examples/wall_earthquake.cpp over a
// suite of ground motions, and its collapse fragility curve: every record scaled to rising
// intensity until the wall collapses, each run an independent case of the ensemble runner
// (ensemble/runner.hpp), on a thread pool, on MPI ranks (ensemble/mpi.hpp) or as a job array.
//
//   wall_ida [--records DIR --format at2|knet|jma|plain [--units U] [--component ns|ew|ud]]
//            [--scales grid|hunt] [--pga-grid G1,G2,...] [--threads N] [--case-range A:B]
//            [--collect] [--list] [--out DIR] ...
//   mpirun -np N wall_ida ...             (when built with MPI)
//
// **Records.** By default a seeded synthetic suite: --n-records records of --record-s s of
// filtered noise (loading/synthetic.hpp, Kanai-Tajimi firm ground, seeds --seed, --seed + 1,
// ...), the envelope stretched to the record length (rise to 15 %, strong motion to 60 %,
// then decaying to 4 % at the end), PGA 1 g. --records DIR reads every regular file of DIR
// (sorted by name) in --format with --units. Each run appends --quiet-s of zero
// acceleration, so the wall settles for the residual drift.
//
// **Intensities.** `--scales grid` (default): every record scaled to each target PGA of
// --pga-grid [g]. `--scales hunt`: hunt-and-fill per record (analysis/hunt_fill.hpp) on the
// target PGA, --hunt-first-g, --hunt-step-g, --hunt-step-increase-g, --hunt-runs (budget per
// record), --hunt-tolerance; run in rounds, one level per record per round. Reported
// intensity measures: PGA and Sa(T1), the 5 %-damped pseudo-spectral acceleration at the
// wall's first period (analysis/response_spectrum.hpp, of the scaled record without the
// quiet tail). T1 is measured on the model, as the first case of the suite: the free vibration
// after a one-cycle 0.4 s sine pulse of 0.1 g (--fv-s s of free vibration), T1 = the mean
// period between upward zero crossings of the top drift; its damping ratio from the
// logarithmic decrement of the peaks is reported too.
//
// **The wall** (make_wall, the one place it is set up): basic_shear_wall<trilinear_with<
// slip_pinching>>, no loading rod, tie-rods on both columns, a --top-mass-kg storey mass
// (2000 kg), particle damping --h 0.00036 (4.9 % of critical in the sway mode; see
// wall_earthquake.cpp), --d3-mm, --cell-mm, --spacing-mm, --nail-spacing-mm as there
// (larger spacings: a quick, coarse wall). The drift is sampled every --sample-ms (1 ms).
//
// **Collapse**: as wall_earthquake: peak drift angle >= 1 / --collapse-angle-inv (1/10 rad)
// or every nail failed. A run stops as soon as it has collapsed (tested every 1000 steps,
// 10 ms); its residual drift is then left empty. Residual drift otherwise: the mean drift
// over the last 1 s of the run.
//
// **Fragility** (analysis/fragility.hpp): per record, the collapse capacity lies between the
// highest intensity that did not collapse and the lowest that did; the lognormal median and
// dispersion are the maximum-likelihood estimate for these interval-censored capacities
// (right-censored for a record that never collapsed), for Sa(T1) and for PGA. Also given:
// the fit with every run an independent Bernoulli trial (Baker 2015).
//
// **Parallel, restart.** Each run is a case with its own file OUT/cases/<id>.case, written
// atomically when it ends; a rerun with the same options skips the cases already there (a
// killed job loses only the runs in flight), and a case file of other settings under the same
// name is refused. --threads N (0: all cores) runs N cases at once; under MPI the cases are
// spread over the ranks, one at a time per rank, rank 0 handing them out as ranks become free
// and writing every file. (The default --threads 0 takes every core of the machine: give a
// job-array task the cores it was allotted.) Job array: --case-range A:B runs only cases A..B-1
// (`--list` shows them; in hunt mode a case is a record, 0 the free vibration), every task into the
// same OUT (or copy the case files together), then `--collect` writes the outputs from all case
// files.
//
// Writes to --out DIR (default results/wall_ida/), from the case files there:
//   ida.csv         record, scale, pga_g, sa_t1_g, peak_drift_rad, residual_drift_rad,
//                   collapsed, nails_failed, first_failure_s, end_s, run_time_s (a row per
//                   finished run, by record and intensity)
//   fragility.json  T1 and how it was measured, the fitted median and dispersion per IM with
//                   the method named, the cases finished out of all
//   ida.svg         the IDA curves (Sa(T1) against peak drift) beside the fitted fragility
//   cases/          a file per finished case
// Exit status 0; 2 bad input (an option, --records or one of its files refused before anything is
// written); 4 if a case failed (the others' results are kept and written); 1 other errors.
#include <edem_examples/example_main.hpp>
#include <edem_examples/record_options.hpp>

#include <edem/analysis/fragility.hpp>
#include <edem/analysis/hunt_fill.hpp>
#include <edem/analysis/response_spectrum.hpp>
#include <edem/ensemble/runner.hpp>
#include <edem/io/atomic_file.hpp>
#include <edem/io/checkpoint.hpp>
#include <edem/io/ground_motion.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/loading/ground_motion.hpp>
#include <edem/loading/synthetic.hpp>
#include <edem/specimens/shear_wall.hpp>
#include <edem/version.hpp>
// The examples' command line, JSON and SVG helpers: used only by parse(), write_fragility()
// and write_figure() below.
#include <edem_examples/cli.hpp>
#include <edem_examples/json.hpp>
#include <edem_examples/svg.hpp>
#if EDEM_EXAMPLE_WITH_MPI
#include <edem/ensemble/mpi.hpp>
#endif

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace {

namespace ld = edem::loading;
namespace eio = edem::io;
namespace ens = edem::ensemble;
using wall_type = edem::specimens::basic_shear_wall<edem::trilinear_with<edem::slip_pinching>>;
constexpr double g0 = ld::standard_gravity;
const double nan_v = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------- the wall

/// Every option of the wall (wall_earthquake's).
struct wall_options {
  double top_mass = 2000;  ///< kg, storey mass on the beam
  double h = 0.00036;      ///< -, particle damping (4.9 % in the sway mode, wall_earthquake.cpp)
  double d3_mm = edem::specimens::shear_wall_params{}.nail_d3 * 1e3;  ///< mm, CN50 D3
  double cell_mm = edem::specimens::shear_wall_params{}.cell * 1e3;   ///< mm, panel cells
  double spacing_mm =
      edem::specimens::shear_wall_params{}.member_spacing * 1e3;  ///< mm, frame particles
  double nail_mm = edem::specimens::shear_wall_params{}.nail_spacing * 1e3;  ///< mm, nails
  double sample_ms = 1.0;  ///< ms between drift samples

  /// The text that identifies the wall in every case's key. Change it with make_wall (the
  /// "set-up" version at least): a stored case is reused only under the same key, so a
  /// wall built differently must not keep the old text.
  [[nodiscard]] std::string describe() const {
    return "wall set-up v2 basic_shear_wall<trilinear_with<slip_pinching>> no-rod tie-rods "
           "bearing=embedment tie-rod=rod top_mass_kg=" +
           num(top_mass) + " h=" + num(h) + " d3_mm=" + num(d3_mm) + " cell_mm=" + num(cell_mm) +
           " spacing_mm=" + num(spacing_mm) + " nail_spacing_mm=" + num(nail_mm) +
           " sample_ms=" + num(sample_ms);
  }
  static std::string num(double v) { return ens::number_text(v); }
};

/// The wall for a run of `duration` s under a ground acceleration: the one place the model
/// is set up.
std::unique_ptr<wall_type> make_wall(const wall_options& w, double duration) {
  edem::specimens::shear_wall_params p;
  p.damping_h = w.h;
  p.nail_d3 = w.d3_mm * 1e-3;
  p.cell = w.cell_mm * 1e-3;
  p.member_spacing = w.spacing_mm * 1e-3;
  p.nail_spacing = w.nail_mm * 1e-3;
  p.loading_rod = false;
  p.tie_rod_right = true;
  p.top_mass = w.top_mass;
  p.duration = duration;
  p.rate = 1.0;  // a sample every record_interval / rate seconds
  p.record_interval = w.sample_ms * 1e-3;
  return std::make_unique<wall_type>(p);
}

/// The response of one run.
struct shake_result {
  double peak = 0;          ///< rad, max |drift| / height
  double residual = nan_v;  ///< rad, mean drift over the last 1 s (NaN if collapsed)
  bool collapsed = false;
  std::size_t nails_failed = 0;
  double first_failure = nan_v;  ///< s
  double end = 0;                ///< s, where the run ended
};

/// Shakes the wall with `g` (as scaled) followed by `quiet` s of rest; stops at collapse.
shake_result shake(const wall_options& w, const ld::ground_motion& g, double quiet,
                   double collapse_angle) {
  const double duration = g.time.back() + quiet;
  auto wall = make_wall(w, duration);
  const auto ag = ld::acceleration_function(g);
  wall->model().set_ground_acceleration(
      [ag](double t) { return edem::vec<double, 2>(ag(t), 0.0); });
  const double H = wall->params().height;
  shake_result r;
  double sum = 0;
  std::size_t n = 0;
  const auto on_sample = [&](const wall_type&, const edem::specimens::shear_wall_sample& s) {
    r.peak = std::max(r.peak, std::abs(s.displacement) / H);
    if (s.time >= duration - 1.0) {
      sum += s.displacement;
      ++n;
    }
  };
  const auto on_failure = [&](const wall_type&, const edem::specimens::shear_wall_failure& f) {
    if (std::isnan(r.first_failure)) r.first_failure = f.time;
    if (f.is_nail) ++r.nails_failed;
  };
  const std::uint64_t total = wall->total_steps();
  while (wall->model().step_count() < total) {
    wall->run(on_sample, on_failure, 1000);
    if (r.peak >= collapse_angle || r.nails_failed == wall->nails().size()) {
      r.collapsed = true;
      break;
    }
  }
  r.end = wall->model().time();
  if (!r.collapsed && n > 0) r.residual = sum / static_cast<double>(n) / H;
  return r;
}

/// The first period measured from a free vibration (see the file comment).
struct free_vibration {
  double period = 0;         ///< s
  double damping_ratio = 0;  ///< -, from the logarithmic decrement
  double amplitude = 0;      ///< rad, first peak of the free vibration
  std::size_t periods = 0;   ///< periods averaged
};

constexpr double fv_pulse_period = 0.4;  // s
constexpr double fv_pulse_g = 0.1;       // g

free_vibration measure_period(const wall_options& w, double free_s) {
  const auto g = ld::sine_pulse(fv_pulse_g * g0, fv_pulse_period, 1, 1e-3, free_s);
  auto wall = make_wall(w, g.time.back());
  const auto ag = ld::acceleration_function(g);
  wall->model().set_ground_acceleration(
      [ag](double t) { return edem::vec<double, 2>(ag(t), 0.0); });
  const double H = wall->params().height;
  std::vector<double> t, d;
  wall->run(
      [&](const wall_type&, const edem::specimens::shear_wall_sample& s) {
        if (s.time > fv_pulse_period) {
          t.push_back(s.time);
          d.push_back(s.displacement / H);
        }
      },
      {});
  double mean = 0;
  for (const double x : d) mean += x;
  mean /= static_cast<double>(std::max<std::size_t>(d.size(), 1));
  std::vector<double> up;     // upward zero crossings of d - mean (interpolated)
  std::vector<double> peaks;  // the largest d - mean between successive upward crossings
  double peak = 0;
  for (std::size_t k = 1; k < d.size(); ++k) {
    const double a = d[k - 1] - mean, b = d[k] - mean;
    if (a < 0 && b >= 0) {
      if (!up.empty()) peaks.push_back(peak);
      up.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-a) / (b - a));
      peak = 0;
    }
    peak = std::max(peak, b);
  }
  if (up.size() < 3)
    throw std::domain_error("free vibration: " + std::to_string(up.size()) +
                            " upward zero crossings in " + std::to_string(free_s) +
                            " s, expected at least 3 (increase --fv-s)");
  const std::size_t m = std::min<std::size_t>(up.size() - 1, 5);
  free_vibration fv;
  fv.period = (up[m] - up[0]) / static_cast<double>(m);
  fv.periods = m;
  fv.amplitude = peaks.front();
  const double delta =
      std::log(peaks.front() / peaks[m - 1]) / static_cast<double>(std::max<std::size_t>(m - 1, 1));
  fv.damping_ratio = m >= 2 && peaks[m - 1] > 0
                         ? delta / std::sqrt(4 * std::acos(-1.0) * std::acos(-1.0) + delta * delta)
                         : nan_v;
  return fv;
}

// ---------------------------------------------------------------- options

struct options {
  wall_options wall;
  std::optional<std::filesystem::path> records;
  std::optional<eio::record_format> format;
  std::optional<ld::accel_unit> unit;
  eio::jma_component component = eio::jma_component::ns;
  int n_records = 10, seed = 1;
  double record_s = 10, quiet_s = 3, collapse_inv = 10, fv_s = 2.5;
  bool hunt = false;
  std::vector<double> pga_grid{0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0};  // g
  edem::hunt_fill_options hunt_options;                                // in g
  int threads = 0;
  std::size_t first = 0, last = std::numeric_limits<std::size_t>::max();
  bool range = false, collect = false, list = false;
  int kill_after = 0;  // test hook: SIGKILL this process after N cases ended
  std::filesystem::path out;
};

std::vector<double> parse_list(const std::string& option, const std::string& text) {
  std::vector<double> v;
  std::vector<std::string> parts{""};
  for (const char c : text) {
    if (c == ',')
      parts.emplace_back();
    else
      parts.back() += c;
  }
  for (const auto& part : parts) {
    double x = 0;
    const auto r = std::from_chars(part.data(), part.data() + part.size(), x);
    if (part.empty() || r.ec != std::errc() || r.ptr != part.data() + part.size() || !(x > 0) ||
        !std::isfinite(x))
      throw std::invalid_argument(option + ": '" + part + "' (in '" + text +
                                  "') is not a number > 0 [g]");
    v.push_back(x);
  }
  std::sort(v.begin(), v.end());
  if (std::adjacent_find(v.begin(), v.end()) != v.end())
    throw std::invalid_argument(option + ": '" + text + "': a level is given twice");
  return v;
}

std::size_t parse_index(const std::string& text, const std::string& what) {
  std::size_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw std::invalid_argument("--case-range: " + what + " '" + text + "' is not an index >= 0");
  return v;
}

/// Parses the command line; false if --help was printed.
bool parse(int argc, char** argv, options& o) {
  auto& w = o.wall;
  auto& h = o.hunt_options;
  h = {.first = 0.25,
       .step = 0.25,
       .step_increase = 0.125,
       .max_runs = 8,
       .tolerance = 0.1,
       .fill_tolerance = 0.25};
  std::string records, format, units, component = "ns", scales = "grid",
                                      pga_grid = "0.5,0.75,1,1.25,1.5,1.75,2", case_range;
  using edem_examples::cli;
  cli cli("wall_ida",
          "Incremental dynamic analysis of the shear wall with a storey mass over a\n"
          "record suite, and its collapse fragility.",
          "results/wall_ida");
  cli.text("records", records, "a folder of record files (default: a seeded synthetic suite)",
           "DIR")
      .text("format", format, "format of the --records files: at2|knet|jma|plain", "FORMAT")
      .text("units", units, "acceleration unit of the --records files: g|gal|m/s^2", "UNIT")
      .text("component", component, "component of JMA records: ns|ew|ud", "ns|ew|ud")
      .option("scales", scales,
              "intensities: every record at each --pga-grid level, or hunt-and-fill",
              {"grid", "hunt"})
      .text("pga-grid", pga_grid, "target PGAs [g], comma-separated, each > 0", "G1,G2,...")
      .text("case-range", case_range, "job array: run cases A..B-1 only", "A:B")
      .flag("collect", o.collect, "write the outputs from the case files only")
      .flag("list", o.list, "list the cases and exit")
      .option("n-records", o.n_records, "synthetic records in the suite", cli::at_least(1))
      .option("record-s", o.record_s, "duration of a synthetic record [s]", cli::greater(0))
      .option("seed", o.seed, "seed of the first synthetic record (then +1, +2, ...)",
              cli::at_least(0))
      .option("quiet-s", o.quiet_s, "zero acceleration appended to every record [s]",
              cli::at_least(0))
      .option("collapse-angle-inv", o.collapse_inv, "collapse at drift angle 1/N rad",
              cli::at_least(1).because("a collapse angle of at most 1 rad"))
      .option("fv-s", o.fv_s, "free vibration measured for T1 [s]",
              cli::at_least(1).because("T1 needs at least 3 zero crossings of the ~0.4 s sway"))
      .option("threads", o.threads, "cases run at once (0: one per core; MPI: one per rank)",
              cli::at_least(0))
      .option("top-mass-kg", w.top_mass, "storey mass on the beam [kg]", cli::at_least(0))
      .option(
          "h", w.h, "particle viscous damping factor h [-]",
          cli::within(0, 1).because("h = 1 is critical damping of a particle on its own springs"))
      .option("d3-mm", w.d3_mm, "CN50 nail fracture slip D3 [mm]", cli::greater(0))
      .option("cell-mm", w.cell_mm, "panel lattice cell size (largest side) [mm]", cli::greater(0))
      .option("spacing-mm", w.spacing_mm, "frame particle spacing (largest) [mm]", cli::greater(0))
      .option("nail-spacing-mm", w.nail_mm, "nail spacing along the panel edges (largest) [mm]",
              cli::greater(0))
      .option("sample-ms", w.sample_ms, "drift sampling interval [ms]", cli::greater(0))
      .option("hunt-first-g", h.first, "hunt-and-fill: first target PGA [g]", cli::greater(0))
      .option("hunt-step-g", h.step, "hunt-and-fill: first step [g]", cli::greater(0))
      .option("hunt-step-increase-g", h.step_increase,
              "hunt-and-fill: growth of the step per run [g]", cli::at_least(0))
      .option("hunt-runs", h.max_runs, "hunt-and-fill: runs per record", cli::at_least(1))
      .option("hunt-tolerance", h.tolerance,
              "hunt-and-fill: collapse bracket width / its upper end", cli::greater(0))
      .option("kill-after", o.kill_after,
              "(tests) kill this process (SIGKILL) after N cases ended; 0: never", cli::at_least(0))
      .epilog(
          "--records DIR: a missing folder, or a file in it that is not a record of --format, is\n"
          "refused naming it (exit code 2). Exit code 4: a case failed (the others are "
          "written).\n");
  if (!cli.parse(argc, argv)) return false;
  o.out = cli.out();
  if (cli.given("records")) {
    o.records = records;
    edem_examples::require_input_directory("--records", *o.records);
  }
  if (cli.given("format"))
    o.format = edem_examples::parse_word("--format", format, eio::parse_record_format);
  if (cli.given("units"))
    o.unit = edem_examples::parse_word("--units", units, ld::parse_accel_unit);
  o.component = edem_examples::parse_jma_component(component);
  o.hunt = scales == "hunt";
  if (cli.given("pga-grid")) o.pga_grid = parse_list("--pga-grid", pga_grid);
  if (cli.given("case-range")) {
    const std::string& v = case_range;
    const auto colon = v.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("--case-range: '" + v + "': expected A:B");
    o.first = parse_index(v.substr(0, colon), "A");
    o.last = parse_index(v.substr(colon + 1), "B");
    if (o.last <= o.first) throw std::invalid_argument("--case-range: '" + v + "': expected A < B");
    o.range = true;
  }
  edem::validate(h);
  if (o.records && !o.format)
    throw std::invalid_argument("--records needs --format (at2, knet, jma or plain)");
  if (o.threads == 0)
    o.threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  return true;
}

// ---------------------------------------------------------------- the suite

struct suite_record {
  std::string name;     ///< CSV-safe
  ld::ground_motion g;  ///< as read / generated
  std::string fingerprint;
};

std::string fingerprint(const ld::ground_motion& g) {
  eio::blob_writer w;
  w.put_vector(g.time).put_vector(g.accel);
  char hex[24];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(eio::ckpt_detail::fnv1a64_of(w.bytes())));
  return hex;
}

std::vector<suite_record> make_records(const options& o) {
  std::vector<suite_record> rs;
  if (o.records) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(*o.records))
      if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty())
      throw std::invalid_argument("--records " + o.records->string() + ": no files in it");
    for (const auto& f : files) {
      suite_record r;
      r.g = edem_examples::read_input("--records file", f, [&] {
        return eio::read_ground_motion(f, *o.format, o.unit, o.component);
      });
      r.name = f.filename().string();
      for (char& c : r.name)
        if (c == ',' || c == '"' || c == '|' || static_cast<unsigned char>(c) < 32) c = '_';
      rs.push_back(std::move(r));
    }
  } else {
    ld::filtered_noise_options fo;
    fo.rise = 0.15 * o.record_s;
    fo.strong_end = 0.6 * o.record_s;
    fo.decay = std::log(25.0) / (0.4 * o.record_s);  // 4 % of the plateau at the end
    for (int k = 0; k < o.n_records; ++k) {
      const int seed = o.seed + k;
      suite_record r;
      r.g = ld::filtered_noise(g0, o.record_s, 0.01, static_cast<std::uint64_t>(seed), fo);
      r.name = "noise_seed" + std::to_string(seed);
      rs.push_back(std::move(r));
    }
  }
  for (auto& r : rs) r.fingerprint = fingerprint(r.g);
  return rs;
}

/// What a case runs: the free vibration, or record `record` at target PGA `level` [g].
struct case_def {
  bool free_vibration = false;
  std::size_t record = 0;
  double level = 0;  ///< g
};

class suite {
 public:
  suite(const options& o, std::vector<suite_record> records)
      : m_o(o), m_records(std::move(records)) {}

  [[nodiscard]] const std::vector<suite_record>& records() const { return m_records; }

  [[nodiscard]] ens::case_spec spec(const case_def& c) const {
    const std::string common = "wall_ida v1|edem " + std::to_string(edem::version_major) + "." +
                               std::to_string(edem::version_minor) + "." +
                               std::to_string(edem::version_patch) + "|" + m_o.wall.describe();
    if (c.free_vibration)
      return {"free_vibration", common + "|free vibration after a " + num(fv_pulse_g) +
                                    " g one-cycle sine pulse of " + num(fv_pulse_period) + " s, " +
                                    num(m_o.fv_s) + " s"};
    const auto& r = m_records[c.record];
    char id[64];
    std::snprintf(id, sizeof id, "r%03zu_pga", c.record);
    return {id + num(c.level), common + "|record " + r.name + " " + r.fingerprint +
                                   "|pga_g=" + num(c.level) + "|quiet_s=" + num(m_o.quiet_s) +
                                   "|collapse_angle_inv=" + num(m_o.collapse_inv)};
  }

  /// The scale factor that brings record r to `level` g.
  [[nodiscard]] double scale(const case_def& c) const {
    return c.level * g0 / ld::pga(m_records[c.record].g);
  }

  [[nodiscard]] ens::row run(const case_def& c) const {
    ens::row row;
    if (c.free_vibration) {
      const auto fv = measure_period(m_o.wall, m_o.fv_s);
      row.add("period_s", fv.period)
          .add("damping_ratio", fv.damping_ratio)
          .add("amplitude_rad", fv.amplitude)
          .add("periods", fv.periods);
      return row;
    }
    const double s = scale(c);
    const auto r =
        shake(m_o.wall, ld::scaled(m_records[c.record].g, s), m_o.quiet_s, 1.0 / m_o.collapse_inv);
    row.add("record", m_records[c.record].name)
        .add("pga_target_g", c.level)
        .add("scale", s)
        .add("peak_drift_rad", r.peak)
        .add("residual_drift_rad", r.residual)
        .add("collapsed", r.collapsed)
        .add("nails_failed", r.nails_failed)
        .add("first_failure_s", r.first_failure)
        .add("end_s", r.end);
    return row;
  }

 private:
  static std::string num(double v) { return ens::number_text(v); }
  const options& m_o;
  std::vector<suite_record> m_records;
};

// ---------------------------------------------------------------- running

/// How cases are run: threads, or MPI ranks.
struct executor {
  int rank = 0, size = 1;
#if EDEM_EXAMPLE_WITH_MPI
  bool mpi = false;
#endif
  template <class Run>
  std::vector<ens::case_outcome> operator()(const std::vector<ens::case_spec>& cases, Run&& fn,
                                            const ens::run_options& ro) const {
#if EDEM_EXAMPLE_WITH_MPI
    if (mpi) return ens::mpi::run(cases, fn, ro);
#endif
    return ens::run(cases, fn, ro);
  }
};

std::string clock_text(double s) {
  if (!std::isfinite(s)) return "-";
  const auto t = static_cast<long long>(std::llround(s));
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%lld:%02lld:%02lld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%lld:%02lld", t / 60, t % 60);
  return b;
}

/// The progress line of a case that ended (rank 0).
void print_progress(const ens::progress_info& p, const std::string& round, bool mpi,
                    int kill_after) {
  const auto& o = *p.outcome;
  std::string what;
  if (o.state == ens::case_state::failed) {
    what = "FAILED: " + o.error;
  } else if (const auto* c = o.result.find("collapsed")) {
    char b[96];
    std::snprintf(b, sizeof b, "%s, peak %.4f rad", *c == "1" ? "collapsed" : "standing",
                  o.result.number("peak_drift_rad"));
    what = b;
  } else {
    char b[96];
    std::snprintf(b, sizeof b, "T1 %.4f s", o.result.number("period_s"));
    what = b;
  }
  const std::string where = mpi ? " on rank " + std::to_string(o.rank) : "";
  std::fprintf(stderr, "wall_ida: %s[%3zu/%3zu] %-22s %s  (%.1f s%s)  elapsed %s, ETA %s\n",
               round.c_str(), p.ended, p.to_run, p.spec->id.c_str(), what.c_str(), o.run_time_s,
               where.c_str(), clock_text(p.elapsed_s).c_str(), clock_text(p.eta_s).c_str());
  if (kill_after > 0 && p.ended >= static_cast<std::size_t>(kill_after)) {
    std::fflush(stderr);
#ifdef SIGKILL
    std::raise(SIGKILL);
#endif
    std::_Exit(137);
  }
}

struct suite_result {
  std::vector<case_def> defs;
  std::vector<ens::case_spec> specs;
  std::vector<ens::case_outcome> outcomes;
  std::size_t failed = 0;
};

/// Runs (or with --collect only reads) the suite: one round for a grid, rounds of one level
/// per record for hunt-and-fill.
suite_result run_suite(const options& o, const suite& s, const executor& ex) {
  suite_result res;
  const std::size_t nr = s.records().size();
  ens::run_options ro;
  ro.dir = o.out / "cases";
  ro.threads = o.threads;
  std::string round;
  if (ex.rank == 0)
    ro.on_case_end = [&](const ens::progress_info& p) {
      print_progress(p, round, ex.size > 1, o.kill_after);
    };
  const auto execute = [&](const std::vector<case_def>& defs, std::size_t first, std::size_t last) {
    std::vector<ens::case_spec> specs;
    for (const auto& d : defs) specs.push_back(s.spec(d));
    std::vector<ens::case_outcome> out;
    if (o.collect) {
      out = ens::collect(specs, ro.dir);
    } else {
      ro.first = first;
      ro.last = last;
      out = ex(
          specs, [&](std::size_t k) { return s.run(defs[k]); }, ro);
    }
    for (std::size_t k = 0; k < defs.size(); ++k) {
      res.failed += out[k].state == ens::case_state::failed ? 1 : 0;
      res.defs.push_back(defs[k]);
      res.specs.push_back(specs[k]);
      res.outcomes.push_back(out[k]);
    }
    return out;
  };
  if (!o.hunt) {
    std::vector<case_def> defs{{.free_vibration = true}};
    for (std::size_t r = 0; r < nr; ++r)
      for (const double level : o.pga_grid)
        defs.push_back({.free_vibration = false, .record = r, .level = level});
    if (o.list) {
      for (std::size_t k = 0; k < defs.size(); ++k)
        std::printf("%zu %s\n", k, s.spec(defs[k]).id.c_str());
      return res;
    }
    execute(defs, o.first, o.last);
    return res;
  }
  // hunt-and-fill: case (unit) 0 is the free vibration, 1 + r record r
  if (o.list) {
    std::printf("0 free_vibration\n");
    for (std::size_t r = 0; r < nr; ++r)
      std::printf("%zu %s (hunt-and-fill)\n", r + 1, s.records()[r].name.c_str());
    return res;
  }
  const auto selected = [&](std::size_t unit) { return unit >= o.first && unit < o.last; };
  std::vector<std::vector<edem::hunt_fill_run>> history(nr);
  std::vector<bool> active(nr);
  for (std::size_t r = 0; r < nr; ++r) active[r] = selected(r + 1);
  for (int k = 1;; ++k) {
    std::vector<case_def> defs;
    if (k == 1 && selected(0)) defs.push_back({.free_vibration = true});
    for (std::size_t r = 0; r < nr; ++r) {
      if (!active[r]) continue;
      if (const auto next = edem::hunt_fill_next(history[r], o.hunt_options))
        defs.push_back({.free_vibration = false, .record = r, .level = *next});
      else
        active[r] = false;
    }
    if (defs.empty()) break;
    round = "round " + std::to_string(k) + " ";
    const auto out = execute(defs, 0, defs.size());
    for (std::size_t j = 0; j < defs.size(); ++j) {
      if (defs[j].free_vibration) continue;
      const auto r = defs[j].record;
      if (out[j].done())
        history[r].push_back({defs[j].level, out[j].result.text("collapsed") == "1"});
      else
        active[r] = false;  // failed, or (collect) not run yet: the record stops here
    }
  }
  return res;
}

// ---------------------------------------------------------------- outputs

/// One finished run with its intensities.
struct ida_point {
  std::size_t record = 0;
  double level = 0, scale = 0, pga = 0, sa = nan_v;  ///< g
  double peak = 0, residual = nan_v;                 ///< rad
  bool collapsed = false;
  const ens::case_outcome* outcome = nullptr;
};

struct fit_result {
  std::string im, method;
  std::optional<edem::lognormal_fragility> fit;
  std::string why_not;  ///< when there is no fit
  std::size_t records = 0, collapsed = 0;
};

fit_result fit_capacities(const std::vector<ida_point>& pts, std::size_t nr, bool sa,
                          std::string im) {
  fit_result f;
  f.im = std::move(im);
  f.method =
      "maximum likelihood, lognormal collapse capacities per record, interval-censored between the "
      "highest intensity that did not collapse and the lowest that did (right-censored if the "
      "record "
      "never collapsed, left-censored if it collapsed at its lowest); analysis/fragility.hpp "
      "fit_capacities";
  std::vector<edem::capacity_interval> caps;
  for (std::size_t r = 0; r < nr; ++r) {
    std::vector<edem::collapse_trial> t;
    for (const auto& p : pts)
      if (p.record == r) t.push_back({sa ? p.sa : p.pga, p.collapsed});
    if (t.empty()) continue;
    caps.push_back(edem::capacity_of(t));
    f.collapsed += std::isfinite(caps.back().upper) ? 1 : 0;
  }
  f.records = caps.size();
  try {
    if (caps.empty()) throw std::domain_error("no finished run");
    f.fit = edem::fit_capacities(caps);
  } catch (const std::domain_error& e) {
    f.why_not = e.what();
  }
  return f;
}

fit_result fit_trials(const std::vector<ida_point>& pts, bool sa, std::string im) {
  fit_result f;
  f.im = std::move(im);
  f.method =
      "maximum likelihood, every run an independent Bernoulli trial at its intensity (Baker 2015); "
      "analysis/fragility.hpp fit_trials";
  std::vector<edem::collapse_trial> t;
  for (const auto& p : pts) {
    t.push_back({sa ? p.sa : p.pga, p.collapsed});
    f.collapsed += p.collapsed ? 1 : 0;
  }
  f.records = t.size();
  try {
    if (t.empty()) throw std::domain_error("no finished run");
    f.fit = edem::fit_trials(t);
  } catch (const std::domain_error& e) {
    f.why_not = e.what();
  }
  return f;
}

void write_ida_csv(const std::filesystem::path& file, const std::vector<ida_point>& pts,
                   const suite& s) {
  std::string text =
      "record,scale,pga_g,sa_t1_g,peak_drift_rad,residual_drift_rad,collapsed,nails_failed,"
      "first_failure_s,end_s,run_time_s\n";
  const auto num = [](double v) { return ens::number_text(v); };
  for (const auto& p : pts) {
    const auto& r = p.outcome->result;
    text += s.records()[p.record].name + "," + num(p.scale) + "," + num(p.pga) + "," + num(p.sa) +
            "," + num(p.peak) + "," + num(p.residual) + "," + (p.collapsed ? "1" : "0") + "," +
            r.text("nails_failed") + "," + r.text("first_failure_s") + "," + r.text("end_s") + "," +
            num(p.outcome->run_time_s) + "\n";
  }
  eio::write_file_atomic(file, text);
}

edem_examples::json_object fit_json(const fit_result& f) {
  edem_examples::json_object j;
  j.set("im", f.im)
      .set("method", f.method)
      .set("records_or_runs", f.records)
      .set("collapsed", f.collapsed);
  if (f.fit) {
    j.set("median", f.fit->median)
        .set("dispersion", f.fit->dispersion)
        .set("log_likelihood", f.fit->log_likelihood)
        .set("dispersion_at_lower_bound", f.fit->dispersion_at_bound);
  } else {
    j.set_null("median").set_null("dispersion").set("no_fit", f.why_not);
  }
  return j;
}

void write_fragility(const std::filesystem::path& file, const options& o,
                     const std::optional<ens::row>& fv, const std::vector<fit_result>& fits,
                     std::size_t done, std::size_t total, double run_time) {
  edem_examples::json_object j;
  j.set("complete", done == total).set("cases_finished", done).set("cases", total);
  if (fv) {
    j.set("first_period_s", fv->number("period_s"));
    const double z = fv->number("damping_ratio");
    if (std::isfinite(z)) j.set("first_mode_damping_ratio", z);
    j.set("first_period_method", "free vibration of the model after a one-cycle sine pulse (" +
                                     ens::number_text(fv_pulse_g) + " g, " +
                                     ens::number_text(fv_pulse_period) +
                                     " s): mean period between upward zero "
                                     "crossings of the top drift over " +
                                     fv->text("periods") +
                                     " periods; damping ratio from the "
                                     "logarithmic decrement of the peaks")
        .set("free_vibration_amplitude_rad", fv->number("amplitude_rad"));
  } else {
    j.set_null("first_period_s");
  }
  j.set("collapse_criterion",
        "peak drift angle >= 1/" + ens::number_text(o.collapse_inv) + " rad, or every nail failed")
      .set("scaling", o.hunt ? "hunt-and-fill on the target PGA" : "fixed grid of target PGAs");
  j.set("fragility", fit_json(fits[0]));
  std::vector<edem_examples::json_object> alt;
  for (std::size_t k = 1; k < fits.size(); ++k) alt.push_back(fit_json(fits[k]));
  j.set("other_fits", alt);
  j.set("sum_of_case_run_times_s", run_time);
  j.save(file);
}

/// ida.svg: the IDA curves beside the fragility (two plots side by side in one SVG).
void write_figure(const std::filesystem::path& file, const std::vector<ida_point>& pts,
                  const suite& s, const fit_result& fit, const fit_result& trials, bool sa,
                  double collapse) {
  const std::size_t nr = s.records().size();
  const char* im = sa ? "Sa(T1, 5 %) [g]" : "PGA [g]";
  edem_examples::svg_plot curves("IDA curves, " + std::to_string(nr) + " records (flat: collapse)",
                                 "peak drift angle [rad]", im);
  curves.set_legend(edem_examples::legend_position::none);
  double xmax = collapse * 1.3, ymax = 0;  // ymax: the highest intensity drawn
  for (std::size_t r = 0; r < nr; ++r) {
    std::vector<std::pair<double, double>> up;  // (im, drift) up to the first collapse
    const ida_point* first_collapse = nullptr;
    for (const auto& p : pts)
      if (p.record == r && p.collapsed &&
          (!first_collapse || (sa ? p.sa < first_collapse->sa : p.pga < first_collapse->pga)))
        first_collapse = &p;
    const double cap = first_collapse ? (sa ? first_collapse->sa : first_collapse->pga) : nan_v;
    for (const auto& p : pts) {
      if (p.record != r || p.collapsed) continue;
      const double x = sa ? p.sa : p.pga;
      if (std::isnan(cap) || x < cap) up.emplace_back(x, p.peak);
    }
    std::sort(up.begin(), up.end());
    std::vector<double> x{0}, y{0};
    for (const auto& [i, d] : up) {
      x.push_back(d);
      y.push_back(i);
      ymax = std::max(ymax, i);
    }
    if (first_collapse) {  // the collapsed run at its (stopping) drift, then the flatline
      x.push_back(std::min(first_collapse->peak, xmax));
      y.push_back(cap);
      x.push_back(xmax);
      y.push_back(cap);
      ymax = std::max(ymax, cap);
    }
    curves.add_series(
        s.records()[r].name, x, y,
        {.colour = "", .line_width = 1.5, .line = true, .markers = true, .marker_radius = 2.5});
  }
  curves.add_vline(collapse, "collapse", "#d55e00");
  curves.set_x_range(0, xmax);
  if (ymax > 0) curves.set_y_range(0, ymax * 1.05);

  edem_examples::svg_plot frag("Collapse fragility", im, "P(collapse)");
  frag.set_y_range(0, 1);
  // to where the fitted curve is nearly 1 (2.5 dispersions above the median: P = 0.994)
  const double frag_max =
      1.05 * std::max(ymax, fit.fit ? fit.fit->median * std::exp(2.5 * fit.fit->dispersion) : 0.0);
  if (frag_max > 0) {
    std::vector<double> x, yc, yt;
    for (int k = 0; k <= 200; ++k) {
      const double v = frag_max * k / 200.0;
      x.push_back(v);
      yc.push_back(fit.fit ? fit.fit->probability(v) : nan_v);
      yt.push_back(trials.fit ? trials.fit->probability(v) : nan_v);
    }
    if (fit.fit)
      frag.add_series("lognormal ML, capacities (median " +
                          ens::number_text(std::round(fit.fit->median * 1000) / 1000) + ", beta " +
                          ens::number_text(std::round(fit.fit->dispersion * 1000) / 1000) + ")",
                      x, yc, {.colour = "#0072b2"});
    if (trials.fit)
      frag.add_series("lognormal ML, runs as trials", x, yt,
                      {.colour = "#999999", .line_width = 1.5, .dashed = true});
    frag.set_x_range(0, frag_max);
  }
  // the records' capacities (bracket middles) at plotting positions (i - 0.5) / n
  std::vector<double> cx, cy;
  {
    std::vector<double> mids;
    for (std::size_t r = 0; r < nr; ++r) {
      std::vector<edem::collapse_trial> t;
      for (const auto& p : pts)
        if (p.record == r) t.push_back({sa ? p.sa : p.pga, p.collapsed});
      if (t.empty()) continue;
      const auto c = edem::capacity_of(t);
      if (std::isfinite(c.upper))
        mids.push_back(c.lower > 0 ? std::sqrt(c.lower * c.upper) : c.upper);
      else
        mids.push_back(std::numeric_limits<double>::infinity());
    }
    std::sort(mids.begin(), mids.end());
    for (std::size_t i = 0; i < mids.size(); ++i)
      if (std::isfinite(mids[i])) {
        cx.push_back(mids[i]);
        cy.push_back((static_cast<double>(i) + 0.5) / static_cast<double>(mids.size()));
      }
  }
  frag.add_series("records' collapse capacities (bracket middles)", cx, cy,
                  {.colour = "#d55e00", .line = false, .markers = true, .marker_radius = 4});
  frag.set_legend(edem_examples::legend_position::bottom_right);

  // two plots side by side: each keeps its own coordinates inside a translated group
  const auto inner = [](std::string svg, const std::string& suffix) {
    std::string::size_type at = 0;
    const std::string id = "edem-plot-area";
    while ((at = svg.find(id, at)) != std::string::npos) {
      svg.insert(at + id.size(), suffix);
      at += id.size() + suffix.size();
    }
    return svg;
  };
  std::string out =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1440\" height=\"480\" viewBox=\"0 0 1440 "
      "480\">\n";
  out += "<g>\n" + inner(curves.render(), "-ida") + "</g>\n";
  out += "<g transform=\"translate(720 0)\">\n" + inner(frag.render(), "-fragility") +
         "</g>\n</svg>\n";
  eio::write_file_atomic(file, out);
}

/// Reads the results and writes ida.csv, fragility.json and ida.svg (rank 0).
void write_outputs(const options& o, const suite& s, const suite_result& res) {
  std::optional<ens::row> fv;
  std::vector<ida_point> pts;
  std::size_t done = 0;
  double run_time = 0;
  for (std::size_t k = 0; k < res.defs.size(); ++k) {
    const auto& out = res.outcomes[k];
    if (!out.done()) continue;
    ++done;
    run_time += out.run_time_s;
    if (res.defs[k].free_vibration) {
      fv = out.result;
      continue;
    }
    ida_point p;
    p.record = res.defs[k].record;
    p.level = res.defs[k].level;
    p.scale = out.result.number("scale");
    p.peak = out.result.number("peak_drift_rad");
    p.residual = out.result.number("residual_drift_rad");
    p.collapsed = out.result.text("collapsed") == "1";
    p.outcome = &out;
    pts.push_back(p);
  }
  // intensities: linear in the scale for a given record
  const double T1 = fv ? fv->number("period_s") : nan_v;
  std::map<std::size_t, std::pair<double, double>>
      unit;  // record -> (PGA, Sa(T1)) at scale 1 [m/s^2]
  for (const auto& p : pts) {
    if (unit.count(p.record)) continue;
    const auto& g = s.records()[p.record].g;
    const double periods[] = {T1};
    unit[p.record] = {ld::pga(g),
                      std::isfinite(T1) ? edem::response_spectrum(g, periods, 0.05)[0].PSA : nan_v};
  }
  for (auto& p : pts) {
    p.pga = p.scale * unit[p.record].first / g0;
    p.sa = p.scale * unit[p.record].second / g0;
  }
  std::sort(pts.begin(), pts.end(), [](const ida_point& a, const ida_point& b) {
    return a.record != b.record ? a.record < b.record : a.level < b.level;
  });
  const std::size_t nr = s.records().size();
  const bool sa = std::isfinite(T1);
  std::vector<fit_result> fits;
  char t1[64];
  std::snprintf(t1, sizeof t1, "Sa(T1 = %.4g s, 5 %%) [g]", T1);
  if (sa) fits.push_back(fit_capacities(pts, nr, true, t1));
  fits.push_back(fit_capacities(pts, nr, false, "PGA [g]"));
  if (sa) fits.push_back(fit_trials(pts, true, t1));
  fits.push_back(fit_trials(pts, false, "PGA [g]"));
  write_ida_csv(o.out / "ida.csv", pts, s);
  write_fragility(o.out / "fragility.json", o, fv, fits, done, res.defs.size(), run_time);
  write_figure(o.out / "ida.svg", pts, s, fits[0], fits[sa ? 2 : 1], sa, 1.0 / o.collapse_inv);

  std::printf("wall_ida: %zu of %zu cases finished%s", done, res.defs.size(),
              done == res.defs.size() ? "" : " (partial)");
  if (fv) std::printf("; T1 = %.4f s", T1);
  std::printf("\n");
  for (std::size_t k = 0; k < (sa ? 2U : 1U); ++k) {
    const auto& f = fits[k];
    if (f.fit)
      std::printf(
          "  fragility %s: median %.4g, dispersion %.4g (%zu records, %zu collapsed; ML, "
          "interval-censored "
          "capacities)%s\n",
          f.im.c_str(), f.fit->median, f.fit->dispersion, f.records, f.collapsed,
          f.fit->dispersion_at_bound ? " [dispersion at its lower bound]" : "");
    else
      std::printf("  fragility %s: no fit (%s)\n", f.im.c_str(), f.why_not.c_str());
  }
  std::printf("  wrote %s/{ida.csv, fragility.json, ida.svg}\n", o.out.string().c_str());
}

int run(int argc, char** argv, const executor& ex) {
  options o;
  if (!parse(argc, argv, o)) return 0;
  if (o.list && ex.rank != 0) return 0;  // one list, from rank 0
  const suite s(o, make_records(o));
  if (!o.list && ex.rank == 0) {
    eio::ensure_directory(o.out);
    std::fprintf(
        stderr, "wall_ida: %zu records, %s, %s; %s\n", s.records().size(),
        o.hunt ? "hunt-and-fill" : (std::to_string(o.pga_grid.size()) + " target PGAs").c_str(),
        o.collect     ? "collecting the case files"
        : ex.size > 1 ? (std::to_string(ex.size) + " MPI ranks").c_str()
                      : (std::to_string(o.threads) + " threads").c_str(),
        o.range ? ("cases " + std::to_string(o.first) + ":" + std::to_string(o.last)).c_str()
                : "all cases");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const suite_result res = run_suite(o, s, ex);
  if (o.list || ex.rank != 0) return res.failed > 0 ? 4 : 0;
  write_outputs(o, s, res);
  const double wall_clock =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("  %.1f s wall-clock%s\n", wall_clock, res.failed ? "" : "");
  if (res.failed > 0) {
    std::fprintf(stderr, "wall_ida: %zu case(s) failed:\n", res.failed);
    for (std::size_t k = 0; k < res.outcomes.size(); ++k)
      if (res.outcomes[k].state == ens::case_state::failed)
        std::fprintf(stderr, "  %s: %s\n", res.specs[k].id.c_str(), res.outcomes[k].error.c_str());
    return 4;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
#if EDEM_EXAMPLE_WITH_MPI
  edem::ensemble::mpi::session mpi(argc, argv);
  executor ex{.rank = mpi.rank(), .size = mpi.size(), .mpi = true};
  const int rc = edem_examples::guarded_main("wall_ida", argc, argv,
                                             [&](int c, char** v) { return run(c, v, ex); });
  if ((rc == 1 || rc == 2) && mpi.size() > 1)
    mpi.abort(rc);  // a rank that stopped must not leave others waiting
  return rc;
#else
  const executor ex;
  return edem_examples::guarded_main("wall_ida", argc, argv,
                                     [&](int c, char** v) { return run(c, v, ex); });
#endif
}
