// SPDX-License-Identifier: MIT
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "edem/io/all.hpp"
#include "io_test_util.hpp"

// A run's typical output set written into one directory: every file complete, no temporaries.
TEST_CASE("io: all.hpp writes a complete result directory") {
  edem::io::test::temp_dir dir;
  const auto out = dir.path() / "results";
  edem::io::ensure_directory(out);
  const std::vector<double> u{0.0, 1.0, 2.0};
  const std::vector<double> f{0.0, 1.5, 1.25};
  {
    edem::io::csv_writer w(out / "curve.csv", {"u", "F"});
    for (std::size_t i = 0; i < u.size(); ++i) w.row(u[i], f[i]);
  }
  edem::io::write_file_atomic(out / "notes.txt", "u in mm, F in kN\n");
  edem::io::vtk_polydata(std::vector<double>{0, 0, 1, 0}, 2)
      .set_lines(std::vector<int>{0, 1})
      .save(out / "s.vtp");

  const auto csv = edem::io::read_csv_numeric(out / "curve.csv");
  CHECK(csv.column("F") == f);
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(out))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"curve.csv", "notes.txt", "s.vtp"});
}
