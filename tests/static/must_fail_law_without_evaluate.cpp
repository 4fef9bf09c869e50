// expect-error: edem law: missing `static law_response<S> evaluate
// SPDX-License-Identifier: MIT
// A law type that forgets evaluate() is rejected with a message naming the missing member.
#include <edem/edem.hpp>

struct incomplete_law {
  template <class S>
  struct params {
    S k;
  };
  template <class S>
  struct state {};
  static constexpr bool can_break = false;
  template <class S>
  static void validate(const params<S>&) {}
  template <class S>
  static S initial_stiffness(const params<S>& p) {
    return p.k;
  }
  template <class S>
  static S max_stiffness(const params<S>& p) {
    return p.k;
  }
};

int main() {
  edem::model<double, 2, edem::no_damping, edem::central_difference,
              edem::spring<edem::axial, incomplete_law>>
      m(1e-4);
  m.run(1);
}
