// SPDX-License-Identifier: MIT
// Writes the settled pile of BM_contact_pile (bench/contact_pile.hpp) for LAMMPS:
//
//   contact_pile_data <n> <dir>
//
// settles the n-particle pile exactly as the benchmark's setup does and writes
// <dir>/pile_<n>.data (the packing: atom_style sphere, positions and velocities) and
// <dir>/pile_<n>.vars.lmp (the law and the run's numbers as LAMMPS variables, which
// bench/contact_pile.lmp includes). bench/README.md, "Contact versus LAMMPS", has the
// commands.
#include "../contact_pile.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <particles, 20 c^2> <output directory>\n", argv[0]);
    return 2;
  }
  const int n = std::atoi(argv[1]);
  const std::string dir = argv[2];
  const auto p = edem_bench::pile_of(n);
  const auto state = edem_bench::settle_pile(p);
  const std::string data = dir + "/pile_" + std::to_string(n) + ".data";
  edem_bench::write_lammps_data(p, state, data);

  // Kinetic energy per particle at the end of settling [J], as a check that it settled.
  double ke = 0;
  for (std::size_t r = 0; r < state.v.size(); ++r) ke += p.mass() * state.v[r] * state.v[r] / 2;

  // LAMMPS's granular damping is per unit effective mass: gamma_n = c / m_eff, with
  // m_eff = m/2 between two equal particles and m against a wall, so the pair and the
  // walls get different gamma_n for the same restitution. gamma_t = gamma_n / 2 is
  // edem's ct = cn / 2; kt = 2/7 kn.
  const double m = p.mass();
  const double gamma_pair = p.normal_damping(m / 2) / (m / 2);
  const double gamma_wall = p.normal_damping(m) / m;
  const std::string vars = dir + "/pile_" + std::to_string(n) + ".vars.lmp";
  FILE* f = std::fopen(vars.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", vars.c_str());
    return 1;
  }
  std::fprintf(f, "# written by contact_pile_data %d: the numbers of bench/contact_pile.hpp\n", n);
  std::fprintf(f, "variable data string %s\n", data.c_str());
  std::fprintf(f, "variable kn equal %.17g\n", p.kn);
  std::fprintf(f, "variable kt equal %.17g\n", p.law().tangential_stiffness_ratio * p.kn);
  std::fprintf(f, "variable gamman_pair equal %.17g\n", gamma_pair);
  std::fprintf(f, "variable gammat_pair equal %.17g\n",
               p.law().tangential_damping_ratio * gamma_pair);
  std::fprintf(f, "variable gamman_wall equal %.17g\n", gamma_wall);
  std::fprintf(f, "variable gammat_wall equal %.17g\n",
               p.law().tangential_damping_ratio * gamma_wall);
  std::fprintf(f, "variable mu equal %.17g\n", p.friction);
  std::fprintf(f, "variable skin equal %.17g\n", p.skin());
  std::fprintf(f, "variable dt equal %.17g\n", p.dt);
  std::fprintf(f, "variable g equal %.17g\n", p.gravity);
  std::fprintf(f, "variable half equal %.17g\n", p.half_width());
  std::fclose(f);
  std::printf("%s, %s: %d particles, kinetic energy %.3g J per particle after %.3g + %.3g s\n",
              data.c_str(), vars.c_str(), n, ke / n, p.settle_time, p.rest_time);
  return 0;
}
