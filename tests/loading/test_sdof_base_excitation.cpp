// SPDX-License-Identifier: MIT
// Base excitation of a single-degree-of-freedom EDEM model (model::set_ground_acceleration,
// relative coordinates) and the Nigam-Jennings recurrence (analysis/response_spectrum.hpp),
// each against an independent reference:
//  - Nigam-Jennings vs the closed-form step and ramp responses (exact for piecewise linear
//    input: round-off agreement) and the closed-form sine transient;
//  - the model (one particle on one linear axial spring to a fixed particle, particle
//    viscous damping h: C = 2 h sqrt(m k), so the damping ratio is h) vs the closed-form sine
//    response (transient peak and steady-state amplitude), within 1 %;
//  - the model vs Nigam-Jennings under synthetic records (filtered noise, Ricker), within 1 %
//    in peak displacement; the measured errors are far smaller.
#include <edem/analysis/response_spectrum.hpp>
#include <edem/damping/particle_viscous.hpp>
#include <edem/integrators/central_difference.hpp>
#include <edem/kinematics/axial.hpp>
#include <edem/laws/linear.hpp>
#include <edem/loading/ground_motion.hpp>
#include <edem/loading/synthetic.hpp>
#include <edem/model/model.hpp>

#include "sdof_reference.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace {

namespace ld = edem::loading;
using edem_sdof::pi;
using axial_spring = edem::spring<edem::axial, edem::linear>;
using sdof_model =
    edem::model<double, 2, edem::particle_viscous, edem::central_difference, axial_spring>;

struct model_run {
  std::vector<double> t, u;
  double peak = 0;
};

/// The SDOF model of period T and damping h under a_g(t) along x, for `steps` steps of dt.
model_run run_model(double T, double h, double dt, std::uint64_t steps,
                    std::function<double(double)> ag) {
  const double m = 3.0, w = 2 * pi / T, k = m * w * w, L = 1.0;
  sdof_model model(dt, {h});
  model.add_particle({0.0, 0.0}, 1.0);
  const auto i = model.add_particle({L, 0.0}, m);
  model.add<axial_spring>({0, i}, {k});
  model.fix(0);
  model.fix(i, 1);
  model.set_ground_acceleration([ag](double t) { return edem::vec<double, 2>(ag(t), 0.0); });
  model_run r;
  r.t.push_back(0);
  r.u.push_back(0);
  for (std::uint64_t n = 0; n < steps; ++n) {
    model.step();
    const double u = model.particles().x[2] - L;
    r.t.push_back(model.time());
    r.u.push_back(u);
    r.peak = std::max(r.peak, std::abs(u));
  }
  CHECK(model.particles().damping[1] == doctest::Approx(2 * h * std::sqrt(m * k)));
  return r;
}

}  // namespace

TEST_CASE("Nigam-Jennings is exact for step and ramp ground acceleration") {
  for (const double z : {0.0, 0.05, 0.3}) {
    const double T = 0.7, w = 2 * pi / T, dt = 0.013;
    std::vector<double> a_step(400, 1.7), a_ramp(400);
    for (std::size_t k = 0; k < a_ramp.size(); ++k) a_ramp[k] = 2.5 * static_cast<double>(k) * dt;
    const auto rs = edem::nigam_jennings(ld::uniform_record("step", dt, a_step), T, z);
    const auto rr = edem::nigam_jennings(ld::uniform_record("ramp", dt, a_ramp), T, z);
    double es = 0, er = 0, ur = 0;
    for (std::size_t k = 0; k < rs.time.size(); ++k) {
      es = std::max(es, std::abs(rs.displacement[k] - edem_sdof::step(w, z, 1.7, rs.time[k])));
      er = std::max(er, std::abs(rr.displacement[k] - edem_sdof::ramp(w, z, 2.5, rr.time[k])));
      ur = std::max(ur, std::abs(edem_sdof::ramp(w, z, 2.5, rr.time[k])));
    }
    CAPTURE(z);
    CHECK(es < 1e-12 * 1.7 / (w * w));
    CHECK(er < 1e-12 * ur);
  }
}

TEST_CASE("Nigam-Jennings matches the closed-form sine transient") {
  const double T = 0.5, w = 2 * pi / T;
  for (const double r : {0.6, 1.0, 1.7}) {
    for (const double z : {0.02, 0.05}) {
      const double W = r * w, Tin = 2 * pi / W, dt = Tin / 400, A = 2.0;
      const auto g = ld::sine(A, Tin, 30 * Tin, dt);
      const auto res = edem::nigam_jennings(g, T, z);
      double err = 0, peak = 0;
      for (std::size_t k = 0; k < res.time.size(); ++k) {
        const double ref = edem_sdof::sine(w, z, A, W, res.time[k]);
        err = std::max(err, std::abs(res.displacement[k] - ref));
        peak = std::max(peak, std::abs(ref));
      }
      CAPTURE(r);
      CAPTURE(z);
      // the record is the sine's linear interpolation: error ~ (W dt)^2 / 8 relative
      CHECK(err < 1e-4 * peak);
      CHECK(res.peak_displacement == doctest::Approx(peak).epsilon(1e-4));
    }
  }
}

TEST_CASE("SDOF model under base sine matches the closed-form steady state and transient") {
  const double T = 1.0, w = 2 * pi / T, h = 0.05, A = 1.5;
  for (const double r : {0.8, 1.0, 1.25}) {
    const double W = r * w;
    const double dt = T / 400, t_end = 40.0;
    const auto steps = static_cast<std::uint64_t>(std::llround(t_end / dt));
    const auto run = run_model(T, h, dt, steps, [A, W](double t) { return A * std::sin(W * t); });
    // steady state: the last 3 s (transient e^{-h w t} < 1e-4 of its start by then)
    double late = 0;
    for (std::size_t k = 0; k < run.t.size(); ++k)
      if (run.t[k] > t_end - 3.0) late = std::max(late, std::abs(run.u[k]));
    const double ss = edem_sdof::sine_steady_amplitude(w, h, A, W);
    // transient peak from the closed form on a fine grid
    double peak = 0;
    for (double t = 0; t <= t_end; t += 1e-4)
      peak = std::max(peak, std::abs(edem_sdof::sine(w, h, A, W, t)));
    CAPTURE(r);
    CAPTURE(late / ss - 1);
    CAPTURE(run.peak / peak - 1);
    CHECK(late == doctest::Approx(ss).epsilon(0.01));
    CHECK(run.peak == doctest::Approx(peak).epsilon(0.01));
    CHECK(std::abs(late / ss - 1) < 2e-3);  // what it actually achieves at T / dt = 400
  }
}

TEST_CASE("SDOF model under synthetic records matches Nigam-Jennings") {
  const auto noise = ld::filtered_noise(3.0, 12.0, 0.01, 2026);
  const auto wavelet = ld::ricker(4.0, 1.5, 6.0, 0.005);
  for (const auto* rec : {&noise, &wavelet}) {
    for (const double T : {0.3, 1.0}) {
      const double h = 0.05, dt = 0.001;
      const ld::interpolated_record ag(*rec);
      const auto steps = static_cast<std::uint64_t>(std::llround(ld::duration(*rec) / dt));
      const auto run = run_model(T, h, dt, steps, [&ag](double t) { return ag(t); });
      const auto nj = edem::nigam_jennings(*rec, T, h);
      // history at the record's samples (every 10 or 5 model steps)
      const auto every = static_cast<std::size_t>(std::llround((rec->time[1] - rec->time[0]) / dt));
      double diff = 0;
      for (std::size_t k = 0; k < nj.time.size() && k * every < run.u.size(); ++k)
        diff = std::max(diff, std::abs(run.u[k * every] - nj.displacement[k]));
      CAPTURE(rec->name);
      CAPTURE(T);
      CAPTURE(run.peak / nj.peak_displacement - 1);
      CHECK(run.peak == doctest::Approx(nj.peak_displacement).epsilon(0.01));
      CHECK(diff < 0.01 * nj.peak_displacement);
      CHECK(std::abs(run.peak / nj.peak_displacement - 1) < 1e-3);
    }
  }
}

TEST_CASE("SDOF model with prescribed base displacement agrees with the relative formulation") {
  // Absolute coordinates: the support follows the (doubly integrated) ground displacement,
  // no ground acceleration. Undamped, so that the two formulations are the same problem
  // (particle damping acts on absolute velocity there); the relative drift x - x0 - u_g
  // must match Nigam-Jennings with zeta = 0.
  const auto rec = ld::ricker(4.0, 1.5, 3.0, 0.005);
  const auto kin = ld::ground_displacement(rec);
  const ld::interpolated_record ug(ld::ground_motion{"u_g", kin.time, kin.displacement});
  const double T = 0.5, m = 3.0, w = 2 * pi / T, k = m * w * w, L = 1.0, dt = 0.0005;
  sdof_model model(dt, {0.0});
  model.add_particle({0.0, 0.0}, 1.0);
  const auto i = model.add_particle({L, 0.0}, m);
  model.add<axial_spring>({0, i}, {k});
  model.prescribe(0, 0, [&ug](double t) { return ug(t); });
  model.fix(0, 1);
  model.fix(i, 1);
  const auto steps = static_cast<std::uint64_t>(std::llround(ld::duration(rec) / dt));
  double peak = 0;
  for (std::uint64_t n = 0; n < steps; ++n) {
    model.step();
    peak = std::max(peak, std::abs(model.particles().x[2] - L - ug(model.time())));
  }
  const auto nj = edem::nigam_jennings(rec, T, 0.0);
  CAPTURE(peak / nj.peak_displacement - 1);
  CHECK(peak == doctest::Approx(nj.peak_displacement).epsilon(0.01));
}
