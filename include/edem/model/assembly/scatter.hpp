// SPDX-License-Identifier: MIT
#pragma once
/// Scatter assembly, owner computes (docs/architecture.md section 3.2): the particles are
/// split into one contiguous part per thread, and every thread adds forces to its own
/// part's particles only. The per-store runs are built by spring_store::prepare_parts.

#include "../particles.hpp"
#include "common.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace edem::detail {
EDEM_PARALLEL_NAMESPACE_BEGIN

struct scatter_assembly {
  /// More than 1/max_staged_fraction of the springs staged (shared by parts or in short
  /// runs) and the parts are merged into one (a shuffled spring order; BM_lattice_order on
  /// 2 threads, bench/README.md).
  static constexpr std::size_t max_staged_fraction = 4;

  /// Splits n particles into `parts` parts: contiguous, block-aligned, balanced by
  /// particles plus spring ends. Returns the parts' bounds (parts + 1 values).
  template <class Stores>
  static std::vector<std::size_t> partition(std::size_t n, std::size_t parts,
                                            const Stores& stores) {
    const std::size_t blocks = (n + block_size - 1) / block_size;
    std::vector<std::size_t> weight(blocks, 0);
    for (std::size_t i = 0; i < n; ++i) ++weight[i / block_size];
    for_each_store(stores, [&](const auto& st) {
      for (const auto& nd : st.nodes)
        for (const index_t i : nd) ++weight[static_cast<std::size_t>(i) / block_size];
    });
    std::vector<std::size_t> cum(blocks + 1, 0);  // weight of blocks [0, b)
    for (std::size_t blk = 0; blk < blocks; ++blk) cum[blk + 1] = cum[blk] + weight[blk];
    std::vector<std::size_t> bounds(parts + 1, n);
    bounds[0] = 0;
    std::size_t at = 0;  // block boundary of the previous part's end
    for (std::size_t part = 1; part < parts; ++part) {
      // the block boundary nearest to part / parts of the weight (times parts: integers)
      const std::size_t target = part * cum[blocks];
      std::size_t b = at;
      while (b < blocks && cum[b + 1] * parts <= target) ++b;
      if (b < blocks && cum[b] * parts < target &&
          target - cum[b] * parts > cum[b + 1] * parts - target)
        ++b;
      at = b;
      bounds[part] = std::min(b * block_size, n);
    }
    return bounds;
  }

  /// Partitions and builds every store's runs; returns the parts' bounds. Springs in an
  /// order unrelated to the particles' (e.g. shuffled) leave the parts short runs, which
  /// cost more than a second thread saves: the model then steps on one part.
  template <class Stores>
  static std::vector<std::size_t> prepare(std::size_t n, std::size_t parts, Stores& stores,
                                          std::size_t spring_total) {
    auto bounds = partition(n, parts, stores);
    std::size_t staged = 0;
    for_each_store(stores, [&](auto& st) { staged += st.prepare_parts(bounds); });
    if (bounds.size() > 2 && staged * max_staged_fraction > spring_total) {
      bounds.assign({0, n});
      for_each_store(stores, [&](auto& st) { st.prepare_parts(bounds); });
    }
    return bounds;
  }

  /// Every thread takes the parts t, t + T, ... of the particles. Before the barrier it
  /// computes the shared springs it is the lowest part of; after it, for each of its
  /// parts: clear, each store's springs touching the part in spring order (exclusive ones
  /// computed and added chunk by chunk, shared ones added from their slots), then
  /// finish_block(b, e) per block. Exclusive springs read only their own part's particles,
  /// so a part may integrate while another still computes.
  template <bool WithDashpot, class S, int D, class Stores, class FinishBlock>
  static void run(particle_set<S, D>& particles, Stores& stores,
                  const std::vector<std::size_t>& bounds, FinishBlock& finish_block) {
    const std::size_t parts = bounds.size() - 1;
    in_parallel(static_cast<int>(parts), [&](std::size_t tid, std::size_t team) {
      // staged springs (spanning parts, or in short runs; none on one part)
      for (std::size_t part = tid; part < parts; part += team)
        for_each_store(stores, [&](auto& st) {
          auto& breaks = st.thread_broken[part];
          for (const auto& r : st.part_shared[part])
            st.template compute_into<WithDashpot, std::decay_t<decltype(st)>::full_slot>(
                particles, r.begin, r.end, st.shared_out.data() + r.shared * st.full_slot, breaks);
        });
      if (parts > 1) {
        EDEM_OMP(omp barrier)
      }
      for (std::size_t part = tid; part < parts; part += team) {
        const std::size_t pb = bounds[part], pe = bounds[part + 1];
        std::fill(particles.f.data() + pb * D, particles.f.data() + pe * D, S(0));
        const auto mine = [pb, pe](index_t i) {
          const auto u = static_cast<std::size_t>(i);
          return u >= pb && u < pe;
        };
        const auto all = [](index_t) { return true; };
        for_each_store(stores, [&](auto& st) {
          auto& breaks = st.thread_broken[part];
          for (const auto& r : st.part_runs[part]) {
            if (r.shared == st.exclusive)
              st.template accumulate<WithDashpot>(particles, r.begin, r.end, breaks, all);
            else
              st.scatter(particles, r.begin, r.end, st.shared_out.data() + r.shared * st.full_slot,
                         mine);
          }
        });
        for (std::size_t b = pb; b < pe; b += block_size)
          finish_block(b, std::min(b + block_size, pe));
      }
    });
  }
};

EDEM_PARALLEL_NAMESPACE_END
}  // namespace edem::detail
