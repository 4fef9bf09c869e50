// SPDX-License-Identifier: MIT
#pragma once
/// Buffered assembly (docs/architecture.md section 3.2): every spring writes its nodal
/// forces into its own slots, then every particle sums its slots in spring order
/// (spring_store::compute, gather_forces; incidence lists from prepare_buffers).

#include "../particles.hpp"
#include "common.hpp"

#include <algorithm>
#include <cstddef>

namespace edem::detail {
EDEM_PARALLEL_NAMESPACE_BEGIN

struct buffered_assembly {
  /// Builds every store's incidence lists and slots.
  template <class Stores>
  static void prepare(std::size_t n_particles, std::size_t threads, Stores& stores) {
    for_each_store(stores, [&](auto& st) { st.prepare_buffers(n_particles, threads); });
  }

  /// Every store's springs (blocks split statically over the threads), then per block of
  /// particles (split statically): clear, add each store's forces in spring order, then
  /// finish_block(begin, end). Work is split, never the order of a sum, so any thread
  /// count gives the same bits.
  template <bool WithDashpot, class S, int D, class Stores, class FinishBlock>
  static void run(particle_set<S, D>& particles, Stores& stores, int threads,
                  FinishBlock& finish_block) {
    const std::size_t n_particles = particles.mass.size();
    in_parallel(threads, [&](std::size_t tid, std::size_t team) {
      for_each_store(stores, [&](auto& st) {
        auto& breaks = st.thread_broken[tid];
        const auto [first, last] = share((st.size() + block_size - 1) / block_size, tid, team);
        for (std::size_t blk = first; blk < last; ++blk) {
          const std::size_t b = blk * block_size;
          st.template compute<WithDashpot>(particles, b, std::min(b + block_size, st.size()),
                                           breaks);
        }
      });
      if (team > 1) {
        EDEM_OMP(omp barrier)
      }
      const auto [first, last] = share((n_particles + block_size - 1) / block_size, tid, team);
      for (std::size_t blk = first; blk < last; ++blk) {
        const std::size_t b = blk * block_size;
        const auto e = std::min(b + block_size, n_particles);
        S* f = particles.f.data();
        std::fill(f + b * D, f + e * D, S(0));
        for_each_store(stores, [&](auto& st) { st.gather_forces(particles, b, e); });
        finish_block(b, e);
      }
    });
  }
};

EDEM_PARALLEL_NAMESPACE_END
}  // namespace edem::detail
