// SPDX-License-Identifier: MIT
// The snippets of docs/extending.md, compiled and checked (ctest: docs.snippets):
// each user extension against an independent reference, and the document's code blocks
// against the files they are taken from (so the document cannot drift from code that builds).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "bilinear_plastic.hpp"
#include "bond_rotation.hpp"
#include "fracture_log.hpp"
#include "leapfrog_explicit_damping.hpp"
#include "stiffness_proportional.hpp"

#include "law_test_support.hpp"  // tests/laws/: paths and loop work

#include <edem/edem.hpp>
#include <edem/specimens/benchmark_lattice.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

// ---------------------------------------------------------------- a model's composition

namespace composition {
// [compose]
using normal     = edem::spring<edem::axial, edem::linear>;      // kinematics x law
using rotational = edem::spring<edem::angular, edem::linear>;
using nail       = edem::spring<edem::slip, edem::trilinear>;
using wall = edem::model<double, 2,                     // scalar, dimension
                         edem::particle_viscous,        // damping policy
                         edem::central_difference,      // integrator
                         normal, rotational, nail>;     // spring types, one store each
// [compose]
}  // namespace composition

TEST_CASE("composition: one store per spring type, in the order given") {
  using composition::wall;
  static_assert(std::tuple_size_v<wall::stores_type> == 3);
  static_assert(wall::store_index<composition::nail> == 2);
  wall m(1e-5, {0.01});
  m.add_particle({0.0, 0.0}, 1.0);
  m.add_particle({0.0, 0.0}, 1.0);
  m.add<composition::nail>({0, 1}, edem::paper::cn50<double>());
  CHECK(m.springs<composition::nail>().size() == 1);
  CHECK(m.springs<composition::normal>().size() == 0);
}

// ------------------------------------------------------------------------------ the law

// [test-law]
static_assert(edem::Law<mylib::bilinear_plastic, double>);
static_assert(edem::Law<mylib::bilinear_plastic, float>);
static_assert(!edem::LawWithEnergy<mylib::bilinear_plastic, double>);  // path dependent

TEST_CASE("bilinear_plastic: a reversed cycle against hand-computed points") {
  using law = mylib::bilinear_plastic;
  const law::params<double> p{1000.0, 10.0, 100.0, 0.05};  // k, py, kh, du: dy = 10 mm
  law::validate(p);
  law::state<double> st{};
  // by hand: U(d) = 10 + 100 (d - 0.01), L(d) = -10 + 100 (d + 0.01); at d = 30 mm the
  // offset becomes 0.03 - 12/1000 = 18 mm, so reversed yield starts where
  // 1000 (d - 0.018) = L(d), d = 10 mm, P = -8 N (the Bauschinger effect)
  const std::vector<std::array<double, 2>> expected = {
      {0.005, 5.0}, {0.02, 11.0}, {0.03, 12.0},                   // first loading
      {0.02, 2.0},  {0.01, -8.0}, {0.0, -9.0}, {-0.03, -12.0},    // unloading, reversed yield
      {-0.01, 8.0}, {0.03, 12.0}};                                // reloading
  const auto d = law_test::path({0.0, 0.03, -0.03, 0.03}, 1e-4);
  std::vector<double> P;
  for (const double x : d) P.push_back(law::evaluate(p, st, x).force);
  std::size_t from = 0;
  for (const auto& [x, force] : expected) {
    from = law_test::find(d, x, from);
    REQUIRE(from < d.size());
    CHECK(P[from] == doctest::Approx(force).epsilon(1e-12));
  }
  // the steady loop is the parallelogram (30, 12), (10, -8), (-30, -12), (-10, 8) [mm, N]:
  // its area, 0.72 J, is the work done on the spring in the second half of the path
  CHECK(law_test::work(d, P, law_test::find(d, 0.03), d.size() - 1) ==
        doctest::Approx(0.72).epsilon(1e-9));
}

TEST_CASE("bilinear_plastic in a model: breaks at du, and the store keeps it broken") {
  using bond = edem::spring<edem::axial, mylib::bilinear_plastic>;
  using model = edem::model<double, 2, edem::no_damping, edem::central_difference, bond>;
  const double v = 0.1, dt = 3e-4, du = 0.05;  // m/s, s, m
  model m(dt);
  m.add_particle({0.0, 0.0}, 1.0);
  m.add_particle({1.0, 0.0}, 1.0);
  m.add<bond>({0, 1}, {1000.0, 10.0, 100.0, du});
  m.fix(0);
  m.fix(1, 1);
  // out to 60 mm and back to 20 mm, held there
  m.prescribe(1, 0, [v](double t) {
    return t < 0.6 ? v * t : std::max(0.02, 0.06 - v * (t - 0.6));
  });
  edem::fracture_recorder<double> rec;
  // step n evaluates the forces at t_n = n dt, d = v n dt: the first n with d >= du is 1667
  m.run(1667, rec);  // steps 0 .. 1666
  CHECK(rec.events.empty());
  m.run(1, rec);  // step 1667: d = 50.01 mm
  REQUIRE(rec.events.size() == 1);
  CHECK(rec.events[0].step == 1667u);
  CHECK(rec.events[0].deformation == doctest::Approx(v * 1667 * dt).epsilon(1e-9));
  // the force of the step before, on the hardening line at d = 49.98 mm
  CHECK(rec.events[0].force_before == doctest::Approx(10.0 + 100.0 * (v * 1666 * dt - 0.01)));
  const double offset = m.springs<bond>().state[0].offset;
  m.run(5000, rec);  // back at d = 20 mm: the law alone would carry force again
  CHECK(m.particles().position(1)[0] == doctest::Approx(1.02));
  CHECK(rec.events.size() == 1);
  CHECK(m.broken_count() == 1);
  CHECK(m.springs<bond>().force[0] == 0.0);
  CHECK(m.particles().force(1).norm() == 0.0);
  CHECK(m.springs<bond>().state[0].offset == offset);  // the history of a broken spring is frozen
  auto alone = m.springs<bond>().state[0];  // the law on its own at d = 20 mm: not zero
  CHECK(mylib::bilinear_plastic::evaluate(m.springs<bond>().params[0], alone, 0.02).force != 0.0);
}
// [test-law]

// ------------------------------------------------------------------------ the kinematics

// [test-kinematics]
namespace {

/// Energy of a bond_rotation x linear spring in long double: the finite-difference reference.
long double rotation_energy(const mylib::bond_rotation::reference<double, 2>& r, double k,
                            const std::array<edem::vec<long double, 2>, 2>& x) {
  const mylib::bond_rotation::reference<long double, 2> rl{r.cos0, r.sin0};
  const auto m = mylib::bond_rotation::measure<long double, 2>(rl, x);
  return static_cast<long double>(k) * m.deformation * m.deformation / 2;
}

}  // namespace

static_assert(edem::Kinematics<mylib::bond_rotation, double, 2>);

TEST_CASE("bond_rotation: nodal forces = -dE/dx, zero net force, moment -P") {
  using store = edem::spring_store<double, 2, mylib::bond_rotation, edem::linear>;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double k = 250.0;  // N m/rad
  for (int trial = 0; trial < 100; ++trial) {
    std::array<edem::vec<double, 2>, 2> rest{edem::vec<double, 2>(u(rng), u(rng)), {}};
    rest[1] = rest[0] + edem::vec<double, 2>(0.5 + u(rng) * 0.2, 0.3 + u(rng) * 0.2);
    auto x = rest;
    x[1] += edem::vec<double, 2>(0.2 * u(rng), 0.2 * u(rng));
    // the forces a model step computes: the store's kernel on one spring
    store st;
    edem::particle_set<double, 2> p;
    const auto ref = mylib::bond_rotation::reference_from<double, 2>(rest);
    st.add({p.add(x[0], 1.0), p.add(x[1], 1.0)}, ref, {k});
    st.accumulate<false>(p, 0, 1);
    // fourth-order central differences of the long-double energy
    const long double h = 1e-4L;
    for (edem::index_t a = 0; a < 2; ++a)
      for (int c = 0; c < 2; ++c) {
        const auto e = [&](long double dx) {
          std::array<edem::vec<long double, 2>, 2> y{x[0].cast<long double>(),
                                                     x[1].cast<long double>()};
          y[static_cast<std::size_t>(a)][c] += dx;
          return rotation_energy(ref, k, y);
        };
        const long double fd = -(-e(2 * h) + 8 * e(h) - 8 * e(-h) + e(-2 * h)) / (12 * h);
        CHECK(static_cast<double>(fd) == doctest::Approx(p.force(a)[c]).epsilon(1e-9).scale(k));
      }
    CHECK((p.force(0) + p.force(1)).norm() <= 1e-12 * k);
    const double moment = edem::detail::cross2<double>(x[1] - x[0], p.force(1));
    CHECK(moment == doctest::Approx(-st.force[0]).epsilon(1e-12));
  }
}

TEST_CASE("bond_rotation: a rigid column on a rotational base spring, k phi = H L cos phi") {
  using bar = edem::spring<edem::axial, edem::linear>;
  using base = edem::spring<mylib::bond_rotation, edem::linear>;
  using model =
      edem::model<double, 2, edem::mass_proportional, edem::central_difference, bar, base>;
  const double L = 1.0, ka = 1e9, k = 1e4, H = 1e3;  // m, N/m, N m/rad, N
  model m(1.0, {200.0});  // dt set below; C/m = 200 1/s: every mode decays like e^(-100 t)
  m.add_particle({0.0, 0.0}, 1.0);
  m.add_particle({0.0, L}, 1.0);
  m.add<bar>({0, 1}, {ka});
  m.add<base>({0, 1}, {k});
  m.fix(0);
  m.add_load(1, {H, 0.0});
  m.set_dt(0.9 * m.stable_dt());
  m.run(static_cast<std::uint64_t>(0.4 / m.dt()));
  // reference: the exact equilibrium of the rigid bar (length L + H sin(phi) / ka), by Newton
  double phi = 0.0;
  for (int it = 0; it < 50; ++it) {
    const double len = L + H * std::sin(phi) / ka;
    const double r = k * phi - H * len * std::cos(phi);
    const double dr = k + H * len * std::sin(phi) - H * H * std::cos(phi) * std::cos(phi) / ka;
    phi -= r / dr;
  }
  const auto tip = m.particles().position(1);
  CHECK(std::atan2(tip[0], tip[1]) == doctest::Approx(phi).epsilon(1e-9));
  CHECK(phi > 0.09);  // large enough that cos(phi) matters (0.5 %)
}
// [test-kinematics]

// --------------------------------------------------------------------- the damping policy

// [test-damping]
namespace {

/// Damping ratio of a one-particle oscillator from the logarithmic decrement of its peaks.
template <class Damping>
double measured_damping_ratio(const typename Damping::template params<double>& d, double k,
                              double mass, double dt) {
  using spring = edem::spring<edem::axial, edem::linear>;
  edem::model<double, 2, Damping, edem::central_difference, spring> m(dt, d);
  m.add_particle({0.0, 0.0}, 1.0);
  m.add_particle({1.0, 0.0}, mass);
  m.template add<spring>({0, 1}, {k});
  m.fix(0);
  m.fix(1, 1);
  m.set_position(1, {1.01, 0.0});  // released from 10 mm
  std::vector<double> peaks;
  double u_prev = 0.01, u_now = 0.01;
  while (peaks.size() < 6) {
    m.step();
    const double u_next = m.particles().position(1)[0] - 1.0;
    if (u_now > u_prev && u_now >= u_next && m.step_count() > 2) peaks.push_back(u_now);
    u_prev = u_now;
    u_now = u_next;
  }
  const double periods = static_cast<double>(peaks.size() - 1);
  const double delta = std::log(peaks.front() / peaks.back()) / periods;
  return delta / std::sqrt(4 * std::numbers::pi * std::numbers::pi + delta * delta);
}

}  // namespace

TEST_CASE("stiffness_proportional: a mode of frequency omega gets zeta = beta omega / 2") {
  const double mass = 2.0, omega = 2 * std::numbers::pi;  // kg, rad/s
  const double k = mass * omega * omega;                  // N/m
  const double zeta = 0.05, beta = 2 * zeta / omega;      // -, s
  const double dt = (2 * std::numbers::pi / omega) / 2000;  // explicit dashpot: O(zeta omega dt)
  CHECK(measured_damping_ratio<mylib::stiffness_proportional>({beta}, k, mass, dt) ==
        doctest::Approx(zeta).epsilon(1e-3));
}
// [test-damping]

// ------------------------------------------------------------------------- the integrator

// [test-integrator]
namespace {

/// Largest error against the closed-form damped oscillation over t in [0, 2.3 s].
template <class Integrator>
double oscillator_error(int steps) {
  using spring = edem::spring<edem::axial, edem::linear>;
  const double mass = 2.0, omega = 2 * std::numbers::pi;  // kg, rad/s
  const double k = mass * omega * omega, zeta = 0.1, u0 = 0.01;  // N/m, -, m
  const double T = 2.3, dt = T / steps;
  edem::model<double, 2, edem::particle_viscous, Integrator, spring> m(dt, {zeta});
  m.add_particle({0.0, 0.0}, 1.0);
  m.add_particle({1.0 + u0, 0.0}, mass);
  m.template add<spring>({0, 1}, {k}, {1.0});  // rest length 1 m: released from u0
  m.fix(0);
  m.fix(1, 1);
  // consistent start for half-step velocities: v(-1/2) = v(0) - dt/2 a(0), a(0) = -omega^2 u0
  m.set_velocity(1, {dt / 2 * omega * omega * u0, 0.0});
  const double wd = omega * std::sqrt(1 - zeta * zeta);
  double err = 0;
  for (int n = 1; n <= steps; ++n) {
    m.step();
    const double t = n * dt;
    const double exact =
        std::exp(-zeta * omega * t) * u0 *
        (std::cos(wd * t) + zeta * omega / wd * std::sin(wd * t));
    err = std::max(err, std::abs(m.particles().position(1)[0] - 1.0 - exact));
  }
  return err;
}

}  // namespace

TEST_CASE("leapfrog_explicit_damping: undamped it is central_difference, bit for bit") {
  using normal = edem::spring<edem::axial, edem::linear>;
  using rotational = edem::spring<edem::angular, edem::linear>;
  edem::model<double, 2, edem::no_damping, edem::central_difference, normal, rotational> a(0.002);
  edem::model<double, 2, edem::no_damping, mylib::leapfrog_explicit_damping, normal, rotational>
      b(0.002);
  edem::specimens::build_benchmark_lattice(a, 8);
  edem::specimens::build_benchmark_lattice(b, 8);
  a.run(500);
  b.run(500);
  const auto& xa = a.particles().x;
  const auto& xb = b.particles().x;
  CHECK(std::memcmp(xa.data(), xb.data(), xa.size() * sizeof(double)) == 0);
}

TEST_CASE("leapfrog_explicit_damping: damped it is first order, central_difference second") {
  const double e1 = oscillator_error<mylib::leapfrog_explicit_damping>(400);
  const double e2 = oscillator_error<mylib::leapfrog_explicit_damping>(800);
  const double c1 = oscillator_error<edem::central_difference>(400);
  const double c2 = oscillator_error<edem::central_difference>(800);
  CHECK(std::log2(e1 / e2) == doctest::Approx(1.0).epsilon(0.15));
  CHECK(std::log2(c1 / c2) == doctest::Approx(2.0).epsilon(0.08));
}
// [test-integrator]

// --------------------------------------------------------------------------- the observer

// [test-observer]
TEST_CASE("fracture_log: a nail pulled at constant speed breaks in the first step past D3") {
  using nail = edem::spring<edem::slip, edem::trilinear>;
  using model = edem::model<double, 2, edem::no_damping, edem::central_difference, nail>;
  const double v = 0.1, dt = 3e-4;  // m/s, s
  model m(dt);
  m.add_particle({0.0, 0.0}, 1.0);
  m.add_particle({0.0, 0.0}, 1.0);  // coincident: a nail's panel and frame particles
  m.add<nail>({0, 1}, edem::paper::cn50<double>());  // D3 = 25 mm
  m.fix(0);
  m.fix(1, 1);
  m.prescribe_velocity(1, 0, v);
  mylib::fracture_log<nail> log;
  log.every = 100;
  m.run(1000, log);
  // step n evaluates the forces at t_n = n dt, slip v t_n: the first n with v n dt >= 25 mm
  // is 834 (v dt = 0.03 mm)
  REQUIRE(log.fractures.size() == 1);
  CHECK(log.fractures[0].step == 834u);
  CHECK(log.fractures[0].time == doctest::Approx(834 * dt));
  // force of step 833, on the descending branch from (15 mm, 1.75 kN) to (25 mm, 1.25 kN)
  CHECK(log.fractures[0].force_before ==
        doctest::Approx(1e3 * law_test::cn50_kN(v * 833 * dt * 1e3)).epsilon(1e-9));
  // on_step sees the model after the step: time t_(n+1), forces evaluated at t_n
  REQUIRE(log.time.size() == 10);
  CHECK(log.time[0] == doctest::Approx(100 * dt));
  CHECK(log.force[0] == doctest::Approx(1e3 * law_test::cn50_kN(v * 99 * dt * 1e3)).epsilon(1e-9));
  CHECK(log.force[9] == 0.0);  // broken
}
// [test-observer]

// --------------------------------------------------------- the document against the files

namespace {

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  REQUIRE_MESSAGE(in, "cannot read " << file.string());
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// The lines between the two `// [tag]` lines of a snippet file.
std::vector<std::string> region(const std::filesystem::path& file, const std::string& tag) {
  const auto all = lines_of(file);
  const std::string marker = "// [" + tag + "]";
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i] == marker) at.push_back(i);
  REQUIRE_MESSAGE(at.size() == 2, file.string() << ": expected two lines `" << marker << "`");
  return {all.begin() + static_cast<std::ptrdiff_t>(at[0] + 1),
          all.begin() + static_cast<std::ptrdiff_t>(at[1])};
}

}  // namespace

TEST_CASE("docs: every code block marked <!-- snippet: FILE TAG --> is the file's region") {
  const std::filesystem::path docs = EDEM_DOCS_DIR;
  std::size_t blocks = 0;
  for (const auto& entry : std::filesystem::directory_iterator(docs)) {
    if (entry.path().extension() != ".md") continue;
    const auto md = lines_of(entry.path());
    for (std::size_t i = 0; i < md.size(); ++i) {
      const std::string open = "<!-- snippet: ";
      if (md[i].rfind(open, 0) != 0) continue;
      std::istringstream spec(md[i].substr(open.size()));
      std::string file, tag;
      spec >> file >> tag;
      CAPTURE(entry.path().filename().string());
      CAPTURE(i + 1);
      REQUIRE_MESSAGE(i + 1 < md.size(), "a snippet marker must be followed by a code block");
      REQUIRE(md[i + 1] == "```cpp");
      std::vector<std::string> block;
      std::size_t j = i + 2;
      for (; j < md.size() && md[j] != "```"; ++j) block.push_back(md[j]);
      REQUIRE_MESSAGE(j < md.size(), "unterminated code block");
      const auto expected = region(docs / "snippets" / file, tag);
      CHECK_MESSAGE(block == expected, "the block differs from " << file << " [" << tag << "]");
      ++blocks;
      i = j;
    }
  }
  CHECK(blocks >= 11);
}
