// SPDX-License-Identifier: MIT
#pragma once
/// Compile-time helpers on type lists (the model's spring list).

#include <cstddef>
#include <type_traits>

namespace edem::detail {

/// Position of T in Ts..., or sizeof...(Ts) if absent.
template <class T, class... Ts>
constexpr std::size_t index_of() {
  constexpr bool matches[] = {std::is_same_v<T, Ts>...};
  for (std::size_t i = 0; i < sizeof...(Ts); ++i)
    if (matches[i]) return i;
  return sizeof...(Ts);
}
/// True if no type appears twice in Ts....
template <class... Ts>
constexpr bool all_distinct() {
  constexpr std::size_t n = sizeof...(Ts);
  constexpr std::size_t idx[] = {index_of<Ts, Ts...>()...};
  for (std::size_t i = 0; i < n; ++i)
    if (idx[i] != i) return false;
  return true;
}

}  // namespace edem::detail
