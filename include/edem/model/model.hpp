// SPDX-License-Identifier: MIT
#pragma once
/// The model: particles, one store per spring type, supports, loads, and the step.
///
///     using wall = edem::model<double, 2, edem::particle_viscous, edem::central_difference,
///                              edem::spring<edem::axial, edem::linear>,
///                              edem::spring<edem::angular, edem::linear>>;
///
/// Everything that varies by type is a template argument, so the step is a fixed sequence
/// of inlined loops: no virtual call, no branch on spring type inside a loop. The step's
/// machinery has its own headers (docs/architecture.md sections 3, 4): assembly/,
/// constraints, loads, stiffness, damping_coefficients, nonfinite, fracture.

#include "../concepts.hpp"
#include "../contact/contact_set.hpp"
#include "../detail/parallel.hpp"
#include "../detail/require.hpp"
#include "../detail/type_list.hpp"
#include "assembly/common.hpp"
#include "assembly/force_assembly.hpp"
#include "checks.hpp"
#include "constraints.hpp"
#include "events.hpp"
#include "fracture.hpp"
#include "loads.hpp"
#include "model_access.hpp"
#include "nonfinite.hpp"
#include "particles.hpp"
#include "spring_store.hpp"
#include "stiffness.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace edem {

namespace detail {
/// Defined in damping_coefficients.hpp (needed by damping policies with coefficients).
template <class S, int D>
struct damping_coefficients;
}  // namespace detail

EDEM_PARALLEL_NAMESPACE_BEGIN  // the step differs with OpenMP (detail/parallel.hpp)
    template <class S, int D, class Damping, class Integrator, class... Springs>
    class model {
  static_assert(std::is_floating_point_v<S> || !std::is_integral_v<S>,
                "edem::model: the scalar type must be a floating-point-like type");
  static_assert(D == 2 || D == 3, "edem::model: dimension must be 2 or 3");
  static_assert(sizeof...(Springs) > 0, "edem::model: give at least one spring type");
  static_assert(detail::all_distinct<Springs...>(),
                "edem::model: each spring type may appear only once in the list");
  static_assert(detail::check_damping<Damping, S>(), "edem::model: not a damping policy");
  static_assert(detail::check_integrator<Integrator, S, D>(), "edem::model: not an integrator");

 public:
  using scalar = S;
  static constexpr int dim = D;
  using damping_policy = Damping;
  using integrator = Integrator;
  using damping_params = typename Damping::template params<S>;
  using particles_type = particle_set<S, D>;
  using vector = vec<S, D>;
  template <class Spring>
  using store_type = spring_store<S, D, typename Spring::kinematics, typename Spring::law>;
  using stores_type = std::tuple<store_type<Springs>...>;
  using contact_type = detail::contact_set<S, D>;
  template <class Spring>
  static constexpr std::size_t store_index = detail::index_of<Spring, Springs...>();
  /// The most nodes of a spring type: the size of the fracture events' node list.
  static constexpr std::size_t max_arity =
      std::max({static_cast<std::size_t>(Springs::kinematics::arity)...});
  using fracture_event_type = fracture_event<S, max_arity>;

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
    const auto ref = K::template reference_from<S, D>(detail::node_positions(m_particles, nodes));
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
    return std::get<store_index<Spring>>(m_stores).add(nodes, reference, params);
  }

  /// Fracture link: when spring k_a of type SpringA or spring k_b of type SpringB breaks,
  /// the other is removed in the same step (docs/architecture.md section 3.3): reported
  /// right after it and counted by broken_count(). Links chain (a spring may have several).
  template <class SpringA, class SpringB>
  void link_fracture(std::size_t k_a, std::size_t k_b) {
    static_assert(
        store_index<SpringA> < sizeof...(Springs) && store_index<SpringB> < sizeof...(Springs),
        "edem::model::link_fracture: a spring type is not in the model's spring list");
    detail::check_index(k_a, springs<SpringA>().size(), "fracture link: first spring index");
    detail::check_index(k_b, springs<SpringB>().size(), "fracture link: second spring index");
    m_links.link(store_index<SpringA>, k_a, store_index<SpringB>, k_b);
  }

  /// Fixes every coordinate of particle i at its current position.
  void fix(index_t i) {
    for (int k = 0; k < D; ++k) fix(i, k);
  }
  /// Fixes coordinate k of particle i at its current value.
  void fix(index_t i, int k) {
    check_dof(i, k);
    m_constraints.fix(i, k, m_particles.x[m_particles.offset(i) + static_cast<std::size_t>(k)]);
    m_dirty = true;
  }

  /// One-sided roller: coordinate k of particle i may not pass `bound` [m] on the given
  /// side. A particle that would pass it is put back on the bound with zero velocity in
  /// that direction (a perfectly plastic contact); it may leave the bound freely.
  void add_roller(index_t i, int k, S bound, roller_side side) {
    check_dof(i, k);
    m_constraints.add_roller(i, k, bound, side);
  }

  /// Prescribed motion: coordinate k of particle i follows x0_k + u(t), u in m, t in s.
  void prescribe(index_t i, int k, std::function<S(S)> displacement) {
    check_dof(i, k);
    m_constraints.prescribe(i, k, std::move(displacement));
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
    m_loads.add(i, force, std::move(factor));
  }

  /// Gravitational acceleration [m/s^2] acting on every particle (m g).
  void set_gravity(const vector& g) { m_loads.set_gravity(g); }

  /// Uniform base excitation in relative coordinates: every particle receives -m a_g(t) [N],
  /// a_g in m/s^2; positions and velocities are relative to the moving ground (supports stay
  /// fixed, damping acts on relative velocity). An empty function removes it.
  void set_ground_acceleration(std::function<vector(S)> a_g) {
    m_loads.set_ground_acceleration(std::move(a_g));
  }
  [[nodiscard]] bool has_ground_acceleration() const { return m_loads.has_ground_acceleration(); }

  // ----- contact (docs/contact.md) -----------------------------------------------------

  /// Turns contact on: particles with a contact radius that touch, and are not joined by
  /// an intact spring, interact by the law p; the Verlet list keeps pairs within
  /// r_i + r_j + skin [m] and is rebuilt when a particle has moved skin/2. With
  /// `exclude_initial_overlaps`, pairs that overlap at their initial positions x0 (members
  /// meeting at a joint) never touch, also after the springs between them broke.
  void enable_contact(const contact_params<S>& p, S skin, bool exclude_initial_overlaps = false) {
    m_contact.enable(p, skin, exclude_initial_overlaps);
    m_dirty = true;
  }
  /// Contact radius r [m] of particle i (0, the default: no contact).
  void set_contact_radius(index_t i, S r) {
    check_particle(i, "contact particle index");
    m_contact.set_radius(m_particles.mass.size(), i, r);
    m_dirty = true;
  }
  /// A plane the contact particles may not cross (the ground): the side `normal` points
  /// to is free. Needs enable_contact().
  void add_contact_plane(const vector& point, const vector& normal, const contact_params<S>& p) {
    m_contact.add_plane(point, normal, p);
    m_dirty = true;
  }
  const contact_type& contacts() const { return m_contact; }
  /// Elastic energy [J] stored in the touching contacts (normal and tangential springs).
  [[nodiscard]] S contact_energy() const { return m_contact.energy(m_particles); }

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
    m_assembler.set_mode(a);
    m_dirty = true;
  }
  [[nodiscard]] assembly assembly_mode() const { return m_assembler.mode(); }

  /// Threads for the step's parallel phases (OpenMP; 1 = serial, the default; without
  /// OpenMP any value runs serially). Results do not depend on it, in either assembly.
  /// Models with fewer than `min_springs` springs step on one thread anyway.
  void set_threads(int threads, std::size_t min_springs = default_parallel_min_springs) {
    detail::require(threads >= 1, "thread count", threads, ">= 1");
    m_threads = threads;
    m_parallel_min_springs = min_springs;
    m_dirty = true;
  }
  [[nodiscard]] int threads() const { return m_threads; }

  /// Opt out of the stable-time-step check (for experiments with the scheme itself).
  void allow_unstable_dt(bool allow = true) { m_allow_unstable_dt = allow; }

  // ----- state -------------------------------------------------------------------------
  // The particle arrays and spring stores are read through the const accessors below and
  // changed only here (and by the step), so the derived data prepare() builds stays in
  // step with them (docs/architecture.md section 2).

  /// Position [m] of particle i: the geometry the next step (or a spring added later)
  /// starts from. The reference of prescribed motion, x0, stays as it was.
  void set_position(index_t i, const vector& position) {
    check_particle(i, "particle index");
    detail::require(detail::is_finite(position), "particle position [m]", position,
                    "finite coordinates");
    m_particles.set_position(i, position);
  }
  /// Velocity [m/s] of particle i (central difference: the half-step velocity v(n-1/2)).
  void set_velocity(index_t i, const vector& velocity) {
    check_particle(i, "particle index");
    detail::require(detail::is_finite(velocity), "particle velocity [m/s]", velocity,
                    "finite components");
    m_particles.set_velocity(i, velocity);
  }
  /// Mass [kg] of particle i. The damping coefficients and the stable dt depend on the
  /// masses: the next step (or prepare()) rebuilds them.
  void set_mass(index_t i, S mass) {
    check_particle(i, "particle index");
    detail::require_positive("particle mass [kg]", mass);
    store_mass(static_cast<std::size_t>(i), mass);
  }
  /// Adds dm [kg] to the mass of particle i (e.g. a tributary mass); the result must stay
  /// positive. Rebuilds like set_mass.
  void add_mass(index_t i, S dm) {
    check_particle(i, "particle index");
    detail::require_finite("added particle mass [kg]", dm);
    const auto k = static_cast<std::size_t>(i);
    const S mass = m_particles.mass[k] + dm;
    detail::require_positive("particle mass after adding " + detail::show(dm) + " kg [kg]", mass);
    store_mass(k, mass);
  }
  /// Marks the derived data (damping coefficients, stable-dt check, assembly data) stale,
  /// for callers that changed state through detail::model_access (the contact phase's
  /// cached effective masses too).
  void invalidate() {
    m_dirty = true;
    m_contact.masses_changed();
  }

  // ----- access -----------------------------------------------------------------------

  const particles_type& particles() const { return m_particles; }
  template <class Spring>
  const store_type<Spring>& springs() const {
    return std::get<store_index<Spring>>(m_stores);
  }
  const stores_type& stores() const { return m_stores; }

  [[nodiscard]] S dt() const { return m_dt; }
  [[nodiscard]] S time() const { return m_time; }
  [[nodiscard]] std::uint64_t step_count() const { return m_step; }
  [[nodiscard]] std::size_t broken_count() const { return m_broken; }
  [[nodiscard]] const damping_params& damping() const { return m_damping; }

  /// Upper bound on the highest natural circular frequency [rad/s] by Gershgorin's theorem
  /// on M^-1 K of the free coordinates (stiffness.hpp; docs/method.md section 2.4). Only the
  /// material stiffness enters: a strongly prestressed model can exceed the estimate.
  /// With linear contact, at least contact_type::omega_estimate (a chain of contacts).
  [[nodiscard]] S omega_max_estimate() const {
    return std::max(
        detail::omega_max_estimate(m_particles, m_stores,
                                   m_constraints.constrained_dofs(m_particles.x.size())),
        m_contact.omega_estimate(m_particles));
  }

  /// Largest stable central-difference step by the Gershgorin bound: 2 / omega_max [s].
  /// The bound is conservative (a slightly larger dt may still be stable).
  [[nodiscard]] S stable_dt() const {
    const S w = omega_max_estimate();
    return w > S(0) ? S(2) / w : std::numeric_limits<S>::infinity();
  }

  /// Kinetic energy [J] from the stored velocities (central difference: half-step ones).
  [[nodiscard]] S kinetic_energy() const {
    S e = S(0);
    for (std::size_t r = 0; r < m_particles.v.size(); ++r)
      e += m_particles.mass[r / D] * m_particles.v[r] * m_particles.v[r] / S(2);
    return e;
  }

  /// Elastic energy [J] stored in intact springs (all laws must state their energy).
  [[nodiscard]] S spring_energy() const {
    S e = S(0);
    detail::for_each_store(m_stores, [&](const auto& st) { e += st.energy(m_particles); });
    return e;
  }

  // ----- the step ---------------------------------------------------------------------

  /// One explicit step, phases in the method's order (docs/architecture.md section 3).
  template <class Observer = null_observer>
  void step(Observer& observer) {
    prepare();
    constexpr bool damped = Damping::per_particle;
    const S t_forces = Integrator::forces_at_end ? m_time + m_dt : m_time;

    if constexpr (detail::integrator_has_before_forces<Integrator>()) {
      m_assembler.for_particle_blocks(m_particles.mass.size(), [&](std::size_t b, std::size_t e) {
        Integrator::template before_forces<damped>(m_particles, m_dt, b, e);
      });
    }
    if constexpr (Integrator::forces_at_end)
      m_constraints.apply(m_particles, m_time, m_dt);              // x(n+1) is known here
    m_constraints.apply_prescribed_motion(m_particles, t_forces);  // driven nodes at force time
    const auto integrate = [&](std::size_t b, std::size_t e) {     // damping + integration
      Integrator::template after_forces<damped>(m_particles, m_dt, b, e);
      m_finite.mark(m_particles, b / detail::block_size, b, e);  // x is final here
    };
    // forces (springs, body forces, loads) and, block by block as each block's forces
    // are complete, damping + integration: one parallel region per step
    assemble(t_forces, integrate);
    m_constraints.apply(m_particles, m_time, m_dt);  // fixed, prescribed, rollers at t+dt
    const std::uint64_t this_step = m_step;
    const S this_time = m_time;
    m_time += m_dt;
    ++m_step;
    // a non-finite position throws (constrained coordinates are set after the blocks')
    m_finite.check(m_particles, this_step, !m_constraints.prescribed_finite(m_particles));
    detail::report_fractures<max_arity>(*this, m_stores, m_links, observer, this_step, this_time,
                                        m_broken);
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

  /// Builds now what the first step after a change builds anyway (damping coefficients,
  /// the stable-dt check: std::domain_error, assembly data, the loads' order); after
  /// add_load only the loads are re-sorted. For the dt error up front, or before a restore.
  void prepare() {
    if (m_dirty)
      rebuild();
    else if (m_loads.dirty())
      m_loads.sort_new(m_particles, m_time, Integrator::forces_at_end);
  }

  /// Default of set_threads' min_springs (BM_lattice_step_threads, bench/README.md).
  static constexpr std::size_t default_parallel_min_springs = 8192;

 private:
  friend struct detail::model_access;

  void store_mass(std::size_t k, S mass) {
    m_particles.mass[k] = mass;
    m_particles.inv_mass[k] = S(1) / mass;
    m_dirty = true;
    m_contact.masses_changed();
  }
  void check_particle(index_t i, const char* what) const {
    detail::check_particle(i, m_particles.size(), what);
  }
  void check_dof(index_t i, int k) const { detail::check_dof<D>(i, k, m_particles.size()); }
  template <class Spring>
  void check_nodes(const typename store_type<Spring>::nodes_type& nodes) const {
    detail::check_nodes(nodes, m_particles.size());
  }

  /// Threads for this model's parallel phases: m_threads when the model is large enough
  /// to pay for a fork and a barrier, else 1. Either way the results are the same.
  [[nodiscard]] int active_threads() const {
    return m_spring_total >= m_parallel_min_springs ? m_threads : 1;
  }

  /// Derived data that depends on topology, masses, damping, dt and threads (prepare()).
  void rebuild() {
    if constexpr (Damping::per_particle || Damping::per_spring)
      detail::damping_coefficients<S, D>::template compute<Damping>(m_particles, m_stores,
                                                                    m_damping);
    else
      std::fill(m_particles.damping.begin(), m_particles.damping.end(), S(0));
    m_finite.resize((m_particles.mass.size() + detail::block_size - 1) / detail::block_size);
    m_loads.sort();
    m_spring_total = 0;
    detail::for_each_store(m_stores, [&](const auto& st) { m_spring_total += st.size(); });
    m_assembler.prepare(m_particles.mass.size(), m_threads, active_threads(), m_stores,
                        m_spring_total);
    if (!m_allow_unstable_dt) detail::check_stable_dt(m_dt, stable_dt());
    m_dirty = false;
    if constexpr (Integrator::forces_at_end) compute_forces(m_time);
  }

  /// Clears and refills particles.f: springs, contacts, body forces, nodal loads (in order).
  void compute_forces(S t) {
    assemble(t, [](std::size_t, std::size_t) {});
  }

  /// The step's force phase in the chosen assembly: spring forces, then per block of
  /// particles body forces and nodal loads, then after_block(begin, end).
  template <class AfterBlock>
  void assemble(S t, AfterBlock&& after_block) {
    const bool body = m_loads.has_body_force();
    const vector g = body ? m_loads.body_acceleration(t) : vector::Zero();
    m_loads.evaluate(t);  // user functions: outside the parallel phase
    m_contact.compute(m_particles, m_stores, m_broken, m_dt, m_threads, m_parallel_min_springs);
    auto finish_block = [&](std::size_t b, std::size_t e) {
      m_contact.add_to_block(m_particles, b, e);
      m_loads.add_to_block(m_particles, b, e, body, g);
      after_block(b, e);
    };
    m_assembler.template run<Damping::per_spring>(m_particles, m_stores, finish_block);
  }

  particles_type m_particles;
  stores_type m_stores;
  damping_params m_damping;
  S m_dt{};
  S m_time{0};
  std::uint64_t m_step = 0;
  std::size_t m_broken = 0;
  bool m_dirty = true;  ///< rebuild() before the next step
  bool m_allow_unstable_dt = false;
  int m_threads = 1;
  std::size_t m_spring_total = 0;
  std::size_t m_parallel_min_springs = default_parallel_min_springs;
  detail::force_assembly<S, D> m_assembler;
  detail::constraint_set<S, D> m_constraints;
  detail::load_set<S, D> m_loads;
  detail::finite_check<S, D> m_finite;
  detail::fracture_links<sizeof...(Springs)> m_links;
  contact_type m_contact;
};

EDEM_PARALLEL_NAMESPACE_END
}  // namespace edem
