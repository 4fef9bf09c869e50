// SPDX-License-Identifier: MIT
// Fuzz target: envelopes and the characteristic-value analysis (analysis/envelope.hpp,
// analysis/characteristic_values.hpp) on arbitrary curves and options.
//
// Input layout: the first 6 doubles (if present) set the options (height, length, alpha,
// ultimate_angle, specific_angle, base_shear_per_length); byte 48, if present, selects
// how the curve is read: 0 = raw doubles (any bit pattern, NaN and inf included),
// 1 = small integers scaled to mm / kN (dense, realistic-looking curves, so the fuzzer
// reaches deep into the analysis instead of stopping at validation). The rest is pairs
// (displacement, load).
//
// Contract: a result with every number finite (and mu >= 1 when defined), or
// std::invalid_argument / std::domain_error / std::runtime_error: never a crash, a hang, a
// sanitizer report or a NaN in the result.
#include "fuzz_common.hpp"

#include <edem/analysis/characteristic_values.hpp>
#include <edem/analysis/envelope.hpp>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace {

double raw_double(const std::uint8_t* p) {
  double v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

void check_result(const edem::characteristic_values& c) {
  using edem_fuzz::check_finite;
  for (const double v : {c.Pmax,        c.d_Pmax,       c.gamma_Pmax,
                         c.d_01,        c.d_04,         c.d_09,
                         c.slope_I,     c.slope_II,     c.intercept_III,
                         c.d_tangent,   c.d_I_III,      c.Py,
                         c.dy,          c.gamma_y,      c.K,
                         c.du,          c.gamma_u,      c.area,
                         c.Pu,          c.dv,           c.gamma_v,
                         c.mu,          c.Ds,           c.P_specific,
                         c.P0_yield,    c.P0_ductility, c.P0_max_load,
                         c.P0_specific, c.P0,           c.wall_ratio})
    check_finite(v, "non-finite characteristic value");
  if (c.P_1_150) check_finite(*c.P_1_150, "non-finite P_1_150");
  if (c.P_1_120) check_finite(*c.P_1_120, "non-finite P_1_120");
}

void check_curve(const edem::curve& c) {
  edem_fuzz::check(c.displacement.size() == c.load.size(), "envelope sizes differ");
  for (std::size_t i = 0; i < c.load.size(); ++i) {
    edem_fuzz::check_finite(c.displacement[i], "non-finite envelope displacement");
    edem_fuzz::check_finite(c.load[i], "non-finite envelope load");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  edem::wall_evaluation_options o;
  o.height = 2.5;
  o.length = 0.9;
  std::size_t pos = 0;
  double* fields[] = {&o.height,         &o.length,         &o.alpha,
                      &o.ultimate_angle, &o.specific_angle, &o.base_shear_per_length};
  for (double* f : fields) {
    if (size - pos < 8) break;
    *f = raw_double(data + pos);
    pos += 8;
  }
  int mode = 0;
  if (pos < size) mode = data[pos++] & 1;
  std::vector<double> d, p;
  if (mode == 0) {
    while (size - pos >= 16 && d.size() < 4096) {
      d.push_back(raw_double(data + pos));
      p.push_back(raw_double(data + pos + 8));
      pos += 16;
    }
  } else {
    while (size - pos >= 2 && d.size() < 4096) {
      d.push_back(static_cast<double>(static_cast<std::int8_t>(data[pos])) * 1e-3);
      p.push_back(static_cast<double>(static_cast<std::int8_t>(data[pos + 1])) * 1e2);
      pos += 2;
    }
  }
  try {
    const auto env = edem::monotonic_envelope(d, p);
    check_curve(env);
    check_result(edem::evaluate_wall(env.displacement, env.load, o));
  } catch (const std::invalid_argument&) {
  } catch (const std::domain_error&) {
  } catch (const std::runtime_error&) {
  }
  try {
    check_result(edem::evaluate_wall(d, p, o));  // the raw curve, without an envelope
  } catch (const std::invalid_argument&) {
  } catch (const std::domain_error&) {
  } catch (const std::runtime_error&) {
  }
  try {
    const auto neg = edem::negative_side(d, p);
    check_curve(neg);
    check_result(edem::evaluate_wall(neg, o));
  } catch (const std::invalid_argument&) {
  } catch (const std::domain_error&) {
  } catch (const std::runtime_error&) {
  }
  return 0;
}
