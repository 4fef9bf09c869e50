// SPDX-License-Identifier: MIT
#pragma once
/// detail::model_access: the library's route to a model's mutable state (model.hpp).

#include "../detail/require.hpp"

#include <cstddef>
#include <cstdint>
#include <tuple>

namespace edem::detail {

/// The one route to a model's mutable particle arrays and spring stores, its clock and its
/// setup's description, for the library's own machinery that writes state wholesale
/// (checkpoint restore in io/checkpoint.hpp, kernel benchmarks, tests that plant a state). It
/// bypasses the model's checks and its dirty flag: a caller that changes masses or topology through
/// it must call model::invalidate() (docs/architecture.md section 2). Everyone else uses
/// the const accessors and the model's mutators (set_position, set_mass, ...).
struct model_access {
  template <class Model>
  static auto& particles(Model& m) {
    return m.m_particles;
  }
  template <class Model>
  static auto& stores(Model& m) {
    return m.m_stores;
  }
  template <class Spring, class Model>
  static auto& springs(Model& m) {
    return std::get<Model::template store_index<Spring>>(m.m_stores);
  }

  /// The step count, time [s] and fracture count: with the particle arrays, the stores'
  /// state, broken and force arrays and the contact state, the whole mutable state.
  template <class S>
  struct clock_state {
    std::uint64_t step = 0;
    S time = S(0);
    std::size_t broken = 0;
  };
  template <class Model>
  static clock_state<typename Model::scalar> clock(const Model& m) {
    return {m.m_step, m.m_time, m.m_broken};
  }
  template <class Model>
  static void restore_clock(Model& m, const clock_state<typename Model::scalar>& c) {
    require_finite("restored time [s]", c.time);
    m.m_step = c.step;
    m.m_time = c.time;
    m.m_broken = c.broken;
  }

  /// The supports and loads as numbers, for fingerprints: calls put(kind, particle,
  /// coordinate, value) per constraint_set::describe, then load_set::describe. Time
  /// functions are code: only their presence shows.
  template <class Model, class Put>
  static void describe_setup(const Model& m, Put&& put) {
    m.m_constraints.describe(put);
    m.m_loads.describe(put);
    m.m_contact.describe(put);
  }

  /// The contact phase (contact/contact_set.hpp): its state for checkpoints.
  template <class Model>
  static auto& contact(Model& m) {
    return m.m_contact;
  }
};

}  // namespace edem::detail
