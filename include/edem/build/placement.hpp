// SPDX-License-Identifier: MIT
#pragma once
/// Where a planar part goes in a 3-D model: an origin and two orthonormal in-plane axes u, v.
/// The planar builders (panels, frame members) work in the part's own plane coordinates
/// (x along u, y along v); in a 3-D model a plane point p lands at origin + p_x u + p_y v.
///
///     edem::build::placement_3d<double> wall;          // the x-y plane through the origin
///     edem::build::placement_3d<double> side{{0, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // the y-z plane
///
/// The handles the builders return (panel, frame_member) keep plane coordinates, so nailing
/// and joints are found by the same plane points in 2-D and 3-D. Errors are
/// std::invalid_argument naming the value and what was expected.

#include "../detail/require.hpp"
#include "../math/vector.hpp"

#include <cmath>

namespace edem::build {

template <class S>
struct placement_3d {
  vec<S, 3> origin = vec<S, 3>::Zero();  ///< m, where the plane point (0, 0) goes
  vec<S, 3> u = vec<S, 3>::UnitX();      ///< the plane's x axis (unit)
  vec<S, 3> v = vec<S, 3>::UnitY();      ///< the plane's y axis (unit, normal to u)

  /// m, the 3-D position of plane point p.
  [[nodiscard]] vec<S, 3> at(const vec<S, 2>& p) const { return origin + p[0] * u + p[1] * v; }
  /// The 3-D direction of plane direction d.
  [[nodiscard]] vec<S, 3> direction(const vec<S, 2>& d) const { return d[0] * u + d[1] * v; }
  /// The plane's unit normal u x v.
  [[nodiscard]] vec<S, 3> normal() const { return u.cross(v); }

  /// Throws unless origin is finite and u, v are orthonormal (to 1e-9).
  void validate() const {
    using edem::detail::require;
    using std::abs;
    require(edem::detail::is_finite(origin), "placement origin [m]", origin, "finite coordinates");
    require(edem::detail::is_finite(u) && abs(u.norm() - S(1)) <= S(1e-9), "placement axis u", u,
            "a unit vector");
    require(edem::detail::is_finite(v) && abs(v.norm() - S(1)) <= S(1e-9), "placement axis v", v,
            "a unit vector");
    require(abs(u.dot(v)) <= S(1e-9), "placement axes u . v", u.dot(v),
            "0 (u and v orthogonal)");
  }
};

}  // namespace edem::build
