// SPDX-License-Identifier: MIT
#pragma once
/// Frame member builder (columns, sills, beams, studs): a chain of particles along the
/// member axis, docs/method.md sections 1 and 3.
///
///     using normal = edem::spring<edem::axial, edem::linear>;
///     using rotational = edem::spring<edem::angular, edem::linear>;
///     edem::build::frame_member_spec<double> s;
///     s.start = {0.0, 0.0}; s.end = {1.8, 0.0};          // m
///     s.width = 0.1; s.depth = 0.1;                       // m (b out of plane, h in plane)
///     s.moe = 7.5e9; s.density = 450.0;                   // Pa, kg/m^3
///     s.spacing = 0.1;                                    // m, largest particle spacing
///     s.through = {{0.6, 0.0}, {1.2, 0.0}};               // particles wanted here (m)
///     auto beam = edem::build::add_frame_member<normal, rotational>(model, s);
///
/// **Springs.** Consecutive particles are joined by a normal spring `Kn = MOE A / L0`
/// (L0 = that segment's length). Every interior particle carries a rotational spring over
/// (previous, this, next) with
///
///     Ks = 2 E I / (L1 + L2)        (L1, L2: its two segments; = E I / L when uniform)
///
/// which is E I / L (docs/method.md section 3.4) for a uniform chain. Why the mean of the arms: the
/// spring lumps the bending energy of its tributary length (L1 + L2)/2, where the curvature is
/// kappa = theta / ((L1 + L2)/2), so E I kappa^2 (L1 + L2)/4 = Ks theta^2 / 2. Alternatively
/// `kb` > 0 gives the paper's calibrated form `Ks = kb * MOE` at every interior particle
/// (kb [m^3] belongs to the spacing it was calibrated for: use it with uniform chains).
///
/// Discretisation error of the uniform chain with Ks = E I / L (a closed form, used by the
/// tests): the chain is statically the continuum beam with the curvature lumped at the
/// nodes, so by virtual work its deflection is the trapezoidal rule applied to
/// integral(M m / E I). For a piecewise-linear M m (nodal loads, the point of interest a node)
/// the rule's error gives exactly
///
///     delta_chain = delta_EB + (L^2 / (6 E I)) * integral(V v dx)
///
/// (V, v: shear forces of the load and of the unit virtual load): 1 + 2/n^2 for a mid-span
/// load, 1 + (36/23)/n^2 for four-point bending at the third points (n segments over the span).
///
/// **Masses.** density x volume with tributary lengths: each particle gets rho A (L1 + L2)/2,
/// the end particles half a segment. The member's total mass is rho A length exactly.
///
/// **Where the particles go.** Particles are placed at the member's ends and at every point
/// of `through` (nail positions, load points, where another member meets this one): a nail
/// or a joint is a spring between two particles, so the particles must exist where the
/// springs go. Between consecutive such stations the chain is subdivided into equal segments,
/// the fewest that are no longer than `spacing` (or, with `segments` instead, the member is
/// cut into that many equal segments and every `through` point must be one of the nodes).
/// The design alternative, splitting an existing chain when a nail is added later, would need
/// spring removal and re-parametrisation in the model; placing the particles up front is
/// simpler and cannot leave a stale spring behind.
///
/// **Joints and shared particles.** `start_node` / `end_node` reuse an existing particle as the
/// member's first / last particle (it must sit at `start` / `end`): two members sharing a
/// particle meet in a pin (no rotational spring is added across members). For a frame joint
/// with its own law (column to sill with a metal fastener), build both members with their
/// own particles at the joint (put the joint point in the other member's `through`) and add
/// the joint spring between `column.first()` and `sill.node_at(point)` (laws/frame_joint.hpp).
/// A reused particle receives this member's tributary mass in addition to its own.
///
/// Planar (D = 2), like the rotational spring; the same chain in a 3-D model's plane, with
/// 3-D bending and torsion springs, is add_frame_member_3d (build/planar_member_3d.hpp,
/// which shares detail::frame_member_chain). Errors are std::invalid_argument naming the
/// offending value and what was expected.

#include "../detail/require.hpp"
#include "../kinematics/angular.hpp"
#include "../kinematics/axial.hpp"
#include "../laws/linear.hpp"
#include "../math/vector.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace edem::build {

/// "No particle": the value of an unset particle index.
inline constexpr index_t no_node = -1;

/// Rectangular cross-section b x h.
template <class S>
struct rectangular_section {
  S width;  ///< m, b (out of the model's plane)
  S depth;  ///< m, h (in the plane: the bending depth)

  [[nodiscard]] S area() const { return width * depth; }                             ///< m^2
  [[nodiscard]] S inertia() const { return width * depth * depth * depth / S(12); }  ///< m^4
};

/// What to build. Set exactly one of `spacing` and `segments`.
template <class S>
struct frame_member_spec {
  vec<S, 2> start = vec<S, 2>::Zero();  ///< m, first end of the member axis
  vec<S, 2> end = vec<S, 2>::Zero();    ///< m, second end of the member axis
  S width = S(0);                       ///< m, section width b (out of plane)
  S depth = S(0);                       ///< m, section depth h (in plane, bending)
  S moe = S(0);                         ///< Pa, modulus of elasticity E
  S density = S(0);                     ///< kg/m^3
  S spacing = S(0);                     ///< m, largest particle spacing (0: use `segments`)
  int segments = 0;                     ///< number of equal segments (0: use `spacing`)
  S kb = S(0);                     ///< m^3, calibrated Ks = kb * MOE; 0: Ks = 2 E I / (L1 + L2)
  std::vector<vec<S, 2>> through;  ///< m, points on the axis that must be particles
  index_t start_node = no_node;    ///< existing particle to use as the first node
  index_t end_node = no_node;      ///< existing particle to use as the last node
  S tolerance = S(1e-6);           ///< m, how far a `through` point or reused particle may be off
};

/// What was built. Indices of springs refer to the model's stores of the two spring types.
template <class S>
struct frame_member {
  std::vector<index_t> nodes;                   ///< particles from start to end
  std::vector<S> stations;                      ///< m, distance of each node from `start`
  std::vector<std::size_t> normal_springs;      ///< segment k joins nodes[k], nodes[k+1]
  std::vector<std::size_t> rotational_springs;  ///< spring k has vertex nodes[k+1]
  std::vector<S> kn;                            ///< N/m, stiffness of each normal spring
  std::vector<S> ks;                            ///< N m/rad, stiffness of each rotational spring
  rectangular_section<S> section{};             ///< m
  S moe{};                                      ///< Pa
  S density{};                                  ///< kg/m^3
  S length{};                                   ///< m
  S mass{};                                     ///< kg, rho A length (added to the particles)
  vec<S, 2> start = vec<S, 2>::Zero();          ///< m
  vec<S, 2> axis = vec<S, 2>::Zero();           ///< -, unit vector from start to end

  [[nodiscard]] S area() const { return section.area(); }        ///< m^2
  [[nodiscard]] S inertia() const { return section.inertia(); }  ///< m^4
  [[nodiscard]] index_t first() const { return nodes.front(); }
  [[nodiscard]] index_t last() const { return nodes.back(); }
  [[nodiscard]] std::size_t segment_count() const { return normal_springs.size(); }

  /// The member's particle whose (initial) station point lies within `tol` [m] of `p`,
  /// or no_node. Uses the stations, not the current positions, so it works at any time.
  [[nodiscard]] index_t node_at(const vec<S, 2>& p, S tol = S(1e-6)) const {
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const vec<S, 2> q = start + stations[k] * axis;
      if ((q - p).norm() <= tol) return nodes[k];
    }
    return no_node;
  }
};

/// The points of `points` that lie on the segment from a to b (within `tol` [m]): e.g. the
/// nail positions a member must carry, to pass as its `through` points.
template <class S>
std::vector<vec<S, 2>> points_on_segment(const vec<S, 2>& a, const vec<S, 2>& b,
                                         const std::vector<vec<S, 2>>& points, S tol = S(1e-6)) {
  const S len = (b - a).norm();
  edem::detail::require(edem::detail::is_finite(len) && len > S(0), "segment length [m]", len,
                        "a length > 0 (a and b must differ)");
  const vec<S, 2> u = (b - a) / len;
  std::vector<vec<S, 2>> out;
  for (const auto& p : points) {
    const vec<S, 2> r = p - a;
    const S s = r.dot(u);
    if ((r - s * u).norm() <= tol && s >= -tol && s <= len + tol) out.push_back(p);
  }
  return out;
}

namespace detail {

/// Sorted, merged stations in [0, length] from the ends and the `through` points.
template <class S>
std::vector<S> member_stations(const frame_member_spec<S>& spec, const vec<S, 2>& axis, S length) {
  using edem::detail::require;
  std::vector<S> st{S(0), length};
  for (const auto& p : spec.through) {
    require(edem::detail::is_finite(p), "frame member through point [m]", p, "finite coordinates");
    const vec<S, 2> r = p - spec.start;
    const S s = r.dot(axis);
    const S off = (r - s * axis).norm();
    require(off <= spec.tolerance && s >= -spec.tolerance && s <= length + spec.tolerance,
            "frame member through point [m]", p,
            "a point on the member axis from " + edem::detail::show(spec.start) + " to " +
                edem::detail::show(spec.end) + " (within tolerance " +
                edem::detail::show(spec.tolerance) + " m; it is " + edem::detail::show(off) +
                " m off the axis at station " + edem::detail::show(s) + " m)");
    st.push_back(std::clamp(s, S(0), length));
  }
  std::sort(st.begin(), st.end());
  std::vector<S> merged;
  for (const S s : st)
    if (merged.empty() || s - merged.back() > spec.tolerance) merged.push_back(s);
  // a through point within tolerance of the far end is the far end
  merged.back() = length;
  return merged;
}

}  // namespace detail

namespace detail {

/// The chain of add_frame_member without its rotational springs: validation, stations,
/// particles (at place(plane point), each with node_fraction of its tributary mass) and
/// normal springs. The 2-D and the 3-D builders add their own bending springs to it.
template <class Normal, class Model, class Place>
frame_member<typename Model::scalar> frame_member_chain(
    Model& m, const frame_member_spec<typename Model::scalar>& spec, const Place& place,
    typename Model::scalar node_fraction) {
  using S = typename Model::scalar;
  using edem::detail::require;
  using edem::detail::require_positive;
  using edem::detail::show;
  using normal_params = typename Model::template store_type<Normal>::params_type;

  // ----- validation
  require(edem::detail::is_finite(spec.start), "frame member start [m]", spec.start,
          "finite coordinates");
  require(edem::detail::is_finite(spec.end), "frame member end [m]", spec.end,
          "finite coordinates");
  require_positive("frame member section width b [m]", spec.width);
  require_positive("frame member section depth h [m]", spec.depth);
  require_positive("frame member MOE [Pa]", spec.moe);
  require_positive("frame member density [kg/m^3]", spec.density);
  require_positive("frame member position tolerance [m]", spec.tolerance);
  const S length = (spec.end - spec.start).norm();
  require(edem::detail::is_finite(length) && length > spec.tolerance, "frame member length [m]",
          length, "a length > the position tolerance (start and end must differ)");
  require(edem::detail::is_finite(spec.kb) && spec.kb >= S(0), "frame member kb [m^3]", spec.kb,
          "a value >= 0 (0: Ks = E I / L)");
  const bool by_spacing = spec.spacing != S(0);
  const bool by_count = spec.segments != 0;
  require(by_spacing != by_count, "frame member spacing [m]", spec.spacing,
          "exactly one of spacing > 0 and segments > 0 (segments = " +
              std::to_string(spec.segments) + ")");
  if (by_spacing) {
    require_positive("frame member spacing [m]", spec.spacing);
    require(spec.spacing < length, "frame member spacing [m]", spec.spacing,
            "a spacing smaller than the member length " + show(length) +
                " m (a member needs at least two segments to carry bending)");
  } else {
    require(spec.segments >= 2, "frame member segments", spec.segments,
            "at least 2 (a member needs an interior particle to carry bending)");
  }
  auto check_reused = [&](index_t i, const vec<S, 2>& at, const char* what) {
    if (i == no_node) return;
    require(i >= 0 && i < m.particles().size(), what, i,
            "an existing particle index in [0, " + std::to_string(m.particles().size()) +
                ") or no_node");
    const S off = (m.particles().position(i) - place(at)).norm();
    require(off <= spec.tolerance, what, i,
            "a particle at " + show(place(at)) + " (it is at " + show(m.particles().position(i)) +
                ", " + show(off) + " m away)");
  };
  check_reused(spec.start_node, spec.start, "frame member start_node");
  check_reused(spec.end_node, spec.end, "frame member end_node");
  require(spec.start_node == no_node || spec.start_node != spec.end_node, "frame member end_node",
          spec.end_node, "a particle other than start_node");

  frame_member<S> out;
  out.section = {spec.width, spec.depth};
  out.moe = spec.moe;
  out.density = spec.density;
  out.length = length;
  out.start = spec.start;
  out.axis = (spec.end - spec.start) / length;

  // ----- stations
  const std::vector<S> key = detail::member_stations(spec, out.axis, length);
  std::vector<S>& st = out.stations;
  if (by_spacing) {
    st.push_back(S(0));
    for (std::size_t k = 0; k + 1 < key.size(); ++k) {
      const S span = key[k + 1] - key[k];
      using std::ceil;
      const S q = span / spec.spacing;
      const auto n = std::max<long>(1, static_cast<long>(ceil(q - S(1e-9) * q)));
      for (long j = 1; j < n; ++j)
        st.push_back(key[k] + span * static_cast<S>(j) / static_cast<S>(n));
      st.push_back(key[k + 1]);
    }
  } else {
    const int n = spec.segments;
    for (int j = 0; j <= n; ++j) st.push_back(length * static_cast<S>(j) / static_cast<S>(n));
    for (const S s : key) {
      const auto j =
          static_cast<long>(std::lround(static_cast<double>(s / length * static_cast<S>(n))));
      using std::abs;
      require(abs(st[static_cast<std::size_t>(j)] - s) <= spec.tolerance,
              "frame member through point station [m]", s,
              "a node of the " + std::to_string(n) + " equal segments (spacing " +
                  show(length / static_cast<S>(n)) +
                  " m); use `spacing` instead of `segments` to place particles there");
    }
  }
  const std::size_t n_nodes = st.size();

  // ----- particles
  const S A = out.section.area();
  const S rho_A = spec.density * A;
  out.nodes.resize(n_nodes);
  for (std::size_t k = 0; k < n_nodes; ++k) {
    const S left = k > 0 ? st[k] - st[k - 1] : S(0);
    const S right = k + 1 < n_nodes ? st[k + 1] - st[k] : S(0);
    const S mass = rho_A * (left + right) / S(2) * node_fraction;
    const index_t reuse = k == 0 ? spec.start_node : (k + 1 == n_nodes ? spec.end_node : no_node);
    if (reuse != no_node) {
      m.add_mass(reuse, mass);  // a reused end particle gets the tributary mass
      out.nodes[k] = reuse;
    } else {
      const vec<S, 2> pos =
          k + 1 == n_nodes ? vec<S, 2>(spec.end) : vec<S, 2>(spec.start + st[k] * out.axis);
      out.nodes[k] = m.add_particle(place(pos), mass);
    }
  }
  out.mass = rho_A * length;

  // ----- springs
  for (std::size_t k = 0; k + 1 < n_nodes; ++k) {
    const S L0 = st[k + 1] - st[k];
    const S kn = spec.moe * A / L0;
    out.kn.push_back(kn);
    out.normal_springs.push_back(
        m.template add<Normal>({out.nodes[k], out.nodes[k + 1]}, normal_params{kn}));
  }
  return out;
}

/// Ks of the chain's interior node k (1 <= k < nodes - 1): kb MOE, or 2 E I / (L1 + L2).
template <class S>
S frame_member_ks(const frame_member<S>& c, const frame_member_spec<S>& spec, std::size_t k) {
  const S arms = (c.stations[k] - c.stations[k - 1]) + (c.stations[k + 1] - c.stations[k]);
  return spec.kb > S(0) ? spec.kb * spec.moe : S(2) * spec.moe * c.inertia() / arms;
}

}  // namespace detail

/// Builds a frame member into model `m` (any edem::model<S, 2, ...> whose spring list
/// contains `Normal` and `Rotational`; their laws' params must be constructible from one
/// stiffness, `{k}`, as edem::linear's are). Throws std::invalid_argument on bad input.
template <class Normal = spring<axial, linear>, class Rotational = spring<angular, linear>,
          class Model>
frame_member<typename Model::scalar> add_frame_member(
    Model& m, const frame_member_spec<typename Model::scalar>& spec) {
  using S = typename Model::scalar;
  static_assert(Model::dim == 2,
                "edem::build::add_frame_member: frame members are planar (D == 2); in 3-D use "
                "add_frame_member_3d (build/planar_member_3d.hpp)");
  using rotational_params = typename Model::template store_type<Rotational>::params_type;
  frame_member<S> out =
      detail::frame_member_chain<Normal>(m, spec, [](const vec<S, 2>& p) { return p; }, S(1));
  for (std::size_t k = 1; k + 1 < out.nodes.size(); ++k) {
    const S ks = detail::frame_member_ks(out, spec, k);
    out.ks.push_back(ks);
    out.rotational_springs.push_back(m.template add<Rotational>(
        {out.nodes[k - 1], out.nodes[k], out.nodes[k + 1]}, rotational_params{ks}));
  }
  return out;
}

}  // namespace edem::build
