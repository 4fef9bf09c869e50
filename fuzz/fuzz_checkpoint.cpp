// SPDX-License-Identifier: MIT
// Fuzz target: the checkpoint loader (io/checkpoint.hpp) on arbitrary bytes, into a small
// shear wall (all its spring stores, hysteretic law histories, contact: checkpoint_wall.hpp).
//
// The checksum would stop almost every mutation at the header, so the first input byte
// selects a mode: even = the bytes as they are (header checks, length, checksum); odd = the
// rest with the payload length and the checksum recomputed first, so the fuzzer exercises
// the payload parser behind them.
//
// Contract: load succeeds, leaving a model with finite state that can take a step, or
// throws checkpoint_error leaving the model byte-for-byte as it was. Never a crash, a hang,
// a sanitizer report, an allocation from an unchecked count.
#include "checkpoint_wall.hpp"
#include "fuzz_common.hpp"

#include <edem/io/checkpoint.hpp>
#include <edem/specimens/shear_wall.hpp>

#include <string>

namespace {

void put_u64(std::string& s, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i)
    s[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xFFu);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static edem::specimens::shear_wall wall(edem_fuzz::checkpoint_wall_params());
  static const bool with_contact = (edem_fuzz::add_checkpoint_contact(wall.model()), true);
  (void)with_contact;
  static const std::string pristine = edem::io::checkpoint_bytes(wall.model());
  auto& m = wall.model();
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if ((data[0] & 1u) && bytes.size() >= edem::io::checkpoint_header_size) {
    const std::string_view payload =
        std::string_view(bytes).substr(edem::io::checkpoint_header_size);
    put_u64(bytes, 40, payload.size());
    put_u64(bytes, 48, edem::io::ckpt_detail::fnv1a64_of(payload));
  }
  // every run starts from the same state, so that failures are reproducible one by one
  edem::io::restore_checkpoint(m, pristine);
  try {
    (void)edem::io::restore_checkpoint(m, bytes, "fuzz");
  } catch (const edem::io::checkpoint_error&) {
    edem_fuzz::check(edem::io::checkpoint_bytes(m) == pristine, "a refused load changed the model");
    return 0;
  }
  for (const double x : m.particles().x) edem_fuzz::check_finite(x, "loaded a non-finite position");
  for (const double v : m.particles().v) edem_fuzz::check_finite(v, "loaded a non-finite velocity");
  try {
    m.step();  // a loaded state may be far from equilibrium: a clear error is acceptable
  } catch (const edem::nonfinite_state&) {
  }
  return 0;
}
