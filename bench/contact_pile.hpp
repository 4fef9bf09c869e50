// SPDX-License-Identifier: MIT
#pragma once
// The settled pile of BM_contact_pile (bench_core.cpp) and of the LAMMPS comparison
// (bench/contact_pile.lmp, written by bench/pile_data/contact_pile_data.cpp): one set of
// numbers for both, so the two codes step the same packing with the same law.
//
// Equal spheres start on a jittered cubic lattice of pitch 2.2 r (columns x columns x
// layers) in a square box of four side planes and the ground, fall under gravity and
// settle for `settle_time`; the jitter comes from a seeded splitmix64, so the packing is the
// same bits on every run and compiler. Units SI throughout.

#include <edem/detail/splitmix64.hpp>
#include <edem/edem.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace edem_bench {

/// The setup. The defaults give a contact time of about 0.8 ms, 16 steps of dt.
struct pile_params {
  int columns = 20;          ///< particles along x and along y
  int layers = 20;           ///< particles along z
  double radius = 0.005;     ///< m
  double density = 2500;     ///< kg/m^3 (mass = 4/3 pi r^3 density, as LAMMPS takes it)
  double kn = 1e4;           ///< N/m, linear normal stiffness, pairs and planes
  double restitution = 0.5;  ///< sets the normal damping ratio
  double friction = 0.5;     ///< Coulomb mu, pairs and planes
  /// mu while settling: frictionless spheres settle into a dense packing (about 6
  /// contacts each), which then holds with friction whether the spheres may roll (LAMMPS)
  /// or not (edem's point masses). A loose packing settled with friction would not hold
  /// once rotation is free: it has too few contacts.
  double settle_friction = 0.0;
  double skin_ratio = 0.2;   ///< Verlet skin / r
  double dt = 5e-5;          ///< s
  double gravity = 9.81;     ///< m/s^2, along -z
  double stir_speed = 0.5;   ///< m/s, bound of the seeded initial velocity components
  double settle_time = 0.8;  ///< s of frictionless settling before anything is timed
  double rest_time = 0.1;    ///< s of settling with friction after it
  std::uint64_t seed = 20261222;

  [[nodiscard]] int count() const { return columns * columns * layers; }
  [[nodiscard]] double mass() const {
    return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
  }
  [[nodiscard]] double skin() const { return skin_ratio * radius; }
  [[nodiscard]] double pitch() const { return 2.2 * radius; }
  /// The side planes stand at x, y = +-half_width [m].
  [[nodiscard]] double half_width() const { return columns * pitch() / 2; }
  [[nodiscard]] edem::contact_params<double> law() const {
    edem::contact_params<double> c;
    c.kn = kn;
    c.restitution = restitution;
    c.friction = friction;
    return c;  // kt = 2/7 kn, ct = cn / 2: the defaults
  }
  /// Normal damping coefficient c = 2 zeta sqrt(m_eff kn) [N s/m] of a contact whose
  /// effective mass is m_eff [kg] (m/2 between two particles, m against a plane).
  [[nodiscard]] double normal_damping(double m_eff) const {
    return 2 * edem::detail::damping_ratio_from_restitution(restitution) * std::sqrt(m_eff * kn);
  }
};

/// A pile of `columns * columns * layers` particles: columns = sqrt(n / 20), 20 layers.
inline pile_params pile_of(int n) {
  pile_params p;
  p.layers = 20;
  p.columns = static_cast<int>(std::lround(std::sqrt(n / 20.0)));
  if (p.count() != n) throw std::invalid_argument("pile_of: n must be 20 c^2");
  return p;
}

/// splitmix64: a small seeded generator, the same numbers everywhere.
class splitmix64 {
 public:
  explicit splitmix64(std::uint64_t seed) : m_state(seed) {}
  std::uint64_t next() { return edem::detail::splitmix64_next(m_state); }
  /// Uniform in [-1, 1).
  double symmetric() { return static_cast<double>(next() >> 11) * 0x1.0p-52 - 1.0; }

 private:
  std::uint64_t m_state;
};

using pile_spring = edem::spring<edem::axial, edem::linear>;  // in the list, never added
using pile_model = edem::model<double, 3, edem::no_damping, edem::central_difference, pile_spring>;
using vec3 = edem::vec<double, 3>;

/// Positions and velocities of the particles [m, m/s], D per particle.
struct pile_state {
  std::vector<double> x, v;
};

/// The pile with particles at `state` (or on the jittered lattice when it is empty), the
/// law, the five planes and gravity; nothing stepped yet.
inline pile_model make_pile(const pile_params& p, const pile_state& state = {}) {
  pile_model m(p.dt);
  m.enable_contact(p.law(), p.skin());
  splitmix64 rng(p.seed);
  const double r = p.radius, pitch = p.pitch(), half = p.half_width(), jitter = 0.1 * r;
  std::size_t k = 0;
  for (int l = 0; l < p.layers; ++l)
    for (int a = 0; a < p.columns; ++a)
      for (int b = 0; b < p.columns; ++b, ++k) {
        vec3 x(-half + (a + 0.5) * pitch + jitter * rng.symmetric(),
               -half + (b + 0.5) * pitch + jitter * rng.symmetric(),
               1.05 * r + l * pitch + jitter * rng.symmetric());
        if (!state.x.empty()) x = vec3(state.x[3 * k], state.x[3 * k + 1], state.x[3 * k + 2]);
        const edem::index_t i = m.add_particle(x, p.mass());
        m.set_contact_radius(i, r);
        const double u = p.stir_speed;  // stirred, so the lattice falls into a random packing
        vec3 v(u * rng.symmetric(), u * rng.symmetric(), u * rng.symmetric());
        if (!state.v.empty()) v = vec3(state.v[3 * k], state.v[3 * k + 1], state.v[3 * k + 2]);
        m.set_velocity(i, v);
      }
  m.add_contact_plane(vec3::Zero(), vec3(0, 0, 1), p.law());  // the ground
  for (int axis = 0; axis < 2; ++axis)
    for (const double side : {-1.0, 1.0}) {
      vec3 normal = vec3::Zero();
      normal[axis] = -side;  // pointing inwards
      m.add_contact_plane(side * half * vec3::Unit(axis), normal, p.law());
    }
  m.set_gravity(vec3(0, 0, -p.gravity));
  return m;
}

/// The pile after settle_time of frictionless settling from the lattice and rest_time
/// with friction (one thread). The tangential springs are not kept: a pile made from the
/// returned state, like LAMMPS reading it, starts them from zero.
inline pile_state settle_pile(const pile_params& p) {
  pile_params frictionless = p;
  frictionless.friction = p.settle_friction;
  auto loose = make_pile(frictionless);
  loose.run(static_cast<std::uint64_t>(std::lround(p.settle_time / p.dt)));
  auto m = make_pile(p, {loose.particles().x, loose.particles().v});
  m.run(static_cast<std::uint64_t>(std::lround(p.rest_time / p.dt)));
  return {m.particles().x, m.particles().v};
}

/// Writes `state` as a LAMMPS data file (atom_style sphere: id type diameter density x y
/// z; Velocities: id vx vy vz wx wy wz, no spin), the box 2 r beyond the planes and above
/// the highest particle. Positions and velocities are printed with 17 digits (exact).
inline void write_lammps_data(const pile_params& p, const pile_state& s, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  const std::size_t n = s.x.size() / 3;
  double top = 0;
  for (std::size_t i = 0; i < n; ++i) top = std::max(top, s.x[3 * i + 2]);
  const double margin = 2 * p.radius, half = p.half_width();
  std::fprintf(f,
               "edem contact pile: %d x %d x %d spheres, r %.17g m, settled %.17g s + %.17g s\n\n",
               p.columns, p.columns, p.layers, p.radius, p.settle_time, p.rest_time);
  std::fprintf(f, "%zu atoms\n1 atom types\n\n", n);
  std::fprintf(f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\n",
               -half - margin, half + margin, -half - margin, half + margin, -margin, top + margin);
  std::fprintf(f, "Atoms # sphere\n\n");
  for (std::size_t i = 0; i < n; ++i)
    std::fprintf(f, "%zu 1 %.17g %.17g %.17g %.17g %.17g\n", i + 1, 2 * p.radius, p.density,
                 s.x[3 * i], s.x[3 * i + 1], s.x[3 * i + 2]);
  std::fprintf(f, "\nVelocities\n\n");
  for (std::size_t i = 0; i < n; ++i)
    std::fprintf(f, "%zu %.17g %.17g %.17g 0 0 0\n", i + 1, s.v[3 * i], s.v[3 * i + 1],
                 s.v[3 * i + 2]);
  std::fclose(f);
}

}  // namespace edem_bench
