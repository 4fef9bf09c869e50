// SPDX-License-Identifier: MIT
// Soak run (opt-in: the `soak` preset, ctest label soak): the full default shear wall,
// rebuilt and driven to the end again and again for --seconds (default 240 s), with the
// long-run machinery on (curve written incrementally, a checkpoint saved every 20000 steps),
// sampling the process's resident memory every 10 s. Runs for at least --seconds and
// finishes the wall in progress, and always drives at least two walls (the first is the
// warm-up the others are compared with). Passes when the resident set after the first
// wall (the warm-up: allocator pools, first-touch pages) grows by less than 0.5 MiB + 1 %
// over the rest of the run: a leak of one small allocation per step (~1e5 steps/s) or of
// one checkpoint's bytes per checkpoint (~5 per s) exceeds that within the first minute.
// Measured (g++ 12 -O2, 2 shared cores): 90 s, 5 walls, 1e7 steps, 505 checkpoints,
// resident 4.33 MiB after the first wall, 4.34 MiB at the end.
//
// (A .cc file on purpose: tests/CMakeLists.txt compiles every tests/**/*.cpp into
// edem_tests, and this program has its own main.)
#include <edem/io/checkpoint.hpp>
#include <edem/io/csv.hpp>
#include <edem/specimens/shear_wall.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>  // sysconf: the soak run reads /proc, i.e. Linux only

namespace {

/// Resident set size [bytes] from /proc/self/statm (second field, in pages).
double resident_bytes() {
  std::ifstream in("/proc/self/statm");
  long long size = 0, resident = 0;
  in >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 240;
  if (argc == 3 && std::string(argv[1]) == "--seconds") seconds = std::atof(argv[2]);
  if (!(seconds > 0)) {
    std::fprintf(stderr, "usage: soak_shear_wall [--seconds S]\n");
    return 2;
  }
  const auto dir = std::filesystem::temp_directory_path() / "edem_soak";
  std::filesystem::create_directories(dir);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

  double base = 0, peak = 0;
  std::uint64_t total_steps = 0;
  int walls = 0, checkpoints = 0;
  std::printf("%8s %6s %12s %10s\n", "time_s", "wall", "steps", "rss_MiB");
  double next_report = 0;
  while (elapsed() < seconds || walls < 2) {
    edem::specimens::shear_wall wall{edem::specimens::shear_wall_params{}};
    edem::io::csv_writer curve(dir / "curve.csv", {"time_s", "displacement_mm", "load_kN"});
    auto on_sample = [&](const edem::specimens::shear_wall& w, const edem::specimens::shear_wall_sample& s) {
      curve.row(s.time, s.displacement * 1e3, s.load * 1e-3);
      if (w.model().step_count() % 20000 == 0) {
        edem::io::save_checkpoint(w.model(), dir / "soak.ckpt", "soak");
        ++checkpoints;
      }
      if (elapsed() >= next_report) {
        const double rss = resident_bytes();
        if (walls > 0) peak = std::max(peak, rss);
        std::printf("%8.1f %6d %12llu %10.2f\n", elapsed(), walls + 1,
                    static_cast<unsigned long long>(total_steps + w.model().step_count()), rss / 1048576.0);
        std::fflush(stdout);
        next_report += 10;
      }
    };
    total_steps += wall.run(on_sample, {});
    curve.close();
    ++walls;
    if (walls == 1) base = resident_bytes();
  }
  const double end = resident_bytes();
  peak = std::max(peak, end);
  const double allowed = 0.5 * 1048576.0 + 0.01 * base;
  std::printf("soak: %d walls, %llu steps, %d checkpoints in %.0f s; resident after the first wall "
              "%.2f MiB, peak after it %.2f MiB, at the end %.2f MiB (growth allowed %.2f MiB)\n",
              walls, static_cast<unsigned long long>(total_steps), checkpoints, elapsed(),
              base / 1048576.0, peak / 1048576.0, end / 1048576.0, allowed / 1048576.0);
  std::filesystem::remove_all(dir);
  if (peak - base > allowed) {
    std::printf("soak: FAILED: memory grew by %.2f MiB\n", (peak - base) / 1048576.0);
    return 1;
  }
  std::printf("soak: memory use constant\n");
  return 0;
}
