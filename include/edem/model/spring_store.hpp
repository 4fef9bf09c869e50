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
///
/// Two ways to turn spring forces into nodal forces (model.hpp chooses, see `assembly`):
/// - `accumulate`: scatter -P g straight into the particles' force array, spring by spring
///   (serial only: two springs sharing a node would race);
/// - `compute` + `gather`: each spring writes its nodal forces into its own slots of
///   `contribution` (no sharing, so any split of the springs over threads is safe), then
///   each particle sums its slots in a fixed order (the incidence list, built once per
///   topology). The sums do not depend on the thread count: results are bit-identical on
///   any number of threads.

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "particles.hpp"

#include <algorithm>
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

  /// Buffered assembly: nodal forces of spring s at [s * slot_size, (s + 1) * slot_size) [N],
  /// one D-vector per stored node (every node but `derived`, see below).
  std::vector<S> contribution;
  /// Buffered assembly: the entries (s * arity + a: spring s, node a) of particle i are
  /// incidence[incidence_start[i] .. incidence_start[i + 1]), in increasing spring order.
  std::vector<index_t> incidence_start;
  std::vector<index_t> incidence;
  /// Fracture records of each thread of the last buffered compute, merged in spring order.
  std::vector<std::vector<break_record>> thread_broken;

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
    const S* src = flat.data();
    for (std::size_t a = 0; a < n_nodes; ++a) {
      // indexed element loads (not a pointer per node): the form compilers turn into SIMD
      // gathers when they vectorise a kernel across springs
      const std::size_t o = particle_set<S, D>::offset(nodes[s][a]);
      for (int k = 0; k < D; ++k) out[a][k] = src[o + static_cast<std::size_t>(k)];
    }
    return out;
  }

  /// The per-spring physics shared by both assemblies: measure -> law -> P (with the
  /// dashpot term c dd/dt when `WithDashpot`). Calls `out(a, F_a)` with the force on each
  /// node, or records the fracture in `breaks` and returns false.
  template <bool WithDashpot, class Out>
  bool evaluate_one(const particle_set<S, D>& p, std::size_t s,
                    std::vector<break_record>& breaks, Out&& out) {
    const auto x = gather(p.x, s);
    const auto m = Kin::template measure<S, D>(reference[s], x);
    const law_response<S> r = Lw::evaluate(params[s], state[s], m.deformation);
    if constexpr (Lw::can_break) {
      if (r.broken) {
        broken[s] = 1;
        breaks.push_back({s, m.deformation});  // rare; force[s] keeps the last force
        return false;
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
    for (std::size_t a = 0; a < n_nodes; ++a) out(a, vec<S, D>(-P * m.gradient[a]));
    return true;
  }

  /// Scatter kernel over springs [begin, end): adds -P dd/dx to the nodes' forces.
  template <bool WithDashpot>
  void accumulate(particle_set<S, D>& p, std::size_t begin, std::size_t end) {
    for (std::size_t s = begin; s < end; ++s) {
      // checked for every law, not only those that can break: a spring can also be removed
      // from outside (a frame joint whose partner component broke)
      if (broken[s]) continue;
      evaluate_one<WithDashpot>(p, s, newly_broken, [&](std::size_t a, const vec<S, D>& F) {
        Eigen::Map<vec<S, D>>(p.f.data() + particle_set<S, D>::offset(nodes[s][a])) += F;
      });
    }
  }

  /// A kinematics whose gradients sum to zero (translation invariance, so its forces sum
  /// to zero) may name the node whose force is minus the sum of the others'
  /// (`static constexpr int derived_node`): that node's force is then not stored but formed
  /// in the gather, which cuts the buffer's memory traffic by 1/arity.
  static constexpr std::size_t derived = [] {
    if constexpr (requires { Kin::derived_node; })
      return static_cast<std::size_t>(Kin::derived_node);
    else
      return n_nodes;  // none
  }();
  static_assert(derived <= n_nodes, "edem kinematics: derived_node must be a node index");
  static constexpr std::size_t stored_nodes = derived < n_nodes ? n_nodes - 1 : n_nodes;
  static constexpr std::size_t slot_size = stored_nodes * static_cast<std::size_t>(D);
  /// Position of node a's force among the stored ones (a != derived).
  static constexpr std::size_t stored_position(std::size_t a) { return a < derived ? a : a - 1; }

  /// The buffered kernel's loop: straight-line code (no early exit, selects instead of
  /// branches) so that the compiler can vectorise across springs where the law allows it.
  /// Raw restrict parameters (not members) tell the compiler that the arrays do not
  /// overlap, which it needs to vectorise; with GCC and Clang that also takes
  /// -fno-math-errno (sqrt) and, for gathers, a target with them (e.g. -march=x86-64-v3).
  ///
  /// A broken spring (dead[s] != 0) is evaluated like the others and its results dropped:
  /// force and slots zero, law history unchanged. For a law that can break, a spring that
  /// breaks now is marked dead[s] = 2, keeps its last force (the force before fracture) and
  /// has its deformation parked in its first slot; the return value says whether any did,
  /// and compute() then turns those marks into fracture records.
  template <bool WithDashpot>
  static bool compute_straight(const S* __restrict xs, const S* __restrict vs,
                               const nodes_type* __restrict node,
                               const reference_type* __restrict ref,
                               const params_type* __restrict par, state_type* __restrict hist,
                               const S* __restrict damp, std::uint8_t* __restrict dead,
                               S* __restrict last, S* __restrict out, std::size_t begin,
                               std::size_t end) {
    bool any_broke = false;
    for (std::size_t s = begin; s < end; ++s) {
      std::array<vec<S, D>, n_nodes> x;
      for (std::size_t a = 0; a < n_nodes; ++a) {
        const std::size_t o = particle_set<S, D>::offset(node[s][a]);
        for (int k = 0; k < D; ++k) x[a][k] = xs[o + static_cast<std::size_t>(k)];
      }
      const auto m = Kin::template measure<S, D>(ref[s], x);
      const bool alive = dead[s] == 0;
      bool intact = alive, snaps = false;
      S P;
      state_type h = hist[s];
      const law_response<S> r = Lw::evaluate(par[s], h, m.deformation);
      if (alive) hist[s] = h;  // (an empty history: nothing to store)
      if constexpr (Lw::can_break) {
        snaps = alive & r.broken;
        intact = alive & !r.broken;
        any_broke |= snaps;
        dead[s] = snaps ? std::uint8_t(2) : dead[s];
      }
      P = r.force;
      if constexpr (WithDashpot) {
        S rate = S(0);
        for (std::size_t a = 0; a < n_nodes; ++a) {
          const std::size_t o = particle_set<S, D>::offset(node[s][a]);
          for (int k = 0; k < D; ++k)
            rate += m.gradient[a][k] * vs[o + static_cast<std::size_t>(k)];
        }
        P += damp[s] * rate;
      } else {
        (void)vs;
        (void)damp;
      }
      P = intact ? P : S(0);
      if constexpr (Lw::can_break)
        last[s] = snaps ? last[s] : P;
      else
        last[s] = P;
      S* slot = out + s * slot_size;
      for (std::size_t a = 0; a < n_nodes; ++a) {
        if (a == derived) continue;  // compile-time: the loop is unrolled
        for (int k = 0; k < D; ++k)
          slot[stored_position(a) * D + static_cast<std::size_t>(k)] = -P * m.gradient[a][k];
      }
      if constexpr (Lw::can_break) slot[0] = snaps ? m.deformation : slot[0];
    }
    return any_broke;
  }

  /// Buffered kernel over springs [begin, end): writes each spring's nodal forces into its
  /// own slots (zeros for a broken spring). Safe to run on disjoint ranges concurrently;
  /// fractures go to `breaks` (one list per thread), in increasing spring order.
  template <bool WithDashpot>
  void compute(const particle_set<S, D>& p, std::size_t begin, std::size_t end,
               std::vector<break_record>& breaks) {
    S* out = contribution.data();
    const bool any_broke = compute_straight<WithDashpot>(
        p.x.data(), p.v.data(), nodes.data(), reference.data(), params.data(), state.data(),
        dashpot.data(), broken.data(), force.data(), out, begin, end);
    if (!any_broke) return;  // rare: the scan below runs only in a step with a fracture
    for (std::size_t s = begin; s < end; ++s) {
      if (broken[s] != 2) continue;
      broken[s] = 1;
      S* slot = out + s * slot_size;
      breaks.push_back({s, slot[0]});
      slot[0] = S(0);
    }
  }

  /// Buffered assembly, second pass: adds the forces of particles [begin, end) to f, each
  /// particle's springs summed in increasing spring order. A derived node's force is
  /// minus the sum of its spring's stored ones; the weights (1, 0 or -1) select without a
  /// branch, and multiplying by them is exact.
  void gather_forces(particle_set<S, D>& p, std::size_t begin, std::size_t end) const {
    const S* __restrict in = contribution.data();
    S* __restrict f = p.f.data();
    for (std::size_t i = begin; i < end; ++i) {
      S sum[D] = {};
      const auto e0 = static_cast<std::size_t>(incidence_start[i]);
      const auto e1 = static_cast<std::size_t>(incidence_start[i + 1]);
      for (std::size_t e = e0; e < e1; ++e) {
        const auto entry = static_cast<std::size_t>(incidence[e]);
        const std::size_t s = entry / n_nodes;
        const std::size_t a = entry % n_nodes;
        const S* c = in + s * slot_size;
        if constexpr (derived < n_nodes) {
          const bool is_derived = a == derived;
          const std::size_t pos = is_derived ? 0 : stored_position(a);
          for (std::size_t j = 0; j < stored_nodes; ++j) {
            const S w = is_derived ? S(-1) : (j == pos ? S(1) : S(0));
            for (int k = 0; k < D; ++k) sum[k] += w * c[j * D + static_cast<std::size_t>(k)];
          }
        } else {
          for (int k = 0; k < D; ++k) sum[k] += c[a * D + static_cast<std::size_t>(k)];
        }
      }
      for (int k = 0; k < D; ++k) f[i * D + static_cast<std::size_t>(k)] += sum[k];
    }
  }

  /// Builds the incidence lists and sizes the buffers (after any change of topology).
  void prepare_buffers(std::size_t particles, std::size_t threads) {
    detail::require(size() < static_cast<std::size_t>(std::numeric_limits<index_t>::max()) / n_nodes,
                    "springs in one store", size(), "fewer than (2^31 - 1) / arity");
    contribution.assign(size() * slot_size, S(0));
    incidence_start.assign(particles + 1, 0);
    for (const auto& n : nodes)
      for (const index_t i : n) ++incidence_start[static_cast<std::size_t>(i) + 1];
    for (std::size_t i = 0; i < particles; ++i) incidence_start[i + 1] += incidence_start[i];
    incidence.assign(static_cast<std::size_t>(incidence_start[particles]), 0);
    std::vector<index_t> fill(incidence_start.begin(), incidence_start.end() - 1);
    for (std::size_t s = 0; s < size(); ++s)
      for (std::size_t a = 0; a < n_nodes; ++a)
        incidence[static_cast<std::size_t>(fill[static_cast<std::size_t>(nodes[s][a])]++)] =
            static_cast<index_t>(s * n_nodes + a);
    thread_broken.resize(threads);
  }

  /// Moves the threads' fracture records into newly_broken, in increasing spring order.
  void merge_thread_breaks() {
    for (auto& list : thread_broken) {
      newly_broken.insert(newly_broken.end(), list.begin(), list.end());
      list.clear();
    }
    std::sort(newly_broken.begin(), newly_broken.end(),
              [](const break_record& a, const break_record& b) {
                const std::size_t left = a.spring, right = b.spring;  // (a.spring < would parse
                return left < right;                                 // as edem::spring<...>)
              });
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
