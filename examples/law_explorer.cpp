// SPDX-License-Identifier: MIT
// The law explorer: one of edem's spring laws driven through a deformation history, as a
// slip test or a joint test drives a specimen (analysis/law_explorer.hpp, drive_law). The
// curve a researcher lays over a joint test before using a law in a model.
//
//   law_explorer [--law cn50|cn50-elastic|cn50-pinching|c120|c120-elastic|c120-pinching|bearing]
//                [--path cyclic|monotonic] [--max-mm 20] [--step-mm 0.05] [--cycles 1] [--out DIR]
//
// Laws (parameters from params/paper.hpp, Tables 1 and 2 of the paper, and params/timber.hpp):
//   cn50            trilinear CN50 nail, fracture at D3 = 25 mm, loading = unloading on the
//                   envelope (the paper's monotonic law)
//   cn50-elastic    the same envelope, unloading along the initial stiffness
//   cn50-pinching   the same envelope with the pinched slip hysteresis of nailed joints
//   c120            pentalinear C120 frame joint (tension positive), fracture at D3
//   c120-elastic, c120-pinching   as for the nail
//   bearing         compression-only end-grain bearing of a column on a sill (negative is
//                   compression), with permanent set
// Paths: `monotonic` from 0 to --max-mm (negative --max-mm pushes the other way); `cyclic`
// fully reversed cycles (--cycles at each amplitude) at 1/8, 1/4, 1/2, 3/4 and 1 of --max-mm,
// then back to 0. Samples every --step-mm.
//
// Writes to --out DIR (default results/law_explorer/):
//   law.csv   deformation_mm, force_kN, energy_J (energy only for laws that state one)
//   law.svg   force against deformation, the fracture point marked
#include <edem_examples/cli.hpp>
#include <edem_examples/example_main.hpp>
#include <edem_examples/svg.hpp>

#include <edem/analysis/law_explorer.hpp>
#include <edem/io/atomic_file.hpp>
#include <edem/io/csv.hpp>
#include <edem/laws/bearing.hpp>
#include <edem/laws/hysteresis.hpp>
#include <edem/laws/pentalinear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>
#include <edem/params/timber.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::vector<double> make_path(const std::string& kind, double max, double step, int cycles) {
  if (kind == "monotonic") return edem::monotonic_path<double>(max, step);
  std::vector<double> amplitudes;
  for (const double f : {0.125, 0.25, 0.5, 0.75, 1.0}) amplitudes.push_back(f * std::abs(max));
  return edem::reversed_cyclic_path<double>(amplitudes, cycles, step);
}

edem::law_curve<double> drive(const std::string& law, const std::vector<double>& d) {
  using namespace edem;
  const auto cn50 = paper::cn50<double>();
  const auto c120 = paper::c120<double>();
  if (law == "cn50") return drive_law<trilinear>(cn50, d);
  if (law == "cn50-elastic") return drive_law<trilinear_with<elastic_unloading>>(cn50, d);
  if (law == "cn50-pinching") return drive_law<trilinear_with<slip_pinching>>(cn50, d);
  if (law == "c120") return drive_law<pentalinear>(c120, d);
  if (law == "c120-elastic") return drive_law<pentalinear_with<elastic_unloading>>(c120, d);
  if (law == "c120-pinching") return drive_law<pentalinear_with<slip_pinching>>(c120, d);
  return drive_law<bearing>(timber::end_bearing({}), d);
}

int run(int argc, char** argv) {
  std::string law = "cn50-pinching", kind = "cyclic";
  double max_mm = 20.0, step_mm = 0.05;
  int cycles = 1;
  edem_examples::cli cli("law_explorer",
                         "Drives one of edem's spring laws through a deformation history and\n"
                         "writes the force-deformation curve (CSV and SVG).",
                         "results/law_explorer");
  cli.option("law", law, "the law and its parameters",
             {"cn50", "cn50-elastic", "cn50-pinching", "c120", "c120-elastic", "c120-pinching",
              "bearing"})
      .option("path", kind, "deformation history", {"cyclic", "monotonic"})
      .option("max-mm", max_mm, "largest deformation of the path [mm]",
              edem_examples::cli::within(-1000, 1000))
      .option("step-mm", step_mm, "deformation between samples [mm]",
              edem_examples::cli::within(1e-4, 100))
      .option("cycles", cycles, "cycles at each amplitude of the cyclic path",
              edem_examples::cli::within(1, 100));
  if (!cli.parse(argc, argv)) return 0;
  if (max_mm == 0.0)
    throw std::invalid_argument("--max-mm: 0: expected a non-zero deformation [mm]");
  if (step_mm > std::abs(max_mm))
    throw std::invalid_argument("--step-mm: " + edem_examples::cli::show(step_mm) +
                                " is larger than |--max-mm|: expected a step within the path [mm]");

  const auto d = make_path(kind, max_mm * 1e-3, step_mm * 1e-3, cycles);
  const auto r = drive(law, d);

  std::vector<double> d_mm(d.size()), P_kN(d.size());
  for (std::size_t k = 0; k < d.size(); ++k) {
    d_mm[k] = r.deformation[k] * 1e3;
    P_kN[k] = r.force[k] * 1e-3;
  }
  const auto out = cli.out();
  edem::io::ensure_directory(out);
  if (r.energy.empty())
    edem::io::write_csv_atomic(out / "law.csv", {"deformation_mm", "force_kN"}, {d_mm, P_kN});
  else
    edem::io::write_csv_atomic(out / "law.csv", {"deformation_mm", "force_kN", "energy_J"},
                               {d_mm, P_kN, r.energy});

  edem_examples::svg_plot plot(law + ", " + kind + " path", "deformation [mm]", "force [kN]");
  plot.add_series(law, d_mm, P_kN);
  plot.set_legend(edem_examples::legend_position::none);
  if (r.broken_at != edem::law_curve<double>::npos)
    plot.annotate(d_mm[r.broken_at], 0.0,
                  "fracture at " + std::to_string(d_mm[r.broken_at]).substr(0, 5) + " mm");
  edem::io::write_file_atomic(out / "law.svg", plot.render());

  double peak = 0;
  for (const double p : P_kN) peak = std::max(peak, std::abs(p));
  std::printf(
      "law_explorer: %s on a %s path, %zu samples, peak |P| %.3f kN%s\n  wrote %s/{law.csv, "
      "law.svg}\n",
      law.c_str(), kind.c_str(), d.size(), peak,
      r.broken_at != edem::law_curve<double>::npos ? ", broken" : "", out.string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return edem_examples::guarded_main("law_explorer", argc, argv, run);
}
