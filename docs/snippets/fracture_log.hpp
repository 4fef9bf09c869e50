// SPDX-License-Identifier: MIT
#pragma once
// docs/extending.md, "Adding an observer": records every fracture and, every `every` steps,
// the force of one spring. The code between the [observer] markers is shown in the document.

#include <edem/model/events.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mylib {

// [observer]
/// An observer has either or both of on_fracture and on_step; the model calls only those
/// that exist. Both receive the model, read-only.
template <class Spring, class S = double>
struct fracture_log {
  std::size_t spring = 0;      ///< index of the watched spring in Spring's store
  std::uint64_t every = 1000;  ///< steps between force samples

  std::vector<edem::fracture_event<S>> fractures;  ///< in order of occurrence
  std::vector<S> time;                             ///< s, sample times
  std::vector<S> force;                            ///< N (or N m), the spring's force
  std::uint64_t steps = 0;                         ///< steps observed

  /// Once per spring that broke, after the step's integration (fracture bookkeeping).
  template <class Model>
  void on_fracture(const Model&, const edem::fracture_event<S>& e) {
    fractures.push_back(e);
  }
  /// After every step, last in the step.
  template <class Model>
  void on_step(const Model& m) {
    if (++steps % every != 0) return;
    time.push_back(m.time());
    force.push_back(m.template springs<Spring>().force[spring]);
  }
};
// [observer]

}  // namespace mylib
