// expect-error: this nail law's parameters have no default
// SPDX-License-Identifier: MIT
// A wall with a nail law whose parameters are not CN50's trilinear ones must be given them.
#include <edem/laws/linear.hpp>
#include <edem/specimens/shear_wall.hpp>

int main() {
  const edem::specimens::shear_wall_params p;
  edem::specimens::basic_shear_wall<edem::linear> wall(p);
  (void)wall;
}
