// SPDX-License-Identifier: MIT
#pragma once

#include "../../detail/format.hpp"

#include <string>
#include <string_view>

/// Text formatting shared by the writers in edem/io: numbers as the library formats them
/// for files (edem/detail/format.hpp: shortest round-trip text, locale-independent), and
/// XML escaping.
namespace edem::io::detail {

using edem::detail::append_double;
using edem::detail::append_integer;
using edem::detail::format_double;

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
