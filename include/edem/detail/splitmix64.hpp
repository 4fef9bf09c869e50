// SPDX-License-Identifier: MIT
#pragma once
/// splitmix64 (Steele, Lea and Flood 2014, "Fast splittable pseudorandom number
/// generators"; the 64-bit constants as in Vigna's public-domain splitmix64.c): a tiny
/// seeded generator whose numbers are the same with every compiler and standard library.
/// Not for cryptography.

#include <cstdint>

namespace edem::detail {

/// The increment of the state per number (2^64 / golden ratio, odd).
inline constexpr std::uint64_t splitmix64_gamma = 0x9E3779B97F4A7C15ULL;

/// splitmix64's output function: scrambles z (a bijection of the 64-bit integers).
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Advances `state` by one step and returns the next number.
constexpr std::uint64_t splitmix64_next(std::uint64_t& state) {
  return splitmix64_mix(state += splitmix64_gamma);
}

// the reference implementation's first number from seed 0
static_assert(splitmix64_mix(splitmix64_gamma) == 0xE220A8397B1DCDAFULL);

}  // namespace edem::detail
