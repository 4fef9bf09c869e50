// SPDX-License-Identifier: MIT
// io::write_vtk on a small model, checked line by line against a file written out by hand.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "edem/damping/none.hpp"
#include "edem/integrators/central_difference.hpp"
#include "edem/io/model_vtk.hpp"
#include "edem/kinematics/angular.hpp"
#include "edem/kinematics/axial.hpp"
#include "edem/laws/linear.hpp"
#include "edem/model/model.hpp"
#include "io_test_util.hpp"

namespace {
using normal = edem::spring<edem::axial, edem::linear>;
using rotational = edem::spring<edem::angular, edem::linear>;
using model_t =
    edem::model<double, 2, edem::no_damping, edem::central_difference, normal, rotational>;
using V = edem::vec<double, 2>;

// Particles 0 (0,0) 1 kg, 1 (1,0) 2 kg, 2 (1,1) 0.5 kg; normal springs 0-1 and 1-2, an
// angular spring 0-1-2. Then particle 2 is moved up by 0.5 m, particle 1 given a velocity,
// the spring 1-2 marked broken and the spring 0-1 given a force of 2.5 N (as the kernel
// would leave them after a step), so that every array has a value other than 0.
model_t three_particles() {
  model_t m(1e-3);
  m.add_particle(V(0.0, 0.0), 1.0);
  m.add_particle(V(1.0, 0.0), 2.0);
  m.add_particle(V(1.0, 1.0), 0.5);
  m.add<normal>({0, 1}, {100.0});
  m.add<normal>({1, 2}, {100.0});
  m.add<rotational>({0, 1, 2}, {1.0});
  m.set_position(2, V(1.0, 1.5));
  m.set_velocity(1, V(0.25, -0.5));
  auto& st = edem::detail::model_access::springs<normal>(m);  // planted kernel output
  st.broken[1] = 1;
  st.force[0] = 2.5;
  return m;
}
}  // namespace

TEST_CASE("io: write_vtk writes every particle and every spring store of a model") {
  edem::io::test::temp_dir dir;
  const model_t m = three_particles();
  edem::io::write_vtk(m, dir / "model.vtk");
  // 3 vertex cells of 2 ints each, 2 lines of 3 ints and 1 poly-line of 4: 6 cells, 16 ints.
  const std::string expected =
      "# vtk DataFile Version 3.0\n"
      "edem model: 3 particles, 3 springs\n"
      "ASCII\n"
      "DATASET UNSTRUCTURED_GRID\n"
      "POINTS 3 double\n"
      "0 0 0\n"
      "1 0 0\n"
      "1 1.5 0\n"
      "CELLS 6 16\n"
      "1 0\n"
      "1 1\n"
      "1 2\n"
      "2 0 1\n"
      "2 1 2\n"
      "3 0 1 2\n"
      "CELL_TYPES 6\n"
      "1\n1\n1\n3\n3\n4\n"
      "CELL_DATA 6\n"
      "SCALARS cell_kind int 1\nLOOKUP_TABLE default\n"
      "0\n0\n0\n1\n1\n1\n"
      "SCALARS store int 1\nLOOKUP_TABLE default\n"
      "-1\n-1\n-1\n0\n0\n1\n"
      "SCALARS broken int 1\nLOOKUP_TABLE default\n"
      "0\n0\n0\n0\n1\n0\n"
      "SCALARS force double 1\nLOOKUP_TABLE default\n"
      "0\n0\n0\n2.5\n0\n0\n"
      "POINT_DATA 3\n"
      "VECTORS displacement double\n"
      "0 0 0\n"
      "0 0 0\n"
      "0 0.5 0\n"
      "VECTORS velocity double\n"
      "0 0 0\n"
      "0.25 -0.5 0\n"
      "0 0 0\n"
      "SCALARS mass double 1\nLOOKUP_TABLE default\n"
      "1\n2\n0.5\n";
  CHECK(edem::io::test::read_file(dir / "model.vtk") == expected);
  CHECK(dir.entries() == std::vector<std::string>{"model.vtk"});
}

TEST_CASE("io: write_vtk refuses a non-finite value and leaves no file") {
  edem::io::test::temp_dir dir;
  model_t m = three_particles();
  // a state the model's mutators refuse (set_velocity wants finite components), as a
  // diverged run leaves it
  edem::detail::model_access::particles(m).set_velocity(
      0, V(std::numeric_limits<double>::quiet_NaN(), 0.0));
  CHECK_THROWS_AS(edem::io::write_vtk(m, dir / "model.vtk"), std::invalid_argument);
  CHECK(dir.entries().empty());
}
