// SPDX-License-Identifier: MIT
// The ensemble runner: the same rows on any thread count, stored results reused (and never
// those of another case), failures kept apart, ranges for job arrays, the case file format.
#include <doctest/doctest.h>

#include "../io/io_test_util.hpp"
#include "../support/expect_error.hpp"

#include <edem/ensemble/runner.hpp>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace ens = edem::ensemble;
using edem::io::test::read_file;
using edem::io::test::temp_dir;
using edem::io::test::write_plain;

std::vector<ens::case_spec> make_cases(std::size_t n, const std::string& tag = "v1") {
  std::vector<ens::case_spec> c;
  for (std::size_t k = 0; k < n; ++k)
    c.push_back({"case_" + std::to_string(k), tag + " k=" + std::to_string(k)});
  return c;
}

/// A deterministic floating-point workload whose length varies wildly between cases, like
/// collapsed and standing runs: a damped oscillator stepped explicitly.
ens::row work(std::size_t k) {
  const std::size_t steps = (k % 3 == 0 ? 200000 : 2000) + 100 * k;
  double x = 1.0 + 0.01 * static_cast<double>(k), v = 0, peak = 0;
  const double w2 = 4.0 + static_cast<double>(k), c = 0.01, h = 1e-3;
  for (std::size_t s = 0; s < steps; ++s) {
    v += h * (-w2 * x - c * v);
    x += h * v;
    peak = std::max(peak, std::abs(x));
  }
  ens::row r;
  r.add("k", k).add("x", x).add("v", v).add("peak", peak).add("label", "case" + std::to_string(k));
  return r;
}

/// The case files' text without the run-time line (which differs between runs).
std::string files_without_time(const std::filesystem::path& dir,
                               const std::vector<ens::case_spec>& cases) {
  std::string all;
  for (const auto& c : cases) {
    const std::string t = read_file(ens::case_file(dir, c));
    for (const auto& line : ens::detail::split(t, '\n'))
      if (line.rfind("run_time_s=", 0) != 0) all += line + "\n";
  }
  return all;
}

}  // namespace

TEST_CASE("ensemble row: numbers round-trip exactly as text, NaN is an empty value") {
  const double values[] = {0.1 + 0.2, 1e-300, 4.9e-324, -2.5, 1.0 / 3.0, 123456789.0, -0.0};
  ens::row r;
  for (std::size_t k = 0; k < std::size(values); ++k) r.add("v" + std::to_string(k), values[k]);
  r.add("missing", std::numeric_limits<double>::quiet_NaN())
      .add("n", std::size_t{42})
      .add("flag", true);
  for (std::size_t k = 0; k < std::size(values); ++k) {
    const double back = r.number("v" + std::to_string(k));
    CHECK(std::signbit(back) == std::signbit(values[k]));
    CHECK(back == values[k]);
  }
  CHECK(r.text("missing").empty());
  CHECK(std::isnan(r.number("missing")));
  CHECK(r.text("n") == "42");
  CHECK(r.text("flag") == "1");
  edem_test::expect_error<std::invalid_argument>([&] { (void)r.number("nope"); },
                                                 {"no column 'nope'"});
  edem_test::expect_error<std::invalid_argument>([&] { (void)r.number("flag2"); }, {"flag2"});
  edem_test::expect_error<std::invalid_argument>([&] { r.add("v0", 1.0); }, {"not used before"});
  edem_test::expect_error<std::invalid_argument>([&] { r.add("bad name", 1.0); },
                                                 {"letters, digits"});
  edem_test::expect_error<std::invalid_argument>([&] { r.add("text", "a,b"); }, {"without ','"});
  edem_test::expect_error<std::invalid_argument>([&] { r.add("text", "a\nb"); }, {"line break"});
  ens::row t;
  t.add("word", "abc");
  edem_test::expect_error<std::invalid_argument>([&] { (void)t.number("word"); },
                                                 {"'abc': expected a number"});
}

TEST_CASE("ensemble case file: written and read back, other cases and damaged files refused") {
  temp_dir d;
  const ens::case_spec c{"r001_pga1.5", "wall x|record y|pga 1.5"};
  ens::row r;
  r.add("peak", 0.1 + 0.2)
      .add("collapsed", false)
      .add("empty", std::numeric_limits<double>::quiet_NaN());
  CHECK_FALSE(ens::read_case(d.path(), c).has_value());
  ens::write_case(d.path(), c, r, 1.25);
  const auto back = ens::read_case(d.path(), c);
  REQUIRE(back.has_value());
  CHECK(back->result == r);
  CHECK(back->run_time_s == 1.25);
  CHECK(d.entries() == std::vector<std::string>{"r001_pga1.5.case"});  // no temporary left

  edem_test::expect_error<std::runtime_error>(
      [&] {
        (void)ens::read_case(d.path(), {c.id, "wall x|record y|pga 2"});
      },
      {"r001_pga1.5.case", "another case under the same id", "pga 1.5"});
  const std::string text = read_file(ens::case_file(d.path(), c));
  write_plain(ens::case_file(d.path(), c), text.substr(0, text.size() / 2));
  edem_test::expect_error<std::runtime_error>([&] { (void)ens::read_case(d.path(), c); },
                                              {"not a complete case file"});
  write_plain(ens::case_file(d.path(), c), "hello\n");
  edem_test::expect_error<std::runtime_error>([&] { (void)ens::read_case(d.path(), c); },
                                              {"r001_pga1.5.case"});
}

TEST_CASE("ensemble cases: ids must be valid file names, unique, keys one line") {
  edem_test::expect_error<std::invalid_argument>(
      [] {
        ens::validate_cases({{"a", "1"}, {"a", "2"}});
      },
      {"id = a:", "no other case"});
  edem_test::expect_error<std::invalid_argument>(
      [] {
        ens::validate_cases({{"../x", "1"}});
      },
      {"../x"});
  edem_test::expect_error<std::invalid_argument>([] { ens::validate_cases({{"", "1"}}); }, {"id"});
  edem_test::expect_error<std::invalid_argument>(
      [] {
        ens::validate_cases({{"a", "1\n2"}});
      },
      {"line break"});
  CHECK_NOTHROW(ens::validate_cases({{"r000_pga0.5", "x"}, {"free_vibration", "y"}}));
}

TEST_CASE("ensemble run: the same rows and files with 1, 2 and 3 threads, every case once") {
  const auto cases = make_cases(11);
  std::vector<std::vector<ens::case_outcome>> runs;
  std::vector<std::string> files;
  for (const int threads : {1, 2, 3}) {
    temp_dir d;
    std::mutex m;
    std::multiset<std::size_t> called;
    ens::run_options o;
    o.dir = d / "cases";  // created by the runner
    o.threads = threads;
    auto out = ens::run(
        cases,
        [&](std::size_t k) {
          {
            const std::lock_guard<std::mutex> lock(m);
            called.insert(k);
          }
          return work(k);
        },
        o);
    CHECK(called.size() == cases.size());
    for (std::size_t k = 0; k < cases.size(); ++k) CHECK(called.count(k) == 1);
    for (const auto& c : out) CHECK(c.state == ens::case_state::finished);
    files.push_back(files_without_time(o.dir, cases));
    runs.push_back(std::move(out));
  }
  for (std::size_t r = 1; r < runs.size(); ++r) {
    CHECK(files[r] == files[0]);
    for (std::size_t k = 0; k < cases.size(); ++k) CHECK(runs[r][k].result == runs[0][k].result);
  }
  CHECK(runs[0][3].result == work(3));  // the runner changes nothing of a row
}

TEST_CASE("ensemble run: a rerun runs nothing that is stored, progress counts what ran") {
  temp_dir d;
  const auto cases = make_cases(6);
  std::atomic<int> calls{0};
  const auto fn = [&](std::size_t k) {
    ++calls;
    return work(k);
  };
  ens::run_options o;
  o.dir = d.path();
  o.threads = 2;
  std::vector<ens::progress_info> seen;
  o.on_case_end = [&](const ens::progress_info& p) { seen.push_back(p); };
  const auto first = ens::run(cases, fn, o);
  CHECK(calls == 6);
  REQUIRE(seen.size() == 6);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    CHECK(seen[k].ended == k + 1);
    CHECK(seen[k].to_run == 6);
    CHECK(seen[k].reused == 0);
    CHECK(std::isfinite(seen[k].eta_s));
    CHECK(seen[k].eta_s >= 0);
  }
  CHECK(seen.back().eta_s == 0);

  seen.clear();
  const auto again = ens::run(cases, fn, o);
  CHECK(calls == 6);
  CHECK(seen.empty());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    CHECK(again[k].state == ens::case_state::reused);
    CHECK(again[k].result == first[k].result);
    CHECK(again[k].run_time_s == first[k].run_time_s);
  }
  // the same ids under another key: refused before anything runs
  edem_test::expect_error<std::runtime_error>([&] { (void)ens::run(make_cases(6, "v2"), fn, o); },
                                              {"case_0.case", "another case"});
  CHECK(calls == 6);
}

TEST_CASE("ensemble run: ranges run their cases only, the halves together equal one run") {
  const auto cases = make_cases(7);
  temp_dir whole, halves;
  ens::run_options o;
  o.dir = whole.path();
  const auto all = ens::run(cases, work, o);

  o.dir = halves.path();
  o.first = 0;
  o.last = 4;
  const auto a = ens::run(cases, work, o);
  for (std::size_t k = 0; k < 7; ++k)
    CHECK(a[k].state == (k < 4 ? ens::case_state::finished : ens::case_state::pending));
  o.first = 4;
  o.last = 100;  // clamped
  const auto b = ens::run(cases, work, o);
  for (std::size_t k = 0; k < 7; ++k)
    CHECK(b[k].state == (k < 4 ? ens::case_state::reused : ens::case_state::finished));
  const auto merged = ens::collect(cases, halves.path());
  for (std::size_t k = 0; k < 7; ++k) {
    CHECK(merged[k].state == ens::case_state::reused);
    CHECK(merged[k].result == all[k].result);
  }
  CHECK(files_without_time(halves.path(), cases) == files_without_time(whole.path(), cases));
  o.first = 5;
  o.last = 3;
  edem_test::expect_error<std::invalid_argument>([&] { (void)ens::run(cases, work, o); },
                                                 {"range first"});
}

TEST_CASE("ensemble run: a failing case is kept apart, stores nothing and is retried") {
  temp_dir d;
  const auto cases = make_cases(5);
  ens::run_options o;
  o.dir = d.path();
  o.threads = 2;
  const auto out = ens::run(
      cases,
      [](std::size_t k) -> ens::row {
        if (k == 2) throw std::domain_error("model went unstable at t = 1.5 s");
        return work(k);
      },
      o);
  for (std::size_t k = 0; k < 5; ++k)
    CHECK(out[k].state == (k == 2 ? ens::case_state::failed : ens::case_state::finished));
  CHECK(out[2].error == "model went unstable at t = 1.5 s");
  CHECK_FALSE(std::filesystem::exists(ens::case_file(d.path(), cases[2])));
  std::vector<std::size_t> rerun;
  const auto again = ens::run(
      cases,
      [&](std::size_t k) {
        rerun.push_back(k);
        return work(k);
      },
      o);
  CHECK(rerun == std::vector<std::size_t>{2});
  for (const auto& c : again) CHECK(c.done());
}

TEST_CASE("ensemble run: what on_case_end throws stops the run and is rethrown") {
  temp_dir d;
  const auto cases = make_cases(8);
  std::atomic<int> calls{0};
  ens::run_options o;
  o.dir = d.path();
  o.threads = 2;
  o.on_case_end = [](const ens::progress_info& p) {
    if (p.ended == 2) throw std::runtime_error("stop here");
  };
  edem_test::expect_error<std::runtime_error>(
      [&] {
        (void)ens::run(
            cases,
            [&](std::size_t k) {
              ++calls;
              return work(k);
            },
            o);
      },
      {"stop here"});
  CHECK(calls <= 4);  // the two ended, at most one in flight per thread after them
  std::size_t stored = 0;
  for (const auto& c : cases)
    stored += std::filesystem::exists(ens::case_file(d.path(), c)) ? 1 : 0;
  CHECK(stored == static_cast<std::size_t>(calls.load()));
}

TEST_CASE("ensemble run: options are checked") {
  const auto cases = make_cases(2);
  ens::run_options o;
  edem_test::expect_error<std::invalid_argument>([&] { (void)ens::run(cases, work, o); },
                                                 {"output directory"});
  temp_dir d;
  o.dir = d.path();
  o.threads = 0;
  edem_test::expect_error<std::invalid_argument>([&] { (void)ens::run(cases, work, o); },
                                                 {"threads", ">= 1"});
}
