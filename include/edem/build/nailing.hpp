// SPDX-License-Identifier: MIT
#pragma once
/// Nailing builder: nail springs between panel particles and frame particles, docs/method.md
/// sections 1 and 3.6: each nail is one nonlinear spring joining a panel particle to a frame
/// particle at the nail's position, the two particles coincident before loading.
///
///     using nail = edem::spring<edem::slip, edem::trilinear>;
///     auto at = edem::build::perimeter_nail_positions<double>({0.05, 0.05}, {0.85, 2.45}, 0.150);
///     // members: s.through = edem::build::points_on_segment(s.start, s.end, at);
///     // panel:   p.through = at;           so both have a particle at every nail point
///     auto nails = edem::build::add_nails<nail>(model, at, edem::paper::cn50<double>(),
///                                               sheet, column_left, column_right, sill, beam);
///
/// **Design: particles are placed at build time, not split in later.** Each nail joins two
/// distinct particles that start coincident: a panel node and a frame node at the nail
/// point. Both builders take the nail positions as `through` points (the frame member puts a
/// chain particle there, the panel puts grid lines through them), so after building, every
/// nail point has exactly one particle of each. add_nails() then only looks them up and adds
/// the spring; it adds no particles, and throws (naming the point and the nearest particle)
/// if either side has none. Why not split a member's segment when a nail lands inside it:
/// that would remove a normal spring and re-derive its neighbours' rotational springs, which
/// the model (tombstoned, index-stable stores) deliberately does not support; and a panel
/// node added inside a cell would need its own springs to the cell, changing the lattice's
/// shear stiffness (see panel.hpp). Placing the particles up front keeps every member and
/// the lattice exactly as their builders derived them.
///
/// **Which frame member.** At a corner several members may have a particle at the nail point
/// (a column's end and the sill's node under it). The nail goes into the first member, in the
/// order the members are passed, that has one: pass them in priority order.
///
/// The nail law is the spring type's law (`NailSpring` = spring<slip, Law>): edem::linear
/// with the CN50 initial stiffness P1/D1 for linear studies, edem::trilinear with
/// edem::paper::cn50() for the paper's nonlinear nails. Slip kinematics: s0 = 0 for the
/// coincident particles, so the law sees the slip magnitude from the first step on.
///
/// **3-D models.** The positions are plane points: add_panel and add_frame_member_3d with a
/// placement_3d (build/placement.hpp) return handles in plane coordinates, so the same call
/// nails a panel in any plane of a 3-D model (slip works in 3-D: the nail resists slip in
/// every direction, out of the plane too).

#include "../detail/require.hpp"
#include "../math/vector.hpp"
#include "frame_member.hpp"
#include "panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace edem::build {

/// One nail: the two particles it joins and its spring.
template <class S>
struct nail {
  index_t panel_node;  ///< particle of the panel lattice
  index_t frame_node;  ///< particle of a frame member
  std::size_t member;  ///< which of the members passed to add_nails (0-based)
  std::size_t spring;  ///< index in the nail spring store
  vec<S, 2> position;  ///< m, nail point
};

/// Nail points along the segment from a to b, both ends included, at equal spacing no
/// larger than `max_spacing` [m] (the usual specification "a nail every 150 mm" is a
/// largest spacing: a 2.4 m edge gets 17 nails, 150 mm apart; a 2.5 m edge 18 nails,
/// 147.06 mm apart).
template <class S>
std::vector<vec<S, 2>> nail_positions_along(const vec<S, 2>& a, const vec<S, 2>& b, S max_spacing) {
  using edem::detail::require;
  edem::detail::require_positive("nail spacing [m]", max_spacing);
  require(edem::detail::is_finite(a) && edem::detail::is_finite(b), "nail line end [m]",
          edem::detail::is_finite(a) ? b : a, "finite coordinates");
  const S len = (b - a).norm();
  require(len > S(0), "nail line length [m]", len, "a length > 0 (a and b must differ)");
  using std::ceil;
  const S q = len / max_spacing;
  const auto n = std::max<long>(1, static_cast<long>(ceil(q - S(1e-9) * q)));
  std::vector<vec<S, 2>> out;
  for (long k = 0; k <= n; ++k)
    out.push_back(a + (b - a) * (static_cast<S>(k) / static_cast<S>(n)));
  out.back() = b;
  return out;
}

/// Nail points around the rectangle with corners lo (lower left) and hi (upper right), at
/// each corner and along each side at equal spacing <= max_spacing [m]; corners once.
/// Order: bottom (left to right), right (upwards), top (right to left), left (downwards).
template <class S>
std::vector<vec<S, 2>> perimeter_nail_positions(const vec<S, 2>& lo, const vec<S, 2>& hi,
                                                S max_spacing) {
  edem::detail::require(hi[0] > lo[0] && hi[1] > lo[1], "nail rectangle upper corner [m]", hi,
                        "above and right of the lower corner " + edem::detail::show(lo));
  const vec<S, 2> c[4] = {lo, {hi[0], lo[1]}, hi, {lo[0], hi[1]}};
  std::vector<vec<S, 2>> out;
  for (int side = 0; side < 4; ++side) {
    auto pts = nail_positions_along<S>(c[side], c[(side + 1) % 4], max_spacing);
    out.insert(out.end(), pts.begin(), pts.end() - 1);  // the next side starts at its end
  }
  return out;
}

/// Adds one nail spring (type `NailSpring`, with law parameters `law`) at every position:
/// between the panel's node there and the first of `members` (in order) with a node there.
/// Throws std::invalid_argument, naming the position, when a side has no particle there or
/// a position repeats; then nothing is added. Returns the nails in the order of `positions`.
template <class NailSpring, class Model>
std::vector<nail<typename Model::scalar>> add_nails(
    Model& m, const std::vector<vec<typename Model::scalar, 2>>& positions,
    const typename Model::template store_type<NailSpring>::params_type& law,
    const panel<typename Model::scalar>& sheet,
    const std::vector<const frame_member<typename Model::scalar>*>& members) {
  using S = typename Model::scalar;
  // positions are plane points: the handles (panel, frame_member) keep plane coordinates in
  // 3-D as well (add_panel and add_frame_member_3d with a placement_3d)
  static_assert(Model::template store_type<NailSpring>::arity == 2,
                "edem::build::add_nails: a nail spring joins two particles");
  using edem::detail::require;
  using edem::detail::show;
  const S tol = S(1e-6);
  require(!members.empty(), "nailing frame member count", members.size(), "at least one");
  for (std::size_t k = 0; k < members.size(); ++k)
    require(members[k] != nullptr, "nailing frame member (null pointer) at index", k,
            "a frame member");

  std::vector<nail<S>> out;
  out.reserve(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const vec<S, 2>& p = positions[k];
    require(edem::detail::is_finite(p), "nail position [m]", p, "finite coordinates");
    for (std::size_t q = 0; q < k; ++q)
      require((positions[q] - p).norm() > tol, "nail position [m]", p,
              "a point not already nailed (it repeats position " + std::to_string(q) + ")");

    const index_t pn = sheet.node_at(p, tol);
    if (pn == no_node) {
      // the nearest panel node, for the message
      S best = std::numeric_limits<S>::infinity();
      vec<S, 2> at = vec<S, 2>::Zero();
      for (int j = 0; j <= sheet.ny(); ++j)
        for (int i = 0; i <= sheet.nx(); ++i) {
          const S d = (sheet.node_position(i, j) - p).norm();
          if (d < best) {
            best = d;
            at = sheet.node_position(i, j);
          }
        }
      require(false, "nail position [m]", p,
              "a panel lattice node (the nearest is " + show(at) + ", " + show(best) +
                  " m away): build the panel with the nail positions as `through` points");
    }

    index_t fn = no_node;
    std::size_t which = 0;
    S best = std::numeric_limits<S>::infinity();
    vec<S, 2> nearest = vec<S, 2>::Zero();
    for (std::size_t w = 0; w < members.size() && fn == no_node; ++w) {
      const frame_member<S>& mem = *members[w];
      fn = mem.node_at(p, tol);
      which = w;
      for (const S s : mem.stations) {
        const vec<S, 2> q = mem.start + s * mem.axis;
        if ((q - p).norm() < best) {
          best = (q - p).norm();
          nearest = q;
        }
      }
    }
    require(fn != no_node, "nail position [m]", p,
            "a particle of one of the " + std::to_string(members.size()) +
                " frame members (the nearest is " + show(nearest) + ", " + show(best) +
                " m away): build the members with the nail positions as `through` points");

    // the two particles must coincide in the model too (in 3-D: panel and members built in
    // the same placement), or the nail would tie two distant particles together
    const S apart = (m.particles().position(pn) - m.particles().position(fn)).norm();
    require(apart <= tol, "nail position [m]", p,
            "a point where the panel node and the frame node coincide (they are " + show(apart) +
                " m apart in the model: build the panel and the members in the same placement)");
    out.push_back({pn, fn, which, 0, p});
  }
  // all positions resolved: only now touch the model, so a bad position adds nothing
  Model::template store_type<NailSpring>::law::validate(law);
  for (auto& n : out) n.spring = m.template add<NailSpring>({n.panel_node, n.frame_node}, law);
  return out;
}

/// The same with the members as arguments: add_nails<nail>(m, at, law, sheet, column, sill).
template <class NailSpring, class Model, class... Members>
requires(sizeof...(Members) > 0 &&
         (std::is_base_of_v<frame_member<typename Model::scalar>, Members> && ...))
    std::vector<nail<typename Model::scalar>> add_nails(
        Model& m, const std::vector<vec<typename Model::scalar, 2>>& positions,
        const typename Model::template store_type<NailSpring>::params_type& law,
        const panel<typename Model::scalar>& sheet, const Members&... members) {
  return add_nails<NailSpring>(
      m, positions, law, sheet,
      std::vector<const frame_member<typename Model::scalar>*>{&members...});
}

}  // namespace edem::build
