// SPDX-License-Identifier: MIT
#pragma once
/// The examples' command line, on CLI11 (<CLI/CLI.hpp>, Debian libcli11-dev): for the example
/// programs only, the library itself does not include it.
///
///     double E = 7.5;                                       // GPa
///     edem_examples::cli cli("four_point_bending", "Four-point bending of a timber member.",
///                           "results/four_point_bending");
///     cli.option("E_GPa", E, "modulus of elasticity [GPa]", cli::greater(0));
///     if (!cli.parse(argc, argv)) return 0;                 // --help was printed
///     std::filesystem::path out = cli.out();
///
/// Accepted: `--out DIR`, `--key value` or `--key=value` for the registered numeric and word
/// options, flags (`--resume`), at most the registered positional arguments, `--help` / `-h`.
/// Anything else (an unknown option, a missing, non-numeric, non-finite or out-of-range
/// value, a word not in the list, an extra positional argument) throws std::invalid_argument
/// naming the option and the value as typed, so a typo never silently runs the default case
/// and nothing is created before the run is refused. A range's message gives the option's
/// unit, the last `[...]` of its help text: `--d3-mm: -5 is out of range: expected > 0 [mm]`.
///
/// Exit codes of the examples (the default --help epilog,
/// examples/support/edem_examples/example_main.hpp): 0 success, 1 an error while running, 2 bad
/// input (refused before anything was written), 3 the run completed but its characteristic values
/// are undefined.

#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace edem_examples {

class cli {
 public:
  /// The accepted values of a numeric option: an interval, each end open or closed or
  /// absent, and why (printed with a refusal when the reason is not obvious).
  struct range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false, hi_open = false;
    std::string why;
    /// The reason given with a refusal.
    range because(std::string reason) const {
      range r = *this;
      r.why = std::move(reason);
      return r;
    }
    [[nodiscard]] bool contains(double v) const {
      return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
    [[nodiscard]] std::string text(const std::string& unit) const {
      std::string t;
      const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
      if (has_lo && has_hi)
        t = std::string(lo_open ? "(" : "[") + show(lo) + ", " + show(hi) + (hi_open ? ")" : "]");
      else if (has_lo)
        t = std::string(lo_open ? "> " : ">= ") + show(lo);
      else if (has_hi)
        t = std::string(hi_open ? "< " : "<= ") + show(hi);
      else
        t = "any finite number";
      return unit.empty() ? t : t + " " + unit;
    }
  };
  static range greater(double lo) {
    range r;
    r.lo = lo;
    r.lo_open = true;
    return r;
  }
  static range at_least(double lo) {
    range r;
    r.lo = lo;
    return r;
  }
  static range at_most(double hi) {
    range r;
    r.hi = hi;
    return r;
  }
  static range within(double lo, double hi) {
    range r;
    r.lo = lo;
    r.hi = hi;
    return r;
  }
  /// [lo, hi)
  static range below(double lo, double hi) {
    range r = within(lo, hi);
    r.hi_open = true;
    return r;
  }
  static range any() { return {}; }

  cli(std::string program, std::string description, std::filesystem::path default_out)
      : m_app(std::move(description), std::move(program)), m_out_text(default_out.string()) {
    m_app.option_defaults()->multi_option_policy(
        CLI::MultiOptionPolicy::TakeLast);  // the last one given counts
    m_app.add_option("--out", m_out_text, "output directory")
        ->type_name("DIR")
        ->default_str(m_out_text)
        ->check(non_empty());
    m_app.footer(exit_codes());
    m_app.get_formatter()->column_width(34);
  }
  cli(const cli&) = delete;
  cli& operator=(const cli&) = delete;

  /// Registers `--name <number>` accepting the values in `r`; `value` holds the default and
  /// receives the parsed value.
  cli& option(const std::string& name, double& value, std::string help, range r = any()) {
    add_number(name, value, std::move(help), std::move(r), false);
    return *this;
  }
  /// Registers `--name <integer>`.
  cli& option(const std::string& name, int& value, std::string help, range r = any()) {
    add_number(name, value, std::move(help), std::move(r), true);
    return *this;
  }

  /// Registers `--name <word>`, one of `choices`; `value` holds the default.
  cli& option(const std::string& name, std::string& value, std::string help,
              std::vector<std::string> choices) {
    std::string list;
    for (const auto& w : choices) list += (list.empty() ? "" : "|") + w;
    check_name(name);
    m_app.add_option("--" + name, value, std::move(help))
        ->type_name(list)
        ->default_str(value)
        ->check(CLI::Validator(
            [choices, list](std::string& s) -> std::string {
              for (const auto& w : choices)
                if (w == s) return {};
              return "'" + s + "' is not one of " + list;
            },
            "", "choice"));
    return *this;
  }

  /// Registers `--name <text>` (a path, a list, ...: the example checks it); `given(name)`
  /// tells whether it was on the command line.
  cli& text(const std::string& name, std::string& value, std::string help,
            std::string type_name = "TEXT") {
    check_name(name);
    auto* o =
        m_app.add_option("--" + name, value, std::move(help))->type_name(std::move(type_name));
    if (!value.empty()) o->default_str(value);
    o->check(non_empty());
    return *this;
  }

  /// Registers the flag `--name` (no value).
  cli& flag(const std::string& name, bool& value, std::string help) {
    check_name(name);
    m_app.add_flag("--" + name, value, std::move(help));
    return *this;
  }

  /// Registers an optional positional argument NAME (at most one value).
  cli& positional(const std::string& name, std::string& value, std::string help) {
    m_app.add_option(name, value, std::move(help))->check(non_empty());
    return *this;
  }

  /// Adds `text` to the --help epilog, before the exit codes.
  cli& epilog(const std::string& text) {
    m_epilog += text + "\n";
    m_app.footer(m_epilog + exit_codes());
    return *this;
  }

  /// True if `name` (an option without its dashes, or a positional's NAME) was given.
  [[nodiscard]] bool given(const std::string& name) const {
    const auto* o = m_app.get_option_no_throw(
        name.empty() || std::isupper(static_cast<unsigned char>(name[0])) ? name : "--" + name);
    return o != nullptr && o->count() > 0;
  }

  /// Parses argv. Returns false if --help was given (usage written to `help_out`), true to
  /// run. Throws std::invalid_argument on any bad argument, naming it.
  bool parse(int argc, const char* const* argv, std::ostream& help_out = std::cout) {
    try {
      m_app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      help_out << usage();
      return false;
    } catch (const CLI::ParseError& e) {
      throw std::invalid_argument(std::string(e.what()) + " (see --help)");
    }
    return true;
  }

  [[nodiscard]] std::filesystem::path out() const { return std::filesystem::path(m_out_text); }

  [[nodiscard]] std::string usage() const { return m_app.help(); }

  /// The shortest text that reads back as `v` (as the messages show the ranges' ends).
  static std::string show(double v) {
    std::ostringstream os;
    os << v;  // %g with 6 digits: 7.5, 0.1, 1e-07
    return os.str();
  }

 private:
  static std::string exit_codes() {
    return "Exit codes: 0 success; 2 bad input, refused before anything is written; 3 the run\n"
           "completed, but its characteristic values are undefined; 1 any other error.";
  }

  static CLI::Validator non_empty() {
    return CLI::Validator(
        [](std::string& s) -> std::string { return s.empty() ? "an empty value" : std::string{}; },
        "", "non-empty");
  }

  void check_name(const std::string& name) const {
    if (name.empty() || name == "out" || name == "help" || name.find('=') != std::string::npos ||
        m_app.get_option_no_throw("--" + name) != nullptr)
      throw std::logic_error("cli: option name '" + name + "' is empty, reserved or repeated");
  }

  /// The unit of an option: the last "[...]" of its help text ("" if none or "[-]").
  static std::string unit_of(const std::string& help) {
    const auto open = help.rfind('[');
    const auto close = help.rfind(']');
    if (open == std::string::npos || close == std::string::npos || close < open) return {};
    std::string u = help.substr(open, close - open + 1);
    return u == "[-]" ? std::string{} : u;
  }

  template <class T>
  void add_number(const std::string& name, T& value, std::string help, range r, bool integer) {
    check_name(name);
    const std::string unit = unit_of(help);
    const bool limited = std::isfinite(r.lo) || std::isfinite(r.hi);
    if (limited) help += " (accepted: " + r.text("") + ")";
    auto* o = m_app.add_option("--" + name, value, std::move(help))
                  ->type_name(integer ? "INT" : "NUM")
                  ->default_str(integer ? std::to_string(static_cast<long long>(value))
                                        : show(static_cast<double>(value)));
    o->check(CLI::Validator(
        [r, unit, integer](std::string& s) -> std::string {
          double v = 0;
          if (integer) {
            long long n = 0;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
            if (s.empty() || ec != std::errc() || end != s.data() + s.size() ||
                n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max())
              return "'" + s + "' is not an integer";
            v = static_cast<double>(n);
          } else {
            char* end = nullptr;
            errno = 0;
            v = std::strtod(s.c_str(), &end);
            if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
              return "'" + s + "' is not a finite number";
          }
          if (!r.contains(v))
            return s + " is out of range: expected " + r.text(unit) +
                   (r.why.empty() ? "" : " (" + r.why + ")");
          return {};
        },
        "", "range"));
  }

  CLI::App m_app;
  std::string m_out_text;
  std::string m_epilog;
};

}  // namespace edem_examples
