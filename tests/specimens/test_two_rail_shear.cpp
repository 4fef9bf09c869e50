// SPDX-License-Identifier: MIT
// Two-rail shear specimen (docs/method.md section 6.2): the lattice's simulated shear modulus
// against the input G. In the middle of the shear zone the panel is in pure shear, where
// only the diagonals stretch and G t = 2 kd a b / (a^2 + b^2) (= kd for square cells) holds
// exactly; what remains is the free ends' boundary layer leaking into the middle region
// (exponentially small in length / gap: ~5e-5 at 600 x 150 mm) and the convergence
// tolerance. The test's nominal reading F / (L t) carries the end effect (the shear stress
// vanishes at the free ends) and must lie below G, approaching it as the zone gets longer.
#include <doctest/doctest.h>

#include <edem/specimens/two_rail_shear.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace {
using rail_params = edem::specimens::two_rail_shear_params<double>;
}

TEST_CASE("two-rail shear: default specimen recovers G within 2 % (in fact 1e-3)") {
  const rail_params p;  // 8.9 mm, G 0.5 GPa, 600 x 150 mm, 25 mm cells
  const auto r = edem::specimens::run_two_rail_shear(p);
  CHECK(r.converged);
  CHECK(r.nx == 24);
  CHECK(r.ny == 6);
  CHECK(r.kd == doctest::Approx(0.5e9 * 0.0089));  // kd = G t: 4.45e6 N/m
  CHECK(r.kg_lattice == doctest::Approx(0.0089));
  CAPTURE(r.rel_error);
  CHECK(std::abs(r.rel_error) < 0.02);
  CHECK(std::abs(r.rel_error) < 1e-3);
  CHECK(r.gamma_mid == doctest::Approx(0.002).epsilon(0.01));
  CHECK(r.rail_displacement == doctest::Approx(0.002 * 0.15));
  // nominal reading: below G by the end effect
  CHECK(r.g_nominal < 0.98 * 0.5e9);
  CHECK(r.g_nominal > 0.85 * 0.5e9);
}

TEST_CASE("two-rail shear: the end effect of the nominal reading shrinks with length") {
  rail_params p;
  p.length = 1.2;
  const auto r = edem::specimens::run_two_rail_shear(p);
  const auto r0 = edem::specimens::run_two_rail_shear(rail_params{});
  CHECK(r.converged);
  CHECK(std::abs(r.rel_error) < 1e-4);
  CHECK(r.g_nominal > r0.g_nominal);
  CHECK(r.g_nominal < 0.5e9);
  // a boundary layer of fixed width: the deficit 1 - G_nom/G roughly halves
  CHECK((1 - r.g_nominal / 0.5e9) / (1 - r0.g_nominal / 0.5e9) ==
        doctest::Approx(0.5).epsilon(0.2));
}

TEST_CASE("two-rail shear: rectangular cells and the orthotropic edge rule keep G") {
  rail_params p;
  p.length = 0.64;  // 0.64 / 0.03 -> 22 cells of 29.09 mm; gap 0.15 / 0.03 = 5 cells of 30 mm
  p.cell = 0.03;
  const auto r = edem::specimens::run_two_rail_shear(p);
  CHECK(r.converged);
  CHECK(r.cell_x != doctest::Approx(r.cell_y));
  CHECK(r.kg_lattice == doctest::Approx(0.0089 * (r.cell_x * r.cell_x + r.cell_y * r.cell_y) /
                                        (2 * r.cell_x * r.cell_y)));
  CHECK(std::abs(r.rel_error) < 1e-3);
  rail_params q;
  q.modulus_x = 6e9;  // Pa: plywood-like in-plane moduli instead of the isotropic rule
  q.modulus_y = 3e9;
  const auto o = edem::specimens::run_two_rail_shear(q);
  CHECK(o.converged);
  CHECK(o.kx == doctest::Approx(6e9 * 0.0089 - 0.5e9 * 0.0089));  // kx = C11 t - kd
  CHECK(std::abs(o.rel_error) < 1e-3);
}

TEST_CASE("two-rail shear: kg calibration recovers the lattice relation kg = t") {
  const auto c = edem::specimens::calibrate_kg(rail_params{}, {0.4e9, 0.6e9}, {0.9, 1.1});
  CHECK(c.trials.size() == 4);
  for (const auto& t : c.trials) CHECK(t.converged);
  CHECK(c.kg_lattice == doctest::Approx(0.0089));
  CHECK(c.kg == doctest::Approx(0.0089).epsilon(1e-3));
}

TEST_CASE("two-rail shear: bad parameters are rejected with the value named") {
  rail_params p;
  p.gap = -0.125;
  try {
    edem::specimens::two_rail_shear<double> s(p);
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    CHECK(msg.find("gap") != std::string::npos);
    CHECK(msg.find("= -0.125") != std::string::npos);
  }
  p = rail_params{};
  p.cell = 0.1;  // 0.15 / 0.1 -> 2 rows: allowed; 0.15 -> 1 row: rejected
  CHECK_NOTHROW(edem::specimens::two_rail_shear<double>{p});
  p.cell = 0.15;
  CHECK_THROWS_AS(edem::specimens::two_rail_shear<double>{p}, std::invalid_argument);
}
