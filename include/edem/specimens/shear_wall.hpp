// SPDX-License-Identifier: MIT
#pragma once
/// Plywood-sheathed shear wall, tie-rod set-up (METHOD.md section 6, test 3, and section 7).
///
/// **Geometry (centre-lines).** The frame is modelled on its member axes: columns at x = 0
/// and x = width (900 mm), sill at y = 0, beam at y = height (2500 mm); these are centre-line
/// dimensions (the outer dimensions are one member depth, 100 mm, larger). Every member is a
/// particle chain (build/frame_member.hpp) with its own particles at the frame joints, so the
/// four column ends are joined to the sill and the beam by C120 clamps (two linked springs,
/// laws/frame_joint.hpp) and not by shared particles; the joints carry no moment (pinned).
///
/// **Panel and nails.** One plywood panel covering the centre-line rectangle, a lattice
/// (build/panel.hpp) whose grid lines pass through every nail point; CN50 nails at the
/// panel's perimeter, every `nail_spacing` at most (150 mm: 6 intervals along the 900 mm
/// edges, 17 of 147.06 mm along the 2500 mm edges: 46 nails), each a trilinear slip spring
/// between a panel node and a frame node that start coincident. In a 2-D chain model a frame
/// particle exists only on the member axis, so the nails are put on the axes (in a real wall
/// they are 10-50 mm from it: that offset is neglected). Nails on the bottom/top edges go
/// into the sill/beam, on the sides into the columns; the four corner nails go into the sill
/// (bottom) and the beam (top): members are passed to add_nails in the order sill, beam, left
/// column, right column.
///
/// **Supports and load.** Every sill particle is fixed (sill fixed to the base). Node A is
/// the top particle of the left column; a one-sided roller stops it from moving up (the
/// tie-rod). The load is applied at A through an extra normal spring (the loading rod, in
/// the normal-spring store) from a loading point placed `rod_length` to the RIGHT of A and
/// driven in +x at `rate` (prescribed displacement), its y fixed: the rod pulls A to the
/// right, so the measured load, the rod's tension, is positive, and the left column is the
/// one that would lift (blocked by the tie-rod). The rod is a spring, not a contact, so it
/// passing over the beam is immaterial.
///
/// **Damping.** `particle_viscous` (C_i = 2 h sqrt(m_i k_i), k_i = the sum of the initial
/// stiffnesses at particle i). It acts on the absolute velocity, so during the drive it adds
/// a drag sum_i C_i v_x,i to what the loading rod must supply: the run records that drag
/// (`drag` in every sample, and its maximum) so it can be compared with the load. With the
/// default h = 0.01 it is about 0.15 kN at 10 mm/s in the default wall (~2 % of Pmax;
/// transient peaks of ~0.5 kN at nail failures), and it scales with the drive speed. The
/// default h is a round value, not fitted to any result: small enough that the drag stays a
/// few per cent of the load, large enough that the wall's response stays quasi-static
/// (the per-particle k_i are the large local stiffnesses, so even h = 0.01 damps the wall's
/// first sway mode heavily: a rough estimate gives a damping ratio of order 1). `spring_dashpot` (relative velocity only, no drag) would need
/// another model type: the policy is a template argument of model_type.
///
/// **Cyclic and dynamic runs** (backward-compatible additions). `shear_wall_params::drive`
/// replaces the constant-rate drive by any displacement history of the loading point
/// (loading/protocol.hpp), `tie_rod_right` adds the second tie-rod for reversed loading,
/// `loading_rod = false` removes the rod for ground-motion runs (model().
/// set_ground_acceleration, loading/ground_motion.hpp), `top_mass` adds a storey mass on the
/// beam. The nail law is the class template's argument (basic_shear_wall<NailLaw>): the
/// default trilinear is nonlinear elastic on its envelope, so for cyclic loading use
/// trilinear_with<slip_pinching> (hysteresis.hpp), which dissipates energy in every loop.
/// For ground motion note the damping remark below: h = 0.01 over-damps the sway mode;
/// examples/wall_earthquake.cpp uses h = 0.0003 (about 5 % of critical, measured).
///
/// **What is recorded.** Per sample: time, top displacement of A (m), shear angle =
/// displacement / height (rad), load (N), loading point displacement, damping drag. Every
/// fracture: order, step, time, A's displacement, the load, kind (nail or joint), id (index
/// into `nails()` / `joints()`), position.

#include "../analysis/characteristic_values.hpp"
#include "../analysis/envelope.hpp"
#include "../build/frame_member.hpp"
#include "../build/nailing.hpp"
#include "../build/panel.hpp"
#include "../damping/particle_viscous.hpp"
#include "../detail/require.hpp"
#include "../integrators/central_difference.hpp"
#include "../kinematics/angular.hpp"
#include "../kinematics/axial.hpp"
#include "../kinematics/local_axes.hpp"
#include "../kinematics/slip.hpp"
#include "../laws/breakable.hpp"
#include "../laws/frame_joint.hpp"
#include "../laws/linear.hpp"
#include "../laws/pentalinear.hpp"
#include "../laws/trilinear.hpp"
#include "../model/events.hpp"
#include "../model/model.hpp"
#include "../params/paper.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace edem::specimens {

/// Every physical parameter of the wall, SI units, with its default and its source.
struct shear_wall_params {
  // ----- frame (METHOD.md 6.3)
  double width = 0.9;           ///< m, column centre-line distance (METHOD.md: 900 mm wide)
  double height = 2.5;          ///< m, sill-to-beam centre-line distance (METHOD.md: 2500 mm)
  double member_width = 0.10;   ///< m, section b (out of plane) (METHOD.md: 10 x 10 cm)
  double member_depth = 0.10;   ///< m, section h (in plane) (METHOD.md: 10 x 10 cm)
  double moe = 7.5e9;           ///< Pa, MOE of the members (METHOD.md: 7.5 GPa)
  double timber_density = 450;  ///< kg/m^3, typical softwood (assumption; sets dynamics only)
  /// m, largest frame particle spacing. 150 mm: the frame then has particles only at the nail
  /// points (147.06 mm on the columns, 150 mm on sill and beam), no extra ones.
  double member_spacing = 0.150;
  // ----- panel
  double panel_thickness = 0.0089;  ///< m, 8.9 mm plywood (the paper's panel-shear test)
  double panel_shear_modulus = 0.5e9;  ///< Pa, G (METHOD.md: 0.5 GPa)
  double panel_density = 550;   ///< kg/m^3, typical structural plywood (assumption; dynamics only)
  /// m, largest lattice cell side. The grid also passes through every nail's x and y, so
  /// with nails every 150 mm the cells are at most 150 x 147 mm whatever this is.
  double cell = 0.150;
  // ----- nails (Table 1)
  double nail_spacing = 0.150;  ///< m, largest nail spacing along every panel edge (METHOD.md)
  double nail_d3 = edem::paper::cn50_d3_default_mm * 1e-3;  ///< m, CN50 D3 (assumption, paper.hpp)
  // ----- frame joints (Table 2, C120 clamp)
  /// N/m, linear shear component of each C120 joint (perpendicular to the column). The paper
  /// is silent; default = the clamp's initial axial stiffness P1/D1 = 3.2 kN / 0.5 mm
  /// (assumption, a clamp nailed on both faces resists sliding about as it resists pull-out).
  double joint_shear_stiffness = 3.2e3 / 0.5e-3;
  bool embedment_extend = false;  ///< compression past D5: false = hold P5 (paper silent), true = extend
  // ----- loading
  double rod_stiffness = 1.0e8;  ///< N/m, loading rod: stiff against the wall (~1e6 N/m), assumption
  double rod_length = 1.0;       ///< m, loading point to A (rest length; immaterial quasi-statically)
  double rod_point_mass = 1.0;   ///< kg, mass of the loading point (prescribed: immaterial)
  double rate = 0.010;           ///< m/s, drive speed (METHOD.md: 10 mm/s)
  double max_displacement = 0.200;  ///< m, drive of the loading point (METHOD.md: 200 mm)
  // ----- integration
  double dt = 1e-5;        ///< s (METHOD.md); 0.9 stable_dt() is used if that is smaller
  double damping_h = 0.01; ///< -, particle viscous damping factor (see the file comment)
  double record_interval = 1e-4;  ///< m of drive between curve samples (0.1 mm)
  // ----- cyclic and dynamic runs (additions; the defaults keep the monotonic test above)
  /// m, displacement history of the loading point as a function of time [s] (e.g.
  /// loading::cyclic_history::function()); empty: the monotonic drive rate * t. With a history
  /// the run lasts `duration` s and a curve sample is taken every record_interval / rate s.
  std::function<double(double)> drive;
  double duration = 0;          ///< s, run length with a drive history or without the rod
  /// Also block the upward movement of the top particle of the right column (the second
  /// tie-rod of a reversed cyclic test, where pushing to the left lifts the right column).
  bool tie_rod_right = false;
  /// false: no loading rod and no loading point (ground-motion runs); load and drive read 0,
  /// the run lasts `duration` s, a sample every record_interval / rate s.
  bool loading_rod = true;
  /// kg, storey mass added to the beam particles, equally to each (a storey's floor and
  /// roof weight tributary to this wall, for ground-motion runs). It adds inertia only: no
  /// gravity load is applied (the 2-D wall model has none), so P-delta is not modelled.
  double top_mass = 0;
};

/// One curve sample.
struct shear_wall_sample {
  std::uint64_t step = 0;
  double time = 0;          ///< s
  double displacement = 0;  ///< m, x displacement of node A
  double angle = 0;         ///< rad, displacement / height
  double load = 0;          ///< N, loading rod tension
  double drive = 0;         ///< m, loading point displacement
  double drag = 0;          ///< N, sum of particle damping forces C_i v_x,i (free particles)
};

/// One failure (a nail spring or a frame joint removed).
struct shear_wall_failure {
  int order = 0;            ///< 1, 2, ...
  std::uint64_t step = 0;
  double time = 0;          ///< s
  double displacement = 0;  ///< m, A's displacement at that step
  double load = 0;          ///< N, rod tension at that step
  bool is_nail = true;      ///< false: frame joint
  std::size_t id = 0;       ///< index into shear_wall::nails() or shear_wall::joints()
  double x = 0, y = 0;      ///< m, position (nail point or joint point)
  double deformation = 0;   ///< m, slip or elongation that broke it
  [[nodiscard]] const char* kind() const { return is_nail ? "nail" : "joint"; }
};

/// A frame joint of the wall: which column end, where.
struct shear_wall_joint {
  edem::frame_joint springs;  ///< axial and shear spring indices
  index_t frame_node;         ///< sill or beam particle
  index_t column_node;        ///< column end particle
  double x = 0, y = 0;        ///< m
  const char* name = "";      ///< "bottom-left", ...
};

struct shear_wall_result;

/// The wall: model, handles, and the drive. The nail law is a template argument:
/// `shear_wall` = basic_shear_wall<trilinear> is the paper's (nonlinear elastic envelope:
/// unloading retraces it, so a cyclic run dissipates no nail energy before fracture);
/// basic_shear_wall<trilinear_with<slip_pinching>> has the pinched slip hysteresis of
/// laws/hysteresis.hpp on the same CN50 envelope, for reversed cyclic and earthquake runs.
template <class NailLaw = trilinear>
class basic_shear_wall {
 public:
  using S = double;
  using nail_law = NailLaw;
  using normal = spring<axial, linear>;
  using rotational = spring<angular, linear>;
  using nail_spring = spring<slip, NailLaw>;
  using joint_axial = spring<axial_component, pentalinear>;
  using joint_shear = spring<shear_component, breakable<linear>>;
  using model_type = edem::model<S, 2, particle_viscous, central_difference, normal, rotational,
                                 nail_spring, joint_axial, joint_shear>;
  using joints_type = edem::frame_joints<model_type, joint_axial, joint_shear>;
  using v2 = vec<S, 2>;

  explicit basic_shear_wall(const shear_wall_params& p)
      : m_p(p), m_model(p.dt, {p.damping_h}), m_linker(m_model) {
    build();
  }
  basic_shear_wall(const basic_shear_wall&) = delete;
  basic_shear_wall& operator=(const basic_shear_wall&) = delete;

  [[nodiscard]] const shear_wall_params& params() const { return m_p; }
  [[nodiscard]] model_type& model() { return m_model; }
  [[nodiscard]] const model_type& model() const { return m_model; }
  [[nodiscard]] const std::vector<build::nail<S>>& nails() const { return m_nails; }
  [[nodiscard]] const std::vector<shear_wall_joint>& joints() const { return m_joints; }
  [[nodiscard]] const build::panel<S>& panel() const { return m_panel; }
  [[nodiscard]] const build::frame_member<S>& left_column() const { return m_left; }
  [[nodiscard]] const build::frame_member<S>& right_column() const { return m_right; }
  [[nodiscard]] const build::frame_member<S>& sill() const { return m_sill; }
  [[nodiscard]] const build::frame_member<S>& beam() const { return m_beam; }
  [[nodiscard]] index_t node_a() const { return m_a; }
  /// Top particle of the right column.
  [[nodiscard]] index_t node_b() const { return m_right.last(); }
  [[nodiscard]] bool has_loading_rod() const { return m_p.loading_rod; }
  [[nodiscard]] index_t loading_point() const { return m_load_point; }
  [[nodiscard]] std::size_t loading_spring() const { return m_rod; }
  /// s, the step used (params.dt, or 0.9 stable_dt() if that is smaller).
  [[nodiscard]] S dt() const { return m_model.dt(); }
  /// s, the Gershgorin stable limit of the built model.
  [[nodiscard]] S stable_dt() const { return m_stable_dt; }
  [[nodiscard]] bool dt_reduced() const { return m_dt_reduced; }
  [[nodiscard]] std::uint64_t total_steps() const {
    using std::ceil;
    if (m_p.drive || !m_p.loading_rod)
      return static_cast<std::uint64_t>(ceil(m_p.duration / dt() - 1e-9));
    return static_cast<std::uint64_t>(ceil(m_p.max_displacement / m_p.rate / dt() - 1e-9));
  }
  [[nodiscard]] std::uint64_t steps_per_sample() const {
    using std::llround;
    return std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(llround(m_p.record_interval / (m_p.rate * dt()))));
  }
  [[nodiscard]] std::size_t particle_count() const {
    return static_cast<std::size_t>(m_model.particles().size());
  }

  /// The current sample (A's displacement, load, drag).
  [[nodiscard]] shear_wall_sample sample() const {
    shear_wall_sample s;
    const auto& pt = m_model.particles();
    s.step = m_model.step_count();
    s.time = m_model.time();
    s.displacement = pt.position(m_a)[0] - pt.x0[pt.offset(m_a)];
    s.angle = s.displacement / m_p.height;
    if (m_p.loading_rod) {
      s.load = m_model.template springs<normal>().force[m_rod];
      s.drive = pt.position(m_load_point)[0] - pt.x0[pt.offset(m_load_point)];
    }
    double drag = 0;
    for (index_t i = 0; i < pt.size(); ++i) {
      if (i == m_load_point) continue;
      drag += pt.damping[static_cast<std::size_t>(i)] * pt.velocity(i)[0];
    }
    s.drag = drag;
    return s;
  }

  /// Drives the wall for `steps` steps (all remaining ones by default), calling
  /// on_sample every steps_per_sample() steps (and at the start) and on_failure at every
  /// nail or joint removal, in order. Returns the number of steps taken.
  std::uint64_t run(const std::function<void(const basic_shear_wall&, const shear_wall_sample&)>& on_sample,
                    const std::function<void(const basic_shear_wall&, const shear_wall_failure&)>& on_failure,
                    std::uint64_t steps = std::numeric_limits<std::uint64_t>::max()) {
    recorder rec{this, &on_failure};
    auto obs = m_linker.then(rec);
    const std::uint64_t total = total_steps();
    const std::uint64_t every = steps_per_sample();
    if (m_model.step_count() == 0 && on_sample) on_sample(*this, sample());
    std::uint64_t n = 0;
    while (n < steps && m_model.step_count() < total) {
      m_model.step(obs);
      ++n;
      const std::uint64_t k = m_model.step_count();
      if (on_sample && (k % every == 0 || k == total)) on_sample(*this, sample());
    }
    return n;
  }

  [[nodiscard]] const std::vector<shear_wall_failure>& failures() const { return m_failures; }

 private:
  struct recorder {
    basic_shear_wall* wall;
    const std::function<void(const basic_shear_wall&, const shear_wall_failure&)>* cb;
    void on_fracture(const model_type&, const fracture_event<S>& e) { wall->fracture(e, *cb); }
  };

  void fracture(const fracture_event<S>& e,
                const std::function<void(const basic_shear_wall&, const shear_wall_failure&)>& cb) {
    shear_wall_failure f;
    if (e.store == model_type::template store_index<nail_spring>) {
      f.is_nail = true;
      f.id = m_nail_of_spring.at(e.spring);
      f.x = m_nails[f.id].position[0];
      f.y = m_nails[f.id].position[1];
    } else if (e.store == model_type::template store_index<joint_axial> ||
               e.store == model_type::template store_index<joint_shear>) {
      f.is_nail = false;
      bool found = false;
      for (std::size_t j = 0; j < m_joints.size(); ++j) {
        const auto& sp = m_joints[j].springs;
        if ((e.store == model_type::template store_index<joint_axial> && sp.axial == e.spring) ||
            (e.store == model_type::template store_index<joint_shear> && sp.shear == e.spring)) {
          f.id = j;
          found = true;
        }
      }
      if (!found || m_joint_failed[f.id]) return;  // the partner of a joint already reported
      m_joint_failed[f.id] = true;
      f.x = m_joints[f.id].x;
      f.y = m_joints[f.id].y;
    } else {
      return;  // frame members and the rod do not break
    }
    const auto s = sample();
    f.order = static_cast<int>(m_failures.size()) + 1;
    f.step = e.step;
    f.time = e.time;
    f.displacement = s.displacement;
    f.load = s.load;
    f.deformation = e.deformation;
    m_failures.push_back(f);
    if (cb) cb(*this, f);
  }

  void build() {
    const auto& p = m_p;
    using edem::detail::require_positive;
    require_positive("shear wall width [m]", p.width);
    require_positive("shear wall height [m]", p.height);
    require_positive("shear wall rate [m/s]", p.rate);
    require_positive("shear wall max_displacement [m]", p.max_displacement);
    require_positive("shear wall record_interval [m]", p.record_interval);
    require_positive("shear wall rod stiffness [N/m]", p.rod_stiffness);
    require_positive("shear wall rod length [m]", p.rod_length);
    edem::detail::require_non_negative("shear wall top mass [kg]", p.top_mass);
    if (p.drive || !p.loading_rod)
      require_positive("shear wall duration [s] (needed with a drive history or without the rod)",
                       p.duration);
    const v2 lo(0, 0), hi(p.width, p.height);
    const v2 br(p.width, 0), tl(0, p.height);
    m_nail_points = build::perimeter_nail_positions<S>(lo, hi, p.nail_spacing);
    // joint points must be particles of both members; they are nail points too (corners)
    auto member = [&](const v2& a, const v2& b) {
      build::frame_member_spec<S> s;
      s.start = a;
      s.end = b;
      s.width = p.member_width;
      s.depth = p.member_depth;
      s.moe = p.moe;
      s.density = p.timber_density;
      s.spacing = p.member_spacing;
      s.through = build::points_on_segment<S>(a, b, m_nail_points);
      return build::add_frame_member<normal, rotational>(m_model, s);
    };
    m_sill = member(lo, br);
    m_beam = member(tl, hi);
    m_left = member(lo, tl);
    m_right = member(br, hi);

    build::panel_spec<S> ps;
    ps.origin = lo;
    ps.width = p.width;
    ps.height = p.height;
    ps.thickness = p.panel_thickness;
    ps.shear_modulus = p.panel_shear_modulus;
    ps.density = p.panel_density;
    ps.cell = p.cell;
    ps.through = m_nail_points;
    m_panel = build::add_panel<normal>(m_model, ps);

    m_nails = build::add_nails<nail_spring>(m_model, m_nail_points, edem::paper::cn50<S>(p.nail_d3),
                                            m_panel, m_sill, m_beam, m_left, m_right);
    m_nail_of_spring.assign(m_model.template springs<nail_spring>().size(), 0);
    for (std::size_t k = 0; k < m_nails.size(); ++k) m_nail_of_spring[m_nails[k].spring] = k;

    // C120 clamps: i = sill/beam node, j = column end; axis from i towards the column
    const auto clamp = edem::paper::c120<S>(p.embedment_extend ? continuation::extend
                                                              : continuation::hold);
    auto joint = [&](const build::frame_member<S>& frame, const v2& at, index_t column_node,
                     const v2& axis, const char* name) {
      const index_t fn = frame.node_at(at);
      edem::detail::require(fn != build::no_node, "shear wall joint point [m]", at,
                            "a particle of the sill / beam");
      shear_wall_joint j;
      j.springs = m_linker.add(fn, column_node, axis, clamp, {p.joint_shear_stiffness});
      j.frame_node = fn;
      j.column_node = column_node;
      j.x = at[0];
      j.y = at[1];
      j.name = name;
      m_joints.push_back(j);
    };
    joint(m_sill, lo, m_left.first(), v2(0, 1), "bottom-left");
    joint(m_sill, br, m_right.first(), v2(0, 1), "bottom-right");
    joint(m_beam, tl, m_left.last(), v2(0, -1), "top-left");
    joint(m_beam, hi, m_right.last(), v2(0, -1), "top-right");
    m_joint_failed.assign(m_joints.size(), false);

    for (const index_t i : m_sill.nodes) m_model.fix(i);

    m_a = m_left.last();
    m_model.add_roller(m_a, 1, p.height, roller_side::below_max);
    if (p.tie_rod_right) m_model.add_roller(m_right.last(), 1, p.height, roller_side::below_max);
    if (p.loading_rod) {
      m_load_point = m_model.add_particle(v2(p.rod_length, p.height), p.rod_point_mass);
      m_rod = m_model.template add<normal>({m_a, m_load_point}, {p.rod_stiffness});
      m_model.fix(m_load_point, 1);
      if (p.drive) {
        m_model.prescribe(m_load_point, 0, p.drive);
      } else {
        const S rate = p.rate;
        m_model.prescribe(m_load_point, 0, [rate](S t) { return rate * t; });
      }
    }
    if (p.top_mass > 0) {
      auto& pt = m_model.particles();
      const S share = p.top_mass / static_cast<S>(m_beam.nodes.size());
      for (const index_t i : m_beam.nodes) {
        const auto k = static_cast<std::size_t>(i);
        pt.mass[k] += share;
        pt.inv_mass[k] = S(1) / pt.mass[k];
      }
    }

    m_stable_dt = m_model.stable_dt();
    if (m_model.dt() > m_stable_dt) {
      m_model.set_dt(0.9 * m_stable_dt);
      m_dt_reduced = true;
    }
  }

  shear_wall_params m_p;
  model_type m_model;
  joints_type m_linker;
  std::vector<vec<S, 2>> m_nail_points;
  build::frame_member<S> m_sill, m_beam, m_left, m_right;
  build::panel<S> m_panel;
  std::vector<build::nail<S>> m_nails;
  std::vector<std::size_t> m_nail_of_spring;
  std::vector<shear_wall_joint> m_joints;
  std::vector<bool> m_joint_failed;
  std::vector<shear_wall_failure> m_failures;
  index_t m_a = build::no_node;
  index_t m_load_point = build::no_node;
  std::size_t m_rod = 0;
  S m_stable_dt = 0;
  bool m_dt_reduced = false;
};

/// The paper's wall: trilinear (monotonic-envelope) nails.
using shear_wall = basic_shear_wall<trilinear>;

/// The recorded test.
struct shear_wall_result {
  std::vector<double> time;          ///< s
  std::vector<double> displacement;  ///< m, A
  std::vector<double> angle;         ///< rad
  std::vector<double> load;          ///< N
  std::vector<double> drag;          ///< N, particle damping drag
  std::vector<shear_wall_failure> failures;
  std::uint64_t steps = 0;
  double dt = 0;         ///< s
  double stable_dt = 0;  ///< s
  bool dt_reduced = false;
  double max_drag = 0;   ///< N, largest |drag| over the samples
  std::size_t particles = 0;
  std::size_t nails = 0;
};

/// Characteristic values (METHOD.md section 7) of a recorded curve: the positive monotonic
/// envelope of (A's displacement, load), evaluated with the wall's height and length.
/// Throws what edem::evaluate_wall throws.
inline characteristic_values evaluate(const shear_wall_result& r, const shear_wall_params& p) {
  const curve c = monotonic_envelope(r.displacement, r.load);
  wall_evaluation_options o;
  o.height = p.height;
  o.length = p.width;
  return evaluate_wall(c.displacement, c.load, o);
}

/// Builds the wall, drives it to params.max_displacement and records the curve and the
/// failure sequence. `on_sample` / `on_failure` (optional) see every sample / failure as it
/// happens (progress, incremental output).
inline shear_wall_result run_shear_wall(
    const shear_wall_params& p,
    const std::function<void(const shear_wall&, const shear_wall_sample&)>& on_sample = {},
    const std::function<void(const shear_wall&, const shear_wall_failure&)>& on_failure = {}) {
  shear_wall wall(p);
  shear_wall_result r;
  r.dt = wall.dt();
  r.stable_dt = wall.stable_dt();
  r.dt_reduced = wall.dt_reduced();
  r.particles = wall.particle_count();
  r.nails = wall.nails().size();
  auto record = [&](const shear_wall& w, const shear_wall_sample& s) {
    r.time.push_back(s.time);
    r.displacement.push_back(s.displacement);
    r.angle.push_back(s.angle);
    r.load.push_back(s.load);
    r.drag.push_back(s.drag);
    using std::abs;
    r.max_drag = std::max(r.max_drag, abs(s.drag));
    if (on_sample) on_sample(w, s);
  };
  r.steps = wall.run(record, on_failure);
  r.failures = wall.failures();
  return r;
}

}  // namespace edem::specimens

namespace edem::specimens {

/// The same with the run length given explicitly: drive to `max_displacement` [m] (a reduced
/// run for tests, or a longer one), the other parameters from `p`.
inline shear_wall_result run_shear_wall(
    shear_wall_params p, double max_displacement,
    const std::function<void(const shear_wall&, const shear_wall_sample&)>& on_sample = {},
    const std::function<void(const shear_wall&, const shear_wall_failure&)>& on_failure = {}) {
  p.max_displacement = max_displacement;
  return run_shear_wall(p, on_sample, on_failure);
}

}  // namespace edem::specimens
