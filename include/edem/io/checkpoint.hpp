// SPDX-License-Identifier: MIT
#pragma once
/// Checkpoint and restart of a running model: the complete mutable state in one versioned,
/// checksummed binary file, written atomically (io/atomic_file.hpp).
///
///     edem::io::save_checkpoint(m, "run.ckpt", user_bytes);        // every N steps
///     ...                                                          // (process killed)
///     auto m2 = build_the_same_model();                            // user code, as before
///     std::string user = edem::io::load_checkpoint(m2, "run.ckpt"); // m2 continues the run
///
/// **What is saved.** The clock (step, time, fracture count), the particle arrays x, v, f
/// and the particle damping coefficients, and per spring store the law history, the broken
/// flags, the last forces and the spring dashpot coefficients; the contact state (Verlet
/// list, tangential histories, positions of the last build); plus an optional opaque
/// "user blob" (e.g. how many curve rows an observer has written, its recorded samples).
/// What is *not* saved is what the user's code builds: topology, masses, x0, parameters,
/// constraints, loads and prescribed motions (functions of time). A checkpoint is loaded
/// into a model rebuilt identically; the model fingerprint (below) detects another model.
///
/// **Bit-identical resume.** After load_checkpoint the next step computes exactly what the
/// unbroken run computed: the derived data (damping coefficients, dashpots) come from the
/// file and not from a recomputation (which would skip broken springs and differ), and the
/// model's one-time preparation (stable-dt check) is run on the fresh model before the
/// state is restored, so no later recomputation happens on the first step.
///
/// **File layout** (all integers little-endian; scalars as their IEEE bytes, little-endian):
///
///     offset size  field
///      0      8    magic "EDEMCKPT"
///      8      4    u32 format version (checkpoint_format_version)
///     12     12    u32 x 3 library version major, minor, patch (version.hpp)
///     24      4    u32 sizeof(scalar)
///     28      4    u32 dimension D
///     32      8    u64 model fingerprint (model_fingerprint)
///     40      8    u64 payload length in bytes
///     48      8    u64 FNV-1a 64 checksum of the payload
///     56      -    payload: clock, particle arrays, stores, contact state, user blob
///                  (each array with a u64 element count in front)
///
/// **Checks on load**, all before the model is touched (a failed load leaves it exactly as
/// it was): magic, format version, library version (exact: law history layouts may change
/// between versions), scalar size, dimension, fingerprint, payload length against the file
/// size (truncation), checksum (corruption), every array count against the model, broken
/// flags 0/1, finite time, positions, velocities, forces and coefficients. Every failure
/// throws checkpoint_error naming the file, the field, the value found and the one expected.
///
/// **Struct fields** (law params/state, references) are written field by field, never as
/// raw memory, so padding bytes never reach the file or the fingerprint and the file is the
/// same from run to run. This uses aggregate decomposition (structured bindings) and works
/// for aggregates of up to 16 fields made of arithmetic types, enums, std::array, fixed-size
/// Eigen matrices and nested aggregates; a law whose state is something else fails to
/// compile here with a static_assert.
///
/// **Portability.** Checkpoints are for restarting on the same machine type: the
/// fingerprint includes the compiler's type names (typeid), so a file from another compiler
/// ABI is refused as "another model".

#include "../model/model_access.hpp"
#include "../version.hpp"
#include "atomic_file.hpp"

#include <Eigen/Core>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

namespace edem::io {

/// A checkpoint that cannot be written or loaded (bad file, another model or version,
/// truncated or corrupted). The model is unchanged when this is thrown by load.
struct checkpoint_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Version of the file layout above; bumped whenever it changes.
inline constexpr std::uint32_t checkpoint_format_version =
    4;  ///< 4: the contact state; 3: law histories without a broken flag
inline constexpr std::array<char, 8> checkpoint_magic = {'E', 'D', 'E', 'M', 'C', 'K', 'P', 'T'};
inline constexpr std::size_t checkpoint_header_size = 56;

namespace ckpt_detail {

// ---------------------------------------------------------------- hashing

/// FNV-1a, 64 bit (http://www.isthe.com/chongo/tech/comp/fnv/): simple, no tables, and
/// every single-bit change of the input changes the hash.
class fnv1a64 {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      m_h ^= p[i];
      m_h *= 0x100000001b3ULL;
    }
  }
  void text(std::string_view s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }
  void u64(std::uint64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    bytes(b, 8);
  }
  [[nodiscard]] std::uint64_t value() const { return m_h; }

 private:
  std::uint64_t m_h = 0xcbf29ce484222325ULL;
};

inline std::uint64_t fnv1a64_of(std::string_view s) {
  fnv1a64 h;
  h.bytes(s.data(), s.size());
  return h.value();
}

// ---------------------------------------------------------------- field visiting

/// Converts to anything except what would make brace-initialisation ambiguous; used to
/// count an aggregate's fields.
struct any_field {
  template <class U>
  constexpr operator U() const noexcept;  // NOLINT: declared only, used in unevaluated contexts
};

template <class T, std::size_t... I>
constexpr bool brace_constructible(std::index_sequence<I...>) {
  return requires { T{(void(I), any_field{})...}; };
}

template <class T, std::size_t N = 0>
constexpr std::size_t field_count() {
  if constexpr (N > 16) {
    return N;
  } else if constexpr (!brace_constructible<T>(std::make_index_sequence<N + 1>{})) {
    return N;
  } else {
    return field_count<T, N + 1>();
  }
}

template <class T>
struct is_std_array : std::false_type {};
template <class T, std::size_t N>
struct is_std_array<std::array<T, N>> : std::true_type {};

template <class T>
concept fixed_eigen = requires(T& t) {
  t.data();
  T::SizeAtCompileTime;
  typename T::Scalar;
}
&&(T::SizeAtCompileTime > 0);

/// Calls f(leaf&) for every arithmetic or enum leaf of t, in declaration order.
template <class T, class F>
void for_each_leaf(T& t, F&& f);

template <std::size_t N, class T, class F>
void for_each_field(T& t, F&& f) {
  static_assert(N <= 16, "edem checkpoint: aggregates of more than 16 fields are not supported");
  if constexpr (N == 1) {
    auto& [m0] = t;
    for_each_leaf(m0, f);
  } else if constexpr (N == 2) {
    auto& [m0, m1] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
  } else if constexpr (N == 3) {
    auto& [m0, m1, m2] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
  } else if constexpr (N == 4) {
    auto& [m0, m1, m2, m3] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
  } else if constexpr (N == 5) {
    auto& [m0, m1, m2, m3, m4] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
  } else if constexpr (N == 6) {
    auto& [m0, m1, m2, m3, m4, m5] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
  } else if constexpr (N == 7) {
    auto& [m0, m1, m2, m3, m4, m5, m6] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
    for_each_leaf(m6, f);
  } else if constexpr (N == 8) {
    auto& [m0, m1, m2, m3, m4, m5, m6, m7] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
    for_each_leaf(m6, f);
    for_each_leaf(m7, f);
  } else if constexpr (N == 9) {
    auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
    for_each_leaf(m6, f);
    for_each_leaf(m7, f);
    for_each_leaf(m8, f);
  } else if constexpr (N == 10) {
    auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
    for_each_leaf(m6, f);
    for_each_leaf(m7, f);
    for_each_leaf(m8, f);
    for_each_leaf(m9, f);
  } else if constexpr (N == 11) {
    auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
    for_each_leaf(m6, f);
    for_each_leaf(m7, f);
    for_each_leaf(m8, f);
    for_each_leaf(m9, f);
    for_each_leaf(m10, f);
  } else if constexpr (N == 12) {
    auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
    for_each_leaf(m6, f);
    for_each_leaf(m7, f);
    for_each_leaf(m8, f);
    for_each_leaf(m9, f);
    for_each_leaf(m10, f);
    for_each_leaf(m11, f);
  } else if constexpr (N == 13) {
    auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
    for_each_leaf(m6, f);
    for_each_leaf(m7, f);
    for_each_leaf(m8, f);
    for_each_leaf(m9, f);
    for_each_leaf(m10, f);
    for_each_leaf(m11, f);
    for_each_leaf(m12, f);
  } else if constexpr (N == 14) {
    auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
    for_each_leaf(m6, f);
    for_each_leaf(m7, f);
    for_each_leaf(m8, f);
    for_each_leaf(m9, f);
    for_each_leaf(m10, f);
    for_each_leaf(m11, f);
    for_each_leaf(m12, f);
    for_each_leaf(m13, f);
  } else if constexpr (N == 15) {
    auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
    for_each_leaf(m6, f);
    for_each_leaf(m7, f);
    for_each_leaf(m8, f);
    for_each_leaf(m9, f);
    for_each_leaf(m10, f);
    for_each_leaf(m11, f);
    for_each_leaf(m12, f);
    for_each_leaf(m13, f);
    for_each_leaf(m14, f);
  } else if constexpr (N == 16) {
    auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15] = t;
    for_each_leaf(m0, f);
    for_each_leaf(m1, f);
    for_each_leaf(m2, f);
    for_each_leaf(m3, f);
    for_each_leaf(m4, f);
    for_each_leaf(m5, f);
    for_each_leaf(m6, f);
    for_each_leaf(m7, f);
    for_each_leaf(m8, f);
    for_each_leaf(m9, f);
    for_each_leaf(m10, f);
    for_each_leaf(m11, f);
    for_each_leaf(m12, f);
    for_each_leaf(m13, f);
    for_each_leaf(m14, f);
    for_each_leaf(m15, f);
  }
}

template <class T, class F>
void for_each_leaf(T& t, F&& f) {
  using U = std::remove_const_t<T>;
  if constexpr (std::is_arithmetic_v<U> || std::is_enum_v<U>) {
    f(t);
  } else if constexpr (is_std_array<U>::value) {
    for (auto& e : t) for_each_leaf(e, f);
  } else if constexpr (fixed_eigen<U>) {
    for (Eigen::Index i = 0; i < U::SizeAtCompileTime; ++i) for_each_leaf(t.data()[i], f);
  } else if constexpr (std::is_empty_v<U>) {
    // nothing to save (a law without history)
  } else {
    static_assert(std::is_aggregate_v<U>,
                  "edem checkpoint: law params/state and spring references must be aggregates "
                  "(structs with public fields)");
    constexpr std::size_t n = field_count<U>();
    static_assert(n >= 1 && n <= 16, "edem checkpoint: cannot decompose this struct");
    for_each_field<n>(t, f);
  }
}

// ---------------------------------------------------------------- byte streams

template <class T>
void put_le(std::string& out, T v) {
  static_assert(std::is_trivially_copyable_v<T>);
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  }
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

/// A leaf as bytes: bools and enums widened to fixed-size integers so that the file does
/// not depend on their in-memory representation.
template <class T>
void put_leaf(std::string& out, const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    put_le<std::uint8_t>(out, v ? 1 : 0);
  } else if constexpr (std::is_enum_v<T>) {
    put_le<std::int64_t>(out, static_cast<std::int64_t>(v));
  } else if constexpr (std::is_integral_v<T>) {
    if constexpr (std::is_signed_v<T>)
      put_le<std::int64_t>(out, static_cast<std::int64_t>(v));
    else
      put_le<std::uint64_t>(out, static_cast<std::uint64_t>(v));
  } else {
    put_le<T>(out, v);
  }
}

template <class T>
void put_fields(std::string& out, const T& t) {
  for_each_leaf(t, [&](const auto& leaf) { put_leaf(out, leaf); });
}

/// Bounds-checked reader over the payload; every failure names the file and the field.
class reader {
 public:
  reader(std::string_view data, std::string source) : m_data(data), m_source(std::move(source)) {}

  template <class T>
  T get(const char* field) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (m_data.size() - m_pos < sizeof(T))
      fail(std::string(field) + ": the payload ends after " + std::to_string(m_pos) +
           " bytes (expected " + std::to_string(sizeof(T)) + " more)");
    unsigned char b[sizeof(T)];
    std::memcpy(b, m_data.data() + m_pos, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    }
    m_pos += sizeof(T);
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }

  template <class T>
  void get_leaf(T& v, const char* field) {
    if constexpr (std::is_same_v<T, bool>) {
      const auto b = get<std::uint8_t>(field);
      if (b > 1)
        fail(std::string(field) + ": boolean byte = " + std::to_string(b) + ", expected 0 or 1");
      v = b != 0;
    } else if constexpr (std::is_enum_v<T>) {
      v = static_cast<T>(get<std::int64_t>(field));
    } else if constexpr (std::is_integral_v<T>) {
      if constexpr (std::is_signed_v<T>)
        v = static_cast<T>(get<std::int64_t>(field));
      else
        v = static_cast<T>(get<std::uint64_t>(field));
    } else {
      v = get<T>(field);
    }
  }

  template <class T>
  void get_fields(T& t, const char* field) {
    for_each_leaf(t, [&](auto& leaf) { get_leaf(leaf, field); });
  }

  /// Reads a u64 element count and checks it against the model's.
  void expect_count(const char* field, std::uint64_t expected) {
    const auto n = get<std::uint64_t>(field);
    if (n != expected)
      fail(std::string(field) + ": the checkpoint has " + std::to_string(n) +
           " entries, the model " + std::to_string(expected) +
           " (the model was not rebuilt as it was saved)");
  }

  [[nodiscard]] std::size_t remaining() const { return m_data.size() - m_pos; }
  [[nodiscard]] std::string_view take(std::size_t n, const char* field) {
    if (remaining() < n)
      fail(std::string(field) + ": " + std::to_string(n) + " bytes announced, " +
           std::to_string(remaining()) + " left");
    const auto s = m_data.substr(m_pos, n);
    m_pos += n;
    return s;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw checkpoint_error("checkpoint '" + m_source + "': " + what);
  }

 private:
  std::string_view m_data;
  std::size_t m_pos = 0;
  std::string m_source;
};

template <class S>
void put_vector(std::string& out, const std::vector<S>& v) {
  put_le<std::uint64_t>(out, v.size());
  for (const auto& e : v) put_leaf(out, e);
}

template <class S>
void get_vector(reader& r, std::vector<S>& v, std::size_t expected, const char* field) {
  r.expect_count(field, expected);
  v.resize(expected);
  for (auto& e : v) r.get_leaf(e, field);
}

/// Reads a vector whose length the file gives (at most what the payload can hold).
template <class S>
void get_counted_vector(reader& r, std::vector<S>& v, const char* field) {
  const auto n = r.get<std::uint64_t>(field);
  if (n > r.remaining())
    r.fail(std::string(field) + ": count " + std::to_string(n) + " exceeds the payload");
  v.resize(static_cast<std::size_t>(n));
  for (auto& e : v) r.get_leaf(e, field);
}

/// A model that ran has finite positions, velocities and forces (model::step throws
/// otherwise): a checkpoint with a non-finite one is refused rather than loaded.
template <class S>
void require_all_finite(const reader& r, const std::vector<S>& v, const char* field) {
  using std::isfinite;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!isfinite(v[i]))
      r.fail(std::string(field) + ": entry " + std::to_string(i) + " is not finite");
}

template <class Model, class F>
void for_each_store(const Model& m, F&& f) {
  std::apply([&](const auto&... st) { (f(st), ...); }, m.stores());
}

/// Restorable part of one spring store.
template <class Store>
struct store_state {
  std::vector<typename Store::state_type> state;
  std::vector<std::uint8_t> broken;
  std::vector<typename std::remove_cvref_t<decltype(std::declval<Store>().force)>::value_type>
      force, dashpot;
};

}  // namespace ckpt_detail

/// 64-bit fingerprint of what a checkpoint cannot restore and must find unchanged: scalar
/// type and dimension, the model type (damping policy, integrator, spring list), dt, the
/// damping parameters, particle count, masses and initial positions, and per store its
/// size, arity, type and the nodes, rest geometry and law parameters of every spring; the
/// supports, loads and gravity (edem::detail::model_access::describe_setup). Time functions
/// (prescribed motions, load factors, the ground acceleration) are code: only their presence is
/// covered, so rebuilding them identically is the caller's part.
template <class Model>
std::uint64_t model_fingerprint(const Model& m) {
  using S = typename Model::scalar;
  ckpt_detail::fnv1a64 h;
  h.text("edem model fingerprint v2");
  h.u64(sizeof(S));
  h.u64(static_cast<std::uint64_t>(Model::dim));
  h.text(typeid(Model).name());
  std::string buf;
  ckpt_detail::put_leaf(buf, m.dt());
  ckpt_detail::put_fields(buf, m.damping());
  const auto& p = m.particles();
  ckpt_detail::put_vector(buf, p.mass);
  ckpt_detail::put_vector(buf, p.x0);
  edem::detail::model_access::describe_setup(m, [&](char kind, auto i, int k, S value) {
    ckpt_detail::put_leaf(buf, static_cast<std::uint8_t>(kind));
    ckpt_detail::put_leaf(buf, static_cast<std::int64_t>(i));
    ckpt_detail::put_leaf(buf, static_cast<std::int32_t>(k));
    ckpt_detail::put_leaf(buf, value);
  });
  h.bytes(buf.data(), buf.size());
  ckpt_detail::for_each_store(m, [&](const auto& st) {
    using St = std::decay_t<decltype(st)>;
    h.text(typeid(St).name());
    h.u64(static_cast<std::uint64_t>(St::arity));
    h.u64(st.size());
    std::string b;
    for (std::size_t s = 0; s < st.size(); ++s) {
      for (const auto n : st.nodes[s]) ckpt_detail::put_leaf(b, n);
      ckpt_detail::put_fields(b, st.reference[s]);
      ckpt_detail::put_fields(b, st.params[s]);
    }
    h.bytes(b.data(), b.size());
  });
  return h.value();
}

/// The checkpoint file's bytes (header + payload) for the model's current state.
/// `user` is stored verbatim and returned by load_checkpoint.
template <class Model>
std::string checkpoint_bytes(const Model& m, std::string_view user = {}) {
  using S = typename Model::scalar;
  namespace cd = ckpt_detail;
  std::string payload;
  const auto c = edem::detail::model_access::clock(m);
  cd::put_le<std::uint64_t>(payload, c.step);
  cd::put_leaf(payload, c.time);
  cd::put_le<std::uint64_t>(payload, static_cast<std::uint64_t>(c.broken));
  const auto& p = m.particles();
  cd::put_vector(payload, p.x);
  cd::put_vector(payload, p.v);
  cd::put_vector(payload, p.f);
  cd::put_vector(payload, p.damping);
  cd::for_each_store(m, [&](const auto& st) {
    cd::put_le<std::uint64_t>(payload, st.size());
    for (std::size_t s = 0; s < st.size(); ++s) cd::put_fields(payload, st.state[s]);
    cd::put_vector(payload, st.broken);
    cd::put_vector(payload, st.force);
    cd::put_vector(payload, st.dashpot);
  });
  const auto contact = m.contacts().save();
  cd::put_vector(payload, contact.pairs);
  cd::put_vector(payload, contact.history);
  cd::put_vector(payload, contact.plane_history);
  cd::put_vector(payload, contact.x_built);
  cd::put_le<std::uint64_t>(payload, contact.broken_seen);
  cd::put_le<std::uint64_t>(payload, contact.builds);
  cd::put_le<std::uint8_t>(payload, contact.stale);
  cd::put_le<std::uint64_t>(payload, user.size());
  payload.append(user.data(), user.size());

  std::string out;
  out.reserve(checkpoint_header_size + payload.size());
  out.append(checkpoint_magic.data(), checkpoint_magic.size());
  cd::put_le<std::uint32_t>(out, checkpoint_format_version);
  cd::put_le<std::uint32_t>(out, static_cast<std::uint32_t>(version_major));
  cd::put_le<std::uint32_t>(out, static_cast<std::uint32_t>(version_minor));
  cd::put_le<std::uint32_t>(out, static_cast<std::uint32_t>(version_patch));
  cd::put_le<std::uint32_t>(out, static_cast<std::uint32_t>(sizeof(S)));
  cd::put_le<std::uint32_t>(out, static_cast<std::uint32_t>(Model::dim));
  cd::put_le<std::uint64_t>(out, model_fingerprint(m));
  cd::put_le<std::uint64_t>(out, payload.size());
  cd::put_le<std::uint64_t>(out, cd::fnv1a64_of(payload));
  out += payload;
  return out;
}

/// Writes the checkpoint atomically: `path` is either the previous checkpoint or the new
/// one, never a torn file, whatever happens to the process.
template <class Model>
void save_checkpoint(const Model& m, const std::filesystem::path& path,
                     std::string_view user = {}) {
  write_file_atomic(path, checkpoint_bytes(m, user));
}

/// Restores a checkpoint from its bytes into `m`, a model rebuilt as the saved one was
/// (fresh, or run for any number of steps). Returns the user blob. Throws checkpoint_error
/// (model unchanged) on any mismatch, truncation or corruption; `source` names the file in
/// messages. May also throw what the model's first-step preparation throws (e.g.
/// std::domain_error for an unstable dt), also with the model unchanged.
template <class Model>
std::string restore_checkpoint(Model& m, std::string_view bytes,
                               const std::string& source = "<memory>") {
  using S = typename Model::scalar;
  namespace cd = ckpt_detail;
  cd::reader hdr(bytes, source);
  auto fail = [&](const std::string& what) { hdr.fail(what); };
  if (bytes.size() < checkpoint_header_size)
    fail("file of " + std::to_string(bytes.size()) + " bytes is shorter than the " +
         std::to_string(checkpoint_header_size) + "-byte header (truncated, or not a checkpoint)");
  const auto magic = hdr.take(checkpoint_magic.size(), "magic");
  if (magic != std::string_view(checkpoint_magic.data(), checkpoint_magic.size()))
    fail("magic bytes are not \"EDEMCKPT\" (not an edem checkpoint)");
  const auto format = hdr.get<std::uint32_t>("format version");
  if (format != checkpoint_format_version)
    fail("format version = " + std::to_string(format) + ", this build reads version " +
         std::to_string(checkpoint_format_version));
  const auto vmaj = hdr.get<std::uint32_t>("library version");
  const auto vmin = hdr.get<std::uint32_t>("library version");
  const auto vpat = hdr.get<std::uint32_t>("library version");
  if (vmaj != static_cast<std::uint32_t>(version_major) ||
      vmin != static_cast<std::uint32_t>(version_minor) ||
      vpat != static_cast<std::uint32_t>(version_patch))
    fail("written by edem " + std::to_string(vmaj) + "." + std::to_string(vmin) + "." +
         std::to_string(vpat) + ", this is edem " + std::to_string(version_major) + "." +
         std::to_string(version_minor) + "." + std::to_string(version_patch) +
         " (checkpoints are only resumed by the version that wrote them)");
  const auto scalar_size = hdr.get<std::uint32_t>("scalar size");
  if (scalar_size != sizeof(S))
    fail("scalar size = " + std::to_string(scalar_size) + " bytes, the model's scalar has " +
         std::to_string(sizeof(S)));
  const auto dim = hdr.get<std::uint32_t>("dimension");
  if (dim != static_cast<std::uint32_t>(Model::dim))
    fail("dimension = " + std::to_string(dim) + ", the model is " + std::to_string(Model::dim) +
         "-D");
  const auto fp = hdr.get<std::uint64_t>("fingerprint");
  const auto fp_model = model_fingerprint(m);
  if (fp != fp_model)
    fail("model fingerprint " + std::to_string(fp) + " differs from this model's " +
         std::to_string(fp_model) +
         " (the checkpoint is from another model: topology, masses, parameters, dt or "
         "damping differ)");
  const auto length = hdr.get<std::uint64_t>("payload length");
  const auto checksum = hdr.get<std::uint64_t>("checksum");
  const std::uint64_t have = bytes.size() - checkpoint_header_size;
  if (length != have)
    fail("payload length = " + std::to_string(length) + " bytes but " + std::to_string(have) +
         " follow the header (" + (have < length ? "truncated" : "trailing bytes") + ")");
  const auto payload = bytes.substr(checkpoint_header_size);
  const auto sum = cd::fnv1a64_of(payload);
  if (sum != checksum)
    fail("checksum of the payload = " + std::to_string(sum) + ", the header says " +
         std::to_string(checksum) + " (the file is corrupted)");

  // ----- parse everything into temporaries
  cd::reader r(payload, source);
  edem::detail::model_access::clock_state<S> c;
  c.step = r.get<std::uint64_t>("step");
  r.get_leaf(c.time, "time");
  using std::isfinite;
  if (!isfinite(static_cast<long double>(c.time))) r.fail("time is not finite");
  c.broken = static_cast<std::size_t>(r.get<std::uint64_t>("fracture count"));
  const auto& p = m.particles();
  std::vector<S> x, v, f, damping;
  cd::get_vector(r, x, p.x.size(), "particle positions");
  cd::get_vector(r, v, p.v.size(), "particle velocities");
  cd::get_vector(r, f, p.f.size(), "particle forces");
  cd::get_vector(r, damping, p.damping.size(), "particle damping coefficients");
  cd::require_all_finite(r, x, "particle positions");
  cd::require_all_finite(r, v, "particle velocities");
  cd::require_all_finite(r, f, "particle forces");
  cd::require_all_finite(r, damping, "particle damping coefficients");
  auto stores = std::apply(
      [](const auto&... st) {
        return std::tuple<cd::store_state<std::decay_t<decltype(st)>>...>{};
      },
      m.stores());
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (
        [&] {
          const auto& st = std::get<I>(m.stores());
          auto& out = std::get<I>(stores);
          r.expect_count("spring law states", st.size());
          out.state.resize(st.size());
          for (auto& s : out.state) r.get_fields(s, "spring law state");
          cd::get_vector(r, out.broken, st.size(), "spring broken flags");
          for (const auto b : out.broken)
            if (b > 1) r.fail("spring broken flag = " + std::to_string(b) + ", expected 0 or 1");
          cd::get_vector(r, out.force, st.size(), "spring forces");
          cd::get_vector(r, out.dashpot, st.size(), "spring dashpot coefficients");
          cd::require_all_finite(r, out.force, "spring forces");
          cd::require_all_finite(r, out.dashpot, "spring dashpot coefficients");
        }(),
        ...);
  }
  (std::make_index_sequence<std::tuple_size_v<std::decay_t<decltype(m.stores())>>>{});
  typename Model::contact_type::saved_state contact;
  cd::get_counted_vector(r, contact.pairs, "contact pairs");
  cd::get_counted_vector(r, contact.history, "contact histories");
  cd::get_counted_vector(r, contact.plane_history, "contact plane histories");
  cd::get_counted_vector(r, contact.x_built, "contact build positions");
  contact.broken_seen = r.get<std::uint64_t>("contact fracture count");
  contact.builds = r.get<std::uint64_t>("contact list builds");
  contact.stale = r.get<std::uint8_t>("contact stale flag");
  try {
    m.contacts().check(contact, p.mass.size());
  } catch (const std::invalid_argument& e) {
    r.fail(e.what());
  }
  const auto user_size = r.get<std::uint64_t>("user data length");
  if (user_size != r.remaining())
    r.fail("user data length = " + std::to_string(user_size) + " bytes, " +
           std::to_string(r.remaining()) + " remain");
  std::string user(r.take(static_cast<std::size_t>(user_size), "user data"));

  // ----- run the model's one-time preparation now, on its own state, so that the first
  // step after the restore does not recompute derived data; undo its side effects if it
  // throws (e.g. an unstable dt), so the model is left as it was
  {
    auto& pm = edem::detail::model_access::particles(m);
    const auto f_before = pm.f;
    const auto damping_before = pm.damping;
    const auto stores_before = m.stores();
    try {
      m.prepare();
    } catch (...) {
      pm.f = f_before;
      pm.damping = damping_before;
      edem::detail::model_access::stores(m) = stores_before;
      throw;
    }
  }

  // ----- commit (nothing below throws but restore_clock, checked above: time is finite)
  auto& pm = edem::detail::model_access::particles(m);
  pm.x = std::move(x);
  pm.v = std::move(v);
  pm.f = std::move(f);
  pm.damping = std::move(damping);
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (
        [&] {
          auto& st = std::get<I>(edem::detail::model_access::stores(m));
          auto& in = std::get<I>(stores);
          st.state = std::move(in.state);
          st.broken = std::move(in.broken);
          st.force = std::move(in.force);
          st.dashpot = std::move(in.dashpot);
          st.newly_broken.clear();
        }(),
        ...);
  }
  (std::make_index_sequence<std::tuple_size_v<std::decay_t<decltype(m.stores())>>>{});
  edem::detail::model_access::contact(m).restore(std::move(contact), p.mass.size());
  edem::detail::model_access::restore_clock(m, c);
  return user;
}

/// Reads the whole file and restores it (see restore_checkpoint). Returns the user blob.
template <class Model>
std::string load_checkpoint(Model& m, const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in) throw checkpoint_error("checkpoint '" + path.string() + "': cannot open the file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw checkpoint_error("checkpoint '" + path.string() + "': read error");
  return restore_checkpoint(m, bytes, path.string());
}

// ---------------------------------------------------------------- user blob helpers

/// Little helpers to build and read a user blob: append values, read them back in order.
class blob_writer {
 public:
  template <class T>
  blob_writer& put(T v) {
    ckpt_detail::put_leaf(m_bytes, v);
    return *this;
  }
  template <class T>
  blob_writer& put_vector(const std::vector<T>& v) {
    ckpt_detail::put_vector(m_bytes, v);
    return *this;
  }
  blob_writer& put_string(std::string_view s) {
    put<std::uint64_t>(s.size());
    m_bytes.append(s.data(), s.size());
    return *this;
  }
  [[nodiscard]] const std::string& bytes() const { return m_bytes; }

 private:
  std::string m_bytes;
};

class blob_reader {
 public:
  explicit blob_reader(std::string_view bytes, std::string source = "user data")
      : m_r(bytes, std::move(source)) {}
  template <class T>
  T get(const char* field) {
    T v{};
    m_r.get_leaf(v, field);
    return v;
  }
  template <class T>
  std::vector<T> get_vector(const char* field) {
    const auto n = m_r.get<std::uint64_t>(field);
    if (n > m_r.remaining())
      m_r.fail(std::string(field) + ": count " + std::to_string(n) + " exceeds the data");
    std::vector<T> v(static_cast<std::size_t>(n));
    for (auto& e : v) m_r.get_leaf(e, field);
    return v;
  }
  std::string get_string(const char* field) {
    const auto n = m_r.get<std::uint64_t>(field);
    if (n > m_r.remaining())
      m_r.fail(std::string(field) + ": length " + std::to_string(n) + " exceeds the data");
    return std::string(m_r.take(static_cast<std::size_t>(n), field));
  }
  [[nodiscard]] std::size_t remaining() const { return m_r.remaining(); }

 private:
  ckpt_detail::reader m_r;
};

}  // namespace edem::io
