// SPDX-License-Identifier: MIT
// edem/testing/conformance.hpp: the checks a user runs on their own law or kinematics pass
// on the built-in ones (with references written out here, from the paper's table and from
// the geometry), and each fails on a law or kinematics with the fault it is meant to find.
#include "../laws/law_test_support.hpp"

#include <edem/kinematics/angular.hpp>
#include <edem/kinematics/axial.hpp>
#include <edem/kinematics/slip.hpp>
#include <edem/laws/hysteresis.hpp>
#include <edem/laws/linear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>
#include <edem/testing/conformance.hpp>

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

namespace testing_conformance {

/// edem::linear with twice the energy its force implies (E = k d^2): the gradient checks
/// must see it.
struct wrong_energy : edem::linear {
  template <class S>
  static S energy(const params<S>& p, const state<S>&, S d) {
    return p.k * d * d;
  }
};

/// edem::linear with a force at rest (a preload it should not have).
struct preloaded : edem::linear {
  template <class S>
  static edem::law_response<S> evaluate(const params<S>& p, state<S>&, S d) {
    return {p.k * d + S(1), false};
  }
};

/// Axial kinematics whose gradient on node 0 is forgotten: no zero net force.
struct one_sided_axial : edem::axial {
  static constexpr int derived_node = 2;  // none: every node's force comes from its gradient
  template <class S, int D>
  static edem::measurement<S, D, 2> measure(const reference<S, D>& ref,
                                            const std::array<edem::vec<S, D>, 2>& x) {
    auto m = edem::axial::measure<S, D>(ref, x);
    m.gradient[0] = edem::vec<S, D>::Zero();
    return m;
  }
};

using V2 = edem::vec<double, 2>;
using V3 = edem::vec<double, 3>;

}  // namespace testing_conformance

using namespace testing_conformance;

TEST_CASE("edem::testing: the CN50 trilinear law passes every law check") {
  const auto cn50 = edem::paper::cn50<double>();
  // inside each branch, 0.05 mm and more from the knees at 0.6, 15 and 25 mm
  const auto g = edem::testing::law_force_is_energy_gradient<edem::trilinear>(
      cn50, {0.3e-3, 5e-3, 14e-3, 20e-3, -0.3e-3, -20e-3}, 1e-6, 1e-7);
  CHECK_MESSAGE(g.ok(), g.text());
  const auto z = edem::testing::law_zero_at_rest<edem::trilinear>(cn50);
  CHECK_MESSAGE(z.ok(), z.text());
  // the table written out again (law_test_support.hpp, kN and mm)
  const auto f = edem::testing::law_follows<edem::trilinear>(
      cn50, edem::monotonic_path<double>(30e-3, 0.2e-3),
      [](double d) { return law_test::cn50_kN(d * 1e3) * 1e3; }, 1e-12, 1e-9);
  CHECK_MESSAGE(f.ok(), f.text());
  const auto b = edem::testing::law_breaks_between<edem::trilinear>(cn50, 24.9e-3, 25.1e-3, 0.1e-3);
  CHECK_MESSAGE(b.ok(), b.text());
  // the pinched hysteresis follows the envelope on first loading
  const auto pf = edem::testing::law_follows<edem::trilinear_with<edem::slip_pinching>>(
      cn50, edem::monotonic_path<double>(-24e-3, 0.2e-3),
      [](double d) { return law_test::cn50_kN(d * 1e3) * 1e3; }, 1e-12, 1e-9);
  CHECK_MESSAGE(pf.ok(), pf.text());
}

TEST_CASE("edem::testing: each law check fails on the fault it is meant to find") {
  CHECK_FALSE(
      edem::testing::law_force_is_energy_gradient<wrong_energy>({100.0}, {0.01, 0.5}, 1e-6).ok());
  CHECK(edem::testing::law_force_is_energy_gradient<edem::linear>({100.0}, {0.01, 0.5}, 1e-6).ok());
  const auto z = edem::testing::law_zero_at_rest<preloaded>({100.0});
  REQUIRE_FALSE(z.ok());
  CHECK(z.text().find("force at zero deformation is 1") != std::string::npos);
  // a reference 1 % off the law
  const auto cn50 = edem::paper::cn50<double>();
  CHECK_FALSE(edem::testing::law_follows<edem::trilinear>(
                  cn50, edem::monotonic_path<double>(10e-3, 0.5e-3),
                  [](double d) { return 1.01 * law_test::cn50_kN(d * 1e3) * 1e3; }, 1e-6, 1e-9)
                  .ok());
  // fracture expected between 20 and 24 mm: the law breaks at 25
  CHECK_FALSE(edem::testing::law_breaks_between<edem::trilinear>(cn50, 20e-3, 24e-3, 0.1e-3).ok());
  // fracture expected between 26 and 30 mm: it broke before 26
  CHECK_FALSE(edem::testing::law_breaks_between<edem::trilinear>(cn50, 26e-3, 30e-3, 0.1e-3).ok());
}

TEST_CASE("edem::testing: built-in kinematics pass the spring checks in 2-D and 3-D") {
  using edem::testing::spring_force_is_energy_gradient;
  using edem::testing::spring_net_force_and_moment;
  using edem::testing::spring_rigid_motion_invariance;
  const edem::linear::params<double> k{250.0};
  {
    const std::array<V2, 2> rest{V2(0.1, 0.2), V2(1.1, 0.4)}, x{V2(0.12, 0.18), V2(1.2, 0.45)};
    const auto ref = edem::axial::reference_from<double, 2>(rest);
    const auto a = spring_net_force_and_moment<edem::axial, edem::linear, double, 2>(ref, k, x);
    CHECK_MESSAGE(a.ok(), a.text());
    const auto b = spring_force_is_energy_gradient<edem::axial, edem::linear, double, 2>(
        ref, k, x, 1e-6, 1e-6);
    CHECK_MESSAGE(b.ok(), b.text());
    const auto c = spring_rigid_motion_invariance<edem::axial, edem::linear, double, 2>(
        rest, k, x, V2(3.0, -2.0), 0.7);
    CHECK_MESSAGE(c.ok(), c.text());
  }
  {
    const std::array<V3, 2> rest{V3(0, 0, 0), V3(0.5, 0.5, 0.2)},
        x{V3(0.01, 0, -0.02), V3(0.52, 0.47, 0.25)};
    const auto ref = edem::axial::reference_from<double, 3>(rest);
    const auto a = spring_net_force_and_moment<edem::axial, edem::linear, double, 3>(ref, k, x);
    CHECK_MESSAGE(a.ok(), a.text());
    const auto b = spring_force_is_energy_gradient<edem::axial, edem::linear, double, 3>(
        ref, k, x, 1e-6, 1e-6);
    CHECK_MESSAGE(b.ok(), b.text());
  }
  {
    // a nail: coincident nodes at rest, slip of a few mm
    const std::array<V2, 2> rest{V2(0.3, 0.3), V2(0.3, 0.3)}, x{V2(0.3, 0.3), V2(0.304, 0.297)};
    const auto ref = edem::slip::reference_from<double, 2>(rest);
    const auto a = spring_net_force_and_moment<edem::slip, edem::linear, double, 2>(ref, k, x);
    CHECK_MESSAGE(a.ok(), a.text());
    const auto b =
        spring_force_is_energy_gradient<edem::slip, edem::linear, double, 2>(ref, k, x, 1e-7, 1e-6);
    CHECK_MESSAGE(b.ok(), b.text());
  }
  {
    // a bent three-node rotational spring
    const std::array<V2, 3> rest{V2(0, 0), V2(1, 0), V2(2, 0.1)},
        x{V2(0, 0.02), V2(1, -0.01), V2(2, 0.2)};
    const auto ref = edem::angular::reference_from<double, 2>(rest);
    const auto a = spring_net_force_and_moment<edem::angular, edem::linear, double, 2>(ref, k, x);
    CHECK_MESSAGE(a.ok(), a.text());
    const auto b = spring_force_is_energy_gradient<edem::angular, edem::linear, double, 2>(
        ref, k, x, 1e-6, 1e-6);
    CHECK_MESSAGE(b.ok(), b.text());
    const auto c = spring_rigid_motion_invariance<edem::angular, edem::linear, double, 2>(
        rest, k, x, V2(-1.0, 4.0), -2.1);
    CHECK_MESSAGE(c.ok(), c.text());
  }
}

TEST_CASE("edem::testing: each spring check fails on the fault it is meant to find") {
  const std::array<V2, 2> rest{V2(0, 0), V2(1, 0)}, x{V2(0, 0), V2(1.1, 0.05)};
  // a kinematics that forgets one node's gradient: net force and gradient both wrong
  const auto ref = one_sided_axial::reference_from<double, 2>(rest);
  CHECK_FALSE(edem::testing::spring_net_force_and_moment<one_sided_axial, edem::linear, double, 2>(
                  ref, {250.0}, x)
                  .ok());
  CHECK_FALSE(
      edem::testing::spring_force_is_energy_gradient<one_sided_axial, edem::linear, double, 2>(
          ref, {250.0}, x, 1e-6, 1e-6)
          .ok());
  // a law whose energy does not match its force
  const auto ra = edem::axial::reference_from<double, 2>(rest);
  CHECK_FALSE(edem::testing::spring_force_is_energy_gradient<edem::axial, wrong_energy, double, 2>(
                  ra, {250.0}, x, 1e-6, 1e-6)
                  .ok());
}
