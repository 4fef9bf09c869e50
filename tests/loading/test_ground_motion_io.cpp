// SPDX-License-Identifier: MIT
// Ground-motion records: the readers of io/ground_motion.hpp on small files written here
// (values and unit conversions checked against hand-computed numbers), their error messages
// (file, line, what was expected), interpolation, PGA scaling and the synthetic records.
#include <edem/io/ground_motion.hpp>
#include <edem/loading/ground_motion.hpp>
#include <edem/loading/synthetic.hpp>

#include "../support/expect_error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace ld = edem::loading;
namespace eio = edem::io;

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "edem_test_ground_motion";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

}  // namespace

TEST_CASE("ground motion AT2 reader keyed and positional headers") {
  const auto p = write_file("a.AT2",
                            "PEER NGA STRONG MOTION DATABASE RECORD\n"
                            "TEST 1999, STATION, 090\n"
                            "ACCELERATION TIME SERIES IN UNITS OF G\n"
                            "NPTS=    7, DT=   .0050 SEC\r\n"
                            "  .1000E-01  -.2000E-01   0.5\n"
                            "  -1.0 0.25E+00\n"
                            "0 0\n");
  const auto g = eio::read_at2(p);
  REQUIRE(g.accel.size() == 7);
  CHECK(g.name == "a.AT2");
  CHECK(g.time[6] == doctest::Approx(0.03));
  CHECK(g.accel[0] == doctest::Approx(0.01 * 9.80665));
  CHECK(g.accel[3] == doctest::Approx(-9.80665));
  CHECK(g.accel[4] == doctest::Approx(0.25 * 9.80665));
  const auto p2 = write_file("b.AT2", "h\nh\nh\n   4   0.0100   NPTS, DT\n1 2 3 4\n");
  const auto g2 = eio::read_ground_motion(p2, eio::record_format::at2, ld::accel_unit::gal);
  CHECK(g2.time[3] == doctest::Approx(0.03));
  CHECK(g2.accel[3] == doctest::Approx(0.04));
}

TEST_CASE("ground motion AT2 reader errors name file line and expectation") {
  using edem_test::expect_error;
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_at2(write_file("e1.AT2", "h\nh\nh\nNPTS= abc, DT= x\n1 2\n")); },
      {"e1.AT2:4", "expected NPTS and DT"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_at2(write_file("e2.AT2", "h\nh\nh\nNPTS= 5, DT= .01\n1 2\n3\n")); },
      {"e2.AT2:6", "3 values", "NPTS = 5"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_at2(write_file("e3.AT2", "h\nh\nh\nNPTS= 3, DT= .01\n1 nan 2\n")); },
      {"e3.AT2:5", "'nan'", "finite number"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_at2(write_file("e4.AT2", "h\nh\nh\nNPTS= 2, DT= .01\n1 2 3\n")); },
      {"e4.AT2:5", "more values than NPTS"});
  expect_error<eio::ground_motion_error>(  // a huge NPTS is refused, nothing allocated
      [] {
        (void)eio::read_at2(write_file("e5.AT2", "h\nh\nh\nNPTS= 99999999999, DT= .01\n1 2\n"));
      },
      {"e5.AT2:4", "NPTS", "expected an integer"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_at2(write_file("e6.AT2", "h\nh\nh\nNPTS= 2, DT= -1\n1 2\n")); },
      {"DT", "(0, 10]"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_at2(write_file("e7.AT2", "h\nh\n")); }, {"e7.AT2", "4 header lines"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_at2(write_file("e8.AT2", "h\nh\nh\nNPTS= 2, DT= .01\n1e999 2\n")); },
      {"e8.AT2:5", "1e999"});
  expect_error<eio::ground_motion_error>([] { (void)eio::read_at2("/nonexistent/x.AT2"); },
                                         {"x.AT2", "cannot open"});
}

TEST_CASE("ground motion K-NET reader applies scale factor and removes mean") {
  std::string text =
      "Origin Time       2011/03/11 14:46:00\n"
      "Lat.              38.103\n"
      "Station Code      MYG004\n"
      "Sampling Freq(Hz) 100Hz\n"
      "Duration Time(s)  0.08\n"
      "Dir.              N-S\n"
      "Scale Factor      3920(gal)/6182761\n"
      "Max. Acc. (gal)   1.0\n"
      "Memo.\n"
      "  1000  2000  3000  4000  5000  6000  7000  8000\n"
      "  9000\n";
  const auto g = eio::read_knet(write_file("k.NS", text));
  REQUIRE(g.accel.size() == 9);
  const double f = 3920.0 / 6182761.0;  // gal per count
  const double mean = 5000 * f;
  for (int k = 0; k < 9; ++k)
    CHECK(g.accel[static_cast<std::size_t>(k)] ==
          doctest::Approx(((k + 1) * 1000 * f - mean) * 0.01));
  CHECK(g.time[8] == doctest::Approx(0.08));
  using edem_test::expect_error;
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_knet(write_file("k2.NS", "Sampling Freq(Hz) 100Hz\nMemo.\n1 2 3\n")); },
      {"k2.NS", "Scale Factor"});
  expect_error<eio::ground_motion_error>(
      [] {
        (void)eio::read_knet(
            write_file("k3.NS", "Sampling Freq(Hz) 100Hz\nScale Factor 3920/6182761\n1 2\n"));
      },
      {"k3.NS:2", "(gal)/"});
  expect_error<eio::ground_motion_error>(
      [] {
        (void)eio::read_knet(
            write_file("k4.NS", "Sampling Freq(Hz) 100Hz\nScale Factor 3920(gal)/1\n1 2 x3\n"));
      },
      {"k4.NS:3", "'x3'"});
  expect_error<std::invalid_argument>(
      [] { (void)eio::read_ground_motion("k.NS", eio::record_format::knet, ld::accel_unit::g); },
      {"gal"});
}

TEST_CASE("ground motion JMA CSV reader three components and unit") {
  const std::string text =
      " SITE CODE= 47772\n"
      " LAT.= 34.683\n"
      " SAMPLING RATE= 100Hz\n"
      " UNIT  = gal\n"
      " INITIAL TIME = 1995 01 17 05 46 47\n"
      " NS,EW,UD\n"
      "1.0,2.0,3.0\n"
      "-4.5, 5.5 ,6.5\n"
      "7,8,9\n";
  const auto p = write_file("jma.csv", text);
  const auto ns = eio::read_jma_csv(p, eio::jma_component::ns);
  const auto ew = eio::read_jma_csv(p, eio::jma_component::ew);
  const auto ud = eio::read_ground_motion(p, eio::record_format::jma, {}, eio::jma_component::ud);
  REQUIRE(ns.accel.size() == 3);
  CHECK(ns.accel[1] == doctest::Approx(-0.045));
  CHECK(ew.accel[1] == doctest::Approx(0.055));
  CHECK(ud.accel[2] == doctest::Approx(0.09));
  CHECK(ns.time[2] == doctest::Approx(0.02));
  const auto in_g = eio::read_jma_csv(p, eio::jma_component::ns, ld::accel_unit::g);
  CHECK(in_g.accel[0] == doctest::Approx(9.80665));
  using edem_test::expect_error;
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_jma_csv(write_file("j2.csv", " SAMPLING RATE= 100Hz\n1,2,3\n4,5\n")); },
      {"j2.csv:3", "three comma-separated numbers"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_jma_csv(write_file("j3.csv", "NS,EW,UD\n1,2,3\n4,5,6\n")); },
      {"j3.csv", "SAMPLING RATE"});
  expect_error<eio::ground_motion_error>(
      [] {
        (void)eio::read_jma_csv(
            write_file("j4.csv", "SAMPLING RATE= 100Hz\nUNIT = furlong\n1,2,3\n4,5,6\n"));
      },
      {"j4.csv:2", "UNIT = gal"});
}

TEST_CASE("ground motion plain reader header separators and errors") {
  const auto p = write_file("p.txt",
                            "time_s, accel_g\n"
                            "# comment\n"
                            "0.0, 0.1\n"
                            "0.01 0.2\n"
                            "\n"
                            "0.03;\t-0.4\n");
  const auto g = eio::read_plain(p, ld::accel_unit::g);
  REQUIRE(g.accel.size() == 3);
  CHECK(g.time[2] == doctest::Approx(0.03));
  CHECK(g.accel[2] == doctest::Approx(-0.4 * 9.80665));
  const auto g2 = eio::read_plain(write_file("p2.txt", "0 1\n1 2\n"), ld::accel_unit::m_per_s2);
  CHECK(g2.accel[1] == 2.0);
  using edem_test::expect_error;
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_plain(write_file("p3.txt", "t a\n0 1\n0 2\n"), ld::accel_unit::g); },
      {"p3.txt:3", "strictly increasing"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_plain(write_file("p4.txt", "0 1\n1 2 3\n"), ld::accel_unit::g); },
      {"p4.txt:2", "3 fields", "expected 2"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_plain(write_file("p5.txt", "t a\nx y\n"), ld::accel_unit::g); },
      {"p5.txt:2", "time 'x'"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_plain(write_file("p6.txt", "t a\n0 1\n"), ld::accel_unit::g); },
      {"p6.txt", "1 acceleration samples", "at least 2"});
  expect_error<eio::ground_motion_error>(
      [] { (void)eio::read_plain(write_file("p7.txt", "0,,1\n1,2\n"), ld::accel_unit::g); },
      {"p7.txt:1", "3 fields"});
  expect_error<std::invalid_argument>(
      [] { (void)eio::read_ground_motion("p.txt", eio::record_format::plain); }, {"explicit unit"});
  expect_error<std::invalid_argument>([] { (void)eio::parse_record_format("xls"); },
                                      {"'xls'", "at2"});
  expect_error<std::invalid_argument>([] { (void)ld::parse_accel_unit("ft/s2"); },
                                      {"'ft/s2'", "gal"});
  CHECK(ld::parse_accel_unit("GAL") == ld::accel_unit::gal);
}

TEST_CASE("ground motion interpolation scaling and synthetic records") {
  const auto g = ld::uniform_record("r", 0.1, {0.0, 1.0, -1.0, 3.0});
  const ld::interpolated_record r(g);
  CHECK(r.uniform());
  CHECK(r(0.05) == doctest::Approx(0.5));
  CHECK(r(0.15) == doctest::Approx(0.0));
  CHECK(r(0.3) == doctest::Approx(3.0));
  CHECK(r(0.31) == 0.0);  // ground at rest after the record
  CHECK(r(-0.01) == 0.0);
  ld::ground_motion nu{"nu", {0.0, 0.1, 0.5}, {0.0, 1.0, 5.0}};
  const ld::interpolated_record rn(nu);
  CHECK_FALSE(rn.uniform());
  CHECK(rn(0.3) == doctest::Approx(3.0));
  CHECK(ld::pga(g) == 3.0);
  CHECK(ld::pga(ld::scaled_to_pga(g, 4.5)) == doctest::Approx(4.5));
  CHECK(ld::scaled_to_pga(g, 4.5).accel[2] == doctest::Approx(-1.5));
  const auto f = ld::ground_acceleration<double, 2>(g, 0, 2.0);
  CHECK(f(0.05)[0] == doctest::Approx(1.0));
  CHECK(f(0.05)[1] == 0.0);
  using edem_test::expect_error;
  expect_error<std::invalid_argument>(
      [] {
        (void)ld::scaled_to_pga(ld::uniform_record("z", 0.1, {0.0, 0.0}), 1.0);
      },
      {"PGA", "> 0"});
  expect_error<std::invalid_argument>(
      [] {
        ld::validate(ld::ground_motion{"bad", {0.0, 0.0}, {1.0, 2.0}});
      },
      {"time[1]", "> time[0]"});
  // ground displacement of a constant acceleration a: a t^2 / 2 exactly
  const auto k =
      ld::ground_displacement(ld::uniform_record("c", 0.01, std::vector<double>(101, 2.0)));
  CHECK(k.displacement.back() == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(k.velocity.back() == doctest::Approx(2.0).epsilon(1e-12));

  const auto s = ld::sine_pulse(2.0, 0.5, 2, 0.01, 1.0);
  CHECK(ld::duration(s) == doctest::Approx(2.0));
  CHECK(s.accel[12] == doctest::Approx(2.0 * std::sin(2 * 3.141592653589793 * 0.12 / 0.5)));
  CHECK(s.accel[150] == 0.0);
  const auto rk = ld::ricker(3.0, 2.0, 2.0, 0.005);
  CHECK(ld::pga(rk) == doctest::Approx(3.0));
  CHECK(rk.accel[150] == doctest::Approx(3.0));  // at t0 = 1.5 / f = 0.75 s
  const auto n1 = ld::filtered_noise(2.0, 20.0, 0.01, 42);
  const auto n2 = ld::filtered_noise(2.0, 20.0, 0.01, 42);
  const auto n3 = ld::filtered_noise(2.0, 20.0, 0.01, 43);
  CHECK(ld::pga(n1) == doctest::Approx(2.0));
  CHECK(n1.accel == n2.accel);
  CHECK(n1.accel != n3.accel);
  double mean = 0;
  for (const double a : n1.accel) mean += a;
  CHECK(std::abs(mean / static_cast<double>(n1.accel.size())) < 0.1);
  expect_error<std::invalid_argument>([] { (void)ld::sine(1.0, 0.05, 1.0, 0.01); },
                                      {"period / 10"});
}
