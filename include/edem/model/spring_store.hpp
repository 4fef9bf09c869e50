// SPDX-License-Identifier: MIT
#pragma once
/// One contiguous store per spring type (docs/architecture.md section 2).
///
/// Topology (node indices), geometry reference, law parameters, law history, broken flags
/// and last forces live in parallel arrays indexed by the spring's index in its store.
/// The force kernel is a plain loop over an index range: measure -> law -> scatter -P g.
///
/// Broken springs are tombstoned (flag set) rather than erased: indices that users and
/// observers hold stay valid for the whole run, and the loop needs no compaction pass. The
/// kernel evaluates a broken spring like the others and drops its results (selects, no
/// branch), so that it stays one straight loop.
///
/// Two ways to turn spring forces into nodal forces (model.hpp chooses, see `assembly`):
/// - `accumulate` (scatter, the default): the kernel computes a chunk of springs' nodal
///   forces into a small buffer, which is then added to the particles' forces in spring
///   order. On several threads each thread owns a part of the particles and adds to
///   those only (`prepare_parts`: owner computes, springs spanning parts on both sides);
/// - `compute` + `gather` (buffered): each spring writes its nodal forces into its own
///   slots of `contribution` (no sharing, so any split of the springs over threads is
///   safe), then each particle sums its slots in a fixed order (the incidence list, built
///   once per topology).
/// Either way the sums do not depend on the thread count: results are bit-identical on
/// any number of threads.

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
  static constexpr int dim = D;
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
  /// Generalised force (N or N m) of the last step's force phase: the law's force plus the
  /// spring dashpot's, at the positions the forces were computed from, i.e. at the time the
  /// step started (t_n, model::time() before the step) with central difference, at its end
  /// (t_n+1) with an integrator whose forces_at_end is true (velocity Verlet). In the step a
  /// spring breaks it keeps the value of the step before; 0 from then on.
  std::vector<S> force;
  std::vector<S> dashpot;  ///< N s/m (or N m s/rad): spring dashpot coefficient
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

  /// Springs per chunk of the scatter assembly: each chunk's nodal forces are computed by
  /// the vectorisable kernel into a small buffer (in L1: 128 x 3 nodes x D values), then
  /// added to the particles in spring order.
  static constexpr std::size_t chunk = 128;
  /// Values per spring in a chunk: every node's force (none derived), so that each nodal
  /// force is the kernel's own -P dd/dx whichever assembly and thread count runs it.
  static constexpr std::size_t full_slot = n_nodes * static_cast<std::size_t>(D);

  /// Scatter kernel over springs [begin, end): adds -P dd/dx to the nodes' forces, spring
  /// by spring in increasing order, where owned(i) for the node's particle i (always true
  /// when one thread owns every particle). Fractures go to `breaks`, in spring order.
  template <bool WithDashpot, class Owned>
  void accumulate(particle_set<S, D>& p, std::size_t begin, std::size_t end,
                  std::vector<break_record>& breaks, Owned&& owned) {
    alignas(64) S buf[chunk * full_slot];
    for (std::size_t c = begin; c < end; c += chunk) {
      const std::size_t ce = std::min(c + chunk, end);
      compute_into<WithDashpot, full_slot>(p, c, ce, buf, breaks);
      scatter(p, c, ce, buf, owned);
    }
  }
  template <bool WithDashpot>
  void accumulate(particle_set<S, D>& p, std::size_t begin, std::size_t end) {
    accumulate<WithDashpot>(p, begin, end, newly_broken, [](index_t) { return true; });
  }

  /// Adds the nodal forces in `in` (full slots of springs [begin, end)) to the particles
  /// for which owned(i) holds, in spring order.
  template <class Owned>
  void scatter(particle_set<S, D>& p, std::size_t begin, std::size_t end, const S* in,
               Owned&& owned) const {
    S* __restrict f = p.f.data();
    const nodes_type* __restrict node = nodes.data();
    for (std::size_t s = begin; s < end; ++s) {
      const S* slot = in + (s - begin) * full_slot;
      for (std::size_t a = 0; a < n_nodes; ++a) {
        const index_t i = node[s][a];
        if (!owned(i)) continue;
        // one D-vector add (a SIMD load, add and store where D allows): half the
        // dependent read-modify-writes of a scalar loop when springs share a node
        Eigen::Map<vec<S, D>>(f + particle_set<S, D>::offset(i)) +=
            Eigen::Map<const vec<S, D>>(slot + a * static_cast<std::size_t>(D));
      }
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
  template <bool WithDashpot, std::size_t Stride>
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
      // full slots hold every node; the buffered ones skip the derived node (the loop is
      // unrolled, so the test and the position are compile-time)
      constexpr bool every_node = Stride == full_slot;
      S* slot = out + (s - begin) * Stride;
      for (std::size_t a = 0; a < n_nodes; ++a) {
        if (!every_node && a == derived) continue;
        const std::size_t at = every_node ? a : stored_position(a);
        for (int k = 0; k < D; ++k)
          slot[at * D + static_cast<std::size_t>(k)] = -P * m.gradient[a][k];
      }
      if constexpr (Lw::can_break) slot[0] = snaps ? m.deformation : slot[0];
    }
    return any_broke;
  }

  /// The kernel over springs [begin, end) into out (Stride values per spring, from
  /// `begin`; zeros for a broken spring), then the fracture records of this call, in
  /// spring order, into `breaks`.
  template <bool WithDashpot, std::size_t Stride>
  void compute_into(const particle_set<S, D>& p, std::size_t begin, std::size_t end, S* out,
                    std::vector<break_record>& breaks) {
    const bool any_broke = compute_straight<WithDashpot, Stride>(
        p.x.data(), p.v.data(), nodes.data(), reference.data(), params.data(), state.data(),
        dashpot.data(), broken.data(), force.data(), out, begin, end);
    if (!any_broke) return;  // rare: the scan below runs only in a step with a fracture
    for (std::size_t s = begin; s < end; ++s) {
      if (broken[s] != 2) continue;
      broken[s] = 1;
      S* slot = out + (s - begin) * Stride;
      breaks.push_back({s, slot[0]});
      slot[0] = S(0);
    }
  }

  /// Buffered kernel over springs [begin, end): writes each spring's nodal forces into its
  /// own slots (zeros for a broken spring). Safe to run on disjoint ranges concurrently;
  /// fractures go to `breaks` (one list per thread), in increasing spring order.
  template <bool WithDashpot>
  void compute(const particle_set<S, D>& p, std::size_t begin, std::size_t end,
               std::vector<break_record>& breaks) {
    compute_into<WithDashpot, slot_size>(p, begin, end, contribution.data() + begin * slot_size,
                                         breaks);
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
    detail::require(
        size() < static_cast<std::size_t>(std::numeric_limits<index_t>::max()) / n_nodes,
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
    release_parts();
  }

  /// Scatter assembly on several threads ("owner computes"): the particles are split into
  /// contiguous parts, one per thread, and each part adds to its own particles' forces
  /// only. A spring whose nodes all lie in one part is exclusive to it. A spring that
  /// spans parts is shared: the lowest of its parts computes it into `shared_out` before
  /// the step's barrier, and every part it touches adds those values to its own nodes
  /// after it. Each particle thus receives its springs' forces in increasing spring order
  /// on any number of parts, which is the serial order: the same bits on any thread count.
  /// (LAMMPS' "newton off" treats ghost pairs alike, computing them on both sides.)
  struct run {
    std::size_t begin, end;  ///< springs [begin, end)
    std::size_t shared;      ///< their first slot in shared_out, or `exclusive`
  };
  static constexpr std::size_t exclusive = static_cast<std::size_t>(-1);
  std::vector<std::vector<run>> part_runs;    ///< per part: every spring touching it, in order
  std::vector<std::vector<run>> part_shared;  ///< per part: the staged springs it computes
  std::vector<S> shared_out;                  ///< full slots of the staged springs [N]

  /// Exclusive runs shorter than this (where a part's springs alternate with shared ones,
  /// near a part's boundary) are staged like shared springs: computed before the barrier
  /// with their neighbours, so that the kernel is not called for a handful of springs.
  static constexpr std::size_t min_exclusive_run = 16;

  /// Builds the runs for the parts [bounds[t], bounds[t + 1]) of the particles. Returns
  /// the number of springs staged (shared or in short exclusive runs).
  std::size_t prepare_parts(const std::vector<std::size_t>& bounds) {
    release_buffers();
    const std::size_t parts = bounds.size() - 1;
    part_runs.assign(parts, {});
    part_shared.assign(parts, {});
    thread_broken.resize(std::max<std::size_t>(parts, 1));
    if (parts == 1) {  // one part owns every particle: one exclusive run, nothing staged
      if (size() > 0) part_runs[0].push_back({0, size(), exclusive});
      shared_out = {};
      return 0;
    }
    const auto owner = [&](index_t i) {
      const auto it =
          std::upper_bound(bounds.begin() + 1, bounds.end(), static_cast<std::size_t>(i));
      return static_cast<std::size_t>(it - (bounds.begin() + 1));
    };
    std::vector<std::array<std::size_t, n_nodes>> own(size());
    std::vector<std::uint8_t> staged(size(), 0);
    for (std::size_t s = 0; s < size(); ++s) {
      for (std::size_t a = 0; a < n_nodes; ++a) own[s][a] = owner(nodes[s][a]);
      staged[s] = *std::min_element(own[s].begin(), own[s].end()) !=
                  *std::max_element(own[s].begin(), own[s].end());
    }
    // short exclusive runs: between two springs of the part that are staged (or the ends)
    std::vector<std::size_t> last(parts, exclusive), length(parts, 0);
    const auto close = [&](std::size_t t, std::size_t end) {
      if (length[t] > 0 && length[t] < min_exclusive_run)
        for (std::size_t s = end - length[t]; s < end; ++s) staged[s] = 1;
      length[t] = 0;
    };
    for (std::size_t s = 0; s < size(); ++s) {
      const std::size_t t = own[s][0];
      if (!staged[s]) {
        if (length[t] > 0 && last[t] + 1 != s) close(t, last[t] + 1);
        ++length[t];
        last[t] = s;
      } else {
        for (std::size_t a = 0; a < n_nodes; ++a)
          if (length[own[s][a]] > 0) close(own[s][a], last[own[s][a]] + 1);
      }
    }
    for (std::size_t t = 0; t < parts; ++t)
      if (length[t] > 0) close(t, last[t] + 1);

    const auto append = [](std::vector<run>& list, std::size_t s, std::size_t slot) {
      if (!list.empty()) {
        run& r = list.back();
        const bool same_kind = r.shared == exclusive
                                   ? slot == exclusive
                                   : slot != exclusive && r.shared + (r.end - r.begin) == slot;
        if (r.end == s && same_kind) {
          ++r.end;
          return;
        }
      }
      list.push_back({s, s + 1, slot});
    };
    std::size_t n_staged = 0;
    for (std::size_t s = 0; s < size(); ++s) {
      const auto& o = own[s];
      if (!staged[s]) {
        append(part_runs[o[0]], s, exclusive);
        continue;
      }
      const std::size_t slot = n_staged++;
      append(part_shared[*std::min_element(o.begin(), o.end())], s, slot);
      for (std::size_t a = 0; a < n_nodes; ++a)  // each part it touches, once
        if (std::find(o.begin(), o.begin() + static_cast<std::ptrdiff_t>(a), o[a]) ==
            o.begin() + static_cast<std::ptrdiff_t>(a))
          append(part_runs[o[a]], s, slot);
    }
    for (auto& list : part_runs) list.shrink_to_fit();
    for (auto& list : part_shared) list.shrink_to_fit();
    shared_out.assign(n_staged * full_slot, S(0));
    return n_staged;
  }

  /// Frees the other assembly's data.
  void release_buffers() {
    contribution = {};
    incidence = {};
    incidence_start = {};
  }
  void release_parts() {
    part_runs = {};
    part_shared = {};
    shared_out = {};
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
                return left < right;                                  // as edem::spring<...>)
              });
  }

  /// Energy stored in intact springs (laws that state one).
  [[nodiscard]] S energy(const particle_set<S, D>& p) const requires LawWithEnergy<Lw, S> {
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
