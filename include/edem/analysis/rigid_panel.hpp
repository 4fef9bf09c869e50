// SPDX-License-Identifier: MIT
#pragma once
/// Rigid-panel model of a nailed shear wall: a quasi-static hand model, independent of the
/// particle model, to compare a simulated wall with (docs/shear_wall.md, "Independent
/// estimates").
///
/// Assumptions (the classic elastic-plastic sheathing model of timber engineering, e.g.
/// Kaellsner & Lam's): the frame is a pin-jointed parallelogram of rigid members with the
/// sill fixed; racked by the angle gamma, the beam translates by (gamma H, 0) and a column
/// point at height y by (gamma y, 0) (small displacements: no vertical motion). The panel is a
/// rigid body with three degrees of freedom, q = (u, v, phi) about its centre c: a panel point
/// r moves by (u - phi (y - c_y), v + phi (x - c_x)). Nail k, on frame member m_k, slips by
///
///     s_k = d_frame(r_k) - d_panel(r_k),    |s_k| the law's deformation, force P(|s_k|)
///
/// and pulls the panel by F_k = P s_k / |s_k| (the frame by -F_k). For every gamma the panel
/// is in equilibrium, sum_k A_k^T F_k = 0 (two forces and the moment about c, with
/// A_k = [1 0 -(y_k - c_y); 0 1 x_k - c_x] = -ds_k/dq), solved by Newton's method from the
/// previous step's q. The load at the top is the virtual work of the nail forces on the frame:
///
///     V = sum_k P_k (s_k,x / |s_k|) w_k,   w_k = 0 (sill), 1 (beam), y_k / H (columns)
///
/// which equals dE/d(gamma H) for an elastic nail law (E the sum of the nails' energies):
/// the panel's equilibrium makes the partial derivative the total one.
///
/// Any law of the Law concept (concepts.hpp) can be used: its evaluate() on copies of the
/// history for the trial states, its tangent by a central difference of the force, and its
/// fracture (e.g. trilinear at D3) removes the nail for the rest of the path. Units: m, N.

#include "../concepts.hpp"
#include "../detail/require.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace edem {

/// One nail of the rigid-panel model.
struct rigid_panel_nail {
  double x = 0, y = 0;  ///< m, nail point (frame centre-lines, sill at y = 0, left column at x = 0)
  /// frame member: 0 sill, 1 beam, 2 left column, 3 right column (build::nail::member of the
  /// shear wall's add_nails order)
  std::size_t member = 0;
};

/// The racking curve of the rigid-panel model.
struct rigid_panel_curve {
  std::vector<double> angle;          ///< rad, gamma
  std::vector<double> load;           ///< N, V
  std::vector<std::size_t> failed;    ///< nail indices in the order they broke
  std::vector<double> failure_angle;  ///< rad, gamma at each failure
  std::vector<double> slip;           ///< m, each nail's slip |s_k| at the end (or at fracture)
  double peak_load = 0;               ///< N
  double peak_angle = 0;              ///< rad
};

/// Racks the frame from gamma = 0 to `max_angle` [rad] in steps of `step` [rad].
template <class Law>
rigid_panel_curve rigid_panel_racking(const std::vector<rigid_panel_nail>& nails, double width,
                                      double height,
                                      const typename Law::template params<double>& law,
                                      double max_angle, double step) {
  static_assert(detail::check_law<Law, double>());
  detail::require_positive("rigid panel width [m]", width);
  detail::require_positive("rigid panel height [m]", height);
  detail::require_positive("rigid panel max angle [rad]", max_angle);
  detail::require(detail::is_finite(step) && step > 0 && step < max_angle,
                  "rigid panel angle step [rad]", step, "a value in (0, max angle)");
  detail::require(nails.size() >= 3, "rigid panel nail count", nails.size(), "at least 3");
  for (const auto& n : nails)
    detail::require(n.member <= 3, "rigid panel nail member", n.member, "0..3");
  Law::validate(law);

  using v3 = Eigen::Vector3d;
  using m3 = Eigen::Matrix3d;
  using state = typename Law::template state<double>;
  const double cx = width / 2, cy = height / 2;
  const std::size_t n = nails.size();
  std::vector<state> hist(n);
  std::vector<bool> alive(n, true);
  const double k0 = Law::initial_stiffness(law);

  const auto frame_disp = [&](const rigid_panel_nail& nl, double gamma) -> Eigen::Vector2d {
    switch (nl.member) {
      case 0:
        return {0.0, 0.0};
      case 1:
        return {gamma * height, 0.0};
      default:
        return {gamma * nl.y, 0.0};
    }
  };
  const auto slip = [&](const rigid_panel_nail& nl, double gamma, const v3& q) {
    const Eigen::Vector2d panel(q[0] - q[2] * (nl.y - cy), q[1] + q[2] * (nl.x - cx));
    return Eigen::Vector2d(frame_disp(nl, gamma) - panel);
  };
  const auto force_at = [&](std::size_t k, double d) {
    state h = hist[k];  // trial: the history is committed only at the converged state
    return Law::evaluate(law, h, d).force;
  };

  rigid_panel_curve out;
  out.slip.assign(n, 0.0);
  out.angle.push_back(0);
  out.load.push_back(0);
  v3 q = v3::Zero();
  const auto steps = static_cast<std::size_t>(std::ceil(max_angle / step - 1e-9));
  for (std::size_t i = 1; i <= steps; ++i) {
    const double gamma = std::min(max_angle, static_cast<double>(i) * step);
    for (int it = 0; it < 50; ++it) {
      v3 R = v3::Zero();
      m3 J = m3::Zero();
      for (std::size_t k = 0; k < n; ++k) {
        if (!alive[k]) continue;
        const auto& nl = nails[k];
        const Eigen::Vector2d s = slip(nl, gamma, q);
        const double d = s.norm();
        Eigen::Matrix<double, 2, 3> A;
        A << 1, 0, -(nl.y - cy), 0, 1, nl.x - cx;
        Eigen::Matrix2d K;
        Eigen::Vector2d F;
        if (d < 1e-12) {  // at the origin every law starts with its initial stiffness
          K = k0 * Eigen::Matrix2d::Identity();
          F = k0 * s;
        } else {
          const Eigen::Vector2d e = s / d;
          const double P = force_at(k, d);
          const double h = 1e-7 * std::max(d, 1e-6);
          const double kt = (force_at(k, d + h) - force_at(k, std::max(d - h, 0.0))) /
                            (d + h - std::max(d - h, 0.0));
          K = kt * e * e.transpose() + (P / d) * (Eigen::Matrix2d::Identity() - e * e.transpose());
          F = P * e;
        }
        R += A.transpose() * F;
        J -= A.transpose() * K * A;
      }
      const v3 dq = J.fullPivLu().solve(-R);
      q += dq;
      if (dq.norm() < 1e-13 * (1.0 + q.norm())) break;
    }
    // commit: the histories at the converged state, fractures, the load
    double V = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!alive[k]) continue;
      const auto& nl = nails[k];
      const Eigen::Vector2d s = slip(nl, gamma, q);
      const double d = s.norm();
      const law_response<double> r = Law::evaluate(law, hist[k], d);
      out.slip[k] = d;
      if (r.broken) {
        alive[k] = false;
        out.failed.push_back(k);
        out.failure_angle.push_back(gamma);
        continue;
      }
      const double w = nl.member == 0 ? 0.0 : (nl.member == 1 ? 1.0 : nl.y / height);
      if (d > 0) V += r.force * (s[0] / d) * w;
    }
    out.angle.push_back(gamma);
    out.load.push_back(V);
    if (V > out.peak_load) {
      out.peak_load = V;
      out.peak_angle = gamma;
    }
  }
  return out;
}

}  // namespace edem
