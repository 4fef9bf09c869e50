// SPDX-License-Identifier: MIT
// Fuzz target: io::read_csv_numeric on arbitrary bytes. Contract: a table whose every row
// has as many values as the header has (non-empty) names, or std::runtime_error.
// (The reader accepts "nan"/"inf" on purpose, so values are not required to be finite.)
#include "fuzz_common.hpp"

#include <edem/io/csv.hpp>

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = edem_fuzz::input_file({reinterpret_cast<const char*>(data), size}, ".csv");
  try {
    const auto t = edem::io::read_csv_numeric(path);
    edem_fuzz::check(!t.header.empty(), "empty header accepted");
    for (const auto& h : t.header) edem_fuzz::check(!h.empty(), "empty column name accepted");
    for (const auto& r : t.rows)
      edem_fuzz::check(r.size() == t.header.size(), "ragged row accepted");
    if (!t.rows.empty()) (void)t.column(t.header.front());
  } catch (const std::runtime_error&) {
    // a clear error is a valid outcome
  }
  return 0;
}
