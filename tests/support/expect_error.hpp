// SPDX-License-Identifier: MIT
#pragma once
// Shared by the test files that check error messages.
#include <doctest/doctest.h>

#include <initializer_list>
#include <string>

namespace edem_test {

/// Runs f and expects an exception of type E whose message contains every fragment.
template <class E, class F>
void expect_error(F&& f, std::initializer_list<const char*> fragments) {
  try {
    f();
    FAIL("no exception thrown");
  } catch (const E& e) {
    const std::string msg = e.what();
    CAPTURE(msg);
    for (const char* frag : fragments) CHECK(msg.find(frag) != std::string::npos);
  }
}

}  // namespace edem_test
