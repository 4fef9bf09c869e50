// SPDX-License-Identifier: MIT
// Deterministic parallel assembly (model.hpp, assembly::buffered): the same positions,
// velocities and spring forces, bit for bit, after 1000 steps on 1 and on 2 threads, on the
// benchmark lattice and on the shear wall while its nails break; and the variants of the
// kernel (scatter assembly, std::atan2 angle springs, spring order, float) compute the same
// forces as the default to within rounding.
#include <edem/edem.hpp>
#include <edem/specimens/benchmark_lattice.hpp>
#include <edem/specimens/shear_wall.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace {

template <class S, class Rotational = edem::spring<edem::angular, edem::linear>>
using lattice = edem::model<S, 2, edem::mass_proportional, edem::central_difference,
                            edem::spring<edem::axial, edem::linear>, Rotational>;

template <class V>
bool same_bits(const V& a, const V& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(typename V::value_type)) == 0;
}

template <class Model>
void build(Model& m, int n, edem::specimens::spring_order order = edem::specimens::spring_order::as_built) {
  edem::specimens::build_benchmark_lattice(m, n, 42, order);
}

/// Largest |a - b| over the particles' forces, relative to the largest |a|.
template <class A, class B>
double relative_force_difference(const A& a, const B& b) {
  double diff = 0, scale = 0;
  for (std::size_t r = 0; r < a.particles().f.size(); ++r) {
    diff = std::max(diff, std::abs(double(a.particles().f[r]) - double(b.particles().f[r])));
    scale = std::max(scale, std::abs(double(a.particles().f[r])));
  }
  return diff / scale;
}

}  // namespace

TEST_CASE("buffered assembly gives the same bits on 1 and 2 threads after 1000 lattice steps") {
  lattice<double> one(0.002, {0.001}), two(0.002, {0.001});
  build(one, 50);  // 1.45e4 springs: above default_parallel_min_springs, so two threads run
  build(two, 50);
  REQUIRE(one.springs<edem::spring<edem::axial, edem::linear>>().size() +
              one.springs<edem::spring<edem::angular, edem::linear>>().size() >=
          lattice<double>::default_parallel_min_springs);
  // kick it so that the run is not a rest state: a seeded velocity field
  for (std::size_t r = 0; r < one.particles().v.size(); ++r)
    one.particles().v[r] = two.particles().v[r] = 0.05 * std::sin(0.37 * double(r));
  two.set_threads(2);
  one.run(1000);
  two.run(1000);
  if (!edem::detail::have_openmp) MESSAGE("built without OpenMP: both runs are serial");
  CHECK(same_bits(one.particles().x, two.particles().x));
  CHECK(same_bits(one.particles().v, two.particles().v));
  CHECK(same_bits(one.springs<edem::spring<edem::angular, edem::linear>>().force,
                  two.springs<edem::spring<edem::angular, edem::linear>>().force));
  // and the run did move: the comparison is not of two untouched arrays
  double moved = 0;
  for (std::size_t r = 0; r < one.particles().x.size(); ++r)
    moved = std::max(moved, std::abs(one.particles().x[r] - one.particles().x0[r]));
  CHECK(moved > 1e-3);
}

TEST_CASE("the shear wall gives the same failures and bits on 1 and 2 threads") {
  // the reduced wall of test_shear_wall.cpp (nails, cells and frame particles every
  // 300 mm), driven fast (2 m/s to 200 mm: a dynamic run, not a quasi-static one) so
  // that a dozen nails break within 1e4 steps
  edem::specimens::shear_wall_params p;
  p.nail_spacing = 0.300;
  p.cell = 0.300;
  p.member_spacing = 0.300;
  p.max_displacement = 0.200;
  p.rate = 2.0;
  edem::specimens::shear_wall a(p), b(p);
  b.model().set_threads(2, 0);  // two threads even for this small model
  a.run(nullptr, nullptr);
  b.run(nullptr, nullptr);
  REQUIRE(a.failures().size() > 0);
  CHECK(a.failures().size() == b.failures().size());
  for (std::size_t i = 0; i < std::min(a.failures().size(), b.failures().size()); ++i) {
    CHECK(a.failures()[i].step == b.failures()[i].step);
    CHECK(a.failures()[i].id == b.failures()[i].id);
  }
  CHECK(same_bits(a.model().particles().x, b.model().particles().x));
}

TEST_CASE("kernel variants compute the default's forces to within rounding") {
  const int n = 40;
  lattice<double> base(0.002, {0.001});
  build(base, n);
  // displace every particle so that every spring carries force
  auto perturb = [](auto& m) {
    for (std::size_t r = 0; r < m.particles().x.size(); ++r)
      m.particles().x[r] += static_cast<typename std::decay_t<decltype(m)>::scalar>(
          0.01 * std::sin(1.7 * double(r)));
  };
  perturb(base);
  base.evaluate_forces();

  SUBCASE("scatter assembly") {
    lattice<double> m(0.002, {0.001});
    build(m, n);
    perturb(m);
    m.set_assembly(edem::assembly::scatter);
    m.evaluate_forces();
    CHECK(relative_force_difference(base, m) < 1e-13);
  }
  SUBCASE("std::atan2 angle springs") {
    lattice<double, edem::spring<edem::angular_libm, edem::linear>> m(0.002, {0.001});
    edem::specimens::build_benchmark_lattice<decltype(m), edem::spring<edem::axial, edem::linear>,
                                             edem::spring<edem::angular_libm, edem::linear>>(m, n);
    perturb(m);
    m.evaluate_forces();
    CHECK(relative_force_difference(base, m) < 1e-13);
  }
  SUBCASE("sorted and shuffled spring order") {
    for (auto order : {edem::specimens::spring_order::sorted, edem::specimens::spring_order::shuffled}) {
      lattice<double> m(0.002, {0.001});
      build(m, n, order);
      perturb(m);
      m.evaluate_forces();
      CHECK(relative_force_difference(base, m) < 1e-13);
    }
  }
  SUBCASE("float") {
    lattice<float> m(0.002f, {0.001f});
    build(m, n);
    perturb(m);
    m.evaluate_forces();
    // float rounding of positions (~6e-8 relative at coordinates ~40) over 0.01 m of
    // stretch: force differences ~ k |x| eps_f / |d| ~ 1e-4 relative
    CHECK(relative_force_difference(base, m) < 1e-3);
  }
}
