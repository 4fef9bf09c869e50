// SPDX-License-Identifier: MIT
// The plywood-sheathed shear wall built in a 3-D model and kept in its plane
// (basic_shear_wall<Law, 3>: build/planar_member_3d.hpp, build/plate.hpp): it must give the
// planar wall's curve (specimens/shear_wall.hpp), an independent model of the same wall.
#include "../physics/physics_util.hpp"

#include <doctest/doctest.h>

#include <edem/model/model_access.hpp>
#include <edem/specimens/shear_wall.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace {

using edem::specimens::shear_wall;
using edem::specimens::shear_wall_3d;
using edem::specimens::shear_wall_params;

/// The reduced wall of test_shear_wall.cpp (nails, cells and frame particles every 300 mm,
/// 150 mm at 50 mm/s): through the peak and the first nail failures.
shear_wall_params wall_3d_case() {
  shear_wall_params p;
  p.nail_spacing = 0.300;
  p.cell = 0.300;
  p.member_spacing = 0.300;
  p.max_displacement = 0.150;
  p.rate = 0.050;
  p.record_interval = 2e-4;
  return p;
}

struct wall_pair_runs {
  edem::specimens::shear_wall_result planar, spatial;
  double largest_z = 0;  ///< m, largest |z| of any particle over the 3-D run's samples
};

const wall_pair_runs& planar_and_spatial() {
  static const wall_pair_runs r = [] {
    wall_pair_runs out;
    const shear_wall_params p = wall_3d_case();
    out.planar = edem::specimens::run_shear_wall(p);
    out.spatial = edem::specimens::run_shear_wall<edem::trilinear, 3>(
        p, shear_wall_3d::default_nail_params(p),
        [&out](const shear_wall_3d& w, const edem::specimens::shear_wall_sample&) {
          const auto& pt = w.model().particles();
          for (edem::index_t i = 0; i < pt.size(); ++i)
            out.largest_z = std::max(out.largest_z, std::abs(pt.position(i)[2]));
        });
    return out;
  }();
  return r;
}

}  // namespace

TEST_CASE("3-D shear wall: built as the planar wall (same stations, nails, plate springs)") {
  const shear_wall_params p = wall_3d_case();
  const shear_wall planar(p);
  const shear_wall_3d spatial(p);
  CHECK(spatial.nails().size() == planar.nails().size());
  CHECK(spatial.panel().nx() == planar.panel().nx());
  CHECK(spatial.panel().ny() == planar.panel().ny());
  CHECK(spatial.left_column().stations == planar.left_column().stations);
  CHECK(spatial.sill().stations == planar.sill().stations);
  CHECK(spatial.left_column().ks == planar.left_column().ks);
  // one orientation particle per segment, and the member's mass as in 2-D
  const auto& col = spatial.left_column();
  CHECK(col.orientation.size() == col.segment_count());
  double mass = 0;
  for (const auto i : col.nodes) mass += spatial.model().particles().mass[static_cast<std::size_t>(i)];
  for (const auto i : col.orientation) mass += spatial.model().particles().mass[static_cast<std::size_t>(i)];
  CHECK(mass == doctest::Approx(col.mass).epsilon(1e-12));
  // plate springs: (nx - 1)(ny + 1) along the rows (bending and twist), (ny - 1)(nx + 1)
  // along the columns
  const int nx = spatial.panel().nx(), ny = spatial.panel().ny();
  CHECK(spatial.plate_springs().row_bending.size() == static_cast<std::size_t>((nx - 1) * (ny + 1)));
  CHECK(spatial.plate_springs().twist.size() == static_cast<std::size_t>((nx - 1) * (ny + 1)));
  CHECK(spatial.plate_springs().column_bending.size() ==
        static_cast<std::size_t>((ny - 1) * (nx + 1)));
}

TEST_CASE("3-D shear wall: kept in its plane, the load curve is the planar wall's within 1 %") {
  const auto& r = planar_and_spatial();
  const auto& a = r.planar;
  const auto& b = r.spatial;
  MESSAGE("2-D: dt " << a.dt << " s, " << a.particles << " particles; 3-D: dt " << b.dt << " s, "
                     << b.particles << " particles; largest |z| " << r.largest_z << " m");
  CHECK(r.largest_z == 0.0);  // every force of an in-plane motion lies in the plane
  REQUIRE(a.load.size() == b.load.size());
  REQUIRE(a.failures.size() >= 3);  // the run reaches the nails' failure
  const double pmax = *std::max_element(a.load.begin(), a.load.end());
  // the curve, outside the nails' failure cascade: there the load falls by Pmax within
  // 0.7 mm of drive and then rings (to -1.2 kN) for about 1 mm, so a shift of a few um in
  // when it starts is a large load difference; the cascade is compared by its failures below
  const double from = a.failures.front().displacement - 2e-4;
  const double to = a.failures.back().displacement + 1e-3;
  double worst = 0;
  std::size_t compared = 0;
  for (std::size_t k = 0; k < a.load.size(); ++k) {
    if (a.displacement[k] >= from && a.displacement[k] <= to) continue;
    worst = std::max(worst, std::abs(b.load[k] - a.load[k]));
    ++compared;
  }
  MESSAGE("largest load difference " << worst << " N = " << 100 * worst / pmax
                                     << " % of the planar Pmax " << pmax << " N, over "
                                     << compared << " of " << a.load.size() << " samples");
  CHECK(compared + 10 >= a.load.size());  // 10 samples in the cascade (measured)
  CHECK(worst <= 0.01 * pmax);
  // the Japanese characteristic values on the actual shear angle, each within 1 %
  const shear_wall_params p = wall_3d_case();
  const auto ca = edem::specimens::evaluate(a, p);
  const auto cb = edem::specimens::evaluate(b, p);
  for (const auto& [x, y] : {std::pair{ca.Pmax, cb.Pmax}, std::pair{ca.Py, cb.Py},
                             std::pair{ca.Pu, cb.Pu}, std::pair{ca.P0, cb.P0}})
    CHECK(y == doctest::Approx(x).epsilon(0.01));
  // the same nails (and joints) fail, each at its planar drive within 1 %
  REQUIRE(b.failures.size() == a.failures.size());
  double shift = 0;
  for (const auto& fa : a.failures) {
    const auto fb = std::find_if(b.failures.begin(), b.failures.end(),
                                 [&](const auto& f) { return f.id == fa.id && f.is_nail == fa.is_nail; });
    REQUIRE(fb != b.failures.end());
    CHECK(fb->displacement == doctest::Approx(fa.displacement).epsilon(0.01));
    shift = std::max(shift, std::abs(fb->displacement - fa.displacement));
  }
  MESSAGE("Pmax " << ca.Pmax << " N planar, " << cb.Pmax << " N in 3-D; largest shift of a nail "
                  "failure " << shift * 1e6 << " um of drive");
  CHECK(b.failures.front().id == a.failures.front().id);
  CHECK(b.failures.front().is_nail == a.failures.front().is_nail);
}

TEST_CASE("3-D shear wall: stable out of its plane, but for the pinned members' arm rotations") {
  // K = -df/dx by central differences on every coordinate no support holds (the supports
  // read from the model's own setup description). Out of the plane the wall must resist
  // every motion (plate springs, joints, the beam's guide) except one per pinned member:
  // its orientation particles turning rigidly about its axis (docs/members_3d.md section 5).
  shear_wall_3d w(wall_3d_case());
  auto& m = w.model();
  std::vector<std::size_t> held;
  edem::detail::model_access::describe_setup(m, [&](char kind, edem::index_t i, int k, double) {
    if (kind == 'f' || kind == 'p') held.push_back(edem_physics::flat_dof<3>(i, k));
  });
  m.prepare();
  const auto free = edem_physics::free_dofs(m.particles().x.size(), held);
  const Eigen::MatrixXd K = edem_physics::fd_stiffness(m, free, 1e-7);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (K + K.transpose()));
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double largest = lambda[lambda.size() - 1];
  // the expected free modes, written independently of K: member a's orientation particles
  // turned rigidly about its axis (through its first node), in free coordinates, unit
  const std::array members = {&w.left_column(), &w.right_column(), &w.beam()};
  Eigen::MatrixXd turn = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(free.size()), 3);
  for (std::size_t a = 0; a < members.size(); ++a) {
    const auto& mem = *members[a];
    const auto& pt = m.particles();
    const edem::vec<double, 3> base = pt.position(mem.nodes.front());
    const edem::vec<double, 3> t = (pt.position(mem.nodes.back()) - base).normalized();
    for (const auto q : mem.orientation) {
      const edem::vec<double, 3> move = t.cross(pt.position(q) - base);
      for (int k = 0; k < 3; ++k) {
        const auto it = std::find(free.begin(), free.end(), edem_physics::flat_dof<3>(q, k));
        REQUIRE(it != free.end());
        turn(it - free.begin(), static_cast<Eigen::Index>(a)) = move[k];
      }
    }
    turn.col(static_cast<Eigen::Index>(a)).normalize();
    // a free mode of the model: no force from the turn
    CHECK((K * turn.col(static_cast<Eigen::Index>(a))).norm() <= 1e-9 * largest);
  }
  // and the only ones: the eigenvectors of the near-zero eigenvalues lie in their span
  const Eigen::MatrixXd basis = turn.householderQr().householderQ() *
                                Eigen::MatrixXd::Identity(turn.rows(), 3);
  int zero_modes = 0;
  for (Eigen::Index r = 0; r < lambda.size(); ++r) {
    if (lambda[r] > 1e-9 * largest) break;
    ++zero_modes;
    const Eigen::VectorXd v = eig.eigenvectors().col(r);
    CHECK((basis.transpose() * v).norm() >= 1 - 1e-6);
  }
  MESSAGE(zero_modes << " free modes; the next eigenvalue is " << lambda[zero_modes] / largest
                     << " of the largest");
  CHECK(zero_modes == 3);
  CHECK(lambda[zero_modes] >= 1e-7 * largest);
}
