// SPDX-License-Identifier: MIT
#pragma once
/// The step's check for a non-finite state (docs/architecture.md section 3): each
/// integration block flags itself, and only a flagged step scans for the particle to name.

#include "../detail/require.hpp"
#include "particles.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace edem {

/// Thrown when positions become non-finite: names the step and the particle.
struct nonfinite_state : std::runtime_error {
  std::uint64_t step;
  index_t particle;
  nonfinite_state(std::uint64_t step_, index_t particle_, const std::string& what)
      : std::runtime_error(what), step(step_), particle(particle_) {}
};

namespace detail {

template <class S, int D>
class finite_check {
 public:
  void resize(std::size_t blocks) { m_block.assign(blocks, 0); }

  /// Flags block `block` if a position of particles [b, e) is not finite (after its
  /// integration; blocks are written by one thread each).
  void mark(const particle_set<S, D>& p, std::size_t block, std::size_t b, std::size_t e) {
    const S* x = p.x.data();
    bool finite = true;
    for (std::size_t r = b * D; r < e * D; ++r)
      if (!detail::is_finite(x[r])) {
        finite = false;
        break;
      }
    m_block[block] = !finite;
  }

  /// Throws nonfinite_state naming the first particle with a non-finite position, if a
  /// block was flagged or `also_flagged` (coordinates set after the integration).
  void check(const particle_set<S, D>& p, std::uint64_t step, bool also_flagged) const {
    const bool flagged = also_flagged || std::any_of(m_block.begin(), m_block.end(),
                                                     [](std::uint8_t f) { return f != 0; });
    if (!flagged) return;
    const auto& x = p.x;
    for (std::size_t r = 0; r < x.size(); ++r) {
      if (!detail::is_finite(x[r])) {
        const auto i = static_cast<index_t>(r / D);
        throw nonfinite_state(step, i,
                              "non-finite state in step " + std::to_string(step) + ": particle " +
                                  std::to_string(i) + " has position " +
                                  detail::show(p.position(i)) +
                                  " (the run is unstable or a law returned a non-finite "
                                  "force; check dt against stable_dt() and the parameters)");
      }
    }
  }

 private:
  std::vector<std::uint8_t> m_block;  ///< per particle block: a non-finite position
};

}  // namespace detail
}  // namespace edem
