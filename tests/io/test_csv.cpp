// SPDX-License-Identifier: MIT
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "edem/io/csv.hpp"
#include "io_test_util.hpp"

namespace fs = std::filesystem;
using edem::io::csv_writer;
using edem::io::read_csv_numeric;
using edem::io::test::read_file;
using edem::io::test::temp_dir;
using edem::io::test::write_plain;

namespace {

// Bitwise equality, so -0.0 vs 0.0 and NaN payload-free comparisons are exact.
bool same_double(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b && std::signbit(a) == std::signbit(b);
}

const std::vector<double> tricky{0.1,
                                 1e-300,
                                 -0.0,
                                 1.0 / 3.0,
                                 2.0 / 3.0,
                                 5e-324,  // smallest subnormal
                                 std::numeric_limits<double>::max(),
                                 -1.5e10,
                                 3.141592653589793,
                                 std::nextafter(1.0, 2.0),
                                 123456789.123456789,
                                 0.0};

}  // namespace

TEST_CASE("io: csv round-trips doubles exactly") {
  temp_dir dir;
  const fs::path p = dir / "curve.csv";
  {
    csv_writer w(p, {"value", "neg", "index"}, 5);
    for (std::size_t i = 0; i < tricky.size(); ++i) {
      const std::vector<double> r{tricky[i], -tricky[i], static_cast<double>(i)};
      w.row(r);
    }
    w.row(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), -1);
    w.close();
    CHECK(w.rows_written() == tricky.size() + 1);
  }
  const auto t = read_csv_numeric(p);
  REQUIRE(t.header == std::vector<std::string>{"value", "neg", "index"});
  REQUIRE(t.rows.size() == tricky.size() + 1);
  for (std::size_t i = 0; i < tricky.size(); ++i) {
    CAPTURE(i);
    CHECK(same_double(t.rows[i][0], tricky[i]));
    CHECK(same_double(t.rows[i][1], -tricky[i]));
    CHECK(t.rows[i][2] == static_cast<double>(i));
  }
  CHECK(std::isnan(t.rows.back()[0]));
  CHECK(t.rows.back()[1] == std::numeric_limits<double>::infinity());
  CHECK(t.rows.back()[2] == -1.0);
  CHECK(t.column("index").size() == tricky.size() + 1);
  CHECK_THROWS_AS((void)t.column("nope"), std::invalid_argument);
}

TEST_CASE("io: csv numbers use the shortest exact form / independent of locale") {
  temp_dir dir;
  const fs::path p = dir / "t.csv";
  edem::io::write_csv_atomic(p, {"x", "y"},
                             {{0.1, 1.0 / 3.0, -0.0, 1e-300}, {2.0, 1e21, 1234.5, -7.0}});
  CHECK(read_file(p) == "x,y\n0.1,2\n0.3333333333333333,1e+21\n-0,1234.5\n1e-300,-7\n");
}

TEST_CASE("io: csv_writer writes header at once and flushes every N rows") {
  temp_dir dir;
  const fs::path p = dir / "progress.csv";
  csv_writer w(p, {"step", "u", "F"}, 2);
  CHECK(read_file(p) == "step,u,F\n");
  w.row(1, 0.5, 10.0);
  CHECK(read_file(p) == "step,u,F\n");  // buffered: a killed run loses at most N-1 rows
  w.row(2, 1.0, 20.0);
  CHECK(read_file(p) == "step,u,F\n1,0.5,10\n2,1,20\n");
  w.row({3.0, 1.5, 30.0});
  CHECK(read_csv_numeric(p).rows.size() == 2);
  w.close();
  CHECK(read_csv_numeric(p).rows.size() == 3);
  w.close();  // second close is harmless
  CHECK_THROWS_AS(w.row(4, 2.0, 40.0), std::logic_error);
}

TEST_CASE("io: csv_writer integers beyond 2^53 and bools are written exactly") {
  temp_dir dir;
  const fs::path p = dir / "ints.csv";
  {
    csv_writer w(p, {"big", "flag"});
    w.row(std::int64_t{9007199254740993}, true);
  }  // destructor flushes
  CHECK(read_file(p) == "big,flag\n9007199254740993,1\n");
}

TEST_CASE("io: csv_writer checks the column count and names") {
  temp_dir dir;
  csv_writer w(dir / "a.csv", {"t", "u"});
  try {
    w.row(1.0, 2.0, 3.0);
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    CHECK(msg.find("a.csv") != std::string::npos);
    CHECK(msg.find("3 values, expected 2") != std::string::npos);
  }
  const std::vector<double> one{1.0};
  CHECK_THROWS_AS(w.row(one), std::invalid_argument);
  CHECK_THROWS_AS(csv_writer(dir / "b.csv", {"force, kN"}), std::invalid_argument);
  CHECK_THROWS_AS(csv_writer(dir / "c.csv", {}), std::invalid_argument);
  CHECK_THROWS_AS(csv_writer(dir / "d.csv", {"x"}, 0), std::invalid_argument);
  CHECK_THROWS_AS(csv_writer(dir / "missing" / "e.csv", {"x"}), std::runtime_error);
}

TEST_CASE("io: write_csv_atomic validates column lengths") {
  temp_dir dir;
  const fs::path p = dir / "bad.csv";
  try {
    edem::io::write_csv_atomic(p, {"u", "F"}, {{1.0, 2.0}, {3.0}});
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("'F' has 1 values, expected 2") != std::string::npos);
  }
  CHECK_THROWS_AS(edem::io::write_csv_atomic(p, {"u", "F"}, {{1.0}}), std::invalid_argument);
  CHECK_FALSE(fs::exists(p));
  CHECK(dir.entries().empty());
}

TEST_CASE("io: read_csv_numeric names file and line of malformed rows") {
  temp_dir dir;
  const fs::path p = dir / "broken.csv";
  auto message_for = [&](const std::string& text) -> std::string {
    write_plain(p, text);
    try {
      (void)read_csv_numeric(p);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no exception";
  };
  std::string msg = message_for("a,b\n1,2\n3,x\n");
  CHECK(msg.find("broken.csv") != std::string::npos);
  CHECK(msg.find("line 3") != std::string::npos);
  CHECK(msg.find("'x'") != std::string::npos);

  msg = message_for("a,b\n1,2,3\n");
  CHECK(msg.find("line 2") != std::string::npos);
  CHECK(msg.find("3 fields, expected 2") != std::string::npos);

  msg = message_for("a,b\n1,2\n\n3,4\n");
  CHECK(msg.find("line 3") != std::string::npos);

  CHECK(message_for("a\n1e999\n").find("out of double range") != std::string::npos);
  CHECK(message_for("a\n1.5abc\n").find("line 2") != std::string::npos);
  CHECK(message_for("").find("empty") != std::string::npos);

  // Tolerated: CRLF, spaces, '+', trailing blank lines.
  write_plain(p, "a, b\r\n +1.5 , -2\r\n\n\n");
  const auto t = read_csv_numeric(p);
  CHECK(t.header == std::vector<std::string>{"a", "b"});
  REQUIRE(t.rows.size() == 1);
  CHECK(t.rows[0] == std::vector<double>{1.5, -2.0});

  CHECK_THROWS_AS(read_csv_numeric(dir / "absent.csv"), std::runtime_error);
}
