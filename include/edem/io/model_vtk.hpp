// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "edem/io/atomic_file.hpp"
#include "edem/io/detail/format.hpp"

/// A whole model in one VTK file, for a user's own model: write_vtk(model, path). It needs
/// only the model's public members (particles(), stores(), dim), so it works for any set of
/// spring types. For snapshots of chosen springs with chosen data, and a .pvd series of
/// them, see io/vtk.hpp.
namespace edem::io {

/// Writes a whole model as a legacy ASCII VTK unstructured grid (conventionally `*.vtk`),
/// which ParaView and VisIt read: every particle is a point and a VTK_VERTEX cell (type 1),
/// every spring of every store a cell over its particles in node order: VTK_LINE (3) for two
/// nodes, VTK_POLY_LINE (4) for three (an angular spring's two arms), written store after
/// store in the model's spring-type order, springs in the order they were added. Particle
/// cells come first, so particle i is cell i and spring s of the stores' concatenation is
/// cell n_particles + s. 2D models get z = 0.
///
/// Cell data: `cell_kind` (0 particle, 1 spring), `store` (the spring type's index in the
/// model's list, -1 for particles), `broken` (1 for a broken spring), `force` (the spring's
/// last generalised force, N or N m, 0 when broken; 0 for particles). Point data:
/// `displacement` (x - x0), `velocity`, `mass`. Non-finite values throw
/// std::invalid_argument (VTK's readers cannot parse them, and a NaN in a result is a bug
/// to report). The file is replaced atomically (io/atomic_file.hpp).
template <class Model>
void write_vtk(const Model& model, const std::filesystem::path& path) {
  const auto& pt = model.particles();
  constexpr std::size_t d = static_cast<std::size_t>(Model::dim);
  const std::size_t n = pt.mass.size();
  const auto finite = [&](double v, std::string_view what, std::size_t i) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument("write_vtk '" + path.string() + "': " + std::string(what) +
                                  " of " + std::to_string(i) + " is not finite (" +
                                  detail::format_double(v) + ")");
    }
    return v;
  };
  const auto vector_line = [&](std::string& out, const auto& flat, const auto* base, std::size_t i,
                               std::string_view what) {
    for (std::size_t c = 0; c < 3; ++c) {
      if (c > 0) out += ' ';
      double v = 0.0;
      if (c < d) {
        v = static_cast<double>(flat[i * d + c]);
        if (base != nullptr) v -= static_cast<double>((*base)[i * d + c]);
      }
      detail::append_double(out, finite(v, what, i));
    }
    out += '\n';
  };

  std::size_t n_springs = 0;
  std::size_t n_node_refs = 0;
  std::apply(
      [&](const auto&... st) {
        ((n_springs += st.size(), n_node_refs += st.size() * st.n_nodes), ...);
      },
      model.stores());
  const std::size_t n_cells = n + n_springs;

  std::string out;
  out.reserve(96 * n_cells + 512);
  out += "# vtk DataFile Version 3.0\nedem model: ";
  detail::append_integer(out, n);
  out += " particles, ";
  detail::append_integer(out, n_springs);
  out += " springs\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS ";
  detail::append_integer(out, n);
  out += " double\n";
  for (std::size_t i = 0; i < n; ++i) {
    vector_line(out, pt.x, static_cast<const decltype(pt.x)*>(nullptr), i,
                "the position of particle");
  }

  out += "CELLS ";
  detail::append_integer(out, n_cells);
  out += ' ';
  detail::append_integer(out,
                         2 * n + n_springs + n_node_refs);  // each cell: its count, then its nodes
  out += '\n';
  for (std::size_t i = 0; i < n; ++i) {
    out += "1 ";
    detail::append_integer(out, i);
    out += '\n';
  }
  std::apply(
      [&](const auto&... st) {
        const auto cells = [&](const auto& store) {
          for (std::size_t s = 0; s < store.size(); ++s) {
            detail::append_integer(out, store.n_nodes);
            for (const auto node : store.nodes[s]) {
              out += ' ';
              detail::append_integer(out, node);
            }
            out += '\n';
          }
        };
        (cells(st), ...);
      },
      model.stores());

  out += "CELL_TYPES ";
  detail::append_integer(out, n_cells);
  out += '\n';
  for (std::size_t i = 0; i < n; ++i) out += "1\n";
  std::apply(
      [&](const auto&... st) {
        const auto types = [&](const auto& store) {
          static_assert(std::remove_cvref_t<decltype(store)>::n_nodes == 2 ||
                            std::remove_cvref_t<decltype(store)>::n_nodes == 3,
                        "write_vtk: springs over two or three particles only");
          for (std::size_t s = 0; s < store.size(); ++s) out += store.n_nodes == 2 ? "3\n" : "4\n";
        };
        (types(st), ...);
      },
      model.stores());

  out += "CELL_DATA ";
  detail::append_integer(out, n_cells);
  out += '\n';
  // One cell-data array: `particle` for the particle cells, then per_spring(store index,
  // store, spring) for the springs.
  const auto cell_array = [&](std::string_view header, std::string_view particle, auto per_spring) {
    out += header;
    for (std::size_t i = 0; i < n; ++i) out += particle;
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      const auto rows = [&](std::size_t k, const auto& store) {
        for (std::size_t s = 0; s < store.size(); ++s) {
          per_spring(k, store, s);
          out += '\n';
        }
      };
      (rows(K, std::get<K>(model.stores())), ...);
    }
    (std::make_index_sequence<std::tuple_size_v<std::remove_cvref_t<decltype(model.stores())>>>{});
  };
  cell_array("SCALARS cell_kind int 1\nLOOKUP_TABLE default\n", "0\n",
             [&](std::size_t, const auto&, std::size_t) { out += '1'; });
  cell_array("SCALARS store int 1\nLOOKUP_TABLE default\n", "-1\n",
             [&](std::size_t k, const auto&, std::size_t) { detail::append_integer(out, k); });
  cell_array(
      "SCALARS broken int 1\nLOOKUP_TABLE default\n", "0\n",
      [&](std::size_t, const auto& store, std::size_t s) { out += store.broken[s] ? '1' : '0'; });
  std::size_t spring_index = 0;
  cell_array("SCALARS force double 1\nLOOKUP_TABLE default\n", "0\n",
             [&](std::size_t, const auto& store, std::size_t s) {
               detail::append_double(out, finite(static_cast<double>(store.force[s]),
                                                 "the force of spring", spring_index++));
             });

  out += "POINT_DATA ";
  detail::append_integer(out, n);
  out += "\nVECTORS displacement double\n";
  for (std::size_t i = 0; i < n; ++i)
    vector_line(out, pt.x, &pt.x0, i, "the displacement of particle");
  out += "VECTORS velocity double\n";
  for (std::size_t i = 0; i < n; ++i) {
    vector_line(out, pt.v, static_cast<const decltype(pt.v)*>(nullptr), i,
                "the velocity of particle");
  }
  out += "SCALARS mass double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) {
    detail::append_double(out, finite(static_cast<double>(pt.mass[i]), "the mass of particle", i));
    out += '\n';
  }
  write_file_atomic(path, out);
}

}  // namespace edem::io
