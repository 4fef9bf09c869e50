// SPDX-License-Identifier: MIT
#pragma once
/// detail::model_access: the library's route to a model's mutable state (model.hpp).

#include <tuple>

namespace edem::detail {

/// The one route to a model's mutable particle arrays and spring stores, for the
/// library's own machinery that writes state wholesale (checkpoint restore in
/// io/checkpoint.hpp, kernel benchmarks, tests that plant a state). It bypasses the
/// model's checks and its dirty flag: a caller that changes masses or topology through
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
};

}  // namespace edem::detail
