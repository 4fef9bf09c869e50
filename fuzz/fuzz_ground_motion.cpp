// SPDX-License-Identifier: MIT
// Fuzz target: the ground-motion record readers (io/ground_motion.hpp). The first byte picks
// the format (at2, knet, jma, plain) and for JMA the component; the rest is the file.
// Contract: a record with >= 2 samples, as many times as accelerations, all finite, time
// strictly increasing; or an exception derived from std::exception (ground_motion_error,
// std::invalid_argument): never a crash, a hang, a sanitizer report or a NaN.
#include "fuzz_common.hpp"

#include <edem/io/ground_motion.hpp>

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  using edem::io::record_format;
  const record_format formats[] = {record_format::at2, record_format::knet, record_format::jma,
                                   record_format::plain};
  const record_format f = formats[data[0] & 3u];
  const auto comp = static_cast<edem::io::jma_component>((data[0] >> 2) % 3);
  std::optional<edem::loading::accel_unit> unit;
  if (f == record_format::plain) unit = edem::loading::accel_unit::gal;
  const auto path =
      edem_fuzz::input_file({reinterpret_cast<const char*>(data) + 1, size - 1}, ".rec");
  try {
    const auto g = edem::io::read_ground_motion(path, f, unit, comp);
    edem_fuzz::check(g.time.size() == g.accel.size(), "time and accel sizes differ");
    edem_fuzz::check(g.time.size() >= 2, "fewer than 2 samples accepted");
    for (std::size_t i = 0; i < g.time.size(); ++i) {
      edem_fuzz::check_finite(g.time[i], "non-finite time");
      edem_fuzz::check_finite(g.accel[i], "non-finite acceleration");
      if (i > 0) edem_fuzz::check(g.time[i] > g.time[i - 1], "time not strictly increasing");
    }
  } catch (const std::exception&) {
  }
  return 0;
}
