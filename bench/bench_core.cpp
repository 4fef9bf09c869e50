// SPDX-License-Identifier: MIT
// Core update loop on the benchmark lattice (specimens/benchmark_lattice.hpp): one full
// step per iteration (clear, bonds, angles, damping, integrate). Counters:
// ns_per_spring (step time / springs) and springs_per_second.
#include <benchmark/benchmark.h>

#include <edem/edem.hpp>
#include <edem/specimens/benchmark_lattice.hpp>

namespace {

template <class S>
using lattice_model = edem::model<S, 2, edem::mass_proportional, edem::central_difference,
                                  edem::spring<edem::axial, edem::linear>,
                                  edem::spring<edem::angular, edem::linear>>;

template <class S>
lattice_model<S> make_lattice(int n, std::size_t& springs) {
  lattice_model<S> m(S(0.002), {S(0.001)});
  springs = edem::specimens::build_benchmark_lattice(m, n);
  return m;
}

void set_counters(benchmark::State& state, std::size_t springs) {
  const auto s = static_cast<double>(springs);
  state.counters["springs"] = s;
  state.counters["springs_per_second"] =
      benchmark::Counter(s, benchmark::Counter::kIsIterationInvariantRate);
  // seconds per spring per step, shown with an SI prefix (n = nanoseconds)
  state.counters["ns_per_spring"] = benchmark::Counter(
      s, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class S>
void BM_lattice_step(benchmark::State& state) {
  std::size_t springs = 0;
  auto m = make_lattice<S>(static_cast<int>(state.range(0)), springs);
  m.step();  // prepare (damping coefficients, dt check) outside the timed loop
  for (auto _ : state) {
    m.step();
    benchmark::DoNotOptimize(m.particles().x.data());
  }
  set_counters(state, springs);
}

/// One spring store's force kernel alone.
template <class S, class Spring>
void BM_kernel(benchmark::State& state) {
  std::size_t springs_unused = 0;
  auto m = make_lattice<S>(static_cast<int>(state.range(0)), springs_unused);
  auto& store = m.template springs<Spring>();
  auto& p = m.particles();
  for (auto _ : state) {
    store.template accumulate<false>(p, 0, store.size());
    benchmark::DoNotOptimize(p.f.data());
  }
  set_counters(state, store.size());
}

/// Damping + integration alone (counters per particle).
template <class S>
void BM_integrate(benchmark::State& state) {
  std::size_t springs_unused = 0;
  auto m = make_lattice<S>(static_cast<int>(state.range(0)), springs_unused);
  m.step();
  auto& p = m.particles();
  for (auto _ : state) {
    edem::central_difference::after_forces<true>(p, S(0.002));
    benchmark::DoNotOptimize(p.x.data());
  }
  state.counters["particles"] = static_cast<double>(p.size());
  state.counters["ns_per_particle"] =
      benchmark::Counter(static_cast<double>(p.size()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

using axial_linear = edem::spring<edem::axial, edem::linear>;
using angular_linear = edem::spring<edem::angular, edem::linear>;

}  // namespace

BENCHMARK(BM_lattice_step<double>)->Name("BM_lattice_step")->Arg(16)->Arg(50)->Arg(158)->Arg(500);
BENCHMARK(BM_lattice_step<float>)->Name("BM_lattice_step_float")->Arg(16)->Arg(50)->Arg(158)->Arg(500);
BENCHMARK(BM_kernel<double, axial_linear>)->Name("BM_kernel_axial_linear")->Arg(158);
BENCHMARK(BM_kernel<double, angular_linear>)->Name("BM_kernel_angular_linear")->Arg(158);
BENCHMARK(BM_integrate<double>)->Name("BM_damping_integration")->Arg(158);
