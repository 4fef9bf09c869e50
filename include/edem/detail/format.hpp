// SPDX-License-Identifier: MIT
#pragma once
/// Number formatting for the whole library, in one place (docs/architecture.md section 5).
///
/// - Files that are read back (CSV, VTK, ensemble rows): `append_double` / `format_double`
///   give the shortest decimal text that parses back to exactly the same double
///   (std::to_chars without a precision guarantees the round trip). Locale-independent on
///   purpose: a result file must not change when a user's machine uses a decimal comma.
///   Non-finite values come out as "nan", "inf", "-inf"; callers that must not write them
///   check before calling.
/// - Messages (exceptions, warnings): `show` gives the same shortest round-trip text, of
///   the value in its own type (a float as a float), so a message names exactly the value
///   the library saw, in as few digits as identify it. Integers are written in full; other
///   types (strings, user scalar types) through their operator<<.

#include <charconv>
#include <concepts>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>

namespace edem::detail {

/// Built-in floating-point and integer types, but not bool and the character types (a
/// message shows those as text).
template <class T>
inline constexpr bool is_number_v = std::is_floating_point_v<T> ||
                                    (std::is_integral_v<T> && !std::is_same_v<T, bool> &&
                                     !std::is_same_v<T, char> && !std::is_same_v<T, signed char> &&
                                     !std::is_same_v<T, unsigned char> &&
                                     !std::is_same_v<T, wchar_t> && !std::is_same_v<T, char8_t> &&
                                     !std::is_same_v<T, char16_t> && !std::is_same_v<T, char32_t>);

/// Appends the shortest text of v that reads back as v (std::to_chars).
template <class T>
requires is_number_v<T>
void append_number(std::string& out, T v) {
  char buf[64];  // longer than any shortest-form long double (~30 chars) or 64-bit integer
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  if (res.ec != std::errc{})  // a library bug rather than a data problem
    throw std::runtime_error("edem: std::to_chars failed to format a number");
  out.append(buf, res.ptr);
}

/// Appends the shortest decimal text that parses back to exactly `v` (files).
inline void append_double(std::string& out, double v) { append_number(out, v); }

inline std::string format_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

template <std::integral T>
void append_integer(std::string& out, T v) {
  append_number(out, v);
}

/// Formats a value for a message: numbers as their shortest round-trip text (see above).
template <class T>
std::string show(const T& value) {
  if constexpr (is_number_v<T>) {
    std::string s;
    append_number(s, value);
    return s;
  } else {
    std::ostringstream os;
    os << value;
    return os.str();
  }
}

}  // namespace edem::detail
