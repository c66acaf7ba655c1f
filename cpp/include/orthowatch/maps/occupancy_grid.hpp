// SPDX-License-Identifier: MIT
// orthowatch — occupancy grids, a robot's map (nav_msgs/OccupancyGrid, map_server images), as a
// cell_region (region/cell_region.hpp): which cells are free, on the grid's own boundaries.
//
// The mask is row-major, height rows of width cells, nonzero = free. Row i is the cell row at
// y0 + i * resolution (row 0 at the origin, as in nav_msgs/OccupancyGrid, whose origin is the
// corner of cell (0, 0)); column j is at x0 + j * resolution. An image whose first row is the
// top of the map (PGM, PNG) is flipped by the caller.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "../core/errors.hpp"
#include "../core/polygon.hpp"
#include "../region/cell_region.hpp"

namespace orthowatch {

namespace detail {

// The boundaries origin + i * resolution, i = 0..cells, each computed once from the index (never
// by accumulating steps, which would drift), checked finite and strictly increasing: a
// resolution too small for the origin's magnitude would repeat a boundary, a huge one overflow.
inline std::vector<double> grid_boundaries(double origin, double resolution, std::size_t cells,
                                           const char* axis) {
  std::vector<double> b(cells + 1);
  for (std::size_t i = 0; i <= cells; ++i) {
    b[i] = origin + static_cast<double>(i) * resolution;
    if (!std::isfinite(b[i]))
      throw invalid_argument_error(std::string("occupancy grid: the cell boundary ") + axis +
                                   " = origin + " + std::to_string(i) +
                                   " * resolution is not finite");
    if (i > 0 && !(b[i - 1] < b[i]))
      throw invalid_argument_error(
          std::string("occupancy grid: the cell boundaries ") + axis + " = origin + k * " +
          "resolution are not strictly increasing at k = " + std::to_string(i) + " (" +
          format_number(b[i - 1]) + ", then " + format_number(b[i]) +
          "): the resolution is too small for the origin's magnitude");
  }
  return b;
}

inline void check_grid_arguments(const std::uint8_t* mask, std::size_t height, std::size_t width,
                                  double resolution, double x0, double y0) {
  if (!(std::isfinite(resolution) && resolution > 0))
    throw invalid_argument_error("occupancy grid: the resolution must be finite and positive, "
                                 "got " + format_number(resolution));
  if (!std::isfinite(x0) || !std::isfinite(y0))
    throw invalid_argument_error("occupancy grid: the origin must be finite, got " +
                                 format_point({x0, y0}));
  if (height == 0 || width == 0)
    throw invalid_argument_error("occupancy grid: the grid is empty (" + std::to_string(height) +
                                 " x " + std::to_string(width) + " cells)");
  if (height >= UINT32_MAX - 1 || width >= UINT32_MAX - 1)
    throw invalid_argument_error("occupancy grid: more than 2^32 - 3 rows or columns");
  if (mask == nullptr) throw invalid_argument_error("occupancy grid: no mask");
}

// Closes and opens the runs of the columns where `row` (row i, or all occupied past the last
// row) differs from `previous` in being free: a free cell over an occupied one opens a run at
// i, an occupied cell over a free one closes the run [open[j], i). Eight bytes at a time where
// both rows agree byte for byte (most of a building's rows repeat the row below).
inline void add_row_transitions(const std::uint8_t* previous, const std::uint8_t* row,
                                std::size_t width, std::uint32_t i,
                                std::vector<std::uint32_t>& open, cell_region& r) {
  std::size_t j = 0;
  while (j < width) {
    if (j + 8 <= width) {
      std::uint64_t a, b;
      std::memcpy(&a, previous + j, 8);
      std::memcpy(&b, row + j, 8);
      if (a == b) {
        j += 8;
        continue;
      }
    }
    const std::size_t end = std::min(width, j + 8);
    for (; j < end; ++j) {
      const bool was_free = previous[j] != 0, is_free = row[j] != 0;
      if (was_free == is_free) continue;
      if (is_free) open[j] = i;
      else r.columns[j].push_back(cell_run{open[j], i});
    }
  }
}

}  // namespace detail

// The free cells of a row-major mask (height rows of width cells, nonzero = free) as a
// cell_region with xs[k] = x0 + k * resolution and ys[j] = y0 + j * resolution (each computed
// once). invalid_argument_error, naming the defect, for a resolution that is not finite and
// positive, an origin that is not finite, an empty grid, or boundaries that are not finite and
// strictly increasing. O(height * width) byte reads, mostly 8 at a time; O(runs) memory.
inline cell_region occupancy_grid_region(const std::uint8_t* free_mask, std::size_t height,
                                         std::size_t width, double resolution, double x0,
                                         double y0) {
  detail::check_grid_arguments(free_mask, height, width, resolution, x0, y0);
  cell_region r;
  r.xs = detail::grid_boundaries(x0, resolution, width, "x");
  r.ys = detail::grid_boundaries(y0, resolution, height, "y");
  r.columns.resize(width);
  // Row -1 and row `height` are all occupied, so every run opens and closes inside the grid.
  const std::vector<std::uint8_t> occupied(width, 0);
  std::vector<std::uint32_t> open(width, 0);
  const std::uint8_t* previous = occupied.data();
  for (std::size_t i = 0; i < height; ++i) {
    const std::uint8_t* row = free_mask + i * width;
    detail::add_row_transitions(previous, row, width, static_cast<std::uint32_t>(i), open, r);
    previous = row;
  }
  detail::add_row_transitions(previous, occupied.data(), width,
                              static_cast<std::uint32_t>(height), open, r);
  return r;
}

}  // namespace orthowatch
