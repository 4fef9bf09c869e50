// SPDX-License-Identifier: MIT
// A consumer of the edem package: composes a model, steps it, checks the physics.
#include <edem/edem.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>

int main() {
  using normal = edem::spring<edem::axial, edem::linear>;
  edem::model<double, 2, edem::no_damping, edem::central_difference, normal> m(1e-3);
  const auto a = m.add_particle({0.0, 0.0}, 1.0);
  const auto b = m.add_particle({1.0, 0.0}, 1.0);
  m.add<normal>({a, b}, {100.0});
  m.fix(a);
  m.set_position(b, {1.01, 0.0});  // stretched by 1 cm, released
  // undamped oscillator, omega = 10 rad/s: after a quarter period the spring is at rest
  // length; run half a period and the stretch is reversed
  const double half_period = 3.14159265358979323846 / 10.0;
  m.run(static_cast<std::uint64_t>(std::lround(half_period / m.dt())));
  const double x = m.particles().position(b)[0];
  std::printf("edem %d.%d.%d: x after half a period = %.5f m (expected 0.99)\n",
              edem::version_major, edem::version_minor, edem::version_patch, x);
  return std::abs(x - 0.99) < 1e-4 ? 0 : 1;
}
