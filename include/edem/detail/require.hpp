// SPDX-License-Identifier: MIT
#pragma once
/// Input checks that throw with the offending value and what was expected.

#include "../math/vector.hpp"

#include <stdexcept>
#include <string>
#include <string_view>

namespace edem::detail {

/// Throws std::invalid_argument("<what> = <value>: expected <expected>") unless ok.
template <class T>
void require(bool ok, std::string_view what, const T& value, std::string_view expected) {
  if (!ok) {
    throw std::invalid_argument(std::string(what) + " = " + show(value) + ": expected " +
                                std::string(expected));
  }
}

template <class S>
void require_positive(std::string_view what, S value) {
  require(is_finite(value) && value > S(0), what, value, "a finite value > 0");
}

template <class S>
void require_non_negative(std::string_view what, S value) {
  require(is_finite(value) && value >= S(0), what, value, "a finite value >= 0");
}

template <class S>
void require_finite(std::string_view what, S value) {
  require(is_finite(value), what, value, "a finite value");
}

}  // namespace edem::detail
