// SPDX-License-Identifier: MIT
#pragma once
/// Readers for ground-acceleration records: PEER NGA `.AT2`, K-NET / KiK-net ASCII, JMA CSV
/// and plain two-column text. Every reader returns an edem::loading::ground_motion in SI
/// (time s from 0 for uniformly sampled formats, acceleration m/s^2).
///
/// **Formats accepted**
/// - `at2` (PEER NGA): 3 free text lines, then a 4th line with the sample count and step,
///   either keyed ("NPTS=  5000, DT=   .0050 SEC", keys case-insensitive, any separators) or
///   the older positional form ("  5000   0.0050   NPTS, DT": the first two numbers). Then
///   NPTS values, any number per line (whitespace separated, Fortran E notation accepted).
///   Unit: g unless overridden.
/// - `knet` (K-NET / KiK-net ASCII, NIED): header lines "Key  value" (every line whose first
///   non-blank character is a letter; normally 17, ending with "Memo."), of which
///   "Sampling Freq(Hz)  100Hz" and "Scale Factor  3920(gal)/6182761" are required; then
///   integer counts, any number per line (8 in the files). Acceleration [gal] = count x
///   3920 / 6182761, minus the record's mean (as NIED instructs: the files carry an offset);
///   then to m/s^2. The unit is fixed by the scale factor (overriding it is an error).
/// - `jma` (Japan Meteorological Agency strong-motion CSV): header lines (anything that is
///   not three numbers), among which a line containing "SAMPLING RATE" followed by a number
///   (Hz, e.g. "SAMPLING RATE= 100Hz") is required and a line starting with "UNIT" ("UNIT =
///   gal"; gal, g or m/s^2) is optional (default gal); an optional column-name line such as
///   "NS,EW,UD"; then data lines of exactly three comma-separated numbers NS, EW, UD. The
///   component read is chosen by the caller (jma_component). Header text in other encodings
///   (Shift-JIS) is ignored as long as those ASCII keys are present.
/// - `plain`: lines "time accel", separated by commas, semicolons, tabs or spaces; one
///   optional header line first (a line whose first field is not a number); blank lines and
///   lines starting with '#' are skipped anywhere. Time strictly increasing (need not be
///   uniform or start at 0: it is kept as given). The unit must be given (no default).
///
/// **Robustness.** Malformed input throws edem::io::ground_motion_error (a std::runtime_error)
/// whose message names the file, the line number and what was expected: a missing or bad
/// NPTS / DT / sampling rate / scale factor, a non-numeric or non-finite value, a wrong value
/// count, non-increasing time, too few samples (< 2). Nothing is allocated from a header's
/// claim: NPTS is checked against a limit (max_samples, 5e7) and values are stored as they are
/// read; lines longer than 1 MB are rejected; so a hostile file cannot make a reader allocate
/// gigabytes, hang, or return NaN.

#include "../loading/ground_motion.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace edem::io {

/// A malformed record file.
struct ground_motion_error : std::runtime_error {
  std::string file;
  std::size_t line = 0;  ///< 1-based; 0 = the file as a whole
  ground_motion_error(std::string file_, std::size_t line_, const std::string& what)
      : std::runtime_error(file_ + (line_ > 0 ? ":" + std::to_string(line_) : std::string()) +
                           ": " + what),
        file(std::move(file_)),
        line(line_) {}
};

enum class record_format { at2, knet, jma, plain };

/// "at2" (or "peer"), "knet" (or "kik-net", "kiknet", "k-net"), "jma", "plain" (or "txt",
/// "two-column"); case-insensitive. Throws std::invalid_argument otherwise.
[[nodiscard]] inline record_format parse_record_format(std::string_view s) {
  std::string l;
  for (const char c : s) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (l == "at2" || l == "peer") return record_format::at2;
  if (l == "knet" || l == "k-net" || l == "kiknet" || l == "kik-net") return record_format::knet;
  if (l == "jma") return record_format::jma;
  if (l == "plain" || l == "txt" || l == "two-column") return record_format::plain;
  throw std::invalid_argument("record format '" + std::string(s) +
                              "': expected one of at2, knet, jma, plain");
}

enum class jma_component { ns = 0, ew = 1, ud = 2 };

inline constexpr std::size_t max_samples = 50'000'000;

namespace detail::gm {

inline constexpr std::size_t max_line = 1u << 20;

/// Line reader with a length limit and 1-based line numbers; strips a trailing '\r'.
class lines {
 public:
  explicit lines(const std::filesystem::path& p) : m_name(p.string()), m_in(p, std::ios::binary) {
    if (!m_in) throw ground_motion_error(m_name, 0, "cannot open the file for reading");
  }
  bool next(std::string& s) {
    s.clear();
    std::streambuf* sb = m_in.rdbuf();
    bool any = false;
    for (;;) {
      const int c = sb->sbumpc();
      if (c == std::char_traits<char>::eof()) break;
      any = true;
      if (c == '\n') break;
      if (s.size() >= max_line)
        throw ground_motion_error(m_name, m_line + 1,
                                  "line longer than 1 MB: expected a text record");
      s.push_back(static_cast<char>(c));
    }
    if (!any) return false;
    ++m_line;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return true;
  }
  [[nodiscard]] std::size_t number() const { return m_line; }
  [[nodiscard]] const std::string& name() const { return m_name; }
  [[noreturn]] void fail(const std::string& what) const {
    throw ground_motion_error(m_name, m_line, what);
  }

 private:
  std::string m_name;
  std::ifstream m_in;
  std::size_t m_line = 0;
};

inline bool is_sep(char c, bool comma) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f' || (comma && (c == ',' || c == ';'));
}

inline std::string_view trim(std::string_view s) {
  const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; };
  while (!s.empty() && ws(s.front())) s.remove_prefix(1);
  while (!s.empty() && ws(s.back())) s.remove_suffix(1);
  return s;
}

/// Fields of a line. With `comma` and a ',' or ';' in the line: split on those (fields
/// trimmed; "1,,2" has an empty middle field; one trailing separator is ignored); otherwise
/// on blanks.
inline std::vector<std::string_view> split(std::string_view s, bool comma) {
  std::vector<std::string_view> out;
  if (comma && s.find_first_of(",;") != std::string_view::npos) {
    std::size_t i = 0;
    for (;;) {
      const std::size_t j = s.find_first_of(",;", i);
      out.push_back(
          trim(s.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i)));
      if (j == std::string_view::npos) break;
      i = j + 1;
    }
    if (out.size() > 1 && out.back().empty()) out.pop_back();
    return out;
  }
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_sep(s[i], false)) ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    while (j < s.size() && !is_sep(s[j], false)) ++j;
    out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

/// A finite number filling the whole token (Fortran 'D' exponents accepted).
inline std::optional<double> number(std::string_view tok) {
  if (tok.empty() || tok.size() > 64) return std::nullopt;
  std::string s(tok);
  for (char& c : s)
    if (c == 'd' || c == 'D') c = 'e';
  for (const char c : s)  // strtod would also take "inf", "nan", hex: refuse them
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
          c == '+' || c == '-'))
      return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

inline std::string shown(std::string_view tok) {
  std::string s(tok.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return "'" + s + (tok.size() > 40 ? "...'" : "'");
}

inline std::string lower(std::string_view s) {
  std::string l;
  for (const char c : s) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return l;
}

inline bool blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

/// The first number in s at or after position `from` (a maximal run of number characters).
inline std::optional<double> first_number(std::string_view s, std::size_t from = 0) {
  std::size_t i = from;
  while (i < s.size()) {
    const char c = s[i];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' ||
        ((c == '-' || c == '+') && i + 1 < s.size() &&
         (std::isdigit(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '.'))) {
      std::size_t j = i + 1;
      while (j < s.size() &&
             (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.' ||
              ((s[j] == 'e' || s[j] == 'E') && j + 1 < s.size() &&
               (std::isdigit(static_cast<unsigned char>(s[j + 1])) || s[j + 1] == '-' ||
                s[j + 1] == '+')) ||
              ((s[j] == '-' || s[j] == '+') && (s[j - 1] == 'e' || s[j - 1] == 'E'))))
        ++j;
      return number(s.substr(i, j - i));
    }
    ++i;
  }
  return std::nullopt;
}

inline void check_count(const lines& in, std::size_t n) {
  if (n >= max_samples)
    in.fail("more than " + std::to_string(max_samples) + " samples: expected a smaller record");
}

inline loading::ground_motion finish(const lines& in, std::vector<double> time,
                                     std::vector<double> acc, double factor) {
  if (acc.size() < 2)
    throw ground_motion_error(
        in.name(), 0, std::to_string(acc.size()) + " acceleration samples: expected at least 2");
  for (double& a : acc) {
    a *= factor;
    if (!std::isfinite(a))
      throw ground_motion_error(
          in.name(), 0, "acceleration overflows after unit conversion: expected finite values");
  }
  loading::ground_motion g;
  g.name = std::filesystem::path(in.name()).filename().string();
  g.time = std::move(time);
  g.accel = std::move(acc);
  return g;
}

inline std::vector<double> uniform_times(const lines& in, std::size_t n, double dt) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) * dt;
  if (n > 1 && !(t[n - 1] > t[n - 2]))
    throw ground_motion_error(
        in.name(), 0, "time step too small for the sample count: expected increasing times");
  return t;
}

}  // namespace detail::gm

/// PEER NGA .AT2 (see the file comment). unit: that of the values (g in PEER files).
[[nodiscard]] inline loading::ground_motion read_at2(
    const std::filesystem::path& path, loading::accel_unit unit = loading::accel_unit::g) {
  detail::gm::lines in(path);
  std::string s;
  for (int k = 0; k < 4; ++k)
    if (!in.next(s))
      in.fail("file ends in the header: expected 4 header lines (the 4th with NPTS and DT)");
  // line 4
  const std::string l = detail::gm::lower(s);
  std::optional<double> npts, dt;
  const auto kn = l.find("npts"), kd = l.find("dt");
  if (kn != std::string::npos && kd != std::string::npos && l.find('=') != std::string::npos) {
    npts = detail::gm::first_number(l, kn + 4);
    dt = detail::gm::first_number(l, kd + 2);
  } else {
    const auto tok = detail::gm::split(l, false);
    if (tok.size() >= 2) {
      npts = detail::gm::number(tok[0]);
      dt = detail::gm::number(tok[1]);
    }
  }
  if (!npts || !dt)
    in.fail("header line 4 is " + detail::gm::shown(s) +
            ": expected NPTS and DT, e.g. 'NPTS=  5000, DT=   .0050 SEC' or '5000 0.005 NPTS, DT'");
  if (!(*npts >= 2 && *npts < static_cast<double>(max_samples) && std::floor(*npts) == *npts))
    in.fail("NPTS = " + std::to_string(*npts) + ": expected an integer in [2, " +
            std::to_string(max_samples) + ")");
  if (!(*dt > 0 && *dt <= 10))
    in.fail("DT = " + std::to_string(*dt) + ": expected a time step in (0, 10] s");
  const auto n = static_cast<std::size_t>(*npts);
  std::vector<double> acc;
  acc.reserve(std::min<std::size_t>(n, 1u << 20));
  while (in.next(s)) {
    for (const auto tok : detail::gm::split(s, false)) {
      const auto v = detail::gm::number(tok);
      if (!v) in.fail("value " + detail::gm::shown(tok) + ": expected a finite number");
      if (acc.size() >= n)
        in.fail("more values than NPTS = " + std::to_string(n) + ": expected exactly NPTS values");
      acc.push_back(*v);
    }
  }
  if (acc.size() != n)
    throw ground_motion_error(in.name(), in.number(),
                              "file ends after " + std::to_string(acc.size()) +
                                  " values: expected NPTS = " + std::to_string(n));
  auto t = detail::gm::uniform_times(in, n, *dt);
  return detail::gm::finish(in, std::move(t), std::move(acc), loading::to_si(unit));
}

/// K-NET / KiK-net ASCII (see the file comment). The result is in m/s^2, mean removed.
[[nodiscard]] inline loading::ground_motion read_knet(const std::filesystem::path& path) {
  detail::gm::lines in(path);
  std::string s;
  std::optional<double> freq, num, den;
  std::vector<double> counts;
  bool data = false;
  while (in.next(s)) {
    if (detail::gm::blank(s)) continue;
    const auto first = s.find_first_not_of(" \t");
    if (!data && std::isalpha(static_cast<unsigned char>(s[first]))) {
      const std::string l = detail::gm::lower(s);
      if (l.rfind("sampling freq", first) == first) {
        const auto close = l.find(')');
        freq = detail::gm::first_number(l, close == std::string::npos ? first + 13 : close + 1);
        if (!freq || !(*freq > 0 && *freq <= 1e6))
          in.fail("sampling frequency line " + detail::gm::shown(s) +
                  ": expected 'Sampling Freq(Hz)  100Hz' with a frequency in (0, 1e6]");
      } else if (l.rfind("scale factor", first) == first) {
        const auto g = l.find("(gal)/");
        if (g != std::string::npos) {
          num = detail::gm::first_number(l.substr(first + 12, g - first - 12));
          den = detail::gm::first_number(l, g + 6);
        }
        if (!num || !den || !(*den != 0))
          in.fail(
              "scale factor line " + detail::gm::shown(s) +
              ": expected 'Scale Factor  3920(gal)/6182761' (a number, (gal)/, a non-zero number)");
      }
      continue;
    }
    data = true;
    for (const auto tok : detail::gm::split(s, false)) {
      const auto v = detail::gm::number(tok);
      if (!v) in.fail("value " + detail::gm::shown(tok) + ": expected an integer count");
      detail::gm::check_count(in, counts.size());
      counts.push_back(*v);
    }
  }
  if (!freq)
    throw ground_motion_error(in.name(), 0, "no 'Sampling Freq(Hz)' header line: expected one");
  if (!num) throw ground_motion_error(in.name(), 0, "no 'Scale Factor' header line: expected one");
  if (counts.size() < 2)
    throw ground_motion_error(in.name(), 0,
                              std::to_string(counts.size()) + " data values: expected at least 2");
  const double f = *num / *den;
  double mean = 0;
  for (const double c : counts) mean += c * f;
  mean /= static_cast<double>(counts.size());
  for (double& c : counts) c = c * f - mean;  // gal
  auto t = detail::gm::uniform_times(in, counts.size(), 1.0 / *freq);
  return detail::gm::finish(in, std::move(t), std::move(counts),
                            loading::to_si(loading::accel_unit::gal));
}

/// JMA strong-motion CSV (see the file comment). `unit` overrides the header's UNIT.
[[nodiscard]] inline loading::ground_motion read_jma_csv(
    const std::filesystem::path& path, jma_component component = jma_component::ns,
    std::optional<loading::accel_unit> unit = {}) {
  detail::gm::lines in(path);
  std::string s;
  std::optional<double> rate;
  std::optional<loading::accel_unit> header_unit;
  std::vector<double> acc;
  bool data = false;
  const auto col = static_cast<std::size_t>(component);
  while (in.next(s)) {
    if (detail::gm::blank(s)) continue;
    const auto tok = detail::gm::split(s, true);
    bool numeric = tok.size() == 3;
    std::optional<double> v[3];
    for (std::size_t k = 0; numeric && k < 3; ++k) {
      v[k] = detail::gm::number(tok[k]);
      numeric = v[k].has_value();
    }
    if (!numeric) {
      if (data)
        in.fail("line " + detail::gm::shown(s) +
                ": expected three comma-separated numbers NS,EW,UD");
      const std::string l = detail::gm::lower(s);
      if (const auto k = l.find("sampling rate"); k != std::string::npos) {
        rate = detail::gm::first_number(l, k + 13);
        if (!rate || !(*rate > 0 && *rate <= 1e6))
          in.fail("sampling rate line " + detail::gm::shown(s) +
                  ": expected 'SAMPLING RATE= 100Hz' with a rate in (0, 1e6] Hz");
      } else if (l.find_first_not_of(" \t") == l.find("unit")) {
        auto k = l.find_first_of("=:", l.find("unit"));
        std::string u = k == std::string::npos ? l.substr(l.find("unit") + 4) : l.substr(k + 1);
        u.erase(0, u.find_first_not_of(" \t"));
        u.erase(u.find_last_not_of(" \t,") + 1);
        try {
          header_unit = loading::parse_accel_unit(u);
        } catch (const std::invalid_argument&) {
          in.fail("unit line " + detail::gm::shown(s) +
                  ": expected 'UNIT = gal' (gal, g or m/s^2)");
        }
      }
      continue;
    }
    data = true;
    detail::gm::check_count(in, acc.size());
    acc.push_back(*v[col]);
  }
  if (!rate)
    throw ground_motion_error(in.name(), 0, "no 'SAMPLING RATE' header line: expected one");
  const auto u = unit ? *unit : header_unit.value_or(loading::accel_unit::gal);
  if (acc.size() < 2)
    throw ground_motion_error(in.name(), 0,
                              std::to_string(acc.size()) + " data lines: expected at least 2");
  auto t = detail::gm::uniform_times(in, acc.size(), 1.0 / *rate);
  return detail::gm::finish(in, std::move(t), std::move(acc), loading::to_si(u));
}

/// Plain two-column time [s] / acceleration text (see the file comment).
[[nodiscard]] inline loading::ground_motion read_plain(const std::filesystem::path& path,
                                                       loading::accel_unit unit) {
  detail::gm::lines in(path);
  std::string s;
  std::vector<double> t, acc;
  bool first = true;
  while (in.next(s)) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos || s[b] == '#') continue;
    const auto tok = detail::gm::split(s, true);
    if (tok.empty()) continue;  // only vertical tabs / form feeds
    const auto v0 = detail::gm::number(tok[0]);
    if (first && !v0) {  // the optional header line
      first = false;
      continue;
    }
    first = false;
    if (tok.size() != 2)
      in.fail(std::to_string(tok.size()) + " fields in " + detail::gm::shown(s) +
              ": expected 2 (time, acceleration)");
    const auto v1 = detail::gm::number(tok[1]);
    if (!v0) in.fail("time " + detail::gm::shown(tok[0]) + ": expected a finite number");
    if (!v1) in.fail("acceleration " + detail::gm::shown(tok[1]) + ": expected a finite number");
    if (!t.empty() && !(*v0 > t.back()))
      in.fail("time " + detail::gm::shown(tok[0]) + " after " + std::to_string(t.back()) +
              ": expected strictly increasing time");
    detail::gm::check_count(in, t.size());
    t.push_back(*v0);
    acc.push_back(*v1);
  }
  return detail::gm::finish(in, std::move(t), std::move(acc), loading::to_si(unit));
}

/// Any format. `unit`: overrides the file's (AT2: g, JMA: header or gal), required for plain,
/// must be empty or gal for K-NET. `component`: JMA only.
[[nodiscard]] inline loading::ground_motion read_ground_motion(
    const std::filesystem::path& path, record_format format,
    std::optional<loading::accel_unit> unit = {}, jma_component component = jma_component::ns) {
  switch (format) {
    case record_format::at2:
      return read_at2(path, unit.value_or(loading::accel_unit::g));
    case record_format::knet:
      if (unit && *unit != loading::accel_unit::gal)
        throw std::invalid_argument("K-NET records are in gal by their scale factor: unit " +
                                    std::string(loading::to_string(*unit)) + " cannot be applied");
      return read_knet(path);
    case record_format::jma:
      return read_jma_csv(path, component, unit);
    case record_format::plain:
      if (!unit)
        throw std::invalid_argument(
            "plain two-column records need an explicit unit (g, gal or m/s^2)");
      return read_plain(path, *unit);
  }
  throw std::invalid_argument("unknown record format");
}

}  // namespace edem::io
