// SPDX-License-Identifier: MIT
#pragma once
/// Fracture bookkeeping of a step (docs/architecture.md section 3.3): the springs the
/// kernel found broken, store by store in spring order, become fracture events for the
/// observer; their forces are zeroed and they are counted.

#include "events.hpp"

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>

namespace edem::detail {

/// Reports and clears every store's newly_broken records, counting them in `count`.
template <class Model, class Stores, class Observer, class S>
void report_fractures(Model& model, Stores& stores, Observer& observer, std::uint64_t step,
                      S time, std::size_t& count) {
  const auto one_store = [&](auto I, auto& st) {
    if (st.newly_broken.empty()) return;
    for (const auto& b : st.newly_broken) {
      ++count;
      if constexpr (requires(fracture_event<S> e) { observer.on_fracture(model, e); }) {
        fracture_event<S> e;
        e.store = decltype(I)::value;
        e.spring = b.spring;
        e.arity = std::decay_t<decltype(st)>::arity;
        for (std::size_t a = 0; a < st.nodes[b.spring].size(); ++a)
          e.nodes[a] = st.nodes[b.spring][a];
        e.step = step;
        e.time = time;
        e.deformation = b.deformation;
        e.force_before = st.force[b.spring];
        observer.on_fracture(model, e);
      }
      st.force[b.spring] = S(0);
    }
    st.newly_broken.clear();
  };
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (one_store(std::integral_constant<std::size_t, I>{}, std::get<I>(stores)), ...);
  }(std::make_index_sequence<std::tuple_size_v<Stores>>{});
}

}  // namespace edem::detail
