// SPDX-License-Identifier: MIT
// The core update loop and its variants (bench/README.md has the figures and the command).
//
// The lattice is specimens/benchmark_lattice.hpp. One full step per iteration: clear,
// springs (bonds and angles), assembly, damping, integration, finite-state check. Counters:
// ns_per_spring (step time / springs; shown as seconds with an SI prefix) and
// springs_per_second. Variants are template or benchmark arguments of the same code:
//   BM_lattice_step/<n>                    double, scatter assembly, 1 thread (the default)
//   BM_lattice_step_float/<n>              scalar float
//   BM_lattice_step_libm_atan2/<n>         angle springs with std::atan2 instead of rational
//   BM_lattice_step_buffered/<n>           buffered assembly (per-spring slots + gather)
//   BM_lattice_step_threads/<n>/<t>/<a>    t OpenMP threads, assembly a: 0 scatter, 1 buffered
//   BM_lattice_order/<n>/<order>/<t>       spring order 0 as built, 1 sorted, 2 shuffled; t threads
//   BM_thread_speedup/<n>                  1 thread against 2, stepped in alternating bursts:
//                                          counter speedup = time on 1 / time on 2
//   BM_kernel_<spring>/158                 one spring store alone: kernel + adding to the
//                                          particles (the scatter assembly's pass)
//   BM_damping_integration/158             damping + integration alone (per particle)
//   BM_fracture_observer/158/<v>           0 no observer, 1 a fracture recorder attached
//                                          (nothing breaks: the bookkeeping's cost)
//   BM_lattice_step_breakable/158          every spring breakable<linear> (same forces)
//   BM_shear_wall_steps                    the full shear wall of specimens/shear_wall.hpp
//   BM_contact_pile/<n>                    contact: a settled pile of n spheres in a box
//                                          (bench/contact_pile.hpp), 1 thread
//   BM_contact_pile_threads/<n>/<t>        the same on t threads (set_threads(t, 0))
#include "contact_pile.hpp"

#include <benchmark/benchmark.h>

#include <edem/edem.hpp>
#include <edem/specimens/benchmark_lattice.hpp>
#include <edem/specimens/shear_wall.hpp>
#include <edem/testing/benchmark.hpp>

#include <chrono>
#include <map>
#include <random>

namespace {

using axial_linear = edem::spring<edem::axial, edem::linear>;
using angular_linear = edem::spring<edem::angular, edem::linear>;
using angular_libm = edem::spring<edem::angular_libm, edem::linear>;
using axial_breakable = edem::spring<edem::axial, edem::breakable<edem::linear>>;
using angular_breakable = edem::spring<edem::angular, edem::breakable<edem::linear>>;
using slip_trilinear = edem::spring<edem::slip, edem::trilinear>;
using axial_pentalinear = edem::spring<edem::axial, edem::pentalinear>;

template <class S, class Normal = axial_linear, class Rotational = angular_linear>
using lattice_model =
    edem::model<S, 2, edem::mass_proportional, edem::central_difference, Normal, Rotational>;

struct lattice_options {
  int n = 16;
  int threads = 1;
  edem::assembly assembly = edem::assembly::scatter;
  edem::specimens::spring_order order = edem::specimens::spring_order::as_built;
};

template <class S, class Normal = axial_linear, class Rotational = angular_linear>
lattice_model<S, Normal, Rotational> make_lattice(const lattice_options& o, std::size_t& springs) {
  lattice_model<S, Normal, Rotational> m(S(0.002), {S(0.001)});
  springs = edem::specimens::build_benchmark_lattice<decltype(m), Normal, Rotational>(m, o.n, 42,
                                                                                      o.order);
  m.set_threads(o.threads);
  m.set_assembly(o.assembly);
  return m;
}

/// One full step per iteration, counters springs, springs_per_second and ns_per_spring
/// (edem/testing/benchmark.hpp); `springs` is the lattice builder's count, which must be the
/// model's.
template <class Model, class Observer>
void time_steps(benchmark::State& state, Model& m, std::size_t springs, Observer& observer) {
  if (springs != edem::testing::spring_count(m))
    state.SkipWithError("the lattice's spring count is not the model's");
  edem::testing::benchmark_step(state, m, observer);
}

template <class S, class Rotational = angular_linear>
void BM_lattice(benchmark::State& state, lattice_options o) {
  o.n = static_cast<int>(state.range(0));
  std::size_t springs = 0;
  auto m = make_lattice<S, axial_linear, Rotational>(o, springs);
  edem::null_observer none;
  time_steps(state, m, springs, none);
}

void BM_lattice_step(benchmark::State& state) { BM_lattice<double>(state, {}); }
void BM_lattice_step_float(benchmark::State& state) { BM_lattice<float>(state, {}); }
void BM_lattice_step_libm_atan2(benchmark::State& state) {
  BM_lattice<double, angular_libm>(state, {});
}
void BM_lattice_step_buffered(benchmark::State& state) {
  lattice_options o;
  o.assembly = edem::assembly::buffered;
  BM_lattice<double>(state, o);
}
void BM_lattice_step_threads(benchmark::State& state) {
  lattice_options o;
  o.threads = static_cast<int>(state.range(1));
  o.assembly = state.range(2) == 0 ? edem::assembly::scatter : edem::assembly::buffered;
  BM_lattice<double>(state, o);
  state.counters["threads"] = static_cast<double>(o.threads);
}
/// Two threads against one within each iteration: the lattice built twice, one model
/// stepped on 1 thread and the other on 2, in alternating bursts of 5e6 spring-steps each
/// (3 steps at n = 500, 33 at n = 158: some 20-60 ms on this project's machine). A
/// slow phase of the shared machine then falls on both alike, so the ratio `speedup`
/// (time on 1 thread / time on 2) is steadier than the ratio of two benchmarks timed
/// minutes apart. Iteration time: both bursts.
void BM_thread_speedup(benchmark::State& state) {
  lattice_options o;
  o.n = static_cast<int>(state.range(0));
  std::size_t springs = 0;
  auto serial = make_lattice<double>(o, springs);
  o.threads = 2;
  auto parallel = make_lattice<double>(o, springs);
  edem::null_observer none;
  serial.step(none);  // prepare both outside the timed bursts
  parallel.step(none);
  const std::size_t burst = std::max<std::size_t>(1, 5'000'000 / springs);
  using clock = std::chrono::steady_clock;
  const auto run = [&](auto& m) {
    const auto t0 = clock::now();
    for (std::size_t k = 0; k < burst; ++k) m.step(none);
    benchmark::DoNotOptimize(m.particles().x.data());
    return std::chrono::duration<double>(clock::now() - t0).count();
  };
  double one = 0, two = 0;
  for (auto _ : state) {
    const double a = run(serial);
    const double b = run(parallel);
    one += a;
    two += b;
    state.SetIterationTime(a + b);
  }
  const double steps = static_cast<double>(state.iterations()) * static_cast<double>(burst);
  const double per_spring = 1e9 / (steps * static_cast<double>(springs));
  state.counters["speedup"] = one / two;
  state.counters["ns_per_spring_1_thread"] = one * per_spring;
  state.counters["ns_per_spring_2_threads"] = two * per_spring;
}

void BM_lattice_order(benchmark::State& state) {
  lattice_options o;
  o.order = static_cast<edem::specimens::spring_order>(state.range(1));
  o.threads = static_cast<int>(state.range(2));
  BM_lattice<double>(state, o);
}

/// Bookkeeping pair: the same lattice stepped with no observer (0) and with a fracture
/// recorder attached (1); nothing breaks, so the fracture bookkeeping should cost nothing.
void BM_fracture_observer(benchmark::State& state) {
  lattice_options o;
  o.n = static_cast<int>(state.range(0));
  std::size_t springs = 0;
  auto m = make_lattice<double>(o, springs);
  if (state.range(1) == 0) {
    edem::null_observer none;
    time_steps(state, m, springs, none);
  } else {
    edem::fracture_recorder<double> recorder;
    time_steps(state, m, springs, recorder);
    if (!recorder.events.empty())
      state.SkipWithError("a spring broke in the no-fracture benchmark");
  }
}

/// The lattice with every spring declared breakable (breakable<linear>: the same forces,
/// nothing breaks): what a law that can break costs in the kernel (the same vectorised
/// loop, with a larger history and the fracture marks).
void BM_lattice_step_breakable(benchmark::State& state) {
  lattice_options o;
  o.n = static_cast<int>(state.range(0));
  std::size_t springs = 0;
  auto m = make_lattice<double, axial_breakable, angular_breakable>(o, springs);
  edem::null_observer none;
  time_steps(state, m, springs, none);
}

/// One store alone on the lattice's topology: the scatter assembly's pass over it (the
/// kernel chunk by chunk, each chunk's forces added to the particles;
/// edem::testing::benchmark_kernel).
template <class Model, class Spring>
void time_kernel(benchmark::State& state, Model& m) {
  edem::testing::benchmark_kernel<Spring>(state, m);
}

template <class Spring>
void BM_kernel_lattice(benchmark::State& state) {
  lattice_options o;
  o.n = static_cast<int>(state.range(0));
  std::size_t springs = 0;
  auto m = make_lattice<
      double, axial_linear,
      std::conditional_t<std::is_same_v<Spring, angular_libm>, angular_libm, angular_linear>>(
      o, springs);
  time_kernel<decltype(m), Spring>(state, m);
}

/// A nonlinear joint law on the lattice's nearest-neighbour pairs, with the nodes moved
/// by a seeded random offset so that the springs sit on every branch of the envelope
/// (amplitude below the fracture deformation: nothing breaks).
template <class Spring>
void BM_kernel_joint(benchmark::State& state) {
  using M = edem::model<double, 2, edem::no_damping, edem::central_difference, Spring>;
  const int n = static_cast<int>(state.range(0));
  M m(1e-6);
  std::mt19937 rng(7);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m.add_particle({double(i), double(j)}, 1.0);
  auto id = [n](int i, int j) { return static_cast<edem::index_t>(j * n + i); };
  double amplitude = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if constexpr (std::is_same_v<Spring, slip_trilinear>) {
        const auto p = edem::paper::cn50<double>();  // D2 15 mm, D3 25 mm
        amplitude = 0.006;                           // slip <= 2 sqrt2 6 mm = 17 mm < D3
        if (i + 1 < n) m.template add<Spring>({id(i, j), id(i + 1, j)}, p);
        if (j + 1 < n) m.template add<Spring>({id(i, j), id(i, j + 1)}, p);
      } else {
        const auto p = edem::paper::c120<double>();  // D3 18 mm tension, D5 16 mm compression
        amplitude = 0.004;                           // |d| <= 8 mm
        if (i + 1 < n) m.template add<Spring>({id(i, j), id(i + 1, j)}, p);
        if (j + 1 < n) m.template add<Spring>({id(i, j), id(i, j + 1)}, p);
      }
    }
  std::uniform_real_distribution<double> offset(-amplitude, amplitude);
  for (edem::index_t i = 0; i < m.particles().size(); ++i) {
    const double dx = offset(rng);
    const double dy = offset(rng);
    m.set_position(i, m.particles().position(i) + edem::vec<double, 2>(dx, dy));
  }
  time_kernel<M, Spring>(state, m);
}

template <class S>
void BM_integrate(benchmark::State& state) {
  lattice_options o;
  o.n = static_cast<int>(state.range(0));
  std::size_t springs = 0;
  auto m = make_lattice<S>(o, springs);
  m.step();
  auto& p = edem::detail::model_access::particles(m);  // the integrator on its own
  for (auto _ : state) {
    edem::central_difference::after_forces<true>(p, S(0.002));
    benchmark::DoNotOptimize(p.x.data());
  }
  state.counters["particles"] = static_cast<double>(p.size());
  state.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(p.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// Bytes the model stores per spring and per particle, buffers included (assembly 0 scatter,
/// 1 buffered): by size (the data
/// itself) and by capacity (what the vectors hold after growing one element at a time).
void BM_memory(benchmark::State& state) {
  lattice_options o;
  o.n = static_cast<int>(state.range(0));
  std::size_t springs = 0;
  o.assembly = state.range(1) == 0 ? edem::assembly::scatter : edem::assembly::buffered;
  auto m = make_lattice<double>(o, springs);
  m.step();
  for (auto _ : state) benchmark::DoNotOptimize(m.particles().x.data());
  const auto measure = [&](auto bytes) {
    const auto runs_bytes = [&](const auto& lists) {
      std::size_t b = 0;
      for (const auto& list : lists) b += bytes(list);
      return b;
    };
    const auto& p = m.particles();
    const double particle_bytes =
        static_cast<double>(bytes(p.x) + bytes(p.v) + bytes(p.f) + bytes(p.mass) +
                            bytes(p.inv_mass) + bytes(p.damping) + bytes(p.x0));
    double spring_bytes = 0;
    std::apply(
        [&](const auto&... st) {
          ((spring_bytes += static_cast<double>(
                bytes(st.nodes) + bytes(st.reference) + bytes(st.params) + bytes(st.state) +
                bytes(st.broken) + bytes(st.force) + bytes(st.dashpot) + bytes(st.contribution) +
                bytes(st.incidence) + bytes(st.incidence_start) + bytes(st.shared_out) +
                runs_bytes(st.part_runs) + runs_bytes(st.part_shared))),
           ...);
        },
        m.stores());
    return std::pair{particle_bytes / static_cast<double>(p.size()),
                     spring_bytes / static_cast<double>(springs)};
  };
  const auto by_size = measure([](const auto& v) {
    return v.size() * sizeof(typename std::decay_t<decltype(v)>::value_type);
  });
  const auto by_capacity = measure([](const auto& v) {
    return v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type);
  });
  state.counters["bytes_per_particle"] = by_size.first;
  state.counters["bytes_per_spring"] = by_size.second;
  state.counters["capacity_bytes_per_particle"] = by_capacity.first;
  state.counters["capacity_bytes_per_spring"] = by_capacity.second;
}

void BM_shear_wall_steps(benchmark::State& state) {
  edem::specimens::shear_wall wall(edem::specimens::shear_wall_params{});
  wall.model().set_threads(static_cast<int>(state.range(0)));
  wall.run(nullptr, nullptr, 1);
  for (auto _ : state) {
    wall.run(nullptr, nullptr, 1);
    benchmark::DoNotOptimize(wall.model().particles().x.data());
  }
  state.counters["steps_per_second"] =
      benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["particles"] = static_cast<double>(wall.particle_count());
  state.counters["threads"] = static_cast<double>(state.range(0));
}

/// The settled pile of n particles (edem_bench::settle_pile: some 18000 steps), made once
/// per process and shared by the benchmarks of that size.
const edem_bench::pile_state& settled_pile(int n) {
  static std::map<int, edem_bench::pile_state> cache;
  auto it = cache.find(n);
  if (it == cache.end())
    it = cache.emplace(n, edem_bench::settle_pile(edem_bench::pile_of(n))).first;
  return it->second;
}

/// Contact: one full step of the settled pile per iteration (the Verlet list check and
/// its rebuilds, pair and plane forces, gravity, integration), from the settled positions
/// and velocities with the tangential springs from zero, after `warmup` untimed steps
/// (LAMMPS's deck does the same: bench/contact_pile.lmp). Counters: ns_per_particle (step
/// time / particles), touching_pairs_per_particle and plane_contacts at the end, and
/// list_builds (while timed, per 1000 steps).
void contact_pile(benchmark::State& state, int n, int threads) {
  constexpr int warmup = 200;
  const auto p = edem_bench::pile_of(n);
  auto m = edem_bench::make_pile(p, settled_pile(n));
  m.set_threads(threads, 0);  // the spring list is empty: parallel at any size
  m.run(warmup);
  const auto builds = m.contacts().builds();
  for (auto _ : state) {
    m.step();
    benchmark::DoNotOptimize(m.particles().x.data());
  }
  const auto steps = static_cast<double>(state.iterations());
  state.counters["particles"] = n;
  state.counters["threads"] = threads;
  state.counters["ns_per_particle"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["touching_pairs_per_particle"] =
      static_cast<double>(m.contacts().touching_pairs()) / n;
  state.counters["plane_contacts"] = static_cast<double>(m.contacts().touching_planes());
  state.counters["list_builds_per_1000_steps"] =
      1000.0 * static_cast<double>(m.contacts().builds() - builds) / steps;
}
void BM_contact_pile(benchmark::State& state) {
  contact_pile(state, static_cast<int>(state.range(0)), 1);
}
void BM_contact_pile_threads(benchmark::State& state) {
  contact_pile(state, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
}

}  // namespace

BENCHMARK(BM_lattice_step)->Arg(16)->Arg(50)->Arg(158)->Arg(500);
BENCHMARK(BM_lattice_step_float)->Arg(16)->Arg(50)->Arg(158)->Arg(500);
BENCHMARK(BM_lattice_step_libm_atan2)->Arg(16)->Arg(50)->Arg(158)->Arg(500);
BENCHMARK(BM_lattice_step_buffered)->Arg(16)->Arg(50)->Arg(158)->Arg(500);
BENCHMARK(BM_lattice_step_threads)
    ->Args({16, 2, 0})
    ->Args({50, 2, 0})
    ->Args({158, 2, 0})
    ->Args({500, 2, 0})
    ->Args({16, 2, 1})
    ->Args({50, 2, 1})
    ->Args({158, 2, 1})
    ->Args({500, 2, 1})
    ->UseRealTime();
BENCHMARK(BM_thread_speedup)->Arg(50)->Arg(158)->Arg(500)->UseManualTime();
BENCHMARK(BM_lattice_order)
    ->Args({158, 0, 1})
    ->Args({158, 1, 1})
    ->Args({158, 2, 1})
    ->Args({500, 0, 1})
    ->Args({500, 1, 1})
    ->Args({500, 2, 1})
    ->Args({158, 0, 2})
    ->Args({158, 1, 2})
    ->Args({158, 2, 2})
    ->UseRealTime();
BENCHMARK(BM_kernel_lattice<axial_linear>)->Name("BM_kernel_axial_linear")->Arg(158);
BENCHMARK(BM_kernel_lattice<angular_linear>)->Name("BM_kernel_angular_linear")->Arg(158);
BENCHMARK(BM_kernel_lattice<angular_libm>)->Name("BM_kernel_angular_libm_atan2")->Arg(158);
BENCHMARK(BM_kernel_joint<slip_trilinear>)->Name("BM_kernel_slip_trilinear")->Arg(158);
BENCHMARK(BM_kernel_joint<axial_pentalinear>)->Name("BM_kernel_axial_pentalinear")->Arg(158);
BENCHMARK(BM_integrate<double>)->Name("BM_damping_integration")->Arg(158);
BENCHMARK(BM_fracture_observer)->Args({158, 0})->Args({158, 1});
BENCHMARK(BM_lattice_step_breakable)->Arg(158);
BENCHMARK(BM_memory)->Args({158, 0})->Args({158, 1})->Iterations(1);
BENCHMARK(BM_shear_wall_steps)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_contact_pile)->Arg(8000)->Arg(32000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_contact_pile_threads)
    ->Args({8000, 1})
    ->Args({8000, 2})
    ->Args({32000, 1})
    ->Args({32000, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
