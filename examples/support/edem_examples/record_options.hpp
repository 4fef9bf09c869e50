// SPDX-License-Identifier: MIT
#pragma once
/// What the record-reading examples (wall_earthquake, response_spectrum, wall_ida) share
/// about their record options (examples only, not part of the library).

#include <edem/io/ground_motion.hpp>

#include <stdexcept>
#include <string>

namespace edem_examples {

/// The JMA component named by `--component`: ns, ew or ud, in either case.
inline edem::io::jma_component parse_jma_component(const std::string& v) {
  if (v == "ns" || v == "NS") return edem::io::jma_component::ns;
  if (v == "ew" || v == "EW") return edem::io::jma_component::ew;
  if (v == "ud" || v == "UD") return edem::io::jma_component::ud;
  throw std::invalid_argument("--component: '" + v + "' is not one of ns|ew|ud");
}

}  // namespace edem_examples
