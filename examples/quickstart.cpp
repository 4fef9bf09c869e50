// SPDX-License-Identifier: MIT
// Quick start: a simply supported timber beam as a chain of particles (axial + rotational
// springs) under a mid-span load; a damped dynamic run settles to the static solution,
// compared with Euler-Bernoulli P l^3 / (48 E I).
// This is the code shown in README.md.
#include <edem/edem.hpp>

#include <cstdio>
#include <iostream>

int main() {
  using beam = edem::model<double, 2, edem::particle_viscous, edem::central_difference,
                           edem::spring<edem::axial, edem::linear>,
                           edem::spring<edem::angular, edem::linear>>;
  using normal = edem::spring<edem::axial, edem::linear>;
  using rotational = edem::spring<edem::angular, edem::linear>;

  const double E = 7.5e9, b = 0.1, h = 0.1, length = 1.0, P = 1000.0;  // Pa, m, m, m, N
  const double A = b * h, I = b * h * h * h / 12.0, rho = 450.0;       // m^2, m^4, kg/m^3
  const int n = 20;                                                    // segments
  const double L = length / n;

  beam m(5e-6, {0.05});  // dt [s], damping factor h
  for (int i = 0; i <= n; ++i)
    m.add_particle({i * L, 0.0}, rho * A * L * (i == 0 || i == n ? 0.5 : 1.0));
  for (int i = 0; i < n; ++i) m.add<normal>({i, i + 1}, {E * A / L});
  for (int i = 1; i < n; ++i) m.add<rotational>({i - 1, i, i + 1}, {E * I / L});
  m.fix(0);     // pin
  m.fix(n, 1);  // roller: vertical support only
  m.add_load(n / 2, {0.0, -P});

  std::printf("stable dt %.3g s, using %.3g s\n", m.stable_dt(), m.dt());
  // 0.5 s of simulated time: long enough to settle; a progress line every 25 000 steps
  edem::progress_printer progress(
      std::cout, {.total_steps = 100000, .every_steps = 25000, .label = "quickstart"});
  m.run(100000, progress);
  const double mid = -m.particles().position(n / 2)[1];
  const double theory = P * length * length * length / (48 * E * I);
  std::printf("mid-span deflection %.5f mm, Euler-Bernoulli %.5f mm (%+.2f %%)\n", mid * 1e3,
              theory * 1e3, 100 * (mid - theory) / theory);
  return 0;
}
