// SPDX-License-Identifier: MIT
#pragma once
/// Plate springs for a panel lattice in a 3-D model: bending out of the panel's plane along
/// its rows and columns, and twist, so a membrane panel (add_panel with a placement_3d) is
/// stable out of its plane (docs/members_3d.md section 5).
///
///     using bend = edem::spring<edem::member_bending_y, edem::linear>;
///     using twist = edem::spring<edem::member_torsion, edem::linear>;
///     auto sheet = edem::build::add_panel<normal>(model, spec, where);
///     auto plate = edem::build::add_plate_springs<bend, twist>(model, sheet, {});
///
/// **Which springs.** The lattice's grid lines are treated as 3-D members whose section
/// frames come from the neighbouring grid line (kinematics/frame_rotation.hpp: nodes J, A,
/// QA, B, QB). At every interior node (i, j) of a row, J = (i, j), A = (i-1, j), B = (i+1, j),
/// and the arms QA = (i-1, j'), QB = (i+1, j') on the neighbouring row j' (j + 1, or j - 1 on
/// the top row): local y lies in the plane across the row, local z is the plane's normal.
/// - `Bend` (frame_rotation<1>, about local y) is the row's out-of-plane bending, stiffness
///   D_x b / l with D_x = E_x t^3 / 12, l = (x_{i+1} - x_{i-1}) / 2 the node's tributary length
///   and b its tributary width across the rows (half cells at the edges);
/// - `Twist` (frame_rotation<0>, about the row) measures the change of the cross slope between
///   x_{i-1} and x_{i+1}, 2 l w_xy under a uniform twist w_xy; the Kirchhoff plate's twist
///   energy (G t^3 / 6) w_xy^2 per unit area over the node's l b gives G t^3 b / (12 l);
/// - the columns carry the same bending springs with D_y, l and b along y (no twist: the
///   rows carry it all).
/// Poisson coupling of the curvatures (the plate's D nu w_xx w_yy) is left out; so are the
/// half cells at the rows' ends in twist (the end nodes carry no spring), an O(cell / width)
/// softening in twist. These springs make the panel stable and stiff out of its plane; they
/// are not a validated plate element.
///
/// **In the plane they do nothing.** A panel deformed only in its plane keeps every frame's
/// local z along the normal, so both angles are zero (exactly in a coordinate plane, to
/// rounding in any other) and the springs add no force:
/// the in-plane response is the membrane's alone (the 3-D shear wall test checks this
/// against the 2-D wall).
///
/// **Moduli.** E_x, E_y [Pa] default (0) to the lattice's own in-plane uniaxial moduli
/// (panel.hpp lattice_membrane), so no constant beyond the panel's G enters; pass plywood's
/// bending moduli for out-of-plane studies. The twist uses the panel's G. Errors are
/// std::invalid_argument naming the value and what was expected.

#include "../detail/require.hpp"
#include "../kinematics/frame_rotation.hpp"
#include "../math/vector.hpp"
#include "panel.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace edem::build {

template <class S>
struct plate_spec {
  S modulus_x = S(0);  ///< Pa, E for bending along the rows (x); 0: the lattice's own
  S modulus_y = S(0);  ///< Pa, E for bending along the columns (y); 0: the lattice's own
};

/// What add_plate_springs added: indices in the Bend and Twist stores.
struct plate {
  std::vector<std::size_t> row_bending;
  std::vector<std::size_t> column_bending;
  std::vector<std::size_t> twist;
};

/// Adds the plate springs of `sheet` (built by add_panel into the 3-D model m).
template <class Bend, class Twist, class Model>
plate add_plate_springs(Model& m, const panel<typename Model::scalar>& sheet,
                        const plate_spec<typename Model::scalar>& spec) {
  using S = typename Model::scalar;
  static_assert(Model::dim == 3, "edem::build::add_plate_springs: 3-D models only");
  using edem::detail::require;
  edem::detail::require_non_negative("plate modulus_x [Pa]", spec.modulus_x);
  edem::detail::require_non_negative("plate modulus_y [Pa]", spec.modulus_y);
  const int nx = sheet.nx(), ny = sheet.ny();
  require(nx >= 2 && ny >= 2, nx < 2 ? "plate: panel cells along x" : "plate: panel cells along y",
          nx < 2 ? nx : ny,
          "at least 2 cells along each side (got " + std::to_string(nx) + " x " +
              std::to_string(ny) + ")");
  const S t = sheet.thickness;
  const S t3 = t * t * t;
  // the lattice's own uniaxial moduli (averaged over the cells by area: the cells of a
  // panel may differ)
  S ex = spec.modulus_x, ey = spec.modulus_y;
  if (ex == S(0) || ey == S(0)) {
    S sx = S(0), sy = S(0), area = S(0);
    for (const auto& c : sheet.cells) {
      const auto mem = lattice_membrane_of(c);
      sx += mem.ex_t() / t * c.a * c.b;
      sy += mem.ey_t() / t * c.a * c.b;
      area += c.a * c.b;
    }
    if (ex == S(0)) ex = sx / area;
    if (ey == S(0)) ey = sy / area;
  }
  const S g = sheet.shear_modulus;
  const auto at = [](const std::vector<S>& v, int k) { return v[static_cast<std::size_t>(k)]; };

  plate out;
  for (int j = 0; j <= ny; ++j) {
    const int jn = j < ny ? j + 1 : j - 1;
    const S b = sheet.tributary_y(j);
    for (int i = 1; i < nx; ++i) {
      const S l = (at(sheet.xs, i + 1) - at(sheet.xs, i - 1)) / S(2);
      const std::array<index_t, 5> nodes = {sheet.node(i, j), sheet.node(i - 1, j),
                                            sheet.node(i - 1, jn), sheet.node(i + 1, j),
                                            sheet.node(i + 1, jn)};
      out.row_bending.push_back(m.template add<Bend>(nodes, {ex * t3 / S(12) * b / l}));
      out.twist.push_back(m.template add<Twist>(nodes, {g * t3 * b / (S(12) * l)}));
    }
  }
  for (int i = 0; i <= nx; ++i) {
    const int in = i < nx ? i + 1 : i - 1;
    const S a = sheet.tributary_x(i);
    for (int j = 1; j < ny; ++j) {
      const S l = (at(sheet.ys, j + 1) - at(sheet.ys, j - 1)) / S(2);
      const std::array<index_t, 5> nodes = {sheet.node(i, j), sheet.node(i, j - 1),
                                            sheet.node(in, j - 1), sheet.node(i, j + 1),
                                            sheet.node(in, j + 1)};
      out.column_bending.push_back(m.template add<Bend>(nodes, {ey * t3 / S(12) * a / l}));
    }
  }
  return out;
}

}  // namespace edem::build
