// expect-error: cannot take this model's fracture event
// SPDX-License-Identifier: MIT
// An observer whose on_fracture takes a 3-node event, in a model of 5-node springs, would
// never be called; it must not compile. The member is a template (the form docs/extending.md
// shows), which a check for a plain member function would miss.
#include <edem/edem.hpp>

struct narrow_observer {
  int seen = 0;
  template <class Model>
  void on_fracture(const Model&, const edem::fracture_event<double, 3>&) {
    ++seen;
  }
};

int main() {
  edem::model<double, 3, edem::no_damping, edem::central_difference,
              edem::spring<edem::member_torsion, edem::linear>>
      m(1e-4);
  narrow_observer o;
  m.step(o);
}
