// expect-error: edem law: missing nested `template <class S> struct params`
// SPDX-License-Identifier: MIT
#include <edem/edem.hpp>

struct no_params_law {
  template <class S>
  struct state {};
};

int main() {
  edem::spring_store<double, 2, edem::axial, no_params_law> store;
  (void)store;
}
