// SPDX-License-Identifier: MIT
#pragma once
/// Frame joint (column to sill/beam with a metal fastener) as two linked springs,
/// docs/method.md sections 3.8 and 4: a pentalinear spring along the member and a linear (or
/// trilinear) spring across it, both in the joint's local axes, removed together on fracture.
///
///     using joint_axial = edem::spring<edem::axial_component, edem::pentalinear>;
///     using joint_shear = edem::spring<edem::shear_component, edem::linear>;
///     edem::frame_joints<wall, joint_axial, joint_shear> joints(m);
///     joints.add(sill_node, column_node, {0.0, 1.0}, edem::paper::c120<double>(), {k_shear});
///     m.run(steps);  // or with an observer: it gets both components' fracture events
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
/// The two springs are linked with model::link_fracture: the model removes the partner in
/// the same step's fracture bookkeeping, reports it as a fracture_event right after the
/// component that broke (deformation: the partner's at the end of the step; force_before:
/// the force it carried in that step) and counts it in broken_count(). A component's law
/// need not be able to break itself (the store honours the broken flag for every law).

#include "../concepts.hpp"
#include "../detail/require.hpp"
#include "../kinematics/local_axes.hpp"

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

/// Builder of frame joints of the spring types `AxialSpring`
/// (kinematics axial_component) and `ShearSpring` (kinematics shear_component).
template <class Model, class AxialSpring, class ShearSpring>
class frame_joints {
  static_assert(std::is_same_v<typename AxialSpring::kinematics, axial_component>,
                "edem::frame_joints: AxialSpring must use edem::axial_component kinematics");
  static_assert(std::is_same_v<typename ShearSpring::kinematics, shear_component>,
                "edem::frame_joints: ShearSpring must use edem::shear_component kinematics");

 public:
  using scalar = typename Model::scalar;
  static constexpr int dim = Model::dim;
  using vector = vec<scalar, dim>;
  using axial_params = typename Model::template store_type<AxialSpring>::params_type;
  using shear_params = typename Model::template store_type<ShearSpring>::params_type;
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

  explicit frame_joints(Model& m) : m_model(&m) {}

  /// Adds a joint between nodes i and j (current positions give s0 = x_j - x_i) with the
  /// member axis `axis` (any length; in 2-D the shear direction is perp(axis)).
  frame_joint add(index_t i, index_t j, const vector& axis, const axial_params& axial_p,
                  const shear_params& shear_p) requires(dim == 2) {
    const vector s0 = m_model->particles().position(j) - m_model->particles().position(i);
    const auto a = m_model->template add<AxialSpring>({i, j}, axial_p,
                                                      local_axes::axial<scalar, dim>(axis, s0));
    const auto s =
        m_model->template add<ShearSpring>({i, j}, shear_p, local_axes::shear<scalar>(axis, s0));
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
    m_model->template link_fracture<AxialSpring, ShearSpring>(axial_index, shear_index);
    m_joints.push_back({axial_index, shear_index});
    return m_joints.back();
  }

  [[nodiscard]] const std::vector<frame_joint>& joints() const { return m_joints; }

 private:
  Model* m_model;
  std::vector<std::size_t> m_shear_of;  ///< axial spring index -> shear spring index
  std::vector<std::size_t> m_axial_of;  ///< shear spring index -> axial spring index
  std::vector<frame_joint> m_joints;
};

}  // namespace edem
