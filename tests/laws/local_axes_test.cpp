// SPDX-License-Identifier: MIT
// Local-axes joint components (kinematics/local_axes.hpp): deformation and gradient against
// hand formulas and finite differences, references and their validation; the breakable<>
// adapter (laws/breakable.hpp). The frame joint in a model: frame_joint_test.cpp.
#include <edem/kinematics/local_axes.hpp>
#include <edem/laws/breakable.hpp>
#include <edem/laws/linear.hpp>

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <type_traits>

TEST_CASE_TEMPLATE("local axes: deformation and gradient of both components (2-D)", S, float,
                   double) {
  using edem::vec;
  // member axis at 30 degrees; n = (cos, sin), t = perp(n) = (-sin, cos)
  const double c = std::sqrt(3.0) / 2, s = 0.5;
  const vec<S, 2> axis(S(2 * c), S(2 * s));
  const vec<S, 2> s0(S(0.01), S(-0.02));
  const auto ra = edem::local_axes::axial<S, 2>(axis, s0);
  const auto rs = edem::local_axes::shear<S>(axis, s0);
  CHECK_NOTHROW(edem::axial_component::validate<S, 2>(ra));
  CHECK_NOTHROW(edem::shear_component::validate<S, 2>(rs));
  const std::array<vec<S, 2>, 2> x{vec<S, 2>(S(1), S(1)),
                                   vec<S, 2>(S(1 + 0.01 + 0.003), S(1 - 0.02 + 0.004))};
  // relative displacement u = (3, 4) mm
  const auto ma = edem::axial_component::measure<S, 2>(ra, x);
  const auto ms = edem::shear_component::measure<S, 2>(rs, x);
  const double tolS = std::is_same_v<S, float> ? 1e-5 : 1e-12;
  CHECK(static_cast<double>(ma.deformation) ==
        doctest::Approx(c * 3e-3 + s * 4e-3).epsilon(1e-4).scale(tolS));
  CHECK(static_cast<double>(ms.deformation) ==
        doctest::Approx(-s * 3e-3 + c * 4e-3).epsilon(1e-4).scale(tolS));
  CHECK(static_cast<double>(ma.gradient[1][0]) == doctest::Approx(c));
  CHECK(static_cast<double>(ma.gradient[1][1]) == doctest::Approx(s));
  CHECK(static_cast<double>(ms.gradient[1][0]) == doctest::Approx(-s));
  CHECK(static_cast<double>(ms.gradient[1][1]) == doctest::Approx(c));
  CHECK((ma.gradient[0] + ma.gradient[1]).norm() == S(0));
  // the stiffness matrix is k g g^T
  const auto K = edem::axial_component::stiffness_matrix<S, 2>(ra, x, S(10));
  CHECK(static_cast<double>(K(2, 2)) == doctest::Approx(10 * c * c));
  CHECK(static_cast<double>(K(0, 3)) == doctest::Approx(-10 * c * s));
}

TEST_CASE("local axes: gradient by finite differences, 3-D with an explicit shear direction") {
  using edem::vec;
  const vec<double, 3> axis(0, 0, 3);
  const vec<double, 3> t(1, 1, 0);
  const vec<double, 3> s0(0.1, 0, 0);
  const auto ra = edem::local_axes::axial<double, 3>(axis, s0);
  const auto rs = edem::local_axes::shear<double, 3>(axis, t, s0);
  std::array<vec<double, 3>, 2> x{vec<double, 3>(0, 0, 0), vec<double, 3>(0.103, 0.002, -0.005)};
  CHECK(edem::axial_component::measure<double, 3>(ra, x).deformation == doctest::Approx(-0.005));
  CHECK(edem::shear_component::measure<double, 3>(rs, x).deformation ==
        doctest::Approx((0.003 + 0.002) / std::sqrt(2.0)));
  const auto m = edem::shear_component::measure<double, 3>(rs, x);
  for (std::size_t a = 0; a < 2; ++a)
    for (int k = 0; k < 3; ++k) {
      auto xp = x, xm = x;
      xp[a][k] += 1e-6;
      xm[a][k] -= 1e-6;
      const double fd = (edem::shear_component::measure<double, 3>(rs, xp).deformation -
                         edem::shear_component::measure<double, 3>(rs, xm).deformation) /
                        2e-6;
      CHECK(fd == doctest::Approx(m.gradient[a][k]).scale(1.0));
    }
  CHECK_THROWS_WITH_AS((edem::local_axes::shear<double, 3>(axis, vec<double, 3>(0, 1, 1), s0)),
                       doctest::Contains("orthogonal"), std::invalid_argument);
}

TEST_CASE("local axes: references from positions and their validation") {
  using edem::vec;
  const std::array<vec<double, 2>, 2> x{vec<double, 2>(0, 0), vec<double, 2>(0, 0.5)};
  const auto ra = edem::axial_component::reference_from<double, 2>(x);
  const auto rs = edem::shear_component::reference_from<double, 2>(x);
  CHECK(ra.direction.isApprox(vec<double, 2>(0, 1)));
  CHECK(rs.direction.isApprox(vec<double, 2>(-1, 0)));
  CHECK(ra.offset.isApprox(vec<double, 2>(0, 0.5)));
  const std::array<vec<double, 2>, 2> same{vec<double, 2>(1, 1), vec<double, 2>(1, 1)};
  CHECK_THROWS_WITH_AS((edem::axial_component::reference_from<double, 2>(same)),
                       doctest::Contains("axial_component node distance"), std::invalid_argument);
  CHECK_THROWS_WITH_AS((edem::local_axes::axial<double, 2>(vec<double, 2>(0, 0))),
                       doctest::Contains("member axis"), std::invalid_argument);
  edem::axial_component::reference<double, 2> bad{vec<double, 2>(1, 1), vec<double, 2>(0, 0)};
  CHECK_THROWS_WITH_AS((edem::axial_component::validate<double, 2>(bad)),
                       doctest::Contains("unit vector"), std::invalid_argument);
}

TEST_CASE_TEMPLATE("breakable<linear>: the same law, declared breakable", S, float, double) {
  using L = edem::breakable<edem::linear>;
  static_assert(L::can_break && !edem::linear::can_break);
  static_assert(std::is_same_v<L::state<S>, edem::linear::state<S>>);
  static_assert(edem::LawWithEnergy<L, S>);
  const L::params<S> p{S(2e6)};
  L::state<S> st{};
  CHECK(static_cast<double>(L::evaluate(p, st, S(0.001)).force) == doctest::Approx(2000.0));
  CHECK_FALSE(L::evaluate(p, st, S(0.001)).broken);
  CHECK(static_cast<double>(L::energy(p, st, S(0.001))) == doctest::Approx(1.0));
  CHECK(L::initial_stiffness(p) == S(2e6));
  CHECK(L::max_stiffness(p) == S(2e6));
  CHECK_THROWS_AS(L::validate(L::params<S>{S(0)}), std::invalid_argument);
}
