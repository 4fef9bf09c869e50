// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <ranges>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "edem/io/atomic_file.hpp"
#include "edem/io/detail/format.hpp"

/// VTK XML output for ParaView: particles as points (with a vertex cell so they are drawn
/// without extra filters), springs between two particles as line cells, and a .pvd
/// collection that ties the snapshots of a run to their times.
namespace edem::io {

namespace detail {

/// A pair-like element: std::array<I, 2>, std::pair<I, I>, or anything with
/// std::get<0>/<1> giving integers.
template <class P>
concept index_pair = requires(const P& p) {
  { std::get<0>(p) } -> std::convertible_to<long long>;
  { std::get<1>(p) } -> std::convertible_to<long long>;
  requires std::tuple_size<P>::value == 2;
};

template <std::integral I>
std::size_t checked_index(I v, std::size_t n_points, std::size_t line, std::string_view who) {
  bool ok = true;
  if constexpr (std::is_signed_v<I>) {
    ok = v >= 0;
  }
  if (ok && static_cast<std::make_unsigned_t<I>>(v) < n_points) return static_cast<std::size_t>(v);
  throw std::invalid_argument(std::string(who) + ": line " + std::to_string(line) +
                              " refers to point " + std::to_string(v) + ", but there are " +
                              std::to_string(n_points) + " points");
}

}  // namespace detail

/// One .vtp snapshot: points in 2D or 3D (2D gets z = 0), two-node springs as lines,
/// and named point and line data. Only two-particle springs belong here; three-particle
/// angular springs have no line to draw and are left out by the caller.
///
/// Points are also written as a single poly-vertex cell so ParaView shows the particles
/// in the default Surface representation. VTK numbers cells verts-first, so every cell
/// data array gets one extra leading value for that vertex cell: the `vertex_value`
/// given when the array is added (default 0), and an int array "cell_kind" (0 = particles,
/// 1 = spring) is added so a Threshold on it separates the two. Non-finite values throw:
/// VTK's ASCII reader cannot parse "nan", and a NaN in a result is a bug to report.
class vtk_polydata {
 public:
  /// `coords` holds x,y (dimension 2) or x,y,z (dimension 3) per point, point after point.
  vtk_polydata(std::span<const double> coords, int dimension) {
    if (dimension != 2 && dimension != 3) {
      throw std::invalid_argument("vtk_polydata: dimension " + std::to_string(dimension) +
                                  " (expected 2 or 3)");
    }
    const auto d = static_cast<std::size_t>(dimension);
    if (coords.size() % d != 0) {
      throw std::invalid_argument("vtk_polydata: " + std::to_string(coords.size()) +
                                  " coordinates is not a multiple of dimension " +
                                  std::to_string(dimension));
    }
    n_points_ = coords.size() / d;
    points_.reserve(3 * n_points_);
    for (std::size_t i = 0; i < n_points_; ++i) {
      for (std::size_t c = 0; c < 3; ++c) {
        const double v = c < d ? coords[i * d + c] : 0.0;
        if (!std::isfinite(v)) {
          throw std::invalid_argument("vtk_polydata: coordinate " + std::to_string(c) +
                                      " of point " + std::to_string(i) + " is not finite");
        }
        points_.push_back(v);
      }
    }
  }

  /// Lines from a flat list of point indices, two per line (a, b, a, b, ...).
  template <std::ranges::input_range R>
  requires std::integral<std::ranges::range_value_t<R>> vtk_polydata& set_lines(const R& flat) {
    std::vector<std::size_t> idx;
    for (const auto v : flat)
      idx.push_back(detail::checked_index(v, n_points_, idx.size() / 2, "vtk_polydata::set_lines"));
    if (idx.size() % 2 != 0) {
      throw std::invalid_argument("vtk_polydata::set_lines: " + std::to_string(idx.size()) +
                                  " indices is an odd number (expected two per line)");
    }
    assign_lines(std::move(idx));
    return *this;
  }

  /// Lines from pairs of point indices (std::array<I, 2>, std::pair<I, I>, ...).
  template <std::ranges::input_range R>
  requires detail::index_pair<std::ranges::range_value_t<R>> vtk_polydata& set_lines(
      const R& pairs) {
    std::vector<std::size_t> idx;
    std::size_t line = 0;
    for (const auto& p : pairs) {
      idx.push_back(
          detail::checked_index(std::get<0>(p), n_points_, line, "vtk_polydata::set_lines"));
      idx.push_back(
          detail::checked_index(std::get<1>(p), n_points_, line, "vtk_polydata::set_lines"));
      ++line;
    }
    assign_lines(std::move(idx));
    return *this;
  }

  /// One value per point.
  vtk_polydata& add_point_scalars(std::string name, std::span<const double> values) {
    add_point_array(std::move(name), values, 1, 1);
    return *this;
  }

  /// One `dimension`-vector per point (flat); 2D vectors get a zero z component.
  vtk_polydata& add_point_vectors(std::string name, std::span<const double> values, int dimension) {
    add_point_array(std::move(name), values, checked_dimension(dimension, name), 3);
    return *this;
  }

  vtk_polydata& add_point_ints(std::string name, std::span<const int> values) {
    check_new_name(point_data_, name);
    check_length(name, values.size(), n_points_, "point");
    point_data_.push_back({std::move(name), true, 1, {}, {values.begin(), values.end()}});
    return *this;
  }

  /// One value per line, in set_lines order.
  vtk_polydata& add_line_scalars(std::string name, std::span<const double> values,
                                 double vertex_value = 0.0) {
    add_line_array(std::move(name), values, 1, vertex_value);
    return *this;
  }

  /// The vertex cell's entry is the zero vector.
  vtk_polydata& add_line_vectors(std::string name, std::span<const double> values, int dimension) {
    add_line_array(std::move(name), values, checked_dimension(dimension, name), 0.0);
    return *this;
  }

  /// Integer line data, e.g. `broken` as 0/1.
  vtk_polydata& add_line_ints(std::string name, std::span<const int> values, int vertex_value = 0) {
    check_new_name(cell_data_, name);
    check_length(name, values.size(), n_lines(), "line");
    data_array a{std::move(name), true, 1, {}, {}};
    a.ints.reserve(values.size() + 1);
    a.ints.push_back(vertex_value);
    a.ints.insert(a.ints.end(), values.begin(), values.end());
    cell_data_.push_back(std::move(a));
    return *this;
  }

  [[nodiscard]] std::size_t n_points() const noexcept { return n_points_; }
  [[nodiscard]] std::size_t n_lines() const noexcept { return lines_.size() / 2; }
  [[nodiscard]] std::size_t n_verts() const noexcept { return n_points_ > 0 ? 1 : 0; }

  [[nodiscard]] std::string render() const {
    std::string out;
    out.reserve(64 * (n_points_ + n_lines()) + 1024);
    out +=
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n"
        "  <PolyData>\n";
    out += "    <Piece NumberOfPoints=\"" + std::to_string(n_points_) + "\" NumberOfVerts=\"" +
           std::to_string(n_verts()) + "\" NumberOfLines=\"" + std::to_string(n_lines()) +
           "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";

    write_data_section(out, "PointData", point_data_);
    std::vector<data_array> cells = cell_data_;
    if (n_verts() + n_lines() > 0 && (n_lines() > 0 || !cells.empty())) {
      data_array kind{"cell_kind", true, 1, {}, {}};
      if (n_verts() > 0) kind.ints.push_back(0);
      kind.ints.insert(kind.ints.end(), n_lines(), 1);
      cells.push_back(std::move(kind));
    }
    if (n_verts() == 0) {
      // No vertex cell, so the padding value in front of each cell array goes.
      for (auto& a : cells) {
        if (a.name == "cell_kind") continue;
        if (a.is_int) {
          a.ints.erase(a.ints.begin());
        } else {
          a.reals.erase(a.reals.begin(),
                        a.reals.begin() + static_cast<std::ptrdiff_t>(a.components));
        }
      }
    }
    write_data_section(out, "CellData", cells);

    out +=
        "      <Points>\n        <DataArray type=\"Float64\" Name=\"Points\" "
        "NumberOfComponents=\"3\" format=\"ascii\">\n";
    write_reals(out, points_, 3);
    out += "        </DataArray>\n      </Points>\n";

    out += "      <Verts>\n";
    {
      std::vector<std::size_t> conn(n_points_);
      for (std::size_t i = 0; i < n_points_; ++i) conn[i] = i;
      std::vector<std::size_t> offsets;
      if (n_points_ > 0) offsets.push_back(n_points_);
      write_index_array(out, "connectivity", conn, 8);
      write_index_array(out, "offsets", offsets, 8);
    }
    out += "      </Verts>\n      <Lines>\n";
    {
      std::vector<std::size_t> offsets(n_lines());
      for (std::size_t i = 0; i < offsets.size(); ++i) offsets[i] = 2 * (i + 1);
      write_index_array(out, "connectivity", lines_, 2);
      write_index_array(out, "offsets", offsets, 8);
    }
    out += "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
    return out;
  }

  void save(const std::filesystem::path& path) const { write_file_atomic(path, render()); }

 private:
  struct data_array {
    std::string name;
    bool is_int;
    std::size_t components;
    std::vector<double> reals;
    std::vector<int> ints;
  };

  static std::size_t checked_dimension(int dimension, const std::string& name) {
    if (dimension != 2 && dimension != 3) {
      throw std::invalid_argument("vtk_polydata: array '" + name + "' has dimension " +
                                  std::to_string(dimension) + " (expected 2 or 3)");
    }
    return static_cast<std::size_t>(dimension);
  }

  static void check_length(const std::string& name, std::size_t got, std::size_t expected,
                           std::string_view per) {
    if (got != expected) {
      throw std::invalid_argument("vtk_polydata: array '" + name + "' has " + std::to_string(got) +
                                  " values, expected " + std::to_string(expected) + " (one per " +
                                  std::string(per) + ")");
    }
  }

  void check_new_name(const std::vector<data_array>& arrays, const std::string& name) const {
    if (name.empty()) throw std::invalid_argument("vtk_polydata: empty array name");
    for (const auto& a : arrays) {
      if (a.name == name) {
        throw std::invalid_argument("vtk_polydata: array '" + name + "' was already added");
      }
    }
    if (&arrays == &cell_data_ && name == "cell_kind") {
      throw std::invalid_argument(
          "vtk_polydata: line array name 'cell_kind' is reserved for the cell type marker");
    }
  }

  static void check_finite(const std::string& name, std::span<const double> values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i])) {
        throw std::invalid_argument("vtk_polydata: array '" + name + "' has a non-finite value (" +
                                    detail::format_double(values[i]) + ") at index " +
                                    std::to_string(i));
      }
    }
  }

  /// Spreads `dim`-component input into `out_components` (zero-filling z).
  static std::vector<double> widen(std::span<const double> values, std::size_t dim,
                                   std::size_t out_components) {
    if (out_components == dim) return {values.begin(), values.end()};
    std::vector<double> r;
    const std::size_t n = values.size() / dim;
    r.reserve(n * out_components);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t c = 0; c < out_components; ++c)
        r.push_back(c < dim ? values[i * dim + c] : 0.0);
    }
    return r;
  }

  void add_point_array(std::string name, std::span<const double> values, std::size_t dim,
                       std::size_t out_comp) {
    check_new_name(point_data_, name);
    check_length(name, values.size(), n_points_ * dim, dim == 1 ? "point" : "point component");
    check_finite(name, values);
    const std::size_t comp = out_comp == 1 ? 1 : 3;
    point_data_.push_back({std::move(name), false, comp, widen(values, dim, comp), {}});
  }

  void add_line_array(std::string name, std::span<const double> values, std::size_t dim,
                      double vertex_value) {
    check_new_name(cell_data_, name);
    check_length(name, values.size(), n_lines() * dim, dim == 1 ? "line" : "line component");
    check_finite(name, values);
    if (!std::isfinite(vertex_value)) {
      throw std::invalid_argument("vtk_polydata: array '" + name +
                                  "' has a non-finite vertex_value");
    }
    const std::size_t comp = dim == 1 ? 1 : 3;
    data_array a{std::move(name),
                 false,
                 comp,
                 std::vector<double>(comp, comp == 1 ? vertex_value : 0.0),
                 {}};
    const auto w = widen(values, dim, comp);
    a.reals.insert(a.reals.end(), w.begin(), w.end());
    cell_data_.push_back(std::move(a));
  }

  void assign_lines(std::vector<std::size_t> idx) {
    if (!cell_data_.empty() && idx.size() != lines_.size()) {
      throw std::invalid_argument("vtk_polydata::set_lines: line data was already added for " +
                                  std::to_string(n_lines()) + " lines; set the lines first");
    }
    lines_ = std::move(idx);
  }

  static void write_reals(std::string& out, const std::vector<double>& v, std::size_t per_line) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      out += i % per_line == 0 ? "          " : " ";
      detail::append_double(out, v[i]);
      if (i % per_line == per_line - 1 || i + 1 == v.size()) out += '\n';
    }
  }

  static void write_ints(std::string& out, const std::vector<int>& v, std::size_t per_line) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      out += i % per_line == 0 ? "          " : " ";
      detail::append_integer(out, v[i]);
      if (i % per_line == per_line - 1 || i + 1 == v.size()) out += '\n';
    }
  }

  static void write_index_array(std::string& out, std::string_view name,
                                const std::vector<std::size_t>& v, std::size_t per_line) {
    out += "        <DataArray type=\"Int64\" Name=\"";
    out += name;
    out += "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      out += i % per_line == 0 ? "          " : " ";
      detail::append_integer(out, v[i]);
      if (i % per_line == per_line - 1 || i + 1 == v.size()) out += '\n';
    }
    out += "        </DataArray>\n";
  }

  static void write_data_section(std::string& out, std::string_view section,
                                 const std::vector<data_array>& arrays) {
    out += "      <";
    out += section;
    // The first scalar and vector arrays become ParaView's active ones.
    for (const auto& a : arrays) {
      if (a.components == 1 && !a.is_int && a.name != "cell_kind") {
        out += " Scalars=\"" + detail::xml_escaped(a.name) + "\"";
        break;
      }
    }
    for (const auto& a : arrays) {
      if (a.components == 3) {
        out += " Vectors=\"" + detail::xml_escaped(a.name) + "\"";
        break;
      }
    }
    out += ">\n";
    for (const auto& a : arrays) {
      out += "        <DataArray type=\"";
      out += a.is_int ? "Int32" : "Float64";
      out += "\" Name=\"" + detail::xml_escaped(a.name) + "\"";
      if (a.components != 1) out += " NumberOfComponents=\"" + std::to_string(a.components) + "\"";
      out += " format=\"ascii\">\n";
      if (a.is_int) {
        write_ints(out, a.ints, 12);
      } else {
        write_reals(out, a.reals, a.components == 1 ? 6 : 3);
      }
      out += "        </DataArray>\n";
    }
    out += "      </";
    out += section;
    out += ">\n";
  }

  std::size_t n_points_ = 0;
  std::vector<double> points_;      // always 3 per point
  std::vector<std::size_t> lines_;  // two per line
  std::vector<data_array> point_data_;
  std::vector<data_array> cell_data_;  // each with the vertex-cell value first
};

/// A ParaView collection (.pvd) listing snapshots with their times. The file is rewritten
/// atomically after every add(), so a run killed at any point leaves a valid collection
/// of the snapshots written so far.
class pvd_collection {
 public:
  struct entry {
    double time;
    std::string file;  ///< as written in the .pvd: relative to its directory
    int part;
  };

  /// Writes an empty collection at once, so a run that never gets to its first snapshot
  /// still fails here, at start-up, if the path is unwritable.
  explicit pvd_collection(std::filesystem::path path) : path_(std::move(path)) { save(); }

  /// Adds a snapshot and rewrites the .pvd. `dataset` is the path the caller used to
  /// save the .vtp (relative to the working directory or absolute); it is stored
  /// relative to the .pvd's directory, which is how ParaView resolves it.
  void add(double time, const std::filesystem::path& dataset, int part = 0) {
    if (!std::isfinite(time)) {
      throw std::invalid_argument("pvd_collection '" + path_.string() + "': time " +
                                  detail::format_double(time) + " for '" + dataset.string() +
                                  "' is not finite");
    }
    entries_.push_back({time, relative_name(dataset), part});
    save();
  }

  [[nodiscard]] const std::vector<entry>& entries() const noexcept { return entries_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

  [[nodiscard]] std::string render() const {
    std::string out =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n";
    for (const auto& e : entries_) {
      out += "    <DataSet timestep=\"";
      detail::append_double(out, e.time);
      out += "\" group=\"\" part=\"" + std::to_string(e.part) + "\" file=\"";
      detail::append_xml_escaped(out, e.file);
      out += "\"/>\n";
    }
    out += "  </Collection>\n</VTKFile>\n";
    return out;
  }

  void save() const { write_file_atomic(path_, render()); }

 private:
  [[nodiscard]] std::string relative_name(const std::filesystem::path& dataset) const {
    namespace fs = std::filesystem;
    const fs::path base = path_.parent_path().empty() ? fs::path(".") : path_.parent_path();
    std::error_code ec;
    const fs::path abs_base = fs::absolute(base, ec);
    const fs::path abs_data = ec ? dataset : fs::absolute(dataset, ec);
    fs::path rel;
    if (!ec) rel = abs_data.lexically_normal().lexically_relative(abs_base.lexically_normal());
    // Without a relative path (another drive on Windows) the absolute one still works.
    if (rel.empty()) rel = ec ? dataset : abs_data;
    return rel.generic_string();
  }

  std::filesystem::path path_;
  std::vector<entry> entries_;
};

}  // namespace edem::io
