// SPDX-License-Identifier: MIT
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <ios>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "edem/io/atomic_file.hpp"
#include "edem/io/detail/format.hpp"

/// Numeric CSV files: comma-separated, one header line of column names, '\n' line ends,
/// numbers in the shortest form that parses back to the identical double. Non-finite
/// values are written as "nan", "inf", "-inf" (which numpy, pandas and the reader below
/// understand) rather than refused, because a long run should not die in its output code.
namespace edem::io {

namespace detail {

/// Column names are restricted so the files stay trivially parseable (no quoting).
inline void check_column_names(const std::filesystem::path& path,
                               const std::vector<std::string>& columns) {
  if (columns.empty()) {
    throw std::invalid_argument("csv '" + path.string() +
                                "': no columns (expected at least one column name)");
  }
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string& c = columns[i];
    if (c.empty()) {
      throw std::invalid_argument("csv '" + path.string() + "': column " + std::to_string(i) +
                                  " has an empty name");
    }
    if (c.find_first_of(",\"\r\n") != std::string::npos) {
      throw std::invalid_argument("csv '" + path.string() + "': column name '" + c +
                                  "' contains a comma, quote or line break (not allowed)");
    }
  }
}

inline std::string csv_header_line(const std::vector<std::string>& columns) {
  std::string line;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i != 0) line += ',';
    line += columns[i];
  }
  line += '\n';
  return line;
}

inline std::string join_names(const std::vector<std::string>& columns) {
  std::string s;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i != 0) s += ", ";
    s += columns[i];
  }
  return s;
}

template <class T>
void append_csv_value(std::string& out, T v) {
  if constexpr (std::is_same_v<T, bool>) {
    out += v ? '1' : '0';
  } else if constexpr (std::is_integral_v<T>) {
    append_integer(out, v);
  } else {
    append_double(out, static_cast<double>(v));
  }
}

}  // namespace detail

/// Incremental CSV writer for long runs. Rows are collected in memory and written with a
/// flush every `flush_every` rows, so a run that is killed keeps everything up to the
/// last flush and the file only ever ends in complete rows (short of the OS tearing a
/// single write). The file is not written atomically on purpose: partial results of a
/// killed run are worth keeping. Use write_csv_atomic for tables produced at the end.
class csv_writer {
 public:
  static constexpr std::size_t default_flush_every = 64;

  csv_writer(std::filesystem::path path, std::vector<std::string> columns,
             std::size_t flush_every = default_flush_every)
      : path_(std::move(path)), columns_(std::move(columns)), flush_every_(flush_every) {
    detail::check_column_names(path_, columns_);
    if (flush_every_ == 0) {
      throw std::invalid_argument("csv_writer '" + path_.string() +
                                  "': flush_every is 0 (expected at least 1 row)");
    }
    out_.open(path_, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!out_.is_open()) {
      throw std::runtime_error("csv_writer: cannot open '" + path_.string() +
                               "' for writing (does the directory exist?)");
    }
    // The header is flushed at once so even a run killed before its first flush
    // leaves a file that says what it was going to contain.
    buffer_ = detail::csv_header_line(columns_);
    write_buffer();
  }

  csv_writer(const csv_writer&) = delete;
  csv_writer& operator=(const csv_writer&) = delete;
  csv_writer(csv_writer&&) = default;
  csv_writer& operator=(csv_writer&&) = delete;

  /// Closes the file; errors are swallowed here (destructors must not throw), so call
  /// close() explicitly where a failed final write should be reported.
  ~csv_writer() {
    try {
      close();
    } catch (...) {
      // The rows written before this point are already on disk.
    }
  }

  void row(std::span<const double> values) {
    check_open();
    check_count(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i != 0) buffer_ += ',';
      detail::append_double(buffer_, values[i]);
    }
    end_row();
  }

  void row(std::initializer_list<double> values) {
    row(std::span<const double>(values.begin(), values.size()));
  }

  /// Mixed arithmetic values; integers are written as integers (exact beyond 2^53),
  /// bools as 0/1.
  template <class... Ts>
  requires(sizeof...(Ts) > 0 &&
           (std::is_arithmetic_v<std::remove_cvref_t<Ts>> && ...)) void row(Ts... values) {
    check_open();
    check_count(sizeof...(Ts));
    bool first = true;
    auto one = [&](auto v) {
      if (!first) buffer_ += ',';
      first = false;
      detail::append_csv_value(buffer_, v);
    };
    (one(values), ...);
    end_row();
  }

  /// Writes buffered rows and flushes the OS-level stream; throws on a write error.
  void flush() {
    check_open();
    write_buffer();
  }

  /// Flushes and closes. Calling it again is a no-op.
  void close() {
    if (!out_.is_open()) return;
    write_buffer();
    out_.close();
    if (out_.fail()) {
      throw std::runtime_error("csv_writer: closing '" + path_.string() + "' failed");
    }
  }

  [[nodiscard]] bool is_open() const { return out_.is_open(); }
  [[nodiscard]] std::size_t rows_written() const noexcept { return rows_; }
  [[nodiscard]] const std::vector<std::string>& columns() const noexcept { return columns_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  void check_open() const {
    if (!out_.is_open()) {
      throw std::logic_error("csv_writer '" + path_.string() + "' is closed");
    }
  }

  void check_count(std::size_t n) const {
    if (n != columns_.size()) {
      throw std::invalid_argument("csv_writer '" + path_.string() + "': row " +
                                  std::to_string(rows_ + 1) + " has " + std::to_string(n) +
                                  " values, expected " + std::to_string(columns_.size()) + " (" +
                                  detail::join_names(columns_) + ")");
    }
  }

  void end_row() {
    buffer_ += '\n';
    ++rows_;
    if (++pending_ >= flush_every_) write_buffer();
  }

  void write_buffer() {
    if (!buffer_.empty()) {
      out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    }
    out_.flush();
    buffer_.clear();
    pending_ = 0;
    if (!out_) {
      throw std::runtime_error("csv_writer: writing '" + path_.string() +
                               "' failed (disk full or I/O error) after " + std::to_string(rows_) +
                               " rows");
    }
  }

  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::size_t flush_every_;
  std::ofstream out_;
  std::string buffer_;
  std::size_t rows_ = 0;
  std::size_t pending_ = 0;
};

/// Renders a column-major table (columns[j][i] is row i of column j) as CSV text.
inline std::string csv_text(const std::vector<std::string>& header,
                            const std::vector<std::vector<double>>& columns,
                            const std::filesystem::path& name_for_errors = "csv") {
  detail::check_column_names(name_for_errors, header);
  if (header.size() != columns.size()) {
    throw std::invalid_argument("csv '" + name_for_errors.string() +
                                "': " + std::to_string(header.size()) + " column names but " +
                                std::to_string(columns.size()) + " columns of data");
  }
  const std::size_t n = columns.front().size();
  for (std::size_t j = 1; j < columns.size(); ++j) {
    if (columns[j].size() != n) {
      throw std::invalid_argument("csv '" + name_for_errors.string() + "': column '" + header[j] +
                                  "' has " + std::to_string(columns[j].size()) +
                                  " values, expected " + std::to_string(n) + " like column '" +
                                  header[0] + "'");
    }
  }
  std::string text = detail::csv_header_line(header);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (j != 0) text += ',';
      detail::append_double(text, columns[j][i]);
    }
    text += '\n';
  }
  return text;
}

/// Writes a small, complete table atomically (see atomic_file_writer).
inline void write_csv_atomic(const std::filesystem::path& path,
                             const std::vector<std::string>& header,
                             const std::vector<std::vector<double>>& columns) {
  write_file_atomic(path, csv_text(header, columns, path));
}

/// A numeric CSV file as read back: header names and rows of doubles.
struct csv_table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  /// Index of a column by name; throws std::invalid_argument if there is none.
  [[nodiscard]] std::size_t column_index(std::string_view name) const {
    for (std::size_t j = 0; j < header.size(); ++j) {
      if (header[j] == name) return j;
    }
    throw std::invalid_argument("csv_table: no column named '" + std::string(name) +
                                "' (columns: " + detail::join_names(header) + ")");
  }

  [[nodiscard]] std::vector<double> column(std::string_view name) const {
    const std::size_t j = column_index(name);
    std::vector<double> c;
    c.reserve(rows.size());
    for (const auto& r : rows) c.push_back(r[j]);
    return c;
  }
};

namespace detail {

inline std::string_view trim_spaces(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

inline std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(trim_spaces(line.substr(start)));
      return fields;
    }
    fields.push_back(trim_spaces(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

}  // namespace detail

/// Reads a header line and rows of numbers, as written by csv_writer / write_csv_atomic.
/// Accepts '\r\n' line ends, spaces around fields, a leading '+', and "nan"/"inf".
/// Throws std::runtime_error naming the file and the 1-based line of any malformed row.
inline csv_table read_csv_numeric(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open()) {
    throw std::runtime_error("read_csv_numeric: cannot open '" + path.string() + "'");
  }
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  if (in.bad()) {
    throw std::runtime_error("read_csv_numeric: error while reading '" + path.string() + "'");
  }
  // Blank lines at the very end are harmless (editors add them); blank lines between
  // rows are not, because they usually mean two files were concatenated.
  while (!lines.empty() && detail::trim_spaces(lines.back()).empty()) lines.pop_back();
  if (lines.empty()) {
    throw std::runtime_error("read_csv_numeric: '" + path.string() +
                             "' is empty (expected a header line)");
  }
  const auto where = [&](std::size_t line_index) {
    return "read_csv_numeric: '" + path.string() + "' line " + std::to_string(line_index + 1);
  };
  csv_table table;
  for (const auto name : detail::split_commas(lines[0])) {
    if (name.empty()) throw std::runtime_error(where(0) + ": empty column name in header");
    table.header.emplace_back(name);
  }
  table.rows.reserve(lines.size() - 1);
  for (std::size_t li = 1; li < lines.size(); ++li) {
    const auto fields = detail::split_commas(lines[li]);
    if (fields.size() != table.header.size()) {
      throw std::runtime_error(where(li) + ": " + std::to_string(fields.size()) +
                               " fields, expected " + std::to_string(table.header.size()));
    }
    std::vector<double> row;
    row.reserve(fields.size());
    for (std::size_t j = 0; j < fields.size(); ++j) {
      std::string_view f = fields[j];
      // from_chars rejects '+', which other tools write for exponents' mantissas.
      if (f.size() > 1 && f.front() == '+' && f[1] != '-' && f[1] != '+') f.remove_prefix(1);
      double v = 0.0;
      const auto res = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || res.ec != std::errc{} || res.ptr != f.data() + f.size()) {
        const char* why = res.ec == std::errc::result_out_of_range ? " (out of double range)" : "";
        throw std::runtime_error(where(li) + ", column '" + table.header[j] + "': '" +
                                 std::string(fields[j]) + "' is not a number" + why);
      }
      row.push_back(v);
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace edem::io
