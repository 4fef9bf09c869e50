// SPDX-License-Identifier: MIT
#pragma once
/// What every example program shares (examples only, not part of the library): main()'s
/// error handling and the one flag the shared option parser (cli.hpp) cannot take.

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string_view>

namespace edem_examples {

/// The whole of an example's main(): `return edem_examples::guarded_main("name", argc, argv, run);`.
/// A bad argument (std::invalid_argument) is reported as "name: what" with exit code 2, any
/// other error as "name: error: what" with exit code 1.
template <class Run>
int guarded_main(const char* program, int argc, char** argv, Run run) {
  try {
    return run(argc, argv);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 1;
  }
}

/// Removes every `flag` (an option without a value, e.g. --resume) from argv; true if there
/// was one. cli.hpp takes valued options only.
inline bool take_flag(int& argc, char** argv, std::string_view flag) {
  bool found = false;
  int k = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == flag) {
      found = true;
    } else {
      argv[k++] = argv[i];
    }
  }
  argc = k;
  return found;
}

}  // namespace edem_examples
