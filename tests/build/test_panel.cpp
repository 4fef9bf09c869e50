// SPDX-License-Identifier: MIT
// Panel lattice builder: counts by hand, total mass = density x volume, the cell springs of
// the derivation, and the independent check of that derivation: impose a homogeneous
// strain on every particle and compare the springs' stored energy (computed by the model)
// with the continuum energy t (C11 exx^2/2 + C22 eyy^2/2 + C12 exx eyy + G gxy^2/2) x area.
#include <doctest/doctest.h>

#include "../support/expect_error.hpp"

#include <edem/build/panel.hpp>
#include <edem/edem.hpp>

#include <cmath>
#include <initializer_list>
#include <numeric>
#include <stdexcept>
#include <string>

namespace {
using normal = edem::spring<edem::axial, edem::linear>;
using panel_model = edem::model<double, 2, edem::no_damping, edem::central_difference, normal>;
using V = edem::vec<double, 2>;

using edem_test::expect_error;

constexpr double G = 0.5e9, t = 0.009, rho = 550;  // Pa, m, kg/m^3

edem::build::panel_spec<double> plywood(double w, double h, double cell) {
  edem::build::panel_spec<double> p;
  p.width = w;
  p.height = h;
  p.thickness = t;
  p.shear_modulus = G;
  p.density = rho;
  p.cell = cell;
  return p;
}

double total_mass(const panel_model& m) {
  const auto& ms = m.particles().mass;
  return std::accumulate(ms.begin(), ms.end(), 0.0);
}

/// Moves every particle by u = eps x (homogeneous strain, no rotation) and returns the
/// springs' energy [J].
double energy_at_strain(panel_model& m, double exx, double eyy, double gxy) {
  const auto& p = m.particles();
  for (edem::index_t i = 0; i < p.size(); ++i) {
    const auto o = p.offset(i);
    const double x = p.x0[o], y = p.x0[o + 1];
    m.set_position(i, {x + exx * x + gxy / 2 * y, y + gxy / 2 * x + eyy * y});
  }
  return m.spring_energy();
}

double continuum_energy(double area, double c11, double c22, double c12, double exx, double eyy,
                        double gxy) {
  return t * area *
         (c11 * exx * exx / 2 + c22 * eyy * eyy / 2 + c12 * exx * eyy + G * gxy * gxy / 2);
}
}  // namespace

TEST_CASE("panel: counts, positions and tributary masses by hand") {
  panel_model m(1e-6);
  const auto sheet = edem::build::add_panel(m, plywood(0.3, 0.2, 0.1));
  // 3 x 2 cells: 4 x 3 = 12 particles; 3*3 horizontal + 2*4 vertical + 2*6 diagonal = 29
  CHECK(sheet.nx() == 3);
  CHECK(sheet.ny() == 2);
  CHECK(m.particles().size() == 12);
  CHECK(m.springs<normal>().size() == 29);
  CHECK(sheet.horizontal_springs.size() == 9);
  CHECK(sheet.vertical_springs.size() == 8);
  CHECK(sheet.cell_diagonals.size() == 6);
  CHECK(m.particles().position(sheet.node(2, 1))[0] == doctest::Approx(0.2));
  CHECK(m.particles().position(sheet.node(2, 1))[1] == doctest::Approx(0.1));
  const double cell = rho * t * 0.1 * 0.1;  // kg
  CHECK(m.particles().mass[static_cast<std::size_t>(sheet.node(0, 0))] ==
        doctest::Approx(cell / 4));
  CHECK(m.particles().mass[static_cast<std::size_t>(sheet.node(1, 0))] ==
        doctest::Approx(cell / 2));
  CHECK(m.particles().mass[static_cast<std::size_t>(sheet.node(1, 1))] == doctest::Approx(cell));
  CHECK(total_mass(m) == doctest::Approx(rho * t * 0.3 * 0.2).epsilon(1e-14));
  CHECK(sheet.mass == doctest::Approx(rho * t * 0.3 * 0.2).epsilon(1e-14));
  CHECK(sheet.node_at(V(0.1, 0.2)) == sheet.node(1, 2));
  CHECK(sheet.node_at(V(0.15, 0.2)) == edem::build::no_node);
  CHECK(sheet.row(0).size() == 4);
  CHECK(sheet.column(3).size() == 3);
}

TEST_CASE("panel: square cells: kd = G t, kx = ky = 2 kd inside, kd on the boundary") {
  panel_model m(1e-6);
  const auto sheet = edem::build::add_panel(m, plywood(0.3, 0.2, 0.1));
  const auto& k = m.springs<normal>().params;
  const double kd = G * t;  // 4.5e6 N/m
  CHECK(sheet.cell(0, 0).kd == doctest::Approx(kd));
  CHECK(k[sheet.cell_diagonals[0][0]].k == doctest::Approx(kd));
  CHECK(k[sheet.cell_diagonals[5][1]].k == doctest::Approx(kd));
  CHECK(k[sheet.horizontal_springs[0]].k == doctest::Approx(kd));          // bottom edge: kx / 2
  CHECK(k[sheet.horizontal_springs[3 + 1]].k == doctest::Approx(2 * kd));  // middle row
  CHECK(k[sheet.vertical_springs[0]].k == doctest::Approx(kd));            // left edge
  CHECK(k[sheet.vertical_springs[1]].k == doctest::Approx(2 * kd));        // interior column
  // the literal lattice: full stiffness on the boundary
  panel_model m2(1e-6);
  auto spec = plywood(0.3, 0.2, 0.1);
  spec.half_boundary_edges = false;
  const auto s2 = edem::build::add_panel(m2, spec);
  CHECK(m2.springs<normal>().params[s2.horizontal_springs[0]].k == doctest::Approx(2 * kd));
  // calibrated kg
  panel_model m3(1e-6);
  spec = plywood(0.3, 0.2, 0.1);
  spec.kg = 0.01;  // m
  const auto s3 = edem::build::add_panel(m3, spec);
  CHECK(s3.cell(1, 1).kd == doctest::Approx(0.01 * G));
  CHECK(s3.cell(1, 1).kx == doctest::Approx(2 * 0.01 * G));
}

TEST_CASE("panel: sides not multiples of the cell are cut into equal cells") {
  panel_model m(1e-6);
  const auto sheet = edem::build::add_panel(m, plywood(0.9, 0.6, 0.04));
  CHECK(sheet.nx() == 23);  // 22.5 -> 23 cells of 39.13 mm
  CHECK(sheet.ny() == 15);  // 15 exactly (0.6 / 0.04 = 14.999... in floating point)
  CHECK(sheet.cell(0, 0).a == doctest::Approx(0.9 / 23));
  CHECK(total_mass(m) == doctest::Approx(rho * t * 0.9 * 0.6).epsilon(1e-13));
}

TEST_CASE("panel: through points become grid nodes (non-uniform, rectangular cells)") {
  panel_model m(1e-6);
  auto spec = plywood(0.3, 0.2, 0.1);
  spec.through = {V(0.15, 0.05)};
  const auto sheet = edem::build::add_panel(m, spec);
  // x: 0 | 0.15 | 0.3, each 0.15 -> 2 cells of 0.075; y: 0 | 0.05 (1 cell) | 0.2 (2 of 0.075)
  REQUIRE(sheet.nx() == 4);
  REQUIRE(sheet.ny() == 3);
  CHECK(sheet.xs[1] == doctest::Approx(0.075));
  CHECK(sheet.ys[1] == doctest::Approx(0.05));
  CHECK(sheet.ys[2] == doctest::Approx(0.125));
  CHECK(sheet.node_at(V(0.15, 0.05)) == sheet.node(2, 1));
  // the 0.075 x 0.05 cell by the derivation: kd = G t c^2/(2ab), kx = 2 kd (3b^2 - a^2)/c^2
  const double a = 0.075, b = 0.05, c2 = a * a + b * b;
  const auto& c = sheet.cell(0, 0);
  CHECK(c.kd == doctest::Approx(G * t * c2 / (2 * a * b)));
  CHECK(c.kx == doctest::Approx(2 * c.kd * (3 * b * b - a * a) / c2));
  CHECK(c.ky == doctest::Approx(2 * c.kd * (3 * a * a - b * b) / c2));
  CHECK(total_mass(m) == doctest::Approx(rho * t * 0.3 * 0.2).epsilon(1e-14));
}

TEST_CASE("panel: a homogeneous strain stores exactly the continuum energy (the derivation)") {
  const double e = 1e-6;  // small: the springs' geometric nonlinearity is O(e) relative
  struct strain {
    double exx, eyy, gxy;
  };
  const strain cases[] = {{0, 0, e}, {e, 0, 0}, {0, e, 0}, {e, -0.4 * e, 0.7 * e}};
  SUBCASE("square cells, isotropic edge rule: C11 = C22 = 3 G, C12 = G (nu = 1/3, E = 8/3 G)") {
    panel_model m(1e-6);
    edem::build::add_panel(m, plywood(0.3, 0.2, 0.05));
    for (const auto& s : cases) {
      CAPTURE(s.exx);
      CAPTURE(s.gxy);
      CHECK(energy_at_strain(m, s.exx, s.eyy, s.gxy) ==
            doctest::Approx(continuum_energy(0.06, 3 * G, 3 * G, G, s.exx, s.eyy, s.gxy))
                .epsilon(1e-5));
    }
  }
  SUBCASE("rectangular and non-uniform cells, isotropic rule") {
    panel_model m(1e-6);
    auto spec = plywood(0.3, 0.2, 0.1);
    spec.through = {V(0.15, 0.05)};
    edem::build::add_panel(m, spec);
    for (const auto& s : cases)
      CHECK(energy_at_strain(m, s.exx, s.eyy, s.gxy) ==
            doctest::Approx(continuum_energy(0.06, 3 * G, 3 * G, G, s.exx, s.eyy, s.gxy))
                .epsilon(1e-5));
  }
  SUBCASE("orthotropic edge rule: C11 = modulus_x, C22 = modulus_y, C12 = G") {
    panel_model m(1e-6);
    auto spec = plywood(0.3, 0.2, 0.05);
    spec.modulus_x = 6e9;
    spec.modulus_y = 3e9;
    edem::build::add_panel(m, spec);
    for (const auto& s : cases)
      CHECK(
          energy_at_strain(m, s.exx, s.eyy, s.gxy) ==
          doctest::Approx(continuum_energy(0.06, 6e9, 3e9, G, s.exx, s.eyy, s.gxy)).epsilon(1e-5));
  }
  SUBCASE("literal lattice (full boundary edges): pure shear unchanged, extension stiffer") {
    panel_model m(1e-6);
    auto spec = plywood(0.3, 0.2, 0.05);
    spec.half_boundary_edges = false;
    edem::build::add_panel(m, spec);
    CHECK(energy_at_strain(m, 0, 0, e) ==
          doctest::Approx(continuum_energy(0.06, 3 * G, 3 * G, G, 0, 0, e)).epsilon(1e-5));
    // extra: 2 boundary rows x 6 edges x (kx/2) (a e)^2 / 2 with kx = 2 G t, a = 0.05
    const double extra = 2 * 6 * (G * t) * (0.05 * e) * (0.05 * e) / 2;
    CHECK(energy_at_strain(m, e, 0, 0) ==
          doctest::Approx(continuum_energy(0.06, 3 * G, 3 * G, G, e, 0, 0) + extra).epsilon(1e-5));
  }
}

TEST_CASE("panel: lattice_membrane_of inverts panel_cell_stiffness") {
  auto spec = plywood(1, 1, 0.1);
  for (const auto& ab : {std::pair{0.05, 0.05}, std::pair{0.06, 0.04}, std::pair{0.03, 0.045}}) {
    const auto c = edem::build::panel_cell_stiffness(ab.first, ab.second, spec);
    const auto mb = edem::build::lattice_membrane_of(c);
    CHECK(mb.g_t == doctest::Approx(G * t));
    CHECK(mb.c12_t == doctest::Approx(G * t));
    CHECK(mb.c11_t == doctest::Approx(3 * G * t));
    CHECK(mb.c22_t == doctest::Approx(3 * G * t));
    CHECK(mb.ex_t() == doctest::Approx(8.0 / 3.0 * G * t));  // isotropic: E = 2 (1 + 1/3) G
  }
}

TEST_CASE("panel: bad input is rejected with the value named, nothing added") {
  panel_model m(1e-6);
  const auto ok = plywood(0.3, 0.2, 0.1);
  auto bad = ok;
  bad.width = -0.25;
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); },
                                      {"panel width", "= -0.25"});
  bad = ok;
  bad.height = 0;
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); },
                                      {"panel height", "= 0"});
  bad = ok;
  bad.thickness = 0;
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); },
                                      {"thickness", "= 0"});
  bad = ok;
  bad.shear_modulus = -1;
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); },
                                      {"shear modulus", "-1"});
  bad = ok;
  bad.density = 0;
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); }, {"density", "= 0"});
  bad = ok;
  bad.cell = 0;
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); },
                                      {"cell size", "= 0"});
  bad = ok;
  bad.cell = 0.5;
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); },
                                      {"cell size", "0.5", "larger panel side"});
  bad = ok;
  bad.kg = -0.01;
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); }, {"kg", "-0.01"});
  bad = ok;
  bad.through = {V(0.35, 0.1)};
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); },
                                      {"through point", "(0.35, 0.1)", "inside the panel"});
  bad = plywood(0.2, 0.05, 0.2);  // one 0.2 x 0.05 cell: a/b = 4
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); },
                                      {"aspect ratio", "= 4", "sqrt(3)"});
  bad = ok;
  bad.modulus_x = 6e9;  // modulus_y missing
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); },
                                      {"modulus_y", "= 0"});
  bad = ok;
  bad.modulus_x = 0.4e9;  // below the square lattice's minimum G
  bad.modulus_y = 3e9;
  expect_error<std::invalid_argument>([&] { edem::build::add_panel(m, bad); },
                                      {"modulus_x", "= 4e+08", "lattice minimum 4999999"});
  CHECK(m.particles().size() == 0);
  CHECK(m.springs<normal>().size() == 0);
}
