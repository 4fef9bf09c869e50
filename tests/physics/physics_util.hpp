// SPDX-License-Identifier: MIT
#pragma once
/// Shared helpers of the physics validation tests (tests/physics/).
///
/// The references used by these tests must be independent of the code under test: the
/// stiffness matrix is assembled here by central finite differences of the model's forces
/// (never with the library's own `stiffness_matrix()`, which the Gershgorin estimate uses),
/// or by hand, and its frequencies come from Eigen's dense symmetric eigen-solver.

#include <edem/detail/splitmix64.hpp>
#include <edem/edem.hpp>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace edem_physics {

/// Deterministic, library-independent pseudo-random numbers (splitmix64), so the tests
/// give the same numbers with libstdc++ and libc++.
class splitmix {
 public:
  explicit splitmix(std::uint64_t seed) : m_state(seed) {}
  std::uint64_t next() { return edem::detail::splitmix64_next(m_state); }
  /// Uniform in [-1, 1).
  double symmetric() { return static_cast<double>(next() >> 11) * 0x1.0p-52 - 1.0; }

 private:
  std::uint64_t m_state;
};

/// Flat index of coordinate `k` of particle `i` in a D-dimensional model, i * D + k: the
/// layout of particles().x, v and f, and what a `dof` is in the helpers below.
template <int D>
constexpr std::size_t flat_dof(edem::index_t i, int k) {
  return static_cast<std::size_t>(D) * static_cast<std::size_t>(i) + static_cast<std::size_t>(k);
}

/// The particle and the coordinate of flat index `dof` (flat_dof taken apart).
template <int D>
constexpr std::pair<edem::index_t, Eigen::Index> split_dof(std::size_t dof) {
  return {static_cast<edem::index_t>(dof / static_cast<std::size_t>(D)),
          static_cast<Eigen::Index>(dof % static_cast<std::size_t>(D))};
}

static_assert(flat_dof<2>(3, 1) == 7 && flat_dof<3>(2, 0) == 6);
static_assert(split_dof<2>(7) == std::pair<edem::index_t, Eigen::Index>{3, 1});

/// Flat indices of the unconstrained coordinates: all except `fixed`.
inline std::vector<std::size_t> free_dofs(std::size_t n_dofs,
                                          const std::vector<std::size_t>& fixed) {
  std::vector<std::uint8_t> is_fixed(n_dofs, 0);
  for (std::size_t r : fixed) is_fixed[r] = 1;
  std::vector<std::size_t> out;
  for (std::size_t r = 0; r < n_dofs; ++r)
    if (!is_fixed[r]) out.push_back(r);
  return out;
}

/// Sets position coordinate `dof` to `value` [m].
template <class Model>
void set_position_dof(Model& m, std::size_t dof, typename Model::scalar value) {
  const auto [i, k] = split_dof<Model::dim>(dof);
  auto x = m.particles().position(i);
  x[k] = value;
  m.set_position(i, x);
}

/// Sets velocity coordinate `dof` to `value` [m/s].
template <class Model>
void set_velocity_dof(Model& m, std::size_t dof, typename Model::scalar value) {
  const auto [i, k] = split_dof<Model::dim>(dof);
  auto v = m.particles().velocity(i);
  v[k] = value;
  m.set_velocity(i, v);
}

/// Tangent stiffness K = -df/dx on the given coordinates, by central finite differences of
/// `evaluate_forces()` with step `h` [m]. External loads are constant in x and cancel.
///
/// Accuracy (for the linear laws used here): the truncation error of a central difference
/// is h^2/6 f''' ~ (h/L)^2/6 relative (f''' of the geometry ~ k/L^2), the rounding error is
/// ~ eps |x| / h relative (positions are known to eps |x|, divided by the step 2h): with
/// h = 1e-5 L both are ~ 2e-11, far inside the 1e-9 margins the tests allow.
template <class Model>
Eigen::MatrixXd fd_stiffness(Model& m, const std::vector<std::size_t>& dofs, double h) {
  const auto& p = m.particles();
  const auto n = static_cast<Eigen::Index>(dofs.size());
  Eigen::MatrixXd K(n, n);
  for (Eigen::Index c = 0; c < n; ++c) {
    const std::size_t col = dofs[static_cast<std::size_t>(c)];
    const double x_saved = p.x[col];
    set_position_dof(m, col, x_saved + h);
    m.evaluate_forces();
    std::vector<double> f_plus = p.f;
    set_position_dof(m, col, x_saved - h);
    m.evaluate_forces();
    std::vector<double> f_minus = p.f;
    set_position_dof(m, col, x_saved);
    for (Eigen::Index r = 0; r < n; ++r) {
      const std::size_t row = dofs[static_cast<std::size_t>(r)];
      K(r, c) = -(f_plus[row] - f_minus[row]) / (2.0 * h);
    }
  }
  m.evaluate_forces();  // leave the forces of the unperturbed state behind
  return K;
}

/// Mass of each listed coordinate (the particle's mass).
template <class Model>
Eigen::VectorXd dof_masses(const Model& m, const std::vector<std::size_t>& dofs) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(dofs.size()));
  for (std::size_t r = 0; r < dofs.size(); ++r)
    out[static_cast<Eigen::Index>(r)] =
        m.particles().mass[dofs[r] / static_cast<std::size_t>(Model::dim)];
  return out;
}

/// Circular frequencies of K u = w^2 M u (M diagonal), ascending, from Eigen's
/// SelfAdjointEigenSolver on the symmetrised M^-1/2 K M^-1/2. Negative round-off
/// eigenvalues of rigid modes are clamped to 0.
inline Eigen::VectorXd frequencies(const Eigen::MatrixXd& K, const Eigen::VectorXd& masses) {
  const Eigen::VectorXd s = masses.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = s.asDiagonal() * (0.5 * (K + K.transpose())) * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A, Eigen::EigenvaluesOnly);
  Eigen::VectorXd w = es.eigenvalues();
  for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = std::sqrt(std::max(w[i], 0.0));
  return w;
}

/// Exact highest frequency of a model on its free coordinates (finite-difference K).
template <class Model>
double omega_max_exact(Model& m, const std::vector<std::size_t>& dofs, double h) {
  const Eigen::MatrixXd K = fd_stiffness(m, dofs, h);
  return frequencies(K, dof_masses(m, dofs)).maxCoeff();
}

inline constexpr double eps = std::numeric_limits<double>::epsilon();

}  // namespace edem_physics
