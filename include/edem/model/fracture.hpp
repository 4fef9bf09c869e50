// SPDX-License-Identifier: MIT
#pragma once
/// Fracture bookkeeping of a step (docs/architecture.md section 3.3): the springs the
/// kernel found broken, store by store in spring order, become fracture events for the
/// observer; their forces are zeroed and they are counted. Springs linked for fracture
/// (model::link_fracture) are removed with them in the same bookkeeping, each right after
/// the spring that took it along, and are reported and counted the same way.

#include "../detail/require.hpp"
#include "events.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace edem::detail {

/// Fracture links between springs of a model with n_stores stores: spring (store, index)
/// -> the springs that break with it.
template <std::size_t NStores>
class fracture_links {
 public:
  struct target {
    std::size_t store;
    std::size_t spring;
  };

  /// Links (store_a, k_a) and (store_b, k_b) both ways.
  void link(std::size_t store_a, std::size_t k_a, std::size_t store_b, std::size_t k_b) {
    detail::require(store_a != store_b || k_a != k_b, "fracture link", k_a,
                    "two different springs");
    add(store_a, k_a, {store_b, k_b});
    add(store_b, k_b, {store_a, k_a});
  }
  [[nodiscard]] bool empty() const { return m_count == 0; }
  /// The springs linked to spring k of store `store` (none: an empty list).
  [[nodiscard]] const std::vector<target>& of(std::size_t store, std::size_t k) const {
    static const std::vector<target> none;
    const auto& list = m_links[store];
    return k < list.size() ? list[k] : none;
  }

 private:
  void add(std::size_t store, std::size_t k, target t) {
    auto& list = m_links[store];
    if (list.size() <= k) list.resize(k + 1);
    for (const auto& e : list[k])
      if (e.store == t.store && e.spring == t.spring) return;  // linked already
    list[k].push_back(t);
    ++m_count;
  }
  std::array<std::vector<std::vector<target>>, NStores> m_links{};
  std::size_t m_count = 0;
};

/// Calls f(store) with the store of index `store` of the tuple.
template <class Stores, class F>
void visit_store(Stores& stores, std::size_t store, F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((I == store ? (f(std::integral_constant<std::size_t, I>{}, std::get<I>(stores)), 0) : 0), ...);
  }
  (std::make_index_sequence<std::tuple_size_v<Stores>>{});
}

/// Reports and clears every store's newly_broken records, counting them in `count`; after
/// each, the springs linked to it that are still intact are removed (flag set, force
/// zero), reported and counted, and so on along the links. A removed partner's event has
/// its deformation at the end of the step and the force it carried in the step.
template <std::size_t MaxArity, class Model, class Stores, class Observer, class S>
void report_fractures(Model& model, Stores& stores,
                      const fracture_links<std::tuple_size_v<Stores>>& links, Observer& observer,
                      std::uint64_t step, S time, std::size_t& count) {
  using target = typename fracture_links<std::tuple_size_v<Stores>>::target;
  using event = fracture_event<S, MaxArity>;
  constexpr bool observed = requires(event e) { observer.on_fracture(model, e); };
  // an observer whose on_fracture takes a narrower event (fewer node slots than the
  // model's springs have) would otherwise be skipped without a word. Probed only when the
  // model's event does not fit: probing a valid observer whose on_fracture is a template
  // with a deduced return type would instantiate its body with events it never gets.
  // A 2-node event converts to every wider one, so it finds a 3- or 4-node observer too.
  if constexpr (!observed) {
    static_assert(!requires(fracture_event<S, 2> e) { observer.on_fracture(model, e); },
                  "edem: the observer's on_fracture cannot take this model's fracture event: "
                  "take it as const Model::fracture_event_type& (fracture_event<S, "
                  "Model::max_arity>) or fracture_event<S> (5 nodes)");
  }
  const auto report = [&](auto I, auto& st, std::size_t k, S deformation) {
    ++count;
    if constexpr (observed) {
      using St = std::decay_t<decltype(st)>;
      static_assert(St::n_nodes <= MaxArity,
                    "edem fracture bookkeeping: a spring has more nodes than the event holds");
      event e;
      e.store = decltype(I)::value;
      e.spring = k;
      e.arity = St::arity;
      for (std::size_t a = 0; a < st.nodes[k].size(); ++a) e.nodes[a] = st.nodes[k][a];
      e.step = step;
      e.time = time;
      e.deformation = deformation;
      e.force_before = st.force[k];
      observer.on_fracture(model, e);
    }
    st.force[k] = S(0);
  };
  std::vector<target> pending;  // linked springs still to remove
  const auto take_along = [&](std::size_t store, std::size_t k) {
    for (const auto& t : links.of(store, k)) pending.push_back(t);
    while (!pending.empty()) {
      const target t = pending.front();
      pending.erase(pending.begin());
      visit_store(stores, t.store, [&](auto J, auto& st) {
        if (st.broken[t.spring]) return;  // gone already (e.g. broke in the same step)
        using K = typename std::decay_t<decltype(st)>::kinematics;
        st.broken[t.spring] = 1;
        const S d = K::template measure<S, std::decay_t<decltype(st)>::dim>(
                        st.reference[t.spring], st.gather(model.particles().x, t.spring))
                        .deformation;
        report(J, st, t.spring, d);
        for (const auto& next : links.of(t.store, t.spring)) pending.push_back(next);
      });
    }
  };
  const auto one_store = [&](auto I, auto& st) {
    if (st.newly_broken.empty()) return;
    for (const auto& b : st.newly_broken) {
      report(I, st, b.spring, b.deformation);
      if (!links.empty()) take_along(decltype(I)::value, b.spring);
    }
    st.newly_broken.clear();
  };
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (one_store(std::integral_constant<std::size_t, I>{}, std::get<I>(stores)), ...);
  }
  (std::make_index_sequence<std::tuple_size_v<Stores>>{});
}

}  // namespace edem::detail
