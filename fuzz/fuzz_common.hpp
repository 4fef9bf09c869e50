// SPDX-License-Identifier: MIT
#pragma once
/// Shared by the libFuzzer targets (fuzz/fuzz_*.cpp). Each target defines
/// LLVMFuzzerTestOneInput; the contract checked is the same everywhere: any input gives a
/// result that passes the target's checks, or an exception; never a crash, a sanitizer
/// report, a hang or a NaN in a result. A broken contract calls fail(), which aborts so
/// that libFuzzer records the input.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>  // getpid: the fuzzers are POSIX-only (clang + libFuzzer)

namespace edem_fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "edem fuzz contract violated: %s\n", what);
  std::abort();
}

inline void check(bool ok, const char* what) {
  if (!ok) fail(what);
}

inline void check_finite(double v, const char* what) {
  if (!std::isfinite(v)) fail(what);
}

/// The readers take paths: the input is written to a per-process file (in /dev/shm when
/// it exists, to keep the disk out of the loop) and read back from there.
inline std::filesystem::path input_file(std::string_view data, const char* suffix = ".txt") {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    return std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm")
                                                         : std::filesystem::temp_directory_path();
  }();
  const auto path = dir / ("edem_fuzz_" + std::to_string(::getpid()) + suffix);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  out.close();
  if (!out) fail("cannot write the fuzz input file");
  return path;
}

}  // namespace edem_fuzz
