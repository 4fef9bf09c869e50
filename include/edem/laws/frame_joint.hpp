// SPDX-License-Identifier: MIT
#pragma once
/// Frame joint (column to sill/beam with a metal fastener) as two linked springs,
/// docs/method.md sections 3.8 and 4: a pentalinear spring along the member and a linear (or
/// trilinear) spring across it, both in the joint's local axes, removed together on fracture.
///
///     using joint_axial = edem::spring<edem::axial_component, edem::pentalinear>;
///     using joint_shear = edem::spring<edem::shear_component, edem::breakable<edem::linear>>;
///     edem::frame_joints<wall, joint_axial, joint_shear> joints(m);
///     joints.add(sill_node, column_node, {0.0, 1.0}, edem::paper::c120<double>(), {k_shear});
///     m.run(steps, joints);            // the linker as the observer, or, to record too:
///     edem::fracture_recorder<double> rec;
///     auto observer = joints.then(rec);  // forwards every event, partners' included
///     m.run(steps, observer);
///
/// Why two springs: each component has its own scalar law, and the spring store's kernel is
/// scalar (one deformation, one force); two stores keep the hot loop unchanged.
///
/// **Linking rule: when either component's law breaks, the whole joint is removed** (both
/// springs): the paper removes "the spring elements connecting the relating two elements"
/// when the deformation reaches D3 (its Eq. 7, docs/method.md section 4), i.e. the fastener is
/// gone in every direction. With the usual choice (pentalinear axial, linear shear) the joint
/// fails when the tension elongation reaches D3, which also removes the shear component; a
/// trilinear shear component breaking at its D3 likewise removes the axial one (and with it
/// the compression bearing: a simplification the paper makes too).
///
/// **Until the model has a fracture-link hook**, `frame_joints` does the linking as an
/// observer: on the fracture event of one component it tombstones the partner in the same
/// step's bookkeeping (broken = 1, force = 0), so from the next step on neither carries
/// force, and it reports the partner's removal as a fracture_event (`partner_events`, and to
/// a chained observer). Limitations of the stopgap: model::broken_count() does not count the
/// partners; and both component laws must declare `can_break`, which states that their
/// springs get removed: hence `breakable<linear>` for a linear component (breakable.hpp;
/// enforced by a static_assert). The store itself honours the broken flag for every law.
/// The hook proposed for the model (a link list consulted in fracture_bookkeeping, and a store
/// that checks the broken flag whenever a spring can be removed from outside) makes this
/// observer unnecessary.
///
/// The partner's fracture_event: `deformation` is its deformation at the end of the step
/// (positions after the update), `force_before` the force it carried in that step.

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "../kinematics/local_axes.hpp"
#include "../model/events.hpp"
#include "breakable.hpp"

#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace edem {

/// The two springs of one frame joint: indices in their stores.
struct frame_joint {
  std::size_t axial;  ///< index in the axial component's store
  std::size_t shear;  ///< index in the shear component's store
};

/// Builder and fracture linker of frame joints of the spring types `AxialSpring`
/// (kinematics axial_component) and `ShearSpring` (kinematics shear_component).
template <class Model, class AxialSpring, class ShearSpring>
class frame_joints {
  static_assert(std::is_same_v<typename AxialSpring::kinematics, axial_component>,
                "edem::frame_joints: AxialSpring must use edem::axial_component kinematics");
  static_assert(std::is_same_v<typename ShearSpring::kinematics, shear_component>,
                "edem::frame_joints: ShearSpring must use edem::shear_component kinematics");
  static_assert(AxialSpring::law::can_break && ShearSpring::law::can_break,
                "edem::frame_joints: both component laws must be declared able to break (a "
                "component is removed when its partner breaks): wrap a law that cannot, e.g. "
                "edem::breakable<edem::linear>");

 public:
  using scalar = typename Model::scalar;
  static constexpr int dim = Model::dim;
  using vector = vec<scalar, dim>;
  using axial_params = typename Model::template store_type<AxialSpring>::params_type;
  using shear_params = typename Model::template store_type<ShearSpring>::params_type;
  static constexpr std::size_t axial_store = Model::template store_index<AxialSpring>;
  static constexpr std::size_t shear_store = Model::template store_index<ShearSpring>;
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

  explicit frame_joints(Model& m) : m_model(&m) {}

  /// Adds a joint between nodes i and j (current positions give s0 = x_j - x_i) with the
  /// member axis `axis` (any length; in 2-D the shear direction is perp(axis)).
  frame_joint add(index_t i, index_t j, const vector& axis, const axial_params& axial_p,
                  const shear_params& shear_p)
    requires(dim == 2)
  {
    const vector s0 = m_model->particles().position(j) - m_model->particles().position(i);
    const auto a = m_model->template add<AxialSpring>({i, j}, axial_p,
                                                      local_axes::axial<scalar, dim>(axis, s0));
    const auto s = m_model->template add<ShearSpring>({i, j}, shear_p,
                                                      local_axes::shear<scalar>(axis, s0));
    return link(a, s);
  }

  /// Links two springs added by hand (e.g. in 3-D with an explicit shear direction).
  frame_joint link(std::size_t axial_index, std::size_t shear_index) {
    const auto& as = m_model->template springs<AxialSpring>();
    const auto& ss = m_model->template springs<ShearSpring>();
    detail::require(axial_index < as.size(), "frame joint axial spring index", axial_index,
                    "an index in [0, " + std::to_string(as.size()) + ")");
    detail::require(shear_index < ss.size(), "frame joint shear spring index", shear_index,
                    "an index in [0, " + std::to_string(ss.size()) + ")");
    if (m_shear_of.size() <= axial_index) m_shear_of.resize(axial_index + 1, none);
    if (m_axial_of.size() <= shear_index) m_axial_of.resize(shear_index + 1, none);
    detail::require(m_shear_of[axial_index] == none, "frame joint axial spring (already linked)",
                    axial_index, "a spring not yet in a joint");
    detail::require(m_axial_of[shear_index] == none, "frame joint shear spring (already linked)",
                    shear_index, "a spring not yet in a joint");
    m_shear_of[axial_index] = shear_index;
    m_axial_of[shear_index] = axial_index;
    m_joints.push_back({axial_index, shear_index});
    return m_joints.back();
  }

  [[nodiscard]] const std::vector<frame_joint>& joints() const { return m_joints; }

  /// Removals of partner springs, in order (deformation = the partner's deformation at the
  /// end of the step; force_before = the force it carried in that step).
  std::vector<fracture_event<scalar>> partner_events;

  /// Observer entry point: breaks the partner of a broken component.
  void on_fracture(const Model&, const fracture_event<scalar>& e) { handle(e, nullptr); }

  /// An observer that links and then forwards every event (also the partners') to `next`.
  template <class Next>
  struct chained {
    frame_joints* joints;
    Next* next;
    void on_fracture(const Model& m, const fracture_event<scalar>& e) {
      forward(m, e);  // the component that broke, then its partner
      joints->handle(e, [&](const fracture_event<scalar>& pe) { forward(m, pe); });
    }
    void on_step(const Model& m) {
      if constexpr (requires { next->on_step(m); }) next->on_step(m);
    }

   private:
    void forward(const Model& m, const fracture_event<scalar>& ev) {
      if constexpr (requires { next->on_fracture(m, ev); }) next->on_fracture(m, ev);
    }
  };
  template <class Next>
  chained<Next> then(Next& next) {
    return {this, &next};
  }

 private:
  template <class Spring>
  bool tombstone(std::size_t k, fracture_event<scalar>& out) {
    auto& st = m_model->template springs<Spring>();
    if (st.broken[k]) return false;  // already gone (e.g. broke in the same step)
    using K = typename Spring::kinematics;
    st.broken[k] = 1;
    out.store = Model::template store_index<Spring>;
    out.spring = k;
    out.arity = 2;
    out.nodes[0] = st.nodes[k][0];
    out.nodes[1] = st.nodes[k][1];
    out.deformation =
        K::template measure<scalar, dim>(st.reference[k], st.gather(m_model->particles().x, k))
            .deformation;
    out.force_before = st.force[k];
    st.force[k] = scalar(0);
    return true;
  }

  template <class Forward>
  void handle(const fracture_event<scalar>& e, Forward forward) {
    fracture_event<scalar> pe;
    pe.step = e.step;
    pe.time = e.time;
    bool broke = false;
    // (`e.spring < x` would parse as the template edem::spring<...> here)
    const std::size_t k = e.spring;
    if (e.store == axial_store && m_shear_of.size() > k && m_shear_of[k] != none)
      broke = tombstone<ShearSpring>(m_shear_of[k], pe);
    else if (e.store == shear_store && m_axial_of.size() > k && m_axial_of[k] != none)
      broke = tombstone<AxialSpring>(m_axial_of[k], pe);
    if (!broke) return;
    partner_events.push_back(pe);
    if constexpr (!std::is_same_v<Forward, std::nullptr_t>) forward(pe);
  }

  Model* m_model;
  std::vector<std::size_t> m_shear_of;  ///< axial spring index -> shear spring index
  std::vector<std::size_t> m_axial_of;  ///< shear spring index -> axial spring index
  std::vector<frame_joint> m_joints;
};

}  // namespace edem
