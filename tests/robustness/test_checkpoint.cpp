// SPDX-License-Identifier: MIT
// Checkpoint and restart (io/checkpoint.hpp): a run split at two points and resumed from
// files in fresh models is bit-identical to the unbroken run; another model, another
// version, a truncated or a corrupted file is refused with a clear error, and a refused
// load leaves the model exactly as it was.
//
// The reference of the bit-identical test is the unbroken run itself: equality is exact
// (operator== on every double of x, v, f, damping, spring forces; the canonical bytes of
// every law history), not a tolerance.
#include <doctest/doctest.h>

#include <edem/io/checkpoint.hpp>
#include <edem/specimens/shear_wall.hpp>

#include "../support/expect_error.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

namespace {

using edem::specimens::shear_wall;
using edem::specimens::shear_wall_params;
namespace io = edem::io;

/// A coarse, fast wall (42 particles): nails every 450 mm, driven at 5 m/s (500 x the
/// test rate) so that nails break within ~1400 steps (the first one at step 1367 with these
/// settings). Dynamically violent, but deterministic, which is all this test needs.
shear_wall_params fast_wall() {
  shear_wall_params p;
  p.nail_spacing = 0.45;
  p.cell = 0.45;
  p.member_spacing = 0.45;
  p.rate = 5.0;
  p.max_displacement = 0.3;
  return p;
}

std::filesystem::path temp_dir(const char* name) {
  auto d = std::filesystem::temp_directory_path() / ("edem_robustness_" + std::string(name));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void write_file(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

template <class M>
void check_identical(const M& a, const M& b) {
  const auto& pa = a.particles();
  const auto& pb = b.particles();
  CHECK(a.step_count() == b.step_count());
  CHECK(a.time() == b.time());
  CHECK(a.broken_count() == b.broken_count());
  CHECK(pa.x == pb.x);
  CHECK(pa.v == pb.v);
  CHECK(pa.f == pb.f);
  CHECK(pa.damping == pb.damping);
  // memcmp as well: == treats -0 and +0 as equal, bit-identical does not
  REQUIRE(pa.x.size() == pb.x.size());
  CHECK(std::memcmp(pa.x.data(), pb.x.data(), pa.x.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(pa.v.data(), pb.v.data(), pa.v.size() * sizeof(double)) == 0);
  std::apply(
      [&](const auto&... sa) {
        std::apply(
            [&](const auto&... sb) {
              (
                  [&](const auto& x, const auto& y) {
                    CHECK(x.broken == y.broken);
                    CHECK(x.force == y.force);
                    CHECK(x.dashpot == y.dashpot);
                  }(sa, sb),
                  ...);
            },
            b.stores());
      },
      a.stores());
  // everything else, law histories included, in canonical form
  CHECK(io::checkpoint_bytes(a) == io::checkpoint_bytes(b));
}

}  // namespace

TEST_CASE("checkpoint: struct fields are decomposed one by one (no padding bytes)") {
  using edem::io::ckpt_detail::field_count;
  using wall = shear_wall::model_type;
  using nail_store = wall::store_type<shear_wall::nail_spring>;
  using joint_store = wall::store_type<shear_wall::joint_axial>;
  using bearing_store = wall::store_type<shear_wall::bearing_spring>;
  // bearing params: 4 doubles and a one-byte enum (7 bytes of padding in memory)
  static_assert(field_count<bearing_store::params_type>() == 5);
  static_assert(field_count<joint_store::params_type>() ==
                6);                                            // the clamp's trilinear tension side
  static_assert(field_count<nail_store::params_type>() == 6);  // trilinear: d1 p1 d2 p2 d3 p3
  static_assert(field_count<nail_store::reference_type>() == 1);  // slip: the offset vector
  // the file does not depend on padding: two builds of the same wall give the same bytes
  shear_wall a(fast_wall()), b(fast_wall());
  CHECK(io::model_fingerprint(a.model()) == io::model_fingerprint(b.model()));
  CHECK(io::checkpoint_bytes(a.model()) == io::checkpoint_bytes(b.model()));
}

TEST_CASE(
    "checkpoint: shear wall split at two points resumes bit-identically, springs broken before the "
    "second split") {
  constexpr std::uint64_t split1 = 1000, split2 = 2000, total = 3000;
  const auto dir = temp_dir("split");

  shear_wall ref(fast_wall());
  ref.run({}, {}, total);
  REQUIRE(ref.model().step_count() == total);

  {
    shear_wall w(fast_wall());
    w.run({}, {}, split1);
    CHECK(w.model().broken_count() == 0);
    io::save_checkpoint(w.model(), dir / "a.ckpt", "first");
  }
  {
    shear_wall w(fast_wall());
    CHECK(io::load_checkpoint(w.model(), dir / "a.ckpt") == "first");
    CHECK(w.model().step_count() == split1);
    w.run({}, {}, split2 - split1);
    // the second split point lies after the first fractures (nails break from step ~1367)
    CHECK(w.model().broken_count() > 0);
    io::save_checkpoint(w.model(), dir / "b.ckpt", "second");
  }
  shear_wall w(fast_wall());
  CHECK(io::load_checkpoint(w.model(), dir / "b.ckpt") == "second");
  w.run({}, {}, total - split2);
  CHECK(ref.model().broken_count() > 0);
  check_identical(ref.model(), w.model());
  // only one file per checkpoint: no temporaries left behind by the atomic writes
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  CHECK(files == 2);
  std::filesystem::remove_all(dir);
}

TEST_CASE("checkpoint: a model that already ran can be rewound to a checkpoint") {
  shear_wall a(fast_wall());
  a.run({}, {}, 500);
  const std::string bytes = io::checkpoint_bytes(a.model());
  a.run({}, {}, 1500);  // past the first fractures
  shear_wall b(fast_wall());
  b.run({}, {}, 2000);
  // rewind a to 500 and replay: same as b
  io::restore_checkpoint(a.model(), bytes);
  CHECK(a.model().step_count() == 500);
  a.run({}, {}, 1500);
  check_identical(a.model(), b.model());
}

TEST_CASE("checkpoint: a checkpoint of another model is refused, the model unchanged") {
  shear_wall a(fast_wall());
  a.run({}, {}, 10);
  const std::string bytes = io::checkpoint_bytes(a.model());

  auto other = fast_wall();
  other.nail_spacing = 0.3;  // another topology
  shear_wall b(other);
  const std::string before = io::checkpoint_bytes(b.model());
  edem_test::expect_error<io::checkpoint_error>(
      [&] { io::restore_checkpoint(b.model(), bytes, "x.ckpt"); },
      {"checkpoint 'x.ckpt'", "fingerprint", "another model"});
  CHECK(io::checkpoint_bytes(b.model()) == before);

  auto stiffer = fast_wall();
  stiffer.rod_stiffness *= 2;  // same topology, another parameter
  shear_wall c(stiffer);
  edem_test::expect_error<io::checkpoint_error>([&] { io::restore_checkpoint(c.model(), bytes); },
                                                {"fingerprint"});
  auto damped = fast_wall();
  damped.damping_h = 0.02;  // another damping
  shear_wall d(damped);
  edem_test::expect_error<io::checkpoint_error>([&] { io::restore_checkpoint(d.model(), bytes); },
                                                {"fingerprint"});
  // same springs, other supports or loads (detail::model_access::describe_setup)
  shear_wall e(fast_wall());
  e.model().add_roller(0, 1, -1.0, edem::roller_side::above_min);  // one more support
  edem_test::expect_error<io::checkpoint_error>([&] { io::restore_checkpoint(e.model(), bytes); },
                                                {"fingerprint"});
  shear_wall g(fast_wall());
  g.model().add_load(0, {1.0, 0.0});  // one more nodal load
  edem_test::expect_error<io::checkpoint_error>([&] { io::restore_checkpoint(g.model(), bytes); },
                                                {"fingerprint"});
  shear_wall h(fast_wall());
  h.model().set_gravity({0.0, -9.81});  // gravity switched on
  edem_test::expect_error<io::checkpoint_error>([&] { io::restore_checkpoint(h.model(), bytes); },
                                                {"fingerprint"});
  // and the unchanged wall still accepts it (the cases above differ only in the setup)
  shear_wall same(fast_wall());
  io::restore_checkpoint(same.model(), bytes);
  CHECK(same.model().step_count() == 10);
}

TEST_CASE("checkpoint: another format or library version, scalar size or dimension is refused") {
  shear_wall a(fast_wall());
  const std::string good = io::checkpoint_bytes(a.model());
  auto patched = [&](std::size_t offset, std::uint32_t value) {
    std::string s = good;
    for (int i = 0; i < 4; ++i)
      s[offset + static_cast<std::size_t>(i)] = static_cast<char>((value >> (8 * i)) & 0xFFu);
    return s;
  };
  shear_wall b(fast_wall());
  const std::string newer = "format version = " + std::to_string(io::checkpoint_format_version + 1);
  const std::string current = "reads version " + std::to_string(io::checkpoint_format_version);
  edem_test::expect_error<io::checkpoint_error>(
      [&] { io::restore_checkpoint(b.model(), patched(8, io::checkpoint_format_version + 1)); },
      {newer.c_str(), current.c_str()});
  edem_test::expect_error<io::checkpoint_error>(
      [&] { io::restore_checkpoint(b.model(), patched(12, 9)); },
      {"written by edem 9.", "this is edem"});
  edem_test::expect_error<io::checkpoint_error>(
      [&] { io::restore_checkpoint(b.model(), patched(24, 4)); }, {"scalar size = 4 bytes", "8"});
  edem_test::expect_error<io::checkpoint_error>(
      [&] { io::restore_checkpoint(b.model(), patched(28, 3)); }, {"dimension = 3", "2-D"});
  std::string not_ckpt = good;
  not_ckpt[0] = 'X';
  edem_test::expect_error<io::checkpoint_error>(
      [&] { io::restore_checkpoint(b.model(), not_ckpt); }, {"not an edem checkpoint"});
  edem_test::expect_error<io::checkpoint_error>(
      [&] { io::load_checkpoint(b.model(), "/nonexistent/dir/x.ckpt"); },
      {"cannot open", "/nonexistent/dir/x.ckpt"});
}

TEST_CASE("checkpoint: every truncation is detected and never half-loads") {
  shear_wall a(fast_wall());
  a.run({}, {}, 1500);
  const std::string good = io::checkpoint_bytes(a.model(), "user data");
  shear_wall b(fast_wall());
  b.run({}, {}, 7);
  const std::string before = io::checkpoint_bytes(b.model());
  int refused = 0;
  for (std::size_t n = 0; n < good.size(); ++n) {
    try {
      io::restore_checkpoint(b.model(), std::string_view(good).substr(0, n));
    } catch (const io::checkpoint_error& e) {
      const std::string msg = e.what();
      const bool named =
          msg.find("truncated") != std::string::npos || msg.find("shorter") != std::string::npos;
      if (!named) CAPTURE(msg);
      CHECK(named);
      ++refused;
    }
  }
  CHECK(refused == static_cast<int>(good.size()));
  // a trailing byte is refused too
  edem_test::expect_error<io::checkpoint_error>(
      [&] { io::restore_checkpoint(b.model(), good + "x"); }, {"trailing bytes"});
  CHECK(io::checkpoint_bytes(b.model()) == before);
}

TEST_CASE("checkpoint: every single-byte corruption is detected and never half-loads") {
  shear_wall a(fast_wall());
  a.run({}, {}, 1500);
  const std::string good = io::checkpoint_bytes(a.model());
  shear_wall b(fast_wall());
  const std::string before = io::checkpoint_bytes(b.model());
  int refused = 0;
  std::string bad = good;
  for (std::size_t k = 0; k < good.size(); ++k) {
    bad[k] = static_cast<char>(good[k] ^ 0x10);
    try {
      io::restore_checkpoint(b.model(), bad);
    } catch (const io::checkpoint_error&) {
      ++refused;
    }
    bad[k] = good[k];
  }
  CHECK(refused == static_cast<int>(good.size()));
  CHECK(io::checkpoint_bytes(b.model()) == before);
  // the payload checksum is what catches a flipped state byte
  bad[good.size() - 20] = static_cast<char>(bad[good.size() - 20] ^ 1);
  edem_test::expect_error<io::checkpoint_error>([&] { io::restore_checkpoint(b.model(), bad); },
                                                {"checksum", "corrupted"});
}

TEST_CASE("checkpoint: an atomic save replaces the old checkpoint, a file on disk round-trips") {
  const auto dir = temp_dir("atomic");
  shear_wall a(fast_wall());
  a.run({}, {}, 100);
  io::save_checkpoint(a.model(), dir / "c.ckpt");
  a.run({}, {}, 100);
  io::save_checkpoint(a.model(), dir / "c.ckpt");
  CHECK(read_file(dir / "c.ckpt") == io::checkpoint_bytes(a.model()));
  // a file cut short on disk (e.g. copied while being written by a non-atomic tool)
  const std::string s = read_file(dir / "c.ckpt");
  write_file(dir / "cut.ckpt", s.substr(0, s.size() / 2));
  shear_wall b(fast_wall());
  edem_test::expect_error<io::checkpoint_error>(
      [&] { io::load_checkpoint(b.model(), dir / "cut.ckpt"); }, {"cut.ckpt", "truncated"});
  CHECK(b.model().step_count() == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("checkpoint: user blob helpers round-trip and reject short data") {
  io::blob_writer w;
  w.put<std::uint64_t>(42)
      .put(3.25)
      .put(true)
      .put_vector(std::vector<double>{1.0, -0.0, 1e300})
      .put_string("abc");
  io::blob_reader r(w.bytes());
  CHECK(r.get<std::uint64_t>("n") == 42);
  CHECK(r.get<double>("x") == 3.25);
  CHECK(r.get<bool>("b"));
  const auto v = r.get_vector<double>("v");
  REQUIRE(v.size() == 3);
  CHECK(std::signbit(v[1]));
  CHECK(v[2] == 1e300);
  CHECK(r.get_string("s") == "abc");
  CHECK(r.remaining() == 0);
  edem_test::expect_error<io::checkpoint_error>([&] { (void)r.get<double>("curve rows"); },
                                                {"curve rows", "ends"});
  io::blob_writer huge;
  huge.put<std::uint64_t>(1ULL << 60);
  io::blob_reader hr(huge.bytes());
  edem_test::expect_error<io::checkpoint_error>([&] { (void)hr.get_vector<double>("samples"); },
                                                {"samples", "exceeds"});
}

TEST_CASE("checkpoint: a well-formed checkpoint with a non-finite state is refused") {
  shear_wall a(fast_wall());
  a.run({}, {}, 10);
  std::string bytes = io::checkpoint_bytes(a.model());
  // payload: step (8), time (8), fracture count (8), count of x (8), then x[0]
  const std::size_t x0 = io::checkpoint_header_size + 32;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(bytes.data() + x0, &nan, sizeof nan);
  // a valid checksum over the changed payload, so that the value check is what refuses it
  const std::uint64_t sum =
      io::ckpt_detail::fnv1a64_of(std::string_view(bytes).substr(io::checkpoint_header_size));
  for (int i = 0; i < 8; ++i)
    bytes[48 + static_cast<std::size_t>(i)] = static_cast<char>((sum >> (8 * i)) & 0xFFu);
  shear_wall b(fast_wall());
  edem_test::expect_error<io::checkpoint_error>([&] { io::restore_checkpoint(b.model(), bytes); },
                                                {"particle positions", "entry 0 is not finite"});
  CHECK(b.model().step_count() == 0);
}
