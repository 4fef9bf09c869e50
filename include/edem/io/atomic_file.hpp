// SPDX-License-Identifier: MIT
#pragma once

#include "../detail/splitmix64.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ios>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

/// Writing result files so that a killed or crashed run leaves each file either complete
/// or absent, never half-written: the data goes to a temporary file next to the target
/// and is renamed onto it only once everything was written without error.
namespace edem::io {

namespace detail {

/// A suffix that two writers (threads, or concurrent runs sharing an output directory)
/// are very unlikely to share. Standard C++ has no getpid(), so randomness plus a
/// process-wide counter stands in for it; the counter alone already separates writers
/// within one process.
inline std::string unique_temp_suffix() {
  static std::atomic<std::uint64_t> counter{0};
  std::uint64_t seed = 0;
  try {
    std::random_device rd;
    seed = (static_cast<std::uint64_t>(rd()) << 32U) ^ static_cast<std::uint64_t>(rd());
  } catch (...) {
    // random_device may be unavailable; the clock still varies between runs.
  }
  seed ^= static_cast<std::uint64_t>(
      std::chrono::high_resolution_clock::now().time_since_epoch().count());
  const std::uint64_t n = counter.fetch_add(1, std::memory_order_relaxed);
  // splitmix64 scramble (the n+1-th number from state `seed`) so similar seeds still give
  // unrelated-looking names.
  const std::uint64_t z =
      edem::detail::splitmix64_mix(seed + edem::detail::splitmix64_gamma * (n + 1));
  static constexpr char hex[] = "0123456789abcdef";
  std::string s(16, '0');
  for (std::size_t i = 0; i < 16; ++i) {
    s[15 - i] = hex[(z >> (4U * i)) & 0xFU];
  }
  return s + "." + std::to_string(n);
}

}  // namespace detail

/// Writes one file atomically. Use `stream()` to write, then `commit()`. If the writer is
/// destroyed without a successful commit (exception, early return), the temporary file is
/// removed and the target path is left exactly as it was.
///
/// Atomicity is against the process dying, not against power loss: standard C++ cannot
/// fsync, so after an OS crash the renamed file may still be empty on some filesystems.
class atomic_file_writer {
 public:
  explicit atomic_file_writer(std::filesystem::path target) : target_(std::move(target)) {
    if (!target_.has_filename()) {
      throw std::invalid_argument("atomic_file_writer: '" + target_.string() +
                                  "' names no file (expected a path ending in a file name)");
    }
    // Same directory as the target, because rename is only atomic within a filesystem.
    temp_ = target_;
    temp_ += ".tmp." + detail::unique_temp_suffix();
    // Binary mode: the bytes written are the bytes stored, on every platform.
    stream_.open(temp_, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!stream_.is_open()) {
      throw std::runtime_error("atomic_file_writer: cannot create temporary file '" +
                               temp_.string() + "' for '" + target_.string() +
                               "' (does the directory exist and is it writable?)");
    }
  }

  atomic_file_writer(const atomic_file_writer&) = delete;
  atomic_file_writer& operator=(const atomic_file_writer&) = delete;
  atomic_file_writer(atomic_file_writer&& other) noexcept
      : target_(std::move(other.target_)),
        temp_(std::move(other.temp_)),
        stream_(std::move(other.stream_)),
        done_(std::exchange(other.done_, true)) {}
  atomic_file_writer& operator=(atomic_file_writer&&) = delete;

  ~atomic_file_writer() { discard(); }

  [[nodiscard]] std::ostream& stream() {
    if (done_) {
      throw std::logic_error("atomic_file_writer: '" + target_.string() +
                             "' was already committed or discarded");
    }
    return stream_;
  }

  void write(std::string_view text) {
    stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  }

  /// Flushes, checks that every write succeeded, and renames the temporary file onto the
  /// target (replacing an existing file). On failure the temporary file is removed and
  /// std::runtime_error is thrown; the target is untouched.
  void commit() {
    if (done_) {
      throw std::logic_error("atomic_file_writer: '" + target_.string() +
                             "' was already committed or discarded");
    }
    stream_.flush();
    const bool write_ok = static_cast<bool>(stream_);
    stream_.close();
    if (!write_ok || stream_.fail()) {
      discard();
      throw std::runtime_error("atomic_file_writer: writing '" + temp_.string() +
                               "' failed (disk full or I/O error); '" + target_.string() +
                               "' was not changed");
    }
    std::error_code ec;
    std::filesystem::rename(temp_, target_, ec);
    if (ec) {
      discard();
      throw std::runtime_error("atomic_file_writer: cannot rename '" + temp_.string() + "' to '" +
                               target_.string() + "': " + ec.message());
    }
    done_ = true;
  }

  /// Abandons the file: the temporary is removed, the target is left as it was.
  void discard() noexcept {
    if (done_) return;
    done_ = true;
    try {
      if (stream_.is_open()) stream_.close();
    } catch (...) {
      // close() only throws if exceptions were enabled on the stream by the caller;
      // the file is being thrown away, so there is nothing to report.
    }
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }

  [[nodiscard]] bool committed_or_discarded() const noexcept { return done_; }
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }
  [[nodiscard]] const std::filesystem::path& temp_path() const noexcept { return temp_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream stream_;
  bool done_ = false;
};

/// Replaces the file at `path` with `contents`, atomically (see atomic_file_writer).
inline void write_file_atomic(const std::filesystem::path& path, std::string_view contents) {
  atomic_file_writer w(path);
  w.write(contents);
  w.commit();
}

/// Makes sure `path` is a directory, creating it and missing parents. Throws
/// std::runtime_error if something that is not a directory already has that name (or a
/// parent's name), because create_directories' own message for that case is cryptic.
inline void ensure_directory(const std::filesystem::path& path) {
  if (path.empty()) {
    throw std::invalid_argument("ensure_directory: empty path (expected a directory name)");
  }
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::exists(st)) {
    if (std::filesystem::is_directory(st)) return;
    throw std::runtime_error("ensure_directory: '" + path.string() +
                             "' exists but is not a directory");
  }
  ec.clear();
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path)) {
    // Name the first existing ancestor that is in the way, the usual cause.
    for (auto p = path.parent_path(); !p.empty() && p != p.parent_path(); p = p.parent_path()) {
      std::error_code ec2;
      const auto pst = std::filesystem::status(p, ec2);
      if (std::filesystem::exists(pst)) {
        if (!std::filesystem::is_directory(pst)) {
          throw std::runtime_error("ensure_directory: cannot create '" + path.string() + "': '" +
                                   p.string() + "' exists but is not a directory");
        }
        break;
      }
    }
    throw std::runtime_error("ensure_directory: cannot create directory '" + path.string() + "'" +
                             (ec ? ": " + ec.message() : std::string{}));
  }
}

}  // namespace edem::io
