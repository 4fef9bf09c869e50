// SPDX-License-Identifier: MIT
#include <doctest/doctest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "edem/io/atomic_file.hpp"
#include "io_test_util.hpp"

namespace fs = std::filesystem;
using edem::io::atomic_file_writer;
using edem::io::test::read_file;
using edem::io::test::temp_dir;

TEST_CASE("io: atomic_file_writer makes the file appear only on commit") {
  temp_dir dir;
  const fs::path target = dir / "result.txt";
  atomic_file_writer w(target);
  CHECK(w.temp_path().parent_path() == target.parent_path());
  CHECK(w.temp_path().filename().string().rfind("result.txt.tmp.", 0) == 0);
  w.stream() << "line 1\n";
  w.write("line 2\n");
  CHECK_FALSE(fs::exists(target));
  CHECK(fs::exists(w.temp_path()));
  w.commit();
  CHECK(fs::exists(target));
  CHECK(read_file(target) == "line 1\nline 2\n");
  CHECK_FALSE(fs::exists(w.temp_path()));
  CHECK(dir.entries() == std::vector<std::string>{"result.txt"});
  CHECK_THROWS_AS(w.commit(), std::logic_error);
}

TEST_CASE("io: atomic_file_writer destroyed without commit leaves nothing behind") {
  temp_dir dir;
  const fs::path target = dir / "never.txt";
  fs::path temp;
  {
    atomic_file_writer w(target);
    temp = w.temp_path();
    w.stream() << "partial";
    CHECK(fs::exists(temp));
  }
  CHECK_FALSE(fs::exists(temp));
  CHECK_FALSE(fs::exists(target));
  CHECK(dir.entries().empty());
}

TEST_CASE("io: an uncommitted rewrite keeps the previous file intact") {
  temp_dir dir;
  const fs::path target = dir / "summary.json";
  edem::io::write_file_atomic(target, "old");
  {
    atomic_file_writer w(target);
    w.write("new but interrupted");
    // simulated crash: no commit
  }
  CHECK(read_file(target) == "old");
  edem::io::write_file_atomic(target, std::string("new\r\n\0x", 7));
  CHECK(read_file(target) == std::string("new\r\n\0x", 7));
  CHECK(dir.entries() == std::vector<std::string>{"summary.json"});
}

TEST_CASE("io: moved atomic_file_writer commits once and cleans up once") {
  temp_dir dir;
  const fs::path target = dir / "moved.txt";
  atomic_file_writer a(target);
  a.write("abc");
  atomic_file_writer b(std::move(a));
  CHECK(a.committed_or_discarded());
  b.commit();
  CHECK(read_file(target) == "abc");
}

TEST_CASE("io: atomic_file_writer reports a missing directory") {
  temp_dir dir;
  const fs::path target = dir / "no_such_dir" / "x.txt";
  try {
    atomic_file_writer w(target);
    FAIL("expected std::runtime_error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("x.txt") != std::string::npos);
  }
  CHECK_THROWS_AS(atomic_file_writer(dir.path() / ""), std::invalid_argument);
}

TEST_CASE("io: ensure_directory creates nested directories and rejects files") {
  temp_dir dir;
  const fs::path nested = dir / "a" / "b" / "c";
  edem::io::ensure_directory(nested);
  CHECK(fs::is_directory(nested));
  edem::io::ensure_directory(nested);  // idempotent
  CHECK(fs::is_directory(nested));

  const fs::path file = dir / "plain_file";
  edem::io::write_file_atomic(file, "x");
  try {
    edem::io::ensure_directory(file);
    FAIL("expected std::runtime_error");
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    CHECK(msg.find("plain_file") != std::string::npos);
    CHECK(msg.find("not a directory") != std::string::npos);
  }
  try {
    edem::io::ensure_directory(file / "sub");
    FAIL("expected std::runtime_error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("not a directory") != std::string::npos);
  }
  CHECK_THROWS_AS(edem::io::ensure_directory(""), std::invalid_argument);
}
