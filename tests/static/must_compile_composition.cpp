// SPDX-License-Identifier: MIT
// Compositions that must compile: every kinematics with the linear law, each damping
// policy and integrator, float, double and long double, 2-D and (for 2-node springs) 3-D.
#include <edem/edem.hpp>

namespace {
using normal = edem::spring<edem::axial, edem::linear>;
using rotational = edem::spring<edem::angular, edem::linear>;
using nail = edem::spring<edem::slip, edem::linear>;

static_assert(edem::Law<edem::linear, float>);
static_assert(edem::Law<edem::linear, long double>);
static_assert(edem::LawWithEnergy<edem::linear, double>);
static_assert(edem::Kinematics<edem::axial, double, 3>);
static_assert(edem::Kinematics<edem::slip, float, 2>);
static_assert(edem::Kinematics<edem::angular, double, 2>);

/// A user-defined law written outside the library: a cubic hardening spring.
struct cubic {
  template <class S>
  struct params {
    S k;  ///< N/m
    S c;  ///< N/m^3
  };
  template <class S>
  struct state {};
  static constexpr bool can_break = false;
  template <class S>
  static void validate(const params<S>&) {}
  template <class S>
  static S initial_stiffness(const params<S>& p) {
    return p.k;
  }
  template <class S>
  static S max_stiffness(const params<S>& p) {
    return p.k;
  }
  template <class S>
  static edem::law_response<S> evaluate(const params<S>& p, state<S>&, S d) {
    return {p.k * d + p.c * d * d * d, false};
  }
};
static_assert(edem::Law<cubic, double>);

template <class M>
void exercise() {
  M m(typename M::scalar(1e-4), {});
  m.run(1);
}

[[maybe_unused]] void instantiate() {
  exercise<edem::model<float, 2, edem::no_damping, edem::central_difference, normal, rotational,
                       nail>>();
  exercise<
      edem::model<double, 2, edem::particle_viscous, edem::velocity_verlet, normal, rotational>>();
  exercise<edem::model<long double, 2, edem::spring_dashpot, edem::central_difference, normal>>();
  exercise<edem::model<double, 3, edem::spring_dashpot, edem::velocity_verlet, normal, nail>>();
  exercise<edem::model<double, 2, edem::no_damping, edem::central_difference,
                       edem::spring<edem::axial, cubic>>>();
}
}  // namespace
