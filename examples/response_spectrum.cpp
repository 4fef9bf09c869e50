// SPDX-License-Identifier: MIT
// Elastic response spectrum of a ground-motion record (analysis/response_spectrum.hpp, the
// piecewise-exact Nigam-Jennings recurrence).
//
//   response_spectrum RECORD --format at2|knet|jma|plain [--units g|gal|m/s^2]
//                     [--component ns|ew|ud] [--damping 0.05] [--periods 0.1,0.2,...]
//                     [--pga-g 0.4] [--out DIR]
//
// Without RECORD a synthetic record is used (filtered noise, seed 1, PGA 0.3 g, 20 s), so
// the program runs out of the box. --units: AT2 defaults to g, JMA to its header (gal),
// K-NET is gal by its scale factor, plain needs it. --pga-g scales the record to that PGA.
// Default periods: 0 and 100 log-spaced values from 0.02 to 5 s.
//
// Writes to --out DIR (default results/response_spectrum/):
//   spectrum.csv   period_s, D_m, PSV_m_per_s, PSA_g
//   spectrum.svg   PSA [g] against period
//   record.csv     time_s, accel_m_per_s2 (the record as used, after scaling)
//   summary.json   record, sampling, PGA, damping, peak of the spectrum
#include <edem_examples/example_main.hpp>
#include <edem_examples/record_options.hpp>

#include <edem/analysis/response_spectrum.hpp>
#include <edem/io/atomic_file.hpp>
#include <edem/io/csv.hpp>
#include <edem/io/ground_motion.hpp>
#include <edem/loading/ground_motion.hpp>
#include <edem/loading/synthetic.hpp>
#include <edem_examples/cli.hpp>
#include <edem_examples/json.hpp>
#include <edem_examples/svg.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

namespace ld = edem::loading;
namespace eio = edem::io;

/// The --periods list: comma-separated periods [s] >= 0, each named as typed when refused.
std::vector<double> parse_list(const std::string& s) {
  std::vector<double> out;
  std::size_t i = 0;
  for (;;) {
    const auto j = s.find(',', i);
    const std::string part = s.substr(i, j == std::string::npos ? std::string::npos : j - i);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || errno == ERANGE || !std::isfinite(v) ||
        v < 0)
      throw std::invalid_argument("--periods: '" + part + "' (in '" + s +
                                  "') is not a period >= 0 [s]");
    out.push_back(v);
    if (j == std::string::npos) break;
    i = j + 1;
  }
  return out;
}

int run(int argc, char** argv) {
  std::optional<std::filesystem::path> record;
  std::optional<eio::record_format> format;
  std::optional<ld::accel_unit> unit;
  eio::jma_component component = eio::jma_component::ns;
  double zeta = 0.05, pga_value = 1.0;
  std::optional<double> pga_g;
  std::vector<double> periods;
  std::string record_text, format_text, unit_text, component_text = "ns", periods_text;
  using edem_examples::cli;
  cli cli(
      "response_spectrum",
      "Elastic response spectrum (peak relative displacement D, pseudo-velocity PSV = w D,\n"
      "pseudo-acceleration PSA = w^2 D) of a ground-motion record, by the Nigam-Jennings\n"
      "recurrence. Without RECORD: a synthetic filtered-noise record (seed 1, PGA 0.3 g, 20 s).",
      "results/response_spectrum");
  cli.positional("RECORD", record_text, "ground-motion record file (default: the synthetic record)")
      .text(
          "format", format_text,
          "at2 (PEER NGA), knet (K-NET/KiK-net ASCII), jma (JMA CSV), plain (time, accel columns; "
          "optional header line); required with RECORD",
          "FORMAT")
      .text("units", unit_text,
            "g, gal or m/s^2 (default: at2 g, jma its header, knet gal; plain: required)", "UNIT")
      .text("component", component_text, "JMA component ns, ew or ud", "ns|ew|ud")
      .option("damping", zeta, "damping ratio [-]",
              cli::below(0, 1).because("the recurrence is for under-damped oscillators"))
      .text("periods", periods_text,
            "comma-separated periods [s] >= 0 (default 0 and 100 log-spaced 0.02..5 s)",
            "T1,T2,...")
      .option("pga-g", pga_value, "scale the record to this PGA [g] first (not given: as read)",
              cli::greater(0))
      .epilog(
          "A RECORD that is not a readable file of its --format is refused naming it (exit code "
          "2).\n");
  if (!cli.parse(argc, argv)) return 0;
  const auto out = cli.out();
  if (!record_text.empty()) record = record_text;
  if (cli.given("format"))
    format = edem_examples::parse_word("--format", format_text, eio::parse_record_format);
  if (cli.given("units"))
    unit = edem_examples::parse_word("--units", unit_text, ld::parse_accel_unit);
  if (cli.given("component")) component = edem_examples::parse_jma_component(component_text);
  if (cli.given("periods")) periods = parse_list(periods_text);
  if (cli.given("pga-g")) pga_g = pga_value;
  if (periods.empty()) {
    periods.push_back(0.0);
    for (int k = 0; k < 100; ++k) periods.push_back(0.02 * std::pow(5.0 / 0.02, k / 99.0));
  }
  ld::ground_motion g;
  if (record) {
    if (!format) throw std::invalid_argument("a RECORD needs --format (at2, knet, jma or plain)");
    g = edem_examples::read_input("RECORD", *record, [&] {
      return eio::read_ground_motion(*record, *format, unit, component);
    });
  } else {
    g = ld::filtered_noise(0.3 * ld::standard_gravity, 20.0, 0.01, 1);
  }
  if (pga_g) g = ld::scaled_to_pga(std::move(g), *pga_g * ld::standard_gravity);
  const auto clock0 = std::chrono::steady_clock::now();
  const auto sp = edem::response_spectrum(g, periods, zeta);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();

  eio::ensure_directory(out);
  std::vector<std::vector<double>> cols(4);
  for (const auto& p : sp) {
    cols[0].push_back(p.period);
    cols[1].push_back(p.D);
    cols[2].push_back(p.PSV);
    cols[3].push_back(p.PSA / ld::standard_gravity);
  }
  eio::write_csv_atomic(out / "spectrum.csv", {"period_s", "D_m", "PSV_m_per_s", "PSA_g"}, cols);
  eio::write_csv_atomic(out / "record.csv", {"time_s", "accel_m_per_s2"}, {g.time, g.accel});

  const auto peak = std::max_element(sp.begin(), sp.end(),
                                     [](const auto& a, const auto& b) { return a.PSA < b.PSA; });
  edem_examples::json_object s;
  s.set("record", g.name)
      .set("samples", g.time.size())
      .set("duration_s", ld::duration(g))
      .set("pga_m_per_s2", ld::pga(g))
      .set("pga_g", ld::pga(g) / ld::standard_gravity)
      .set("damping_ratio", zeta)
      .set("periods", periods.size())
      .set("peak_PSA_g", peak->PSA / ld::standard_gravity)
      .set("period_of_peak_PSA_s", peak->period)
      .set("method", "Nigam-Jennings piecewise-exact recurrence, >= 100 substeps per period")
      .set("elapsed_s", elapsed);
  s.save(out / "summary.json");

  edem_examples::svg_plot plot(
      "Response spectrum of " + g.name + " (damping " + std::to_string(zeta) + ")", "period [s]",
      "pseudo-acceleration PSA [g]");
  plot.add_series("PSA", cols[0], cols[3], {.colour = "#0072b2"});
  plot.annotate(peak->period, peak->PSA / ld::standard_gravity, "peak", "#d55e00");
  plot.set_legend(edem_examples::legend_position::top_right);
  plot.save(out / "spectrum.svg");

  std::printf(
      "response spectrum of %s: %zu samples, PGA %.3f g, damping %.3g, %zu periods in %.3f s\n",
      g.name.c_str(), g.time.size(), ld::pga(g) / ld::standard_gravity, zeta, sp.size(), elapsed);
  std::printf(
      "  peak PSA %.3f g at T = %.3f s\n  wrote %s/{spectrum.csv, spectrum.svg, record.csv, "
      "summary.json}\n",
      peak->PSA / ld::standard_gravity, peak->period, out.string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return edem_examples::guarded_main("response_spectrum", argc, argv, run);
}
