// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Characteristic values of a shear wall from its monotonic load-displacement curve, by the
/// Japanese evaluation method (docs/method.md section 7): Pmax, yield (Py, dy, K), ultimate (du),
/// equal-area elasto-plastic bilinear (Pu, dv), ductility mu, structural characteristic
/// factor Ds, loads at 1/150 and 1/120 rad, short-term allowable shear P0 and wall ratio.
///
/// Input and units
/// ---------------
/// `evaluate_wall` takes the top displacement (m) and the load (N); the shear deformation
/// angle is gamma = displacement / height. The method is written on the load-angle curve, but
/// every step (crossings, tangents, areas) commutes with the factor `height`, so evaluating
/// on displacement and dividing by `height` gives the same result; the `gamma_*` fields are
/// those angles. `evaluate_wall_angle` takes the angle (rad) instead and multiplies by height.
///
/// The samples are joined by straight lines: the evaluated curve IS that polyline, so results
/// do not change when the same polyline is resampled (extra collinear points), up to rounding.
///
/// Requirements on the curve (otherwise std::invalid_argument / std::domain_error)
/// -----------------------------------------------------------------------------
/// - displacement and load have the same length, at least 3 samples (with fewer, both line I
///   and line II lie on one straight segment and there is no yield knee), all finite;
/// - displacement starts at >= 0 and never decreases (equal consecutive values, a vertical
///   segment such as a sudden load drop, are allowed). A cyclic or noisy record goes through
///   `monotonic_envelope` / `negative_side` (analysis/envelope.hpp) first;
/// - the curve starts from the origin: the polyline is (0, 0) followed by the samples, so a
///   first sample away from the origin is joined to it by a straight line (an initial slack at
///   zero load is kept as slack). The first load must satisfy |P[0]| < 0.1 Pmax, so the
///   curve's rise through 0.1 Pmax is in the record;
/// - Pmax > 0; line I strictly steeper than line II (relative margin 1e-9, so that a straight
///   or concave-up start, which has no yield knee, is rejected rather than resolved by
///   rounding); Py <= Pmax; an equal-area bilinear exists (du^2 >= 2 S / K).
/// Every result field is finite; a computation that overflows throws std::domain_error.
///
/// Choices where the method is silent (docs/method.md section 7.3)
/// ---------------------------------------------------------------
/// - Evaluation range: only the curve up to the ultimate-angle limit d_lim = ultimate_angle *
///   height (1/15 rad) is evaluated; a longer curve is cut at d_lim (interpolated) before
///   anything else, including Pmax (`cut_at_ultimate_angle` says so). This keeps
///   d_Pmax <= du and makes du = min(0.8 Pmax point, 1/15 rad), which is how the guideline is
///   commonly applied (the method itself leaves the case of a curve that never drops to
///   0.8 Pmax open).
/// - Pmax is the largest sampled load; d_Pmax is the displacement of its FIRST occurrence, and
///   "after the peak" means after that sample.
/// - 0.1/0.4/0.9 Pmax points and dy: first upward crossing of the level, linearly
///   interpolated, searched from the origin up to the peak.
/// - Line III: parallel to line II (slope s2), through the polyline vertex maximizing
///   P - s2 d among the 0.4 Pmax point and the vertices from there up to the peak (first
///   maximizer). Starting the search at the 0.4 Pmax point rather than the origin keeps an
///   initial slack or toe from being taken as the tangent point (P - s2 d = 0 at the origin can
///   beat every later vertex; line III would then pass through the origin and meet line I far
///   off the curve). After the peak P - s2 d is smaller than at the peak.
/// - du: first displacement after the peak where the load falls to 0.8 Pmax (interpolated);
///   if the (cut) curve never falls that far, du = d_lim when the curve reaches d_lim
///   (`du_from == ultimate_criterion::ultimate_angle`), else du = the last displacement
///   (`du_from == ultimate_criterion::end_of_curve`: the record stops short of 1/15 rad and
///   du is then a lower bound; no exception, the flag is the warning).
/// - S: trapezoidal area under the polyline from 0 to du (an exact integral of the polyline).
///   Pu solves S = Pu du - Pu^2 / (2 K), the smaller root, computed in the cancellation-free
///   form Pu = 2 S / (du + sqrt(du^2 - 2 S / K)). S <= 0 or du^2 < 2 S / K (a curve holding
///   more area than the elastic triangle, e.g. a brittle wall failing right after yield)
///   throws std::domain_error.
/// - P at an angle: load at displacement angle * height on the (cut) polyline, at the first
///   sample reaching that displacement (interpolated). The angle used in P0
///   (`specific_angle`, default 1/150) must be reached, otherwise std::domain_error naming
///   it; P_1_150 and P_1_120 are std::optional and empty when not reached.
/// - P0 = alpha * min(Py, 0.2 Pu sqrt(2 mu - 1), 2/3 Pmax, P_specific); on a tie the first
///   candidate in that order governs. wall_ratio = P0 / (base_shear_per_length * length).
///   Statistics over specimens (50 % lower confidence bound) are the caller's business.
///
/// Field names follow the guideline's symbols (Pmax, Py, Ds, ...) rather than snake_case, so a
/// report reads like the guideline.

#include "../detail/format.hpp"
#include "envelope.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace edem {

/// Which candidate of the short-term allowable shear P0 is the smallest.
enum class p0_criterion {
  yield_load,      ///< Py
  ductility,       ///< 0.2 Pu sqrt(2 mu - 1)
  max_load,        ///< 2/3 Pmax
  specific_angle,  ///< P at the specific angle (1/150 rad)
};

/// Where the ultimate displacement du came from.
enum class ultimate_criterion {
  load_drop,       ///< the load fell to 0.8 Pmax after the peak
  ultimate_angle,  ///< it did not by ultimate_angle * height: du is that limit
  end_of_curve,    ///< it did not, and the record ends before the limit: du = last displacement
};

[[nodiscard]] constexpr std::string_view to_string(p0_criterion c) noexcept {
  switch (c) {
    case p0_criterion::yield_load:
      return "Py";
    case p0_criterion::ductility:
      return "0.2 Pu sqrt(2 mu - 1)";
    case p0_criterion::max_load:
      return "2/3 Pmax";
    case p0_criterion::specific_angle:
      return "P at specific angle";
  }
  return "?";
}

[[nodiscard]] constexpr std::string_view to_string(ultimate_criterion c) noexcept {
  switch (c) {
    case ultimate_criterion::load_drop:
      return "0.8 Pmax after the peak";
    case ultimate_criterion::ultimate_angle:
      return "ultimate angle limit";
    case ultimate_criterion::end_of_curve:
      return "end of curve (before the limit)";
  }
  return "?";
}

struct wall_evaluation_options {
  double height = 0.0;                    ///< m, wall height H: gamma = displacement / H
  double length = 0.0;                    ///< m, wall length, for the wall ratio
  double alpha = 1.0;                     ///< -, variability/reduction factor on P0, > 0
  double ultimate_angle = 1.0 / 15.0;     ///< rad, evaluation limit and du when no 0.8 Pmax drop
  double specific_angle = 1.0 / 150.0;    ///< rad, angle whose load is a P0 candidate
  double base_shear_per_length = 1960.0;  ///< N/m, 1.96 kN/m of the wall-ratio definition
};

struct characteristic_values {
  // Peak
  double Pmax = 0.0;        ///< N, maximum load (of the curve cut at the ultimate angle)
  double d_Pmax = 0.0;      ///< m, displacement at Pmax (first occurrence)
  double gamma_Pmax = 0.0;  ///< rad, d_Pmax / height

  // Construction lines
  double d_01 = 0.0;           ///< m, first displacement reaching 0.1 Pmax
  double d_04 = 0.0;           ///< m, first displacement reaching 0.4 Pmax
  double d_09 = 0.0;           ///< m, first displacement reaching 0.9 Pmax
  double slope_I = 0.0;        ///< N/m, line I through the 0.1 and 0.4 Pmax points
  double slope_II = 0.0;       ///< N/m, line II through the 0.4 and 0.9 Pmax points
  double intercept_III = 0.0;  ///< N, line III: P = intercept_III + slope_II * d
  double d_tangent = 0.0;      ///< m, displacement of the point where line III touches
  double d_I_III = 0.0;        ///< m, displacement of the intersection of lines I and III

  // Yield
  double Py = 0.0;       ///< N, load at the intersection of lines I and III
  double dy = 0.0;       ///< m, first displacement where the curve reaches Py
  double gamma_y = 0.0;  ///< rad, dy / height
  double K = 0.0;        ///< N/m, initial stiffness Py / dy

  // Ultimate and equal-area bilinear
  double du = 0.0;                                             ///< m, ultimate displacement
  double gamma_u = 0.0;                                        ///< rad, du / height
  ultimate_criterion du_from = ultimate_criterion::load_drop;  ///< how du was found
  bool cut_at_ultimate_angle = false;  ///< the record went beyond ultimate_angle * height
  double area = 0.0;                   ///< J (N m), area S under the curve from 0 to du
  double Pu = 0.0;       ///< N, plateau of the equal-area perfectly elasto-plastic bilinear
  double dv = 0.0;       ///< m, its yield displacement Pu / K
  double gamma_v = 0.0;  ///< rad, dv / height
  double mu = 0.0;       ///< -, ductility factor du / dv (>= 1)
  double Ds = 0.0;       ///< -, structural characteristic factor 1 / sqrt(2 mu - 1)

  // Loads at given angles
  double P_specific = 0.0;        ///< N, load at specific_angle (the P0 candidate)
  std::optional<double> P_1_150;  ///< N, load at 1/150 rad; empty if the curve stops before
  std::optional<double> P_1_120;  ///< N, load at 1/120 rad; empty if the curve stops before

  // Short-term allowable shear and wall ratio
  double P0_yield = 0.0;                            ///< N, candidate Py
  double P0_ductility = 0.0;                        ///< N, candidate 0.2 Pu sqrt(2 mu - 1)
  double P0_max_load = 0.0;                         ///< N, candidate 2/3 Pmax
  double P0_specific = 0.0;                         ///< N, candidate P_specific
  double P0 = 0.0;                                  ///< N, alpha * min of the four candidates
  p0_criterion P0_from = p0_criterion::yield_load;  ///< the smallest candidate
  double wall_ratio = 0.0;                          ///< -, P0 / (base_shear_per_length * length)
};

namespace detail::wall_evaluation_impl {

[[noreturn]] inline void fail_argument(const std::string& message) {
  throw std::invalid_argument("edem::evaluate_wall: " + message);
}

[[noreturn]] inline void fail_domain(const std::string& message) {
  throw std::domain_error("edem::evaluate_wall: " + message);
}

inline void require_positive_option(const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    fail_argument(std::string("options.") + name + " = " + show(value) +
                  ": expected a finite value > 0");
  }
}

inline void validate_options(const wall_evaluation_options& o) {
  require_positive_option("height", o.height);
  require_positive_option("length", o.length);
  require_positive_option("alpha", o.alpha);
  require_positive_option("ultimate_angle", o.ultimate_angle);
  require_positive_option("specific_angle", o.specific_angle);
  require_positive_option("base_shear_per_length", o.base_shear_per_length);
  if (o.specific_angle > o.ultimate_angle) {
    fail_argument("options.specific_angle = " + show(o.specific_angle) +
                  " rad: expected at most options.ultimate_angle = " + show(o.ultimate_angle) +
                  " rad (the curve is evaluated up to that limit)");
  }
  const double limit = o.ultimate_angle * o.height;
  const double ratio_base = o.base_shear_per_length * o.length;
  if (!(std::isfinite(limit) && limit > 0.0)) {
    fail_argument("options.ultimate_angle * options.height = " + show(limit) +
                  " m: expected a finite value > 0");
  }
  if (!(std::isfinite(ratio_base) && ratio_base > 0.0)) {
    fail_argument("options.base_shear_per_length * options.length = " + show(ratio_base) +
                  " N: expected a finite value > 0");
  }
}

inline void validate_curve(std::span<const double> d, std::span<const double> p) {
  if (d.size() != p.size()) {
    fail_argument("displacement has " + std::to_string(d.size()) + " samples but load has " +
                  std::to_string(p.size()) + ": expected the same length");
  }
  if (d.size() < 3) {
    fail_argument(std::to_string(d.size()) +
                  " samples: expected at least 3 (origin side, knee and peak)");
  }
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i])) {
      fail_argument("displacement[" + std::to_string(i) + "] = " + show(d[i]) +
                    ": expected a finite value (m)");
    }
    if (!std::isfinite(p[i])) {
      fail_argument("load[" + std::to_string(i) + "] = " + show(p[i]) +
                    ": expected a finite value (N)");
    }
  }
  if (d[0] < 0.0) {
    fail_argument("displacement[0] = " + show(d[0]) +
                  " m: expected >= 0 (evaluate the negative side through edem::negative_side)");
  }
  for (std::size_t i = 1; i < d.size(); ++i) {
    if (d[i] < d[i - 1]) {
      fail_argument("displacement[" + std::to_string(i) + "] = " + show(d[i]) +
                    " m < displacement[" + std::to_string(i - 1) + "] = " + show(d[i - 1]) +
                    " m: expected a non-decreasing displacement (pass a cyclic or noisy record "
                    "through edem::monotonic_envelope first)");
    }
  }
}

/// The evaluated polyline: origin, samples, cut at the ultimate-angle limit.
struct polyline {
  std::vector<double> x;  ///< m
  std::vector<double> y;  ///< N
  bool cut = false;       ///< samples beyond the limit were dropped
};

inline polyline build_polyline(std::span<const double> d, std::span<const double> p, double limit) {
  polyline c;
  c.x.reserve(d.size() + 2);
  c.y.reserve(d.size() + 2);
  if (!(d[0] == 0.0 && p[0] == 0.0)) {
    c.x.push_back(0.0);
    c.y.push_back(0.0);
  }
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] > limit) {
      // The previous vertex (or the origin) is at <= limit: end exactly at the limit.
      const double x0 = c.x.back();
      const double y0 = c.y.back();
      if (x0 < limit) {
        const double t = (limit - x0) / (d[i] - x0);
        c.x.push_back(limit);
        c.y.push_back(y0 + t * (p[i] - y0));
      }
      c.cut = true;
      break;
    }
    c.x.push_back(d[i]);
    c.y.push_back(p[i]);
  }
  return c;
}

/// First x where the polyline rises to `level`, searching vertices 1..last.
/// Precondition: y[0] < level <= y[last]. `index` receives the first vertex with y >= level.
inline double rise_to(const polyline& c, std::size_t last, double level, std::size_t& index) {
  for (std::size_t j = 1; j <= last; ++j) {
    if (c.y[j] >= level) {
      index = j;
      if (c.y[j] == level) return c.x[j];
      const double t = (level - c.y[j - 1]) / (c.y[j] - c.y[j - 1]);
      return c.x[j - 1] + t * (c.x[j] - c.x[j - 1]);
    }
  }
  index = last;
  return c.x[last];
}

inline double rise_to(const polyline& c, std::size_t last, double level) {
  std::size_t ignored = 0;
  return rise_to(c, last, level, ignored);
}

/// Load at displacement `target` (first sample reaching it, interpolated); empty if the
/// polyline ends before.
inline std::optional<double> load_at(const polyline& c, double target) {
  for (std::size_t j = 0; j < c.x.size(); ++j) {
    if (c.x[j] >= target) {
      if (c.x[j] == target || j == 0) return c.y[j];
      const double t = (target - c.x[j - 1]) / (c.x[j] - c.x[j - 1]);
      return c.y[j - 1] + t * (c.y[j] - c.y[j - 1]);
    }
  }
  return std::nullopt;
}

/// Exact integral of the polyline from x[0] = 0 to `upper` (which lies within the polyline).
inline double area_to(const polyline& c, double upper) {
  double s = 0.0;
  for (std::size_t j = 1; j < c.x.size(); ++j) {
    const double x0 = c.x[j - 1];
    const double x1 = c.x[j];
    if (x0 >= upper) break;
    if (x1 <= upper) {
      s += 0.5 * (c.y[j - 1] + c.y[j]) * (x1 - x0);
    } else {
      const double t = (upper - x0) / (x1 - x0);
      const double yu = c.y[j - 1] + t * (c.y[j] - c.y[j - 1]);
      s += 0.5 * (c.y[j - 1] + yu) * (upper - x0);
      break;
    }
  }
  return s;
}

inline void require_finite_result(const char* name, double v) {
  if (!std::isfinite(v)) {
    fail_domain(std::string(name) + " = " + show(v) +
                ": not finite (the input's magnitudes overflow the evaluation)");
  }
}

}  // namespace detail::wall_evaluation_impl

/// Characteristic values of a wall from its monotonic load-displacement curve.
/// \param displacement  m, top displacement, non-decreasing, starting at >= 0
/// \param load          N, load per displacement sample
/// Throws std::invalid_argument for malformed input (lengths, count, non-finite values,
/// options, decreasing displacement) and std::domain_error when the method is undefined on
/// this curve (no positive peak, start not near zero load, no yield knee, Py > Pmax, no
/// equal-area bilinear, specific angle not reached, overflow). See the file comment.
[[nodiscard]] inline characteristic_values evaluate_wall(std::span<const double> displacement,
                                                         std::span<const double> load,
                                                         const wall_evaluation_options& options) {
  namespace impl = detail::wall_evaluation_impl;
  using detail::show;
  impl::validate_options(options);
  impl::validate_curve(displacement, load);

  const double H = options.height;                    // m
  const double d_limit = options.ultimate_angle * H;  // m
  const impl::polyline c = impl::build_polyline(displacement, load, d_limit);
  const std::size_t n = c.x.size();

  characteristic_values r;
  r.cut_at_ultimate_angle = c.cut;

  // ---- Peak
  std::size_t peak = 0;
  for (std::size_t j = 1; j < n; ++j) {
    if (c.y[j] > c.y[peak]) peak = j;
  }
  r.Pmax = c.y[peak];
  r.d_Pmax = c.x[peak];
  if (!(r.Pmax > 0.0)) {
    impl::fail_domain("Pmax = " + show(r.Pmax) + " N (up to the ultimate angle limit " +
                      show(d_limit) +
                      " m): expected a positive peak; the curve never rises above zero load");
  }
  if (!(std::abs(load[0]) < 0.1 * r.Pmax)) {
    impl::fail_domain("load[0] = " + show(load[0]) + " N: expected |load[0]| < 0.1 Pmax = " +
                      show(0.1 * r.Pmax) + " N (the curve must start near zero load)");
  }

  // ---- Lines I, II, III
  const double P01 = 0.1 * r.Pmax;
  const double P04 = 0.4 * r.Pmax;
  const double P09 = 0.9 * r.Pmax;
  std::size_t i04 = 0;
  r.d_01 = impl::rise_to(c, peak, P01);
  r.d_04 = impl::rise_to(c, peak, P04, i04);
  r.d_09 = impl::rise_to(c, peak, P09);
  const double s1 = (P04 - P01) / (r.d_04 - r.d_01);  // N/m
  const double s2 = (P09 - P04) / (r.d_09 - r.d_04);  // N/m
  if (!(std::isfinite(s1) && s1 > 0.0)) {
    impl::fail_domain(
        "line I slope = " + show(s1) + " N/m (0.1 Pmax at " + show(r.d_01) + " m, 0.4 Pmax at " +
        show(r.d_04) +
        " m): expected a finite positive slope (the two points coincide, or the slope overflows)");
  }
  if (!(std::isfinite(s2) && s2 > 0.0)) {
    impl::fail_domain(
        "line II slope = " + show(s2) + " N/m (0.4 Pmax at " + show(r.d_04) + " m, 0.9 Pmax at " +
        show(r.d_09) +
        " m): expected a finite positive slope (the two points coincide, or the slope overflows)");
  }
  if (!(s1 - s2 > 1e-9 * s1)) {
    impl::fail_domain("line I slope s1 = " + show(s1) +
                      " N/m is not steeper than line II "
                      "slope s2 = " +
                      show(s2) +
                      " N/m: expected s1 > s2; the curve has no yield knee (straight or "
                      "concave-up start), Py is undefined");
  }
  r.slope_I = s1;
  r.slope_II = s2;

  // Line III: P = c3 + s2 d through the vertex maximizing P - s2 d, from the 0.4 Pmax point on.
  double c3 = P04 - s2 * r.d_04;
  r.d_tangent = r.d_04;
  for (std::size_t j = i04; j <= peak; ++j) {
    const double cj = c.y[j] - s2 * c.x[j];
    if (cj > c3) {
      c3 = cj;
      r.d_tangent = c.x[j];
    }
  }
  r.intercept_III = c3;

  // Line I: P = P01 + s1 (d - d01). Intersection with III.
  r.d_I_III = (c3 - P01 + s1 * r.d_01) / (s1 - s2);
  double Py = c3 + s2 * r.d_I_III;
  if (!(std::isfinite(Py) && Py > 0.0 && Py <= r.Pmax * (1.0 + 1e-9))) {
    impl::fail_domain("Py = " + show(Py) + " N (lines I and III meet at " + show(r.d_I_III) +
                      " m): expected 0 < Py <= Pmax = " + show(r.Pmax) +
                      " N; the yield point is off the curve");
  }
  Py = std::min(Py, r.Pmax);  // rounding only (checked above)
  r.Py = Py;
  r.dy = impl::rise_to(c, peak, Py);
  r.K = r.Py / r.dy;
  if (!(std::isfinite(r.K) && r.K > 0.0)) {
    impl::fail_domain("K = Py / dy = " + show(r.Py) + " N / " + show(r.dy) +
                      " m: expected a finite positive stiffness");
  }

  // ---- Ultimate displacement
  const double P08 = 0.8 * r.Pmax;
  bool dropped = false;
  for (std::size_t j = peak + 1; j < n; ++j) {
    if (c.y[j] <= P08) {
      if (c.y[j] == P08) {
        r.du = c.x[j];
      } else {
        const double t = (c.y[j - 1] - P08) / (c.y[j - 1] - c.y[j]);
        r.du = c.x[j - 1] + t * (c.x[j] - c.x[j - 1]);
      }
      dropped = true;
      break;
    }
  }
  if (dropped) {
    r.du_from = ultimate_criterion::load_drop;
  } else {
    r.du = c.x[n - 1];
    r.du_from = (c.cut || c.x[n - 1] >= d_limit) ? ultimate_criterion::ultimate_angle
                                                 : ultimate_criterion::end_of_curve;
  }
  impl::require_finite_result("du", r.du);

  // ---- Equal-area bilinear
  r.area = impl::area_to(c, r.du);
  impl::require_finite_result("S (area under the curve to du)", r.area);
  if (!(r.area > 0.0)) {
    impl::fail_domain("S = " + show(r.area) + " J (area under the curve from 0 to du = " +
                      show(r.du) + " m): expected > 0");
  }
  const double elastic = 2.0 * r.area / r.K;  // m^2
  const double disc = r.du * r.du - elastic;  // m^2
  if (!(std::isfinite(disc) && disc >= 0.0)) {
    impl::fail_domain("du^2 - 2 S / K = " + show(r.du * r.du) + " - " + show(elastic) +
                      " m^2 = " + show(disc) +
                      " m^2: expected >= 0; the curve holds more area up to du than the elastic "
                      "triangle of slope K, no equal-area bilinear exists");
  }
  r.Pu = 2.0 * r.area / (r.du + std::sqrt(disc));
  r.dv = r.Pu / r.K;
  if (!(std::isfinite(r.Pu) && r.Pu > 0.0 && std::isfinite(r.dv) && r.dv > 0.0)) {
    impl::fail_domain("Pu = " + show(r.Pu) + " N, dv = " + show(r.dv) +
                      " m: expected finite positive values");
  }
  r.mu = std::max(1.0, r.du / r.dv);  // >= 1 in exact arithmetic since dv <= du
  impl::require_finite_result("mu", r.mu);
  const double two_mu_minus_1 = 2.0 * r.mu - 1.0;
  impl::require_finite_result("2 mu - 1", two_mu_minus_1);
  r.Ds = 1.0 / std::sqrt(two_mu_minus_1);

  // ---- Loads at angles
  r.P_1_150 = impl::load_at(c, H / 150.0);
  r.P_1_120 = impl::load_at(c, H / 120.0);
  const std::optional<double> p_specific = impl::load_at(c, options.specific_angle * H);
  if (!p_specific) {
    impl::fail_domain("specific angle " + show(options.specific_angle) + " rad (displacement " +
                      show(options.specific_angle * H) + " m) is not reached: the curve ends at " +
                      show(c.x[n - 1]) + " m");
  }
  r.P_specific = *p_specific;

  // ---- Short-term allowable shear and wall ratio
  r.P0_yield = r.Py;
  r.P0_ductility = 0.2 * r.Pu * std::sqrt(two_mu_minus_1);
  r.P0_max_load = 2.0 / 3.0 * r.Pmax;
  r.P0_specific = r.P_specific;
  double smallest = r.P0_yield;
  r.P0_from = p0_criterion::yield_load;
  if (r.P0_ductility < smallest) {
    smallest = r.P0_ductility;
    r.P0_from = p0_criterion::ductility;
  }
  if (r.P0_max_load < smallest) {
    smallest = r.P0_max_load;
    r.P0_from = p0_criterion::max_load;
  }
  if (r.P0_specific < smallest) {
    smallest = r.P0_specific;
    r.P0_from = p0_criterion::specific_angle;
  }
  r.P0 = options.alpha * smallest;
  r.wall_ratio = r.P0 / (options.base_shear_per_length * options.length);

  // ---- Angles
  r.gamma_Pmax = r.d_Pmax / H;
  r.gamma_y = r.dy / H;
  r.gamma_u = r.du / H;
  r.gamma_v = r.dv / H;

  // ---- Nothing non-finite leaves this function.
  const std::pair<const char*, double> fields[] = {
      {"Pmax", r.Pmax},
      {"d_Pmax", r.d_Pmax},
      {"gamma_Pmax", r.gamma_Pmax},
      {"d_01", r.d_01},
      {"d_04", r.d_04},
      {"d_09", r.d_09},
      {"slope_I", r.slope_I},
      {"slope_II", r.slope_II},
      {"intercept_III", r.intercept_III},
      {"d_tangent", r.d_tangent},
      {"d_I_III", r.d_I_III},
      {"Py", r.Py},
      {"dy", r.dy},
      {"gamma_y", r.gamma_y},
      {"K", r.K},
      {"du", r.du},
      {"gamma_u", r.gamma_u},
      {"area", r.area},
      {"Pu", r.Pu},
      {"dv", r.dv},
      {"gamma_v", r.gamma_v},
      {"mu", r.mu},
      {"Ds", r.Ds},
      {"P_specific", r.P_specific},
      {"P_1_150", r.P_1_150.value_or(0.0)},
      {"P_1_120", r.P_1_120.value_or(0.0)},
      {"P0_yield", r.P0_yield},
      {"P0_ductility", r.P0_ductility},
      {"P0_max_load", r.P0_max_load},
      {"P0_specific", r.P0_specific},
      {"P0", r.P0},
      {"wall_ratio", r.wall_ratio},
  };
  for (const auto& [name, value] : fields) impl::require_finite_result(name, value);
  return r;
}

/// Same as evaluate_wall on a `curve` (e.g. the output of monotonic_envelope).
[[nodiscard]] inline characteristic_values evaluate_wall(const curve& c,
                                                         const wall_evaluation_options& options) {
  return evaluate_wall(c.displacement, c.load, options);
}

/// Same evaluation from the load vs shear deformation angle curve: angle in rad,
/// displacement = angle * options.height. Results are still reported in m (and rad).
[[nodiscard]] inline characteristic_values evaluate_wall_angle(
    std::span<const double> angle, std::span<const double> load,
    const wall_evaluation_options& options) {
  detail::wall_evaluation_impl::validate_options(options);
  std::vector<double> displacement(angle.size());
  for (std::size_t i = 0; i < angle.size(); ++i) {
    if (!std::isfinite(angle[i])) {
      detail::wall_evaluation_impl::fail_argument("angle[" + std::to_string(i) +
                                                  "] = " + detail::show(angle[i]) +
                                                  ": expected a finite value (rad)");
    }
    displacement[i] = angle[i] * options.height;
  }
  return evaluate_wall(displacement, load, options);
}

}  // namespace edem
