// SPDX-License-Identifier: MIT
#pragma once
/// The model's interface to the force assemblies (docs/architecture.md section 3.2):
/// prepare() after a change of topology or threads, run() once per force evaluation,
/// for_particle_blocks() for the step's other particle phases on the same threads.

#include "../particles.hpp"
#include "buffered.hpp"
#include "common.hpp"
#include "scatter.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace edem::detail {
EDEM_PARALLEL_NAMESPACE_BEGIN

template <class S, int D>
class force_assembly {
 public:
  void set_mode(assembly a) { m_mode = a; }
  [[nodiscard]] assembly mode() const { return m_mode; }

  /// Builds the chosen assembly's data for n particles: `threads` is the model's thread
  /// count, `active` the threads its phases run on (1 for a small model).
  template <class Stores>
  void prepare(std::size_t n, int threads, int active, Stores& stores, std::size_t spring_total) {
    m_active = active;
    if (m_mode == assembly::buffered) {
      buffered_assembly::prepare(n, static_cast<std::size_t>(threads), stores);
      m_part_bounds.assign({0, n});
    } else {
      const std::size_t parts = have_openmp ? static_cast<std::size_t>(active) : std::size_t(1);
      m_part_bounds = scatter_assembly::prepare(n, parts, stores, spring_total);
    }
  }

  /// Threads the step runs on: the scatter assembly's parts (one if they were merged).
  [[nodiscard]] int threads() const {
    return m_mode == assembly::scatter ? static_cast<int>(m_part_bounds.size() - 1) : m_active;
  }

  /// Clears and refills the particles' forces with the springs' (dashpots included when
  /// WithDashpot), calling finish_block(b, e) for each block of particles once its spring
  /// forces are complete; then merges the threads' fracture records into each store's
  /// newly_broken, in spring order.
  template <bool WithDashpot, class Stores, class FinishBlock>
  void run(particle_set<S, D>& particles, Stores& stores, FinishBlock& finish_block) {
    if (m_mode == assembly::buffered)
      buffered_assembly::run<WithDashpot>(particles, stores, m_active, finish_block);
    else
      scatter_assembly::run<WithDashpot>(particles, stores, m_part_bounds, finish_block);
    for_each_store(stores, [&](auto& st) {
      for (const auto& list : st.thread_broken)
        if (!list.empty()) {
          st.merge_thread_breaks();
          break;
        }
    });
  }

  /// Runs f(begin, end) over blocks of n particles, split statically over the threads.
  template <class F>
  void for_particle_blocks(std::size_t n, F&& f) const {
    in_parallel(threads(), [&](std::size_t tid, std::size_t team) {
      const auto [first, last] = share((n + block_size - 1) / block_size, tid, team);
      for (std::size_t blk = first; blk < last; ++blk) {
        const std::size_t b = blk * block_size;
        f(b, std::min(b + block_size, n));
      }
    });
  }

 private:
  assembly m_mode = assembly::scatter;
  int m_active = 1;
  std::vector<std::size_t> m_part_bounds{0, 0};  ///< scatter assembly: the parts' particles
};

EDEM_PARALLEL_NAMESPACE_END
}  // namespace edem::detail
