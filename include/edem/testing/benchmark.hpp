// SPDX-License-Identifier: MIT
#pragma once
/// Timing a spring type's kernel and a model's step, per spring: for a user who wants to know
/// what their own law costs against a built-in one on the same springs (docs/extending.md
/// section 1.7, bench/README.md).
///
///     #include <edem/testing/benchmark.hpp>
///     namespace et = edem::testing;
///     const et::timing k = et::time_kernel<my_spring>(m, 1000);   // 1000 passes of one store
///     const et::timing s = et::time_step(m, 1000);                // 1000 full steps
///     std::printf("%.2f ns per spring\n", k.ns_per_spring());
///
/// - `kernel_pass<Spring>(m)`: the force phase of the store of `Spring` alone, once: the
///   kernel over every spring of the store (kinematics, law, nodal forces) and the adding of
///   its forces to the particles, as the default (scatter) assembly does it in a step on one
///   thread; without the spring dashpot. It uses the store's documented scatter entry point
///   `spring_store::accumulate<false>(particles, 0, size)`, adds to particles.f without
///   clearing it, and advances the law history of every intact spring like a step does.
/// - `time_kernel<Spring>(m, passes)` and `time_step(m, steps[, observer])`: plain
///   std::chrono timings (no dependency), after one untimed pass or step (which builds what
///   a first step builds), returning a `timing` with `ns_per_spring()`.
/// - With Google Benchmark (when the program has included <benchmark/benchmark.h> before
///   this header, or defines EDEM_TESTING_GOOGLE_BENCHMARK to have it included here; that
///   header needs the program to link the library, so it is never pulled in otherwise):
///   `benchmark_kernel<Spring>(state, m)` and
///   `benchmark_step(state, m[, observer])` time the same inside a benchmark function and set
///   the counters `springs`, `springs_per_second` and `ns_per_spring` (the benchmark's time
///   per iteration divided by the springs: shown in seconds with an SI prefix, e.g. "7.7n"
///   for 7.7 ns). The program then links benchmark::benchmark (or benchmark_main).
///
/// Time a model whose springs do not break: a spring that breaks while being timed leaves
/// the rest of the run timing a different loop. `timing::broken` counts the fractures the
/// kernel passes recorded (store.newly_broken, which the next step reports), and the Google
/// Benchmark functions stop with an error if there are any.
///
/// This header is not included by edem/edem.hpp: the library itself never depends on
/// Google Benchmark.

#include "../model/events.hpp"
#include "../model/model_access.hpp"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <tuple>

namespace edem::testing {

/// A timing of `passes` kernel passes or steps over `springs` springs.
struct timing {
  std::size_t springs = 0;   ///< springs per pass (the store's, or the model's for a step)
  std::uint64_t passes = 0;  ///< timed passes or steps
  double seconds = 0;        ///< s, wall-clock time of all of them
  std::size_t broken = 0;    ///< fractures recorded while timing (0 for a valid figure)

  /// ns per spring per pass.
  [[nodiscard]] double ns_per_spring() const {
    return springs == 0 || passes == 0
               ? 0.0
               : seconds * 1e9 / (static_cast<double>(passes) * static_cast<double>(springs));
  }
};

/// Springs of every store of the model (intact and broken).
template <class Model>
std::size_t spring_count(const Model& m) {
  std::size_t n = 0;
  std::apply([&](const auto&... store) { ((n += store.size()), ...); }, m.stores());
  return n;
}

/// One force phase of the store of `Spring` alone (see the file comment). Returns the
/// number of fractures recorded in the store so far (store.newly_broken).
template <class Spring, class Model>
std::size_t kernel_pass(Model& m) {
  auto& store = detail::model_access::springs<Spring>(m);  // the kernel on its own
  store.template accumulate<false>(detail::model_access::particles(m), 0, store.size());
  return store.newly_broken.size();
}

/// `passes` kernel passes of the store of `Spring`, after one untimed model force
/// evaluation (model::evaluate_forces: builds the model's data and warms the caches).
template <class Spring, class Model>
timing time_kernel(Model& m, std::uint64_t passes) {
  m.evaluate_forces();
  using clock = std::chrono::steady_clock;
  timing t;
  t.springs = m.template springs<Spring>().size();
  t.passes = passes;
  const std::size_t before = m.template springs<Spring>().newly_broken.size();
  const auto t0 = clock::now();
  std::size_t after = before;
  for (std::uint64_t k = 0; k < passes; ++k) after = kernel_pass<Spring>(m);
  t.seconds = std::chrono::duration<double>(clock::now() - t0).count();
  t.broken = after - before;
  return t;
}

/// `steps` full steps of the model (observer passed to each), after one untimed step.
template <class Model, class Observer>
timing time_step(Model& m, std::uint64_t steps, Observer& observer) {
  m.step(observer);
  using clock = std::chrono::steady_clock;
  timing t;
  t.springs = spring_count(m);
  t.passes = steps;
  const std::size_t before = m.broken_count();
  const auto t0 = clock::now();
  for (std::uint64_t k = 0; k < steps; ++k) m.step(observer);
  t.seconds = std::chrono::duration<double>(clock::now() - t0).count();
  t.broken = m.broken_count() - before;
  return t;
}
template <class Model>
timing time_step(Model& m, std::uint64_t steps) {
  null_observer none;
  return time_step(m, steps, none);
}

}  // namespace edem::testing

#if defined(EDEM_TESTING_GOOGLE_BENCHMARK) && !defined(BENCHMARK_BENCHMARK_H_)
#include <benchmark/benchmark.h>
#endif
#if defined(BENCHMARK_BENCHMARK_H_)  // <benchmark/benchmark.h>'s include guard

namespace edem::testing {

/// The counters of a benchmark whose iteration handles `springs` springs: `springs`,
/// `springs_per_second` and `ns_per_spring` (iteration time / springs).
inline void set_spring_counters(benchmark::State& state, std::size_t springs) {
  const auto s = static_cast<double>(springs);
  state.counters["springs"] = s;
  state.counters["springs_per_second"] =
      benchmark::Counter(s, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns_per_spring"] = benchmark::Counter(
      s, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// One iteration = one kernel pass of the store of `Spring` (kernel_pass), after one
/// untimed model force evaluation.
template <class Spring, class Model>
void benchmark_kernel(benchmark::State& state, Model& m) {
  m.evaluate_forces();
  const std::size_t before = m.template springs<Spring>().newly_broken.size();
  std::size_t after = before;
  for (auto _ : state) {
    after = kernel_pass<Spring>(m);
    benchmark::DoNotOptimize(m.particles().f.data());
  }
  if (after != before) state.SkipWithError("a spring broke in a kernel benchmark");
  set_spring_counters(state, m.template springs<Spring>().size());
}

/// One iteration = one full step (observer passed to each), after one untimed step.
template <class Model, class Observer>
void benchmark_step(benchmark::State& state, Model& m, Observer& observer) {
  m.step(observer);
  for (auto _ : state) {
    m.step(observer);
    benchmark::DoNotOptimize(m.particles().x.data());
  }
  set_spring_counters(state, spring_count(m));
}
template <class Model>
void benchmark_step(benchmark::State& state, Model& m) {
  null_observer none;
  benchmark_step(state, m, none);
}

}  // namespace edem::testing
#endif
