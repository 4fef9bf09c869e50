// expect-error: edem hysteresis rule: missing `static S force
// SPDX-License-Identifier: MIT
// A hysteresis rule without force() is rejected with a message naming the missing member,
// when a spring with the law is added to a model.
#include <edem/edem.hpp>

struct forceless_rule {
  static constexpr bool elastic = false;
  template <class S>
  struct state {};
  template <class Pos, class Neg>
  static void validate(const Pos&, const Neg&) {}
};

int main() {
  using nail = edem::spring<edem::slip, edem::hysteretic<edem::trilinear_envelope, forceless_rule>>;
  edem::model<double, 2, edem::no_damping, edem::central_difference, nail> m(1e-4);
  m.add_particle({0, 0}, 1.0);
  m.add_particle({0, 0}, 1.0);
  m.add<nail>({0, 1}, edem::paper::cn50<double>());
}
