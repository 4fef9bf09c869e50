// SPDX-License-Identifier: MIT
#pragma once
/// The contact phase of a model (docs/contact.md): particles with a contact radius that
/// touch and are not joined by an intact spring push apart by a normal spring-dashpot and
/// rub by Coulomb friction through a tangential spring with history (Cundall-Strack);
/// contact planes (the ground) do the same against a particle.
///
/// Per step: (1) rebuild the Verlet list when a particle has moved more than skin/2 since
/// the last build, when a spring has broken (the pair it joined may now touch) or when the
/// setup changed; histories of pairs that stay in the list carry over. (2) Each listed pair
/// computes its force from its own data only (in parallel), (3) each particle sums its
/// pairs' forces in list order (an index of each particle's pairs is built with the list),
/// then its planes' forces in plane order, in parallel over particles: the result does not
/// depend on the thread count, and (4) the model adds that force to each block of particles
/// with the body forces. The skin check of (1) is parallel too (an "any" over particles).

#include "../detail/parallel.hpp"
#include "../detail/require.hpp"
#include "../model/particles.hpp"
#include "contact_law.hpp"
#include "neighbor_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

namespace edem {

/// A contact plane: the half-space (x - point) . normal >= 0 is free; a particle whose
/// sphere crosses the plane is pushed back along the normal.
template <class S, int D>
struct contact_plane {
  vec<S, D> point;
  vec<S, D> normal;  ///< unit, pointing to the free side
  contact_params<S> params;
};

namespace detail {

EDEM_PARALLEL_NAMESPACE_BEGIN
template <class S, int D>
class contact_set {
 public:
  using vector = vec<S, D>;

  [[nodiscard]] bool active() const { return m_enabled; }

  void enable(const contact_params<S>& p, S skin, bool exclude_initial_overlaps) {
    validate_contact(p);
    require_non_negative("contact skin [m]", skin);
    m_exclude_initial = exclude_initial_overlaps;
    m_params = p;
    m_zeta = damping_ratio_from_restitution(p.restitution);
    m_skin = skin;
    m_enabled = true;
    m_stale = true;
  }

  void set_radius(std::size_t n_particles, index_t i, S r) {
    require_non_negative("contact radius [m]", r);
    if (m_radius.size() < n_particles) m_radius.resize(n_particles, S(0));
    m_radius[static_cast<std::size_t>(i)] = r;
    m_members_stale = true;
    m_stale = true;
  }

  void add_plane(const vector& point, const vector& normal, const contact_params<S>& p) {
    require(is_finite(point), "contact plane point [m]", point, "finite coordinates");
    require(is_finite(normal) && normal.norm() > S(0), "contact plane normal", normal,
            "a finite non-zero vector");
    validate_contact(p);
    m_planes.push_back({point, normal.normalized(), p});
    m_plane_zeta.push_back(damping_ratio_from_restitution(p.restitution));
    m_stale = true;
  }

  [[nodiscard]] const contact_params<S>& params() const { return m_params; }
  [[nodiscard]] S skin() const { return m_skin; }
  [[nodiscard]] const std::vector<contact_plane<S, D>>& planes() const { return m_planes; }
  /// Contact radius of particle i [m] (0: the particle takes no part in contact).
  [[nodiscard]] S radius(index_t i) const {
    const auto k = static_cast<std::size_t>(i);
    return k < m_radius.size() ? m_radius[k] : S(0);
  }
  /// The Verlet list: pairs within r_i + r_j + skin at its last build, sorted by (i, j).
  [[nodiscard]] const std::vector<contact_pair>& pairs() const { return m_pairs; }
  /// Tangential spring displacement of listed pair n [m] (D components).
  [[nodiscard]] vector history(std::size_t n) const {
    return Eigen::Map<const vector>(m_history.data() + n * D);
  }
  /// Force on the second particle of listed pair n [N] at the last step (zero apart).
  [[nodiscard]] vector pair_force(std::size_t n) const {
    return Eigen::Map<const vector>(m_pair_force.data() + n * D);
  }
  /// Pairs and plane contacts that touched at the last step.
  [[nodiscard]] std::size_t touching_pairs() const { return m_touching_pairs; }
  [[nodiscard]] std::size_t touching_planes() const { return m_touching_planes; }
  /// Verlet list builds so far.
  [[nodiscard]] std::uint64_t builds() const { return m_builds; }

  /// Highest circular frequency of one linear contact between the lightest contact
  /// particles, 2 sqrt(kn / m_min) [rad/s] (a chain of contacts); 0 without contact or
  /// with Hertzian contacts only (their stiffness grows with the overlap).
  template <class Particles>
  [[nodiscard]] S omega_estimate(const Particles& p) const {
    using std::sqrt;
    if (!m_enabled) return S(0);
    S k = m_params.normal == contact_normal::linear ? m_params.kn : S(0);
    for (const auto& pl : m_planes)
      if (pl.params.normal == contact_normal::linear) k = std::max(k, pl.params.kn);
    S m_min = std::numeric_limits<S>::infinity();
    for (std::size_t i = 0; i < m_radius.size() && i < p.mass.size(); ++i)
      if (m_radius[i] > S(0)) m_min = std::min(m_min, p.mass[i]);
    if (k == S(0) || !(m_min < std::numeric_limits<S>::infinity())) return S(0);
    return S(2) * sqrt(k / m_min);
  }

  /// The whole contact phase of one step: list, pair forces (on `threads` threads when
  /// there are at least `min_pairs` pairs), planes (see the top).
  template <class Stores>
  void compute(const particle_set<S, D>& p, const Stores& stores, std::size_t broken, S dt,
               int threads, std::size_t min_pairs) {
    if (!m_enabled) return;
    const std::size_t n = p.mass.size();
    if (m_radius.size() < n) {  // particles added since the last radius was set
      m_radius.resize(n, S(0));
      m_members_stale = true;
      m_stale = true;
    }
    const int member_threads = m_members.size() >= min_pairs ? threads : 1;
    if (m_stale || broken != m_broken_seen || moved_past_half_skin(p, member_threads))
      build(p, stores, broken);
    if (m_index_stale || m_force.size() != n * D) index_pairs(p);
    pair_forces(p, dt, m_pairs.size() >= min_pairs ? threads : 1);
    particle_forces(p, dt, member_threads);
  }

  /// Adds the contact forces of particles [b, e) to p.f.
  void add_to_block(particle_set<S, D>& p, std::size_t b, std::size_t e) const {
    if (!m_enabled || m_force.empty()) return;
    for (std::size_t r = b * D; r < e * D; ++r) p.f[r] += m_force[r];
  }

  /// Elastic energy stored in the contacts [J]: normal and tangential springs of the
  /// pairs and plane contacts that touch at the positions p.
  [[nodiscard]] S energy(const particle_set<S, D>& p) const {
    if (!m_enabled) return S(0);
    S e = S(0);
    for (std::size_t q = 0; q < m_pairs.size(); ++q) {
      const index_t i = m_pairs[q][0], j = m_pairs[q][1];
      const S delta = radius(i) + radius(j) - (p.position(j) - p.position(i)).norm();
      if (delta > S(0)) e += contact_energy(m_params, delta, history(q));
    }
    for (std::size_t a = 0; a < m_planes.size(); ++a)
      for (const index_t i : m_members) {
        const S delta = plane_overlap(m_planes[a], radius(i), p.position(i));
        if (delta > S(0)) e += contact_energy(m_planes[a].params, delta, plane_history(a, i));
      }
    return e;
  }

  /// The setup as numbers, for fingerprints: put(kind, particle, coordinate, value) with
  /// 'C' (the law and skin), 'r' (each radius > 0) and 'P' (each plane: point, normal, law).
  template <class Put>
  void describe(Put& put) const {
    if (!m_enabled) return;
    describe_law(put, m_params);
    put('C', index_t(-1), 5, m_skin);
    put('C', index_t(-1), 7, m_exclude_initial ? S(1) : S(0));
    for (std::size_t i = 0; i < m_radius.size(); ++i)
      if (m_radius[i] > S(0)) put('r', static_cast<index_t>(i), 0, m_radius[i]);
    for (std::size_t a = 0; a < m_planes.size(); ++a) {
      for (int k = 0; k < D; ++k) put('P', static_cast<index_t>(a), k, m_planes[a].point[k]);
      for (int k = 0; k < D; ++k) put('P', static_cast<index_t>(a), D + k, m_planes[a].normal[k]);
      describe_law(put, m_planes[a].params);
    }
  }

  /// The mutable state a checkpoint saves: the Verlet list with its histories, the plane
  /// histories, the positions of the last build, the fracture count it saw and the build
  /// count. Everything else is setup (describe) or recomputed by every step.
  struct saved_state {
    std::vector<index_t> pairs;  ///< 2 per listed pair
    std::vector<S> history;      ///< D per listed pair [m]
    std::vector<S> plane_history;
    std::vector<S> x_built;
    std::uint64_t broken_seen = 0;
    std::uint64_t builds = 0;
    std::uint8_t stale = 1;
  };
  [[nodiscard]] saved_state save() const {
    saved_state s;
    for (const auto& q : m_pairs) s.pairs.insert(s.pairs.end(), q.begin(), q.end());
    s.history = m_history;
    s.plane_history = m_plane_history;
    s.x_built = m_x_built;
    s.broken_seen = m_broken_seen;
    s.builds = m_builds;
    s.stale = m_stale ? 1 : 0;
    return s;
  }
  /// Checks a saved state against this setup (n particles); throws std::invalid_argument
  /// naming the field. Nothing is changed.
  void check(const saved_state& s, std::size_t n) const {
    const std::size_t pairs = s.pairs.size() / 2;
    require(s.pairs.size() % 2 == 0, "contact pair entries", s.pairs.size(), "an even count");
    require(s.history.size() == pairs * D, "contact histories", s.history.size(),
            std::to_string(pairs * D) + " (D per pair)");
    for (std::size_t q = 0; q < pairs; ++q) {
      const index_t i = s.pairs[2 * q], j = s.pairs[2 * q + 1];
      require(i >= 0 && j > i && static_cast<std::size_t>(j) < n, "contact pair", j,
              "0 <= i < j < " + std::to_string(n));
      require(q == 0 || std::array<index_t, 2>{s.pairs[2 * q - 2], s.pairs[2 * q - 1]} <
                            std::array<index_t, 2>{i, j},
              "contact pair order at entry", q, "pairs sorted by (i, j), none twice");
    }
    require(s.stale <= 1, "contact stale flag", static_cast<int>(s.stale), "0 or 1");
    if (s.stale) return;  // the next step rebuilds everything from the positions
    require(s.plane_history.size() == m_planes.size() * n * D, "contact plane histories",
            s.plane_history.size(), std::to_string(m_planes.size() * n * D));
    require(s.x_built.size() == n * D, "contact build positions", s.x_built.size(),
            std::to_string(n * D));
    for (const S v : s.history) require_finite("contact history [m]", v);
    for (const S v : s.plane_history) require_finite("contact plane history [m]", v);
    for (const S v : s.x_built) require_finite("contact build position [m]", v);
  }
  /// Restores a state that passed check() (n particles).
  void restore(saved_state s, std::size_t n) {
    m_pairs.resize(s.pairs.size() / 2);
    for (std::size_t q = 0; q < m_pairs.size(); ++q)
      m_pairs[q] = {s.pairs[2 * q], s.pairs[2 * q + 1]};
    m_history = std::move(s.history);
    m_plane_history = std::move(s.plane_history);
    m_x_built = std::move(s.x_built);
    m_broken_seen = static_cast<std::size_t>(s.broken_seen);
    m_builds = s.builds;
    m_stale = s.stale != 0;
    m_pair_force.assign(m_pairs.size() * D, S(0));
    m_radius.resize(std::max(m_radius.size(), n), S(0));
    rebuild_members();
    m_index_stale = true;
  }

  /// A particle's mass changed: the cached effective masses and dashpots are recomputed
  /// before the next forces (the list itself stays).
  void masses_changed() { m_index_stale = true; }

 private:
  template <class Put>
  static void describe_law(Put& put, const contact_params<S>& c) {
    put('C', index_t(-1), 0, static_cast<S>(c.normal == contact_normal::hertz ? 1 : 0));
    put('C', index_t(-1), 1, c.kn);
    put('C', index_t(-1), 2, c.restitution);
    put('C', index_t(-1), 3, c.friction);
    put('C', index_t(-1), 4, c.tangential_stiffness_ratio);
    put('C', index_t(-1), 6, c.tangential_damping_ratio);
  }
  void rebuild_members() {
    m_members.clear();
    for (std::size_t i = 0; i < m_radius.size(); ++i)
      if (m_radius[i] > S(0)) m_members.push_back(static_cast<index_t>(i));
    m_members_stale = false;
  }

  static S contact_energy(const contact_params<S>& c, S delta, const vector& xi) {
    const S kt = c.tangential_stiffness_ratio * normal_force(c, S(0), S(1), delta, S(0)).stiffness;
    return normal_energy(c, delta) + kt * xi.squaredNorm() / S(2);
  }
  /// Overlap of a sphere of radius r at x with the plane (> 0: touching) [m].
  static S plane_overlap(const contact_plane<S, D>& pl, S r, const vector& x) {
    return r - (x - pl.point).dot(pl.normal);
  }
  vector plane_history(std::size_t a, index_t i) const {
    return Eigen::Map<const vector>(m_plane_history.data() +
                                    (static_cast<std::size_t>(i) * m_planes.size() + a) * D);
  }

  /// Whether any particle moved more than skin/2 since the list was built (an "any" over
  /// the particles: the same answer on any thread count).
  bool moved_past_half_skin(const particle_set<S, D>& p, [[maybe_unused]] int threads) const {
    const S limit = m_skin * m_skin / S(4);
    const auto count = static_cast<std::ptrdiff_t>(m_members.size());
    bool moved = false;
    EDEM_OMP(omp parallel for num_threads(threads) schedule(static) reduction(|| : moved))
    for (std::ptrdiff_t s = 0; s < count; ++s) {
      const auto i = static_cast<std::size_t>(m_members[static_cast<std::size_t>(s)]);
      S d2 = S(0);
      for (std::size_t k = 0; k < D; ++k) {
        const S d = p.x[i * D + k] - m_x_built[i * D + k];
        d2 += d * d;
      }
      moved = moved || d2 > limit;
    }
    return moved;
  }

  template <class Stores>
  void build(const particle_set<S, D>& p, const Stores& stores, std::size_t broken) {
    if (m_members_stale) rebuild_members();
    // plane histories are per particle: a change in the particle or plane count (setup,
    // not the step) starts them from zero
    if (m_plane_history.size() != m_planes.size() * m_radius.size() * D)
      m_plane_history.assign(m_planes.size() * m_radius.size() * D, S(0));
    // pairs joined by an intact spring of any type do not touch
    m_joined.clear();
    std::apply(
        [&](const auto&... st) {
          (
              [&](const auto& s) {
                for (std::size_t k = 0; k < s.size(); ++k) {
                  if (s.broken[k]) continue;
                  const auto& nd = s.nodes[k];
                  for (std::size_t a = 0; a < nd.size(); ++a)
                    for (std::size_t b = a + 1; b < nd.size(); ++b)
                      m_joined.push_back(key(nd[a], nd[b]));
                }
              }(st),
              ...);
        },
        stores);
    std::sort(m_joined.begin(), m_joined.end());
    m_joined.erase(std::unique(m_joined.begin(), m_joined.end()), m_joined.end());
    const auto joined = [&](index_t i, index_t j) {
      if (m_exclude_initial) {  // overlapping where they were built: never in contact
        S d2 = S(0);
        for (std::size_t k = 0; k < D; ++k) {
          const S d =
              p.x0[static_cast<std::size_t>(j) * D + k] - p.x0[static_cast<std::size_t>(i) * D + k];
          d2 += d * d;
        }
        const S reach = radius(i) + radius(j);
        if (d2 < reach * reach) return true;
      }
      return std::binary_search(m_joined.begin(), m_joined.end(), key(i, j));
    };
    m_new_pairs.clear();
    m_grid.build(p.x, m_radius, m_members, m_skin, joined, m_new_pairs);
    // carry the histories of pairs still listed (both lists sorted by (i, j))
    m_new_history.assign(m_new_pairs.size() * D, S(0));
    std::size_t old = 0;
    for (std::size_t q = 0; q < m_new_pairs.size(); ++q) {
      while (old < m_pairs.size() && m_pairs[old] < m_new_pairs[q]) ++old;
      if (old < m_pairs.size() && m_pairs[old] == m_new_pairs[q])
        for (std::size_t k = 0; k < D; ++k) m_new_history[q * D + k] = m_history[old * D + k];
    }
    m_pairs.swap(m_new_pairs);
    m_history.swap(m_new_history);
    m_pair_force.assign(m_pairs.size() * D, S(0));
    m_index_stale = true;
    m_x_built = p.x;
    m_broken_seen = broken;
    m_stale = false;
    ++m_builds;
  }

  /// After a build, a restore or a mass change: each particle's pairs in list order
  /// (counting sort by particle, q ascending) for particle_forces; per pair its effective
  /// mass and (linear law) normal dashpot, per particle and plane the dashpot; the forces
  /// zeroed (none stale on a particle that left the members).
  void index_pairs(const particle_set<S, D>& p) {
    const std::size_t n = p.mass.size();
    m_incident_start.assign(n + 1, 0);
    for (const auto& q : m_pairs) {
      ++m_incident_start[static_cast<std::size_t>(q[0]) + 1];
      ++m_incident_start[static_cast<std::size_t>(q[1]) + 1];
    }
    for (std::size_t i = 0; i < n; ++i) m_incident_start[i + 1] += m_incident_start[i];
    m_incident.resize(m_pairs.size() * 2);
    m_fill.assign(m_incident_start.begin(), m_incident_start.end() - 1);
    m_pair_meff.resize(m_pairs.size());
    m_pair_damping.resize(m_pairs.size());
    for (std::size_t q = 0; q < m_pairs.size(); ++q) {
      const auto ii = static_cast<std::size_t>(m_pairs[q][0]);
      const auto jj = static_cast<std::size_t>(m_pairs[q][1]);
      m_incident[m_fill[ii]++] = q * 2;      // i: -F
      m_incident[m_fill[jj]++] = q * 2 + 1;  // j: +F
      m_pair_meff[q] = p.mass[ii] * p.mass[jj] / (p.mass[ii] + p.mass[jj]);
      m_pair_damping[q] = linear_normal_damping(m_params, m_zeta, m_pair_meff[q]);
    }
    const std::size_t planes = m_planes.size();
    m_plane_damping.assign(n * planes, S(0));
    for (const index_t i : m_members)
      for (std::size_t a = 0; a < planes; ++a)
        m_plane_damping[static_cast<std::size_t>(i) * planes + a] = linear_normal_damping(
            m_planes[a].params, m_plane_zeta[a], p.mass[static_cast<std::size_t>(i)]);
    m_force.assign(n * D, S(0));
    m_index_stale = false;
  }

  static std::uint64_t key(index_t a, index_t b) {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b));
    const auto hi = static_cast<std::uint64_t>(std::max(a, b));
    return (lo << 32) | hi;
  }

  /// Force on the particle of a contact [N] from the normal n (from the other body to
  /// it), overlap delta, relative velocity u (of it against the other) and its tangential
  /// history xi, updated in place (Cundall-Strack; docs/contact.md section 2).
  /// c_linear: the linear law's normal dashpot for this m_eff (linear_normal_damping),
  /// cached per pair and plane contact.
  static vector contact_force(const contact_params<S>& c, S zeta, S m_eff, S c_linear, S delta,
                              const vector& n, const vector& u, S dt, S* xi_data) {
    using std::sqrt;
    Eigen::Map<vector> xi(xi_data);
    const S un = u.dot(n);
    const auto nr = c.normal == contact_normal::linear
                        ? normal_response<S>{c.kn * delta - c_linear * un, c.kn, c_linear}
                        : normal_force(c, zeta, m_eff, delta, un);
    const vector ut = u - un * n;
    // keep the spring in the tangent plane as the contact turns, with its length (squared
    // lengths: one square root; none for a new contact)
    const S len2 = xi.squaredNorm();
    if (len2 > S(0)) {
      xi -= xi.dot(n) * n;
      const S now2 = xi.squaredNorm();
      if (now2 > S(0)) xi *= sqrt(len2 / now2);
    }
    xi += ut * dt;
    const S kt = c.tangential_stiffness_ratio * nr.stiffness;
    const S ct = c.tangential_damping_ratio * nr.damping;
    vector ft = -kt * xi - ct * ut;
    const S limit = c.friction * std::max(nr.force, S(0));
    const S ft2 = ft.squaredNorm();
    if (ft2 > limit * limit) {  // sliding: the force on the cone, the spring at its length
      ft *= limit / sqrt(ft2);
      if (kt > S(0)) xi = -(ft + ct * ut) / kt;
    }
    return nr.force * n + ft;
  }

  void pair_forces(const particle_set<S, D>& p, S dt, [[maybe_unused]] int threads) {
    const auto count = static_cast<std::ptrdiff_t>(m_pairs.size());
    std::size_t touching = 0;
    EDEM_OMP(omp parallel for num_threads(threads) schedule(static) reduction(+ : touching))
    for (std::ptrdiff_t s = 0; s < count; ++s) {
      const auto q = static_cast<std::size_t>(s);
      const index_t i = m_pairs[q][0], j = m_pairs[q][1];
      const vector d = p.position(j) - p.position(i);
      const S d2 = d.squaredNorm();
      const S reach = m_radius[static_cast<std::size_t>(i)] + m_radius[static_cast<std::size_t>(j)];
      Eigen::Map<vector> out(m_pair_force.data() + q * D);
      if (!(d2 < reach * reach) || d2 == S(0)) {  // apart (listed within the skin)
        out.setZero();
        Eigen::Map<vector>(m_history.data() + q * D).setZero();
        continue;
      }
      ++touching;
      using std::sqrt;
      const S dist = sqrt(d2);
      out = contact_force(m_params, m_zeta, m_pair_meff[q], m_pair_damping[q], reach - dist,
                          vector(d * (S(1) / dist)),
                          vector(p.velocity(j) - p.velocity(i)), dt, m_history.data() + q * D);
    }
    m_touching_pairs = touching;
  }

  /// Particle by particle, in parallel: its pairs' forces in list order (the second
  /// particle of a pair gets +F, the first -F), then its planes' in plane order; so the same
  /// bits on any thread count.
  void particle_forces(const particle_set<S, D>& p, S dt, [[maybe_unused]] int threads) {
    std::size_t touching = 0;
    const std::size_t planes = m_planes.size();
    const auto count = static_cast<std::ptrdiff_t>(m_members.size());
    // one thread: the pairs scattered in list order, the same sums as the gather below
    // (each particle's contributions arrive in the same order) without its indirection
    const bool scatter = threads <= 1;
    if (scatter) {
      for (const index_t i : m_members)
        for (std::size_t k = 0; k < D; ++k) m_force[static_cast<std::size_t>(i) * D + k] = S(0);
      for (std::size_t q = 0; q < m_pairs.size(); ++q) {
        const auto i = static_cast<std::size_t>(m_pairs[q][0]);
        const auto j = static_cast<std::size_t>(m_pairs[q][1]);
        for (std::size_t k = 0; k < D; ++k) {
          m_force[j * D + k] += m_pair_force[q * D + k];
          m_force[i * D + k] -= m_pair_force[q * D + k];
        }
      }
    }
    EDEM_OMP(omp parallel for num_threads(threads) schedule(static) reduction(+ : touching))
    for (std::ptrdiff_t s = 0; s < count; ++s) {
      const index_t i = m_members[static_cast<std::size_t>(s)];
      const auto ii = static_cast<std::size_t>(i);
      std::array<S, D> sum{};
      if (scatter)
        for (std::size_t k = 0; k < D; ++k) sum[k] = m_force[ii * D + k];
      else
        for (std::size_t e = m_incident_start[ii]; e < m_incident_start[ii + 1]; ++e) {
          const std::size_t q = m_incident[e] >> 1;
          const S* fq = m_pair_force.data() + q * D;
          if (m_incident[e] & 1U) {
            for (std::size_t k = 0; k < D; ++k) sum[k] += fq[k];
          } else {
            for (std::size_t k = 0; k < D; ++k) sum[k] -= fq[k];
          }
        }
      if (planes > 0) {
        const vector x = p.position(i);
        const S r = m_radius[ii];
        for (std::size_t a = 0; a < planes; ++a) {
          const auto& pl = m_planes[a];
          S* xi = m_plane_history.data() + (ii * planes + a) * D;
          const S delta = plane_overlap(pl, r, x);
          if (!(delta > S(0))) {
            for (std::size_t k = 0; k < D; ++k) xi[k] = S(0);  // apart: forgets its history
            continue;
          }
          ++touching;
          const vector f =
              contact_force(pl.params, m_plane_zeta[a], p.mass[ii], m_plane_damping[ii * planes + a],
                            delta, pl.normal, p.velocity(i), dt, xi);
          for (std::size_t k = 0; k < D; ++k) sum[k] += f[static_cast<int>(k)];
        }
      }
      for (std::size_t k = 0; k < D; ++k) m_force[ii * D + k] = sum[k];
    }
    m_touching_planes = touching;
  }

  bool m_enabled = false;
  bool m_exclude_initial = false;  ///< pairs overlapping at x0 never touch
  bool m_stale = true;             ///< rebuild the list at the next step
  bool m_members_stale = true;     ///< a radius changed
  contact_params<S> m_params{};
  S m_zeta{};
  S m_skin{};
  std::vector<S> m_radius;
  std::vector<index_t> m_members;  ///< particles with a radius > 0, ascending
  std::vector<contact_plane<S, D>> m_planes;
  std::vector<S> m_plane_zeta;
  std::vector<S> m_plane_history;  ///< per particle, per plane, D: tangential springs [m]
  std::vector<contact_pair> m_pairs, m_new_pairs;
  std::vector<S> m_history, m_new_history;  ///< per pair, D: tangential springs [m]
  std::vector<S> m_pair_force;              ///< per pair, D: force on the second particle [N]
  std::vector<S> m_force;                   ///< per particle, D: contact force [N]
  /// per particle, its entries in m_incident: [start[i], start[i + 1])
  std::vector<std::size_t> m_incident_start, m_fill;
  std::vector<std::size_t> m_incident;  ///< 2 q + 1 (its pair q's second particle) or 2 q
  std::vector<S> m_pair_meff;           ///< per pair, kg: m_i m_j / (m_i + m_j)
  std::vector<S> m_pair_damping;        ///< per pair, N s/m: the linear law's normal dashpot
  std::vector<S> m_plane_damping;       ///< per particle and plane, N s/m: the same
  bool m_index_stale = true;            ///< index_pairs before the next forces
  std::vector<S> m_x_built;                 ///< positions at the last build
  std::vector<std::uint64_t> m_joined;      ///< pairs joined by an intact spring
  std::size_t m_broken_seen = 0;
  std::size_t m_touching_pairs = 0, m_touching_planes = 0;
  std::uint64_t m_builds = 0;
  neighbor_grid<S, D> m_grid;
};
EDEM_PARALLEL_NAMESPACE_END

}  // namespace detail
}  // namespace edem
