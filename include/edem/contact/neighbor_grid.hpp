// SPDX-License-Identifier: MIT
#pragma once
/// Broad phase of contact detection: every pair of contact particles closer than
/// r_i + r_j + skin, found through a uniform cell grid in O(n) (docs/contact.md section 3).
///
/// Cells are cubes of side h = 2 r_max + skin, so a pair within reach lies in the same or an
/// adjacent cell. Cells are hashed into a table of about 2n buckets (a particle flung far
/// from the others costs nothing), particles are counting-sorted by bucket, and each
/// particle scans the distinct buckets of its 3^D neighbour cells for partners of higher
/// index. The result is sorted by (i, j), whatever the order of the particles in space:
/// the contact phase is deterministic.

#include "../math/vector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace edem::detail {

/// A candidate pair i < j.
using contact_pair = std::array<index_t, 2>;

template <class S, int D>
class neighbor_grid {
 public:
  /// Pairs (i < j) of `members` (ascending particle indices) with |x_i - x_j| <
  /// r_i + r_j + skin and !excluded(i, j), written to `out` sorted by (i, j).
  /// x: D coordinates per particle; radius: per particle [m].
  template <class Excluded>
  void build(const std::vector<S>& x, const std::vector<S>& radius,
             const std::vector<index_t>& members, S skin, Excluded&& excluded,
             std::vector<contact_pair>& out) {
    out.clear();
    const std::size_t m = members.size();
    if (m < 2) return;
    S r_max = S(0);
    vec<S, D> lo = vec<S, D>::Constant(std::numeric_limits<S>::infinity());
    for (const index_t i : members) {
      r_max = std::max(r_max, radius[static_cast<std::size_t>(i)]);
      for (int k = 0; k < D; ++k) lo[k] = std::min(lo[k], coordinate(x, i, k));
    }
    m_h = S(2) * r_max + skin;
    m_lo = lo;
    std::size_t buckets = 1;
    while (buckets < 2 * m) buckets *= 2;
    m_mask = buckets - 1;

    // counting sort of the members by bucket (stable: ascending index within a bucket)
    m_cell.resize(m);
    m_bucket_of.resize(m);
    m_start.assign(buckets + 1, 0);
    for (std::size_t a = 0; a < m; ++a) {
      m_cell[a] = cell_of(x, members[a]);
      m_bucket_of[a] = bucket(m_cell[a]);
      ++m_start[m_bucket_of[a] + 1];
    }
    for (std::size_t b = 0; b < buckets; ++b) m_start[b + 1] += m_start[b];
    m_sorted.resize(m);
    m_fill.assign(m_start.begin(), m_start.end() - 1);
    for (std::size_t a = 0; a < m; ++a) m_sorted[m_fill[m_bucket_of[a]]++] = a;

    for (std::size_t a = 0; a < m; ++a) {
      const index_t i = members[a];
      const std::size_t first = out.size();
      const auto near = neighbour_buckets(m_cell[a]);
      for (std::size_t nb = 0; nb < near.count; ++nb) {
        const std::size_t b = near.bucket[nb];
        for (std::size_t s = m_start[b]; s < m_start[b + 1]; ++s) {
          const std::size_t c = m_sorted[s];
          const index_t j = members[c];
          if (j <= i) continue;
          const S reach =
              radius[static_cast<std::size_t>(i)] + radius[static_cast<std::size_t>(j)] + skin;
          if (distance_squared(x, i, j) >= reach * reach) continue;
          if (excluded(i, j)) continue;
          out.push_back({i, j});
        }
      }
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
    }
  }

 private:
  using cell = std::array<std::int64_t, D>;

  static S coordinate(const std::vector<S>& x, index_t i, int k) {
    return x[static_cast<std::size_t>(i) * D + static_cast<std::size_t>(k)];
  }
  static S distance_squared(const std::vector<S>& x, index_t i, index_t j) {
    S d2 = S(0);
    for (int k = 0; k < D; ++k) {
      const S d = coordinate(x, j, k) - coordinate(x, i, k);
      d2 += d * d;
    }
    return d2;
  }
  cell cell_of(const std::vector<S>& x, index_t i) const {
    using std::floor;
    cell c;
    constexpr S limit = S(1) * static_cast<S>(std::int64_t(1) << 40);
    for (int k = 0; k < D; ++k) {
      const S u = floor((coordinate(x, i, k) - m_lo[k]) / m_h);
      c[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(std::min(u, limit));
    }
    return c;
  }
  std::size_t bucket(const cell& c) const {
    std::uint64_t h = 0;
    constexpr std::uint64_t prime[3] = {73856093ULL, 19349663ULL, 83492791ULL};
    for (std::size_t k = 0; k < static_cast<std::size_t>(D); ++k)
      h ^= static_cast<std::uint64_t>(c[k]) * prime[k];
    h ^= h >> 29;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 32;
    return static_cast<std::size_t>(h) & m_mask;
  }

  static constexpr std::size_t n_near = D == 2 ? 9 : 27;
  struct near_buckets {
    std::array<std::size_t, n_near> bucket;
    std::size_t count;
  };
  /// The distinct buckets of the 3^D cells around c (two cells may share a bucket).
  near_buckets neighbour_buckets(const cell& c) const {
    near_buckets out{};
    out.count = 0;
    cell o;
    for (std::size_t n = 0; n < n_near; ++n) {
      std::size_t code = n;
      for (std::size_t k = 0; k < static_cast<std::size_t>(D); ++k) {
        o[k] = c[k] + static_cast<std::int64_t>(code % 3) - 1;
        code /= 3;
      }
      const std::size_t b = bucket(o);
      bool seen = false;
      for (std::size_t q = 0; q < out.count; ++q) seen = seen || out.bucket[q] == b;
      if (!seen) out.bucket[out.count++] = b;
    }
    return out;
  }

  S m_h{};
  vec<S, D> m_lo;
  std::size_t m_mask = 0;
  std::vector<cell> m_cell;
  std::vector<std::size_t> m_bucket_of, m_start, m_fill, m_sorted;
};

}  // namespace edem::detail
