// SPDX-License-Identifier: MIT
#pragma once
/// The stable time step of a model (docs/method.md section 6): an upper bound on the
/// highest natural circular frequency by Gershgorin's theorem on M^-1 K.

#include "particles.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <vector>

namespace edem::detail {

/// omega_max [rad/s] <= max over unconstrained rows r of sum_c |K_rc| / m_r, K assembled
/// from each intact spring's largest stiffness at the current geometry, on the unknowns
/// only: rows and columns with constrained[r] != 0 are left out (a fixed or prescribed
/// coordinate is not an unknown, so the bound is Gershgorin's on M_ff^-1 K_ff).
template <class S, int D, class Stores>
S omega_max_estimate(const particle_set<S, D>& p, const Stores& stores,
                     const std::vector<std::uint8_t>& constrained) {
  const std::size_t n = p.x.size();
  std::vector<S> row(n, S(0));
  const auto add_store = [&](const auto& st) {
    using St = std::decay_t<decltype(st)>;
    using K = typename St::kinematics;
    using L = typename St::law;
    for (std::size_t s = 0; s < st.size(); ++s) {
      if (st.broken[s]) continue;
      const auto Ke = K::template stiffness_matrix<S, D>(st.reference[s], st.gather(p.x, s),
                                                         L::max_stiffness(st.params[s]));
      for (std::size_t a = 0; a < St::n_nodes; ++a)
        for (int k = 0; k < D; ++k) {
          const auto r = static_cast<Eigen::Index>(a) * D + k;
          S sum = S(0);
          for (std::size_t b = 0; b < St::n_nodes; ++b)
            for (int l = 0; l < D; ++l) {
              if (constrained[p.offset(st.nodes[s][b]) + static_cast<std::size_t>(l)]) continue;
              using std::abs;
              sum += abs(Ke(r, static_cast<Eigen::Index>(b) * D + l));
            }
          row[p.offset(st.nodes[s][a]) + static_cast<std::size_t>(k)] += sum;
        }
    }
  };
  std::apply([&](const auto&... st) { (add_store(st), ...); }, stores);
  S w2 = S(0);
  for (std::size_t r = 0; r < n; ++r)
    if (!constrained[r]) w2 = std::max(w2, row[r] * p.inv_mass[r / D]);
  using std::sqrt;
  return sqrt(w2);
}

}  // namespace edem::detail
