// SPDX-License-Identifier: MIT
// A two-storey post-and-beam timber house in 3-D, 5.46 m x 5.46 m, shaken by two horizontal
// ground-motion components until it collapses: joints and walls fail, members fall and land
// on each other and on the ground (docs/members_3d.md section 4 has the model and its sources).
//
//   house_collapse [--pga-g A] [--seed N] [--duration-s T] [--record-x F --record-y F
//                  --format FMT [--units U]] [--out DIR] ...   (--help lists every option)
//
// Model. Columns on a 3 x 3 bay grid of 1.82 m (16 per storey, 2.7 m high, 105 mm square),
// beams on every grid line at the floor and the roof (105 x 180 mm), all 3-D members of
// build/member_3d.hpp (axis, torsion, bending about both section axes). Every member end is
// its own particle, joined to the column it meets by a fastener (slip kinematics, the CPT
// corner fastener of the paper's Table 2, tension side, in every direction) and by three
// rotational springs (torsion and the two bending axes) with a trilinear moment law; the
// four break together (fracture links). Column feet are anchored by the S-HD20 hold-down
// (Table 2) to fixed points and stand on the ground, a contact plane. Nailed plywood walls
// on some lines (an asymmetric plan) are by default equivalent diagonal braces whose law is
// the load-drift curve of edem's own 2-D shear wall (README, apparent angle), per metre of
// wall, with the pinched hysteresis; `--walls nailed` builds them instead as plywood panels
// in their planes (lattice and plate springs) nailed to the columns and beams by groups of
// CN50 nails (docs/members_3d.md section 4); floors and roof are stiff diaphragms (elastic
// diagonals) carrying their masses. Gravity first, to rest, then the two components.
// Contact: every particle of a member's interior and the columns' joint nodes carry a
// contact radius, so falling members land on the ground and on each other.
//
// Outputs in --out DIR (default results/house_collapse/):
//   drift.csv      time_s, ground accelerations x, y [m/s^2], storey 1 and 2 drifts in x
//                  and y [mm], mean roof height [m]
//   failures.csv   order, time_s, kind, particle, x_m, y_m, z_m
//   summary.json   the wall model, peak drifts per storey and direction, first failure, collapsed,
//                  collapse_time_s (the mean roof height below half its initial value),
//                  run figures (steps, steps per second, springs, contacts per step)
//   house.pvd + vtk/house_*.vtp  snapshots for ParaView: particles, springs (broken ones
//                  marked), touching contact pairs; with --walls nailed the panels' edges and
//                  the panel nodes whose nail spring broke (nail_broken)
//   sequence.svg   the house seen from the south (x-z) at six moments of the run
//   drift.svg      the storey drift histories
#include <edem_examples/cli.hpp>
#include <edem_examples/example_main.hpp>
#include <edem_examples/json.hpp>
#include <edem_examples/svg.hpp>

#include <edem/build/member_3d.hpp>
#include <edem/edem.hpp>
#include <edem/io/csv.hpp>
#include <edem/io/ground_motion.hpp>
#include <edem/io/vtk.hpp>
#include <edem/kinematics/frame_rotation.hpp>
#include <edem/loading/ground_motion.hpp>
#include <edem/loading/synthetic.hpp>
#include <edem/params/paper.hpp>
#include <edem/specimens/shear_wall.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace {

namespace ld = edem::loading;
namespace eio = edem::io;
namespace eb = edem::build;
using edem::index_t;
using v3 = edem::vec<double, 3>;

using rod = edem::spring<edem::axial, edem::linear>;  // member axes, arms, diaphragms
using twist = edem::spring<edem::member_torsion, edem::linear>;
using bend_y = edem::spring<edem::member_bending_y, edem::linear>;
using bend_z = edem::spring<edem::member_bending_z, edem::linear>;
using fastener = edem::spring<edem::slip, edem::trilinear>;  // joint translation, anchors
using joint_twist = edem::spring<edem::member_torsion, edem::trilinear>;
using joint_bend_y = edem::spring<edem::member_bending_y, edem::trilinear>;
using joint_bend_z = edem::spring<edem::member_bending_z, edem::trilinear>;
using wall_brace = edem::spring<edem::axial, edem::trilinear_with<edem::slip_pinching>>;
// --walls nailed: a group of CN50 nails between a panel node and a member node
using nail_group = edem::spring<edem::slip, edem::trilinear_with<edem::slip_pinching>>;
using house_model =
    edem::model<double, 3, edem::mass_proportional, edem::central_difference, rod, twist, bend_y,
                bend_z, fastener, joint_twist, joint_bend_y, joint_bend_z, wall_brace, nail_group>;

/// The settings of a run (each a command-line option).
struct house_options {
  double bay = 1.82, storey = 2.7;         // m
  double roof_kpa = 1.0, floor_kpa = 1.2;  // kN/m^2 of plan: seismic weights
  double joint_moment_kNm = 1.5;           // peak moment of the joint law [kN m]
  double joint_rotation = 0.05;            // rotation at the peak [rad]
  double pga_g = 2.0, duration = 10.0;     // the synthetic records
  double alpha = 1.0, settle_s = 1.0;      // 1/s mass-proportional damping; settling time
  double after_s = 3.0;                    // s after the record (or after collapse)
  double vtk_every_s = 0.1, sample_ms = 10.0, dt = 0.0;
  double contact_radius = 0.25;              // m, of every member axis node
  int seed = 1, column_segments = 4, beam_segments = 3;
  bool nailed_walls = false;  // --walls nailed: plywood panels nailed to the members
};

/// One end of a member at a joint: its own particle, and the frame nodes for the rotational
/// springs (the member's next axis node and its end segment's orientation particle).
struct member_end {
  index_t node, next, orientation;
};
member_end end_of(const eb::member_3d& m, bool at_end) {
  const std::size_t n = m.nodes.size();
  return at_end ? member_end{m.last(), m.nodes[n - 2], m.orientation.back()}
                : member_end{m.first(), m.nodes[1], m.orientation.front()};
}

struct house {
  house_model model;
  std::vector<eb::member_3d> members;
  std::vector<int> member_kind;  // 0 column, 1 beam
  std::vector<index_t> floor_nodes, roof_nodes, base_nodes;
  std::vector<std::size_t> wall_count;  // wall bays per storey (braces or panels)
  std::size_t nail_groups = 0;
  std::vector<std::array<index_t, 2>> panel_edges;  // --walls nailed: the lattices' edges
  double nails = 0;  // CN50 nails the groups stand for
  eb::member_3d_calibration<double> column_calibration{}, beam_calibration{};
  explicit house(double dt) : model(dt, {0.0}) {}
};

/// Column-to-member joint: fastener (the CPT corner fastener's tension side, or the S-HD20
/// hold-down's at the foot of a column that ends a wall) from the column's node to the
/// member's end particle, and torsion and bending springs between the column's frame at
/// that node and the member's end frame, all linked to break together.
void add_joint(house_model& m, const member_end& column, const member_end& other,
               const house_options& o, bool hold_down = false) {
  const auto f = m.add<fastener>(
      {column.node, other.node},
      edem::paper::tension_side(hold_down ? edem::paper::s_hd20() : edem::paper::cpt()));
  const double M = o.joint_moment_kNm * 1e3, r = o.joint_rotation;
  // trilinear moment-rotation: 40 % of the peak at r / 10, the peak at r, 70 % of it at 3 r
  const edem::trilinear::params<double> law{r / 10, 0.4 * M, r, M, 3 * r, 0.7 * M};
  const std::array<index_t, 5> nodes = {column.node, column.next, column.orientation, other.next,
                                        other.orientation};
  const auto t = m.add<joint_twist>(nodes, law);
  const auto y = m.add<joint_bend_y>(nodes, law);
  const auto z = m.add<joint_bend_z>(nodes, law);
  m.link_fracture<fastener, joint_twist>(f, t);
  m.link_fracture<fastener, joint_bend_y>(f, y);
  m.link_fracture<fastener, joint_bend_z>(f, z);
}

/// The equivalent brace of a nailed plywood wall of width w across a storey of height h,
/// from edem's 2-D shear wall (README, apparent angle, 0.9 m wide): 5.10 kN at 1/214 rad
/// (Py with K = 0.436 kN/mm over 2.5 m), Pmax 11.48 kN at 0.0463 rad, 0.8 Pmax at du
/// (130.4 mm / 2.5 m = 0.0522 rad), where the brace breaks. Per metre of wall, in the brace's
/// axis: d = drift w / L, N = P L / w.
edem::trilinear::params<double> brace_law(double w, double h) {
  const double L = std::hypot(w, h), per_m = w / 0.9;
  const double g1 = 5.10e3 / 436e3 / 2.5, g2 = 0.0463, g3 = 0.0522;
  const auto d = [&](double angle) { return angle * h * w / L; };
  const auto N = [&](double P) { return P * per_m * L / w; };
  return {d(g1), N(5.10e3), d(g2), N(11.48e3), d(g3), N(0.8 * 11.48e3)};
}

/// --walls nailed: the wall bay between two columns as a plywood panel in its plane (8.9 mm,
/// G 0.5 GPa, 550 kg/m^3: the paper's wall, shear_wall_params), a lattice whose grid lines
/// pass through the members' axis nodes, with plate springs out of its plane, nailed around
/// its edge to the columns, the beam above and the beam below (on the ground storey, to fixed
/// points: the foundation sill). Each nail spring stands for the CN50 nails at the paper's
/// 150 mm spacing along its share of the edge (a corner: of both edges): the CN50 envelope
/// (Table 1) with its loads times their count (share / 150 mm), and the pinched hysteresis.
/// One sheet per bay, no middle stud.
void add_nailed_wall(house& h, const house_options& o, const v3& origin, const v3& along,
                     const eb::member_3d& left, const eb::member_3d& right,
                     const eb::member_3d& top, const eb::member_3d* bottom) {
  auto& m = h.model;
  const edem::specimens::shear_wall_params paper_wall;  // its panel and nail spacing
  const double spacing = paper_wall.nail_spacing;  // m: perimeter / spacing nails
  eb::panel_spec<double> ps;
  ps.width = o.bay;
  ps.height = o.storey;
  ps.thickness = paper_wall.panel_thickness;
  ps.shear_modulus = paper_wall.panel_shear_modulus;
  ps.density = paper_wall.panel_density;
  ps.cell = std::max(o.bay, o.storey);  // the cells are the members' segments (through)
  for (std::size_t k = 0; k < top.nodes.size(); ++k)
    ps.through.push_back({o.bay * static_cast<double>(k) / static_cast<double>(top.nodes.size() - 1), 0.0});
  for (std::size_t k = 0; k < left.nodes.size(); ++k)
    ps.through.push_back({0.0, o.storey * static_cast<double>(k) / static_cast<double>(left.nodes.size() - 1)});
  const eb::placement_3d<double> where{origin, along, v3(0, 0, 1)};
  const auto sheet = eb::add_panel<rod>(m, ps, where);
  eb::add_plate_springs<bend_y, twist>(m, sheet, {});
  for (const auto* edges : {&sheet.horizontal_springs, &sheet.vertical_springs})
    for (const std::size_t k : *edges) h.panel_edges.push_back(m.springs<rod>().nodes[k]);
  const int nx = sheet.nx(), ny = sheet.ny();
  if (static_cast<std::size_t>(nx) + 1 != top.nodes.size() ||
      static_cast<std::size_t>(ny) + 1 != left.nodes.size())
    throw std::logic_error("house_collapse: a wall panel's grid is not the members' nodes");
  // one nail spring per edge node, for the nails on its share of the edge(s) it lies on (a
  // corner: both), to the member node at the same point; the bottom edge of the ground
  // storey's panels to fixed points (the sill), their corners to the column feet
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const bool side = i == 0 || i == nx, top_edge = j == ny, bottom_edge = j == 0;
      if (!side && !top_edge && !bottom_edge) continue;
      // its share of the edge(s): half the cells on either side along each
      const double length = (side ? sheet.tributary_y(j) : 0.0) +
                            (top_edge || bottom_edge ? sheet.tributary_x(i) : 0.0);
      const auto& column = i == 0 ? left : right;
      index_t frame;
      if (side) {
        frame = column.nodes[static_cast<std::size_t>(j)];
      } else if (top_edge) {
        frame = top.nodes[static_cast<std::size_t>(i)];
      } else if (bottom) {
        frame = bottom->nodes[static_cast<std::size_t>(i)];
      } else {
        frame = m.add_particle(m.particles().position(sheet.node(i, 0)), 1.0);
        m.fix(frame);
      }
      const index_t q = sheet.node(i, j);
      const double apart = (m.particles().position(q) - m.particles().position(frame)).norm();
      if (apart > 1e-9)
        throw std::logic_error("house_collapse: a wall panel node is " + std::to_string(apart) +
                               " m from its member node");
      // the CN50 envelope (Table 1) for length / spacing nails: loads times the count
      const double count = length / spacing;
      auto law = edem::paper::cn50<double>();
      law.p1 *= count;
      law.p2 *= count;
      law.p3 *= count;
      m.add<nail_group>({q, frame}, law);
      h.nails += count;
      ++h.nail_groups;
    }
}

std::unique_ptr<house> build_house(const house_options& o) {
  auto hp = std::make_unique<house>(o.dt > 0 ? o.dt : 1e-4);
  auto& m = hp->model;
  const int n = 4;  // grid lines each way
  const auto grid = [&](int i, int j, int level) {
    return v3(o.bay * i, o.bay * j, o.storey * level);
  };
  // sections: columns 105 x 105, beams 105 (y) x 180 (z) mm; E 9.6 GPa (Japanese sugi
  // E90-grade columns / E95 beams, rounded), G = E / 15, 400 kg/m^3
  const auto spec = [&](const v3& a, const v3& b, const v3& up, int segs, double depth) {
    eb::member_3d_spec<double> s;
    s.start = a;
    s.end = b;
    s.up = up;
    s.section = eb::rectangle_section_3d(0.105, depth);
    s.moe = 9.6e9;
    s.shear_modulus = 9.6e9 / 15;
    s.density = 400;
    s.segments = segs;
    return s;
  };
  // walls: (storey, direction 0 = along x, line, bay) on the plan's lines; asymmetric: the
  // south and west sides are walled more than the north and east
  struct wall {
    int level, dir, line, bay;
  };
  const std::vector<wall> walls = {
      {0, 0, 0, 0}, {0, 0, 0, 2}, {0, 0, 3, 1},  // storey 1, x-walls: south 2 bays, north 1
      {0, 1, 0, 0}, {0, 1, 0, 2}, {0, 1, 3, 1},  // storey 1, y-walls: west 2 bays, east 1
      {1, 0, 0, 1}, {1, 0, 3, 1},                // storey 2: one bay on each side
      {1, 1, 0, 1}, {1, 1, 3, 1}};
  // the columns at the ends of a wall bay get hold-downs (Japanese practice: the hardware
  // at a wall's end columns is sized for the wall's uplift, MLIT Notification 1460, 2000)
  std::map<std::array<int, 3>, bool> wall_end;
  for (const auto& w : walls) {
    wall_end[{w.dir == 0 ? w.bay : w.line, w.dir == 0 ? w.line : w.bay, w.level}] = true;
    wall_end[{w.dir == 0 ? w.bay + 1 : w.line, w.dir == 0 ? w.line : w.bay + 1, w.level}] = true;
  }
  std::map<std::array<int, 3>, member_end> column_top, column_foot;
  std::map<std::array<int, 3>, index_t> top_node;
  std::map<std::array<int, 3>, std::size_t> column_index;  // into hp->members
  std::map<std::array<int, 4>, std::size_t> beam_index;    // (level, dir, line, bay)
  for (int level = 0; level < 2; ++level)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        auto s =
            spec(grid(i, j, level), grid(i, j, level + 1), v3(1, 0, 0), o.column_segments, 0.105);
        const auto c = eb::add_member_3d<rod, twist, bend_y, bend_z>(m, s);
        hp->column_calibration = eb::calibrate(s);
        column_index[{i, j, level}] = hp->members.size();
        hp->members.push_back(c);
        hp->member_kind.push_back(0);
        column_top[{i, j, level}] = end_of(c, true);
        column_foot[{i, j, level}] = end_of(c, false);
        top_node[{i, j, level}] = c.last();
        if (level == 0) {  // anchored to a fixed point (S-HD20) and standing on the ground
          const index_t anchor = m.add_particle(grid(i, j, 0), 1.0);
          m.fix(anchor);
          m.add<fastener>({anchor, c.first()}, edem::paper::tension_side(edem::paper::s_hd20()));
          hp->base_nodes.push_back(c.first());
        } else {  // on the column below
          const auto below = column_top[{i, j, 0}];
          add_joint(m, below, end_of(c, false), o, wall_end.count({i, j, 1}) > 0);
        }
      }
  // beams on every grid line at each level, joined to the columns' tops
  for (int level = 0; level < 2; ++level)
    for (int dir = 0; dir < 2; ++dir)
      for (int line = 0; line < n; ++line)
        for (int k = 0; k + 1 < n; ++k) {
          const int i0 = dir == 0 ? k : line, j0 = dir == 0 ? line : k;
          const int i1 = dir == 0 ? k + 1 : line, j1 = dir == 0 ? line : k + 1;
          auto s = spec(grid(i0, j0, level + 1), grid(i1, j1, level + 1), v3(0, 0, 1),
                        o.beam_segments, 0.18);
          const auto b = eb::add_member_3d<rod, twist, bend_y, bend_z>(m, s);
          hp->beam_calibration = eb::calibrate(s);
          beam_index[{level, dir, line, k}] = hp->members.size();
          hp->members.push_back(b);
          hp->member_kind.push_back(1);
          add_joint(m, column_top[{i0, j0, level}], end_of(b, false), o);
          add_joint(m, column_top[{i1, j1, level}], end_of(b, true), o);
        }
  // diaphragms and masses: per bay, two elastic diagonals between the column tops as stiff
  // as a column's axis, and the bay's seismic mass to its four column tops
  const double k_diaphragm = 9.6e9 * 0.105 * 0.105 / std::hypot(o.bay, o.bay);
  for (int level = 0; level < 2; ++level) {
    const double kpa = level == 0 ? o.floor_kpa : o.roof_kpa;
    const double bay_mass = kpa * 1e3 * o.bay * o.bay / 9.81;
    for (int i = 0; i + 1 < n; ++i)
      for (int j = 0; j + 1 < n; ++j) {
        const index_t a = top_node[{i, j, level}], b = top_node[{i + 1, j, level}];
        const index_t c = top_node[{i + 1, j + 1, level}], d = top_node[{i, j + 1, level}];
        m.add<rod>({a, c}, {k_diaphragm});
        m.add<rod>({b, d}, {k_diaphragm});
        for (const index_t q : {a, b, c, d}) m.add_mass(q, bay_mass / 4);
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        (level == 0 ? hp->floor_nodes : hp->roof_nodes).push_back(top_node[{i, j, level}]);
  }
  hp->wall_count = {0, 0};
  for (const auto& w : walls) {
    const int i0 = w.dir == 0 ? w.bay : w.line, j0 = w.dir == 0 ? w.line : w.bay;
    const int i1 = w.dir == 0 ? w.bay + 1 : w.line, j1 = w.dir == 0 ? w.line : w.bay + 1;
    ++hp->wall_count[static_cast<std::size_t>(w.level)];
    if (o.nailed_walls) {
      const auto& left = hp->members[column_index.at({i0, j0, w.level})];
      const auto& right = hp->members[column_index.at({i1, j1, w.level})];
      const auto& top = hp->members[beam_index.at({w.level, w.dir, w.line, w.bay})];
      const eb::member_3d* bottom =
          w.level == 0 ? nullptr : &hp->members[beam_index.at({w.level - 1, w.dir, w.line, w.bay})];
      add_nailed_wall(*hp, o, grid(i0, j0, w.level), w.dir == 0 ? v3(1, 0, 0) : v3(0, 1, 0), left,
                      right, top, bottom);
      continue;
    }
    // from the foot of one column to the top of the next: one brace per wall bay
    const index_t foot = column_foot[{i0, j0, w.level}].node;
    const index_t top = top_node[{i1, j1, w.level}];
    m.add<wall_brace>({foot, top}, brace_law(o.bay, o.storey));
  }
  // contact: every axis node of every member, about half the node spacing, so members land
  // on each other and not between each other's particles; particles built overlapping (a
  // member's end on its column's node, beam ends meeting there) never touch
  edem::contact_params<double> c;
  c.kn = 2e6;  // N/m: ~1 mm of overlap under a storey column's share of the house
  c.restitution = 0.2;
  c.friction = 0.5;
  m.enable_contact(c, 0.02, true);
  const double radius = o.contact_radius;
  for (const auto& mem : hp->members)
    for (const index_t i : mem.nodes) m.set_contact_radius(i, radius);
  m.add_contact_plane(v3(0, 0, -radius), v3(0, 0, 1), c);
  m.set_gravity(v3(0, 0, -9.81));
  return hp;
}

/// Records the run: samples, failures, snapshots.
struct house_recorder {
  const house* h = nullptr;
  std::vector<std::array<double, 8>> samples;  // t, ax, ay, d1x, d1y, d2x, d2y, roof z
  struct failure {
    double time;
    std::string kind;
    index_t node;
    v3 x;
  };
  std::vector<failure> failures;
  double t0 = 0;                   // s, start of the shaking
  double roof_z0 = 0;              // m, mean roof height at the start of the shaking
  std::optional<double> collapse;  // s after t0
  double next_sample = 0, sample_dt = 0.01;
  std::function<v3(double)> ground;
  std::uint64_t touching_sum = 0, steps = 0;

  /// Mean displacement [m] of the nodes from their positions at the start of the shaking.
  v3 mean_of(const house_model& m, const std::vector<index_t>& nodes) const {
    v3 s = v3::Zero();
    for (const index_t i : nodes)
      s += m.particles().position(i) -
           Eigen::Map<const v3>(rest.data() + 3 * static_cast<std::size_t>(i));
    return s / static_cast<double>(nodes.size());
  }
  std::vector<double> rest;  // positions at the start of the shaking
  double roof_height(const house_model& m) const {
    double z = 0;
    for (const index_t i : h->roof_nodes) z += m.particles().position(i)[2];
    return z / static_cast<double>(h->roof_nodes.size());
  }
  void on_fracture(const house_model& m, const house_model::fracture_event_type& e) {
    static const char* kinds[] = {"member",          "torsion",         "bending_y",
                                  "bending_z",       "fastener",        "joint_torsion",
                                  "joint_bending_y", "joint_bending_z", "wall_brace",
                                  "nail"};
    static_assert(std::size(kinds) == std::tuple_size_v<house_model::stores_type>,
                  "a name per spring type of house_model, in its order");
    failures.push_back(
        {m.time() - t0, kinds[e.store], e.nodes[0], m.particles().position(e.nodes[0])});
  }
  void on_step(const house_model& m) {
    ++steps;
    touching_sum += m.contacts().touching_pairs() + m.contacts().touching_planes();
    const double t = m.time() - t0;
    if (t + 1e-12 < next_sample) return;
    next_sample += sample_dt;
    const v3 g = ground ? ground(m.time()) : v3::Zero();
    const v3 f = mean_of(m, h->floor_nodes), r = mean_of(m, h->roof_nodes);
    const double z = roof_height(m);
    samples.push_back(
        {t, g[0], g[1], f[0] * 1e3, f[1] * 1e3, (r - f)[0] * 1e3, (r - f)[1] * 1e3, z});
    if (!collapse && z < 0.5 * roof_z0) collapse = t;
  }
};

/// The members' axes as segments (particle pairs), for pictures.
std::vector<std::array<index_t, 2>> axis_segments(const house& h) {
  std::vector<std::array<index_t, 2>> out;
  for (const auto& m : h.members)
    for (std::size_t a = 0; a + 1 < m.nodes.size(); ++a)
      out.push_back({m.nodes[a], m.nodes[a + 1]});
  return out;
}

/// A VTK snapshot: every particle; lines for the member axes and walls (broken marked) and
/// the touching contact pairs (kind 0 member, 1 wall brace, 2 contact, 3 wall panel edge).
void write_snapshot(const house& h, const std::filesystem::path& path) {
  const auto& m = h.model;
  const auto& p = m.particles();
  std::vector<std::array<index_t, 2>> lines = axis_segments(h);
  std::vector<int> kind(lines.size(), 0), broken(lines.size(), 0);
  const auto& braces = m.springs<wall_brace>();
  for (std::size_t k = 0; k < braces.size(); ++k) {
    lines.push_back(braces.nodes[k]);
    kind.push_back(1);
    broken.push_back(braces.broken[k] ? 1 : 0);
  }
  for (const auto& e : h.panel_edges) {
    lines.push_back(e);
    kind.push_back(3);
    broken.push_back(0);
  }
  const auto& c = m.contacts();
  for (std::size_t q = 0; q < c.pairs().size(); ++q)
    if (c.pair_force(q).squaredNorm() > 0) {
      lines.push_back(c.pairs()[q]);
      kind.push_back(2);
      broken.push_back(0);
    }
  std::vector<int> joint_broken(p.mass.size(), 0), nail_broken(p.mass.size(), 0);
  const auto& nails = m.springs<nail_group>();
  for (std::size_t k = 0; k < nails.size(); ++k)
    if (nails.broken[k]) nail_broken[static_cast<std::size_t>(nails.nodes[k][0])] = 1;
  const auto& f = m.springs<fastener>();
  for (std::size_t k = 0; k < f.size(); ++k)
    if (f.broken[k]) joint_broken[static_cast<std::size_t>(f.nodes[k][1])] = 1;
  std::vector<double> u(p.x.size());
  for (std::size_t r = 0; r < u.size(); ++r) u[r] = p.x[r] - p.x0[r];
  eio::vtk_polydata v(p.x, 3);
  v.set_lines(lines)
      .add_line_ints("kind", kind)
      .add_line_ints("broken", broken)
      .add_point_vectors("displacement", u, 3)
      .add_point_ints("joint_broken", joint_broken)
      .add_point_ints("nail_broken", nail_broken);
  v.save(path);
}

int run(int argc, char** argv) {
  house_options o;
  std::string record_x, record_y, format_text, unit_text, walls_text = "braces";
  using edem_examples::cli;
  cli cli("house_collapse",
          "A two-storey post-and-beam timber house in 3-D shaken by two horizontal components\n"
          "until it collapses (synthetic filtered-noise records by default).",
          "results/house_collapse");
  cli.option("pga-g", o.pga_g, "PGA of each synthetic component, or the records' scale [g]",
             cli::greater(0))
      .option("duration-s", o.duration, "duration of the synthetic records [s]", cli::greater(0))
      .option("seed", o.seed, "seed of the x component (y: seed + 1)", cli::at_least(0))
      .text("record-x", record_x, "record file for the x component (with --record-y, --format)",
            "FILE")
      .text("record-y", record_y, "record file for the y component", "FILE")
      .text("format", format_text, "format of the record files: at2|knet|jma|plain", "FORMAT")
      .text("units", unit_text, "acceleration unit of the record files (default: the format's)",
            "UNIT")
      .option("roof-kpa", o.roof_kpa, "seismic weight of the roof per plan area [kN/m^2]",
              cli::at_least(0))
      .option("floor-kpa", o.floor_kpa, "seismic weight of the floor per plan area [kN/m^2]",
              cli::at_least(0))
      .option("joint-moment-kNm", o.joint_moment_kNm, "peak moment of a joint [kN m]",
              cli::greater(0))
      .option("joint-rotation", o.joint_rotation, "joint rotation at the peak moment [rad]",
              cli::within(0, 0.3).because("the joint breaks at 3 times it"))
      .option("alpha", o.alpha, "mass-proportional damping C/m during the shaking [1/s]",
              cli::at_least(0))
      .option("after-s", o.after_s, "time run after the record ends or the house collapsed [s]",
              cli::at_least(0))
      .option("column-segments", o.column_segments, "segments per column", cli::within(2, 20))
      .option("beam-segments", o.beam_segments, "segments per beam", cli::within(2, 20))
      .option("contact-radius", o.contact_radius, "contact radius of the member axis nodes [m]",
              cli::greater(0))
      .option("dt", o.dt, "time step [s] (0: 0.9 of the stable limit)", cli::at_least(0))
      .option("vtk-every-s", o.vtk_every_s, "VTK snapshot interval [s] (0: none)", cli::at_least(0))
      .option("sample-ms", o.sample_ms, "drift sampling interval [ms]", cli::greater(0))
      .text("walls", walls_text,
            "the walls: braces (equivalent braces, the default) or nailed (plywood panels "
            "nailed to the members)",
            "MODEL");
  if (!cli.parse(argc, argv)) return edem_examples::exit_ok;
  const std::filesystem::path out = cli.out();
  if (walls_text != "braces" && walls_text != "nailed")
    throw std::invalid_argument("--walls: '" + walls_text + "'; expected braces or nailed");
  o.nailed_walls = walls_text == "nailed";
  if (o.nailed_walls) {  // the panels' cells are the members' segments: the lattice's range
    const double ratio = (o.bay / o.beam_segments) / (o.storey / o.column_segments);
    if (!(ratio > 1 / std::sqrt(3.0) && ratio < std::sqrt(3.0)))
      throw std::invalid_argument(
          "--walls nailed: panel cells of " + std::to_string(o.bay / o.beam_segments) + " m x " +
          std::to_string(o.storey / o.column_segments) +
          " m (--beam-segments, --column-segments); expected a side ratio between 1/sqrt(3) and "
          "sqrt(3), the panel lattice's isotropic range");
  }
  if (record_x.empty() != record_y.empty())
    throw std::invalid_argument("--record-x and --record-y go together (one file per component)");
  if (!record_x.empty() && format_text.empty())
    throw std::invalid_argument("the record files need --format (at2, knet, jma or plain)");

  // the two components
  const double g0 = 9.80665;
  ld::ground_motion gx, gy;
  if (record_x.empty()) {
    gx = ld::filtered_noise(o.pga_g * g0, o.duration, 0.01, static_cast<std::uint64_t>(o.seed));
    gy = ld::filtered_noise(o.pga_g * g0, o.duration, 0.01, static_cast<std::uint64_t>(o.seed) + 1);
  } else {
    const auto format =
        edem_examples::parse_word("--format", format_text, eio::parse_record_format);
    std::optional<ld::accel_unit> unit;
    if (!unit_text.empty())
      unit = edem_examples::parse_word("--units", unit_text, ld::parse_accel_unit);
    gx = edem_examples::read_input("--record-x", record_x, [&] {
      return eio::read_ground_motion(record_x, format, unit, eio::jma_component::ns);
    });
    gy = edem_examples::read_input("--record-y", record_y, [&] {
      return eio::read_ground_motion(record_y, format, unit, eio::jma_component::ew);
    });
    if (cli.given("pga-g")) {
      gx = ld::scaled_to_pga(std::move(gx), o.pga_g * g0);
      gy = ld::scaled_to_pga(std::move(gy), o.pga_g * g0);
    }
  }
  const double record_end = std::max(gx.time.back(), gy.time.back());
  const ld::interpolated_record ax(gx), ay(gy);

  auto hp = build_house(o);
  auto& h = *hp;
  auto& m = h.model;
  if (o.dt == 0) m.set_dt(0.9 * m.stable_dt());
  const double dt = m.dt();
  std::size_t springs = 0;
  edem::detail::for_each_store(m.stores(), [&](const auto& st) { springs += st.size(); });
  std::printf("house: %d particles, %zu springs, %zu wall %s (storey 1: %zu), dt = %.3g s\n",
              m.particles().size(), springs, h.wall_count[0] + h.wall_count[1],
              o.nailed_walls ? "panels" : "braces", h.wall_count[0], dt);
  if (o.nailed_walls)
    std::printf("house: walls: %zu nail springs for %.0f CN50 nails at 150 mm\n", h.nail_groups,
                h.nails);
  // the members' springs in the paper's terms, and what their spacing costs a cantilever
  for (const auto& [name, c] : {std::pair{"columns", h.column_calibration},
                                std::pair{"beams", h.beam_calibration}})
    std::printf("house: %s: segments %.3f m, kb_y %.3g m^3, kb_z %.3g m^3, G J / L %.3g N m/rad, "
                "cantilever deflection %.3f x Euler-Bernoulli, arms %.3f m (%.1f %% of the mass)\n",
                name, c.segment_length, c.kb_y, c.kb_z, c.torsion, c.cantilever_ratio, c.arm,
                100 * c.arm_mass_fraction);

  // 1. gravity to rest, heavily damped (alpha = 20/s is near critical for the sway modes)
  m.set_damping({20.0});
  const auto settle_steps = static_cast<std::uint64_t>(std::ceil(o.settle_s / dt));
  m.run(settle_steps);
  for (index_t i = 0; i < m.particles().size(); ++i) m.set_velocity(i, v3::Zero());
  m.set_damping({o.alpha});

  // 2. shaking, from t0
  house_recorder rec;
  rec.h = &h;
  rec.t0 = m.time();
  rec.rest = m.particles().x;
  rec.roof_z0 = rec.roof_height(m);
  rec.sample_dt = o.sample_ms * 1e-3;
  const double t0 = rec.t0;
  rec.ground = [&](double t) { return v3(ax(t - t0), ay(t - t0), 0.0); };
  m.set_ground_acceleration(rec.ground);
  const double t_end = record_end + o.after_s;
  const auto total = static_cast<std::uint64_t>(std::ceil(t_end / dt));
  // the model's step count includes the settling steps
  edem::progress_printer progress(
      std::cout, {.total_steps = m.step_count() + total, .interval_s = 10.0, .label = "house"});
  auto observer = edem::observe_all(progress, rec);

  std::filesystem::create_directories(out / "vtk");
  eio::pvd_collection pvd(out / "house.pvd");
  const auto vtk_steps =
      o.vtk_every_s > 0
          ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(o.vtk_every_s / dt)))
          : 0;
  std::vector<std::pair<double, std::vector<double>>> frames;  // for sequence.svg
  const auto frame_steps =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(0.05 / dt)));
  const auto wall_start = std::chrono::steady_clock::now();
  std::uint64_t n = 0;
  int snapshot = 0;
  for (; n < total; ++n) {
    if (vtk_steps && n % vtk_steps == 0) {
      char name[32];
      std::snprintf(name, sizeof name, "house_%05d.vtp", snapshot++);
      write_snapshot(h, out / "vtk" / name);
      pvd.add(m.time() - t0, std::filesystem::path("vtk") / name);
    }
    if (n % frame_steps == 0) frames.emplace_back(m.time() - t0, m.particles().x);
    m.step(observer);
    if (rec.collapse && m.time() - t0 > *rec.collapse + o.after_s) break;
  }
  frames.emplace_back(m.time() - t0, m.particles().x);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double steps_per_s = static_cast<double>(n) / std::max(elapsed, 1e-9);

  // drift.csv and failures.csv
  {
    eio::csv_writer csv(out / "drift.csv",
                        {"time_s", "ground_ax_m_per_s2", "ground_ay_m_per_s2", "storey1_dx_mm",
                         "storey1_dy_mm", "storey2_dx_mm", "storey2_dy_mm", "roof_height_m"});
    for (const auto& r : rec.samples) csv.row(std::span<const double>(r.data(), r.size()));
  }
  {
    std::string text = "order,time_s,kind,particle,x_m,y_m,z_m\n";
    for (std::size_t k = 0; k < rec.failures.size(); ++k) {
      const auto& f = rec.failures[k];
      char line[200];
      std::snprintf(line, sizeof line, "%zu,%.6f,%s,%d,%.4f,%.4f,%.4f\n", k + 1, f.time,
                    f.kind.c_str(), f.node, f.x[0], f.x[1], f.x[2]);
      text += line;
    }
    eio::write_file_atomic(out / "failures.csv", text);
  }

  // peak drifts
  std::array<double, 4> peak{};  // storey 1 x, y, storey 2 x, y [mm], before collapse
  for (const auto& r : rec.samples) {
    if (rec.collapse && r[0] > *rec.collapse) break;
    for (std::size_t k = 0; k < 4; ++k) peak[k] = std::max(peak[k], std::abs(r[3 + k]));
  }
  std::map<std::string, int> by_kind;
  for (const auto& f : rec.failures) ++by_kind[f.kind];
  edem_examples::json_object kinds;
  for (const auto& [k, c] : by_kind) kinds.set(k, static_cast<double>(c));
  edem_examples::json_object summary;
  summary.set("collapsed", rec.collapse.has_value());
  if (rec.collapse)
    summary.set("collapse_time_s", *rec.collapse);
  else
    summary.set_null("collapse_time_s");
  summary.set("collapse_criterion", "mean roof height below half its initial value");
  summary.set("walls", o.nailed_walls ? "nailed plywood panels" : "equivalent braces");
  summary.set("peak_drift_mm", edem_examples::json_object()
                                   .set("storey1_x", peak[0])
                                   .set("storey1_y", peak[1])
                                   .set("storey2_x", peak[2])
                                   .set("storey2_y", peak[3]));
  summary.set("peak_drift_angle_rad", edem_examples::json_object()
                                          .set("storey1_x", peak[0] * 1e-3 / o.storey)
                                          .set("storey1_y", peak[1] * 1e-3 / o.storey)
                                          .set("storey2_x", peak[2] * 1e-3 / o.storey)
                                          .set("storey2_y", peak[3] * 1e-3 / o.storey));
  if (!rec.failures.empty())
    summary.set("first_failure", edem_examples::json_object()
                                     .set("time_s", rec.failures.front().time)
                                     .set("kind", rec.failures.front().kind)
                                     .set("x_m", rec.failures.front().x[0])
                                     .set("y_m", rec.failures.front().x[1])
                                     .set("z_m", rec.failures.front().x[2]));
  else
    summary.set_null("first_failure");
  summary.set("failures", static_cast<double>(rec.failures.size()));
  summary.set("failures_by_kind", std::move(kinds));
  summary.set("record", edem_examples::json_object()
                            .set("x", gx.name)
                            .set("y", gy.name)
                            .set("pga_x_m_per_s2", ld::pga(gx))
                            .set("pga_y_m_per_s2", ld::pga(gy)));
  summary.set("run", edem_examples::json_object()
                         .set("dt_s", dt)
                         .set("steps", static_cast<double>(n))
                         .set("wall_clock_s", elapsed)
                         .set("steps_per_s", steps_per_s)
                         .set("particles", static_cast<double>(m.particles().size()))
                         .set("springs", static_cast<double>(springs))
                         .set("contacts_per_step",
                              static_cast<double>(rec.touching_sum) /
                                  std::max<double>(1, static_cast<double>(rec.steps))));
  summary.save(out / "summary.json");

  // sequence.svg: six frames seen from the south (x right, z up), side by side
  {
    std::vector<std::size_t> pick;
    const auto at = [&](double t) {
      std::size_t best = 0;
      for (std::size_t k = 0; k < frames.size(); ++k)
        if (std::abs(frames[k].first - t) < std::abs(frames[best].first - t)) best = k;
      return best;
    };
    const double t_last = frames.back().first;
    const double t_first = rec.failures.empty() ? t_last / 5 : rec.failures.front().time;
    for (const double t :
         {0.0, t_first, t_first + (t_last - t_first) * 0.25, t_first + (t_last - t_first) * 0.5,
          t_first + (t_last - t_first) * 0.75, t_last})
      pick.push_back(at(t));
    edem_examples::svg_canvas canvas(1500, 420);
    canvas.set_title("house_collapse: seen from the south, x-z (" +
                     std::string(rec.collapse ? "collapsed" : "standing") + ")");
    const auto segs = axis_segments(h);
    const double pitch = 10.0;
    for (std::size_t k = 0; k < pick.size(); ++k) {
      const auto& x = frames[pick[k]].second;
      const double ox = pitch * static_cast<double>(k);
      for (const auto& [a, b] : segs) {
        const auto ia = static_cast<std::size_t>(a) * 3, ib = static_cast<std::size_t>(b) * 3;
        canvas.line(ox + x[ia], x[ia + 2], ox + x[ib], x[ib + 2],
                    {.stroke = "#8c510a", .stroke_width = 1.5});
      }
      canvas.line(ox - 1, -0.06, ox + 6.5, -0.06, {.stroke = "#555555"});
      char label[48];
      std::snprintf(label, sizeof label, "t = %.2f s", frames[pick[k]].first);
      canvas.text(ox + 2.7, 6.4, label, {.size = 13, .anchor = "middle"});
    }
    canvas.set_view(-2.0, pitch * 6 - 1.0, -0.5, 6.8);
    canvas.save(out / "sequence.svg");
  }
  // drift.svg
  {
    edem_examples::svg_plot plot;
    plot.set_title("house_collapse: storey drifts")
        .set_x_label("time [s]")
        .set_y_label("drift [mm]");
    std::vector<double> t, d[4];
    for (const auto& r : rec.samples) {
      t.push_back(r[0]);
      for (std::size_t k = 0; k < 4; ++k) d[k].push_back(std::clamp(r[3 + k], -500.0, 500.0));
    }
    const char* names[4] = {"storey 1, x", "storey 1, y", "storey 2, x", "storey 2, y"};
    const char* colours[4] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7"};
    for (std::size_t k = 0; k < 4; ++k)
      plot.add_series(names[k], t, d[k], {.colour = colours[k], .line_width = 1.2});
    if (rec.collapse) plot.add_vline(*rec.collapse, "collapse", "#d55e00");
    plot.save(out / "drift.svg");
  }
  std::printf(
      "house collapse: %llu steps in %.1f s (%.0f steps/s, %zu springs, %.1f contacts per step); "
      "%zu failures (first: %s at %s s); collapsed: %s\n",
      static_cast<unsigned long long>(n), elapsed, steps_per_s, springs,
      static_cast<double>(rec.touching_sum) / std::max<double>(1, static_cast<double>(rec.steps)),
      rec.failures.size(), rec.failures.empty() ? "-" : rec.failures.front().kind.c_str(),
      rec.failures.empty() ? "-" : std::to_string(rec.failures.front().time).c_str(),
      rec.collapse ? ("yes, at " + std::to_string(*rec.collapse) + " s").c_str() : "no");
  std::printf(
      "  wrote %s/{drift.csv, failures.csv, summary.json, sequence.svg, drift.svg, house.pvd, "
      "vtk/}\n",
      out.string().c_str());
  return edem_examples::exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  return edem_examples::guarded_main("house_collapse", argc, argv, run);
}
