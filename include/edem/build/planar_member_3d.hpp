// SPDX-License-Identifier: MIT
#pragma once
/// A frame member of a planar structure (a wall's column, sill or beam) built in a 3-D
/// model: the planar chain of build/frame_member.hpp, the same stations, masses and springs
/// in its plane, with the orientation particles and frame_rotation springs of a 3-D member
/// (build/member_3d.hpp, docs/members_3d.md) so it also bends out of the plane and twists.
///
///     auto column = edem::build::add_frame_member_3d<rod, twist, bend_y, bend_z>(
///         model, spec, where, 0.6e9);   // spec: frame_member_spec in plane coordinates
///
/// **The same member in its plane.** Stations come from frame_member_spec exactly as in 2-D
/// (the ends, the `through` points, equal segments no longer than `spacing`), the normal
/// springs are MOE A / L0 and the in-plane bending springs (frame_rotation<2>, about the
/// plane's normal) are Ks = 2 E I / (L1 + L2) or kb MOE: the planar chain's rotational
/// springs. The section's local y is in the plane across the member (its depth h), local z
/// the plane's normal (its width b): I_z = b h^3 / 12 is the planar I, I_y = h b^3 / 12
/// resists bending out of the plane, J is Saint-Venant's (rectangle_section_3d).
///
/// **Orientation particles.** Each segment carries one, offset from its first node by `arm`
/// across the member in the plane (default: member_arm's 10 polar radii of gyration), with
/// the fraction f = (I_y + I_z) / (A arm^2) of the segment's mass (1 % at the default arm);
/// the chain's nodes keep 1 - f of their tributary masses, so the member's mass is rho A
/// length as in 2-D. Arm springs and the torsion and out-of-plane springs as in
/// add_member_3d, with 2 G J / (L1 + L2) and 2 E I_y / (L1 + L2) at interior nodes.
///
/// **Planar motion stays planar.** With the particles and arms in the plane, every force
/// of a motion in the plane lies in the plane (the out-of-plane angles are zero: exactly in
/// a coordinate plane, to rounding in any other),
/// so such a member moves as the planar one with 1 % of its mass moved onto the arms. A
/// member whose end nodes are only pinned (no rotational spring to the next member) keeps
/// one free mode, the rigid rotation of its arms about its own axis; fix the arms (or add
/// a torsion spring) where that matters. Errors are std::invalid_argument naming the value
/// and what was expected.

#include "../detail/require.hpp"
#include "../kinematics/frame_rotation.hpp"
#include "frame_member.hpp"
#include "member_3d.hpp"
#include "placement.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace edem::build {

/// What add_frame_member_3d built: the planar handle (plane coordinates; rotational_springs
/// and ks are the in-plane bending springs) and the 3-D parts.
template <class S>
struct planar_member_3d : frame_member<S> {
  std::vector<index_t> orientation;           ///< per segment, its orientation particle
  std::vector<std::size_t> torsion_springs;   ///< at interior nodes, in the Torsion store
  std::vector<std::size_t> out_of_plane_springs;  ///< at interior nodes, in the BendY store
  section_3d<S> section_3d_props{};           ///< m^2, m^4: local y in the plane, z normal
  S shear_modulus{};                          ///< Pa
  S arm{};                                    ///< m
};

/// Builds spec's member in the plane `where` of the 3-D model m (spring types: Normal for
/// axes and arms, Torsion / BendY / BendZ = frame_rotation<0 / 1 / 2> springs whose params
/// are built from one stiffness). shear_modulus [Pa] for torsion; arm [m], 0: the default.
template <class Normal, class Torsion, class BendY, class BendZ, class Model>
planar_member_3d<typename Model::scalar> add_frame_member_3d(
    Model& m, const frame_member_spec<typename Model::scalar>& spec,
    const placement_3d<typename Model::scalar>& where, typename Model::scalar shear_modulus,
    typename Model::scalar arm = typename Model::scalar(0)) {
  using S = typename Model::scalar;
  static_assert(Model::dim == 3, "edem::build::add_frame_member_3d: 3-D models only");
  where.validate();
  edem::detail::require_positive("frame member shear modulus [Pa]", shear_modulus);
  edem::detail::require_non_negative("frame member orientation arm [m]", arm);
  const section_3d<S> sec = rectangle_section_3d(spec.depth, spec.width);
  member_3d_spec<S> arm_of;
  arm_of.section = sec;
  arm_of.arm = arm;
  const S r = member_arm(arm_of);
  const S f = arm_mass_fraction(sec, r);

  planar_member_3d<S> out;
  static_cast<frame_member<S>&>(out) = detail::frame_member_chain<Normal>(
      m, spec, [&where](const vec<S, 2>& p) { return where.at(p); }, S(1) - f);
  out.section_3d_props = sec;
  out.shear_modulus = shear_modulus;
  out.arm = r;
  const vec<S, 2> across(-out.axis[1], out.axis[0]);
  const vec<S, 3> offset = r * where.direction(across);
  const S rho_A = spec.density * sec.area;
  const std::size_t n = out.nodes.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const S length = out.stations[k + 1] - out.stations[k];
    out.orientation.push_back(
        m.add_particle(m.particles().position(out.nodes[k]) + offset, f * rho_A * length));
    const S k_arm = out.kn[k] * f;  // the arm vibrates about as fast as its segment's axis
    m.template add<Normal>({out.nodes[k], out.orientation[k]}, {k_arm});
    m.template add<Normal>({out.nodes[k + 1], out.orientation[k]}, {k_arm});
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const S arms = (out.stations[k] - out.stations[k - 1]) + (out.stations[k + 1] - out.stations[k]);
    const auto j = detail3d::interior_frame_nodes(out.nodes, out.orientation, k);
    out.torsion_springs.push_back(
        m.template add<Torsion>(j, {S(2) * shear_modulus * sec.j / arms}));
    out.out_of_plane_springs.push_back(
        m.template add<BendY>(j, {S(2) * spec.moe * sec.iy / arms}));
    const S ks = detail::frame_member_ks(out, spec, k);
    out.ks.push_back(ks);
    out.rotational_springs.push_back(m.template add<BendZ>(j, {ks}));
  }
  return out;
}

}  // namespace edem::build
