// SPDX-License-Identifier: MIT
#pragma once
/// Plywood-sheathed shear wall, tie-rod set-up (docs/method.md sections 6 and 7; the whole
/// specimen, with every default's source, in docs/shear_wall.md).
///
/// **Geometry (centre-lines).** The frame is modelled on its member axes: columns at x = 0
/// and x = width (900 mm), sill at y = 0, beam at y = height (2500 mm); these are centre-line
/// dimensions (the outer dimensions are one member depth, 100 mm, larger). Every member is a
/// particle chain (build/frame_member.hpp) with its own particles at the frame joints, so the
/// four column ends are joined to the sill and the beam by springs, not by shared particles;
/// the joints carry no moment (pinned).
///
/// **Panel and nails.** One plywood panel covering the centre-line rectangle, a lattice
/// (build/panel.hpp) whose grid lines pass through every nail point; nails at the panel's
/// perimeter, every `nail_spacing` at most (150 mm: 6 intervals along the 900 mm edges, 17 of
/// 147.06 mm along the 2500 mm edges: 46 nails), each a slip spring between a panel node and
/// a frame node that start coincident. The nail law is the class template's argument and its
/// parameters the constructor's (CN50 of Table 1 by default for the trilinear envelope laws).
/// In a 2-D chain model a frame particle exists only on the member axis, so the nails are put
/// on the axes (in a real wall they are 10-50 mm from it: that offset is neglected). Nails on
/// the bottom/top edges go into the sill/beam, on the sides into the columns; the four corner
/// nails go into the sill (bottom) and the beam (top).
///
/// **Column ends: clamp and bearing, two components.** At each column end a C120 clamp
/// (Table 2) joins the column to the sill or beam: its axial component carries TENSION only
/// (tension_only<trilinear> on Table 2's tension side, fracture at D3 = 18 mm) and a linear
/// shear component resists sliding (both removed together when the clamp breaks). The
/// compression of a column end goes into the sill (or the beam) through a separate bearing
/// spring (laws/bearing.hpp), which stays after a clamp has broken. `bearing` chooses it:
/// - `wall_bearing::embedment` (default): from the timber's properties across the grain
///   (params/timber.hpp): k = E90 b l / h (the column's 100 x 100 mm end pressing the 100 mm
///   deep sill through its depth: 37 kN/mm with C24's E90,mean 0.37 GPa), elastic up to
///   kc,90 fc,90,k b l_ef (EN 1995-1-1 6.1.5: 1.25 x 2.5 MPa x 100 x 130 mm = 40.6 kN), then
///   hardening at a tenth of k (assumption);
/// - `wall_bearing::table2`: Table 2's compression side (12 kN at 2 mm, 25 kN at 16 mm, then
///   held: `embedment_extend` extends it), which is the embedment the paper took from the
///   literature for all three fasteners alike: the paper's own model of the bearing.
///   The two components then reproduce the paper's pentalinear joint spring, except that the
///   compression side survives a tension fracture of the clamp.
///
/// **Supports and load.** Every sill particle is fixed (sill fixed to the base); in 3-D the
/// beam's axis particles are also held in the wall's plane (z), as the out-of-plane guides of
/// a racking rig hold a wall's top (an assumption: the paper's planar model has no out of
/// plane; without the guide the 3-D wall turns freely about the sill). Node A is
/// the beam's particle at the top-left corner (the test rig loads and holds the wall's top
/// beam; `load_at_column_top` uses the left column's top particle instead). The load is
/// applied at A through an extra normal spring (the loading rod) from a loading point placed
/// `rod_length` to the RIGHT of A and driven in +x at `rate` (prescribed displacement), its y
/// fixed: the rod pulls A to the right, so the measured load, the rod's tension, is positive,
/// and the left side is the one that would lift. The uplift is held by the tie-rod
/// (`tie_rod`):
/// - `wall_tie_rod::rod` (default): a tension-only steel rod pinned to a fixed anchor
///   straight below A (at `tie_rod_anchor_y`, the underside of the sill) and to A, as in the
///   test rig: it pivots on its anchor, so A may follow the column's arc. Stiffness E A / L of
///   a 16 mm steel rod (210 GPa, 2.55 m: 16.6 MN/m; the rig's rod size is an assumption);
/// - `wall_tie_rod::roller`: the paper's wording, a one-sided roller at fixed height on A.
///   As the column tilts by gamma its top must then stay at y = H, which forces the column's
///   foot up by about H gamma^2 / 2 (3 mm at 1/20 rad) against the clamp's tension.
/// `tie_rod_right` adds the same restraint on the top-right corner (reversed loading).
///
/// **Damping.** `particle_viscous` (C_i = 2 h sqrt(m_i k_i), k_i = the sum of the initial
/// stiffnesses at particle i). It acts on the absolute velocity, so during the drive it adds
/// a drag sum_i C_i v_x,i to what the loading rod must supply: the run records that drag
/// (`drag` in every sample) so it can be compared with the load; it scales with the drive
/// speed. The default h = 0.01 is a round value, not fitted to any result: small enough that
/// the drag stays a few per cent of the load, large enough that the response stays
/// quasi-static. For ground motion h = 0.01 over-damps the sway mode; examples/
/// wall_earthquake.cpp uses h = 0.00036 (4.9 % of critical, measured).
///
/// **Cyclic and dynamic runs.** `drive` replaces the constant-rate drive by any displacement
/// history of the loading point (loading/protocol.hpp), `tie_rod_right` adds the second
/// tie-rod for reversed loading, `loading_rod = false` removes the rod for ground-motion runs
/// (model().set_ground_acceleration), `top_mass` adds a storey mass on the beam. For cyclic
/// loading use a hysteretic nail law, basic_shear_wall<trilinear_with<slip_pinching>>.
///
/// **What is recorded.** Per sample: time, A's displacement, the apparent shear angle
/// gamma = displacement / height, the vertical displacements of the two column feet, the
/// rocking theta = (v_left - v_right) / width (the wall's rigid rotation, positive in the
/// sense of a load in +x), the actual shear deformation angle gamma0 = gamma - theta (the
/// paper evaluates on it), load, loading point displacement, damping drag, tie-rod forces.
/// Every fracture: order, step, time, A's displacement, the load, kind (nail or joint), id
/// (index into `nails()` / `joints()`), member, position.

#include "../analysis/characteristic_values.hpp"
#include "../analysis/envelope.hpp"
#include "../build/frame_member.hpp"
#include "../build/nailing.hpp"
#include "../build/panel.hpp"
#include "../build/planar_member_3d.hpp"
#include "../build/plate.hpp"
#include "../damping/particle_viscous.hpp"
#include "../detail/parallel.hpp"
#include "../detail/require.hpp"
#include "../integrators/central_difference.hpp"
#include "../kinematics/angular.hpp"
#include "../kinematics/axial.hpp"
#include "../kinematics/frame_rotation.hpp"
#include "../kinematics/local_axes.hpp"
#include "../kinematics/slip.hpp"
#include "../laws/bearing.hpp"
#include "../laws/frame_joint.hpp"
#include "../laws/linear.hpp"
#include "../laws/pentalinear.hpp"
#include "../laws/tension_only.hpp"
#include "../laws/trilinear.hpp"
#include "../model/events.hpp"
#include "../model/model.hpp"
#include "../params/paper.hpp"
#include "../params/timber.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace edem::specimens {
EDEM_PARALLEL_NAMESPACE_BEGIN  // holds models (detail/parallel.hpp)

    /// How the column ends bear on the sill and under the beam (see the file comment).
    enum class wall_bearing {
      embedment,  ///< from the timber across the grain (params/timber.hpp): the default
      table2,     ///< Table 2's compression side, the paper's embedment curve
    };

/// How the uplift of the loaded column's top is held (see the file comment).
enum class wall_tie_rod {
  rod,     ///< a tension-only rod pinned to a fixed anchor below the column top: the default
  roller,  ///< a one-sided roller at fixed height (the paper's wording)
};

/// Which shear angle a curve is evaluated on (docs/method.md section 7).
enum class shear_angle {
  actual,    ///< gamma0 = gamma - theta, the rocking removed: the paper's evaluation
  apparent,  ///< gamma = top displacement / height
};

inline const char* to_string(wall_bearing b) {
  return b == wall_bearing::embedment ? "embedment" : "table2";
}
inline const char* to_string(wall_tie_rod t) { return t == wall_tie_rod::rod ? "rod" : "roller"; }
inline const char* to_string(shear_angle a) {
  return a == shear_angle::actual ? "actual shear deformation angle"
                                  : "apparent shear deformation angle";
}

/// Every physical parameter of the wall, SI units, with its default and its source.
struct shear_wall_params {
  // ----- frame (docs/method.md section 6)
  double width = 0.9;           ///< m, column centre-line distance (900 mm wide)
  double height = 2.5;          ///< m, sill-to-beam centre-line distance (2500 mm)
  double member_width = 0.10;   ///< m, section b (out of plane) (10 x 10 cm)
  double member_depth = 0.10;   ///< m, section h (in plane) (10 x 10 cm)
  double moe = 7.5e9;           ///< Pa, MOE of the members (the paper: 7.5 GPa)
  double timber_density = 450;  ///< kg/m^3, typical softwood (assumption; sets dynamics only)
  /// m, largest frame particle spacing. 150 mm: the frame then has particles only at the nail
  /// points (147.06 mm on the columns, 150 mm on sill and beam), no extra ones.
  double member_spacing = 0.150;
  // ----- panel
  double panel_thickness = 0.0089;     ///< m, 8.9 mm plywood (the paper's panel-shear test)
  double panel_shear_modulus = 0.5e9;  ///< Pa, G (the paper: 0.5 GPa)
  double panel_density = 550;  ///< kg/m^3, typical structural plywood (assumption; dynamics only)
  /// m, largest lattice cell side. The grid also passes through every nail's x and y, so
  /// with nails every 150 mm the cells are at most 150 x 147 mm whatever this is.
  double cell = 0.150;
  // ----- nails (Table 1)
  double nail_spacing = 0.150;  ///< m, largest nail spacing along every panel edge
  /// m, CN50 D3 (assumption, params/paper.hpp); used by the default nail parameters of the
  /// trilinear envelope laws only (a law given its own parameters ignores it)
  double nail_d3 = edem::paper::cn50_d3_default_mm * 1e-3;
  // ----- frame joints (Table 2, C120 clamp): tension side and shear
  /// the clamp's axial law on its tension side (tension_only<trilinear>): Table 2's C120
  trilinear::params<double> clamp = edem::paper::tension_side(edem::paper::c120<double>());
  /// N/m, linear shear component of each C120 joint (perpendicular to the column). The paper
  /// is silent; default = the clamp's initial axial stiffness P1/D1 = 3.2 kN / 0.5 mm
  /// (assumption, a clamp nailed on both faces resists sliding about as it resists pull-out).
  double joint_shear_stiffness = 3.2e3 / 0.5e-3;
  // ----- column-end bearing (compression), see the file comment
  wall_bearing bearing = wall_bearing::embedment;
  double bearing_e90 = edem::timber::c24.e90_mean;  ///< Pa, E90,mean of sill and beam (C24)
  double bearing_fc90 = edem::timber::c24.fc90_k;   ///< Pa, fc,90,k of sill and beam (C24)
  double bearing_kc90 = 1.25;  ///< -, EN 1995-1-1 6.1.5 (solid softwood, continuous support)
  double bearing_post_yield_ratio = 0.1;  ///< -, hardening slope / k past F_y (assumption)
  /// table2 bearing past D5: false = hold P5 (the paper is silent), true = extend the slope
  bool embedment_extend = false;
  // ----- tie-rod (uplift of A), see the file comment
  wall_tie_rod tie_rod = wall_tie_rod::rod;
  /// m, rod diameter: 16 mm, a common size for test-rig tie-rods (assumption: the paper does
  /// not describe its rig); its stiffness is E A / L with A = pi d^2 / 4, L = anchor to A
  double tie_rod_diameter = 0.016;
  double tie_rod_modulus = 210e9;   ///< Pa, structural steel (EN 1993-1-1 3.2.6)
  double tie_rod_anchor_y = -0.05;  ///< m, anchor height below A (the sill's underside)
  /// Also hold the top of the right column (the second tie-rod of a reversed cyclic test,
  /// where pushing to the left lifts the right column), with the same `tie_rod` model.
  bool tie_rod_right = false;
  // ----- loading
  /// Where the load and the tie-rod act: false (default) = the beam's end particle at the
  /// top-left corner (the rig loads and holds the wall's top beam); true = the top particle of
  /// the left column (the corner's other particle; the load then bends the column top into
  /// its nails: docs/shear_wall.md gives the sensitivity).
  bool load_at_column_top = false;
  double rod_stiffness =
      1.0e8;                ///< N/m, loading rod: stiff against the wall (~1e6 N/m), assumption
  double rod_length = 1.0;  ///< m, loading point to A (rest length; immaterial quasi-statically)
  double rod_point_mass = 1.0;      ///< kg, mass of the loading point (prescribed: immaterial)
  double rate = 0.010;              ///< m/s, drive speed (the paper: 200 mm in 2e6 steps of 1e-5 s)
  double max_displacement = 0.200;  ///< m, drive of the loading point (the paper: 200 mm)
  // ----- integration
  double dt = 1e-5;               ///< s (the paper); 0.9 stable_dt() is used if that is smaller
  double damping_h = 0.01;        ///< -, particle viscous damping factor (see the file comment)
  double record_interval = 1e-4;  ///< m of drive between curve samples (0.1 mm)
  // ----- cyclic and dynamic runs (the defaults keep the monotonic test above)
  /// m, displacement history of the loading point as a function of time [s] (e.g.
  /// loading::cyclic_history::function()); empty: the monotonic drive rate * t. With a history
  /// the run lasts `duration` s and a curve sample is taken every record_interval / rate s.
  std::function<double(double)> drive;
  double duration = 0;  ///< s, run length with a drive history or without the rod
  /// false: no loading rod and no loading point (ground-motion runs); load and drive read 0,
  /// the run lasts `duration` s, a sample every record_interval / rate s.
  bool loading_rod = true;
  /// kg, storey mass added to the beam particles, equally to each (a storey's floor and
  /// roof weight tributary to this wall, for ground-motion runs). It adds inertia only: no
  /// gravity load is applied (the 2-D wall model has none), so P-delta is not modelled.
  double top_mass = 0;
  // ----- the wall in a 3-D model (basic_shear_wall<Law, 3>; the planar wall ignores these)
  /// Pa, the members' shear modulus (torsion); 0: MOE / 16, EN 338:2016's G_mean =
  /// E_0,mean / 16 for softwood
  double member_shear_modulus = 0;
  /// Pa, the panel's modulus in out-of-plane bending (build/plate.hpp); 0: the lattice's own
  /// in-plane modulus (no constant beyond G; assumption, it has no effect in the plane)
  double panel_bending_modulus = 0;
};

/// One curve sample.
struct shear_wall_sample {
  std::uint64_t step = 0;
  double time = 0;           ///< s
  double displacement = 0;   ///< m, x displacement of node A
  double angle = 0;          ///< rad, apparent shear angle gamma = displacement / height
  double load = 0;           ///< N, loading rod tension
  double drive = 0;          ///< m, loading point displacement
  double drag = 0;           ///< N, sum of particle damping forces C_i v_x,i (free particles)
  double left_foot_v = 0;    ///< m, vertical displacement of the left column's foot (up > 0)
  double right_foot_v = 0;   ///< m, vertical displacement of the right column's foot
  double rocking = 0;        ///< rad, theta = (left_foot_v - right_foot_v) / width
  double actual_angle = 0;   ///< rad, actual shear deformation angle gamma0 = angle - rocking
  double tie_rod_left = 0;   ///< N, tension of the tie-rod on A (rod model; 0 for the roller)
  double tie_rod_right = 0;  ///< N, tension of the tie-rod on the right column's top
};

/// One failure (a nail spring or a frame joint removed).
struct shear_wall_failure {
  int order = 0;  ///< 1, 2, ...
  std::uint64_t step = 0;
  double time = 0;          ///< s
  double displacement = 0;  ///< m, A's displacement at that step
  double actual_angle = 0;  ///< rad, the actual shear deformation angle at that step
  double load = 0;          ///< N, rod tension at that step
  bool is_nail = true;      ///< false: frame joint
  std::size_t id = 0;       ///< index into shear_wall::nails() or shear_wall::joints()
  double x = 0, y = 0;      ///< m, position (nail point or joint point)
  double deformation = 0;   ///< m, slip or elongation that broke it
  /// The frame member a nail goes into ("sill", "beam", "left column", "right column"), or
  /// the joint's name ("bottom-left", ...).
  std::string member;
  [[nodiscard]] const char* kind() const { return is_nail ? "nail" : "joint"; }
};

/// The members in the order add_nails receives them (build::nail::member indexes this).
inline const char* wall_member_name(std::size_t member) {
  static constexpr const char* names[] = {"sill", "beam", "left column", "right column"};
  return member < 4 ? names[member] : "?";
}

/// A frame joint of the wall: which column end, where.
struct shear_wall_joint {
  edem::frame_joint springs;  ///< axial and shear spring indices
  /// 3-D wall: the out-of-plane shear spring (joint_shear store); npos in the planar wall
  std::size_t shear_out_of_plane = std::numeric_limits<std::size_t>::max();
  std::size_t bearing = 0;    ///< index of the column end's bearing spring
  index_t frame_node;         ///< sill or beam particle
  index_t column_node;        ///< column end particle
  double x = 0, y = 0;        ///< m
  const char* name = "";      ///< "bottom-left", ...
};

/// Default nail parameters: CN50 (Table 1) with params.nail_d3 for the laws on the trilinear
/// envelope; none for other laws (give yours to the constructor).
template <class NailLaw>
inline constexpr bool has_default_nail_params =
    std::is_same_v<typename NailLaw::template params<double>, trilinear::params<double>>;

struct shear_wall_result;

/// The wall: model, handles, and the drive. The nail law is a template argument:
/// `shear_wall` = basic_shear_wall<trilinear> is the paper's (nonlinear elastic envelope:
/// unloading retraces it, so a cyclic run dissipates no nail energy before fracture);
/// basic_shear_wall<trilinear_with<slip_pinching>> has the pinched slip hysteresis of
/// laws/hysteresis.hpp on the same CN50 envelope, for reversed cyclic and earthquake runs.
/// Any law of the Law concept works with its own parameters: basic_shear_wall<my_law>(p,
/// my_law::params<double>{...}).
template <class NailLaw = trilinear, int D = 2>
class basic_shear_wall {
  static_assert(D == 2 || D == 3, "edem::specimens::basic_shear_wall: D is 2 or 3");

 public:
  using S = double;
  static constexpr int dim = D;
  using nail_law = NailLaw;
  using nail_params = typename NailLaw::template params<S>;
  using normal = spring<axial, linear>;
  using rotational = spring<angular, linear>;  ///< the planar wall's bending springs
  using twist = spring<member_torsion, linear>;      ///< 3-D: torsion and plate twist
  using bend_y = spring<member_bending_y, linear>;   ///< 3-D: bending out of the plane
  using bend_z = spring<member_bending_z, linear>;   ///< 3-D: the members' in-plane bending
  using nail_spring = spring<slip, NailLaw>;
  using joint_axial = spring<axial_component, tension_only<trilinear>>;
  using joint_shear = spring<shear_component, linear>;
  using bearing_spring = spring<axial_component, bearing>;
  using tie_rod_spring = spring<axial, tension_only<linear>>;
  using model_type = std::conditional_t<
      D == 2,
      edem::model<S, 2, particle_viscous, central_difference, normal, rotational, nail_spring,
                  joint_axial, joint_shear, bearing_spring, tie_rod_spring>,
      edem::model<S, 3, particle_viscous, central_difference, normal, twist, bend_y, bend_z,
                  nail_spring, joint_axial, joint_shear, bearing_spring, tie_rod_spring>>;
  using joints_type = edem::frame_joints<model_type, joint_axial, joint_shear>;
  /// The members' handle: the planar chain, or in 3-D the chain with its orientation parts.
  using member_type =
      std::conditional_t<D == 2, build::frame_member<S>, build::planar_member_3d<S>>;
  using v2 = vec<S, 2>;
  using vector = vec<S, D>;

  /// The wall with the default nail parameters (CN50, D3 = params.nail_d3).
  explicit basic_shear_wall(const shear_wall_params& p)
      : basic_shear_wall(p, default_nail_params(p)) {}
  /// The wall with the nail law's own parameters.
  basic_shear_wall(const shear_wall_params& p, const nail_params& nail)
      : m_p(p), m_nail(nail), m_model(p.dt, {p.damping_h}), m_joint_builder(m_model) {
    build();
  }
  basic_shear_wall(const basic_shear_wall&) = delete;
  basic_shear_wall& operator=(const basic_shear_wall&) = delete;

  /// CN50 (Table 1) with D3 = p.nail_d3; a law on another envelope has no default.
  static nail_params default_nail_params(const shear_wall_params& p) {
    static_assert(has_default_nail_params<NailLaw>,
                  "edem::specimens::basic_shear_wall<NailLaw>: this nail law's parameters have "
                  "no default (only the trilinear envelope laws default to CN50); pass them: "
                  "basic_shear_wall<NailLaw>(params, NailLaw::params<double>{...})");
    return edem::paper::cn50<S>(p.nail_d3);
  }

  [[nodiscard]] const shear_wall_params& params() const { return m_p; }
  [[nodiscard]] const nail_params& nail_parameters() const { return m_nail; }
  [[nodiscard]] model_type& model() { return m_model; }
  [[nodiscard]] const model_type& model() const { return m_model; }
  [[nodiscard]] const std::vector<build::nail<S>>& nails() const { return m_nails; }
  [[nodiscard]] const std::vector<shear_wall_joint>& joints() const { return m_joints; }
  [[nodiscard]] const build::panel<S>& panel() const { return m_panel; }
  [[nodiscard]] const member_type& left_column() const { return m_left; }
  [[nodiscard]] const member_type& right_column() const { return m_right; }
  [[nodiscard]] const member_type& sill() const { return m_sill; }
  [[nodiscard]] const member_type& beam() const { return m_beam; }
  /// 3-D: the panel's plate springs (build/plate.hpp); empty in 2-D.
  [[nodiscard]] const build::plate& plate_springs() const { return m_plate; }
  [[nodiscard]] index_t node_a() const { return m_a; }
  /// The loaded corner's particle on the right (the second tie-rod's).
  [[nodiscard]] index_t node_b() const { return m_b; }
  /// N/m, E A / L of a tie-rod (rod model), L from its anchor to A.
  [[nodiscard]] S tie_rod_stiffness() const {
    const S d = m_p.tie_rod_diameter;
    return m_p.tie_rod_modulus * (pi_v<S> * d * d / S(4)) / (m_p.height - m_p.tie_rod_anchor_y);
  }
  [[nodiscard]] bool has_loading_rod() const { return m_p.loading_rod; }
  [[nodiscard]] index_t loading_point() const { return m_load_point; }
  [[nodiscard]] std::size_t loading_spring() const { return m_rod; }
  /// The bearing parameters of the column ends (the same at all four).
  [[nodiscard]] const bearing::params<S>& bearing_parameters() const { return m_bearing; }
  /// Tie-rod springs (rod model) on A and on the right column's top; npos where there is none.
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
  [[nodiscard]] std::size_t tie_rod_left() const { return m_tie_left; }
  [[nodiscard]] std::size_t tie_rod_right() const { return m_tie_right; }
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

  /// The current sample (A's displacement, load, drag, feet, rocking, tie-rods).
  [[nodiscard]] shear_wall_sample sample() const {
    shear_wall_sample s;
    const auto& pt = m_model.particles();
    const auto moved = [&](index_t i, int k) {
      const std::size_t r = pt.offset(i) + static_cast<std::size_t>(k);
      return pt.x[r] - pt.x0[r];
    };
    s.step = m_model.step_count();
    s.time = m_model.time();
    s.displacement = moved(m_a, 0);
    s.angle = s.displacement / m_p.height;
    s.left_foot_v = moved(m_left.first(), 1);
    s.right_foot_v = moved(m_right.first(), 1);
    s.rocking = (s.left_foot_v - s.right_foot_v) / m_p.width;
    s.actual_angle = s.angle - s.rocking;
    if (m_p.loading_rod) {
      s.load = m_model.template springs<normal>().force[m_rod];
      s.drive = moved(m_load_point, 0);
    }
    const auto& rods = m_model.template springs<tie_rod_spring>();
    if (m_tie_left != npos) s.tie_rod_left = rods.force[m_tie_left];
    if (m_tie_right != npos) s.tie_rod_right = rods.force[m_tie_right];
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
  std::uint64_t run(
      const std::function<void(const basic_shear_wall&, const shear_wall_sample&)>& on_sample,
      const std::function<void(const basic_shear_wall&, const shear_wall_failure&)>& on_failure,
      std::uint64_t steps = std::numeric_limits<std::uint64_t>::max()) {
    recorder rec{this, &on_failure};
    const std::uint64_t total = total_steps();
    const std::uint64_t every = steps_per_sample();
    if (m_model.step_count() == 0 && on_sample) on_sample(*this, sample());
    std::uint64_t n = 0;
    while (n < steps && m_model.step_count() < total) {
      m_model.step(rec);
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
    void on_fracture(const model_type&, const typename model_type::fracture_event_type& e) {
      wall->fracture(e, *cb);
    }
  };

  void fracture(const typename model_type::fracture_event_type& e,
                const std::function<void(const basic_shear_wall&, const shear_wall_failure&)>& cb) {
    shear_wall_failure f;
    if (e.store == model_type::template store_index<nail_spring>) {
      f.is_nail = true;
      f.id = m_nail_of_spring.at(e.spring);
      f.x = m_nails[f.id].position[0];
      f.y = m_nails[f.id].position[1];
      f.member = wall_member_name(m_nails[f.id].member);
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
      f.member = m_joints[f.id].name;
    } else {
      return;  // frame members, bearings and rods do not break
    }
    const auto s = sample();
    f.order = static_cast<int>(m_failures.size()) + 1;
    f.step = e.step;
    f.time = e.time;
    f.displacement = s.displacement;
    f.actual_angle = s.actual_angle;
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
    require_positive("shear wall tie-rod diameter [m]", p.tie_rod_diameter);
    require_positive("shear wall tie-rod modulus [Pa]", p.tie_rod_modulus);
    edem::detail::require(edem::detail::is_finite(p.tie_rod_anchor_y) && p.tie_rod_anchor_y < 0,
                          "shear wall tie-rod anchor height [m]", p.tie_rod_anchor_y,
                          "a finite value below the sill's centre-line (< 0)");
    edem::detail::require_non_negative("shear wall top mass [kg]", p.top_mass);
    if (p.drive || !p.loading_rod)
      require_positive("shear wall duration [s] (needed with a drive history or without the rod)",
                       p.duration);
    NailLaw::validate(m_nail);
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
      if constexpr (D == 2) {
        return build::add_frame_member<normal, rotational>(m_model, s);
      } else {
        edem::detail::require_non_negative("shear wall member shear modulus [Pa]",
                                           p.member_shear_modulus);
        const S g = p.member_shear_modulus > 0 ? p.member_shear_modulus : p.moe / 16;
        return build::add_frame_member_3d<normal, twist, bend_y, bend_z>(m_model, s, m_plane, g);
      }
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
    if constexpr (D == 2) {
      m_panel = build::add_panel<normal>(m_model, ps);
    } else {
      m_panel = build::add_panel<normal>(m_model, ps, m_plane);
      edem::detail::require_non_negative("shear wall panel bending modulus [Pa]",
                                         p.panel_bending_modulus);
      m_plate = build::add_plate_springs<bend_y, twist>(
          m_model, m_panel, {p.panel_bending_modulus, p.panel_bending_modulus});
    }

    m_nails = build::add_nails<nail_spring>(m_model, m_nail_points, m_nail, m_panel, m_sill, m_beam,
                                            m_left, m_right);
    m_nail_of_spring.assign(m_model.template springs<nail_spring>().size(), 0);
    for (std::size_t k = 0; k < m_nails.size(); ++k) m_nail_of_spring[m_nails[k].spring] = k;

    // column ends: the clamp (tension, shear) and the bearing (compression), i = sill/beam
    // node, j = column end, axis from i towards the column
    if (p.bearing == wall_bearing::embedment) {
      edem::timber::end_bearing_spec b;
      b.width = p.member_width;
      b.length = p.member_depth;
      b.depth = p.member_depth;  // sill and beam are the frame's members: same section
      b.e90 = p.bearing_e90;
      b.fc90 = p.bearing_fc90;
      b.kc90 = p.bearing_kc90;
      b.continuing_sides = 1;  // a column stands at the end of the sill (under the beam's end)
      b.post_yield_ratio = p.bearing_post_yield_ratio;
      m_bearing = edem::timber::end_bearing(b);
    } else {
      m_bearing = edem::paper::compression_side(
          edem::paper::c120<S>(p.embedment_extend ? continuation::extend : continuation::hold));
    }
    auto joint = [&](const member_type& frame, const v2& at, index_t column_node,
                     const v2& axis_in_plane, const char* name) {
      const index_t fn = frame.node_at(at);
      edem::detail::require(fn != build::no_node, "shear wall joint point [m]", at,
                            "a particle of the sill / beam");
      shear_wall_joint j;
      const vector axis = direction(axis_in_plane);
      const vector s0 =
          m_model.particles().position(column_node) - m_model.particles().position(fn);
      if constexpr (D == 2) {
        j.springs = m_joint_builder.add(fn, column_node, axis, p.clamp, {p.joint_shear_stiffness});
      } else {
        // the clamp's shear in the plane and out of it, the same linear stiffness; all three
        // components break together
        const vector across = direction(v2(-axis_in_plane[1], axis_in_plane[0]));
        const vector normal_dir = m_plane.normal();
        const std::size_t a = m_model.template add<joint_axial>(
            {fn, column_node}, p.clamp, local_axes::axial<S, D>(axis, s0));
        const std::size_t in = m_model.template add<joint_shear>(
            {fn, column_node}, {p.joint_shear_stiffness},
            local_axes::shear<S, D>(axis, across, s0));
        const std::size_t out = m_model.template add<joint_shear>(
            {fn, column_node}, {p.joint_shear_stiffness},
            local_axes::shear<S, D>(axis, normal_dir, s0));
        j.springs = m_joint_builder.link(a, in);
        j.shear_out_of_plane = out;
        m_model.template link_fracture<joint_axial, joint_shear>(a, out);
        m_model.template link_fracture<joint_shear, joint_shear>(in, out);
      }
      j.bearing = m_model.template add<bearing_spring>({fn, column_node}, m_bearing,
                                                       local_axes::axial<S, D>(axis, s0));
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
    if constexpr (D == 3) {
      for (const index_t i : m_sill.orientation) m_model.fix(i);  // the whole sill is fixed
      // the beam guided in the wall's plane: without it the wall is a mechanism out of its
      // plane, hinged along the sill (the column feet and the panel's nailed bottom edge are
      // pins on one line; the loading rod holds the top along x only)
      for (const index_t i : m_beam.nodes) m_model.fix(i, 2);
    }

    m_a = p.load_at_column_top ? m_left.last() : m_beam.first();
    m_b = p.load_at_column_top ? m_right.last() : m_beam.last();
    m_tie_left = hold_down(m_a);
    if (p.tie_rod_right) m_tie_right = hold_down(m_b);
    if (p.loading_rod) {
      m_load_point = m_model.add_particle(point(p.rod_length, p.height), p.rod_point_mass);
      m_rod = m_model.template add<normal>({m_a, m_load_point}, {p.rod_stiffness});
      m_model.fix(m_load_point, 1);
      if constexpr (D == 3) m_model.fix(m_load_point, 2);
      if (p.drive) {
        m_model.prescribe(m_load_point, 0, p.drive);
      } else {
        const S rate = p.rate;
        m_model.prescribe(m_load_point, 0, [rate](S t) { return rate * t; });
      }
    }
    if (p.top_mass > 0) {
      const S share = p.top_mass / static_cast<S>(m_beam.nodes.size());
      for (const index_t i : m_beam.nodes) m_model.add_mass(i, share);
    }

    m_stable_dt = m_model.stable_dt();
    if (m_model.dt() > m_stable_dt) {
      m_model.set_dt(0.9 * m_stable_dt);
      m_dt_reduced = true;
    }
  }

  /// The tie-rod on column top `top`: a roller at its height, or a tension-only rod from a
  /// fixed anchor straight below it (returns the rod's spring index, npos for the roller).
  std::size_t hold_down(index_t top) {
    const vector at = m_model.particles().position(top);
    if (m_p.tie_rod == wall_tie_rod::roller) {
      m_model.add_roller(top, 1, at[1], roller_side::below_max);
      return npos;
    }
    const index_t anchor = m_model.add_particle(point(at[0], m_p.tie_rod_anchor_y), 1.0);
    m_model.fix(anchor);
    return m_model.template add<tie_rod_spring>({anchor, top}, {tie_rod_stiffness()});
  }

  /// The model's position of plane point (x, y) (3-D: in the wall's plane, m_plane).
  vector point(S x, S y) const {
    if constexpr (D == 2) {
      return v2(x, y);
    } else {
      return m_plane.at(v2(x, y));
    }
  }
  /// The model's direction of plane direction d.
  vector direction(const v2& d) const {
    if constexpr (D == 2) {
      return d;
    } else {
      return m_plane.direction(d);
    }
  }

  shear_wall_params m_p;
  nail_params m_nail;
  build::placement_3d<S> m_plane{};  ///< 3-D: the wall's plane (x-y through the origin)
  build::plate m_plate{};
  model_type m_model;
  joints_type m_joint_builder;
  std::vector<vec<S, 2>> m_nail_points;
  member_type m_sill, m_beam, m_left, m_right;
  build::panel<S> m_panel;
  std::vector<build::nail<S>> m_nails;
  std::vector<std::size_t> m_nail_of_spring;
  std::vector<shear_wall_joint> m_joints;
  std::vector<bool> m_joint_failed;
  std::vector<shear_wall_failure> m_failures;
  bearing::params<S> m_bearing{};
  index_t m_a = build::no_node;
  index_t m_b = build::no_node;
  index_t m_load_point = build::no_node;
  std::size_t m_rod = 0;
  std::size_t m_tie_left = npos;
  std::size_t m_tie_right = npos;
  S m_stable_dt = 0;
  bool m_dt_reduced = false;
};

/// The paper's wall: trilinear (monotonic-envelope) nails.
using shear_wall = basic_shear_wall<trilinear>;
/// The same wall built in a 3-D model, in the plane z = 0 (members with orientation
/// particles, the panel a membrane with plate springs, joints with an out-of-plane shear).
using shear_wall_3d = basic_shear_wall<trilinear, 3>;

/// The recorded test.
struct shear_wall_result {
  std::vector<double> time;          ///< s
  std::vector<double> displacement;  ///< m, A
  std::vector<double> angle;         ///< rad, apparent shear angle
  std::vector<double> actual_angle;  ///< rad, actual shear deformation angle (rocking removed)
  std::vector<double> rocking;       ///< rad, theta
  std::vector<double> load;          ///< N
  std::vector<double> drag;          ///< N, particle damping drag
  std::vector<shear_wall_failure> failures;
  std::uint64_t steps = 0;
  double dt = 0;         ///< s
  double stable_dt = 0;  ///< s
  bool dt_reduced = false;
  double max_drag = 0;  ///< N, largest |drag| over the samples
  std::size_t particles = 0;
  std::size_t nails = 0;
};

/// Characteristic values (docs/method.md section 7) of a load vs shear angle record [rad, N]:
/// its positive monotonic envelope, evaluated with the wall's height and length (the
/// displacement-type fields are then angle x height). Throws what edem::evaluate_wall throws.
inline characteristic_values evaluate_on_angle(std::span<const double> angle,
                                               std::span<const double> load,
                                               const shear_wall_params& p) {
  std::vector<double> d(angle.size());
  for (std::size_t k = 0; k < angle.size(); ++k) d[k] = angle[k] * p.height;
  const curve c = monotonic_envelope(d, load);
  wall_evaluation_options o;
  o.height = p.height;
  o.length = p.width;
  return evaluate_wall(c.displacement, c.load, o);
}

/// Characteristic values of a recorded curve on the actual (default, the paper's) or the
/// apparent shear angle.
inline characteristic_values evaluate(const shear_wall_result& r, const shear_wall_params& p,
                                      shear_angle on = shear_angle::actual) {
  return evaluate_on_angle(on == shear_angle::actual ? r.actual_angle : r.angle, r.load, p);
}

/// Builds the wall with the nail law `NailLaw` (its parameters given, or the default CN50),
/// drives it to params.max_displacement and records the curve and the failure sequence.
/// `on_sample` / `on_failure` (optional) see every sample / failure as it happens.
template <class NailLaw = trilinear, int D = 2>
shear_wall_result run_shear_wall(
    const shear_wall_params& p, const typename NailLaw::template params<double>& nail,
    // type_identity: D is not deduced from the callbacks (a lambda is no std::function), so
    // run_shear_wall<Law>(p, nail, [](const auto&, ...) {}) takes D = 2
    const std::type_identity_t<
        std::function<void(const basic_shear_wall<NailLaw, D>&, const shear_wall_sample&)>>&
        on_sample = {},
    const std::type_identity_t<
        std::function<void(const basic_shear_wall<NailLaw, D>&, const shear_wall_failure&)>>&
        on_failure = {}) {
  basic_shear_wall<NailLaw, D> wall(p, nail);
  shear_wall_result r;
  r.dt = wall.dt();
  r.stable_dt = wall.stable_dt();
  r.dt_reduced = wall.dt_reduced();
  r.particles = wall.particle_count();
  r.nails = wall.nails().size();
  auto record = [&](const basic_shear_wall<NailLaw, D>& w, const shear_wall_sample& s) {
    r.time.push_back(s.time);
    r.displacement.push_back(s.displacement);
    r.angle.push_back(s.angle);
    r.actual_angle.push_back(s.actual_angle);
    r.rocking.push_back(s.rocking);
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

/// The paper's wall (CN50 nails, D3 = params.nail_d3).
inline shear_wall_result run_shear_wall(
    const shear_wall_params& p,
    const std::function<void(const shear_wall&, const shear_wall_sample&)>& on_sample = {},
    const std::function<void(const shear_wall&, const shear_wall_failure&)>& on_failure = {}) {
  return run_shear_wall<trilinear>(p, shear_wall::default_nail_params(p), on_sample, on_failure);
}

/// The same with the run length given explicitly: drive to `max_displacement` [m] (a reduced
/// run for tests, or a longer one), the other parameters from `p`.
inline shear_wall_result run_shear_wall(
    shear_wall_params p, double max_displacement,
    const std::function<void(const shear_wall&, const shear_wall_sample&)>& on_sample = {},
    const std::function<void(const shear_wall&, const shear_wall_failure&)>& on_failure = {}) {
  p.max_displacement = max_displacement;
  return run_shear_wall(p, on_sample, on_failure);
}

EDEM_PARALLEL_NAMESPACE_END
}  // namespace edem::specimens
