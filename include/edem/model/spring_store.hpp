// SPDX-License-Identifier: MIT
#pragma once
/// One contiguous store per spring type (DESIGN.md section 2).
///
/// Topology (node indices), geometry reference, law parameters, law history, broken flags
/// and last forces live in parallel arrays indexed by the spring's index in its store.
/// The force kernel is a plain loop over an index range: measure -> law -> scatter -P g.
///
/// Broken springs are tombstoned (flag set, skipped) rather than erased: indices that users
/// and observers hold stay valid for the whole run, and the loop needs no compaction pass.
/// The cost is one predictable branch per spring.

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "particles.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace edem {

template <class S, int D, class Kin, class Lw>
struct spring_store {
  static_assert(detail::check_kinematics<Kin, S, D>());
  static_assert(detail::check_law<Lw, S>());

  using kinematics = Kin;
  using law = Lw;
  static constexpr int arity = Kin::arity;
  static constexpr std::size_t n_nodes = static_cast<std::size_t>(arity);
  using nodes_type = std::array<index_t, n_nodes>;
  using reference_type = typename Kin::template reference<S, D>;
  using params_type = typename Lw::template params<S>;
  using state_type = typename Lw::template state<S>;

  std::vector<nodes_type> nodes;          ///< particle indices of each spring
  std::vector<reference_type> reference;  ///< rest geometry (L0, s0, theta0)
  std::vector<params_type> params;        ///< law constants
  std::vector<state_type> state;          ///< law history
  std::vector<std::uint8_t> broken;       ///< 1 once the law has reported fracture
  std::vector<S> force;                   ///< last generalised force (N or N m), 0 if broken
  std::vector<S> dashpot;                 ///< N s/m (or N m s/rad): spring dashpot coefficient
  /// A spring that broke in the current step, with its deformation when it broke.
  struct break_record {
    std::size_t spring;
    S deformation;  ///< m or rad
  };
  std::vector<break_record> newly_broken;  ///< filled by the kernel, emptied between steps

  [[nodiscard]] std::size_t size() const { return nodes.size(); }

  std::size_t add(const nodes_type& n, const reference_type& ref, const params_type& p) {
    Kin::template validate<S, D>(ref);
    Lw::validate(p);
    nodes.push_back(n);
    reference.push_back(ref);
    params.push_back(p);
    state.push_back(state_type{});
    broken.push_back(0);
    force.push_back(S(0));
    dashpot.push_back(S(0));
    return nodes.size() - 1;
  }

  [[nodiscard]] std::array<vec<S, D>, n_nodes> gather(const std::vector<S>& flat,
                                                      std::size_t s) const {
    std::array<vec<S, D>, n_nodes> out;
    for (std::size_t a = 0; a < n_nodes; ++a)
      out[a] = Eigen::Map<const vec<S, D>>(flat.data() + particle_set<S, D>::offset(nodes[s][a]));
    return out;
  }

  /// Force kernel over springs [begin, end). Adds -P dd/dx to the nodes' forces; with
  /// `WithDashpot` P includes c * dd/dt (dd/dt = sum of gradient . velocity).
  template <bool WithDashpot>
  void accumulate(particle_set<S, D>& p, std::size_t begin, std::size_t end) {
    for (std::size_t s = begin; s < end; ++s) {
      // checked for every law, not only those that can break: a spring can also be removed
      // from outside (a frame joint whose partner component broke)
      if (broken[s]) continue;
      const auto x = gather(p.x, s);
      const auto m = Kin::template measure<S, D>(reference[s], x);
      const law_response<S> r = Lw::evaluate(params[s], state[s], m.deformation);
      if constexpr (Lw::can_break) {
        if (r.broken) {
          broken[s] = 1;
          newly_broken.push_back({s, m.deformation});  // rare; force[s] keeps the last force
          continue;
        }
      }
      S P = r.force;
      if constexpr (WithDashpot) {
        S rate = S(0);
        for (std::size_t a = 0; a < n_nodes; ++a)
          rate += m.gradient[a].dot(
              Eigen::Map<const vec<S, D>>(p.v.data() + particle_set<S, D>::offset(nodes[s][a])));
        P += dashpot[s] * rate;
      }
      force[s] = P;
      for (std::size_t a = 0; a < n_nodes; ++a)
        Eigen::Map<vec<S, D>>(p.f.data() + particle_set<S, D>::offset(nodes[s][a])) -=
            P * m.gradient[a];
    }
  }

  /// Energy stored in intact springs (laws that state one).
  [[nodiscard]] S energy(const particle_set<S, D>& p) const
    requires LawWithEnergy<Lw, S>
  {
    S e = S(0);
    for (std::size_t s = 0; s < size(); ++s) {
      if (broken[s]) continue;
      const auto m = Kin::template measure<S, D>(reference[s], gather(p.x, s));
      e += Lw::energy(params[s], state[s], m.deformation);
    }
    return e;
  }
};

}  // namespace edem
