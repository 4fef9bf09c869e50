// SPDX-License-Identifier: MIT
#pragma once
/// The roles of the library, each a concept with one job (docs/architecture.md section 1).
///
/// A **law** is a 1-D constitutive law: a generalised force P(d) from a generalised
/// deformation d (N from m for axial and slip springs, N m from rad for angular ones),
/// plus the history it needs. A law is a plain struct whose members are templates on the
/// scalar type:
///
///     struct my_law {
///       template <class S> struct params { S k; };   // per-spring constants, SI units
///       template <class S> struct state {};          // per-spring history (may be empty)
///       static constexpr bool can_break = false;     // may evaluate() report fracture?
///       template <class S> static void validate(const params<S>&);      // throws
///       template <class S> static S initial_stiffness(const params<S>&); // dP/dd at d = 0
///       template <class S> static S max_stiffness(const params<S>&);     // max |dP/dd|
///       template <class S> static law_response<S> evaluate(const params<S>&, state<S>&, S d);
///     };
///
/// `evaluate` is called once per spring per step with the current deformation; it may
/// update the history in `state` (hysteresis, fracture) and returns the force and whether
/// the spring has broken in this call. The kernel (either assembly) also calls it, on a copy
/// of the history, for springs already broken and drops the result (a loop without
/// branches vectorises), so it must not throw and must return for any d, including NaN.
/// `initial_stiffness` sets damping coefficients; `max_stiffness` bounds the stable time step.
///
/// **Kinematics** turn node positions into the deformation d and its gradient dd/dx_node;
/// the force on node n is then -P dd/dx_n for every kinematics, so that the force is the
/// exact negative gradient of the energy E(d(x)) whenever the law has one.
///
/// A **damping policy** gives particles a viscous coefficient and/or springs a dashpot; an
/// **integrator** advances particles over a range; an **envelope** gives a hysteretic law
/// its two backbone sides and a **hysteresis rule** its unloading and reloading
/// (laws/hysteresis.hpp). Each has a concept below and a check in `detail` that names the
/// first missing member in a static_assert (docs/extending.md lists the members).

#include "math/vector.hpp"
#include "model/particles.hpp"

#include <array>
#include <concepts>
#include <cstddef>

namespace edem {

/// What a law returns for one evaluation.
template <class S>
struct law_response {
  S force;              ///< generalised force: N (axial: tension > 0; slip) or N m (angular)
  bool broken = false;  ///< true when this evaluation broke the spring (it stays broken)
};

template <class L, class S>
concept Law = requires {
  typename L::template params<S>;
  typename L::template state<S>;
}
&&requires(const typename L::template params<S>& p, typename L::template state<S>& st, S d) {
  { L::can_break } -> std::convertible_to<bool>;
  L::validate(p);
  { L::initial_stiffness(p) } -> std::convertible_to<S>;
  { L::max_stiffness(p) } -> std::convertible_to<S>;
  { L::evaluate(p, st, d) } -> std::same_as<law_response<S>>;
};

/// A law that also states its stored energy for a monotonic path from the virgin state
/// (used by the conformance tests: force = dE/dd inside each branch).
template <class L, class S>
concept LawWithEnergy = Law<L, S> && requires(const typename L::template params<S>& p,
                                              const typename L::template state<S>& st, S d) {
  { L::energy(p, st, d) } -> std::convertible_to<S>;
};

/// Result of measuring one spring: deformation and its gradient with respect to the
/// position of each node.
template <class S, int D, int Arity>
struct measurement {
  S deformation;                          ///< m (axial, slip) or rad (angular)
  std::array<vec<S, D>, Arity> gradient;  ///< dd/dx_node: 1 (axial, slip) or 1/m (angular)
};

template <class K, class S, int D>
concept Kinematics = requires {
  typename K::template reference<S, D>;
  { K::arity } -> std::convertible_to<int>;
}
&&requires(const typename K::template reference<S, D>& ref,
           const std::array<vec<S, D>, static_cast<std::size_t>(K::arity)>& x) {
  { K::template reference_from<S, D>(x) } -> std::same_as<typename K::template reference<S, D>>;
  K::template validate<S, D>(ref);
  { K::template measure<S, D>(ref, x) } -> std::same_as<measurement<S, D, K::arity>>;
  {K::template stiffness_matrix<S, D>(ref, x, S(1))};
};

template <class P, class S>
concept Damping = requires {
  typename P::template params<S>;
}
&&requires(const typename P::template params<S>& p, S x) {
  { P::per_particle } -> std::convertible_to<bool>;
  { P::per_spring } -> std::convertible_to<bool>;
  P::validate(p);
}
&&(!P::per_particle ||
   requires(const typename P::template params<S>& p, S x) {
     { P::particle_coefficient(p, x, x) } -> std::convertible_to<S>;
   }) &&
    (!P::per_spring || requires(const typename P::template params<S>& p, S x) {
      { P::spring_coefficient(p, x, x) } -> std::convertible_to<S>;
    });

namespace detail {
template <class I>
constexpr bool integrator_has_before_forces() {
  if constexpr (requires { I::has_before_forces; })
    return I::has_before_forces;
  else
    return true;
}
}  // namespace detail

template <class I, class S, int D>
concept Integrator = requires {
  { I::forces_at_end } -> std::convertible_to<bool>;
}
&&requires(particle_set<S, D>& p, S dt, std::size_t b, std::size_t e) {
  I::template after_forces<true>(p, dt, b, e);
  I::template after_forces<false>(p, dt, b, e);
}
&&(!detail::integrator_has_before_forces<I>() ||
   requires(particle_set<S, D> & p, S dt, std::size_t b, std::size_t e) {
     I::template before_forces<true>(p, dt, b, e);
     I::template before_forces<false>(p, dt, b, e);
   });

/// An envelope: params, validation, and its two sides as backbones (magnitudes).
template <class E, class S>
concept Envelope = requires {
  typename E::template params<S>;
  { E::can_break } -> std::convertible_to<bool>;
}
&&requires(const typename E::template params<S>& p) {
  E::validate(p);
  E::positive(p);
  E::negative(p);
};

/// A hysteresis rule on the sides of envelope Env: history, validation, the force.
template <class R, class Env, class S>
concept HysteresisRule = Envelope<Env, S> && requires {
  typename R::template state<S>;
  { R::elastic } -> std::convertible_to<bool>;
} && requires(const typename Env::template params<S>& p, typename R::template state<S>& st, S d) {
  R::validate(Env::positive(p), Env::negative(p));
  { R::force(Env::positive(p), Env::negative(p), st, d) } -> std::convertible_to<S>;
};

/// A spring type is the pair kinematics x law.
template <class Kin, class Lw>
struct spring {
  using kinematics = Kin;
  using law = Lw;
};

namespace detail {
/// Static checks with one readable message per missing piece, instead of a concept dump.
template <class L, class S>
constexpr bool check_law() {
  static_assert(
      requires { typename L::template params<S>; },
      "edem law: missing nested `template <class S> struct params`");
  static_assert(
      requires { typename L::template state<S>; },
      "edem law: missing nested `template <class S> struct state` (may be empty)");
  static_assert(
      requires {
        { L::can_break } -> std::convertible_to<bool>;
      },
      "edem law: missing `static constexpr bool can_break`");
  static_assert(
      requires(const typename L::template params<S>& p) { L::validate(p); },
      "edem law: missing `static void validate(const params<S>&)`");
  static_assert(
      requires(const typename L::template params<S>& p) {
        { L::initial_stiffness(p) } -> std::convertible_to<S>;
        { L::max_stiffness(p) } -> std::convertible_to<S>;
      },
      "edem law: missing `static S initial_stiffness(const params<S>&)` or `max_stiffness`");
  static_assert(
      requires(const typename L::template params<S>& p, typename L::template state<S>& st, S d) {
        { L::evaluate(p, st, d) } -> std::same_as<law_response<S>>;
      },
      "edem law: missing `static law_response<S> evaluate(const params<S>&, state<S>&, S d)`");
  return Law<L, S>;
}

template <class P, class S>
constexpr bool check_damping() {
  static_assert(
      requires { typename P::template params<S>; },
      "edem damping policy: missing nested `template <class S> struct params`");
  static_assert(
      requires {
        { P::per_particle } -> std::convertible_to<bool>;
        { P::per_spring } -> std::convertible_to<bool>;
      },
      "edem damping policy: missing `static constexpr bool per_particle` or `per_spring`");
  static_assert(
      requires(const typename P::template params<S>& p) { P::validate(p); },
      "edem damping policy: missing `static void validate(const params<S>&)`");
  if constexpr (requires { requires P::per_particle; })
    static_assert(
        requires(const typename P::template params<S>& p, S x) {
          { P::particle_coefficient(p, x, x) } -> std::convertible_to<S>;
        },
        "edem damping policy: per_particle is set but `static S particle_coefficient(const "
        "params<S>&, S m, S k)` is missing");
  if constexpr (requires { requires P::per_spring; })
    static_assert(
        requires(const typename P::template params<S>& p, S x) {
          { P::spring_coefficient(p, x, x) } -> std::convertible_to<S>;
        },
        "edem damping policy: per_spring is set but `static S spring_coefficient(const "
        "params<S>&, S m_eff, S k0)` is missing");
  return Damping<P, S>;
}

template <class I, class S, int D>
constexpr bool check_integrator() {
  static_assert(
      requires {
        { I::forces_at_end } -> std::convertible_to<bool>;
      },
      "edem integrator: missing `static constexpr bool forces_at_end`");
  static_assert(
      requires(particle_set<S, D> & p, S dt, std::size_t b, std::size_t e) {
        I::template after_forces<true>(p, dt, b, e);
        I::template after_forces<false>(p, dt, b, e);
      },
      "edem integrator: missing `template <bool Damped, class S, int D> static void "
      "after_forces(particle_set<S, D>&, S dt, std::size_t begin, std::size_t end)`");
  if constexpr (integrator_has_before_forces<I>())
    static_assert(
        requires(particle_set<S, D> & p, S dt, std::size_t b, std::size_t e) {
          I::template before_forces<true>(p, dt, b, e);
          I::template before_forces<false>(p, dt, b, e);
        },
        "edem integrator: missing `template <bool Damped, class S, int D> static void "
        "before_forces(particle_set<S, D>&, S dt, std::size_t begin, std::size_t end)` (or "
        "declare `static constexpr bool has_before_forces = false`)");
  return Integrator<I, S, D>;
}

template <class E, class S>
constexpr bool check_envelope() {
  static_assert(
      requires { typename E::template params<S>; },
      "edem envelope: missing nested `template <class S> struct params`");
  static_assert(
      requires {
        { E::can_break } -> std::convertible_to<bool>;
      },
      "edem envelope: missing `static constexpr bool can_break`");
  static_assert(
      requires(const typename E::template params<S>& p) { E::validate(p); },
      "edem envelope: missing `static void validate(const params<S>&)`");
  static_assert(
      requires(const typename E::template params<S>& p) {
        E::positive(p);
        E::negative(p);
      },
      "edem envelope: missing `static Side positive(const params<S>&)` or `negative` (the "
      "two sides as backbones)");
  return Envelope<E, S>;
}

template <class R, class Env, class S>
constexpr bool check_rule() {
  static_assert(check_envelope<Env, S>());
  static_assert(
      requires { typename R::template state<S>; },
      "edem hysteresis rule: missing nested `template <class S> struct state` (may "
      "be empty)");
  static_assert(
      requires {
        { R::elastic } -> std::convertible_to<bool>;
      },
      "edem hysteresis rule: missing `static constexpr bool elastic`");
  static_assert(
      requires(const typename Env::template params<S>& p) {
        R::validate(Env::positive(p), Env::negative(p));
      },
      "edem hysteresis rule: missing `static void validate(const Pos& positive, const Neg& "
      "negative)`");
  static_assert(
      requires(const typename Env::template params<S>& p, typename R::template state<S>& st, S d) {
        { R::force(Env::positive(p), Env::negative(p), st, d) } -> std::convertible_to<S>;
      },
      "edem hysteresis rule: missing `static S force(const Pos& positive, const Neg& "
      "negative, state<S>&, S d)`");
  return HysteresisRule<R, Env, S>;
}

template <class K, class S, int D>
constexpr bool check_kinematics() {
  static_assert(
      requires {
        { K::arity } -> std::convertible_to<int>;
      },
      "edem kinematics: missing `static constexpr int arity`");
  static_assert(
      requires { typename K::template reference<S, D>; },
      "edem kinematics: missing nested `template <class S, int D> struct reference`");
  return Kinematics<K, S, D>;
}
}  // namespace detail

}  // namespace edem
