// expect-error: edem envelope: missing `static Side positive
// SPDX-License-Identifier: MIT
// An envelope without its two sides (positive(), negative()) is rejected with a message
// naming the missing member.
#include <edem/edem.hpp>

struct sideless_envelope {
  template <class S>
  struct params {
    S k;
  };
  static constexpr bool can_break = false;
  template <class S>
  static void validate(const params<S>&) {}
};

int main() {
  using law = edem::hysteretic<sideless_envelope>;
  static_assert(edem::detail::check_envelope<sideless_envelope, double>());
  (void)sizeof(law);
}
