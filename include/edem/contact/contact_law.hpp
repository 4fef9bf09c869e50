// SPDX-License-Identifier: MIT
#pragma once
/// The contact law: a normal spring-dashpot (linear or Hertzian) and Coulomb friction
/// through a tangential spring with history (Cundall and Strack 1979). docs/contact.md
/// gives the equations, the defaults and their sources.
///
/// Units: kn in N/m (linear) or N/m^1.5 (Hertz), restitution and ratios dimensionless,
/// friction coefficient dimensionless.

#include "../detail/require.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace edem {

/// Normal force model of a contact with overlap delta >= 0.
enum class contact_normal {
  linear,  ///< F = kn delta + c vn, c = 2 zeta sqrt(m_eff kn): restitution exactly e
  hertz,   ///< F = kn delta^1.5 + c(delta) vn, c = 2 zeta sqrt(m_eff 1.5 kn sqrt(delta))
};

/// Parameters of one contact material (particle-particle or particle-plane).
template <class S>
struct contact_params {
  contact_normal normal = contact_normal::linear;
  S kn{};            ///< N/m (linear) or N/m^1.5 (hertz), > 0
  S restitution{1};  ///< coefficient of restitution e in (0, 1]: sets the normal damping
  S friction{};      ///< Coulomb coefficient mu >= 0 (0: frictionless)
  /// kt / kn. Default 2/7, the usual choice for spheres (LAMMPS pair gran default, after
  /// Silbert et al. 2001, Phys. Rev. E 64, 051302); see docs/contact.md section 2.
  S tangential_stiffness_ratio = S(2) / S(7);
  /// c_t / c_n. Default 1/2 (LAMMPS pair gran default); see docs/contact.md section 2.
  S tangential_damping_ratio = S(1) / S(2);
};

namespace detail {

template <class S>
void validate_contact(const contact_params<S>& p) {
  require_positive("contact normal stiffness kn", p.kn);
  require(is_finite(p.restitution) && p.restitution > S(0) && p.restitution <= S(1),
          "contact restitution e", p.restitution, "0 < e <= 1");
  require_non_negative("contact friction coefficient mu", p.friction);
  require_non_negative("contact tangential stiffness ratio kt/kn", p.tangential_stiffness_ratio);
  require_non_negative("contact tangential damping ratio ct/cn", p.tangential_damping_ratio);
  require(p.normal == contact_normal::linear || p.normal == contact_normal::hertz,
          "contact normal model", static_cast<int>(p.normal), "linear or hertz");
}

/// Damping ratio zeta of a linear spring-dashpot whose free collision has restitution e:
/// zeta = -ln e / sqrt(pi^2 + ln^2 e) (docs/contact.md section 1). 0 for e = 1.
template <class S>
S damping_ratio_from_restitution(S e) {
  using std::log;
  using std::sqrt;
  const S l = log(e);
  return -l / sqrt(pi_v<S> * pi_v<S> + l * l);
}

/// The normal part of a contact: stiffness at this overlap and force magnitude
/// (positive = repulsive). vn = relative normal velocity (negative while approaching).
template <class S>
struct normal_response {
  S force;      ///< N
  S stiffness;  ///< N/m, dF/d(delta) at this overlap (sets the tangential stiffness)
  S damping;    ///< N s/m, normal dashpot coefficient (sets the tangential one)
};

/// The linear law's normal dashpot 2 zeta sqrt(m_eff kn) [N s/m] (it does not depend on the
/// overlap, so the contact phase caches it per contact).
template <class S>
S linear_normal_damping(const contact_params<S>& p, S zeta, S m_eff) {
  using std::sqrt;
  return S(2) * zeta * sqrt(m_eff * p.kn);
}

template <class S>
normal_response<S> normal_force(const contact_params<S>& p, S zeta, S m_eff, S delta, S vn) {
  using std::sqrt;
  if (p.normal == contact_normal::linear) {
    const S c = linear_normal_damping(p, zeta, m_eff);
    return {p.kn * delta - c * vn, p.kn, c};
  }
  const S root = sqrt(delta);
  const S k = S(3) / S(2) * p.kn * root;
  const S c = S(2) * zeta * sqrt(m_eff * k);
  return {p.kn * delta * root - c * vn, k, c};
}

/// Elastic energy of the normal spring at overlap delta [J].
template <class S>
S normal_energy(const contact_params<S>& p, S delta) {
  using std::sqrt;
  if (p.normal == contact_normal::linear) return p.kn * delta * delta / S(2);
  return S(2) / S(5) * p.kn * delta * delta * sqrt(delta);
}

}  // namespace detail
}  // namespace edem
