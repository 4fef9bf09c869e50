// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <edem/io/atomic_file.hpp>

#include "edem_examples/format.hpp"

/// A minimal JSON writer for the examples' result summaries (examples only, not part of the
/// library). Only writing is supported: nothing here reads JSON, and a writer alone stays
/// small enough to check by eye.
namespace edem_examples {

class json_object;

namespace detail {

/// Copyable owning pointer, so a json_object can hold another by value even though the
/// type is incomplete where the variant below is declared.
template <class T>
class json_box {
 public:
  explicit json_box(T value) : p_(std::make_unique<T>(std::move(value))) {}
  json_box(const json_box& o) : p_(std::make_unique<T>(*o.p_)) {}
  json_box(json_box&&) noexcept = default;
  json_box& operator=(const json_box& o) {
    if (this != &o) p_ = std::make_unique<T>(*o.p_);
    return *this;
  }
  json_box& operator=(json_box&&) noexcept = default;
  ~json_box() = default;
  [[nodiscard]] const T& get() const { return *p_; }

 private:
  std::unique_ptr<T> p_;
};

using json_value = std::variant<std::nullptr_t, bool, long long, unsigned long long, double,
                                std::string, json_box<json_object>, std::vector<double>,
                                std::vector<std::string>, std::vector<json_object>>;

/// Checks that text is well-formed UTF-8 (no overlong forms, no surrogates, nothing above
/// U+10FFFF): RFC 8259 requires UTF-8, and a bad byte would make the whole file unreadable
/// for strict parsers. Returns the offset of the first bad byte, or npos.
inline std::size_t find_invalid_utf8(std::string_view s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80U) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned cp = 0;
    unsigned min_cp = 0;
    if ((c & 0xE0U) == 0xC0U) {
      len = 2;
      cp = c & 0x1FU;
      min_cp = 0x80U;
    } else if ((c & 0xF0U) == 0xE0U) {
      len = 3;
      cp = c & 0x0FU;
      min_cp = 0x800U;
    } else if ((c & 0xF8U) == 0xF0U) {
      len = 4;
      cp = c & 0x07U;
      min_cp = 0x10000U;
    } else {
      return i;
    }
    if (i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0U) != 0x80U) return i;
      cp = (cp << 6U) | (cc & 0x3FU);
    }
    if (cp < min_cp || cp > 0x10FFFFU || (cp >= 0xD800U && cp <= 0xDFFFU)) return i;
    i += len;
  }
  return std::string_view::npos;
}

inline void check_utf8(std::string_view s, std::string_view what, std::string_view key) {
  const std::size_t bad = find_invalid_utf8(s);
  if (bad != std::string_view::npos) {
    throw std::invalid_argument("json_object: " + std::string(what) + " for key '" +
                                std::string(key) + "' is not valid UTF-8 (bad byte at offset " +
                                std::to_string(bad) + ")");
  }
}

/// RFC 8259 string escaping: '"', '\\' and U+0000..U+001F must be escaped; everything else
/// (including non-ASCII UTF-8 and '/') passes through unchanged.
inline void append_json_string(std::string& out, std::string_view s) {
  static constexpr char hex[] = "0123456789abcdef";
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20U) {
          out += "\\u00";
          out += hex[c >> 4U];
          out += hex[c & 0xFU];
        } else {
          out += ch;
        }
    }
  }
  out += '"';
}

/// Shortest round-trip form, with ".0" added to integral values so that readers that
/// distinguish int from float (Python's json) keep the double a double.
inline void append_json_double(std::string& out, double v) {
  const std::size_t start = out.size();
  append_double(out, v);
  if (out.find_first_of(".eE", start) == std::string::npos) out += ".0";
}

inline void check_finite(double v, std::string_view key,
                         std::size_t index = std::string_view::npos) {
  if (!std::isfinite(v)) {
    std::string msg = "json_object: value for key '" + std::string(key) + "'";
    if (index != std::string_view::npos) msg += " at index " + std::to_string(index);
    msg += " is " + format_double(v) +
           " (JSON has no NaN/Inf; use set_null to record a missing value explicitly)";
    throw std::domain_error(msg);
  }
}

}  // namespace detail

/// An ordered JSON object. Keys keep insertion order; setting an existing key replaces
/// its value in place (JSON with duplicate keys is ambiguous, so it is never produced).
/// Non-finite doubles are refused with std::domain_error at set() time, naming the key,
/// so a NaN in a result is noticed where it is produced rather than in a plot months later.
class json_object {
 public:
  json_object() = default;

  json_object& set(std::string_view key, double v) {
    detail::check_finite(v, key);
    return put(key, v);
  }
  json_object& set(std::string_view key, bool v) { return put(key, v); }

  template <std::integral T>
  requires(!std::same_as<T, bool> && !std::same_as<T, char>) json_object& set(std::string_view key,
                                                                              T v) {
    if constexpr (std::is_signed_v<T>) {
      return put(key, static_cast<long long>(v));
    } else {
      return put(key, static_cast<unsigned long long>(v));
    }
  }

  // Without this overload a string literal would silently convert to bool.
  json_object& set(std::string_view key, const char* v) { return set(key, std::string_view(v)); }
  json_object& set(std::string_view key, std::string_view v) {
    detail::check_utf8(v, "string value", key);
    return put(key, std::string(v));
  }
  json_object& set(std::string_view key, const std::string& v) {
    return set(key, std::string_view(v));
  }

  json_object& set(std::string_view key, json_object v) {
    return put(key, detail::json_box<json_object>(std::move(v)));
  }

  json_object& set(std::string_view key, std::vector<double> v) {
    for (std::size_t i = 0; i < v.size(); ++i) detail::check_finite(v[i], key, i);
    return put(key, std::move(v));
  }
  // Lets set(key, {1.0, 2.0}) pick the numeric array instead of being ambiguous with
  // std::string's initializer_list<char> constructor.
  json_object& set(std::string_view key, std::initializer_list<double> v) {
    return set(key, std::vector<double>(v));
  }
  json_object& set(std::string_view key, std::vector<std::string> v) {
    for (const auto& s : v) detail::check_utf8(s, "array element", key);
    return put(key, std::move(v));
  }
  json_object& set(std::string_view key, std::vector<json_object> v) {
    return put(key, std::move(v));
  }

  /// Records an explicitly missing value.
  json_object& set_null(std::string_view key) { return put(key, nullptr); }

  [[nodiscard]] bool contains(std::string_view key) const { return find(key) != nullptr; }
  [[nodiscard]] std::size_t size() const noexcept { return entries_.size(); }
  [[nodiscard]] bool empty() const noexcept { return entries_.empty(); }

  /// indent > 0: one member per line, nested levels indented by `indent` spaces; numeric
  /// and string arrays stay on one line (long load curves would otherwise be thousands
  /// of lines). indent <= 0: everything on one line without spaces.
  [[nodiscard]] std::string dump(int indent = 2) const {
    std::string out;
    dump_to(out, indent, 0);
    return out;
  }

  /// Writes dump(indent) plus a final newline atomically.
  void save(const std::filesystem::path& path, int indent = 2) const {
    edem::io::write_file_atomic(path, dump(indent) + "\n");
  }

 private:
  detail::json_value* find(std::string_view key) {
    for (auto& e : entries_) {
      if (e.first == key) return &e.second;
    }
    return nullptr;
  }
  [[nodiscard]] const detail::json_value* find(std::string_view key) const {
    for (const auto& e : entries_) {
      if (e.first == key) return &e.second;
    }
    return nullptr;
  }

  json_object& put(std::string_view key, detail::json_value v) {
    if (auto* existing = find(key)) {
      *existing = std::move(v);
    } else {
      detail::check_utf8(key, "the key", key);
      entries_.emplace_back(std::string(key), std::move(v));
    }
    return *this;
  }

  static void newline(std::string& out, int indent, int level) {
    if (indent <= 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(level), ' ');
  }

  static void dump_value(std::string& out, const detail::json_value& v, int indent, int level) {
    const char* sep = indent > 0 ? ", " : ",";
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, std::nullptr_t>) {
            out += "null";
          } else if constexpr (std::is_same_v<T, bool>) {
            out += x ? "true" : "false";
          } else if constexpr (std::is_same_v<T, long long> ||
                               std::is_same_v<T, unsigned long long>) {
            detail::append_integer(out, x);
          } else if constexpr (std::is_same_v<T, double>) {
            detail::append_json_double(out, x);
          } else if constexpr (std::is_same_v<T, std::string>) {
            detail::append_json_string(out, x);
          } else if constexpr (std::is_same_v<T, detail::json_box<json_object>>) {
            x.get().dump_to(out, indent, level);
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            out += '[';
            for (std::size_t i = 0; i < x.size(); ++i) {
              if (i != 0) out += sep;
              detail::append_json_double(out, x[i]);
            }
            out += ']';
          } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            out += '[';
            for (std::size_t i = 0; i < x.size(); ++i) {
              if (i != 0) out += sep;
              detail::append_json_string(out, x[i]);
            }
            out += ']';
          } else {
            static_assert(std::is_same_v<T, std::vector<json_object>>);
            if (x.empty()) {
              out += "[]";
              return;
            }
            out += '[';
            for (std::size_t i = 0; i < x.size(); ++i) {
              if (i != 0) out += ',';
              newline(out, indent, level + 1);
              x[i].dump_to(out, indent, level + 1);
            }
            newline(out, indent, level);
            out += ']';
          }
        },
        v);
  }

  void dump_to(std::string& out, int indent, int level) const {
    if (entries_.empty()) {
      out += "{}";
      return;
    }
    out += '{';
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      if (i != 0) out += ',';
      newline(out, indent, level + 1);
      detail::append_json_string(out, entries_[i].first);
      out += indent > 0 ? ": " : ":";
      dump_value(out, entries_[i].second, indent, level + 1);
    }
    newline(out, indent, level);
    out += '}';
  }

  std::vector<std::pair<std::string, detail::json_value>> entries_;
};

}  // namespace edem_examples
