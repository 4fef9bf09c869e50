// SPDX-License-Identifier: MIT
// The examples' command-line parser (edem_examples/cli.hpp, on CLI11): values, defaults, --help,
// ranges, words, flags, a positional argument, and errors that name the offending option
// and the value as typed.
#include <doctest/doctest.h>

// edem_examples/cli.hpp is the examples' and needs CLI11 (Debian libcli11-dev); without it there is
// nothing to test.
#if __has_include(<CLI/CLI.hpp>)
#include <edem_examples/cli.hpp>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {
struct args {
  std::vector<std::string> v;
  std::vector<const char*> p;
  explicit args(std::vector<std::string> a) : v(std::move(a)) {
    p.push_back("prog");
    for (const auto& s : v) p.push_back(s.c_str());
  }
  [[nodiscard]] int argc() const { return static_cast<int>(p.size()); }
  [[nodiscard]] const char* const* argv() const { return p.data(); }
};

void expect_error(edem_examples::cli& c, std::vector<std::string> a, const char* fragment) {
  args x(std::move(a));
  try {
    c.parse(x.argc(), x.argv());
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    CAPTURE(msg);
    CHECK(msg.find(fragment) != std::string::npos);
  }
}
}  // namespace

TEST_CASE("cli: values, key=value, defaults and --out") {
  double E = 7.5, load = 10;
  int n = 3;
  edem_examples::cli c("prog", "A test.", "results/prog");
  c.option("E_GPa", E, "MOE [GPa]").option("load_kN", load, "load [kN]").option("n", n, "count");
  args a({"--E_GPa", "9", "--n=5", "--out", "/tmp/x"});
  CHECK(c.parse(a.argc(), a.argv()));
  CHECK(E == 9.0);
  CHECK(load == 10.0);
  CHECK(n == 5);
  CHECK(c.out() == "/tmp/x");
  args b({"--load_kN=2.5e1"});
  CHECK(c.parse(b.argc(), b.argv()));
  CHECK(load == 25.0);
}

TEST_CASE("cli: --help prints the options, their defaults, ranges and the exit codes") {
  double E = 7.5;
  edem_examples::cli c("prog", "A test.", "results/prog");
  c.option("E_GPa", E, "MOE [GPa]", edem_examples::cli::greater(0));
  std::ostringstream os;
  args a({"--E_GPa", "1", "--help"});
  CHECK_FALSE(c.parse(a.argc(), a.argv(), os));
  const std::string u = os.str();
  CAPTURE(u);
  CHECK(u.find("prog") != std::string::npos);
  CHECK(u.find("A test.") != std::string::npos);
  CHECK(u.find("--E_GPa") != std::string::npos);
  CHECK(u.find("7.5") != std::string::npos);  // the default as registered
  CHECK(u.find("> 0") != std::string::npos);
  CHECK(u.find("results/prog") != std::string::npos);
  CHECK(u.find("Exit codes: 0 success; 2 bad input") != std::string::npos);
}

TEST_CASE("cli: errors name the offending argument and the value as typed") {
  double E = 7.5;
  int n = 1;
  edem_examples::cli c("prog", "A test.", "out");
  c.option("E_GPa", E, "MOE").option("n", n, "count");
  expect_error(c, {"--E"}, "not expected: --E");
  expect_error(c, {"--spacing", "1"}, "--spacing");
  expect_error(c, {"--E_GPa"}, "--E_GPa: 1 required");
  expect_error(c, {"--E_GPa", "abc"}, "--E_GPa: 'abc' is not a finite number");
  expect_error(c, {"--E_GPa", "1e999"}, "--E_GPa: '1e999' is not a finite number");
  expect_error(c, {"--E_GPa", "nan"}, "'nan' is not a finite number");
  expect_error(c, {"--E_GPa", "7.5x"}, "'7.5x'");
  expect_error(c, {"--n", "2.5"}, "--n: '2.5' is not an integer");
  expect_error(c, {"--n", "99999999999"}, "'99999999999' is not an integer");
  expect_error(c, {"file.txt"}, "not expected: file.txt");
  expect_error(c, {"--out"}, "--out");
  expect_error(c, {"--out="}, "--out");
  CHECK_THROWS_AS(c.option("E_GPa", E, "again"), std::logic_error);
  CHECK_THROWS_AS(c.option("out", E, "reserved"), std::logic_error);
}

TEST_CASE("cli: ranges accept their ends as stated and refuse beyond, in the option's unit") {
  using edem_examples::cli;
  double d3 = 15, h = 0.01, zeta = 0.05;
  int count = 2;
  cli c("prog", "A test.", "out");
  c.option("d3-mm", d3, "slip [mm]", cli::greater(0))
      .option("h", h, "damping factor h [-]", cli::within(0, 0.05).because("drag"))
      .option("zeta", zeta, "damping ratio", cli::below(0, 1))
      .option("count", count, "a count", cli::at_least(1));
  // the ends: closed ends are accepted, open ones refused
  args ok({"--d3-mm", "1e-300", "--h", "0", "--zeta", "0", "--count", "1"});
  CHECK(c.parse(ok.argc(), ok.argv()));
  CHECK(d3 == 1e-300);
  CHECK(h == 0.0);
  CHECK(count == 1);
  args top({"--h", "0.05", "--zeta", "0.999"});
  CHECK(c.parse(top.argc(), top.argv()));
  CHECK(h == 0.05);
  CHECK(zeta == 0.999);
  expect_error(c, {"--d3-mm", "0"}, "--d3-mm: 0 is out of range: expected > 0 [mm]");
  expect_error(c, {"--d3-mm", "-5"}, "--d3-mm: -5 is out of range: expected > 0 [mm]");
  expect_error(c, {"--d3-mm=-0.0"}, "--d3-mm: -0.0 is out of range");  // as typed
  expect_error(c, {"--h", "0.0500001"},
               "--h: 0.0500001 is out of range: expected [0, 0.05] (drag)");
  expect_error(c, {"--h", "-1e-9"}, "--h: -1e-9 is out of range");
  expect_error(c, {"--zeta", "1"}, "--zeta: 1 is out of range: expected [0, 1)");
  expect_error(c, {"--count", "0"}, "--count: 0 is out of range: expected >= 1");
}

TEST_CASE("cli: words, text, flags and a positional argument") {
  using edem_examples::cli;
  std::string tie = "rod", format, record;
  bool resume = false;
  cli c("prog", "A test.", "out");
  c.option("tie-rod", tie, "restraint", {"rod", "roller"})
      .text("format", format, "record format")
      .flag("resume", resume, "continue")
      .positional("RECORD", record, "a record file");
  args none({});
  CHECK(c.parse(none.argc(), none.argv()));
  CHECK_FALSE(c.given("format"));
  CHECK_FALSE(c.given("RECORD"));
  CHECK_FALSE(resume);
  args a({"rec.txt", "--tie-rod", "roller", "--resume", "--format=plain"});
  CHECK(c.parse(a.argc(), a.argv()));
  CHECK(tie == "roller");
  CHECK(resume);
  CHECK(format == "plain");
  CHECK(record == "rec.txt");
  CHECK(c.given("format"));
  CHECK(c.given("RECORD"));
  expect_error(c, {"--tie-rod", "rope"}, "--tie-rod: 'rope' is not one of rod|roller");
  expect_error(c, {"a.txt", "b.txt"}, "not expected: b.txt");
}

#endif  // __has_include(<CLI/CLI.hpp>)
