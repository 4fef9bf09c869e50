// SPDX-License-Identifier: MIT
#pragma once
/// Timber values from standards, and the bearing of a member end across another member's
/// grain derived from them (docs/shear_wall.md, "Bearing").
///
/// **Strength class values** (EN 338:2016, Table 1, softwood): mean modulus of elasticity
/// parallel and perpendicular to the grain, characteristic compressive strength
/// perpendicular to the grain. C24 is the class most often assumed for structural softwood;
/// the paper states only the members' MOE (7.5 GPa), not their class.
///
/// **End bearing** of a member end (section b x l) on a member across its grain (depth h),
/// e.g. a 100 x 100 mm column end on a 100 mm deep sill:
///
///     stiffness  k  = E90,mean b l / h_ef          h_ef = h (the whole depth is pressed
///                                                   uniformly: no spreading of the stress
///                                                   into the member, a lower bound on k)
///     elastic limit F_y = kc,90 fc,90,k b l_ef      l_ef = l + 30 mm on each side where the
///                                                   borne member continues past the end
///                                                   (EN 1995-1-1:2004+A1:2008, 6.1.5)
///     beyond F_y the embedment hardens with k_post = post_yield_ratio k (an assumption: wood
///     pressed across the grain keeps gaining load as it densifies; 0.1 is a round value, and
///     the shear wall's sensitivity table reports whether the yield is reached at all).
///
/// kc,90 = 1.25 for solid softwood on a continuous support (a sill on its foundation,
/// EN 1995-1-1 6.1.5(4)); up to 1.75 for glulam on discrete supports. The characteristic
/// strength (a 5 % fractile) is used as given: a mean-value model would take a higher one.
/// Units: SI (Pa, m, N).

#include "../detail/require.hpp"
#include "../laws/backbone.hpp"
#include "../laws/bearing.hpp"

namespace edem::timber {

/// Mean stiffnesses and the compressive strength across the grain of a strength class.
struct strength_class {
  const char* name;
  double e0_mean;   ///< Pa, mean modulus of elasticity parallel to the grain
  double e90_mean;  ///< Pa, mean modulus of elasticity perpendicular to the grain
  double fc90_k;    ///< Pa, characteristic compressive strength perpendicular to the grain
};

/// EN 338:2016 Table 1.
inline constexpr strength_class c16{"C16", 8.0e9, 0.27e9, 2.2e6};
inline constexpr strength_class c24{"C24", 11.0e9, 0.37e9, 2.5e6};

/// A member end bearing on a member across its grain.
struct end_bearing_spec {
  double width = 0.10;        ///< m, b: the end section's side across the borne member
  double length = 0.10;       ///< m, l: the end section's side along the borne member
  double depth = 0.10;        ///< m, h: depth of the borne member (pressed through its depth)
  double e90 = c24.e90_mean;  ///< Pa, modulus across the grain of the borne member
  double fc90 = c24.fc90_k;   ///< Pa, compressive strength across its grain
  double kc90 = 1.25;         ///< -, EN 1995-1-1 6.1.5: continuous support, solid softwood
  /// Number of sides (0, 1 or 2) on which the borne member continues past the end, each
  /// adding 30 mm to the effective length (a column at a sill's end: 1).
  int continuing_sides = 1;
  double post_yield_ratio = 0.1;  ///< -, k_post / k past the elastic limit (assumption)
};

/// Effective contact length l_ef [m] of EN 1995-1-1 6.1.5 (30 mm per continuing side).
inline double effective_length(const end_bearing_spec& s) {
  return s.length + 0.030 * s.continuing_sides;
}

/// Bearing law parameters from the spec (see the file comment), continuation::extend.
inline bearing::params<double> end_bearing(const end_bearing_spec& s) {
  detail::require_positive("end bearing width b [m]", s.width);
  detail::require_positive("end bearing length l [m]", s.length);
  detail::require_positive("end bearing depth h [m]", s.depth);
  detail::require_positive("end bearing E90 [Pa]", s.e90);
  detail::require_positive("end bearing fc90 [Pa]", s.fc90);
  detail::require_positive("end bearing kc90 [-]", s.kc90);
  detail::require(s.continuing_sides >= 0 && s.continuing_sides <= 2,
                  "end bearing continuing sides", s.continuing_sides, "0, 1 or 2");
  detail::require(
      detail::is_finite(s.post_yield_ratio) && s.post_yield_ratio >= 0 && s.post_yield_ratio <= 1,
      "end bearing post-yield stiffness ratio", s.post_yield_ratio, "in [0, 1]");
  const double k = s.e90 * s.width * s.length / s.depth;
  const double f_y = s.kc90 * s.fc90 * s.width * effective_length(s);
  const double d_y = f_y / k;
  const double span = 0.010;  // m, where the second point is put (any length: extended)
  bearing::params<double> p{d_y, f_y, d_y + span, f_y + s.post_yield_ratio * k * span,
                            continuation::extend};
  bearing::validate(p);
  return p;
}

}  // namespace edem::timber
