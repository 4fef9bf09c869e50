// SPDX-License-Identifier: MIT
// Conformance of every kinematics x linear law, for float and double:
//  - zero force at rest,
//  - net force zero, net moment zero,
//  - force = minus the finite-difference gradient of the energy (angular also near 180 deg),
//  - invariance under rigid translation and rotation.
// The finite-difference reference is always evaluated in long double from the energy, so
// it is independent of the force code and of the scalar under test.
#include <doctest/doctest.h>

#include <edem/edem.hpp>

#include <array>
#include <cmath>
#include <random>

namespace {

template <class S, int D, class K, class L>
struct one_spring {
  using store = edem::spring_store<S, D, K, L>;
  static constexpr std::size_t n = store::n_nodes;
  using config = std::array<edem::vec<S, D>, n>;

  typename K::template reference<S, D> ref;
  typename L::template params<S> params;

  /// Forces from the store's kernel, i.e. exactly what a model step computes.
  config forces(const config& x) const {
    store st;
    edem::particle_set<S, D> p;
    typename store::nodes_type nodes{};
    for (std::size_t a = 0; a < n; ++a) {
      nodes[a] = p.add(x[a], S(1));
    }
    st.add(nodes, ref, params);
    st.template accumulate<false>(p, 0, 1);
    config f;
    for (std::size_t a = 0; a < n; ++a) f[a] = p.force(static_cast<edem::index_t>(a));
    return f;
  }
};

template <class T, int D>
edem::vec<long double, D> to_ld(const edem::vec<T, D>& v) {
  return v.template cast<long double>();
}

// Reference/params conversion per kinematics and law.
template <class S, int D>
edem::axial::reference<long double, D> ref_ld(const edem::axial::reference<S, D>& r) {
  return {static_cast<long double>(r.length)};
}
template <class S, int D>
edem::slip::reference<long double, D> ref_ld(const edem::slip::reference<S, D>& r) {
  return {r.offset.template cast<long double>()};
}
template <class S, int D>
edem::angular::reference<long double, D> ref_ld(const edem::angular::reference<S, D>& r) {
  return {static_cast<long double>(r.cos0), static_cast<long double>(r.sin0)};
}

template <class K, class S, int D>
long double energy_linear(
    const typename K::template reference<S, D>& r, S k,
    const std::array<edem::vec<long double, D>, static_cast<std::size_t>(K::arity)>& x) {
  const auto rl = ref_ld<S, D>(r);
  const auto m = K::template measure<long double, D>(rl, x);
  return edem::linear::energy<long double>({static_cast<long double>(k)}, {}, m.deformation);
}

/// Fourth-order central finite-difference gradient of the long-double energy,
/// (-E(+2h) + 8E(+h) - 8E(-h) + E(-2h)) / 12h: truncation O(h^4 E^(5)) ~ 1e-16 and rounding
/// O(eps_ld E / h) ~ 1e-15 with h = 1e-4, far below the float and double force rounding.
template <class K, class S, int D>
std::array<edem::vec<long double, D>, static_cast<std::size_t>(K::arity)> fd_force(
    const typename K::template reference<S, D>& r, S k,
    const std::array<edem::vec<S, D>, static_cast<std::size_t>(K::arity)>& xs) {
  constexpr std::size_t n = static_cast<std::size_t>(K::arity);
  std::array<edem::vec<long double, D>, n> x, out;
  for (std::size_t a = 0; a < n; ++a) x[a] = to_ld(xs[a]);
  const long double h = 1e-4L;
  auto e_at = [&](std::size_t a, int c, long double dx) {
    auto y = x;
    y[a][c] += dx;
    return energy_linear<K, S, D>(r, k, y);
  };
  for (std::size_t a = 0; a < n; ++a)
    for (int c = 0; c < D; ++c)
      out[a][c] =
          -(-e_at(a, c, 2 * h) + 8 * e_at(a, c, h) - 8 * e_at(a, c, -h) + e_at(a, c, -2 * h)) /
          (12 * h);
  return out;
}

template <class S>
S tol_scale() {
  // force rounding relative to the largest force component: a few hundred ulps covers the
  // kernel's handful of operations and the condition number of the random configurations
  return std::is_same_v<S, float> ? S(2e-4) : S(1e-11);
}

template <class S, int D>
edem::vec<S, D> random_vec(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  edem::vec<S, D> v;
  for (int c = 0; c < D; ++c) v[c] = static_cast<S>(u(rng));
  return v;
}

/// Rotation: 2-D by angle; 3-D about a random axis (Rodrigues).
template <class S, int D>
Eigen::Matrix<S, D, D> random_rotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const double a = u(rng);
  if constexpr (D == 2) {
    Eigen::Matrix<S, 2, 2> R;
    R << static_cast<S>(std::cos(a)), static_cast<S>(-std::sin(a)), static_cast<S>(std::sin(a)),
        static_cast<S>(std::cos(a));
    return R;
  } else {
    Eigen::Vector3d axis(u(rng), u(rng), u(rng));
    axis.normalize();
    return Eigen::AngleAxisd(a, axis).toRotationMatrix().template cast<S>();
  }
}

template <class S, int D, std::size_t N>
S max_abs(const std::array<edem::vec<S, D>, N>& f) {
  S m = S(0);
  for (const auto& v : f) m = std::max(m, v.cwiseAbs().maxCoeff());
  return m;
}

/// The whole conformance suite for one kinematics with the linear law.
template <class K, class S, int D, class MakeConfig>
void conformance(MakeConfig make, int trials, bool check_moment, bool check_rotation) {
  std::mt19937 rng(12345);
  constexpr std::size_t n = static_cast<std::size_t>(K::arity);
  using cfg = std::array<edem::vec<S, D>, n>;
  const S k = S(250);
  for (int t = 0; t < trials; ++t) {
    auto [x_ref, x] = make(rng);
    one_spring<S, D, K, edem::linear> sp{K::template reference_from<S, D>(x_ref), {k}};
    const cfg f = sp.forces(x);
    const auto g = fd_force<K, S, D>(sp.ref, k, x);
    const S scale = std::max(max_abs(f), S(1e-3) * k);
    CAPTURE(t);

    // zero force at rest
    const cfg f0 = sp.forces(x_ref);
    CHECK(max_abs(f0) <= tol_scale<S>() * k);

    // force = -dE/dx
    for (std::size_t a = 0; a < n; ++a)
      for (int c = 0; c < D; ++c)
        CHECK(std::abs(static_cast<long double>(f[a][c]) - g[a][c]) <=
              static_cast<long double>(tol_scale<S>() * scale));

    // net force and net moment
    edem::vec<S, D> sum = edem::vec<S, D>::Zero();
    for (const auto& fa : f) sum += fa;
    CHECK(sum.cwiseAbs().maxCoeff() <= tol_scale<S>() * scale);
    if (check_moment) {
      if constexpr (D == 2) {
        long double mom = 0;
        for (std::size_t a = 0; a < n; ++a)
          mom += static_cast<long double>(edem::detail::cross2<S>(x[a], f[a]));
        CHECK(std::abs(mom) <= 10 * static_cast<long double>(tol_scale<S>() * scale));
      } else {
        edem::vec<long double, 3> mom = edem::vec<long double, 3>::Zero();
        for (std::size_t a = 0; a < n; ++a) mom += to_ld(x[a]).cross(to_ld(f[a]));
        CHECK(mom.cwiseAbs().maxCoeff() <= 10 * static_cast<long double>(tol_scale<S>() * scale));
      }
    }

    // rigid translation: same forces
    const edem::vec<S, D> shift = random_vec<S, D>(rng, -5, 5);
    cfg xt = x;
    for (auto& xa : xt) xa += shift;
    // the reference geometry of a translated spring is the translated reference
    one_spring<S, D, K, edem::linear> spt = sp;
    const cfg ft = spt.forces(xt);
    for (std::size_t a = 0; a < n; ++a)
      CHECK((ft[a] - f[a]).cwiseAbs().maxCoeff() <= 50 * tol_scale<S>() * scale);

    // rigid rotation of both reference and current: forces rotate with it
    if (check_rotation) {
      const auto R = random_rotation<S, D>(rng);
      cfg xr = x, xr_ref = x_ref;
      for (std::size_t a = 0; a < n; ++a) {
        xr[a] = R * x[a];
        xr_ref[a] = R * x_ref[a];
      }
      one_spring<S, D, K, edem::linear> spr{K::template reference_from<S, D>(xr_ref), {k}};
      const cfg fr = spr.forces(xr);
      for (std::size_t a = 0; a < n; ++a)
        CHECK((fr[a] - R * f[a]).cwiseAbs().maxCoeff() <= 50 * tol_scale<S>() * scale);
    }
  }
}

template <class S, int D>
auto axial_configs() {
  return [](std::mt19937& rng) {
    std::array<edem::vec<S, D>, 2> r, x;
    do {
      r[0] = random_vec<S, D>(rng, -1, 1);
      r[1] = random_vec<S, D>(rng, -1, 1);
    } while ((r[1] - r[0]).norm() < S(0.3));
    x = r;
    x[0] += random_vec<S, D>(rng, -0.1, 0.1);
    x[1] += random_vec<S, D>(rng, -0.1, 0.1);
    return std::pair{r, x};
  };
}

template <class S, int D>
auto slip_configs() {
  // coincident nodes at rest (s0 = 0), as for a nail
  return [](std::mt19937& rng) {
    std::array<edem::vec<S, D>, 2> r, x;
    r[0] = random_vec<S, D>(rng, -1, 1);
    r[1] = r[0];
    x = r;
    x[0] += random_vec<S, D>(rng, -0.05, 0.05);
    x[1] += random_vec<S, D>(rng, -0.05, 0.05);
    return std::pair{r, x};
  };
}

template <class S>
auto angular_configs(double rest_angle_spread, double perturbation) {
  // vertex B, arms of length 0.5..1.5; rest angle pi + spread * u; current = rest perturbed
  return [=](std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1), len(0.5, 1.5);
    const double phi = 3 * u(rng);  // orientation of arm a
    const double theta0 = 3.14159265358979323846 + rest_angle_spread * u(rng);
    const double la = len(rng), lc = len(rng);
    std::array<edem::vec<S, 2>, 3> r;
    r[1] = random_vec<S, 2>(rng, -1, 1);
    r[0] = r[1] +
           edem::vec<S, 2>(static_cast<S>(la * std::cos(phi)), static_cast<S>(la * std::sin(phi)));
    r[2] = r[1] + edem::vec<S, 2>(static_cast<S>(lc * std::cos(phi + theta0)),
                                  static_cast<S>(lc * std::sin(phi + theta0)));
    auto x = r;
    for (auto& xa : x) xa += random_vec<S, 2>(rng, -perturbation, perturbation);
    return std::pair{r, x};
  };
}

}  // namespace

TEST_CASE_TEMPLATE("conformance: axial x linear in 2-D and 3-D", S, float, double) {
  conformance<edem::axial, S, 2>(axial_configs<S, 2>(), 200, true, true);
  conformance<edem::axial, S, 3>(axial_configs<S, 3>(), 200, true, true);
}

TEST_CASE_TEMPLATE("conformance: slip x linear in 2-D and 3-D", S, float, double) {
  conformance<edem::slip, S, 2>(slip_configs<S, 2>(), 200, true, true);
  conformance<edem::slip, S, 3>(slip_configs<S, 3>(), 200, true, true);
}

TEST_CASE_TEMPLATE("conformance: angular x linear, general angles", S, float, double) {
  conformance<edem::angular, S, 2>(angular_configs<S>(2.5, 0.1), 300, true, true);
}

TEST_CASE_TEMPLATE("conformance: angular x linear near 180 degrees", S, float, double) {
  // straight members (theta0 = pi) bent by small amounts either way: the wrap of atan2 at
  // +-pi must not show in the force
  conformance<edem::angular, S, 2>(angular_configs<S>(0.0, 0.02), 300, true, true);
  conformance<edem::angular, S, 2>(angular_configs<S>(1e-3, 1e-3), 300, true, true);
}

TEST_CASE("angular: deformation is continuous across theta = pi for a straight rest shape") {
  // A-B-C straight along x (theta0 = pi); lifting C by +e and by -e gives deformations of
  // (theta measured counter-clockwise from BA to BC: lifting C opens it past pi)
  // opposite sign and equal size, close to atan(e/1): the branch cut of atan2 is invisible.
  using V = edem::vec<double, 2>;
  const auto ref = edem::angular::from_angle<double>(3.14159265358979323846);
  for (double e : {1e-9, 1e-6, 1e-3, 0.1}) {
    const auto up = edem::angular::measure<double, 2>(ref, {V(-1, 0), V(0, 0), V(1, e)});
    const auto dn = edem::angular::measure<double, 2>(ref, {V(-1, 0), V(0, 0), V(1, -e)});
    CHECK(up.deformation == doctest::Approx(std::atan(e)).epsilon(1e-12));  // a x c = -e, a.c = -1
    CHECK(dn.deformation == doctest::Approx(-std::atan(e)).epsilon(1e-12));
  }
}

TEST_CASE("degenerate geometry gives finite forces, never NaN") {
  using V = edem::vec<double, 2>;
  // axial spring whose nodes coincide during a run: no direction, no force
  const auto ma = edem::axial::measure<double, 2>({1.0}, {V(0.5, 0.5), V(0.5, 0.5)});
  CHECK(ma.deformation == -1.0);
  CHECK(ma.gradient[0].isZero());
  CHECK(ma.gradient[1].isZero());
  // nail with exactly zero slip
  const auto ms = edem::slip::measure<double, 2>({V::Zero()}, {V(1, 2), V(1, 2)});
  CHECK(ms.deformation == 0.0);
  CHECK(ms.gradient[0].isZero());
  // angular spring with a collapsed arm
  const auto mg = edem::angular::measure<double, 2>(edem::angular::from_angle(3.0),
                                                    {V(0, 0), V(0, 0), V(1, 0)});
  CHECK(std::isfinite(mg.deformation));
  CHECK(mg.gradient[0].isZero());
  CHECK(edem::detail::is_finite(mg.gradient[1]));
}
