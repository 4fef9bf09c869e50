// SPDX-License-Identifier: MIT
#pragma once
/// Lognormal collapse fragility curves fitted by maximum likelihood:
///
///     P(collapse | IM = x) = Phi( ln(x / median) / dispersion ),
///
/// Phi the standard normal CDF, median theta > 0 and dispersion beta > 0 (the standard
/// deviation of ln IM at collapse).
///
/// Two kinds of data, two likelihoods:
///
/// - **Collapse capacities of an IDA** (`fit_capacities`). Each record scaled up until it
///   collapses has a collapse capacity: the intensity at which it first collapses. Runs at
///   discrete intensities only bracket it, in the interval (lower, upper] between the highest
///   intensity that did not collapse and the lowest that did (`capacity_of`); a record that
///   never collapsed is right-censored (upper = infinity), one that collapsed at the lowest
///   intensity run is left-censored (lower = 0). With the capacities lognormal,
///   L = prod_i [Phi(u(upper_i)) - Phi(u(lower_i))], u(x) = ln(x / theta) / beta: the
///   interval-censored maximum-likelihood estimate. As the brackets narrow it tends to the
///   fit of exact capacities, theta = exp(mean ln c_i), beta^2 = mean (ln c_i - ln theta)^2.
/// - **Independent trials** (`fit_trials`): every run a Bernoulli trial at its own
///   intensity, L = prod_i Phi(u_i)^(y_i) (1 - Phi(u_i))^(1 - y_i) (Baker 2015, "Efficient
///   analytical fragility function fitting using dynamic structural analysis data",
///   Earthquake Spectra 31(1), for multiple-stripe data; here with any intensity per run).
///
/// Both log-likelihoods are concave in (-ln theta / beta, 1 / beta) (the normal density is
/// log-concave, so is its integral over an interval whose ends are linear in the
/// parameters): there is one maximum, and the Nelder-Mead search below over
/// (ln theta, ln beta) finds it (to about 1e-9 relative). When the data separate perfectly
/// (every non-collapse below every collapse, or brackets of all records sharing a point) the
/// likelihood grows as beta -> 0: the fit then returns the lower bound beta = 1e-3 and says
/// so (`dispersion_at_bound`). Data that do
/// not determine a curve (no collapse, or nothing but collapses) are refused with
/// std::domain_error.

#include "../detail/require.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace edem {

/// A fitted lognormal fragility curve.
struct lognormal_fragility {
  double median = 0;                 ///< theta, in the intensity's unit
  double dispersion = 0;             ///< beta, - (standard deviation of ln IM at collapse)
  double log_likelihood = 0;         ///< at the estimate
  bool dispersion_at_bound = false;  ///< beta stopped at its bound (perfectly separated data)
  int iterations = 0;                ///< of the search
  [[nodiscard]] double probability(double im) const;
};

/// One run: its intensity (> 0) and whether the structure collapsed.
struct collapse_trial {
  double im = 0;
  bool collapsed = false;
};

/// A record's collapse capacity: in (lower, upper]; lower 0 = below the lowest run,
/// upper = infinity = never collapsed.
struct capacity_interval {
  double lower = 0;
  double upper = std::numeric_limits<double>::infinity();
};

namespace detail::fragility_impl {

inline constexpr double min_dispersion = 1e-3;
inline constexpr double max_dispersion = 10.0;

/// ln Phi(u), accurate in the far lower tail (asymptotic series below u = -37, where erfc
/// underflows).
inline double log_phi(double u) {
  if (u == -std::numeric_limits<double>::infinity())
    return -std::numeric_limits<double>::infinity();
  if (u >= -37.0) return std::log(0.5 * std::erfc(-u / std::numbers::sqrt2));
  const double u2 = u * u;
  return -0.5 * u2 - std::log(-u) - 0.5 * std::log(2 * std::numbers::pi) +
         std::log1p(-1 / u2 + 3 / (u2 * u2));
}

/// ln(Phi(b) - Phi(a)) for a < b (either may be infinite), without cancellation in the tails.
inline double log_phi_interval(double a, double b) {
  if (a > 0) {  // upper tail: Phi(b) - Phi(a) = Phi(-a) - Phi(-b)
    const double hi = log_phi(-a), lo = log_phi(-b);
    return hi + std::log1p(-std::exp(lo - hi));
  }
  if (b < 0) {
    const double hi = log_phi(b), lo = log_phi(a);
    return hi + std::log1p(-std::exp(lo - hi));
  }
  // a <= 0 <= b: the probability is at least that of [a, b] around 0, no tail cancellation
  const double p =
      1 - 0.5 * std::erfc(b / std::numbers::sqrt2) - 0.5 * std::erfc(-a / std::numbers::sqrt2);
  return std::log(p);
}

/// Minimises f over (x0, x1) from `start` by Nelder-Mead (reflection 1, expansion 2,
/// contraction 1/2, shrink 1/2) until the simplex spans less than 1e-11 in each coordinate
/// and 1e-14 in f (relative), or 20000 iterations.
template <class F>
std::array<double, 2> nelder_mead(const F& f, std::array<double, 2> start,
                                  std::array<double, 2> step, int& iterations) {
  using P = std::array<double, 2>;
  std::array<P, 3> x{start, P{start[0] + step[0], start[1]}, P{start[0], start[1] + step[1]}};
  std::array<double, 3> fx{f(x[0]), f(x[1]), f(x[2])};
  const auto lerp = [](const P& a, const P& b, double t) {
    return P{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
  };
  for (iterations = 0; iterations < 20000; ++iterations) {
    std::array<int, 3> o{0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int i, int j) {
      return fx[static_cast<std::size_t>(i)] < fx[static_cast<std::size_t>(j)];
    });
    const auto b = static_cast<std::size_t>(o[0]), m = static_cast<std::size_t>(o[1]),
               w = static_cast<std::size_t>(o[2]);
    const double span0 =
        std::max({x[0][0], x[1][0], x[2][0]}) - std::min({x[0][0], x[1][0], x[2][0]});
    const double span1 =
        std::max({x[0][1], x[1][1], x[2][1]}) - std::min({x[0][1], x[1][1], x[2][1]});
    if (span0 < 1e-11 && span1 < 1e-11 && std::isfinite(fx[w]) &&
        fx[w] - fx[b] <= 1e-14 * (1 + std::abs(fx[b])))
      break;
    const P c = lerp(x[b], x[m], 0.5);  // centroid of the best two
    const P r = lerp(x[w], c, 2.0);
    const double fr = f(r);
    if (fr < fx[b]) {
      const P e = lerp(x[w], c, 3.0);
      const double fe = f(e);
      if (fe < fr) {
        x[w] = e;
        fx[w] = fe;
      } else {
        x[w] = r;
        fx[w] = fr;
      }
    } else if (fr < fx[m]) {
      x[w] = r;
      fx[w] = fr;
    } else {
      const bool outside = fr < fx[w];
      const P k = outside ? lerp(x[w], c, 1.5) : lerp(x[w], c, 0.5);
      const double fk = f(k);
      if (fk < (outside ? fr : fx[w])) {
        x[w] = k;
        fx[w] = fk;
      } else {  // shrink towards the best
        for (const std::size_t j : {m, w}) {
          x[j] = lerp(x[b], x[j], 0.5);
          fx[j] = f(x[j]);
        }
      }
    }
  }
  std::size_t best = 0;
  for (std::size_t j = 1; j < 3; ++j)
    if (fx[j] < fx[best]) best = j;
  return x[best];
}

/// Maximises loglik(mu, beta) over mu = ln theta in [mu_lo, mu_hi] and beta in
/// [min_dispersion, max_dispersion].
template <class L>
lognormal_fragility maximise(const L& loglik, double mu0, double beta0, double mu_lo,
                             double mu_hi) {
  const double t_lo = std::log(min_dispersion), t_hi = std::log(max_dispersion);
  const auto f = [&](const std::array<double, 2>& p) {
    const double mu = std::clamp(p[0], mu_lo, mu_hi), t = std::clamp(p[1], t_lo, t_hi);
    // outside the box: the boundary value plus a penalty, so the search comes back
    const double pen = std::abs(p[0] - mu) + std::abs(p[1] - t);
    const double l = loglik(mu, std::exp(t));
    return std::isnan(l) ? std::numeric_limits<double>::infinity() : -l + 1e3 * pen;
  };
  lognormal_fragility r;
  const auto p =
      nelder_mead(f, {mu0, std::log(std::clamp(beta0, 0.05, 2.0))}, {0.3, 0.3}, r.iterations);
  const double mu = std::clamp(p[0], mu_lo, mu_hi), t = std::clamp(p[1], t_lo, t_hi);
  r.median = std::exp(mu);
  r.dispersion = std::exp(t);
  r.log_likelihood = loglik(mu, r.dispersion);
  r.dispersion_at_bound = t <= t_lo + 1e-6;
  // Perfectly separated data: the likelihood rises towards beta -> 0 but reaches its
  // supremum to double precision already at a finite beta, where the search may stop. No
  // beta is then better supported than the bound.
  if (const double lb = loglik(mu, min_dispersion);
      lb >= r.log_likelihood - 1e-12 * (1 + std::abs(r.log_likelihood))) {
    r.dispersion = min_dispersion;
    r.log_likelihood = lb;
    r.dispersion_at_bound = true;
  }
  return r;
}

}  // namespace detail::fragility_impl

inline double lognormal_fragility::probability(double im) const {
  if (!(im > 0)) return 0.0;
  return 0.5 * std::erfc(-std::log(im / median) / (dispersion * std::numbers::sqrt2));
}

/// The collapse capacity of one record from its runs (any order): upper = the lowest
/// intensity that collapsed, lower = the highest below it that did not (later non-collapses
/// above a collapse, "resurrections", are ignored: the capacity is the first collapse).
/// Throws std::invalid_argument on an empty list or an intensity that is not finite > 0.
[[nodiscard]] inline capacity_interval capacity_of(std::span<const collapse_trial> runs) {
  detail::require(!runs.empty(), "collapse capacity run count", runs.size(), ">= 1");
  capacity_interval c;
  for (const auto& r : runs) {
    detail::require_positive("collapse capacity run intensity", r.im);
    if (r.collapsed) c.upper = std::min(c.upper, r.im);
  }
  for (const auto& r : runs)
    if (!r.collapsed && r.im < c.upper) c.lower = std::max(c.lower, r.im);
  return c;
}

/// Maximum-likelihood lognormal fit to interval-censored collapse capacities (see the file
/// comment). Needs at least one record that collapsed and one bracketed from below (lower
/// > 0), else std::domain_error.
[[nodiscard]] inline lognormal_fragility fit_capacities(std::span<const capacity_interval> c) {
  namespace fi = detail::fragility_impl;
  detail::require(!c.empty(), "fragility fit record count", c.size(), ">= 1");
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  double sum = 0;
  std::size_t n = 0, collapsed = 0, bounded_below = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::string w = "collapse capacity interval " + std::to_string(k);
    detail::require(std::isfinite(c[k].lower) && c[k].lower >= 0, w + " lower", c[k].lower,
                    "a finite value >= 0");
    detail::require(c[k].upper > c[k].lower && !std::isnan(c[k].upper), w + " upper", c[k].upper,
                    "> lower (" + detail::show(c[k].lower) + "), or infinity");
    for (const double x : {c[k].lower, c[k].upper})
      if (x > 0 && std::isfinite(x)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    if (std::isfinite(c[k].upper)) ++collapsed;
    if (c[k].lower > 0) ++bounded_below;
    // a representative point per record for the start: the geometric middle of the bracket
    const double mid = c[k].lower > 0 && std::isfinite(c[k].upper)
                           ? std::sqrt(c[k].lower * c[k].upper)
                       : c[k].lower > 0 ? c[k].lower
                                        : c[k].upper;
    sum += std::log(mid);
    ++n;
  }
  if (collapsed == 0)
    throw std::domain_error(
        "fragility fit: no record collapsed, the median is not determined (scale higher)");
  if (bounded_below == 0)
    throw std::domain_error(
        "fragility fit: every record collapsed at its lowest intensity, the median is not "
        "determined (scale lower)");
  const auto loglik = [&](double mu, double beta) {
    double l = 0;
    for (const auto& ci : c) {
      const double a = ci.lower > 0 ? (std::log(ci.lower) - mu) / beta
                                    : -std::numeric_limits<double>::infinity();
      const double b = std::isfinite(ci.upper) ? (std::log(ci.upper) - mu) / beta
                                               : std::numeric_limits<double>::infinity();
      l += fi::log_phi_interval(a, b);
    }
    return l;
  };
  const double mu0 = sum / static_cast<double>(n);
  return fi::maximise(loglik, mu0, 0.4, std::log(lo) - 10, std::log(hi) + 10);
}

/// Maximum-likelihood lognormal fit with every run an independent Bernoulli trial (see the
/// file comment). Needs at least one collapse and one non-collapse, else std::domain_error.
[[nodiscard]] inline lognormal_fragility fit_trials(std::span<const collapse_trial> t) {
  namespace fi = detail::fragility_impl;
  detail::require(!t.empty(), "fragility fit run count", t.size(), ">= 1");
  double lo = std::numeric_limits<double>::infinity(), hi = 0, sum = 0;
  std::size_t yes = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    detail::require_positive("fragility fit run " + std::to_string(k) + " intensity", t[k].im);
    lo = std::min(lo, t[k].im);
    hi = std::max(hi, t[k].im);
    sum += std::log(t[k].im);
    yes += t[k].collapsed ? 1 : 0;
  }
  if (yes == 0)
    throw std::domain_error("fragility fit: no run collapsed, the median is not determined");
  if (yes == t.size())
    throw std::domain_error("fragility fit: every run collapsed, the median is not determined");
  const auto loglik = [&](double mu, double beta) {
    double l = 0;
    for (const auto& r : t) {
      const double u = (std::log(r.im) - mu) / beta;
      l += fi::log_phi(r.collapsed ? u : -u);
    }
    return l;
  };
  return fi::maximise(loglik, sum / static_cast<double>(t.size()), 0.4, std::log(lo) - 10,
                      std::log(hi) + 10);
}

}  // namespace edem
