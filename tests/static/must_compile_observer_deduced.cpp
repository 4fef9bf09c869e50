// SPDX-License-Identifier: MIT
// A valid observer whose on_fracture is a template with a deduced return type, and whose
// body needs the model's own event width (5 nodes here): the check for observers that take
// a narrower event (model/fracture.hpp) must not instantiate it with narrower events.
#include <edem/edem.hpp>

#include <array>

namespace {

struct deduced_observer {
  edem::index_t last = -1;
  auto on_fracture(const auto&, const auto& e) {
    const std::array<edem::index_t, 5> n = e.nodes;
    last = n[0];
    return n[4];
  }
};

[[maybe_unused]] void step_with_deduced_observer() {
  edem::model<double, 3, edem::no_damping, edem::central_difference,
              edem::spring<edem::member_torsion, edem::linear>>
      m(1e-4);
  deduced_observer o;
  m.step(o);
}

}  // namespace
