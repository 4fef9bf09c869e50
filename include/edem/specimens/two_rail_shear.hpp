// SPDX-License-Identifier: MIT
#pragma once
/// Two-rail shear test of a plywood panel (docs/method.md sections 5 and 6.2): the calibration
/// of the panel's diagonal springs, Kn = kg G.
///
/// **Set-up.** The shear zone of a two-rail specimen (the strip of panel between the rails:
/// `length` along the rails, `gap` across them; default 600 x 150 mm, 8.9 mm thick). The
/// rails are rigid and clamp the strip's long edges: every particle of the bottom edge is
/// fixed (rail 1), every particle of the top edge moves along the rails by u(t) and is held
/// across them (rail 2 pushed parallel to the rails, the fixture keeping the rails at their
/// distance: the two-rail shear arrangement, as in ASTM D1037 and the two-rail method of
/// ASTM D2719, cited from memory as no standard could be consulted offline; the dimensions
/// are this file's choice, not a standard's: length / gap = 4 keeps the free ends' boundary
/// layers out of the middle third). u(t) ramps to
/// `shear_strain` x gap over `ramp_time`, then holds; the damped dynamics settle.
///
/// **Why the strain is measured in the middle.** Away from its free ends the strip is in
/// pure shear, u_x = gamma y, u_y = 0 (a homogeneous state is an equilibrium of the lattice
/// and fits the rail conditions). Near the free ends the shear stress must fall to zero over
/// a boundary layer about one gap wide, so the nominal stress F / (length t) (F = rail force)
/// is below the stress in the middle: G from F / (length t) and the rail displacement
/// under-estimates G by roughly gap / length (the test's own end effect, reported as
/// `g_nominal`). The measurement therefore uses the middle region, as the test's extensometer
/// does: the central third of the length and the central half of the gap.
/// - gamma_mid = du_x/dy + du_y/dx from a least-squares plane fit of the displacements of the
///   particles in that region (the extensometer / DIC reading);
/// - tau_mid = sum over the springs crossing a horizontal cut of the region of (spring
///   tension x its x direction cosine) / (cut length x t): the shear force carried across the
///   cut, averaged over the cuts between the region's rows (a virtual load cell where the
///   state is homogeneous).
/// G_sim = tau_mid / gamma_mid. For the lattice of build/panel.hpp with square cells and
/// kd = G t (kg = t), pure shear stretches only the diagonals and G_sim = G exactly, up to
/// the end layer's residue in the middle region (exponentially small in length / gap) and
/// the convergence tolerance.
///
/// **Calibration (docs/method.md section 5).** With trial values kd = kg G the simulated G_sim is
/// proportional to kd (linear springs, and only the diagonals work in pure shear): fit
/// G_sim = slope x kg x G by least squares through the origin; kg = 1 / slope reproduces
/// the input G. Compare with the lattice relation kg = t (a^2 + b^2) / (2 a b) (= t for
/// square cells).

#include "../build/panel.hpp"
#include "../damping/particle_viscous.hpp"
#include "../detail/parallel.hpp"
#include "../detail/require.hpp"
#include "../integrators/central_difference.hpp"
#include "../kinematics/axial.hpp"
#include "../laws/linear.hpp"
#include "../model/model.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace edem::specimens {
EDEM_PARALLEL_NAMESPACE_BEGIN  // holds models (detail/parallel.hpp)

    template <class S = double>
    struct two_rail_shear_params {
  S shear_modulus = S(0.5e9);  ///< Pa, G of the panel (the input to recover)
  S thickness = S(0.0089);     ///< m, 8.9 mm plywood
  S length = S(0.6);           ///< m, shear zone along the rails
  S gap = S(0.15);             ///< m, shear zone between the rails
  S cell = S(0.025);           ///< m, lattice cell (largest side)
  S density = S(550);          ///< kg/m^3 (sets the dynamics only)
  S kg = S(0);                 ///< m, kd = kg G; 0: the lattice relation
  S modulus_x = S(0);          ///< Pa, panel C11 (0 with modulus_y 0: isotropic edge rule)
  S modulus_y = S(0);          ///< Pa, panel C22
  S shear_strain = S(0.002);   ///< -, rail displacement / gap at the end of the ramp
  S ramp_time = S(0.01);       ///< s
  S zeta = S(0.7);             ///< -, damping ratio of the first shear mode
  S dt = S(0);                 ///< s, 0: dt_safety x the stable limit
  S dt_safety = S(0.9);        ///< -
  S tolerance = S(1e-7);       ///< -, relative spread of gamma_mid and tau_mid for convergence
  S window = S(0);             ///< s, convergence window; 0: two first-mode periods
  S max_time = S(1);           ///< s
  S record_interval = S(0);    ///< s, history sampling; 0: a twentieth of a first-mode period
};

template <class S = double>
struct two_rail_shear_result {
  S g_sim{};              ///< Pa, tau_mid / gamma_mid
  S g_nominal{};          ///< Pa, (F / (length t)) / gamma_mid: the test's nominal reading
  S g_rail{};             ///< Pa, (F / (length t)) / (u / gap): from the rails alone
  S rel_error{};          ///< -, (g_sim - G) / G
  S gamma_mid{};          ///< -, shear strain in the middle region
  S tau_mid{};            ///< Pa, shear stress in the middle region
  S tau_nominal{};        ///< Pa, F / (length t)
  S rail_force{};         ///< N, force on the moving rail (along it)
  S rail_displacement{};  ///< m
  S kd{};                 ///< N/m, diagonal spring (first cell)
  S kx{};                 ///< N/m, interior horizontal edge spring (first cell)
  S kg{};                 ///< m, kd / G
  S kg_lattice{};         ///< m, t (a^2 + b^2) / (2 a b) of the first cell
  S cell_x{}, cell_y{};   ///< m, cell sides
  int nx = 0, ny = 0;
  bool converged = false;
  std::uint64_t steps = 0;
  S time{};                      ///< s
  S dt{};                        ///< s
  S damping_h{};                 ///< -
  S omega1{};                    ///< rad/s
  std::vector<S> history_time;   ///< s
  std::vector<S> history_u;      ///< m, rail displacement
  std::vector<S> history_force;  ///< N, rail force
  std::vector<S> history_gamma;  ///< -, gamma_mid
  std::vector<S> history_tau;    ///< Pa, tau_mid
};

template <class S = double>
class two_rail_shear {
 public:
  using normal = spring<axial, linear>;
  using model_type = edem::model<S, 2, particle_viscous, central_difference, normal>;

  explicit two_rail_shear(const two_rail_shear_params<S>& p)
      : m_params(p), m_model(S(1e-12), {S(1)}) {
    using detail::require;
    using detail::require_positive;
    require_positive("two-rail shear length [m]", p.length);
    require_positive("two-rail shear gap [m]", p.gap);
    require_positive("two-rail shear strain", p.shear_strain);
    require(detail::is_finite(p.ramp_time) && p.ramp_time >= S(0), "two-rail shear ramp time [s]",
            p.ramp_time, ">= 0");
    require_positive("two-rail shear damping ratio zeta", p.zeta);
    require_positive("two-rail shear dt safety factor", p.dt_safety);
    require(p.dt_safety <= S(1), "two-rail shear dt safety factor", p.dt_safety, "<= 1");
    require_positive("two-rail shear tolerance", p.tolerance);
    require_positive("two-rail shear max_time [s]", p.max_time);

    build::panel_spec<S> s;
    s.width = p.length;
    s.height = p.gap;
    s.thickness = p.thickness;
    s.shear_modulus = p.shear_modulus;
    s.density = p.density;
    s.cell = p.cell;
    s.kg = p.kg;
    s.modulus_x = p.modulus_x;
    s.modulus_y = p.modulus_y;
    m_panel = build::add_panel<normal>(m_model, s);
    const int nx = m_panel.nx(), ny = m_panel.ny();
    require(ny >= 2, "two-rail shear cell rows across the gap", ny,
            "at least 2 (a cell no larger than half the gap)");

    const S u_end = p.shear_strain * p.gap;
    const S ramp = p.ramp_time;
    m_u = [u_end, ramp](S t) { return ramp > S(0) && t < ramp ? u_end * t / ramp : u_end; };
    for (int i = 0; i <= nx; ++i) {
      m_model.fix(m_panel.node(i, 0));
      m_model.prescribe(m_panel.node(i, ny), 0, m_u);
      m_model.fix(m_panel.node(i, ny), 1);
    }

    // the middle region: the central third of the length, the central half of the gap
    const S xc = p.length / S(2), half_x = p.length / S(6);
    const S y_lo = p.gap / S(4), y_hi = S(3) * p.gap / S(4);
    const S tol = S(1e-9) * (p.length + p.gap);
    using std::abs;
    for (int i = 0; i < nx; ++i) {
      const S xm =
          (m_panel.xs[static_cast<std::size_t>(i)] + m_panel.xs[static_cast<std::size_t>(i) + 1]) /
          S(2);
      if (abs(xm - xc) <= half_x + tol) m_cut_cells.push_back(i);
    }
    for (int j = 0; j <= ny; ++j) {
      const S y = m_panel.ys[static_cast<std::size_t>(j)];
      if (y >= y_lo - tol && y <= y_hi + tol) m_rows.push_back(j);
    }
    if (m_rows.size() < 2) {  // coarse lattice: the two rows around mid-gap
      m_rows.clear();
      const int j0 = std::clamp(ny / 2 - (ny % 2 == 0 ? 1 : 0), 0, ny - 1);
      m_rows = {j0, j0 + 1};
    }
    for (int j : m_rows)
      for (int i = 0; i <= nx; ++i) {
        const S x = m_panel.xs[static_cast<std::size_t>(i)];
        if (abs(x - xc) <= half_x + tol) m_region.push_back(m_panel.node(i, j));
      }
    require(m_cut_cells.size() >= 1 && m_region.size() >= 3, "two-rail shear cell size [m]", p.cell,
            "a cell small enough for particles in the middle region (a third of the length)");

    // first shear mode of the strip between the rails: omega = pi c_s / gap
    using std::sqrt;
    const S pi = pi_v<S>;
    const auto& c0 = m_panel.cells.front();
    const S g_lattice = S(2) * c0.kd * c0.a * c0.b / ((c0.a * c0.a + c0.b * c0.b) * p.thickness);
    m_omega1 = pi * sqrt(g_lattice / p.density) / p.gap;

    // damping: C is proportional to h (the model's C at h = 1 on a middle particle)
    m_model.evaluate_forces();
    const auto mid = static_cast<std::size_t>(m_panel.node(nx / 2, ny / 2));
    const S c1 = m_model.particles().damping[mid];
    m_model.set_damping({p.zeta * S(2) * m_model.particles().mass[mid] * m_omega1 / c1});
    m_model.set_dt(p.dt > S(0) ? p.dt : p.dt_safety * m_model.stable_dt());
  }

  [[nodiscard]] model_type& sim() { return m_model; }
  [[nodiscard]] const model_type& sim() const { return m_model; }
  [[nodiscard]] const build::panel<S>& sheet() const { return m_panel; }
  [[nodiscard]] const std::vector<index_t>& region() const { return m_region; }

  /// Shear strain in the middle region: plane fit of the particle displacements.
  [[nodiscard]] S gamma_mid() const {
    Eigen::Matrix<S, 3, 3> ata = Eigen::Matrix<S, 3, 3>::Zero();
    Eigen::Matrix<S, 3, 2> atb = Eigen::Matrix<S, 3, 2>::Zero();
    const auto& pt = m_model.particles();
    for (const index_t n : m_region) {
      const auto o = pt.offset(n);
      const Eigen::Matrix<S, 3, 1> row(S(1), pt.x0[o], pt.x0[o + 1]);
      const Eigen::Matrix<S, 1, 2> u(pt.x[o] - pt.x0[o], pt.x[o + 1] - pt.x0[o + 1]);
      ata += row * row.transpose();
      atb += row * u;
    }
    const Eigen::Matrix<S, 3, 2> c = ata.ldlt().solve(atb);
    return c(2, 0) + c(1, 1);  // du_x/dy + du_y/dx
  }

  /// Shear stress in the middle region: force across the horizontal cuts between its rows.
  [[nodiscard]] S tau_mid() const {
    const auto& st = m_model.template springs<normal>();
    const auto& pt = m_model.particles();
    S sum = S(0);
    int cuts = 0;
    for (std::size_t r = 0; r + 1 < m_rows.size(); ++r) {
      const int j = m_rows[r];
      S force = S(0), len = S(0);
      for (const int i : m_cut_cells) {
        const auto& d = m_panel.cell_diagonals[static_cast<std::size_t>(j) *
                                                   static_cast<std::size_t>(m_panel.nx()) +
                                               static_cast<std::size_t>(i)];
        for (const std::size_t s : d) {
          const vec<S, 2> dx =
              pt.position(st.nodes[s][1]) - pt.position(st.nodes[s][0]);  // lower -> upper
          force += st.force[s] * dx[0] / dx.norm();
        }
        len +=
            m_panel.xs[static_cast<std::size_t>(i) + 1] - m_panel.xs[static_cast<std::size_t>(i)];
      }
      sum += force / (len * m_params.thickness);
      ++cuts;
    }
    return sum / static_cast<S>(cuts);
  }

  /// Force on the moving rail along it [N] (the reaction of its prescribed particles).
  [[nodiscard]] S rail_force() const {
    S f = S(0);
    for (int i = 0; i <= m_panel.nx(); ++i)
      f -= m_model.particles().force(m_panel.node(i, m_panel.ny()))[0];
    return f;
  }

  [[nodiscard]] S rail_displacement() const { return m_u(m_model.time()); }

  two_rail_shear_result<S> run() {
    const auto& p = m_params;
    two_rail_shear_result<S> r;
    const S pi = pi_v<S>;
    const S period = S(2) * pi / m_omega1;
    const S window = p.window > S(0) ? p.window : S(2) * period;
    const S rec = p.record_interval > S(0) ? p.record_interval : period / S(20);
    const S dt = m_model.dt();
    const auto every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(rec / dt));
    const auto max_steps = static_cast<std::uint64_t>(p.max_time / dt) + 1;
    const auto window_samples =
        std::max<std::size_t>(2, static_cast<std::size_t>(window / (static_cast<S>(every) * dt)));
    const auto record = [&] {
      r.history_time.push_back(m_model.time());
      r.history_u.push_back(rail_displacement());
      r.history_force.push_back(rail_force());
      r.history_gamma.push_back(gamma_mid());
      r.history_tau.push_back(tau_mid());
    };
    const auto settled = [&](const std::vector<S>& h) {
      const auto first = h.end() - static_cast<std::ptrdiff_t>(window_samples);
      const auto [lo, hi] = std::minmax_element(first, h.end());
      using std::abs;
      return *hi - *lo <= p.tolerance * abs((*lo + *hi) / S(2));
    };
    record();
    while (m_model.step_count() < max_steps) {
      for (std::uint64_t k = 0; k < every; ++k) m_model.step();
      record();
      if (m_model.time() <= p.ramp_time + window || r.history_time.size() < window_samples)
        continue;
      if (settled(r.history_gamma) && settled(r.history_tau)) {
        r.converged = true;
        break;
      }
    }
    const S G = p.shear_modulus;
    r.gamma_mid = r.history_gamma.back();
    r.tau_mid = r.history_tau.back();
    r.rail_force = r.history_force.back();
    r.rail_displacement = r.history_u.back();
    r.tau_nominal = r.rail_force / (p.length * p.thickness);
    r.g_sim = r.tau_mid / r.gamma_mid;
    r.g_nominal = r.tau_nominal / r.gamma_mid;
    r.g_rail = r.tau_nominal / (r.rail_displacement / p.gap);
    r.rel_error = (r.g_sim - G) / G;
    const auto& c0 = m_panel.cells.front();
    r.kd = c0.kd;
    r.kx = c0.kx;
    r.kg = c0.kd / G;
    r.kg_lattice = p.thickness * (c0.a * c0.a + c0.b * c0.b) / (S(2) * c0.a * c0.b);
    r.cell_x = c0.a;
    r.cell_y = c0.b;
    r.nx = m_panel.nx();
    r.ny = m_panel.ny();
    r.steps = m_model.step_count();
    r.time = m_model.time();
    r.dt = dt;
    r.damping_h = m_model.damping().h;
    r.omega1 = m_omega1;
    return r;
  }

 private:
  two_rail_shear_params<S> m_params;
  model_type m_model;
  build::panel<S> m_panel;
  std::function<S(S)> m_u;
  std::vector<int> m_cut_cells;   ///< cell columns of the cut
  std::vector<int> m_rows;        ///< node rows of the middle region (cuts between them)
  std::vector<index_t> m_region;  ///< particles of the middle region
  S m_omega1{};
};

template <class S>
two_rail_shear_result<S> run_two_rail_shear(const two_rail_shear_params<S>& p) {
  two_rail_shear<S> specimen(p);
  return specimen.run();
}

/// One trial of the kg calibration.
template <class S = double>
struct kg_trial {
  S shear_modulus;  ///< Pa, input G
  S kg;             ///< m, kd = kg G used
  S g_sim;          ///< Pa, simulated
  bool converged;
};

template <class S = double>
struct kg_calibration {
  S kg{};          ///< m, fitted: the lattice then reproduces the input G
  S kg_lattice{};  ///< m, t (a^2 + b^2) / (2 a b)
  S slope{};       ///< Pa/(Pa m) = 1/m: least squares G_sim = slope kg G
  std::vector<kg_trial<S>> trials;
};

/// Calibrates kg (docs/method.md section 5): for every G in `moduli` and trial kg = factor x
/// kg_lattice, simulate; fit G_sim = slope x kg x G by least squares through the origin
/// (linear springs: exact proportionality); kg = 1 / slope reproduces G.
template <class S>
kg_calibration<S> calibrate_kg(two_rail_shear_params<S> p, const std::vector<S>& moduli,
                               const std::vector<S>& factors) {
  detail::require(!moduli.empty(), "kg calibration G count", moduli.size(), "at least one");
  detail::require(!factors.empty(), "kg calibration trial count", factors.size(), "at least one");
  kg_calibration<S> c;
  S sxy = S(0), sxx = S(0);
  for (const S G : moduli) {
    p.shear_modulus = G;
    p.kg = S(0);
    const S kg0 = two_rail_shear<S>(p).sheet().cells.front().kd / G;
    c.kg_lattice = kg0;
    for (const S f : factors) {
      p.kg = f * kg0;
      const auto r = run_two_rail_shear(p);
      c.trials.push_back({G, p.kg, r.g_sim, r.converged});
      sxy += p.kg * G * r.g_sim;
      sxx += (p.kg * G) * (p.kg * G);
    }
  }
  c.slope = sxy / sxx;
  c.kg = S(1) / c.slope;
  return c;
}

EDEM_PARALLEL_NAMESPACE_END
}  // namespace edem::specimens
