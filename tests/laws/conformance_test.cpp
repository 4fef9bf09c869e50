// SPDX-License-Identifier: MIT
// Conformance of the nonlinear laws (docs/architecture.md section 4), float and double:
// zero force at zero deformation, force = dE/dd by finite differences inside every branch,
// first loading of every hysteresis rule on the envelope, broken stays broken.
// (The same laws inside one-spring models: model_conformance_test.cpp.)
#include <edem/laws/pentalinear.hpp>
#include <edem/laws/piecewise_linear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

template <class S>
double fd_tolerance() {
  return std::is_same_v<S, float> ? 2e-3 : 1e-7;
}

/// Force = dE/dd at three interior points of every branch [a, b] (m).
template <class L, class S>
void check_energy_derivative(const typename L::template params<S>& p,
                             const std::vector<std::pair<double, double>>& branches) {
  const typename L::template state<S> virgin{};
  for (const auto& [a, b] : branches) {
    const double width = b - a;
    const double h = width * 1e-2;
    for (const double t : {0.2, 0.5, 0.8}) {
      const double d = a + t * width;
      CAPTURE(d);
      const S E_plus = L::energy(p, virgin, static_cast<S>(d + h));
      const S E_minus = L::energy(p, virgin, static_cast<S>(d - h));
      // the actual step in S (the arguments were rounded to S)
      const double dd =
          static_cast<double>(static_cast<S>(d + h)) - static_cast<double>(static_cast<S>(d - h));
      const double fd = static_cast<double>(E_plus - E_minus) / dd;
      typename L::template state<S> st{};
      const double P = static_cast<double>(L::evaluate(p, st, static_cast<S>(d)).force);
      CHECK(fd == doctest::Approx(P).epsilon(fd_tolerance<S>()));
    }
  }
}

/// First (monotonic) loading from the virgin state follows the envelope for every rule.
template <class L, class S>
void check_first_loading(const typename L::template params<S>& p, double to, double step) {
  typename L::template state<S> st{};
  for (double d = 0; std::abs(d) < std::abs(to); d += step) {
    const auto r = L::evaluate(p, st, static_cast<S>(d));
    REQUIRE_FALSE(r.broken);
    CHECK(static_cast<double>(r.force) ==
          doctest::Approx(static_cast<double>(L::envelope_force(p, static_cast<S>(d))))
              .epsilon(1e-5)
              .scale(1.0));
  }
}

template <class L, class S>
void check_zero_and_broken(const typename L::template params<S>& p, S d_break) {
  typename L::template state<S> st{};
  CHECK(L::evaluate(p, st, S(0)).force == S(0));
  // fracture is reported with zero force at the limit and past it (the spring store keeps
  // the spring broken from the first report on: model tests, e.g. specimen_test.cpp)
  const auto r = L::evaluate(p, st, d_break);
  CHECK(r.broken);
  CHECK(r.force == S(0));
  const auto past = L::evaluate(p, st, S(2) * d_break);
  CHECK(past.broken);
  CHECK(past.force == S(0));
}

}  // namespace

TEST_CASE_TEMPLATE("conformance: force = dE/dd inside every branch", S, float, double) {
  const auto cn50 = edem::paper::cn50<S>();
  check_energy_derivative<edem::trilinear, S>(cn50, {{0, 0.6e-3},
                                                     {0.6e-3, 15e-3},
                                                     {15e-3, 25e-3},
                                                     {-0.6e-3, 0},
                                                     {-15e-3, -0.6e-3},
                                                     {-25e-3, -15e-3}});
  for (const auto past : {edem::continuation::hold, edem::continuation::extend}) {
    const auto c120 = edem::paper::c120<S>(past);
    check_energy_derivative<edem::pentalinear, S>(c120, {{0, 0.5e-3},
                                                         {0.5e-3, 13e-3},
                                                         {13e-3, 18e-3},
                                                         {-2e-3, 0},
                                                         {-16e-3, -2e-3},
                                                         {-40e-3, -16e-3}});
  }
  const auto pl = edem::piecewise_linear_envelope::from_points<S>(
      {{S(1e-3), S(100)}, {S(3e-3), S(200)}, {S(4e-3), S(150)}, {S(6e-3), S(250)}},
      edem::continuation::extend);
  check_energy_derivative<edem::piecewise_linear, S>(
      pl, {{0, 1e-3}, {1e-3, 3e-3}, {3e-3, 4e-3}, {4e-3, 6e-3}, {6e-3, 10e-3}, {-3e-3, -1e-3}});
}

TEST_CASE_TEMPLATE("conformance: zero force at rest, fracture at and past the limit", S, float,
                   double) {
  const auto cn50 = edem::paper::cn50<S>();
  const auto c120 = edem::paper::c120<S>();
  check_zero_and_broken<edem::trilinear, S>(cn50, cn50.d3);
  check_zero_and_broken<edem::trilinear_with<edem::elastic_unloading>, S>(cn50, cn50.d3);
  check_zero_and_broken<edem::trilinear_with<edem::slip_pinching>, S>(cn50, -cn50.d3);
  check_zero_and_broken<edem::pentalinear, S>(c120, c120.d3);
  check_zero_and_broken<edem::pentalinear_with<edem::elastic_unloading>, S>(c120, c120.d3);
  check_zero_and_broken<edem::pentalinear_with<edem::slip_pinching>, S>(c120, S(0.03));
}

TEST_CASE_TEMPLATE("conformance: first loading of every rule is the envelope", S, float, double) {
  const auto cn50 = edem::paper::cn50<S>();
  const auto c120 = edem::paper::c120<S>(edem::continuation::extend);
  check_first_loading<edem::trilinear_with<edem::elastic_unloading>, S>(cn50, 24.9e-3, 0.1e-3);
  check_first_loading<edem::trilinear_with<edem::slip_pinching>, S>(cn50, 24.9e-3, 0.1e-3);
  check_first_loading<edem::trilinear_with<edem::slip_pinching>, S>(cn50, -24.9e-3, -0.1e-3);
  check_first_loading<edem::pentalinear_with<edem::elastic_unloading>, S>(c120, 17.9e-3, 0.1e-3);
  check_first_loading<edem::pentalinear_with<edem::elastic_unloading>, S>(c120, -30e-3, -0.1e-3);
  check_first_loading<edem::pentalinear_with<edem::slip_pinching>, S>(c120, -30e-3, -0.1e-3);
  static_assert(edem::LawWithEnergy<edem::trilinear, S>);
  static_assert(edem::LawWithEnergy<edem::pentalinear, S>);
  static_assert(!edem::LawWithEnergy<edem::trilinear_with<edem::slip_pinching>, S>);
  static_assert(!edem::LawWithEnergy<edem::pentalinear_with<edem::elastic_unloading>, S>);
}
