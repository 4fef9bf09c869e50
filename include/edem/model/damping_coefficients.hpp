// SPDX-License-Identifier: MIT
#pragma once
/// Damping coefficients of a model from its springs' initial stiffness (docs/method.md
/// section 5): per particle C_i = particle_coefficient(m_i, k_i), k_i the sum over its
/// springs of k0 times the largest eigenvalue of the spring's D x D block at the node; per
/// spring c = spring_coefficient(m_eff, k0). Included by the damping policies that need it
/// (and by edem.hpp): the only header of edem that needs <Eigen/Eigenvalues>.

#include "particles.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <tuple>
#include <type_traits>
#include <vector>

namespace edem::detail {

template <class S, int D>
struct damping_coefficients {
  static constexpr bool available = true;

  /// Sets p.damping (per_particle policies) and every store's dashpots (per_spring ones)
  /// from the initial geometry, skipping broken springs.
  template <class Damping, class Stores>
  static void compute(particle_set<S, D>& p, Stores& stores,
                      const typename Damping::template params<S>& params) {
    std::fill(p.damping.begin(), p.damping.end(), S(0));
    if constexpr (Damping::per_particle || Damping::per_spring) {
      std::vector<S> node_k(p.mass.size(), S(0));
      std::apply([&](auto&... st) { (node_stiffness<Damping>(p, st, params, node_k), ...); },
                 stores);
      if constexpr (Damping::per_particle) {
        for (std::size_t i = 0; i < node_k.size(); ++i)
          p.damping[i] = Damping::particle_coefficient(params, p.mass[i], node_k[i]);
      }
    }
  }

 private:
  template <class Damping, class Store>
  static void node_stiffness(const particle_set<S, D>& p, Store& st,
                             const typename Damping::template params<S>& params,
                             std::vector<S>& node_k) {
    using K = typename Store::kinematics;
    using L = typename Store::law;
    for (std::size_t s = 0; s < st.size(); ++s) {
      if (st.broken[s]) continue;
      // initial geometry: the coefficients are those of the undeformed model, whenever
      // they are recomputed (e.g. after set_dt in the middle of a run)
      const auto x = st.gather(p.x0, s);
      const auto Ke = K::template stiffness_matrix<S, D>(st.reference[s], x, S(1));
      const S k0 = L::initial_stiffness(st.params[s]);
      S inv_m_eff = S(0);
      for (std::size_t a = 0; a < Store::n_nodes; ++a) {
        const auto idx = static_cast<Eigen::Index>(a) * D;
        const Eigen::Matrix<S, D, D> block = Ke.template block<D, D>(idx, idx);
        const S w =
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix<S, D, D>>(block, Eigen::EigenvaluesOnly)
                .eigenvalues()
                .maxCoeff();
        node_k[static_cast<std::size_t>(st.nodes[s][a])] += k0 * w;
        inv_m_eff += w * p.inv_mass[static_cast<std::size_t>(st.nodes[s][a])];
      }
      if constexpr (Damping::per_spring)
        st.dashpot[s] =
            inv_m_eff > S(0) ? Damping::spring_coefficient(params, S(1) / inv_m_eff, k0) : S(0);
    }
  }
};

}  // namespace edem::detail
