// SPDX-License-Identifier: MIT
#pragma once
/// 3-D member builder: a chain of particles along the axis with one orientation particle
/// per segment, joined by axial springs and by torsion and bending springs about the two
/// section axes (kinematics/frame_rotation.hpp; docs/members_3d.md).
///
///     using rod = edem::spring<edem::axial, edem::linear>;
///     using twist = edem::spring<edem::member_torsion, edem::linear>;
///     using bend_y = edem::spring<edem::member_bending_y, edem::linear>;
///     using bend_z = edem::spring<edem::member_bending_z, edem::linear>;
///     edem::build::member_3d_spec<double> s;
///     s.start = {0, 0, 0}; s.end = {0, 0, 2.7}; s.up = {1, 0, 0};   // m; local y along x
///     s.section = edem::build::rectangle_section_3d(0.105, 0.105);  // m (y width, z depth)
///     s.moe = 9.6e9; s.shear_modulus = 0.6e9; s.density = 450;     // Pa, Pa, kg/m^3
///     s.segments = 27;
///     auto column = edem::build::add_member_3d<rod, twist, bend_y, bend_z>(model, s);
///
/// **Particles.** `segments + 1` axis nodes from start to end, and one orientation particle
/// per segment k at node k + arm * y (y: the part of `up` normal to the axis, normalised).
///
/// **Springs**, for segment length L = length / segments:
/// - axis: node k to k + 1, K = E A / L;
/// - orientation: node k to its particle and node k + 1 to it (a triangle that keeps the
///   particle off the axis, at a right angle), both (E A / L) (m_o / m_segment): the
///   light particle then vibrates on them about as fast as the axis on its own springs, so
///   the stable step stays the axis' own, and they are still ~50 times stiffer than the
///   torsion they carry (docs/members_3d.md section 2);
/// - at every interior node k, between segment k - 1 and segment k: torsion G J / L,
///   bending about local y E I_y / L and about local z E I_z / L (the tributary length of
///   a node is L, as for the planar chain's Ks = E I / L).
///
/// **Masses.** The segment's mass rho A L is split: its orientation particle takes
/// m_o = rho (I_y + I_z) L / arm^2, the segment's rotary inertia about the axis at the arm's
/// radius (so torsion vibrates at its continuum frequency), and the axis nodes the rest by
/// tributary length (ends half). The orientation particle's mass is off the axis, which
/// couples torsion with bending; with the default arm of 10 polar radii of gyration it holds
/// 1 % of the mass and the first torsion frequency of a cantilever is within 0.5 % of
/// Saint-Venant's (test), against 14 % too high with an arm of 2 radii.
///
/// Reusing particles: `start_node` / `end_node` make an existing particle the member's first
/// / last axis node (it must sit there); the member's tributary mass is added to it. Two
/// members sharing a node are pinned; `add_rigid_joint_3d` adds the three rotational springs
/// between their end segments. `clamp_3d` fixes a member's end against translation and
/// rotation. Errors are std::invalid_argument naming the value and what was expected.

#include "../detail/require.hpp"
#include "../kinematics/axial.hpp"
#include "../kinematics/frame_rotation.hpp"
#include "../laws/linear.hpp"
#include "../math/vector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace edem::build {

/// Section properties of a member [m^2, m^4]: I_y about local y, I_z about local z, J the
/// torsion constant.
template <class S>
struct section_3d {
  S area{}, iy{}, iz{}, j{};
};

/// A solid rectangle `width` along local y by `depth` along local z [m]: A = b h,
/// I_y = b h^3 / 12, I_z = h b^3 / 12, and Saint-Venant's torsion constant
/// J = a b^3 (1/3 - 0.21 (b/a) (1 - (b/a)^4 / 12)) with a >= b the longer and shorter side
/// (Roark's Formulas for Stress and Strain, 7th ed., Table 10.7 case 4; within 0.5 %).
template <class S>
section_3d<S> rectangle_section_3d(S width, S depth) {
  edem::detail::require_positive("section width (local y) [m]", width);
  edem::detail::require_positive("section depth (local z) [m]", depth);
  const S a = std::max(width, depth), b = std::min(width, depth);
  const S q = b / a;
  const S j = a * b * b * b * (S(1) / S(3) - S(0.21) * q * (S(1) - q * q * q * q / S(12)));
  return {width * depth, width * depth * depth * depth / S(12),
          depth * width * width * width / S(12), j};
}

template <class S>
struct member_3d_spec {
  vec<S, 3> start = vec<S, 3>::Zero();
  vec<S, 3> end = vec<S, 3>::Zero();
  vec<S, 3> up = vec<S, 3>::UnitZ();  ///< its part normal to the axis is local y
  section_3d<S> section{};
  S moe{};            ///< Pa, modulus of elasticity E (axial and bending)
  S shear_modulus{};  ///< Pa, G (torsion)
  S density{};        ///< kg/m^3
  int segments = 1;
  S arm{};                  ///< m, offset of the orientation particles; 0: max(L, 2 r_polar)
  index_t start_node = -1;  ///< reuse this particle as the first axis node (-1: new)
  index_t end_node = -1;    ///< reuse this particle as the last axis node (-1: new)
};

/// What add_member_3d built: axis nodes (segments + 1), orientation particles (segments),
/// and the geometry the joints and clamps need.
struct member_3d {
  std::vector<index_t> nodes;
  std::vector<index_t> orientation;
  double segment_length = 0;  ///< m

  [[nodiscard]] index_t first() const { return nodes.front(); }
  [[nodiscard]] index_t last() const { return nodes.back(); }
};

namespace detail3d {
template <class S>
void validate(const member_3d_spec<S>& s) {
  using edem::detail::require;
  using edem::detail::require_positive;
  require(edem::detail::is_finite(s.start) && edem::detail::is_finite(s.end),
          "member start/end [m]", s.start, "finite coordinates");
  require_positive("member length [m]", (s.end - s.start).norm());
  const vec<S, 3> axis = (s.end - s.start).normalized();
  const vec<S, 3> y = s.up - s.up.dot(axis) * axis;
  require(edem::detail::is_finite(s.up) && y.norm() > S(1e-6) * s.up.norm(), "member up vector",
          s.up, "a finite direction not along the member axis");
  require_positive("section area [m^2]", s.section.area);
  require_positive("section I_y [m^4]", s.section.iy);
  require_positive("section I_z [m^4]", s.section.iz);
  require_positive("section torsion constant J [m^4]", s.section.j);
  require_positive("member modulus of elasticity [Pa]", s.moe);
  require_positive("member shear modulus [Pa]", s.shear_modulus);
  require_positive("member density [kg/m^3]", s.density);
  require(s.segments >= 1, "member segments", s.segments, ">= 1");
  edem::detail::require_non_negative("member orientation arm [m]", s.arm);
}

/// The frame_rotation nodes (J, A, QA, B, QB) at interior node k of a chain whose segment s
/// runs from nodes[s] to nodes[s + 1] with orientation particle orientation[s]: segment k - 1
/// and segment k, across node k.
inline std::array<index_t, 5> interior_frame_nodes(const std::vector<index_t>& nodes,
                                                   const std::vector<index_t>& orientation,
                                                   std::size_t k) {
  return {nodes[k], nodes[k - 1], orientation[k - 1], nodes[k + 1], orientation[k]};
}
}  // namespace detail3d

/// The orientation arm add_member_3d uses for `s` [m]: s.arm, or 10 polar radii of
/// gyration (the orientation particles then hold 1 % of the mass, docs/members_3d.md
/// section 2).
template <class S>
S member_arm(const member_3d_spec<S>& s) {
  using std::sqrt;
  if (s.arm > S(0)) return s.arm;
  return S(10) * sqrt((s.section.iy + s.section.iz) / s.section.area);
}

/// The share of a segment's mass its orientation particle takes at arm [m]:
/// (I_y + I_z) / (A arm^2), the segment's rotary inertia at the arm's radius. Throws unless
/// it is below 1 (an arm longer than the section's polar radius of gyration).
template <class S>
S arm_mass_fraction(const section_3d<S>& section, S arm) {
  const S f = (section.iy + section.iz) / (section.area * arm * arm);
  edem::detail::require(f < S(1), "member orientation arm [m]", arm,
                        "longer than the section's polar radius of gyration (its particle "
                        "would need more than the segment's mass)");
  return f;
}

/// What a member_3d_spec's spacing means in the paper's terms (docs/members_3d.md section 2):
/// the springs add_member_3d adds, as the kb of K_s = kb E, and the discretisation error
/// of that spacing on a cantilever.
template <class S>
struct member_3d_calibration {
  S segment_length{};  ///< m, L = length / segments
  S kb_y{};            ///< m^3, bending about local y: K = E I_y / L = kb_y E
  S kb_z{};            ///< m^3, bending about local z: K = E I_z / L = kb_z E
  S torsion{};         ///< N m / rad, G J / L
  /// the chain's tip deflection under a tip load over Euler-Bernoulli's, clamped with
  /// clamp_3d: 1 + 1 / (2 n^2), exact for the chain (tests/build/test_member_3d.cpp)
  S cantilever_ratio{};
  S arm{};                ///< m, the orientation arm (member_arm)
  S arm_mass_fraction{};  ///< -, of each segment's mass on its orientation particle
};

template <class S>
member_3d_calibration<S> calibrate(const member_3d_spec<S>& s) {
  detail3d::validate(s);
  const S n = static_cast<S>(s.segments);
  const S length = (s.end - s.start).norm() / n;
  const S arm = member_arm(s);
  const S f = arm_mass_fraction(s.section, arm);
  return {length,
          s.section.iy / length,
          s.section.iz / length,
          s.shear_modulus * s.section.j / length,
          S(1) + S(1) / (S(2) * n * n),
          arm,
          f};
}

template <class Axial, class Torsion, class BendY, class BendZ, class Model>
member_3d add_member_3d(Model& m, const member_3d_spec<typename Model::scalar>& s) {
  using S = typename Model::scalar;
  static_assert(Model::dim == 3, "edem::build::add_member_3d: 3-D models only");
  detail3d::validate(s);
  const int n = s.segments;
  const vec<S, 3> axis = (s.end - s.start).normalized();
  const vec<S, 3> y = (s.up - s.up.dot(axis) * axis).normalized();
  const S length = (s.end - s.start).norm() / static_cast<S>(n);
  const S arm = member_arm(s);
  const S segment_mass = s.density * s.section.area * length;
  const S arm_mass = s.density * (s.section.iy + s.section.iz) * length / (arm * arm);
  edem::detail::require(arm_mass < segment_mass, "member orientation arm [m]", arm,
                        "longer than the section's polar radius of gyration (its particle "
                        "would need more than the segment's mass)");
  const S node_share = (segment_mass - arm_mass) / S(2);  // per segment end
  const S k_axial = s.moe * s.section.area / length;
  // the orientation springs vibrate the light particle as fast as the axis its segment
  const S k_arm = k_axial * arm_mass / segment_mass;

  member_3d out;
  out.segment_length = static_cast<double>(length);
  for (int k = 0; k <= n; ++k) {
    const S mass = (k == 0 || k == n) ? node_share : S(2) * node_share;
    const vec<S, 3> x = s.start + (s.end - s.start) * (static_cast<S>(k) / static_cast<S>(n));
    const index_t reuse = k == 0 ? s.start_node : (k == n ? s.end_node : index_t(-1));
    if (reuse >= 0) {
      edem::detail::require((m.particles().position(reuse) - x).norm() <= S(1e-9) * length,
                            "reused member end particle", reuse, "a particle at the member's end");
      m.add_mass(reuse, mass);
      out.nodes.push_back(reuse);
    } else {
      out.nodes.push_back(m.add_particle(x, mass));
    }
  }
  for (int k = 0; k < n; ++k)
    out.orientation.push_back(m.add_particle(
        m.particles().position(out.nodes[static_cast<std::size_t>(k)]) + arm * y, arm_mass));

  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
    m.template add<Axial>({out.nodes[k], out.nodes[k + 1]}, {k_axial});
    m.template add<Axial>({out.nodes[k], out.orientation[k]}, {k_arm});
    m.template add<Axial>({out.nodes[k + 1], out.orientation[k]}, {k_arm});
  }
  for (std::size_t k = 1; k < static_cast<std::size_t>(n); ++k) {
    const auto j = detail3d::interior_frame_nodes(out.nodes, out.orientation, k);
    m.template add<Torsion>(j, {s.shear_modulus * s.section.j / length});
    m.template add<BendY>(j, {s.moe * s.section.iy / length});
    m.template add<BendZ>(j, {s.moe * s.section.iz / length});
  }
  return out;
}

/// The frame_rotation nodes (J, A, QA, B, QB) across the node two members share: member a
/// at its end `a_end` (true: last node) and member b at `b_end`.
inline std::array<index_t, 5> joint_nodes_3d(const member_3d& a, bool a_end, const member_3d& b,
                                             bool b_end) {
  const index_t ja = a_end ? a.last() : a.first();
  const index_t jb = b_end ? b.last() : b.first();
  edem::detail::require(ja == jb, "rigid joint: member b's end node", jb,
                        "the node " + std::to_string(ja) +
                            " of member a (build b with start_node "
                            "or end_node)");
  const std::size_t na = a.nodes.size(), nb = b.nodes.size();
  return {ja, a_end ? a.nodes[na - 2] : a.nodes[1],
          a_end ? a.orientation.back() : a.orientation.front(),
          b_end ? b.nodes[nb - 2] : b.nodes[1],
          b_end ? b.orientation.back() : b.orientation.front()};
}

/// A rigid corner between members a and b at the node they share: torsion and bending
/// springs between their end segments, each with the stiffness of the two half segments
/// in series, 1 / (L_a / (2 EI_a) + L_b / (2 EI_b)) per axis of frame a (taking b's section
/// about the same-numbered axis of its own frame: exact for collinear members, an
/// approximation at an angle, docs/members_3d.md section 3).
template <class Torsion, class BendY, class BendZ, class Model>
void add_rigid_joint_3d(Model& m, const member_3d& a, bool a_end,
                        const member_3d_spec<typename Model::scalar>& sa, const member_3d& b,
                        bool b_end, const member_3d_spec<typename Model::scalar>& sb) {
  using S = typename Model::scalar;
  const auto j = joint_nodes_3d(a, a_end, b, b_end);
  const S la = static_cast<S>(a.segment_length), lb = static_cast<S>(b.segment_length);
  const auto series = [&](S ka, S kb) { return S(1) / (la / (S(2) * ka) + lb / (S(2) * kb)); };
  m.template add<Torsion>(
      j, {series(sa.shear_modulus * sa.section.j, sb.shear_modulus * sb.section.j)});
  m.template add<BendY>(j, {series(sa.moe * sa.section.iy, sb.moe * sb.section.iy)});
  m.template add<BendZ>(j, {series(sa.moe * sa.section.iz, sb.moe * sb.section.iz)});
}

/// Clamps member a at its start (or end): the end node and a fixed copy of the end segment
/// continued outwards (a ghost segment: two fixed particles), with torsion and bending
/// springs 2 G J / L, 2 E I / L between the ghost and the member's end segment (the half
/// segment between the clamp and that segment's middle). Returns the ghost particles.
template <class Torsion, class BendY, class BendZ, class Model>
std::array<index_t, 2> clamp_3d(Model& m, const member_3d& a, bool at_end,
                                const member_3d_spec<typename Model::scalar>& s) {
  using S = typename Model::scalar;
  const std::size_t n = a.nodes.size();
  const index_t j = at_end ? a.last() : a.first();
  const index_t next = at_end ? a.nodes[n - 2] : a.nodes[1];
  const index_t q = at_end ? a.orientation.back() : a.orientation.front();
  const auto& p = m.particles();
  const vec<S, 3> x_j = p.position(j);
  const vec<S, 3> out = x_j - (p.position(next) - x_j);                 // ghost node beyond the end
  const vec<S, 3> arm = p.position(q) - p.position(at_end ? next : j);  // keep the arm
  const index_t g = m.add_particle(out, S(1));
  const index_t gq = m.add_particle(out + arm, S(1));
  m.fix(g);
  m.fix(gq);
  m.fix(j);
  const S length = static_cast<S>(a.segment_length);
  const std::array<index_t, 5> nodes = {j, g, gq, next, q};
  m.template add<Torsion>(nodes, {S(2) * s.shear_modulus * s.section.j / length});
  m.template add<BendY>(nodes, {S(2) * s.moe * s.section.iy / length});
  m.template add<BendZ>(nodes, {S(2) * s.moe * s.section.iz / length});
  return {g, gq};
}

}  // namespace edem::build
