// SPDX-License-Identifier: MIT
#include <doctest/doctest.h>

#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "edem/io/vtk.hpp"
#include "io_test_util.hpp"

namespace fs = std::filesystem;
using edem::io::pvd_collection;
using edem::io::vtk_polydata;
using edem::io::test::attribute;
using edem::io::test::count_occurrences;
using edem::io::test::data_array_tokens;
using edem::io::test::read_file;
using edem::io::test::temp_dir;
using edem::io::test::xml_structure_problem;

namespace {
using strings = std::vector<std::string>;

// Three particles in 2D joined by two springs.
vtk_polydata small_model() {
  vtk_polydata m(std::vector<double>{0.0, 0.0, 1.0, 0.0, 0.5, 0.25}, 2);
  m.set_lines(std::vector<int>{0, 1, 1, 2});
  return m;
}
}  // namespace

TEST_CASE("io: vtk_polydata writes points / verts / lines and data arrays") {
  vtk_polydata m = small_model();
  m.add_point_scalars("mass", std::vector<double>{1.0, 2.0, 0.1});
  m.add_point_vectors("displacement", std::vector<double>{0, 0, 0.5, -0.25, 1e-300, 0}, 2);
  m.add_point_ints("id", std::vector<int>{7, 8, 9});
  m.add_line_scalars("force", std::vector<double>{10.0, -2.5});
  m.add_line_ints("broken", std::vector<int>{0, 1});
  const std::string doc = m.render();
  CAPTURE(doc);
  CHECK(xml_structure_problem(doc, "VTKFile").empty());
  CHECK(attribute(doc, "<VTKFile", "type") == "PolyData");
  CHECK(attribute(doc, "<Piece", "NumberOfPoints") == "3");
  CHECK(attribute(doc, "<Piece", "NumberOfLines") == "2");
  CHECK(attribute(doc, "<Piece", "NumberOfVerts") == "1");
  CHECK(attribute(doc, "<PointData", "Scalars") == "mass");
  CHECK(attribute(doc, "<PointData", "Vectors") == "displacement");
  CHECK(attribute(doc, "<CellData", "Scalars") == "force");

  CHECK(data_array_tokens(doc, "Points") ==
        strings{"0", "0", "0", "1", "0", "0", "0.5", "0.25", "0"});
  CHECK(data_array_tokens(doc, "mass") == strings{"1", "2", "0.1"});
  CHECK(data_array_tokens(doc, "displacement") ==
        strings{"0", "0", "0", "0.5", "-0.25", "0", "1e-300", "0", "0"});
  CHECK(data_array_tokens(doc, "id") == strings{"7", "8", "9"});
  // Cell data: the particles' vertex cell comes first, then the lines.
  CHECK(data_array_tokens(doc, "force") == strings{"0", "10", "-2.5"});
  CHECK(data_array_tokens(doc, "broken") == strings{"0", "0", "1"});
  CHECK(data_array_tokens(doc, "cell_kind") == strings{"0", "1", "1"});
  // connectivity appears twice (Verts, Lines); check both blocks.
  const auto verts = doc.substr(doc.find("<Verts>"), doc.find("</Verts>") - doc.find("<Verts>"));
  const auto lines = doc.substr(doc.find("<Lines>"), doc.find("</Lines>") - doc.find("<Lines>"));
  CHECK(data_array_tokens(verts, "connectivity") == strings{"0", "1", "2"});
  CHECK(data_array_tokens(verts, "offsets") == strings{"3"});
  CHECK(data_array_tokens(lines, "connectivity") == strings{"0", "1", "1", "2"});
  CHECK(data_array_tokens(lines, "offsets") == strings{"2", "4"});
}

TEST_CASE("io: vtk_polydata 3D points / pair lists and line vectors") {
  vtk_polydata m(std::vector<double>{0, 0, 0, 1, 2, 3}, 3);
  m.set_lines(std::vector<std::array<std::size_t, 2>>{{0, 1}});
  m.add_line_vectors("f", std::vector<double>{1, 2}, 2);
  m.add_line_scalars("k", std::vector<double>{5.0}, -1.0);
  const std::string doc = m.render();
  CHECK(xml_structure_problem(doc, "VTKFile").empty());
  CHECK(data_array_tokens(doc, "Points") == strings{"0", "0", "0", "1", "2", "3"});
  CHECK(data_array_tokens(doc, "f") == strings{"0", "0", "0", "1", "2", "0"});
  CHECK(data_array_tokens(doc, "k") == strings{"-1", "5"});
  CHECK(attribute(doc, "<CellData", "Vectors") == "f");

  m.set_lines(std::vector<std::pair<long, long>>{{1, 0}});  // same count as before: allowed
  CHECK(m.n_lines() == 1);
}

TEST_CASE("io: vtk_polydata validates lengths / indices and values") {
  vtk_polydata m = small_model();
  try {
    m.add_point_scalars("temperature", std::vector<double>{1.0, 2.0});
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    CHECK(msg.find("temperature") != std::string::npos);
    CHECK(msg.find("2 values, expected 3") != std::string::npos);
  }
  try {
    m.add_line_scalars("force", std::vector<double>{1.0, 2.0, 3.0});
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("force") != std::string::npos);
  }
  CHECK_THROWS_AS(m.add_line_ints("broken", std::vector<int>{1}), std::invalid_argument);
  CHECK_THROWS_AS(m.add_point_vectors("v", std::vector<double>{1, 2, 3}, 2), std::invalid_argument);
  CHECK_THROWS_AS(m.add_point_vectors("v", std::vector<double>(12, 0.0), 4), std::invalid_argument);
  CHECK_THROWS_AS(m.add_point_scalars(
                      "nan", std::vector<double>{1, std::numeric_limits<double>::quiet_NaN(), 3}),
                  std::invalid_argument);
  m.add_point_scalars("ok", std::vector<double>{1, 2, 3});
  CHECK_THROWS_AS(m.add_point_scalars("ok", std::vector<double>{1, 2, 3}), std::invalid_argument);
  CHECK_THROWS_AS(m.add_line_ints("cell_kind", std::vector<int>{1, 1}), std::invalid_argument);

  CHECK_THROWS_AS(m.set_lines(std::vector<int>{0, 3}),
                  std::invalid_argument);  // index out of range
  CHECK_THROWS_AS(m.set_lines(std::vector<int>{0, -1}), std::invalid_argument);    // negative
  CHECK_THROWS_AS(m.set_lines(std::vector<int>{0, 1, 2}), std::invalid_argument);  // odd count
  m.add_line_ints("broken", std::vector<int>{0, 0});
  CHECK_THROWS_AS(m.set_lines(std::vector<int>{0, 1}),
                  std::invalid_argument);  // would orphan line data

  CHECK_THROWS_AS(vtk_polydata(std::vector<double>{0, 0, 1}, 2), std::invalid_argument);
  CHECK_THROWS_AS(vtk_polydata(std::vector<double>{0, 0}, 1), std::invalid_argument);
  CHECK_THROWS_AS(vtk_polydata(std::vector<double>{0, std::numeric_limits<double>::infinity()}, 2),
                  std::invalid_argument);
}

TEST_CASE("io: vtk_polydata without points or lines is still valid") {
  const vtk_polydata empty(std::vector<double>{}, 3);
  const std::string doc = empty.render();
  CHECK(xml_structure_problem(doc, "VTKFile").empty());
  CHECK(attribute(doc, "<Piece", "NumberOfPoints") == "0");
  CHECK(attribute(doc, "<Piece", "NumberOfVerts") == "0");

  const vtk_polydata particles(std::vector<double>{0, 0, 1, 1}, 2);
  const std::string d2 = particles.render();
  CHECK(attribute(d2, "<Piece", "NumberOfLines") == "0");
  CHECK(d2.find("cell_kind") == std::string::npos);
}

TEST_CASE("io: pvd_collection lists every snapshot and stays valid after each one") {
  temp_dir dir;
  const fs::path out = dir / "run";
  edem::io::ensure_directory(out);
  pvd_collection pvd(out / "wall.pvd");
  CHECK(xml_structure_problem(read_file(out / "wall.pvd"), "VTKFile").empty());
  CHECK(count_occurrences(read_file(out / "wall.pvd"), "<DataSet") == 0);

  const std::vector<double> times{0.0, 0.5, 1.25};
  for (std::size_t i = 0; i < times.size(); ++i) {
    const fs::path vtp = out / ("wall_" + std::to_string(i) + ".vtp");
    small_model().save(vtp);
    pvd.add(times[i], vtp);
    const std::string doc = read_file(out / "wall.pvd");
    CHECK(xml_structure_problem(doc, "VTKFile").empty());
    CHECK(count_occurrences(doc, "<DataSet") == i + 1);
    for (std::size_t j = 0; j <= i; ++j) {
      CHECK(doc.find("file=\"wall_" + std::to_string(j) + ".vtp\"") != std::string::npos);
    }
  }
  const std::string doc = read_file(out / "wall.pvd");
  CHECK(attribute(doc, "<VTKFile", "type") == "Collection");
  CHECK(doc.find("timestep=\"1.25\"") != std::string::npos);
  CHECK(pvd.entries().size() == 3);
  CHECK(pvd.entries()[1].file == "wall_1.vtp");

  pvd.add(2.0, out / "sub" / "x.vtp");
  CHECK(pvd.entries().back().file == "sub/x.vtp");
  CHECK_THROWS_AS(pvd.add(std::numeric_limits<double>::quiet_NaN(), out / "y.vtp"),
                  std::invalid_argument);
  CHECK(pvd.entries().size() == 4);
  // Only the collection and the snapshots remain: no temporary files.
  CHECK(dir.entries() == strings{"run"});
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
    ++files;
  }
  CHECK(files == 4);
}
