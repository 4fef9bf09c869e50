// SPDX-License-Identifier: MIT
#pragma once
/// A tiny command-line parser shared by the examples (examples only, not part of the library).
///
///     double E = 7.5;                                       // GPa
///     edem_examples::cli cli("four_point_bending", "Four-point bending of a timber member.",
///                           "results/four_point_bending");
///     cli.option("E_GPa", E, "modulus of elasticity [GPa]");
///     if (!cli.parse(argc, argv)) return 0;                 // --help was printed
///     std::filesystem::path out = cli.out();
///
/// Accepted: `--out DIR`, `--key value` or `--key=value` for the registered numeric and
/// word (one of a list) options, `--help` / `-h`. Anything else (an unknown option, a missing or non-numeric or
/// non-finite value, a positional argument) throws std::invalid_argument naming it, so a
/// typo never silently runs the default case.

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace edem_examples {

class cli {
 public:
  cli(std::string program, std::string description, std::filesystem::path default_out)
      : m_program(std::move(program)),
        m_description(std::move(description)),
        m_out(std::move(default_out)) {}

  /// Registers `--name <number>`; `value` holds the default and receives the parsed value.
  cli& option(std::string name, double& value, std::string help) {
    return add(std::move(name), &value, std::move(help));
  }
  /// Registers `--name <integer>`.
  cli& option(std::string name, int& value, std::string help) {
    return add(std::move(name), &value, std::move(help));
  }

  /// Registers `--name <word>`, one of `choices`; `value` holds the default.
  cli& option(std::string name, std::string& value, std::string help,
              std::vector<std::string> choices) {
    add(name, &value, std::move(help) + " (" + join(choices) + ")");
    m_choices.push_back({std::move(name), std::move(choices)});
    return *this;
  }

  /// Parses argv. Returns false if --help was given (usage written to `help_out`), true to
  /// run. Throws std::invalid_argument on any bad argument.
  bool parse(int argc, const char* const* argv, std::ostream& help_out = std::cout) {
    for (int k = 1; k < argc; ++k) {
      const std::string_view arg = argv[k];
      if (arg == "--help" || arg == "-h") {
        help_out << usage();
        return false;
      }
      if (arg.substr(0, 2) != "--" || arg.size() == 2)
        throw std::invalid_argument("unexpected argument '" + std::string(arg) +
                                    "' (options start with --; see --help)");
      std::string_view name = arg.substr(2);
      std::string_view text;
      bool inline_value = false;
      if (const auto eq = name.find('='); eq != std::string_view::npos) {
        text = name.substr(eq + 1);
        name = name.substr(0, eq);
        inline_value = true;
      }
      const std::string dashed = "--" + std::string(name);
      entry* e = nullptr;
      if (name != "out") {
        e = find(name);
        if (!e) throw std::invalid_argument("unknown option '" + dashed + "' (see --help)");
      }
      if (!inline_value) {
        if (k + 1 >= argc)
          throw std::invalid_argument("option '" + dashed + "' needs a value");
        text = argv[++k];
      }
      if (!e) {
        if (text.empty()) throw std::invalid_argument("option '--out' needs a directory");
        m_out = std::filesystem::path(std::string(text));
        continue;
      }
      if (auto* word = std::get_if<std::string*>(&e->target)) {
        **word = parse_choice(dashed, std::string(name), text);
        continue;
      }
      std::visit(
          [&](auto* p) {
            using T = std::remove_pointer_t<decltype(p)>;
            if constexpr (!std::is_same_v<T, std::string>) *p = parse_number<T>(dashed, text);
          },
          e->target);
    }
    return true;
  }

  [[nodiscard]] const std::filesystem::path& out() const { return m_out; }

  [[nodiscard]] std::string usage() const {
    std::string u = "usage: " + m_program + " [--out DIR] [--key value ...]\n\n" +
                    m_description + "\n\noptions:\n";
    const auto line = [&](const std::string& left, const std::string& right) {
      std::string l = "  " + left;
      if (l.size() < 28) l.resize(28, ' ');
      else l += "  ";
      u += l + right + "\n";
    };
    line("--out DIR", "output directory (default: " + m_out.string() + ")");
    for (const auto& e : m_entries) {
      const std::string def =
          std::visit([](auto* p) { return show_default(*p); }, e.target);
      line("--" + e.name + " VALUE", e.help + " (default: " + def + ")");
    }
    line("--help", "print this help and exit");
    return u;
  }

 private:
  struct entry {
    std::string name;
    std::variant<double*, int*, std::string*> target;
    std::string help;
  };

  template <class T>
  cli& add(std::string name, T* value, std::string help) {
    if (name.empty() || name == "out" || name == "help" || find(name) ||
        name.find('=') != std::string::npos)
      throw std::logic_error("cli: option name '" + name + "' is empty, reserved or repeated");
    m_entries.push_back({std::move(name), value, std::move(help)});
    return *this;
  }

  entry* find(std::string_view name) {
    for (auto& e : m_entries)
      if (e.name == name) return &e;
    return nullptr;
  }

  template <class T>
  static T parse_number(const std::string& option, std::string_view text) {
    const std::string s(text);
    if constexpr (std::is_same_v<T, int>) {
      int v = 0;
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || ec != std::errc() || end != s.data() + s.size())
        throw std::invalid_argument("option '" + option + "': '" + s + "' is not an integer");
      return v;
    } else {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
        throw std::invalid_argument("option '" + option + "': '" + s +
                                    "' is not a finite number");
      return v;
    }
  }

  std::string parse_choice(const std::string& option, const std::string& name,
                           std::string_view text) const {
    for (const auto& c : m_choices)
      if (c.name == name)
        for (const auto& w : c.allowed)
          if (w == text) return w;
    std::string allowed;
    for (const auto& c : m_choices)
      if (c.name == name) allowed = join(c.allowed);
    throw std::invalid_argument("option '" + option + "': '" + std::string(text) +
                                "' is not one of " + allowed);
  }

  static std::string show_default(double v) {
    std::ostringstream os;
    os << v;  // shortest of %g with 6 digits: 7.5, 0.1, 1e-07
    return os.str();
  }
  static std::string show_default(int v) { return std::to_string(v); }
  static std::string show_default(const std::string& v) { return v; }
  static std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& w : words) out += (out.empty() ? "" : "|") + w;
    return out;
  }
  struct choice_list {
    std::string name;
    std::vector<std::string> allowed;
  };
  std::vector<choice_list> m_choices;

  std::string m_program;
  std::string m_description;
  std::filesystem::path m_out;
  std::vector<entry> m_entries;
};

}  // namespace edem_examples
