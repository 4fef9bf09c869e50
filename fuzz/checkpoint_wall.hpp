// SPDX-License-Identifier: MIT
#pragma once
// The model of fuzz_checkpoint and of its seeds (tools/make_checkpoint_seeds.cpp): a small
// shear wall with every spring store and hysteretic law history, and contact on every
// particle (radius 0.2 m, skin 0.1 m: a Verlet list with touching pairs, tangential
// histories, plane histories against the ground), so the loader's contact section is fed.
#include <edem/specimens/shear_wall.hpp>

namespace edem_fuzz {

inline edem::specimens::shear_wall_params checkpoint_wall_params() {
  edem::specimens::shear_wall_params p;
  p.nail_spacing = 0.45;
  p.cell = 0.45;
  p.member_spacing = 0.45;
  p.height = 0.9;
  p.rate = 5.0;
  return p;
}

template <class Model>
void add_checkpoint_contact(Model& m) {
  edem::contact_params<double> c;
  c.kn = 1e5;
  c.restitution = 0.5;
  c.friction = 0.4;
  m.enable_contact(c, 0.1);
  for (edem::index_t i = 0; i < m.particles().size(); ++i) m.set_contact_radius(i, 0.2);
  m.add_contact_plane(edem::vec<double, 2>(0, -0.1), edem::vec<double, 2>(0, 1), c);
}

}  // namespace edem_fuzz
