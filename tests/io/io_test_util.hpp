// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "edem/io/atomic_file.hpp"

/// Helpers shared by the edem/io tests. Kept in their own namespace so they cannot clash
/// with helpers of other test files linked into the same executable.
namespace edem::io::test {

/// A fresh directory under the system temp directory, removed with everything in it when
/// the object goes out of scope (also when a CHECK failed or a test threw).
class temp_dir {
 public:
  temp_dir()
      : path_(std::filesystem::temp_directory_path() /
              ("edem_io_test_" + detail::unique_temp_suffix())) {
    std::filesystem::create_directories(path_);
  }
  temp_dir(const temp_dir&) = delete;
  temp_dir& operator=(const temp_dir&) = delete;
  ~temp_dir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(std::string_view name) const {
    return path_ / name;
  }

  /// Names of all entries, to catch stray temporary files.
  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_)) {
      names.push_back(e.path().filename().string());
    }
    return names;
  }

 private:
  std::filesystem::path path_;
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "<missing file " + p.string() + ">";
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_plain(const std::filesystem::path& p, std::string_view text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

inline std::size_t count_occurrences(std::string_view hay, std::string_view needle) {
  std::size_t n = 0;
  for (std::size_t pos = hay.find(needle); pos != std::string_view::npos;
       pos = hay.find(needle, pos + 1))
    ++n;
  return n;
}

/// A deliberately small well-formedness check for the XML we generate: every start tag is
/// closed in order, comments/declarations are skipped, attribute values are quoted, and
/// exactly one root element named `root` spans the document. Returns "" when fine,
/// otherwise a description of the first problem.
inline std::string xml_structure_problem(std::string_view doc, std::string_view root) {
  std::vector<std::string> stack;
  std::size_t roots = 0;
  std::size_t i = 0;
  while (i < doc.size()) {
    const std::size_t lt = doc.find('<', i);
    if (lt == std::string_view::npos) {
      if (doc.substr(i).find('>') != std::string_view::npos) return "stray '>' after last tag";
      break;
    }
    if (doc.substr(i, lt - i).find('>') != std::string_view::npos) return "stray '>' in text";
    if (stack.empty() &&
        doc.substr(i, lt - i).find_first_not_of(" \t\r\n") != std::string_view::npos) {
      return "text outside the root element";
    }
    if (doc.substr(lt, 4) == "<!--") {
      const std::size_t end = doc.find("-->", lt);
      if (end == std::string_view::npos) return "unterminated comment";
      i = end + 3;
      continue;
    }
    // Find the closing '>' outside quoted attribute values.
    std::size_t j = lt + 1;
    char quote = 0;
    while (j < doc.size() && (quote != 0 || doc[j] != '>')) {
      if (quote == 0 && doc[j] == '<') return "'<' inside a tag at offset " + std::to_string(j);
      if (quote == 0 && (doc[j] == '"' || doc[j] == '\'')) {
        quote = doc[j];
      } else if (quote != 0 && doc[j] == quote) {
        quote = 0;
      }
      ++j;
    }
    if (j >= doc.size()) return "unterminated tag at offset " + std::to_string(lt);
    const std::string_view tag = doc.substr(lt + 1, j - lt - 1);
    i = j + 1;
    if (tag.empty()) return "empty tag";
    if (tag.front() == '?' || tag.front() == '!') continue;
    if (tag.front() == '/') {
      const std::string name(tag.substr(1));
      if (stack.empty()) return "closing </" + name + "> without an open element";
      if (stack.back() != name) return "closing </" + name + "> but <" + stack.back() + "> is open";
      stack.pop_back();
      continue;
    }
    const std::size_t name_end = tag.find_first_of(" \t\r\n/");
    const std::string name(tag.substr(0, name_end));
    if (stack.empty()) {
      ++roots;
      if (name != root)
        return "root element is <" + name + ">, expected <" + std::string(root) + ">";
    }
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!stack.empty()) return "<" + stack.back() + "> is never closed";
  if (roots != 1) return std::to_string(roots) + " root elements";
  return {};
}

/// Whitespace-separated tokens of the first <DataArray ... Name="name" ...> element.
inline std::vector<std::string> data_array_tokens(std::string_view doc, std::string_view name) {
  const std::string key = "Name=\"" + std::string(name) + "\"";
  const std::size_t at = doc.find(key);
  if (at == std::string_view::npos) return {"<no array " + std::string(name) + ">"};
  const std::size_t open_end = doc.find('>', at);
  const std::size_t close = doc.find("</DataArray>", open_end);
  std::istringstream in(std::string(doc.substr(open_end + 1, close - open_end - 1)));
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

/// Value of attribute `attr` in the first tag that starts with `tag_prefix`.
inline std::string attribute(std::string_view doc, std::string_view tag_prefix,
                             std::string_view attr) {
  const std::size_t at = doc.find(tag_prefix);
  if (at == std::string_view::npos) return "<no tag>";
  const std::size_t end = doc.find('>', at);
  const std::string key = " " + std::string(attr) + "=\"";
  const std::size_t k = doc.substr(at, end - at).find(key);
  if (k == std::string_view::npos) return "<no attribute>";
  const std::size_t v = at + k + key.size();
  return std::string(doc.substr(v, doc.find('"', v) - v));
}

}  // namespace edem::io::test
