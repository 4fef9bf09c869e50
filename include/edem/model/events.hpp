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

/// One spring's fracture. `nodes` has room for N nodes, of which `arity` are valid: a model
/// emits fracture_event<S, N> with N its largest kinematics arity (model::max_arity), and
/// an observer may take fracture_event<S> (N = 5, enough for every kinematics of the
/// library, frame_rotation's five nodes included) or any N at least the model's: a smaller
/// event converts to a larger one. An observer whose event is narrower than the model's
/// does not compile (model/fracture.hpp), rather than go unobserved.
template <class S, std::size_t N = 5>
struct fracture_event {
  std::size_t store = 0;           ///< index of the spring type in the model's spring list
  std::size_t spring = 0;          ///< index of the spring in its store (stays valid: tombstones)
  int arity = 0;                   ///< number of valid entries in `nodes`
  std::array<index_t, N> nodes{};  ///< particle indices
  std::uint64_t step = 0;          ///< step in which the law reported fracture
  S time{};                        ///< s, time at which the forces of that step were evaluated
  S deformation{};                 ///< m or rad, deformation that broke the spring
  S force_before{};                ///< N or N m, force the spring carried in the step before

  fracture_event() = default;
  template <std::size_t M>
  requires(M < N) fracture_event(const fracture_event<S, M>& e)  // NOLINT: implicit, widening
      : store(e.store),
        spring(e.spring),
        arity(e.arity),
        step(e.step),
        time(e.time),
        deformation(e.deformation),
        force_before(e.force_before) {
    for (std::size_t a = 0; a < M; ++a) nodes[a] = e.nodes[a];
  }
};

/// Observes nothing; the step's observer calls compile away.
struct null_observer {};

/// Collects fracture events in the order they occur, of any model whose springs have at
/// most N nodes (5: every kinematics of the library, frame_rotation included; a model with
/// wider springs fails to compile rather than go unobserved).
template <class S, std::size_t N = 5>
struct fracture_recorder {
  std::vector<fracture_event<S, N>> events;
  template <class Model, std::size_t M>
  void on_fracture(const Model&, const fracture_event<S, M>& e) {
    static_assert(M <= N, "edem::fracture_recorder<S, N>: the model's springs have more than N "
                          "nodes; use fracture_recorder<S, Model::max_arity>");
    events.push_back(e);
  }
};

}  // namespace edem
