// SPDX-License-Identifier: MIT
// Plate springs of a panel lattice in 3-D (build/plate.hpp): cylindrical bending against the
// virtual-work closed form of the row chains, no out-of-plane mechanism with them (and one
// without), and no force from any motion in the panel's plane.
#include "../physics/physics_util.hpp"

#include <edem/build/plate.hpp>
#include <edem/edem.hpp>

#include <doctest/doctest.h>

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using plate_rod = edem::spring<edem::axial, edem::linear>;
using plate_twist = edem::spring<edem::member_torsion, edem::linear>;
using plate_bend = edem::spring<edem::member_bending_y, edem::linear>;
using plate_model = edem::model<double, 3, edem::no_damping, edem::central_difference, plate_rod,
                                plate_twist, plate_bend>;

/// A 0.8 x 0.6 m panel of 0.1 m cells, 10 mm thick, G 0.5 GPa, in the plane through
/// (0.2, -0.1, 0.3) spanned by u = (0.6, 0.8, 0) and v = z (a plane that is no coordinate
/// plane, so no term vanishes by the axes).
edem::build::panel_spec<double> plate_panel_spec() {
  edem::build::panel_spec<double> s;
  s.width = 0.8;
  s.height = 0.6;
  s.thickness = 0.01;
  s.shear_modulus = 0.5e9;
  s.density = 500;
  s.cell = 0.1;
  return s;
}
edem::build::placement_3d<double> plate_where() {
  return {{0.2, -0.1, 0.3}, {0.6, 0.8, 0.0}, {0.0, 0.0, 1.0}};
}

}  // namespace

TEST_CASE("plate: cylindrical bending of a panel clamped on one side is the rows' closed form") {
  plate_model m(1e-6);
  const auto sheet = edem::build::add_panel<plate_rod>(m, plate_panel_spec(), plate_where());
  const double ex = 4e9, ey = 3e9;
  edem::build::add_plate_springs<plate_bend, plate_twist>(m, sheet, {ex, ey});
  const int nx = sheet.nx(), ny = sheet.ny();
  REQUIRE(nx == 8);
  REQUIRE(ny == 6);
  // clamp: the first two columns fixed; tip: P over the last column by tributary width
  std::vector<std::size_t> fixed;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 3; ++k)
        fixed.push_back(edem_physics::flat_dof<3>(sheet.node(i, j), k));
  m.prepare();
  const auto free = edem_physics::free_dofs(m.particles().x.size(), fixed);
  const Eigen::MatrixXd K = edem_physics::fd_stiffness(m, free, 1e-7);
  const double P = 120.0, H = 0.6, a = 0.1;
  const edem::vec<double, 3> n = plate_where().normal();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(free.size()));
  for (int j = 0; j <= ny; ++j) {
    const double b = (j == 0 || j == ny) ? 0.05 : 0.1;
    for (int k = 0; k < 3; ++k) {
      const auto dof = edem_physics::flat_dof<3>(sheet.node(nx, j), k);
      const auto it = std::find(free.begin(), free.end(), dof);
      REQUIRE(it != free.end());
      f[it - free.begin()] = P * b / H * n[k];
    }
  }
  const Eigen::VectorXd u = K.partialPivLu().solve(f);
  // virtual work over the row chain from the clamp node (i = 1): springs D b / a at
  // n' = nx - 1 nodes with moments P_row (n' - j) a, so w = P a^3 n'(n'+1)(2n'+1) / (6 D H)
  const double D = ex * 1e-6 / 12, np = nx - 1;
  const double expected = P * a * a * a * np * (np + 1) * (2 * np + 1) / (6 * D * H);
  for (int j = 0; j <= ny; ++j) {
    edem::vec<double, 3> w = edem::vec<double, 3>::Zero();
    for (int k = 0; k < 3; ++k) {
      const auto dof = edem_physics::flat_dof<3>(sheet.node(nx, j), k);
      w[k] = u[std::find(free.begin(), free.end(), dof) - free.begin()];
    }
    CAPTURE(j);
    CHECK(w.dot(n) == doctest::Approx(expected).epsilon(1e-6));
    CHECK((w - w.dot(n) * n).norm() < 1e-9 * expected);  // nothing moves in the plane
  }
}

TEST_CASE("plate: with the plate springs the panel has no out-of-plane mechanism, without, it has") {
  const auto smallest = [](bool with_plate) {
    plate_model m(1e-6);
    const auto sheet = edem::build::add_panel<plate_rod>(m, plate_panel_spec(), plate_where());
    if (with_plate) edem::build::add_plate_springs<plate_bend, plate_twist>(m, sheet, {});
    // three corners held: no rigid motion is left
    std::vector<std::size_t> fixed;
    for (const auto c : {sheet.node(0, 0), sheet.node(sheet.nx(), 0), sheet.node(0, sheet.ny())})
      for (int k = 0; k < 3; ++k) fixed.push_back(edem_physics::flat_dof<3>(c, k));
    m.prepare();
    const auto free = edem_physics::free_dofs(m.particles().x.size(), fixed);
    const Eigen::MatrixXd K = edem_physics::fd_stiffness(m, free, 1e-7);
    const Eigen::MatrixXd Ks = (K + K.transpose()) / 2;
    const Eigen::VectorXd w = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Ks).eigenvalues();
    return std::pair{w.minCoeff(), w.maxCoeff()};
  };
  const auto [lo_with, hi_with] = smallest(true);
  const auto [lo_without, hi_without] = smallest(false);
  MESSAGE("smallest / largest eigenvalue of K: with plate springs " << lo_with / hi_with
                                                                    << ", without "
                                                                    << lo_without / hi_without);
  CHECK(lo_with > 1e-9 * hi_with);                     // positive definite
  CHECK(std::abs(lo_without) < 1e-11 * hi_without);    // a zero-energy mode out of the plane
}

TEST_CASE("plate: any motion in the panel's plane leaves every plate spring at zero") {
  plate_model m(1e-6);
  const auto where = plate_where();
  const auto sheet = edem::build::add_panel<plate_rod>(m, plate_panel_spec(), where);
  const auto plate = edem::build::add_plate_springs<plate_bend, plate_twist>(m, sheet, {});
  edem_physics::splitmix rng(5);
  for (edem::index_t i = 0; i < m.particles().size(); ++i) {
    const auto x = m.particles().position(i);
    m.set_position(i, x + 0.02 * rng.symmetric() * where.u + 0.02 * rng.symmetric() * where.v);
  }
  const auto check_store = [&](const auto& st, const std::vector<std::size_t>& which) {
    using K = typename std::decay_t<decltype(st)>::kinematics;
    REQUIRE(!which.empty());
    double worst = 0;
    for (const std::size_t s : which) {
      const auto x = st.gather(m.particles().x, s);
      worst = std::max(worst, std::abs(K::template measure<double, 3>(st.reference[s], x).deformation));
    }
    CHECK(worst < 1e-14);  // rounding: the plane is not a coordinate plane
  };
  check_store(m.springs<plate_bend>(), plate.row_bending);
  check_store(m.springs<plate_bend>(), plate.column_bending);
  check_store(m.springs<plate_twist>(), plate.twist);
}

TEST_CASE("plate: a uniform twist and a cylinder along y store the energies of the derivation") {
  // the springs' energy as the model measures it, against plate.hpp's derivation: a twist
  // w = kappa x y stores (G t^3 / 6) kappa^2 over the rows' interior tributary area
  // (W - a) H, all in the twist springs; a cylinder w = kappa y^2 / 2 stores
  // D_y kappa^2 / 2 over W (H - b), all in the column bending springs
  const double kappa = 1e-3, ex = 4e9, ey = 3e9, G = 0.5e9, t = 0.01;
  const double W = 0.8, H = 0.6, a = 0.1, b = 0.1;
  const auto shape_energy = [&](auto w_of) {
    plate_model m(1e-6);
    const auto where = plate_where();
    const auto sheet = edem::build::add_panel<plate_rod>(m, plate_panel_spec(), where);
    edem::build::add_plate_springs<plate_bend, plate_twist>(m, sheet, {ex, ey});
    for (int j = 0; j <= sheet.ny(); ++j)
      for (int i = 0; i <= sheet.nx(); ++i) {
        const auto q = sheet.node_position(i, j);
        const auto node = sheet.node(i, j);
        m.set_position(node, m.particles().position(node) + w_of(q[0], q[1]) * where.normal());
      }
    return std::pair{m.springs<plate_twist>().energy(m.particles()),
                     m.springs<plate_bend>().energy(m.particles())};
  };
  const auto [twist_t, twist_b] = shape_energy([&](double x, double y) { return kappa * x * y; });
  const double twist_expected = G * t * t * t / 6 * kappa * kappa * (W - a) * H;
  MESSAGE("twist: " << twist_t << " J against " << twist_expected << " J ("
                    << twist_t / (G * t * t * t / 6 * kappa * kappa * W * H)
                    << " of the continuum plate's, the rows' end half cells carry none)");
  CHECK(twist_t == doctest::Approx(twist_expected).epsilon(1e-5));
  CHECK(twist_b < 1e-6 * twist_t);  // rows and columns stay straight
  const auto [cyl_t, cyl_b] =
      shape_energy([&](double, double y) { return kappa * y * y / 2; });
  const double cyl_expected = ey * t * t * t / 12 * kappa * kappa / 2 * W * (H - b);
  CHECK(cyl_b == doctest::Approx(cyl_expected).epsilon(1e-5));
  CHECK(cyl_t < 1e-6 * cyl_b);  // no twist
}

TEST_CASE("plate: a panel one cell across is refused, naming the side") {
  for (const bool narrow_in_x : {true, false}) {
    plate_model m(1e-6);
    auto s = plate_panel_spec();
    (narrow_in_x ? s.width : s.height) = 0.1;  // one cell of 0.1 m
    const auto sheet = edem::build::add_panel<plate_rod>(m, s, plate_where());
    CAPTURE(narrow_in_x);
    CHECK_THROWS_WITH_AS(
        (edem::build::add_plate_springs<plate_bend, plate_twist>(m, sheet, {})),
        doctest::Contains(narrow_in_x ? "cells along x" : "cells along y"), std::invalid_argument);
  }
}
