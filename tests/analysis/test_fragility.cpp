// SPDX-License-Identifier: MIT
// Lognormal fragility fits against maximum-likelihood estimates found independently: a
// saturated two-stripe case solved by hand, brute-force grid searches of the likelihood
// written out here, and the closed-form fit of exact capacities.
#include <doctest/doctest.h>

#include "../support/expect_error.hpp"

#include <edem/analysis/fragility.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

double phi(double u) { return 0.5 * std::erfc(-u / std::sqrt(2.0)); }

struct grid_best {
  double mu = 0, beta = 0, loglik = -std::numeric_limits<double>::infinity();
};

/// Brute force: the best of a 201 x 201 grid over (mu, beta), zoomed 8 times around the best
/// point (each time to 4 grid spacings either side): the grid spacing ends below 1e-7.
grid_best grid_search(const std::function<double(double, double)>& loglik, double mu_lo,
                      double mu_hi, double beta_lo, double beta_hi) {
  grid_best b;
  for (int zoom = 0; zoom < 8; ++zoom) {
    const double dm = (mu_hi - mu_lo) / 200, db = (beta_hi - beta_lo) / 200;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j) {
        const double mu = mu_lo + i * dm, beta = beta_lo + j * db;
        const double l = loglik(mu, beta);
        if (l > b.loglik) b = {mu, beta, l};
      }
    mu_lo = b.mu - 4 * dm;
    mu_hi = b.mu + 4 * dm;
    beta_lo = std::max(1e-6, b.beta - 4 * db);
    beta_hi = b.beta + 4 * db;
  }
  return b;
}

}  // namespace

TEST_CASE("fragility: two stripes, saturated model, solved by hand") {
  // 1 of 4 collapses at IM 0.5, 3 of 4 at IM 1.0. With two parameters and two stripes the
  // MLE reproduces both fractions: Phi((ln 0.5 - mu) / beta) = 1/4 and
  // Phi((ln 1 - mu) / beta) = 3/4, so (z = Phi^-1(3/4) = 0.6744897501960817)
  // beta = ln 2 / (2 z) = 0.513832... and median = sqrt(0.5 * 1.0) by symmetry.
  std::vector<edem::collapse_trial> t;
  for (int k = 0; k < 4; ++k) t.push_back({0.5, k == 0});
  for (int k = 0; k < 4; ++k) t.push_back({1.0, k != 3});
  const auto f = edem::fit_trials(t);
  const double z = 0.6744897501960817;
  CHECK(f.median == doctest::Approx(std::sqrt(0.5)).epsilon(1e-7));
  CHECK(f.dispersion == doctest::Approx(std::log(2.0) / (2 * z)).epsilon(1e-7));
  CHECK_FALSE(f.dispersion_at_bound);
  CHECK(f.probability(0.5) == doctest::Approx(0.25).epsilon(1e-6));
  CHECK(f.probability(1.0) == doctest::Approx(0.75).epsilon(1e-6));
  CHECK(f.log_likelihood ==
        doctest::Approx(2 * (std::log(0.25) + 3 * std::log(0.75))).epsilon(1e-10));
}

TEST_CASE("fragility: runs as Bernoulli trials, against a brute-force grid search") {
  const std::vector<edem::collapse_trial> t{
      {0.2, false}, {0.3, false}, {0.4, false}, {0.5, true}, {0.6, false},  {0.7, true},
      {0.8, false}, {0.9, true},  {1.0, true},  {1.2, true}, {0.45, false}, {0.65, true}};
  const auto loglik = [&](double mu, double beta) {
    double l = 0;
    for (const auto& r : t) {
      const double p = phi((std::log(r.im) - mu) / beta);
      l += std::log(r.collapsed ? p : 1 - p);
    }
    return l;
  };
  const auto best = grid_search(loglik, std::log(0.1), std::log(2.0), 0.01, 2.0);
  const auto f = edem::fit_trials(t);
  CAPTURE(best.mu);
  CAPTURE(best.beta);
  CHECK(std::log(f.median) == doctest::Approx(best.mu).epsilon(1e-5));
  CHECK(f.dispersion == doctest::Approx(best.beta).epsilon(1e-5));
  CHECK(f.log_likelihood >= best.loglik - 1e-9);
  CHECK(f.log_likelihood ==
        doctest::Approx(loglik(std::log(f.median), f.dispersion)).epsilon(1e-12));
}

TEST_CASE("fragility: interval-censored capacities, against a brute-force grid search") {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<edem::capacity_interval> c{{0.4, 0.6}, {0.5, 0.8}, {0.6, 0.9}, {0.3, 0.5},
                                               {0.8, 1.2}, {0.7, inf}, {0.0, 0.4}, {1.0, 1.5}};
  const auto loglik = [&](double mu, double beta) {
    double l = 0;
    for (const auto& ci : c) {
      const double hi = std::isinf(ci.upper) ? 1.0 : phi((std::log(ci.upper) - mu) / beta);
      const double lo = ci.lower == 0 ? 0.0 : phi((std::log(ci.lower) - mu) / beta);
      l += std::log(hi - lo);
    }
    return l;
  };
  const auto best = grid_search(loglik, std::log(0.1), std::log(3.0), 0.01, 2.0);
  const auto f = edem::fit_capacities(c);
  CAPTURE(best.mu);
  CAPTURE(best.beta);
  CHECK(std::log(f.median) == doctest::Approx(best.mu).epsilon(1e-5));
  CHECK(f.dispersion == doctest::Approx(best.beta).epsilon(1e-5));
  CHECK(f.log_likelihood >= best.loglik - 1e-9);
}

TEST_CASE("fragility: narrow brackets tend to the closed-form fit of exact capacities") {
  // exact capacities c_i: median = exp(mean ln c), dispersion^2 = mean (ln c - ln median)^2
  const std::vector<double> caps{0.62, 0.81, 1.05, 0.77, 1.31, 0.94, 0.58};
  double m = 0;
  for (const double x : caps) m += std::log(x);
  m /= static_cast<double>(caps.size());
  double v = 0;
  for (const double x : caps) v += (std::log(x) - m) * (std::log(x) - m);
  v /= static_cast<double>(caps.size());
  std::vector<edem::capacity_interval> c;
  for (const double x : caps) c.push_back({x * (1 - 1e-6), x});
  const auto f = edem::fit_capacities(c);
  CHECK(std::log(f.median) == doctest::Approx(m).epsilon(1e-5));
  CHECK(f.dispersion == doctest::Approx(std::sqrt(v)).epsilon(1e-5));
}

TEST_CASE("fragility: capacity of a record from its runs, first collapse") {
  using T = edem::collapse_trial;
  const auto c = edem::capacity_of(
      std::vector<T>{{0.2, false}, {0.6, true}, {0.4, false}, {0.8, false}, {1.0, true}});
  CHECK(c.lower == 0.4);  // 0.8 standing above the collapse at 0.6 is a resurrection: ignored
  CHECK(c.upper == 0.6);
  const auto none = edem::capacity_of(std::vector<T>{{0.2, false}, {0.5, false}});
  CHECK(none.lower == 0.5);
  CHECK(std::isinf(none.upper));
  const auto first = edem::capacity_of(std::vector<T>{{0.3, true}, {0.6, true}});
  CHECK(first.lower == 0);
  CHECK(first.upper == 0.3);
  edem_test::expect_error<std::invalid_argument>(
      [] {
        (void)edem::capacity_of(std::vector<T>{{0.0, true}});
      },
      {"intensity"});
}

TEST_CASE("fragility: data that determine no curve are refused, separated data hit the bound") {
  using T = edem::collapse_trial;
  edem_test::expect_error<std::domain_error>(
      [] {
        (void)edem::fit_trials(std::vector<T>{{0.5, false}, {1.0, false}});
      },
      {"no run collapsed"});
  edem_test::expect_error<std::domain_error>(
      [] {
        (void)edem::fit_trials(std::vector<T>{{0.5, true}, {1.0, true}});
      },
      {"every run collapsed"});
  const double inf = std::numeric_limits<double>::infinity();
  edem_test::expect_error<std::domain_error>(
      [&] {
        (void)edem::fit_capacities(std::vector<edem::capacity_interval>{{0.5, inf}, {0.7, inf}});
      },
      {"no record collapsed"});
  edem_test::expect_error<std::domain_error>(
      [] {
        (void)edem::fit_capacities(std::vector<edem::capacity_interval>{{0, 0.5}, {0, 0.7}});
      },
      {"lowest intensity"});
  edem_test::expect_error<std::invalid_argument>(
      [] {
        (void)edem::fit_capacities(std::vector<edem::capacity_interval>{{0.5, 0.5}});
      },
      {"upper"});

  // every non-collapse below every collapse: no finite dispersion is best
  const auto sep =
      edem::fit_trials(std::vector<T>{{0.2, false}, {0.4, false}, {0.6, true}, {0.9, true}});
  CHECK(sep.dispersion_at_bound);
  CHECK(sep.dispersion == doctest::Approx(1e-3));
  CHECK(sep.median > 0.4);
  CHECK(sep.median < 0.6);
  // brackets sharing a point: the same
  const auto shared =
      edem::fit_capacities(std::vector<edem::capacity_interval>{{0.6, 1.2}, {1.0, 2.4}});
  CHECK(shared.dispersion_at_bound);
  CHECK(shared.median > 1.0);
  CHECK(shared.median <= 1.2);
}
