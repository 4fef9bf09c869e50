// SPDX-License-Identifier: MIT
// The examples' command-line parser: values, defaults, --help, and errors that name the
// offending argument.
#include <doctest/doctest.h>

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

TEST_CASE("cli: --help prints the options with their defaults") {
  double E = 7.5;
  edem_examples::cli c("prog", "A test.", "results/prog");
  c.option("E_GPa", E, "MOE [GPa]");
  std::ostringstream os;
  args a({"--E_GPa", "1", "--help"});
  CHECK_FALSE(c.parse(a.argc(), a.argv(), os));
  const std::string u = os.str();
  CHECK(u.find("usage: prog") != std::string::npos);
  CHECK(u.find("--E_GPa VALUE") != std::string::npos);
  CHECK(u.find("(default: 1)") != std::string::npos);  // current value as default
  CHECK(u.find("results/prog") != std::string::npos);
}

TEST_CASE("cli: errors name the offending argument") {
  double E = 7.5;
  int n = 1;
  edem_examples::cli c("prog", "A test.", "out");
  c.option("E_GPa", E, "MOE").option("n", n, "count");
  expect_error(c, {"--E"}, "unknown option '--E'");
  expect_error(c, {"--spacing", "1"}, "unknown option '--spacing'");
  expect_error(c, {"--E_GPa"}, "option '--E_GPa' needs a value");
  expect_error(c, {"--E_GPa", "abc"}, "'abc' is not a finite number");
  expect_error(c, {"--E_GPa", "1e999"}, "'1e999' is not a finite number");
  expect_error(c, {"--E_GPa", "7.5x"}, "'7.5x'");
  expect_error(c, {"--n", "2.5"}, "'2.5' is not an integer");
  expect_error(c, {"file.txt"}, "unexpected argument 'file.txt'");
  expect_error(c, {"--out"}, "option '--out' needs a value");
  CHECK_THROWS_AS(c.option("E_GPa", E, "again"), std::logic_error);
}
