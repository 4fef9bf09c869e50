// SPDX-License-Identifier: MIT
// Deterministic parallel assembly (model.hpp, both assemblies): the same positions,
// velocities and spring forces, bit for bit, after 1000 steps on 1, 2 and 3 threads, on the
// benchmark lattice (in every spring order), on a strip whose angle springs span three
// threads' parts, and on the shear wall while its nails break; and the variants of the
// kernel (buffered assembly, std::atan2 angle springs, spring order, float) compute the
// same forces as the default to within rounding.
#include <edem/edem.hpp>
#include <edem/laws/pentalinear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>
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

/// Sets velocity coordinate r of every particle (particle r / 2, coordinate r % 2) to
/// value(r).
template <class Model, class F>
void set_velocities(Model& m, F&& value) {
  using S = typename Model::scalar;
  for (edem::index_t i = 0; i < m.particles().size(); ++i) {
    const auto r = 2 * static_cast<std::size_t>(i);
    m.set_velocity(i, {static_cast<S>(value(r)), static_cast<S>(value(r + 1))});
  }
}

template <class V>
bool same_bits(const V& a, const V& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(typename V::value_type)) == 0;
}

template <class Model>
void build(Model& m, int n,
           edem::specimens::spring_order order = edem::specimens::spring_order::as_built) {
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

using lattice_axial = edem::spring<edem::axial, edem::linear>;
using lattice_angular = edem::spring<edem::angular, edem::linear>;

/// Runs `one` and `other` 1000 steps from the same seeded velocity field and requires the
/// same bits, and a run that moved.
template <class Model>
void check_same_run(Model& one, Model& other) {
  const auto field = [](std::size_t r) { return 0.05 * std::sin(0.37 * double(r)); };
  set_velocities(one, field);
  set_velocities(other, field);
  one.run(1000);
  other.run(1000);
  CHECK(same_bits(one.particles().x, other.particles().x));
  CHECK(same_bits(one.particles().v, other.particles().v));
  CHECK(same_bits(one.template springs<lattice_axial>().force,
                  other.template springs<lattice_axial>().force));
  CHECK(same_bits(one.template springs<lattice_angular>().force,
                  other.template springs<lattice_angular>().force));
  // and the run did move: the comparison is not of two untouched arrays
  double moved = 0;
  for (std::size_t r = 0; r < one.particles().x.size(); ++r)
    moved = std::max(moved, std::abs(one.particles().x[r] - one.particles().x0[r]));
  CHECK(moved > 1e-3);
}

TEST_CASE("both assemblies give the same bits on 1, 2 and 3 threads after 1000 lattice steps") {
  if (!edem::detail::have_openmp) MESSAGE("built without OpenMP: every run is serial");
  for (const auto a : {edem::assembly::scatter, edem::assembly::buffered}) {
    for (const int threads : {2, 3}) {
      CAPTURE(static_cast<int>(a));
      CAPTURE(threads);
      lattice<double> one(0.002, {0.001}), more(0.002, {0.001});
      build(one, 50);  // 1.45e4 springs: above default_parallel_min_springs: threads run
      build(more, 50);
      REQUIRE(one.springs<lattice_axial>().size() + one.springs<lattice_angular>().size() >=
              lattice<double>::default_parallel_min_springs);
      one.set_assembly(a);
      more.set_assembly(a);
      more.set_threads(threads);
      more.prepare();
      if (a == edem::assembly::scatter && edem::detail::have_openmp) {
        // the parts meet: some springs span two of them and take the shared path
        REQUIRE(more.springs<lattice_axial>().shared_out.size() > 0);
        REQUIRE(more.springs<lattice_angular>().shared_out.size() > 0);
      }
      check_same_run(one, more);
    }
  }
}

TEST_CASE("scatter assembly: the same bits on 1 and 2 threads in every spring order") {
  using order = edem::specimens::spring_order;
  for (const auto o : {order::as_built, order::sorted, order::shuffled}) {
    CAPTURE(static_cast<int>(o));
    lattice<double> one(0.002, {0.001}), two(0.002, {0.001});
    build(one, 50, o);
    build(two, 50, o);
    two.set_threads(2);
    check_same_run(one, two);
  }
}

TEST_CASE("scatter assembly: angle springs spanning three threads' parts") {
  // three rows of 256 particles, one 256-particle block each, so three threads own a row
  // each; every column's angle spring has its three nodes in three parts
  lattice<double> one(0.002, {0.001}), three(0.002, {0.001});
  for (auto* m : {&one, &three}) {
    const auto id = [](int i, int j) { return static_cast<edem::index_t>(j * 256 + i); };
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 256; ++i)
        m->add_particle({double(i) + 0.01 * std::sin(double(i + 7 * j)), double(j)}, 1.0);
    const auto straight = edem::angular::from_angle<double>(edem::pi_v<double>);
    // each store's springs within a row first, then those across rows (so that most of
    // them are in long runs: otherwise the parts would be merged into one)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 256; ++i)
        for (int d = 1; d <= 3; ++d)
          if (i + d < 256)
            m->add<lattice_axial>({id(i, j), id(i + d, j)}, {100.0 / d}, {double(d)});
    for (int j = 0; j + 1 < 3; ++j)
      for (int i = 0; i < 256; ++i) m->add<lattice_axial>({id(i, j), id(i, j + 1)}, {100.0}, {1.0});
    for (int j = 0; j < 3; ++j)
      for (int i = 1; i + 1 < 256; ++i)
        m->add<lattice_angular>({id(i - 1, j), id(i, j), id(i + 1, j)}, {10.0}, straight);
    for (int i = 0; i < 256; ++i)
      m->add<lattice_angular>({id(i, 0), id(i, 1), id(i, 2)}, {10.0}, straight);
  }
  three.set_threads(3, 0);
  three.prepare();
  if (edem::detail::have_openmp) {
    const auto& st = three.springs<lattice_angular>();
    REQUIRE(st.part_runs.size() == 3);
    // a column spring (shared by all three parts) is in every part's runs
    std::size_t column = 0;
    while (st.nodes[column][0] / 256 == st.nodes[column][2] / 256) ++column;
    for (const auto& runs : st.part_runs) {
      bool found = false;
      for (const auto& r : runs)
        found = found || (r.begin <= column && column < r.end && r.shared != st.exclusive);
      CHECK(found);
    }
  }
  check_same_run(one, three);
}

TEST_CASE("scatter assembly: breaking joints with dashpots, gravity and loads on 1, 2, 3 threads") {
  // nail (slip trilinear) and clamp (axial pentalinear) joints on a 40 x 40 lattice of
  // 10 kg particles, with angle springs, spring dashpots, gravity, a timed load and a fixed
  // bottom row, kicked by a seeded velocity field hard enough that joints break: the
  // staged (part-spanning) springs read other parts' velocities, fractures are recorded
  // per part and merged
  using nail = edem::spring<edem::slip, edem::trilinear>;
  using clamp = edem::spring<edem::axial, edem::pentalinear>;
  using M = edem::model<double, 2, edem::spring_dashpot, edem::central_difference, nail, clamp,
                        lattice_angular>;
  constexpr int n = 40;
  const auto make = [&](int threads) {
    M m(2e-5, {0.02});
    const auto id = [](int i, int j) { return static_cast<edem::index_t>(j * n + i); };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) m.add_particle({0.1 * i, 0.1 * j}, 10.0);
    const auto straight = edem::angular::from_angle<double>(edem::pi_v<double>);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        if (i + 1 < n) m.add<nail>({id(i, j), id(i + 1, j)}, edem::paper::cn50<double>());
        if (j + 1 < n) m.add<clamp>({id(i, j), id(i, j + 1)}, edem::paper::c120<double>());
        if (i > 0 && i + 1 < n)
          m.add<lattice_angular>({id(i - 1, j), id(i, j), id(i + 1, j)}, {10.0}, straight);
      }
    for (int i = 0; i < n; ++i) m.fix(id(i, 0));
    m.set_gravity({0.0, -9.81});
    m.add_load(id(n / 2, n - 1), {2000.0, 0.0}, [](double t) { return std::sin(300.0 * t); });
    set_velocities(m, [](std::size_t r) {
      return 10.0 * std::sin(0.37 * double(r)) * std::cos(0.011 * double(r));
    });
    m.set_threads(threads, 0);
    return m;
  };
  struct run {
    M m;
    edem::fracture_recorder<double> recorder;
  };
  std::vector<run> runs;
  for (const int threads : {1, 2, 3}) runs.push_back({make(threads), {}});
  for (auto& r : runs) {
    r.m.prepare();
    if (edem::detail::have_openmp && &r != &runs.front()) {
      REQUIRE(r.m.springs<nail>().shared_out.size() > 0);
      REQUIRE(r.m.springs<clamp>().shared_out.size() > 0);
    }
    for (int step = 0; step < 1000; ++step) r.m.step(r.recorder);
  }
  const auto& base = runs.front();
  REQUIRE(base.recorder.events.size() > 20);
  for (std::size_t k = 1; k < runs.size(); ++k) {
    CAPTURE(k);
    const auto& other = runs[k];
    REQUIRE(other.recorder.events.size() == base.recorder.events.size());
    for (std::size_t e = 0; e < base.recorder.events.size(); ++e) {
      const auto& a = base.recorder.events[e];
      const auto& b = other.recorder.events[e];
      CHECK(a.store == b.store);
      CHECK(a.spring == b.spring);
      CHECK(a.step == b.step);
      CHECK(std::memcmp(&a.deformation, &b.deformation, sizeof(double)) == 0);
      CHECK(std::memcmp(&a.force_before, &b.force_before, sizeof(double)) == 0);
    }
    CHECK(same_bits(base.m.particles().x, other.m.particles().x));
    CHECK(same_bits(base.m.particles().v, other.m.particles().v));
    CHECK(same_bits(base.m.springs<nail>().force, other.m.springs<nail>().force));
    CHECK(same_bits(base.m.springs<clamp>().force, other.m.springs<clamp>().force));
  }
}

TEST_CASE("models stepped on one thread each inside the caller's parallel region") {
  // below default_parallel_min_springs each model steps serially; inside an outer team it
  // must still do all of its own work (not share its loops with the caller's threads)
  for (const auto a : {edem::assembly::scatter, edem::assembly::buffered}) {
    CAPTURE(static_cast<int>(a));
    std::vector<lattice<double>> alone, inside;
    for (int k = 0; k < 2; ++k) {
      for (auto* list : {&alone, &inside}) {
        list->emplace_back(0.002, edem::mass_proportional::params<double>{0.001});
        build(list->back(), 16 + 4 * k);
        list->back().set_assembly(a);
        set_velocities(list->back(), [k](std::size_t r) {
          return 0.05 * std::sin(0.37 * (double(r) + 11.0 * k));
        });
      }
    }
    for (auto& m : alone) m.run(200);
    EDEM_OMP(omp parallel for num_threads(2) schedule(static))
    for (int k = 0; k < 2; ++k) inside[static_cast<std::size_t>(k)].run(200);
    for (std::size_t k = 0; k < 2; ++k) {
      CHECK(same_bits(alone[k].particles().x, inside[k].particles().x));
      CHECK(same_bits(alone[k].particles().v, inside[k].particles().v));
    }
  }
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
  p.cell = 0.100;  // finer sheathing: more than one 256-particle block, so two parts
  for (const auto assembly : {edem::assembly::scatter, edem::assembly::buffered}) {
    CAPTURE(static_cast<int>(assembly));
    edem::specimens::shear_wall a(p), b(p);
    REQUIRE(a.particle_count() > 256);
    a.model().set_assembly(assembly);
    b.model().set_assembly(assembly);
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
}

TEST_CASE("kernel variants compute the default's forces to within rounding") {
  const int n = 40;
  lattice<double> base(0.002, {0.001});
  build(base, n);
  // displace every particle so that every spring carries force
  auto perturb = [](auto& m) {
    using S = typename std::decay_t<decltype(m)>::scalar;
    const auto d = [](std::size_t r) { return static_cast<S>(0.01 * std::sin(1.7 * double(r))); };
    for (edem::index_t i = 0; i < m.particles().size(); ++i) {
      const auto r = 2 * static_cast<std::size_t>(i);
      m.set_position(i, m.particles().position(i) + edem::vec<S, 2>(d(r), d(r + 1)));
    }
  };
  perturb(base);
  base.evaluate_forces();

  SUBCASE("buffered assembly") {
    lattice<double> m(0.002, {0.001});
    build(m, n);
    perturb(m);
    m.set_assembly(edem::assembly::buffered);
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
    for (auto order :
         {edem::specimens::spring_order::sorted, edem::specimens::spring_order::shuffled}) {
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

// The buffered kernel handles every law in one loop without branches: a spring that breaks
// is marked and its record written after the loop. The scatter assembly evaluates spring by
// spring with an early exit. With one spring per particle pair no sum has two terms, so the
// two must agree bit for bit: the same fracture records (spring, step, deformation, force
// before) and the same positions; and each spring must break in the first step whose
// deformation reaches its D3 (hand check against the prescribed ramp).
TEST_CASE("breaking joints: buffered and scatter assemblies give the same fractures, bit for bit") {
  using nail = edem::spring<edem::slip, edem::trilinear>;
  using clamp = edem::spring<edem::axial, edem::pentalinear>;
  using joints =
      edem::model<double, 2, edem::particle_viscous, edem::central_difference, nail, clamp>;
  const double dt = 1.0 / 4096.0;
  const int pairs = 12;
  auto make = [&](edem::assembly a) {
    joints m(dt, {0.01});
    for (int j = 0; j < pairs; ++j) {
      const double y = 0.5 * j;
      const bool is_nail = j % 2 == 0;
      const auto p0 = m.add_particle({0.0, y}, 1.0);
      const auto p1 = m.add_particle({is_nail ? 0.0 : 0.05, y}, 1.0);
      if (is_nail)
        m.add<nail>({p0, p1}, edem::paper::cn50<double>(0.016 + 0.001 * j));
      else
        m.add<clamp>({p0, p1}, edem::paper::c120<double>());
      m.fix(p0);
      m.fix(p1, 1);
      const double rate = 0.02 + 0.004 * j;  // m/s: each joint breaks in another step
      m.prescribe(p1, 0, [rate](double t) { return rate * t; });  // displacement from x0
    }
    m.set_assembly(a);
    return m;
  };
  auto buffered = make(edem::assembly::buffered);
  auto scatter = make(edem::assembly::scatter);
  edem::fracture_recorder<double> fb, fs;
  for (int k = 0; k < 8192; ++k) {
    buffered.step(fb);
    scatter.step(fs);
  }
  REQUIRE(fb.events.size() == static_cast<std::size_t>(pairs));  // every joint broke
  REQUIRE(fs.events.size() == fb.events.size());
  for (std::size_t e = 0; e < fb.events.size(); ++e) {
    const auto& a = fb.events[e];
    const auto& b = fs.events[e];
    CHECK(a.store == b.store);
    CHECK(a.spring == b.spring);
    CHECK(a.step == b.step);
    CHECK(std::memcmp(&a.deformation, &b.deformation, sizeof(double)) == 0);
    CHECK(std::memcmp(&a.force_before, &b.force_before, sizeof(double)) == 0);
    CHECK(a.force_before != 0.0);
    // the forces of step k are evaluated at t = k dt (central difference); the ramp then
    // stands at u = rate t, the first such u >= D3 breaks the joint
    const int j =
        a.store == 0 ? 2 * static_cast<int>(a.spring) : 2 * static_cast<int>(a.spring) + 1;
    const double rate = 0.02 + 0.004 * j;
    const double D3 = a.store == 0 ? 0.016 + 0.001 * j : edem::paper::c120<double>().d3;
    CHECK(rate * a.time >= D3 * (1 - 1e-12));
    CHECK(rate * (a.time - dt) < D3);
  }
  CHECK(same_bits(buffered.particles().x, scatter.particles().x));
  CHECK(same_bits(buffered.particles().v, scatter.particles().v));
  CHECK(same_bits(buffered.springs<nail>().force, scatter.springs<nail>().force));
  CHECK(same_bits(buffered.springs<clamp>().force, scatter.springs<clamp>().force));
  CHECK(same_bits(buffered.particles().f, scatter.particles().f));
}
