// SPDX-License-Identifier: MIT
// orthowatch._core.occupancy_grid_pieces: an occupancy grid's free space as polygons with holes
// (maps/occupancy_grid.hpp, region/cell_region.hpp). Python's from_occupancy_grid makes the
// mask and decides what to keep; this converts, and finds the piece at the start exactly
// (piece_at), so that only that piece becomes Python objects.
//
// The mask is read with the GIL held, straight into the cell_region's runs: the region is the
// copy (a few bytes a run instead of a byte a cell), so another thread writing to the array
// afterwards cannot change what the core sees. Separating contacts and tracing the rings then
// run with the GIL released.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include <orthowatch/maps/occupancy_grid.hpp>
#include <orthowatch/region/cell_region.hpp>

#include "errors.hpp"

namespace orthowatch_bindings {

using mask_array =
    pybind11::array_t<std::uint8_t, pybind11::array::c_style | pybind11::array::forcecast>;

// A ring's interleaved x, y doubles as a fresh (n, 2) float64 array.
inline pybind11::array_t<double> ring_points(const std::vector<double>& xy) {
  pybind11::array_t<double> out(
      {static_cast<pybind11::ssize_t>(xy.size() / 2), pybind11::ssize_t{2}});
  std::copy(xy.begin(), xy.end(), out.mutable_data());
  return out;
}

// What Python needs of the grid's pieces: the cells of each (largest first), the one piece it
// keeps, and for each of that piece's holes the grid cells it encloses (compared with
// min_obstacle_area exactly, in cells, without summing coordinates). Only the kept piece is
// converted to Python objects: a noisy grid has hundreds of thousands of specks.
struct kept_piece {
  std::size_t dropped_cells = 0;
  std::vector<std::uint64_t> piece_cells;
  std::optional<orthowatch::region_piece> piece;
  std::vector<std::uint64_t> hole_cells;
};

// The piece that holds `start`, or the largest without one.
inline kept_piece keep_piece(orthowatch::cell_region& free_cells,
                             const std::optional<orthowatch::point>& start) {
  kept_piece kept;
  kept.dropped_cells = orthowatch::separate_corner_contacts(free_cells);
  orthowatch::region_partition pieces = orthowatch::partition_region(free_cells);
  for (const orthowatch::region_piece& piece : pieces.pieces) kept.piece_cells.push_back(piece.cells);
  std::optional<std::size_t> index;
  if (start) index = orthowatch::piece_at(free_cells, pieces, start->x, start->y);
  else if (!pieces.pieces.empty()) index = 0;
  if (!index) return kept;
  kept.piece = std::move(pieces.pieces[*index]);
  for (const std::vector<double>& hole : kept.piece->holes)
    kept.hole_cells.push_back(orthowatch::enclosed_cells(free_cells, hole));
  return kept;
}

// ((outer, [hole, ...], cells, [cells each hole encloses]) of the piece holding start, or of
// the largest without a start, None if there is no such piece; the cells of every piece,
// largest first, as a uint64 array; the cells dropped to separate corner contacts).
inline pybind11::tuple occupancy_grid_pieces(const mask_array& mask, double resolution,
                                             double origin_x, double origin_y,
                                             const std::optional<std::tuple<double, double>>& start) {
  if (mask.ndim() != 2)
    throw orthowatch::invalid_argument_error("the mask must be a 2-D (rows, columns) array");
  orthowatch::cell_region free_cells = orthowatch::occupancy_grid_region(
      mask.data(), static_cast<std::size_t>(mask.shape(0)), static_cast<std::size_t>(mask.shape(1)),
      resolution, origin_x, origin_y);
  std::optional<orthowatch::point> at;
  if (start) at = orthowatch::point{std::get<0>(*start), std::get<1>(*start)};
  kept_piece kept;
  {
    pybind11::gil_scoped_release no_gil;
    kept = keep_piece(free_cells, at);
  }
  pybind11::object piece = pybind11::none();
  if (kept.piece) {
    pybind11::list holes;
    for (const std::vector<double>& hole : kept.piece->holes) holes.append(ring_points(hole));
    piece = pybind11::make_tuple(ring_points(kept.piece->outer), holes, kept.piece->cells,
                                 pybind11::cast(kept.hole_cells));
  }
  pybind11::array_t<std::uint64_t> cells(static_cast<pybind11::ssize_t>(kept.piece_cells.size()));
  std::copy(kept.piece_cells.begin(), kept.piece_cells.end(), cells.mutable_data());
  return pybind11::make_tuple(piece, cells, kept.dropped_cells);
}

}  // namespace orthowatch_bindings

inline void bind_occupancy_grid(pybind11::module_& m) {
  namespace py = pybind11;
  m.def("occupancy_grid_pieces", &orthowatch_bindings::occupancy_grid_pieces, py::arg("mask"),
        py::arg("resolution"), py::arg("origin_x"), py::arg("origin_y"),
        py::arg("start") = py::none(),
        "The free pieces of a uint8 (rows, columns) mask (nonzero = free; row i at origin_y + "
        "i * resolution): ((outer (n, 2), [holes], cells, [cells each hole encloses]) of the "
        "piece holding start, or of the largest, or None; the cells of every piece, largest "
        "first (uint64); cells dropped to separate corner contacts).");
}
