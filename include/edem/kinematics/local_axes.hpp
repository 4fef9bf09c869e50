// SPDX-License-Identifier: MIT
#pragma once
/// Local-axes components of a 2-node joint (docs/method.md section 3.8; docs/architecture.md
/// section 1): a frame joint's deformation split into a component along the member and one
/// across it, each component a kinematics of its own that any law can drive.
///
/// A frame joint (column to sill/beam) joins node i (e.g. the sill) and node j (the column
/// end), usually coincident or at a small offset s0 = x_j - x_i. Its relative displacement
/// s = (x_j - x_i) - s0 is split along fixed unit directions of the joint:
///
///     axial_component : d = n . s  with n = the member axis     (elongation, tension > 0)
///     shear_component : d = t . s  with t = perp(n) in 2-D      (sliding across the member)
///
/// Gradient dd/dx_j = n (or t), dd/dx_i = -n: the force on j is -P n, on i +P n, so each
/// component is an exact potential force E(d(x)) with zero net force. Each component is its
/// own spring type with its own law (e.g. spring<axial_component, pentalinear> and
/// spring<shear_component, linear>), so the scalar spring store needs no change; the two
/// springs of one joint are added and linked by laws/frame_joint.hpp.
///
/// Why not d = |s| as for nails: a frame joint is strongly anisotropic (a hold-down resists
/// tension, the wood end-bears in compression, the shear key or nails resist sliding).
///
/// **Fixed directions**: n and t are taken once (from the member axis at construction) and do
/// not rotate with the members. That is exact for the paper's tests (small joint rotations)
/// and an O(theta) error in the split between axial and shear when the joint rotates by
/// theta; a co-rotational variant (direction from the member's current axis via a third node)
/// would add the dn/dx terms to the gradient and is not provided.
///
/// **Dimensions**: axial_component works in 2-D and 3-D. shear_component measures along one
/// direction t: in 2-D t = perp(n) is implied; in 3-D the joint has two shear directions,
/// so give each its own shear_component spring with an explicit t orthogonal to n
/// (local_axes::shear(axis, t)). reference_from() (directions from the node positions)
/// needs distinct nodes and, for shear_component, D == 2.

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "detail/gradient_stiffness.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace edem {

namespace detail {

enum class joint_component { axial, shear };

template <joint_component C>
struct projected_component {
  static constexpr int arity = 2;
  static constexpr const char* name =
      C == joint_component::axial ? "axial_component" : "shear_component";
  // whole labels as literals: building them with std::string + trips a false
  // -Warray-bounds of GCC 12 at -O2
  static constexpr const char* direction_label =
      C == joint_component::axial ? "axial_component direction" : "shear_component direction";
  static constexpr const char* offset_label = C == joint_component::axial
                                                  ? "axial_component offset s0 [m]"
                                                  : "shear_component offset s0 [m]";

  template <class S, int D>
  struct reference {
    vec<S, D> direction;  ///< -, unit vector the component is measured along (fixed)
    vec<S, D> offset;     ///< m, s0 = initial x_j - x_i (zero for coincident nodes)
  };

  /// Directions from the nodes' positions: the member axis is taken as x_j - x_i (which must
  /// not vanish); for coincident nodes use local_axes::axial / local_axes::shear instead.
  template <class S, int D>
  static reference<S, D> reference_from(const std::array<vec<S, D>, 2>& x) {
    const vec<S, D> delta = x[1] - x[0];
    const S length = delta.norm();
    require(is_finite(length) && length > S(0),
            C == joint_component::axial ? "axial_component node distance [m]"
                                        : "shear_component node distance [m]",
            length,
            "> 0 to take the member axis from the nodes; for coincident nodes give the axis "
            "with edem::local_axes::axial(axis) / shear(axis)");
    const vec<S, D> n = delta / length;
    if constexpr (C == joint_component::axial) {
      return {n, delta};
    } else {
      static_assert(D == 2,
                    "edem::shear_component: in 3-D give the shear direction explicitly with "
                    "edem::local_axes::shear(axis, shear_direction)");
      return {perp<S>(n), delta};
    }
  }

  template <class S, int D>
  static void validate(const reference<S, D>& ref) {
    using std::abs;
    require(is_finite(ref.direction) &&
                abs(ref.direction.squaredNorm() - S(1)) < S(64) * std::numeric_limits<S>::epsilon(),
            direction_label, ref.direction, "a unit vector");
    require(is_finite(ref.offset), offset_label, ref.offset, "finite components");
  }

  template <class S, int D>
  static measurement<S, D, 2> measure(const reference<S, D>& ref,
                                      const std::array<vec<S, D>, 2>& x) {
    const vec<S, D> s = x[1] - x[0] - ref.offset;
    return {ref.direction.dot(s), {-ref.direction, ref.direction}};
  }

  /// k g g^T with g = (-n, n), i.e. k [n n^T, -n n^T; -n n^T, n n^T]: exact for all
  /// positions (d is linear in x).
  template <class S, int D>
  static Eigen::Matrix<S, 2 * D, 2 * D> stiffness_matrix(const reference<S, D>& ref,
                                                         const std::array<vec<S, D>, 2>&, S k) {
    return gradient_stiffness<S, D>(std::array<vec<S, D>, 2>{-ref.direction, ref.direction}, k);
  }
};

template <class S, int D>
vec<S, D> unit_axis(const vec<S, D>& axis, const char* what) {
  const S length = axis.norm();
  require(is_finite(axis) && length > S(0), what, axis, "a finite, non-zero vector");
  return axis / length;
}

}  // namespace detail

/// Component of the relative displacement along the member axis (tension positive).
using axial_component = detail::projected_component<detail::joint_component::axial>;
/// Component of the relative displacement across the member axis.
using shear_component = detail::projected_component<detail::joint_component::shear>;

/// References of the two components from a member axis (need not be unit length) and the
/// initial offset s0 = x_j - x_i [m].
struct local_axes {
  template <class S, int D>
  static axial_component::reference<S, D> axial(const vec<S, D>& axis,
                                                const vec<S, D>& offset = vec<S, D>::Zero()) {
    return {detail::unit_axis<S, D>(axis, "local_axes member axis"), offset};
  }

  /// 2-D: the shear direction is perp(axis) = axis rotated by +90 degrees.
  template <class S>
  static shear_component::reference<S, 2> shear(const vec<S, 2>& axis,
                                                const vec<S, 2>& offset = vec<S, 2>::Zero()) {
    return {detail::perp<S>(detail::unit_axis<S, 2>(axis, "local_axes member axis")), offset};
  }

  /// Any dimension: an explicit shear direction, which must be orthogonal to the axis.
  template <class S, int D>
  static shear_component::reference<S, D> shear(const vec<S, D>& axis,
                                                const vec<S, D>& shear_direction,
                                                const vec<S, D>& offset) {
    using std::abs;
    const vec<S, D> n = detail::unit_axis<S, D>(axis, "local_axes member axis");
    const vec<S, D> t = detail::unit_axis<S, D>(shear_direction, "local_axes shear direction");
    detail::require(abs(n.dot(t)) < S(64) * std::numeric_limits<S>::epsilon(),
                    "local_axes shear direction . axis", n.dot(t),
                    "0 (the shear direction must be orthogonal to the member axis)");
    return {t, offset};
  }
};

}  // namespace edem
