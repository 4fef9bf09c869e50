// SPDX-License-Identifier: MIT
// Conformance of the nonlinear laws inside one-spring models (double, as the models of the
// library's users): slip and axial kinematics give zero net force, the force on
// the node is -P times the gradient with P from the paper's table (independent reference),
// and the nodal forces are -dE/dx (finite differences of model::spring_energy).
// (Local-axes components and hysteretic laws in models: local_axes_test.cpp,
// specimen_test.cpp.)
#include "law_test_support.hpp"

#include <edem/edem.hpp>
#include <edem/laws/pentalinear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <type_traits>

namespace {

// One model type with all the spring types under test keeps the compile time down; each test
// adds a single spring of one type.
template <class S>
using one_spring_model = edem::model<
    S, 2, edem::no_damping, edem::central_difference, edem::spring<edem::slip, edem::trilinear>,
    edem::spring<edem::axial, edem::trilinear>, edem::spring<edem::axial, edem::pentalinear>>;

template <class S>
double tol_model() {
  return std::is_same_v<S, float> ? 1e-4 : 1e-10;
}

/// Adds particles at xi, xj, builds the spring (rest state), moves j by u, evaluates forces.
template <class S, class Spring, class Params, class... Ref>
one_spring_model<S> loaded(const edem::vec<S, 2>& xi, const edem::vec<S, 2>& xj,
                           const edem::vec<S, 2>& u, const Params& p, const Ref&... ref) {
  one_spring_model<S> m(S(1e-7));
  m.add_particle(xi, S(1));
  m.add_particle(xj, S(1));
  m.template add<Spring>({0, 1}, p, ref...);
  m.set_position(1, xj + u);
  m.evaluate_forces();
  return m;
}

template <class S, class M>
void check_net_zero(const M& m, double scale) {
  const edem::vec<S, 2> f = m.particles().force(0) + m.particles().force(1);
  CHECK(std::abs(static_cast<double>(f[0])) <= tol_model<S>() * scale);
  CHECK(std::abs(static_cast<double>(f[1])) <= tol_model<S>() * scale);
}

template <class S, class M>
void check_force(const M& m, double fx, double fy) {
  const auto fj = m.particles().force(1);
  const double scale = std::abs(fx) + std::abs(fy);
  CHECK(static_cast<double>(fj[0]) ==
        doctest::Approx(fx).epsilon(10 * tol_model<S>()).scale(scale));
  CHECK(static_cast<double>(fj[1]) ==
        doctest::Approx(fy).epsilon(10 * tol_model<S>()).scale(scale));
}

}  // namespace

TEST_CASE("conformance: slip + trilinear in a model") {
  using S = double;
  using nail = edem::spring<edem::slip, edem::trilinear>;
  // slip (3, 4) mm: |s| = 5 mm, P = 0.75 + 1.0 * 4.4/14.4 kN along s/|s| = (0.6, 0.8)
  const edem::vec<S, 2> x(S(0.2), S(0.3));
  const auto m = loaded<S, nail>(x, x, {S(3e-3), S(4e-3)}, edem::paper::cn50<S>());
  const double P = 1e3 * law_test::cn50_kN(5.0);
  check_net_zero<S>(m, P);
  check_force<S>(m, -P * 0.6, -P * 0.8);
  CHECK(static_cast<double>(m.springs<nail>().force[0]) == doctest::Approx(P).epsilon(1e-5));
}

TEST_CASE("conformance: axial + trilinear / pentalinear in a model") {
  using S = double;
  using a_tri = edem::spring<edem::axial, edem::trilinear>;
  using a_pen = edem::spring<edem::axial, edem::pentalinear>;
  // bond along (0.6, 0.8) of length 0.5 m, stretched by 10 mm then shortened by 9 mm
  const edem::vec<S, 2> xi(S(0), S(0)), xj(S(0.3), S(0.4));
  const edem::vec<S, 2> stretch(S(0.006), S(0.008)), shorten(S(-0.0054), S(-0.0072));
  {
    const auto m = loaded<S, a_tri>(xi, xj, stretch, edem::paper::cn50<S>());
    const double P = 1e3 * law_test::cn50_kN(10.0);
    check_net_zero<S>(m, P);
    check_force<S>(m, -P * 0.6, -P * 0.8);  // tension pulls j back
  }
  {
    const auto m = loaded<S, a_tri>(xi, xj, shorten, edem::paper::cn50<S>());
    const double P = 1e3 * law_test::cn50_kN(-9.0);  // antisymmetric: negative
    check_net_zero<S>(m, -P);
    check_force<S>(m, -P * 0.6, -P * 0.8);  // compression pushes j out
  }
  {
    const auto m = loaded<S, a_pen>(xi, xj, shorten, edem::paper::c120<S>());
    const double P = 1e3 * law_test::c120_kN(-9.0);  // -18.5 kN
    check_net_zero<S>(m, -P);
    check_force<S>(m, -P * 0.6, -P * 0.8);
  }
}

TEST_CASE("conformance: nodal force = -dE/dx (finite differences of the model energy)") {
  using S = double;
  using nail = edem::spring<edem::slip, edem::trilinear>;
  using bond = edem::spring<edem::axial, edem::trilinear>;
  using clamp = edem::spring<edem::axial, edem::pentalinear>;
  one_spring_model<S> m(1e-7);
  m.add_particle({0, 0}, 1);
  m.add_particle({0, 0}, 1);
  m.add_particle({0.3, 0.4}, 1);
  m.add<nail>({0, 1}, edem::paper::cn50<S>());
  m.add<clamp>({1, 2}, edem::paper::c120<S>());
  m.add<bond>({0, 2}, edem::paper::cn50<S>());
  // a configuration inside branches (no breakpoint within the FD step): nail slip 4.47 mm,
  // clamp +0.22 mm (first branch), bond +1.0 mm (second branch)
  m.set_position(1, {0.004, -0.002});
  m.set_position(2, {0.3006, 0.4008});
  m.evaluate_forces();
  const double h = 1e-7;
  for (edem::index_t i = 0; i < 3; ++i)
    for (int k = 0; k < 2; ++k) {
      CAPTURE(i);
      CAPTURE(k);
      auto x = m.particles().position(i);
      const auto x0 = x;
      x[k] += h;
      m.set_position(i, x);
      const double e_plus = m.spring_energy();
      x[k] -= 2 * h;
      m.set_position(i, x);
      const double e_minus = m.spring_energy();
      m.set_position(i, x0);
      const double f = m.particles().force(i)[k];
      CHECK(-(e_plus - e_minus) / (2 * h) == doctest::Approx(f).epsilon(1e-6).scale(1.0));
    }
}
