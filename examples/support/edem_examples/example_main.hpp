// SPDX-License-Identifier: MIT
#pragma once
/// What every example program shares (examples only, not part of the library): main()'s
/// error handling and exit codes, and the checks of input files.
///
/// Exit codes (README, section "Running the examples"; every example's --help epilog):
///   0  success;
///   1  any other error (while running, writing, ...);
///   2  bad input: an option, a file or a combination refused before anything was created
///      (no --out folder is made by a refused run);
///   3  the run completed and wrote its files, but its characteristic values are undefined
///      (e.g. a short drive that never reaches the load's peak);
///   wall_ida has 4 as well: a case failed (the others' results are written).

#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace edem_examples {

inline constexpr int exit_ok = 0;
inline constexpr int exit_error = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_undefined = 3;

/// The whole of an example's main(): `return edem_examples::guarded_main("name", argc, argv,
/// run);`. A bad argument (std::invalid_argument) is reported as "name: what" with exit code 2, any
/// other error as "name: error: what" with exit code 1.
template <class Run>
int guarded_main(const char* program, int argc, char** argv, Run run) {
  try {
    return run(argc, argv);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return exit_error;
  }
}

/// Refuses (std::invalid_argument: exit code 2) an input file `path` given as `what` (e.g.
/// "RECORD") that is not a readable regular file, naming it: "RECORD 'dir': is a directory".
inline void require_input_file(const std::string& what, const std::filesystem::path& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  const std::string name = what + " '" + path.string() + "'";
  if (ec || !std::filesystem::exists(st)) throw std::invalid_argument(name + ": no such file");
  if (std::filesystem::is_directory(st))
    throw std::invalid_argument(name + ": is a directory, expected a file");
  if (!std::filesystem::is_regular_file(st))
    throw std::invalid_argument(name + ": not a regular file");
  if (std::FILE* f = std::fopen(path.string().c_str(), "rb"))
    std::fclose(f);
  else
    throw std::invalid_argument(name + ": cannot be read");
}

/// Refuses an input directory `path` given as `what` that does not exist or is not one.
inline void require_input_directory(const std::string& what, const std::filesystem::path& path) {
  std::error_code ec;
  const std::string name = what + " '" + path.string() + "'";
  if (!std::filesystem::exists(path, ec)) throw std::invalid_argument(name + ": no such directory");
  if (!std::filesystem::is_directory(path, ec))
    throw std::invalid_argument(name + ": is not a directory");
}

/// Runs `read` (reading the input file `path`), turning any failure into a refusal (exit
/// code 2) that names the file, unless the reader's message already does.
template <class Read>
auto read_input(const std::string& what, const std::filesystem::path& path, Read read) {
  require_input_file(what, path);
  try {
    return read();
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    if (msg.find(path.string()) != std::string::npos)
      throw std::invalid_argument(what + ": " + msg);
    throw std::invalid_argument(what + " '" + path.string() + "': " + msg);
  }
}

/// A word option's value read by `parse` (e.g. io::parse_record_format), its refusal naming
/// the option: "--format: record format 'x' ...".
template <class Parse>
auto parse_word(const std::string& option, const std::string& text, Parse parse) {
  try {
    return parse(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(option + ": " + e.what());
  }
}

}  // namespace edem_examples
