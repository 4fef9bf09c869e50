// SPDX-License-Identifier: MIT
// Benchmarking your own law against a built-in one (docs/extending.md section 1.7).
//
// The user law of examples/custom_law.cpp (Foschi's nail curve, examples/foschi_nail.hpp)
// against the built-in trilinear nail law (CN50, Table 1), both as `slip` springs on the
// same springs: a 158 x 158 grid of unit-mass particles at 1 m spacing with a nail between
// each particle and its right and upper neighbours (49 612 springs), the particles moved by
// the same seeded random offsets of up to 6 mm in x and y after the nails were added, so the
// slips (up to 17 mm, below the 25 mm at which both laws break) cover every branch of both
// curves. The helpers are edem/testing/benchmark.hpp's:
//
//   BM_kernel_<law>/158   the nails' store alone: kernel + adding to the particles, per
//                         spring (edem::testing::benchmark_kernel)
//   BM_step_<law>/158     full steps of the model (no damping, central difference, every
//                         particle held fixed so the springs stay where they are however
//                         long it runs; edem::testing::benchmark_step)
//
// Counter ns_per_spring: time per iteration / springs. Built with the benchmarks (target
// bench_custom_law, only when Google Benchmark is found); bench/README.md has a run:
//   build/bench/bench/bench_custom_law --benchmark_repetitions=5
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
// (one command line)
#include <benchmark/benchmark.h>

#include <edem/damping/none.hpp>
#include <edem/integrators/central_difference.hpp>
#include <edem/kinematics/slip.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/model/model.hpp>
#include <edem/params/paper.hpp>
#include <edem/testing/benchmark.hpp>

#include "foschi_nail.hpp"

#include <random>

namespace {

using foschi = edem::spring<edem::slip, foschi_nail>;
using trilinear_nail = edem::spring<edem::slip, edem::trilinear>;

template <class Nail>
using nail_model = edem::model<double, 2, edem::no_damping, edem::central_difference, Nail>;

template <class Nail>
typename Nail::law::template params<double> nail_params() {
  if constexpr (std::is_same_v<Nail, foschi>)
    return cn50_foschi();  // through Table 1's points, breaks at 25 mm
  else
    return edem::paper::cn50<double>();  // D3 = 25 mm
}

/// The grid of nails (see the file comment): the same positions for either law.
template <class Nail>
void build(nail_model<Nail>& m, int n) {
  auto id = [n](int i, int j) { return static_cast<edem::index_t>(j * n + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m.add_particle({double(i), double(j)}, 1.0);
  const auto p = nail_params<Nail>();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n) m.template add<Nail>({id(i, j), id(i + 1, j)}, p);
      if (j + 1 < n) m.template add<Nail>({id(i, j), id(i, j + 1)}, p);
    }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> offset(-0.006, 0.006);
  for (edem::index_t i = 0; i < m.particles().size(); ++i) {
    const double dx = offset(rng);  // drawn x first, then y
    const double dy = offset(rng);
    m.set_position(i, m.particles().position(i) + edem::vec<double, 2>(dx, dy));
  }
}

template <class Nail>
void BM_kernel(benchmark::State& state) {
  nail_model<Nail> m(1e-6);
  build(m, static_cast<int>(state.range(0)));
  edem::testing::benchmark_kernel<Nail>(state, m);
}

template <class Nail>
void BM_step(benchmark::State& state) {
  nail_model<Nail> m(1e-6);
  build(m, static_cast<int>(state.range(0)));
  for (edem::index_t i = 0; i < m.particles().size(); ++i) m.fix(i);
  edem::testing::benchmark_step(state, m);
}

}  // namespace

BENCHMARK(BM_kernel<trilinear_nail>)->Name("BM_kernel_trilinear")->Arg(158);
BENCHMARK(BM_kernel<foschi>)->Name("BM_kernel_foschi")->Arg(158);
BENCHMARK(BM_step<trilinear_nail>)->Name("BM_step_trilinear")->Arg(158);
BENCHMARK(BM_step<foschi>)->Name("BM_step_foschi")->Arg(158);
