// SPDX-License-Identifier: MIT
#pragma once

#include <edem/io/detail/format.hpp>

#include <charconv>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

/// Number and text formatting of the examples' JSON and SVG writers: the library's
/// locale-independent formatting (edem/io/detail/format.hpp), plus what only the SVG plots
/// need (fixed-point tick labels, pixel coordinates, label widths).
namespace edem_examples::detail {

using edem::io::detail::append_double;
using edem::io::detail::append_integer;
using edem::io::detail::append_xml_escaped;
using edem::io::detail::format_double;
using edem::io::detail::xml_escaped;

/// Appends `v` with exactly `decimals` digits after the point, trimming nothing. Used for
/// tick labels, where a column of "0.0 0.5 1.0" reads better than "0 0.5 1".
inline void append_fixed(std::string& out, double v, int decimals) {
  char buf[400];  // fixed notation of 1e308 needs ~310 chars
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (res.ec != std::errc{}) {
    throw std::runtime_error("edem::io: std::to_chars failed to format a fixed-point number");
  }
  out.append(buf, res.ptr);
}

/// Pixel coordinates: two decimals are far below a screen pixel, and trailing zeros are
/// dropped to keep SVG files small and diffs quiet.
inline void append_coord(std::string& out, double v) {
  if (v == 0.0) v = 0.0;  // turns -0 into 0 so "-0" never appears in coordinates
  char buf[400];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
  if (res.ec != std::errc{}) {
    throw std::runtime_error("edem::io: std::to_chars failed to format a coordinate");
  }
  const char* end = res.ptr;
  const char* dot = nullptr;
  for (const char* p = buf; p != end; ++p) {
    if (*p == '.') dot = p;
  }
  if (dot != nullptr) {
    while (end > dot + 1 && *(end - 1) == '0') --end;
    if (end == dot + 1) end = dot;
  }
  std::string_view text(buf, static_cast<std::size_t>(end - buf));
  if (text == "-0") text = "0";
  out.append(text);
}

/// Number of Unicode code points in UTF-8 text (continuation bytes are not counted);
/// used to estimate rendered text widths, where byte counts overestimate non-ASCII labels.
inline std::size_t utf8_length(std::string_view text) {
  std::size_t n = 0;
  for (const char c : text) {
    if ((static_cast<unsigned char>(c) & 0xC0U) != 0x80U) ++n;
  }
  return n;
}

}  // namespace edem_examples::detail
