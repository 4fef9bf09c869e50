// SPDX-License-Identifier: MIT
#pragma once
/// Conformance checks for a user's own law or kinematics, the ones edem's own tests apply to
/// the built-in laws (docs/extending.md): call them from any test framework and assert on
/// the report.
///
///     #include <edem/testing/conformance.hpp>
///     const auto r = edem::testing::law_force_is_energy_gradient<my_law>(p, {0.2e-3, 5e-3}, 1e-6);
///     CHECK_MESSAGE(r.ok(), r.text());      // doctest; or assert(r.ok()), EXPECT_TRUE(...)
///
/// Laws (any type satisfying the Law concept, concepts.hpp):
/// - `law_zero_at_rest`: zero force at zero deformation from the virgin state;
/// - `law_force_is_energy_gradient` (laws with energy()): force = dE/dd by central finite
///   differences at the given deformations (keep each point away from a knee by more than h);
/// - `law_follows`: driven through a path (analysis/law_explorer.hpp, the store's fracture
///   semantics) the force matches an independent reference, e.g. the law's formula written
///   out again in the test, up to the fracture;
/// - `law_breaks_between`: a monotonic push from the virgin state has not broken the law at
///   `intact` and has at `broken`.
/// Springs (any kinematics with any law), through the store's own kernel, so the forces are
/// the ones a model step applies:
/// - `spring_forces`: the nodal forces of one spring at positions x;
/// - `spring_net_force_and_moment`: the nodal forces sum to zero and have no net moment;
/// - `spring_force_is_energy_gradient` (laws with energy()): nodal force = -dE/dx by central
///   finite differences of the law's energy of the kinematics' deformation;
/// - `spring_rigid_motion_invariance`: translating the spring, and rotating its rest shape
///   and its current shape together, translate and rotate the forces with them.
/// Each returns a `report`: `ok()`, and `text()` with one line per failed check naming the
/// value found and the value expected.

#include "../analysis/law_explorer.hpp"
#include "../concepts.hpp"
#include "../math/vector.hpp"
#include "../model/particles.hpp"
#include "../model/spring_store.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

namespace edem::testing {

/// The outcome of a conformance check: empty when it passed.
struct report {
  std::vector<std::string> failures;

  [[nodiscard]] bool ok() const { return failures.empty(); }
  [[nodiscard]] std::string text() const {
    std::string t;
    for (const auto& f : failures) t += f + "\n";
    return t;
  }
  void fail(const std::string& what) { failures.push_back(what); }
  /// Appends the failures of another report.
  report& operator+=(const report& o) {
    failures.insert(failures.end(), o.failures.begin(), o.failures.end());
    return *this;
  }
};

namespace detail {
inline std::string num(long double v) {
  std::ostringstream os;
  os.precision(10);
  os << static_cast<double>(v);
  return os.str();
}
inline bool close(long double a, long double b, long double rel, long double abs_tol) {
  using std::abs;
  return abs(a - b) <= abs_tol + rel * std::max(abs(a), abs(b));
}
}  // namespace detail

// ------------------------------------------------------------------------------- laws

template <class Law, class S = double>
report law_zero_at_rest(const typename Law::template params<S>& p) {
  report r;
  typename Law::template state<S> st{};
  const law_response<S> z = Law::evaluate(p, st, S(0));
  if (z.force != S(0))
    r.fail("force at zero deformation is " + detail::num(z.force) + ", expected 0");
  if (z.broken) r.fail("the law reports fracture at zero deformation");
  return r;
}

/// Force = dE/dd at each deformation in `at` (central differences with step h, relative
/// tolerance `rel_tol` of the larger of the two, plus `abs_tol` N).
template <class Law, class S = double>
report law_force_is_energy_gradient(const typename Law::template params<S>& p,
                                    std::initializer_list<S> at, S h, double rel_tol = 1e-6,
                                    double abs_tol = 0.0) {
  static_assert(LawWithEnergy<Law, S>, "law_force_is_energy_gradient needs a law with energy()");
  report r;
  const typename Law::template state<S> virgin{};
  for (const S d : at) {
    const S up = d + h, down = d - h;
    const long double dd = static_cast<long double>(up) - static_cast<long double>(down);
    const long double fd = (static_cast<long double>(Law::energy(p, virgin, up)) -
                            static_cast<long double>(Law::energy(p, virgin, down))) /
                           dd;
    typename Law::template state<S> st{};
    const long double P = Law::evaluate(p, st, d).force;
    if (!detail::close(P, fd, rel_tol, abs_tol))
      r.fail("at d = " + detail::num(d) + ": force " + detail::num(P) + ", dE/dd " +
             detail::num(fd));
  }
  return r;
}

/// Driven through `path`, the force matches `reference(d)` (relative `rel_tol` plus `abs_tol`)
/// at every sample before the fracture, and is zero from the fracture on.
template <class Law, class S = double, class Reference>
report law_follows(const typename Law::template params<S>& p, const std::vector<S>& path,
                   Reference reference, double rel_tol = 1e-12, double abs_tol = 0.0) {
  report r;
  const law_curve<S> c = drive_law<Law, S>(p, path);
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (k >= c.broken_at) {
      if (c.force[k] != S(0))
        r.fail("at sample " + std::to_string(k) + " (d = " + detail::num(path[k]) +
               ", after the fracture): force " + detail::num(c.force[k]) + ", expected 0");
      continue;
    }
    const long double want = static_cast<long double>(reference(path[k]));
    if (!detail::close(c.force[k], want, rel_tol, abs_tol))
      r.fail("at sample " + std::to_string(k) + " (d = " + detail::num(path[k]) + "): force " +
             detail::num(c.force[k]) + ", reference " + detail::num(want));
  }
  return r;
}

/// A monotonic push from the virgin state (every `step`) has not broken the law at `intact`
/// and has broken it by `broken` (both of the same sign).
template <class Law, class S = double>
report law_breaks_between(const typename Law::template params<S>& p, S intact, S broken, S step) {
  report r;
  const auto reach = [&](S to) {
    const law_curve<S> c = drive_law<Law, S>(p, monotonic_path<S>(to, step));
    return c.broken_at != law_curve<S>::npos;
  };
  if (reach(intact)) r.fail("the law broke before d = " + detail::num(intact));
  if (!reach(broken)) r.fail("the law had not broken by d = " + detail::num(broken));
  return r;
}

// ---------------------------------------------------------------------------- springs

template <class K, class S, int D>
using positions = std::array<vec<S, D>, static_cast<std::size_t>(K::arity)>;

/// Nodal forces [N] of one spring of kinematics K and law L at positions x, from the
/// store's kernel (the law evaluated from the virgin state).
template <class K, class L, class S, int D>
positions<K, S, D> spring_forces(const typename K::template reference<S, D>& ref,
                                 const typename L::template params<S>& params,
                                 const positions<K, S, D>& x) {
  spring_store<S, D, K, L> st;
  particle_set<S, D> p;
  typename spring_store<S, D, K, L>::nodes_type nodes{};
  for (std::size_t a = 0; a < x.size(); ++a) nodes[a] = p.add(x[a], S(1));
  st.add(nodes, ref, params);
  st.template accumulate<false>(p, 0, 1);
  positions<K, S, D> f;
  for (std::size_t a = 0; a < x.size(); ++a) f[a] = p.force(static_cast<index_t>(a));
  return f;
}

/// The nodal forces sum to zero and have no moment about the origin, within `tol` times
/// the largest force component (plus tol N).
template <class K, class L, class S, int D>
report spring_net_force_and_moment(const typename K::template reference<S, D>& ref,
                                   const typename L::template params<S>& params,
                                   const positions<K, S, D>& x, double tol = 1e-12) {
  report r;
  const auto f = spring_forces<K, L, S, D>(ref, params, x);
  long double scale = 1, span = 1;
  for (std::size_t a = 0; a < x.size(); ++a)
    for (int c = 0; c < D; ++c) {
      scale = std::max(scale, std::abs(static_cast<long double>(f[a][c])));
      span = std::max(span, std::abs(static_cast<long double>(x[a][c])));
    }
  for (int c = 0; c < D; ++c) {
    long double sum = 0;
    for (std::size_t a = 0; a < x.size(); ++a) sum += f[a][c];
    if (std::abs(sum) > tol * scale)
      r.fail("net force component " + std::to_string(c) + " is " + detail::num(sum) +
             ", expected 0");
  }
  // moment about the origin: z in 2-D, all three components in 3-D
  constexpr int n_moments = D == 2 ? 1 : 3;
  for (int m = 0; m < n_moments; ++m) {
    const int i = D == 2 ? 0 : (m + 1) % 3, j = D == 2 ? 1 : (m + 2) % 3;
    long double mom = 0;
    for (std::size_t a = 0; a < x.size(); ++a)
      mom +=
          static_cast<long double>(x[a][i]) * f[a][j] - static_cast<long double>(x[a][j]) * f[a][i];
    if (std::abs(mom) > tol * scale * span)
      r.fail("net moment " + std::to_string(m) + " is " + detail::num(mom) + ", expected 0");
  }
  return r;
}

/// Nodal force = -dE/dx (central differences with step h on every coordinate of every
/// node, E = law energy of the kinematics' deformation), relative `rel_tol` of the largest
/// force component plus `abs_tol` N.
template <class K, class L, class S, int D>
report spring_force_is_energy_gradient(const typename K::template reference<S, D>& ref,
                                       const typename L::template params<S>& params,
                                       const positions<K, S, D>& x, S h, double rel_tol = 1e-6,
                                       double abs_tol = 0.0) {
  static_assert(LawWithEnergy<L, S>, "spring_force_is_energy_gradient needs a law with energy()");
  report r;
  const typename L::template state<S> virgin{};
  const auto energy = [&](const positions<K, S, D>& y) {
    return static_cast<long double>(
        L::energy(params, virgin, K::template measure<S, D>(ref, y).deformation));
  };
  const auto f = spring_forces<K, L, S, D>(ref, params, x);
  long double scale = 0;
  for (const auto& fa : f)
    for (int c = 0; c < D; ++c) scale = std::max(scale, std::abs(static_cast<long double>(fa[c])));
  for (std::size_t a = 0; a < x.size(); ++a)
    for (int c = 0; c < D; ++c) {
      auto up = x, down = x;
      up[a][c] += h;
      down[a][c] -= h;
      const long double dx =
          static_cast<long double>(up[a][c]) - static_cast<long double>(down[a][c]);
      const long double g = -(energy(up) - energy(down)) / dx;
      if (std::abs(static_cast<long double>(f[a][c]) - g) > abs_tol + rel_tol * scale)
        r.fail("node " + std::to_string(a) + " component " + std::to_string(c) + ": force " +
               detail::num(f[a][c]) + ", -dE/dx " + detail::num(g));
    }
  return r;
}

/// Forces of the spring with rest shape x_rest at x, against the same spring translated by
/// `shift`, and rotated (rest and current shape together) by `angle` about the origin
/// (2-D; in 3-D about the z axis): the forces must translate and rotate with it, within
/// `tol` times the largest force component (plus tol N).
template <class K, class L, class S, int D>
report spring_rigid_motion_invariance(const positions<K, S, D>& x_rest,
                                      const typename L::template params<S>& params,
                                      const positions<K, S, D>& x, const vec<S, D>& shift,
                                      double angle, double tol = 1e-10) {
  report r;
  const auto f = spring_forces<K, L, S, D>(K::template reference_from<S, D>(x_rest), params, x);
  long double scale = 1;
  for (const auto& fa : f)
    for (int c = 0; c < D; ++c) scale = std::max(scale, std::abs(static_cast<long double>(fa[c])));
  const auto compare = [&](const positions<K, S, D>& got, const positions<K, S, D>& want,
                           const char* what) {
    for (std::size_t a = 0; a < got.size(); ++a)
      for (int c = 0; c < D; ++c)
        if (std::abs(static_cast<long double>(got[a][c]) - want[a][c]) > tol * scale)
          r.fail(std::string(what) + ": node " + std::to_string(a) + " component " +
                 std::to_string(c) + ": force " + detail::num(got[a][c]) + ", expected " +
                 detail::num(want[a][c]));
  };
  // translated
  auto xt_rest = x_rest, xt = x;
  for (std::size_t a = 0; a < x.size(); ++a) {
    xt_rest[a] += shift;
    xt[a] += shift;
  }
  compare(spring_forces<K, L, S, D>(K::template reference_from<S, D>(xt_rest), params, xt), f,
          "translated");
  // rotated
  const S cs = static_cast<S>(std::cos(angle)), sn = static_cast<S>(std::sin(angle));
  const auto rot = [&](vec<S, D> v) {
    const S a0 = v[0], a1 = v[1];
    v[0] = cs * a0 - sn * a1;
    v[1] = sn * a0 + cs * a1;
    return v;
  };
  positions<K, S, D> xr_rest, xr, fr_want;
  for (std::size_t a = 0; a < x.size(); ++a) {
    xr_rest[a] = rot(x_rest[a]);
    xr[a] = rot(x[a]);
    fr_want[a] = rot(f[a]);
  }
  compare(spring_forces<K, L, S, D>(K::template reference_from<S, D>(xr_rest), params, xr), fr_want,
          "rotated");
  return r;
}

}  // namespace edem::testing
