// SPDX-License-Identifier: MIT
// doctest's main, with one check of its own: a run given a --test-case filter that matches
// no test case fails. ctest runs each TEST_CASE by name (doctest_discover_tests); a name
// that CMake splits (a ';' in it) or that the filter does not match would otherwise run
// nothing and pass.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <string_view>

namespace {

int g_test_cases_run = 0;

struct test_case_counter : doctest::IReporter {
  explicit test_case_counter(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats&) override {}
  void test_case_start(const doctest::TestCaseData&) override { ++g_test_cases_run; }
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {}
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData&) override {}
  void test_case_skipped(const doctest::TestCaseData&) override {}
};

}  // namespace

DOCTEST_REGISTER_LISTENER("edem_test_case_counter", 1, test_case_counter);

int main(int argc, char** argv) {
  doctest::Context context(argc, argv);
  const int result = context.run();
  if (context.shouldExit()) return result;
  bool filtered = false;
  for (int k = 1; k < argc; ++k) {
    const std::string_view a(argv[k]);
    for (const std::string_view f : {"--test-case=", "-tc=", "--source-file=", "-sf=",
                                     "--test-suite=", "-ts=", "--dt-test-case=", "--dt-tc=",
                                     "--dt-source-file=", "--dt-sf=", "--dt-test-suite=",
                                     "--dt-ts="})
      filtered = filtered || a.starts_with(f);
  }
  if (result == 0 && filtered && g_test_cases_run == 0) {
    std::fprintf(stderr,
                 "edem tests: the --test-case filter matched no test case (a name with ';' is "
                 "split by ctest; commas must be escaped as \\,)\n");
    return 1;
  }
  return result;
}
