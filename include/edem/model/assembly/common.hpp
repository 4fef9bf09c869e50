// SPDX-License-Identifier: MIT
#pragma once
/// What both force assemblies share (docs/architecture.md section 3.2): the choice between
/// them, the block size, and the way a phase runs on the model's threads.

#include "../../detail/parallel.hpp"

#include <cstddef>
#include <tuple>
#include <utility>

namespace edem {

/// How spring forces become nodal forces (model/assembly/scatter.hpp, buffered.hpp).
enum class assembly {
  /// Each spring writes its nodal forces to its own slots, then each particle sums its
  /// slots in spring order (one sum per store, added to the force). Runs on any number of
  /// threads with bit-identical results.
  buffered,
  /// The default. Springs are computed chunk by chunk and add their forces straight to the
  /// particles, in spring order; on several threads each thread owns a contiguous part of
  /// the particles and computes the springs touching it, those spanning two parts on both
  /// sides (spring_store::prepare_parts). Bit-identical on any number of threads, less
  /// memory and memory traffic than `buffered` (no per-spring slots, no incidence lists).
  ///
  /// Both rely on IEEE arithmetic for the thread-count independence. Under -ffast-math
  /// (-Ofast, -funsafe-math-optimizations) a compiler may compute a spring differently in
  /// a vector loop's body and in its remainder, and with scatter the kernel's chunks start
  /// where a part's runs start, which moves with the thread count: results may then differ
  /// in the last bits between thread counts. `buffered` keeps fixed 256-spring blocks and
  /// stayed identical under -Ofast in a review's test, but no such flag is supported.
  scatter,
};

namespace detail {
EDEM_PARALLEL_NAMESPACE_BEGIN

/// Springs or particles per scheduled block (a block is the unit of work split).
inline constexpr std::size_t block_size = 256;

/// Calls f(store) for every store of the tuple, in the model's spring-type order.
template <class Stores, class F>
void for_each_store(Stores& stores, F&& f) {
  std::apply([&](auto&... st) { (f(st), ...); }, stores);
}

/// Runs body(thread, team) on `threads` threads (a parallel region), or body(0, 1)
/// directly for one. The body splits its work by its arguments, never by OpenMP's
/// work-sharing constructs: a model stepped on one thread inside the caller's own
/// parallel region (one model per thread, say) must not share its loops with the
/// caller's team.
template <class Body>
void in_parallel(int threads, Body&& body) {
  if (threads <= 1) {
    body(std::size_t(0), std::size_t(1));
    return;
  }
  EDEM_OMP(omp parallel num_threads(threads))
  body(static_cast<std::size_t>(thread_id()), static_cast<std::size_t>(team_size()));
}

/// Thread `tid` of `team`'s share of `blocks` blocks: a contiguous range, as OpenMP's
/// static schedule would give.
inline std::pair<std::size_t, std::size_t> share(std::size_t blocks, std::size_t tid,
                                                 std::size_t team) {
  return {blocks * tid / team, blocks * (tid + 1) / team};
}

EDEM_PARALLEL_NAMESPACE_END
}  // namespace detail
}  // namespace edem
