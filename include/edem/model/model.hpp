// SPDX-License-Identifier: MIT
#pragma once
/// The model: particles, one store per spring type, constraints, loads, and the step.
///
///     using wall = edem::model<double, 2, edem::particle_viscous, edem::central_difference,
///                              edem::spring<edem::axial, edem::linear>,
///                              edem::spring<edem::angular, edem::linear>>;
///
/// Everything that varies by type is a template argument, so the step is a fixed sequence
/// of inlined loops: no virtual call and no branch on spring type inside a loop.
/// Driven nodes, nodal loads and their time functions are per-node (a handful per model)
/// and use std::function; nothing per spring does.

#include "../concepts.hpp"
#include "../detail/parallel.hpp"
#include "../detail/require.hpp"
#include "events.hpp"
#include "particles.hpp"
#include "spring_store.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace edem {

/// Thrown when positions become non-finite: names the step and the particle.
struct nonfinite_state : std::runtime_error {
  std::uint64_t step;
  index_t particle;
  nonfinite_state(std::uint64_t step_, index_t particle_, const std::string& what)
      : std::runtime_error(what), step(step_), particle(particle_) {}
};

/// Which side of a one-sided roller is forbidden.
enum class roller_side {
  below_max,  ///< coordinate may not exceed the bound (blocks upward motion for y)
  above_min,  ///< coordinate may not fall below the bound
};

/// How spring forces become nodal forces (spring_store.hpp).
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
template <class T, class... Ts>
constexpr std::size_t index_of() {
  constexpr bool matches[] = {std::is_same_v<T, Ts>...};
  for (std::size_t i = 0; i < sizeof...(Ts); ++i)
    if (matches[i]) return i;
  return sizeof...(Ts);
}
template <class... Ts>
constexpr bool all_distinct() {
  constexpr std::size_t n = sizeof...(Ts);
  constexpr std::size_t idx[] = {index_of<Ts, Ts...>()...};
  for (std::size_t i = 0; i < n; ++i)
    if (idx[i] != i) return false;
  return true;
}
}  // namespace detail

template <class S, int D, class Damping, class Integrator, class... Springs>
class model {
  static_assert(std::is_floating_point_v<S> || !std::is_integral_v<S>,
                "edem::model: the scalar type must be a floating-point-like type");
  static_assert(D == 2 || D == 3, "edem::model: dimension must be 2 or 3");
  static_assert(sizeof...(Springs) > 0, "edem::model: give at least one spring type");
  static_assert(detail::all_distinct<Springs...>(),
                "edem::model: each spring type may appear only once in the list");

 public:
  using scalar = S;
  static constexpr int dim = D;
  using damping_policy = Damping;
  using integrator = Integrator;
  using damping_params = typename Damping::template params<S>;
  using particles_type = particle_set<S, D>;
  using vector = vec<S, D>;
  template <class Spring>
  using store_type =
      spring_store<S, D, typename Spring::kinematics, typename Spring::law>;
  using stores_type = std::tuple<store_type<Springs>...>;
  template <class Spring>
  static constexpr std::size_t store_index = detail::index_of<Spring, Springs...>();

  /// dt in s. Damping parameters per the policy (e.g. {h} for particle_viscous).
  explicit model(S dt, damping_params damping = {}) : m_damping(damping) {
    set_dt(dt);
    Damping::validate(m_damping);
  }

  // ----- building --------------------------------------------------------------------

  index_t add_particle(const vector& position, S mass) {
    m_dirty = true;
    return m_particles.add(position, mass);
  }

  /// Adds a spring whose rest geometry is taken from the nodes' current positions.
  template <class Spring>
  std::size_t add(const typename store_type<Spring>::nodes_type& nodes,
                  const typename store_type<Spring>::params_type& params) {
    check_nodes<Spring>(nodes);
    using K = typename Spring::kinematics;
    const auto ref = K::template reference_from<S, D>(gather_initial<Spring>(nodes));
    return add<Spring>(nodes, params, ref);
  }

  /// Adds a spring with an explicit rest geometry (L0, s0 or theta0).
  template <class Spring>
  std::size_t add(const typename store_type<Spring>::nodes_type& nodes,
                  const typename store_type<Spring>::params_type& params,
                  const typename store_type<Spring>::reference_type& reference) {
    static_assert(store_index<Spring> < sizeof...(Springs),
                  "edem::model::add: this spring type is not in the model's spring list");
    check_nodes<Spring>(nodes);
    m_dirty = true;
    return springs<Spring>().add(nodes, reference, params);
  }

  /// Fixes every coordinate of particle i at its current position.
  void fix(index_t i) {
    for (int k = 0; k < D; ++k) fix(i, k);
  }
  /// Fixes coordinate k of particle i at its current value.
  void fix(index_t i, int k) {
    check_dof(i, k);
    check_not_driven(i, k, "fix");
    m_fixed.push_back({i, k, m_particles.x[m_particles.offset(i) + static_cast<std::size_t>(k)]});
    m_dirty = true;
  }

  /// One-sided roller: coordinate k of particle i may not pass `bound` [m] on the given
  /// side. A particle that would pass it is put back on the bound with zero velocity in
  /// that direction (a perfectly plastic contact); it may leave the bound freely.
  void add_roller(index_t i, int k, S bound, roller_side side) {
    check_dof(i, k);
    detail::require_finite("roller bound [m]", bound);
    m_rollers.push_back({i, k, bound, side});
  }

  /// Prescribed motion: coordinate k of particle i follows x0_k + u(t), u in m, t in s.
  void prescribe(index_t i, int k, std::function<S(S)> displacement) {
    check_dof(i, k);
    check_not_driven(i, k, "prescribe");
    detail::require(static_cast<bool>(displacement), "prescribed displacement function",
                    "empty", "a callable u(t) [m]");
    m_prescribed.push_back({i, k, std::move(displacement)});
    m_dirty = true;
  }
  /// Prescribed constant velocity [m/s] of coordinate k of particle i, from t = 0.
  void prescribe_velocity(index_t i, int k, S velocity) {
    detail::require_finite("prescribed velocity [m/s]", velocity);
    prescribe(i, k, [velocity](S t) { return velocity * t; });
  }

  /// Nodal force F [N] on particle i, scaled by factor(t) (constant 1 if not given).
  void add_load(index_t i, const vector& force, std::function<S(S)> factor = {}) {
    check_particle(i, "load particle index");
    detail::require(detail::is_finite(force), "nodal load [N]", force, "finite components");
    m_loads.push_back({i, force, std::move(factor)});
    m_loads_dirty = true;  // both assemblies keep the loads sorted by particle
  }

  /// Gravitational acceleration [m/s^2] acting on every particle (m g).
  void set_gravity(const vector& g) {
    detail::require(detail::is_finite(g), "gravity [m/s^2]", g, "finite components");
    m_gravity = g;
    m_has_gravity = !g.isZero();
  }

  /// Uniform base excitation in relative coordinates: every particle receives the inertial
  /// force -m a_g(t) [N], a_g in m/s^2 (a time function, e.g. an interpolated record).
  /// Positions and velocities are then relative to the moving ground, so fixed supports
  /// stay fixed and damping acts on relative velocity. An empty function removes it.
  void set_ground_acceleration(std::function<vector(S)> a_g) {
    m_ground = std::move(a_g);
  }
  [[nodiscard]] bool has_ground_acceleration() const { return static_cast<bool>(m_ground); }

  void set_damping(const damping_params& p) {
    Damping::validate(p);
    m_damping = p;
    m_dirty = true;
  }

  void set_dt(S dt) {
    detail::require_positive("time step dt [s]", dt);
    m_dt = dt;
    m_dirty = true;
  }

  /// Force assembly (default: scatter). Either is deterministic on any thread count; the
  /// two differ in the last bits (they sum a particle's forces in different groupings).
  void set_assembly(assembly a) {
    m_assembly = a;
    m_dirty = true;
  }
  [[nodiscard]] assembly assembly_mode() const { return m_assembly; }

  /// Threads for the step's parallel phases (OpenMP; 1 = serial, the default). Results
  /// do not depend on it, in either assembly. Without OpenMP any value runs serially.
  /// Models with fewer than `min_springs` springs step on one thread anyway (a fork and
  /// two barriers per step cost more than they save on small models; see
  /// default_parallel_min_springs).
  void set_threads(int threads, std::size_t min_springs = default_parallel_min_springs) {
    detail::require(threads >= 1, "thread count", threads, ">= 1");
    m_threads = threads;
    m_parallel_min_springs = min_springs;
    m_dirty = true;
  }
  [[nodiscard]] int threads() const { return m_threads; }

  /// Opt out of the stable-time-step check (for experiments with the scheme itself).
  void allow_unstable_dt(bool allow = true) { m_allow_unstable_dt = allow; }

  // ----- access -----------------------------------------------------------------------

  particles_type& particles() { return m_particles; }
  const particles_type& particles() const { return m_particles; }
  template <class Spring>
  store_type<Spring>& springs() {
    return std::get<store_index<Spring>>(m_stores);
  }
  template <class Spring>
  const store_type<Spring>& springs() const {
    return std::get<store_index<Spring>>(m_stores);
  }
  stores_type& stores() { return m_stores; }
  const stores_type& stores() const { return m_stores; }

  [[nodiscard]] S dt() const { return m_dt; }
  [[nodiscard]] S time() const { return m_time; }
  [[nodiscard]] std::uint64_t step_count() const { return m_step; }
  [[nodiscard]] std::size_t broken_count() const { return m_broken; }
  [[nodiscard]] const damping_params& damping() const { return m_damping; }

  /// The supports and loads as numbers, for fingerprints (io/checkpoint.hpp): calls
  /// put(kind, particle, coordinate, value) for every fixed ('f', value: the position),
  /// prescribed ('p', 0), roller ('r' below_max / 'R' above_min, the bound) coordinate and
  /// every nodal load component ('l', or 'L' with a time factor: the force), in the order
  /// they were added, then gravity ('g', particle -1) and 'a' (-1, -1, 1 or 0) for whether a
  /// ground acceleration is set. Time functions are code: only their presence shows.
  template <class Put>
  void describe_setup(Put&& put) const {
    for (const auto& d : m_fixed) put('f', d.i, d.k, d.value);
    for (const auto& d : m_prescribed) put('p', d.i, d.k, S(0));
    for (const auto& r : m_rollers)
      put(r.side == roller_side::below_max ? 'r' : 'R', r.i, r.k, r.bound);
    for (const auto& l : m_loads)
      for (int k = 0; k < D; ++k) put(l.factor ? 'L' : 'l', l.i, k, l.force[k]);
    for (int k = 0; k < D; ++k) put('g', index_t(-1), k, m_gravity[k]);
    put('a', index_t(-1), -1, m_ground ? S(1) : S(0));
  }

  /// The clock and fracture count of a run, for checkpoint/restart (io/checkpoint.hpp):
  /// together with the particle arrays and the spring stores' state, broken and force
  /// arrays it is the whole mutable state of a model (loads and prescribed motions are
  /// functions of time, constraints are part of the build).
  struct clock_state {
    std::uint64_t step = 0;
    S time = S(0);
    std::size_t broken = 0;
  };
  [[nodiscard]] clock_state clock() const { return {m_step, m_time, m_broken}; }
  void restore_clock(const clock_state& c) {
    detail::require_finite("restored time [s]", c.time);
    m_step = c.step;
    m_time = c.time;
    m_broken = c.broken;
  }

  /// Upper bound on the highest natural circular frequency [rad/s] by Gershgorin's theorem
  /// on M^-1 K, K assembled from each spring's largest stiffness at the current geometry.
  /// Rows of fixed and prescribed coordinates are left out (they are not unknowns).
  /// Only the material stiffness enters: the geometric stiffness of prestressed springs
  /// (P/L for axial, M d2theta/dx2 for angular) is left out, which is negligible at timber
  /// strains but means a strongly prestressed model can exceed the estimate.
  [[nodiscard]] S omega_max_estimate() const {
    const std::size_t n = m_particles.x.size();
    std::vector<S> row(n, S(0));
    for_each_store([&](const auto& st) {
      using St = std::decay_t<decltype(st)>;
      using K = typename St::kinematics;
      using L = typename St::law;
      for (std::size_t s = 0; s < st.size(); ++s) {
        if (st.broken[s]) continue;
        const auto Ke = K::template stiffness_matrix<S, D>(st.reference[s], st.gather(m_particles.x, s),
                                                           L::max_stiffness(st.params[s]));
        for (std::size_t a = 0; a < St::n_nodes; ++a)
          for (int k = 0; k < D; ++k) {
            const auto r = static_cast<Eigen::Index>(a) * D + k;
            row[m_particles.offset(st.nodes[s][a]) + static_cast<std::size_t>(k)] +=
                Ke.row(r).cwiseAbs().sum();
          }
      }
    });
    std::vector<std::uint8_t> constrained = constrained_dofs();
    S w2 = S(0);
    for (std::size_t r = 0; r < n; ++r)
      if (!constrained[r]) w2 = std::max(w2, row[r] * m_particles.inv_mass[r / D]);
    using std::sqrt;
    return sqrt(w2);
  }

  /// Largest stable central-difference step by the Gershgorin bound: 2 / omega_max [s].
  /// The bound is conservative (a slightly larger dt may still be stable).
  [[nodiscard]] S stable_dt() const {
    const S w = omega_max_estimate();
    return w > S(0) ? S(2) / w : std::numeric_limits<S>::infinity();
  }

  /// Kinetic energy [J] from the stored velocities (half-step velocities for central
  /// difference: use it for balances with that in mind).
  [[nodiscard]] S kinetic_energy() const {
    S e = S(0);
    for (std::size_t r = 0; r < m_particles.v.size(); ++r)
      e += m_particles.mass[r / D] * m_particles.v[r] * m_particles.v[r] / S(2);
    return e;
  }

  /// Elastic energy [J] stored in intact springs (all laws must state their energy).
  [[nodiscard]] S spring_energy() const {
    S e = S(0);
    for_each_store([&](const auto& st) { e += st.energy(m_particles); });
    return e;
  }

  // ----- the step ---------------------------------------------------------------------

  /// One explicit step, phases in the method's order (docs/architecture.md section 3).
  template <class Observer = null_observer>
  void step(Observer& observer) {
    prepare();
    constexpr bool damped = Damping::per_particle;
    const S t_forces = Integrator::forces_at_end ? m_time + m_dt : m_time;

    if constexpr (integrator_moves_before_forces()) {
      for_particle_blocks([&](std::size_t b, std::size_t e) {
        Integrator::template before_forces<damped>(m_particles, m_dt, b, e);
      });
    }
    if constexpr (Integrator::forces_at_end) apply_constraints();  // x(n+1) is known here
    apply_prescribed_motion(t_forces);                // driven nodes at force time
    const auto integrate = [&](std::size_t b, std::size_t e) {  // damping + integration
      Integrator::template after_forces<damped>(m_particles, m_dt, b, e);
      m_block_nonfinite[b / block_size] = !all_finite(b, e);  // x is final here
    };
    // forces (springs, body forces, loads) and, block by block as each block's forces
    // are complete, damping + integration: one parallel region per step
    assemble(t_forces, integrate);
    apply_constraints();                              // fixed, prescribed, rollers at t+dt
    const std::uint64_t this_step = m_step;
    const S this_time = m_time;
    m_time += m_dt;
    ++m_step;
    check_finite(this_step);                          // a non-finite position throws
    fracture_bookkeeping(observer, this_step, this_time);
    if constexpr (requires { observer.on_step(*this); }) observer.on_step(*this);
  }

  void step() {
    null_observer none;
    step(none);
  }

  template <class Observer = null_observer>
  void run(std::uint64_t steps, Observer& observer) {
    for (std::uint64_t n = 0; n < steps; ++n) step(observer);
  }
  void run(std::uint64_t steps) {
    null_observer none;
    run(steps, none);
  }

  /// Forces at the current positions without stepping (clears and refills particles.f).
  /// Law history is advanced as in a step, so use it on elastic models or copies.
  void evaluate_forces() {
    prepare();
    compute_forces(m_time);
  }

  /// Builds now what the first step after a change builds anyway: damping coefficients,
  /// the stable time-step check (throws std::domain_error for an unstable dt), incidence
  /// lists and buffers, the loads' order. Does nothing when nothing changed; after
  /// add_load only the loads are re-sorted. Call it to get the dt error up front, or
  /// before restoring a checkpoint (io/checkpoint.hpp).
  void prepare() {
    if (!m_dirty) {  // springs added to a store directly (springs<S>().add) count too
      std::size_t total = 0;
      for_each_store([&](const auto& st) { total += st.size(); });
      m_dirty = total != m_spring_total;
    }
    if (m_dirty) {
      rebuild();
    } else if (m_loads_dirty) {
      const std::size_t known = m_load_order.size();  // the loads of the last sort
      sort_loads();
      if constexpr (Integrator::forces_at_end) {
        // f(t) was formed at the end of the last step and starts the next one: add the new
        // loads to it, as a full force evaluation at t would
        for (std::size_t n = known; n < m_loads.size(); ++n) {
          const auto& l = m_loads[n];
          const S factor = l.factor ? l.factor(m_time) : S(1);
          Eigen::Map<vector>(m_particles.f.data() + m_particles.offset(l.i)) += factor * l.force;
        }
      }
    }
  }

 private:
  struct fixed_dof {
    index_t i;
    int k;
    S value;
  };
  struct roller {
    index_t i;
    int k;
    S bound;
    roller_side side;
  };
  struct prescribed_dof {
    index_t i;
    int k;
    std::function<S(S)> u;
  };
  struct nodal_load {
    index_t i;
    vector force;
    std::function<S(S)> factor;
  };

  template <class F>
  void for_each_store(F&& f) {
    std::apply([&](auto&... st) { (f(st), ...); }, m_stores);
  }
  template <class F>
  void for_each_store(F&& f) const {
    std::apply([&](const auto&... st) { (f(st), ...); }, m_stores);
  }
  template <class F>
  void for_each_store_indexed(F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (f(std::integral_constant<std::size_t, I>{}, std::get<I>(m_stores)), ...);
    }(std::index_sequence_for<Springs...>{});
  }

  void check_particle(index_t i, const char* what) const {
    detail::require(i >= 0 && i < m_particles.size(), what, i,
                    "an index in [0, " + std::to_string(m_particles.size()) + ")");
  }
  void check_dof(index_t i, int k) const {
    check_particle(i, "constrained particle index");
    detail::require(k >= 0 && k < D, "coordinate index", k,
                    "0.." + std::to_string(D - 1));
  }
  /// A coordinate is either fixed or prescribed, once: a second rule would silently win.
  void check_not_driven(index_t i, int k, const char* action) const {
    const auto taken = [&](const auto& list) {
      return std::any_of(list.begin(), list.end(),
                         [&](const auto& d) { return d.i == i && d.k == k; });
    };
    detail::require(!taken(m_fixed) && !taken(m_prescribed),
                    std::string(action) + ": coordinate " + std::to_string(k) + " of particle",
                    i, "a coordinate that is not already fixed or prescribed");
  }
  template <class Spring>
  void check_nodes(const typename store_type<Spring>::nodes_type& nodes) const {
    for (std::size_t a = 0; a < nodes.size(); ++a) {
      check_particle(nodes[a], "spring node index");
      for (std::size_t b = 0; b < a; ++b)
        detail::require(nodes[a] != nodes[b], "spring node index (repeated)", nodes[a],
                        "distinct nodes in one spring");
    }
  }
  template <class Spring>
  auto gather_initial(const typename store_type<Spring>::nodes_type& nodes) const {
    std::array<vector, store_type<Spring>::n_nodes> x;
    for (std::size_t a = 0; a < nodes.size(); ++a) x[a] = m_particles.position(nodes[a]);
    return x;
  }

  std::vector<std::uint8_t> constrained_dofs() const {
    std::vector<std::uint8_t> c(m_particles.x.size(), 0);
    for (const auto& d : m_fixed) c[m_particles.offset(d.i) + static_cast<std::size_t>(d.k)] = 1;
    for (const auto& d : m_prescribed)
      c[m_particles.offset(d.i) + static_cast<std::size_t>(d.k)] = 1;
    return c;
  }

  /// The loads in particle order (stable), for the assemblies' particle blocks.
  void sort_loads() {
    m_load_order.resize(m_loads.size());
    for (std::size_t n = 0; n < m_loads.size(); ++n) m_load_order[n] = n;
    std::stable_sort(m_load_order.begin(), m_load_order.end(), [&](std::size_t a, std::size_t b) {
      return m_loads[a].i < m_loads[b].i;
    });
    m_load_particle.resize(m_loads.size());
    for (std::size_t n = 0; n < m_loads.size(); ++n)
      m_load_particle[n] = static_cast<std::size_t>(m_loads[m_load_order[n]].i);
    m_load_now.assign(m_loads.size(), vector::Zero());
    m_loads_dirty = false;
  }

  /// Derived data that depends on topology, masses, damping, dt and threads (prepare()).
  void rebuild() {
    compute_damping_coefficients();
    m_block_nonfinite.assign((m_particles.mass.size() + block_size - 1) / block_size, 0);
    sort_loads();
    m_spring_total = 0;
    for_each_store([&](auto& st) { m_spring_total += st.size(); });
    if (m_assembly == assembly::buffered) {
      for_each_store([&](auto& st) {
        st.prepare_buffers(m_particles.mass.size(), static_cast<std::size_t>(m_threads));
      });
      m_part_bounds.assign({0, m_particles.mass.size()});
    } else {
      partition_particles();
      std::size_t staged = 0;
      for_each_store([&](auto& st) { staged += st.prepare_parts(m_part_bounds); });
      // springs in an order unrelated to the particles' (e.g. shuffled) leave the parts
      // short runs, which cost more than a second thread saves: step on one part then
      if (m_part_bounds.size() > 2 && staged * max_staged_fraction > m_spring_total) {
        m_part_bounds.assign({0, m_particles.mass.size()});
        for_each_store([&](auto& st) { st.prepare_parts(m_part_bounds); });
      }
    }
    const S limit = stable_dt();
    if (!(m_dt <= limit) && !m_allow_unstable_dt) {
      throw std::domain_error("time step dt = " + detail::show(m_dt) +
                              " s exceeds the stable limit 2/omega_max = " + detail::show(limit) +
                              " s (Gershgorin bound on the highest frequency); reduce dt, "
                              "or call allow_unstable_dt() to step anyway");
    }
    m_dirty = false;
    if constexpr (Integrator::forces_at_end) compute_forces(m_time);
  }

  void compute_damping_coefficients() {
    std::fill(m_particles.damping.begin(), m_particles.damping.end(), S(0));
    if constexpr (Damping::per_particle || Damping::per_spring) {
      std::vector<S> node_k(m_particles.mass.size(), S(0));
      for_each_store([&](auto& st) {
        using St = std::decay_t<decltype(st)>;
        using K = typename St::kinematics;
        using L = typename St::law;
        for (std::size_t s = 0; s < st.size(); ++s) {
          if (st.broken[s]) continue;
          // initial geometry: the coefficients are those of the undeformed model, whenever
          // they are recomputed (e.g. after set_dt in the middle of a run)
          const auto x = st.gather(m_particles.x0, s);
          const auto Ke = K::template stiffness_matrix<S, D>(st.reference[s], x, S(1));
          const S k0 = L::initial_stiffness(st.params[s]);
          S inv_m_eff = S(0);
          for (std::size_t a = 0; a < St::n_nodes; ++a) {
            const auto idx = static_cast<Eigen::Index>(a) * D;
            const Eigen::Matrix<S, D, D> block = Ke.template block<D, D>(idx, idx);
            const S w = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<S, D, D>>(
                            block, Eigen::EigenvaluesOnly)
                            .eigenvalues()
                            .maxCoeff();
            node_k[static_cast<std::size_t>(st.nodes[s][a])] += k0 * w;
            inv_m_eff += w * m_particles.inv_mass[static_cast<std::size_t>(st.nodes[s][a])];
          }
          if constexpr (Damping::per_spring)
            st.dashpot[s] = inv_m_eff > S(0)
                                ? Damping::spring_coefficient(m_damping, S(1) / inv_m_eff, k0)
                                : S(0);
        }
      });
      if constexpr (Damping::per_particle) {
        for (std::size_t i = 0; i < node_k.size(); ++i)
          m_particles.damping[i] =
              Damping::particle_coefficient(m_damping, m_particles.mass[i], node_k[i]);
      }
    }
  }

  void apply_prescribed_motion(S t) {
    for (const auto& d : m_prescribed) {
      const std::size_t r = m_particles.offset(d.i) + static_cast<std::size_t>(d.k);
      m_particles.x[r] = m_particles.x0[r] + d.u(t);
    }
  }

  /// Body force per unit mass [m/s^2] at time t: gravity minus the ground acceleration.
  vector body_acceleration(S t) const {
    vector g = m_has_gravity ? m_gravity : vector::Zero();
    if (m_ground) {
      const vector a = m_ground(t);
      if (!detail::is_finite(a))
        throw std::domain_error("ground acceleration at t = " + detail::show(t) + " s is " +
                                detail::show(a) + ": expected finite components");
      g -= a;
    }
    return g;
  }

  /// Clears and refills particles.f: springs, body forces, nodal loads (in that order).
  void compute_forces(S t) {
    assemble(t, [](std::size_t, std::size_t) {});
  }

  /// The step's force phase in the chosen assembly, then after_block(begin, end) for each
  /// block of particles once its forces are complete.
  template <class AfterBlock>
  void assemble(S t, AfterBlock&& after_block) {
    const bool body = m_has_gravity || static_cast<bool>(m_ground);
    const vector g = body ? body_acceleration(t) : vector::Zero();
    for (std::size_t n = 0; n < m_load_order.size(); ++n) {  // user functions: outside
      const auto& l = m_loads[m_load_order[n]];
      m_load_now[n] = l.factor ? vector(l.factor(t) * l.force) : l.force;
    }
    if (m_assembly == assembly::buffered)
      assemble_buffered(body, g, after_block);
    else
      assemble_scatter(body, g, after_block);
    for_each_store([&](auto& st) {
      for (const auto& list : st.thread_broken)
        if (!list.empty()) {
          st.merge_thread_breaks();
          break;
        }
    });
  }

  /// Particles [b, e) of one block, after their spring forces: body forces, the block's
  /// nodal loads (in the order they were added), then after_block(b, e).
  template <class AfterBlock>
  void finish_block(std::size_t b, std::size_t e, bool body, const vector& g,
                    AfterBlock& after_block) {
    S* f = m_particles.f.data();
    if (body)
      for (std::size_t j = b; j < e; ++j)
        for (int k = 0; k < D; ++k) f[j * D + static_cast<std::size_t>(k)] += m_particles.mass[j] * g[k];
    // loads of this block: m_load_particle is sorted (stable) by particle
    const auto first = std::lower_bound(m_load_particle.begin(), m_load_particle.end(), b);
    for (auto it = first; it != m_load_particle.end() && *it < e; ++it) {
      const auto n_load = static_cast<std::size_t>(it - m_load_particle.begin());
      for (int k = 0; k < D; ++k) f[*it * D + static_cast<std::size_t>(k)] += m_load_now[n_load][k];
    }
    after_block(b, e);
  }

  /// Scatter assembly, owner computes (spring_store::prepare_parts): every thread takes
  /// the parts t, t + T, ... of the particles. Before the barrier it computes the shared
  /// springs it is the lowest part of; after it, for each of its parts: clear, each store's
  /// springs touching the part in spring order (exclusive ones computed and added chunk by
  /// chunk, shared ones added from their slots), then per block finish_block. Exclusive
  /// springs read only their own part's particles, so a part may integrate while another
  /// still computes.
  template <class AfterBlock>
  void assemble_scatter(bool body, const vector& g, AfterBlock& after_block) {
    const std::size_t parts = m_part_bounds.size() - 1;
    in_parallel(static_cast<int>(parts), [&](std::size_t tid, std::size_t team) {
      // staged springs (spanning parts, or in short runs; none on one part)
      for (std::size_t part = tid; part < parts; part += team)
        for_each_store([&](auto& st) {
          auto& breaks = st.thread_broken[part];
          for (const auto& r : st.part_shared[part])
            st.template compute_into<Damping::per_spring, std::decay_t<decltype(st)>::full_slot>(
                m_particles, r.begin, r.end, st.shared_out.data() + r.shared * st.full_slot,
                breaks);
        });
      if (parts > 1) {
        EDEM_OMP(omp barrier)
      }
      for (std::size_t part = tid; part < parts; part += team) {
        const std::size_t pb = m_part_bounds[part], pe = m_part_bounds[part + 1];
        std::fill(m_particles.f.data() + pb * D, m_particles.f.data() + pe * D, S(0));
        const auto mine = [pb, pe](index_t i) {
          const auto u = static_cast<std::size_t>(i);
          return u >= pb && u < pe;
        };
        const auto all = [](index_t) { return true; };
        for_each_store([&](auto& st) {
          auto& breaks = st.thread_broken[part];
          for (const auto& r : st.part_runs[part]) {
            if (r.shared == st.exclusive)
              st.template accumulate<Damping::per_spring>(m_particles, r.begin, r.end, breaks, all);
            else
              st.scatter(m_particles, r.begin, r.end,
                         st.shared_out.data() + r.shared * st.full_slot, mine);
          }
        });
        for (std::size_t b = pb; b < pe; b += block_size)
          finish_block(b, std::min(b + block_size, pe), body, g, after_block);
      }
    });
  }

  /// Splits the particles into one part per active thread (scatter assembly): contiguous,
  /// block-aligned, balanced by particles plus spring ends.
  void partition_particles() {
    const std::size_t n = m_particles.mass.size();
    const std::size_t parts =
        detail::have_openmp ? static_cast<std::size_t>(active_threads()) : std::size_t(1);
    const std::size_t blocks = (n + block_size - 1) / block_size;
    std::vector<std::size_t> weight(blocks, 0);
    for (std::size_t i = 0; i < n; ++i) ++weight[i / block_size];
    for_each_store([&](const auto& st) {
      for (const auto& nd : st.nodes)
        for (const index_t i : nd) ++weight[static_cast<std::size_t>(i) / block_size];
    });
    std::vector<std::size_t> cum(blocks + 1, 0);  // weight of blocks [0, b)
    for (std::size_t blk = 0; blk < blocks; ++blk) cum[blk + 1] = cum[blk] + weight[blk];
    m_part_bounds.assign(parts + 1, n);
    m_part_bounds[0] = 0;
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
      m_part_bounds[part] = std::min(b * block_size, n);
    }
  }

  /// Threads for this model's parallel phases: m_threads when the model is large enough
  /// to pay for a fork and a barrier, else 1. Either way the results are the same.
  [[nodiscard]] int active_threads() const {
    return m_spring_total >= m_parallel_min_springs ? m_threads : 1;
  }
  /// Threads the step runs on: the scatter assembly's parts (one if they were merged).
  [[nodiscard]] int step_threads() const {
    return m_assembly == assembly::scatter ? static_cast<int>(m_part_bounds.size() - 1)
                                           : active_threads();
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
    body(static_cast<std::size_t>(detail::thread_id()), static_cast<std::size_t>(detail::team_size()));
  }

  /// Thread `tid` of `team`'s share of `blocks` blocks: a contiguous range, as OpenMP's
  /// static schedule would give.
  static std::pair<std::size_t, std::size_t> share(std::size_t blocks, std::size_t tid,
                                                   std::size_t team) {
    return {blocks * tid / team, blocks * (tid + 1) / team};
  }

  /// Buffered assembly: every store's springs (blocks split statically over the threads),
  /// then per block of particles (split statically): clear, add each store's forces in
  /// spring order, body forces, nodal loads (in the order they were added), then
  /// after_block(begin, end). Work is split, never the order of a sum, so any thread
  /// count gives the same bits.
  template <class AfterBlock>
  void assemble_buffered(bool body, const vector& g, AfterBlock& after_block) {
    const std::size_t n_particles = m_particles.mass.size();
    in_parallel(active_threads(), [&](std::size_t tid, std::size_t team) {
      for_each_store([&](auto& st) {
        auto& breaks = st.thread_broken[tid];
        const auto [first, last] = share((st.size() + block_size - 1) / block_size, tid, team);
        for (std::size_t blk = first; blk < last; ++blk) {
          const std::size_t b = blk * block_size;
          st.template compute<Damping::per_spring>(m_particles, b,
                                                   std::min(b + block_size, st.size()), breaks);
        }
      });
      if (team > 1) {
        EDEM_OMP(omp barrier)
      }
      const auto [first, last] = share((n_particles + block_size - 1) / block_size, tid, team);
      for (std::size_t blk = first; blk < last; ++blk) {
        const std::size_t b = blk * block_size;
        const auto e = std::min(b + block_size, n_particles);
        S* f = m_particles.f.data();
        std::fill(f + b * D, f + e * D, S(0));
        for_each_store([&](auto& st) { st.gather_forces(m_particles, b, e); });
        finish_block(b, e, body, g, after_block);
      }
    });
  }


  /// False for integrators that declare `has_before_forces = false` (nothing to do there).
  static constexpr bool integrator_moves_before_forces() {
    if constexpr (requires { Integrator::has_before_forces; })
      return Integrator::has_before_forces;
    else
      return true;
  }

  /// Runs f(begin, end) over blocks of particles, split statically over the threads.
  template <class F>
  void for_particle_blocks(F&& f) {
    const std::size_t n_particles = m_particles.mass.size();
    in_parallel(step_threads(), [&](std::size_t tid, std::size_t team) {
      const auto [first, last] = share((n_particles + block_size - 1) / block_size, tid, team);
      for (std::size_t blk = first; blk < last; ++blk) {
        const std::size_t b = blk * block_size;
        f(b, std::min(b + block_size, n_particles));
      }
    });
  }


  /// Scatter assembly: more than 1/max_staged_fraction of the springs staged (shared by
  /// parts or in short runs) and the parts are merged into one (a shuffled spring order;
  /// BM_lattice_order on 2 threads, bench/README.md).
  static constexpr std::size_t max_staged_fraction = 4;

  /// Springs or particles per scheduled block (a block is the unit of work split).
  static constexpr std::size_t block_size = 256;

 public:
  /// Default of set_threads' min_springs: below it a fork and two barriers per step cost
  /// more than they save (BM_lattice_step_threads, bench/README.md).
  static constexpr std::size_t default_parallel_min_springs = 8192;

 private:

  void apply_constraints() {
    const S t_next = m_time + m_dt;
    for (const auto& d : m_fixed) {
      const std::size_t r = m_particles.offset(d.i) + static_cast<std::size_t>(d.k);
      m_particles.x[r] = d.value;
      m_particles.v[r] = S(0);
    }
    for (const auto& d : m_prescribed) {
      const std::size_t r = m_particles.offset(d.i) + static_cast<std::size_t>(d.k);
      const S u1 = d.u(t_next);
      m_particles.v[r] = (u1 - d.u(m_time)) / m_dt;
      m_particles.x[r] = m_particles.x0[r] + u1;
    }
    for (const auto& c : m_rollers) {
      const std::size_t r = m_particles.offset(c.i) + static_cast<std::size_t>(c.k);
      const bool past = c.side == roller_side::below_max ? m_particles.x[r] > c.bound
                                                         : m_particles.x[r] < c.bound;
      if (past) {
        m_particles.x[r] = c.bound;
        m_particles.v[r] = S(0);
      }
    }
  }

  /// True if the positions of particles [b, e) are finite.
  [[nodiscard]] bool all_finite(std::size_t b, std::size_t e) const {
    const S* x = m_particles.x.data();
    for (std::size_t r = b * D; r < e * D; ++r)
      if (!detail::is_finite(x[r])) return false;
    return true;
  }

  /// Throws nonfinite_state naming the first particle with a non-finite position. The
  /// integration blocks flag themselves; constrained coordinates (set after integration)
  /// are checked here directly. The full scan runs only when something was flagged.
  void check_finite(std::uint64_t step) const {
    bool flagged = std::any_of(m_block_nonfinite.begin(), m_block_nonfinite.end(),
                               [](std::uint8_t f) { return f != 0; });
    for (const auto& d : m_prescribed)
      flagged = flagged || !detail::is_finite(
                               m_particles.x[m_particles.offset(d.i) + static_cast<std::size_t>(d.k)]);
    if (!flagged) return;
    const auto& x = m_particles.x;
    for (std::size_t r = 0; r < x.size(); ++r) {
      if (!detail::is_finite(x[r])) {
        const auto i = static_cast<index_t>(r / D);
        throw nonfinite_state(step, i,
                              "non-finite state in step " + std::to_string(step) +
                                  ": particle " + std::to_string(i) + " has position " +
                                  detail::show(m_particles.position(i)) +
                                  " (the run is unstable or a law returned a non-finite "
                                  "force; check dt against stable_dt() and the parameters)");
      }
    }
  }

  template <class Observer>
  void fracture_bookkeeping(Observer& observer, std::uint64_t step, S time) {
    for_each_store_indexed([&](auto I, auto& st) {
      if (st.newly_broken.empty()) return;
      for (const auto& b : st.newly_broken) {
        ++m_broken;
        if constexpr (requires(fracture_event<S> e) { observer.on_fracture(*this, e); }) {
          fracture_event<S> e;
          e.store = decltype(I)::value;
          e.spring = b.spring;
          e.arity = std::decay_t<decltype(st)>::arity;
          for (std::size_t a = 0; a < st.nodes[b.spring].size(); ++a)
            e.nodes[a] = st.nodes[b.spring][a];
          e.step = step;
          e.time = time;
          e.deformation = b.deformation;
          e.force_before = st.force[b.spring];
          observer.on_fracture(*this, e);
        }
        st.force[b.spring] = S(0);
      }
      st.newly_broken.clear();
    });
  }

  particles_type m_particles;
  stores_type m_stores;
  damping_params m_damping;
  S m_dt{};
  S m_time{0};
  std::uint64_t m_step = 0;
  std::size_t m_broken = 0;
  bool m_dirty = true;        ///< rebuild() before the next step
  bool m_loads_dirty = false;  ///< sort_loads() before the next step
  bool m_allow_unstable_dt = false;
  bool m_has_gravity = false;
  assembly m_assembly = assembly::scatter;
  int m_threads = 1;
  std::size_t m_spring_total = 0;
  std::vector<std::size_t> m_part_bounds{0, 0};  ///< scatter assembly: the parts' particles
  std::vector<std::uint8_t> m_block_nonfinite;  ///< per particle block: a non-finite position
  std::size_t m_parallel_min_springs = default_parallel_min_springs;
  vector m_gravity = vector::Zero();
  std::function<vector(S)> m_ground;
  std::vector<fixed_dof> m_fixed;
  std::vector<roller> m_rollers;
  std::vector<prescribed_dof> m_prescribed;
  std::vector<nodal_load> m_loads;
  std::vector<std::size_t> m_load_order;     ///< loads sorted (stably) by particle
  std::vector<std::size_t> m_load_particle;  ///< their particles, ascending
  std::vector<vector> m_load_now;            ///< their forces at the current step [N]
};

}  // namespace edem
