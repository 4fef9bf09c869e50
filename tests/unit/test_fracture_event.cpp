// SPDX-License-Identifier: MIT
// fracture_event's node list (model/events.hpp): sized by the model's largest kinematics
// arity, and converted for observers that take the library's default event.
#include <edem/edem.hpp>

#include <doctest/doctest.h>

#include <type_traits>

namespace {
using axial_only = edem::model<double, 2, edem::no_damping, edem::central_difference,
                               edem::spring<edem::axial, edem::trilinear>>;
using with_angles =
    edem::model<double, 2, edem::no_damping, edem::central_difference,
                edem::spring<edem::axial, edem::linear>, edem::spring<edem::angular, edem::linear>>;
static_assert(axial_only::max_arity == 2);
static_assert(with_angles::max_arity == 3);
static_assert(
    std::is_same_v<decltype(axial_only::fracture_event_type::nodes), std::array<edem::index_t, 2>>);
static_assert(std::is_convertible_v<edem::fracture_event<double, 2>, edem::fracture_event<double>>);
static_assert(
    !std::is_convertible_v<edem::fracture_event<double>, edem::fracture_event<double, 2>>);

/// Takes the model's own event type (two nodes).
struct exact_observer {
  std::vector<axial_only::fracture_event_type> events;
  void on_fracture(const axial_only&, const axial_only::fracture_event_type& e) {
    events.push_back(e);
  }
};
}  // namespace

TEST_CASE("fracture_event: two nodes for an axial model, to exact and default observers") {
  // a nail (trilinear slip-free axial spring) pulled past D3 = 25 mm at 1 mm per step
  const double dt = 1e-3;
  axial_only m(dt);
  m.add_particle({0, 0}, 1.0);
  m.add_particle({1, 0}, 1.0);
  m.fix(0);
  m.prescribe_velocity(1, 0, 1.0);
  m.fix(1, 1);
  m.allow_unstable_dt();
  m.add<edem::spring<edem::axial, edem::trilinear>>({0, 1}, edem::paper::cn50<double>());
  exact_observer exact;
  edem::fracture_recorder<double> wide;  // fracture_event<double, 5>: five nodes
  struct both {
    exact_observer* a;
    edem::fracture_recorder<double>* b;
    void on_fracture(const axial_only& model, const axial_only::fracture_event_type& e) {
      a->on_fracture(model, e);
      b->on_fracture(model, e);  // converts
    }
  } obs{&exact, &wide};
  m.run(40, obs);
  REQUIRE(exact.events.size() == 1);
  REQUIRE(wide.events.size() == 1);
  CHECK(exact.events[0].arity == 2);
  CHECK(exact.events[0].nodes[0] == 0);
  CHECK(exact.events[0].nodes[1] == 1);
  CHECK(wide.events[0].nodes[0] == 0);
  CHECK(wide.events[0].nodes[1] == 1);
  CHECK(wide.events[0].nodes[2] == 0);  // not a node: left at its default
  CHECK(wide.events[0].step == exact.events[0].step);
  CHECK(wide.events[0].deformation == exact.events[0].deformation);
  // a recorder of the default event directly as the observer, by conversion
  axial_only m2(dt);
  m2.add_particle({0, 0}, 1.0);
  m2.add_particle({1, 0}, 1.0);
  m2.fix(0);
  m2.prescribe_velocity(1, 0, 1.0);
  m2.fix(1, 1);
  m2.allow_unstable_dt();
  m2.add<edem::spring<edem::axial, edem::trilinear>>({0, 1}, edem::paper::cn50<double>());
  edem::fracture_recorder<double> direct;
  m2.run(40, direct);
  REQUIRE(direct.events.size() == 1);
  CHECK(direct.events[0].step == exact.events[0].step);
}
