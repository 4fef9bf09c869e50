// SPDX-License-Identifier: MIT
// The rigid-panel hand model (analysis/rigid_panel.hpp) against a closed form and against
// its own energy balance.
#include <edem/analysis/rigid_panel.hpp>
#include <edem/laws/linear.hpp>
#include <edem/laws/trilinear.hpp>
#include <edem/params/paper.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace {

/// Nails every `spacing` along the perimeter of width x height, members as the shear wall
/// assigns them (corners into the sill and the beam).
std::vector<edem::rigid_panel_nail> perimeter(double width, double height, int nx, int ny) {
  std::vector<edem::rigid_panel_nail> out;
  for (int i = 0; i <= nx; ++i) {
    const double x = width * i / nx;
    out.push_back({x, 0.0, 0});
    out.push_back({x, height, 1});
  }
  for (int j = 1; j < ny; ++j) {
    const double y = height * j / ny;
    out.push_back({0.0, y, 2});
    out.push_back({width, y, 3});
  }
  return out;
}

}  // namespace

TEST_CASE("rigid panel: four corner nails, linear law: V / (gamma H) = k B^2 / (H^2 + B^2)") {
  // By hand: by symmetry v = 0; the sill and beam nails slip horizontally by -(u + phi H/2)
  // and gamma H - u + phi H/2, vertically by -phi (x - B/2), so u = gamma H / 2 and the
  // energy k/2 [H^2 (gamma + phi)^2 + B^2 phi^2] is least at phi = -gamma H^2 / (H^2 + B^2):
  // E = k/2 gamma^2 H^2 B^2 / (H^2 + B^2), V = dE / d(gamma H) = k gamma H B^2 / (H^2 + B^2).
  const double B = 0.9, H = 2.5, k = 1.25e6;
  const std::vector<edem::rigid_panel_nail> nails{{0, 0, 0}, {B, 0, 0}, {0, H, 1}, {B, H, 1}};
  const auto c = edem::rigid_panel_racking<edem::linear>(nails, B, H, {k}, 0.01, 1e-3);
  REQUIRE(c.angle.size() == 11);
  for (std::size_t i = 1; i < c.angle.size(); ++i) {
    CAPTURE(c.angle[i]);
    CHECK(c.load[i] / (c.angle[i] * H) ==
          doctest::Approx(k * B * B / (H * H + B * B)).epsilon(1e-9));
  }
  CHECK(c.failed.empty());
}

TEST_CASE("rigid panel: the load does the work the nails store (trilinear, before fracture)") {
  // V = dE/d(gamma H) for an elastic law: the work sum V d(gamma H) along the path equals the
  // nails' energy at its end, sum E(|s_k|), with |s_k| from the returned slips.
  const double B = 0.9, H = 2.5;
  const auto nails = perimeter(B, H, 6, 17);
  const auto law = edem::paper::cn50<double>();
  const double step = 2e-5;
  const auto c = edem::rigid_panel_racking<edem::trilinear>(nails, B, H, law, 0.03, step);
  REQUIRE(c.failed.empty());
  double work = 0;
  for (std::size_t i = 1; i < c.angle.size(); ++i)
    work += 0.5 * (c.load[i] + c.load[i - 1]) * (c.angle[i] - c.angle[i - 1]) * H;
  double stored = 0;
  const edem::trilinear::state<double> virgin{};
  REQUIRE(c.slip.size() == nails.size());
  for (const double s : c.slip) stored += edem::trilinear::energy(law, virgin, s);
  CHECK(work == doctest::Approx(stored).epsilon(2e-3));
  // and the layout is symmetric: the left and right column nails slip alike
  for (std::size_t k = 0; k < nails.size(); ++k)
    for (std::size_t m = 0; m < nails.size(); ++m)
      if (nails[k].member == 2 && nails[m].member == 3 && std::abs(nails[k].y - nails[m].y) < 1e-12)
        CHECK(c.slip[k] == doctest::Approx(c.slip[m]).epsilon(1e-6));
}

TEST_CASE("rigid panel: nails break at D3 and the load falls") {
  const double B = 0.9, H = 2.5;
  const auto nails = perimeter(B, H, 6, 17);
  const auto c = edem::rigid_panel_racking<edem::trilinear>(nails, B, H,
                                                            edem::paper::cn50<double>(), 0.1, 1e-4);
  REQUIRE_FALSE(c.failed.empty());
  CHECK(c.peak_load > 0);
  CHECK(c.load.back() < 0.5 * c.peak_load);
  for (std::size_t k = 1; k < c.failure_angle.size(); ++k)
    CHECK(c.failure_angle[k] >= c.failure_angle[k - 1]);
  CHECK(c.failure_angle.front() > c.peak_angle);  // the first nail breaks past the peak
}

TEST_CASE("rigid panel: bad input is refused") {
  const std::vector<edem::rigid_panel_nail> nails{{0, 0, 0}, {1, 0, 0}, {0, 1, 1}};
  CHECK_THROWS_AS(edem::rigid_panel_racking<edem::linear>(nails, 0.0, 1.0, {1e6}, 0.01, 1e-3),
                  std::invalid_argument);
  CHECK_THROWS_AS(edem::rigid_panel_racking<edem::linear>(nails, 1.0, 1.0, {1e6}, 0.01, 0.02),
                  std::invalid_argument);
  std::vector<edem::rigid_panel_nail> bad = nails;
  bad[0].member = 7;
  CHECK_THROWS_AS(edem::rigid_panel_racking<edem::linear>(bad, 1.0, 1.0, {1e6}, 0.01, 1e-3),
                  std::invalid_argument);
}
