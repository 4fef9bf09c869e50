// SPDX-License-Identifier: MIT
#pragma once
/// Fracture events and observers (docs/architecture.md section 1, "Observer").
///
/// An observer is any object with some of these members; the model calls only those that
/// exist (checked at compile time), so `null_observer` costs nothing:
///
///     void on_fracture(const Model&, const fracture_event<S>&);  // in order of occurrence
///     void on_step(const Model&);                                // after every step

#include "../math/vector.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace edem {

template <class S>
struct fracture_event {
  std::size_t store = 0;    ///< index of the spring type in the model's spring list
  std::size_t spring = 0;   ///< index of the spring in its store (stays valid: tombstones)
  int arity = 0;            ///< number of valid entries in `nodes`
  std::array<index_t, 3> nodes{};  ///< particle indices
  std::uint64_t step = 0;   ///< step in which the law reported fracture
  S time{};                 ///< s, time at which the forces of that step were evaluated
  S deformation{};          ///< m or rad, deformation that broke the spring
  S force_before{};         ///< N or N m, force the spring carried in the step before
};

/// Observes nothing; the step's observer calls compile away.
struct null_observer {};

/// Collects fracture events in the order they occur.
template <class S>
struct fracture_recorder {
  std::vector<fracture_event<S>> events;
  template <class Model>
  void on_fracture(const Model&, const fracture_event<S>& e) {
    events.push_back(e);
  }
};

}  // namespace edem
