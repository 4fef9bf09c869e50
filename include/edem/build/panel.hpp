// SPDX-License-Identifier: MIT
#pragma once
/// Panel (plywood sheathing) builder: a lattice of particles joined horizontally,
/// vertically and along both diagonals of every cell by normal springs, docs/method.md section 1.
///
///     edem::build::panel_spec<double> p;
///     p.origin = {0.0, 0.0}; p.width = 0.9; p.height = 2.5;    // m
///     p.thickness = 0.0089; p.shear_modulus = 0.5e9;            // m, Pa
///     p.density = 550.0; p.cell = 0.05;                          // kg/m^3, m
///     p.through = nail_positions;                                // nodes wanted here (m)
///     auto sheet = edem::build::add_panel<normal>(model, p);
///
/// **Grid.** Grid lines run through the rectangle's sides and through the x and y of every
/// `through` point (nail positions: a nail is a spring between a panel node and a frame node
/// at the same point, so the panel needs a node there). Each interval between consecutive
/// such lines is cut into the fewest equal cells no longer than `cell`. So the sides need
/// not be multiples of `cell`: a 0.9 m side with cell 0.04 m gets 23 cells of 39.13 mm
/// (the actual sizes are in the result). Cells may be rectangular, a x b.
///
/// **Stiffness of one cell (derivation).** Homogeneous small strain eps (eps_xy = gamma/2):
/// a spring along unit n of length L elongates by d = L n.eps.n and stores k d^2 / 2. An
/// infinite lattice of a x b cells (c^2 = a^2 + b^2) owns per cell one horizontal spring kx
/// (each is shared by two cells), one vertical ky and two diagonals kd with
/// n = (a, +-b)/c, n.eps.n = (a^2 eps_xx + b^2 eps_yy +- a b gamma)/c^2. Summing,
///
///     a b W = kx a^2 eps_xx^2/2 + ky b^2 eps_yy^2/2
///           + (kd/c^2) [ (a^2 eps_xx + b^2 eps_yy)^2 + a^2 b^2 gamma^2 ]
///
/// and comparing with the plane-stress energy per unit area
/// W = t (C11 eps_xx^2/2 + C22 eps_yy^2/2 + C12 eps_xx eps_yy + G gamma^2/2):
///
///     G t   = 2 kd a b / c^2                 (square cell: G t = kd, docs/method.md 3.5)
///     C12 t = 2 kd a b / c^2   = G t         (Cauchy relation of central-force lattices)
///     C11 t = kx a/b + 2 kd a^3/(b c^2)      (square: kx + kd)
///     C22 t = ky b/a + 2 kd b^3/(a c^2)      (square: ky + kd)
///
/// Pure shear (eps_xx = eps_yy = 0) stretches only the diagonals (the edges are along the
/// axes, n.eps.n = 0 to first order), so G comes from kd alone, and C12 = G is forced: the
/// lattice's Poisson effect cannot be chosen. The builder therefore sets
///
///     kd = G t c^2 / (2 a b)       (= G t for square cells), or kd = kg G if kg > 0 is given
///                                  (the paper's calibrated form Kn = kg G; kg = t is exact
///                                  for square cells)
///     kx = (b/a) C11 t - 2 kd a^2 / c^2,     ky = (a/b) C22 t - 2 kd b^2 / c^2
///
/// with C11, C22 from the **edge rule**:
/// - default, isotropic lattice: C11 = C22 = C12 + 2 G = 3 G (with G the lattice's own
///   2 kd a b/(c^2 t)), i.e. nu = 1/3 and in-plane E = 8/3 G; for square cells kx = ky = 2 kd.
///   It needs 1/sqrt(3) < a/b < sqrt(3) (else an edge stiffness would be <= 0). Chosen as
///   the default because it follows from G alone with no further (unsourced) constant; a
///   sheathed wall's response is governed by panel shear and nail slip, not by the panel's
///   in-plane E.
/// - orthotropic: `modulus_x`, `modulus_y` > 0 [Pa] are used as C11 and C22. For plywood
///   C11 = E_x / (1 - nu_xy nu_yx) is within ~1-2 % of the in-plane E_x (nu_xy nu_yx is of
///   order 0.01), so pass the panel's in-plane moduli along x and y. They must exceed the
///   lattice's minimum (2 kd a^3/(b c^2 t) along x: G for square cells).
///
/// **Assembly.** Each cell adds its two diagonals (kd) and half of kx (ky) to each of its
/// horizontal (vertical) edges, so an interior edge carries the full kx and a boundary edge
/// kx/2. Then every homogeneous strain of the finite panel stores exactly W x area, boundary
/// included (a uniform stress state is reproduced without a boundary layer). With
/// `half_boundary_edges = false` boundary edges get the full kx (the lattice as docs/method.md
/// section 3.5 draws it; the boundary row is then stiffer in extension by one half-cell).
///
/// **Masses.** density x volume by tributary area: each cell gives rho t a b / 4 to each
/// corner, so the panel's total mass is rho t width height exactly.
///
/// Planar: in a 2-D model, or in a 3-D model in a plane given by a placement_3d
/// (build/placement.hpp), as a membrane. Errors are std::invalid_argument naming the value
/// and what was expected.

#include "../detail/require.hpp"
#include "../kinematics/axial.hpp"
#include "../laws/linear.hpp"
#include "../math/vector.hpp"
#include "frame_member.hpp"
#include "placement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace edem::build {

/// What to build.
template <class S>
struct panel_spec {
  vec<S, 2> origin = vec<S, 2>::Zero();  ///< m, lower-left corner
  S width = S(0);                        ///< m, side along x
  S height = S(0);                       ///< m, side along y
  S thickness = S(0);                    ///< m
  S shear_modulus = S(0);                ///< Pa, in-plane (panel) shear modulus G
  S density = S(0);                      ///< kg/m^3
  S cell = S(0);                         ///< m, largest cell side
  S kg = S(0);         ///< m, calibrated diagonal stiffness kd = kg G; 0: the lattice relation
  S modulus_x = S(0);  ///< Pa, C11 to reproduce; 0 (with modulus_y 0): isotropic lattice
  S modulus_y = S(0);  ///< Pa, C22 to reproduce; 0 (with modulus_x 0): isotropic lattice
  bool half_boundary_edges = true;  ///< boundary edges kx/2, ky/2 (see the file comment)
  std::vector<vec<S, 2>> through;   ///< m, points that must be lattice nodes
  S tolerance = S(1e-6);            ///< m, position tolerance for `through` and merging lines
};

/// Spring constants of one a x b cell: diagonals kd, and the full (interior-edge) kx, ky.
template <class S>
struct lattice_cell {
  S a;   ///< m, cell side along x
  S b;   ///< m, cell side along y
  S kd;  ///< N/m, each diagonal
  S kx;  ///< N/m, a horizontal edge shared by two cells
  S ky;  ///< N/m, a vertical edge shared by two cells
};

/// Membrane stiffness (modulus x thickness) of the infinite lattice of one cell type.
template <class S>
struct lattice_membrane {
  S c11_t;  ///< N/m
  S c22_t;  ///< N/m
  S c12_t;  ///< N/m
  S g_t;    ///< N/m, shear modulus x thickness
  /// N/m, uniaxial (plane-stress) modulus x thickness along x: C11 - C12^2 / C22.
  [[nodiscard]] S ex_t() const { return c11_t - c12_t * c12_t / c22_t; }
  /// N/m, along y.
  [[nodiscard]] S ey_t() const { return c22_t - c12_t * c12_t / c11_t; }
};

/// The derivation of the file comment, forwards: membrane stiffness of given springs.
template <class S>
lattice_membrane<S> lattice_membrane_of(const lattice_cell<S>& c) {
  const S c2 = c.a * c.a + c.b * c.b;
  const S shear = S(2) * c.kd * c.a * c.b / c2;
  return {c.kx * c.a / c.b + S(2) * c.kd * c.a * c.a * c.a / (c.b * c2),
          c.ky * c.b / c.a + S(2) * c.kd * c.b * c.b * c.b / (c.a * c2), shear, shear};
}

/// The derivation backwards: the springs of an a x b cell for the spec's G, kg and edge rule.
template <class S>
lattice_cell<S> panel_cell_stiffness(S a, S b, const panel_spec<S>& spec) {
  using edem::detail::require;
  using edem::detail::show;
  const S c2 = a * a + b * b;
  const S t = spec.thickness;
  const S kd =
      spec.kg > S(0) ? spec.kg * spec.shear_modulus : spec.shear_modulus * t * c2 / (S(2) * a * b);
  const S g_t = S(2) * kd * a * b / c2;
  const bool isotropic = spec.modulus_x == S(0) && spec.modulus_y == S(0);
  const S c11_t = isotropic ? S(3) * g_t : spec.modulus_x * t;
  const S c22_t = isotropic ? S(3) * g_t : spec.modulus_y * t;
  const S kx = (b / a) * c11_t - S(2) * kd * a * a / c2;
  const S ky = (a / b) * c22_t - S(2) * kd * b * b / c2;
  const std::string cell = " for a " + show(a) + " m x " + show(b) + " m cell";
  if (isotropic) {
    require(kx > S(0) && ky > S(0), "panel cell aspect ratio a/b", a / b,
            "a value in (1/sqrt(3), sqrt(3)) for the isotropic edge rule" + cell +
                " (change `cell` or the `through` points, or give modulus_x and modulus_y)");
  } else {
    require(kx > S(0), "panel modulus_x [Pa]", spec.modulus_x,
            "more than the lattice minimum " + show(S(2) * kd * a * a * a / (b * c2 * t)) + " Pa" +
                cell);
    require(ky > S(0), "panel modulus_y [Pa]", spec.modulus_y,
            "more than the lattice minimum " + show(S(2) * kd * b * b * b / (a * c2 * t)) + " Pa" +
                cell);
  }
  return {a, b, kd, kx, ky};
}

/// What was built. Spring indices refer to the model's store of the normal spring type.
template <class S>
struct panel {
  std::vector<S> xs;                            ///< m, x of the grid's columns (nx + 1)
  std::vector<S> ys;                            ///< m, y of the grid's rows (ny + 1)
  std::vector<index_t> nodes;                   ///< particle of column i, row j at j (nx + 1) + i
  std::vector<std::size_t> horizontal_springs;  ///< edge (i,j)-(i+1,j) at j nx + i
  std::vector<std::size_t> vertical_springs;    ///< edge (i,j)-(i,j+1) at j (nx + 1) + i
  /// Per cell (i, j) at j nx + i: {(i,j)-(i+1,j+1), (i+1,j)-(i,j+1)}, lower node first.
  std::vector<std::array<std::size_t, 2>> cell_diagonals;
  std::vector<lattice_cell<S>> cells;  ///< spring constants per cell, at j nx + i
  S thickness{};                       ///< m
  S shear_modulus{};                   ///< Pa
  S density{};                         ///< kg/m^3
  S mass{};                            ///< kg, rho t width height (added to the particles)

  [[nodiscard]] int nx() const { return static_cast<int>(xs.size()) - 1; }
  [[nodiscard]] int ny() const { return static_cast<int>(ys.size()) - 1; }
  [[nodiscard]] index_t node(int i, int j) const {
    return nodes[static_cast<std::size_t>(j) * xs.size() + static_cast<std::size_t>(i)];
  }
  [[nodiscard]] vec<S, 2> node_position(int i, int j) const {
    return {xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)]};
  }
  /// m, the length along x that grid line i owns: half the cells on either side of it
  /// (tributary_y: the same along y for grid line j).
  [[nodiscard]] S tributary_x(int i) const { return tributary(xs, i); }
  [[nodiscard]] S tributary_y(int j) const { return tributary(ys, j); }
  static S tributary(const std::vector<S>& lines, int k) {
    const auto q = static_cast<std::size_t>(k);
    return (q > 0 ? (lines[q] - lines[q - 1]) / S(2) : S(0)) +
           (q + 1 < lines.size() ? (lines[q + 1] - lines[q]) / S(2) : S(0));
  }
  [[nodiscard]] const lattice_cell<S>& cell(int i, int j) const {
    return cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx()) +
                 static_cast<std::size_t>(i)];
  }
  /// The node whose initial position is within `tol` [m] of p, or no_node.
  [[nodiscard]] index_t node_at(const vec<S, 2>& p, S tol = S(1e-6)) const {
    using std::abs;
    const auto near = [tol](const std::vector<S>& v, S q) -> int {
      for (std::size_t k = 0; k < v.size(); ++k)
        if (abs(v[k] - q) <= tol) return static_cast<int>(k);
      return -1;
    };
    const int i = near(xs, p[0]);
    const int j = near(ys, p[1]);
    if (i < 0 || j < 0 || (node_position(i, j) - p).norm() > tol) return no_node;
    return node(i, j);
  }
  /// The particles of row j (bottom: 0, top: ny()).
  [[nodiscard]] std::vector<index_t> row(int j) const {
    std::vector<index_t> r;
    for (int i = 0; i <= nx(); ++i) r.push_back(node(i, j));
    return r;
  }
  /// The particles of column i (left: 0, right: nx()).
  [[nodiscard]] std::vector<index_t> column(int i) const {
    std::vector<index_t> c;
    for (int j = 0; j <= ny(); ++j) c.push_back(node(i, j));
    return c;
  }
};

namespace detail {

/// Grid line coordinates from lo to hi through the given keys, cells no larger than `cell`.
template <class S>
std::vector<S> grid_lines(S lo, S hi, std::vector<S> keys, S cell, S tol) {
  keys.push_back(lo);
  keys.push_back(hi);
  std::sort(keys.begin(), keys.end());
  std::vector<S> merged;
  for (const S k : keys)
    if (merged.empty() || k - merged.back() > tol) merged.push_back(k);
  merged.back() = hi;
  std::vector<S> lines{lo};
  for (std::size_t k = 0; k + 1 < merged.size(); ++k) {
    const S span = merged[k + 1] - merged[k];
    using std::ceil;
    const S q = span / cell;
    const auto n = std::max<long>(1, static_cast<long>(ceil(q - S(1e-9) * q)));
    for (long j = 1; j < n; ++j)
      lines.push_back(merged[k] + span * static_cast<S>(j) / static_cast<S>(n));
    lines.push_back(merged[k + 1]);
  }
  return lines;
}

}  // namespace detail

namespace detail {

/// The builder of add_panel; `place` maps a plane point to the model's coordinates.
template <class Normal, class Model, class Place>
panel<typename Model::scalar> build_panel(Model& m, const panel_spec<typename Model::scalar>& spec,
                                          const Place& place) {
  using S = typename Model::scalar;
  using edem::detail::require;
  using edem::detail::require_positive;
  using edem::detail::show;
  using params = typename Model::template store_type<Normal>::params_type;

  require(edem::detail::is_finite(spec.origin), "panel origin [m]", spec.origin,
          "finite coordinates");
  require_positive("panel width [m]", spec.width);
  require_positive("panel height [m]", spec.height);
  require_positive("panel thickness [m]", spec.thickness);
  require_positive("panel shear modulus G [Pa]", spec.shear_modulus);
  require_positive("panel density [kg/m^3]", spec.density);
  require_positive("panel cell size [m]", spec.cell);
  require_positive("panel position tolerance [m]", spec.tolerance);
  require(spec.cell <= std::max(spec.width, spec.height), "panel cell size [m]", spec.cell,
          "at most the larger panel side " + show(std::max(spec.width, spec.height)) + " m");
  require(edem::detail::is_finite(spec.kg) && spec.kg >= S(0), "panel kg [m]", spec.kg,
          "a value >= 0 (0: the lattice relation kd = G t for square cells)");
  const bool iso = spec.modulus_x == S(0) && spec.modulus_y == S(0);
  if (!iso) {
    require_positive("panel modulus_x [Pa]", spec.modulus_x);
    require_positive("panel modulus_y [Pa]", spec.modulus_y);
  }

  const S x0 = spec.origin[0], y0 = spec.origin[1];
  const S x1 = x0 + spec.width, y1 = y0 + spec.height;
  std::vector<S> kx_keys, ky_keys;
  for (const auto& p : spec.through) {
    require(
        edem::detail::is_finite(p) && p[0] >= x0 - spec.tolerance && p[0] <= x1 + spec.tolerance &&
            p[1] >= y0 - spec.tolerance && p[1] <= y1 + spec.tolerance,
        "panel through point [m]", p,
        "a point inside the panel " + show(vec<S, 2>(x0, y0)) + " - " + show(vec<S, 2>(x1, y1)));
    kx_keys.push_back(std::clamp(p[0], x0, x1));
    ky_keys.push_back(std::clamp(p[1], y0, y1));
  }

  panel<S> out;
  out.xs = detail::grid_lines(x0, x1, kx_keys, spec.cell, spec.tolerance);
  out.ys = detail::grid_lines(y0, y1, ky_keys, spec.cell, spec.tolerance);
  out.thickness = spec.thickness;
  out.shear_modulus = spec.shear_modulus;
  out.density = spec.density;
  const int nx = out.nx(), ny = out.ny();
  const auto ux = static_cast<std::size_t>(nx), uy = static_cast<std::size_t>(ny);

  // ----- cells: spring constants and tributary masses
  out.cells.reserve(ux * uy);
  std::vector<S> mass((ux + 1) * (uy + 1), S(0));
  const auto nid = [&](int i, int j) {
    return static_cast<std::size_t>(j) * (ux + 1) + static_cast<std::size_t>(i);
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const S a = out.xs[static_cast<std::size_t>(i) + 1] - out.xs[static_cast<std::size_t>(i)];
      const S b = out.ys[static_cast<std::size_t>(j) + 1] - out.ys[static_cast<std::size_t>(j)];
      out.cells.push_back(panel_cell_stiffness(a, b, spec));
      const S quarter = spec.density * spec.thickness * a * b / S(4);
      for (const auto& c : {nid(i, j), nid(i + 1, j), nid(i, j + 1), nid(i + 1, j + 1)})
        mass[c] += quarter;
    }

  // ----- particles
  out.nodes.resize(mass.size());
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      out.nodes[nid(i, j)] = m.add_particle(place(out.node_position(i, j)), mass[nid(i, j)]);
  out.mass = spec.density * spec.thickness * spec.width * spec.height;

  // ----- springs: edges (sum of the adjacent cells' halves), then diagonals
  const S boundary = spec.half_boundary_edges ? S(1) : S(2);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) {
      S k = S(0);
      if (j > 0) k += out.cell(i, j - 1).kx / S(2);
      if (j < ny) k += out.cell(i, j).kx / S(2);
      if (j == 0 || j == ny) k *= boundary;
      out.horizontal_springs.push_back(
          m.template add<Normal>({out.node(i, j), out.node(i + 1, j)}, params{k}));
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      S k = S(0);
      if (i > 0) k += out.cell(i - 1, j).ky / S(2);
      if (i < nx) k += out.cell(i, j).ky / S(2);
      if (i == 0 || i == nx) k *= boundary;
      out.vertical_springs.push_back(
          m.template add<Normal>({out.node(i, j), out.node(i, j + 1)}, params{k}));
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const S kd = out.cell(i, j).kd;
      const std::size_t d0 =
          m.template add<Normal>({out.node(i, j), out.node(i + 1, j + 1)}, params{kd});
      const std::size_t d1 =
          m.template add<Normal>({out.node(i + 1, j), out.node(i, j + 1)}, params{kd});
      out.cell_diagonals.push_back({d0, d1});
    }
  return out;
}

}  // namespace detail

/// Builds a panel lattice into model `m` (any edem::model<S, 2, ...> whose spring list
/// contains `Normal`, a 2-node spring whose law's params are built from one stiffness {k}).
template <class Normal = spring<axial, linear>, class Model>
requires(Model::dim == 2) panel<typename Model::scalar> add_panel(
    Model& m, const panel_spec<typename Model::scalar>& spec) {
  return detail::build_panel<Normal>(m, spec, [](const vec<typename Model::scalar, 2>& p) {
    return p;
  });
}

/// The same lattice in a 3-D model, in the plane `where` (the handle keeps plane
/// coordinates: node_at, node_position, xs and ys are in the plane). A membrane: it has no
/// stiffness out of its plane; add_plate_springs (build/plate.hpp) gives it bending and twist.
template <class Normal = spring<axial, linear>, class Model>
requires(Model::dim == 3) panel<typename Model::scalar> add_panel(
    Model& m, const panel_spec<typename Model::scalar>& spec,
    const placement_3d<typename Model::scalar>& where) {
  where.validate();
  return detail::build_panel<Normal>(
      m, spec, [&where](const vec<typename Model::scalar, 2>& p) { return where.at(p); });
}

}  // namespace edem::build
