// SPDX-License-Identifier: MIT
#pragma once

#include <charconv>
#include <concepts>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

/// Number and text formatting shared by the writers in edem/io. Everything here is
/// locale-independent on purpose: a result file must not change when a user's machine
/// happens to use a decimal comma.
namespace edem::io::detail {

/// Appends the shortest decimal text that parses back to exactly `v`
/// (std::to_chars without precision guarantees the round trip). Non-finite values come
/// out as "nan", "inf", "-inf"; callers that must not emit them check before calling.
inline void append_double(std::string& out, double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  if (res.ec != std::errc{}) {
    // 64 bytes is more than the longest shortest-form double (~24 chars), so this
    // would be a library bug rather than a data problem.
    throw std::runtime_error("edem::io: std::to_chars failed to format a double");
  }
  out.append(buf, res.ptr);
}

inline std::string format_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

template <std::integral T>
void append_integer(std::string& out, T v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  if (res.ec != std::errc{}) {
    throw std::runtime_error("edem::io: std::to_chars failed to format an integer");
  }
  out.append(buf, res.ptr);
}

/// Escapes text for XML content and attribute values. XML 1.0 forbids most control
/// characters even as character references, so they are replaced by a space instead of
/// producing a file that every parser rejects.
inline void append_xml_escaped(std::string& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default: {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += ' ';
        } else {
          out += c;
        }
      }
    }
  }
}

inline std::string xml_escaped(std::string_view text) {
  std::string s;
  append_xml_escaped(s, text);
  return s;
}

}  // namespace edem::io::detail
