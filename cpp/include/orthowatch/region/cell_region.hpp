// SPDX-License-Identifier: MIT
// orthowatch — a region drawn on a rectilinear grid of cells, and its pieces as polygons with
// holes. Occupancy grids (maps/occupancy_grid.hpp) and the clearance erosion
// (clearance/erosion.hpp) both produce one; region_pieces turns it into polygons the solvers take.
//
// The grid: column k spans [xs[k], xs[k+1]], row j spans [ys[j], ys[j+1]]; both strictly
// increasing. The region is the union of the closed cells it holds. Column k holds the runs of
// cells [lo, hi) (row indices), sorted, with hi < next lo (maximal runs, none touching).
//
// Everything here works on indices: a vertex of a piece is a grid point (k, j), written out as
// (xs[k], ys[j]), so the coordinates are the grid's own values and no arithmetic touches them.
//
//   separate_corner_contacts(r)   drop the cells that meet another only at a corner (first)
//   region_pieces(r)              the pieces as polygons with holes, largest first
//   partition_region(r)           the same, and the piece of every run; piece_at(r, p, x, y)
//   enclosed_cells(r, ring)       the cells a ring of a piece encloses (a hole's size)
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../core/errors.hpp"
#include "../core/polygon.hpp"  // detail::format_number, for messages

namespace orthowatch {

struct cell_run {
  std::uint32_t lo = 0, hi = 0;  // rows lo, ..., hi - 1
};

struct cell_region {
  std::vector<double> xs, ys;                 // cell boundaries, strictly increasing
  std::vector<std::vector<cell_run>> columns;  // xs.size() - 1 columns
};

// One connected piece of a region as rings of interleaved x, y doubles: the outer ring counter-
// clockwise, the holes clockwise, no repeated or collinear vertices. Its rings pass
// check_polygon: no ring touches itself or another, not even at a point.
struct region_piece {
  std::vector<double> outer;
  std::vector<std::vector<double>> holes;
  std::uint64_t cells = 0;  // the cells it holds (its size on the grid)
};

namespace detail {

inline void check_boundaries(const std::vector<double>& b, const char* name) {
  for (std::size_t i = 0; i < b.size(); ++i)
    if (!(b[i] - b[i] == 0))  // NaN and infinities fail this exact test
      throw invalid_argument_error(std::string("cell_region: ") + name + "[" + std::to_string(i) +
                                   "] is not finite");
  for (std::size_t i = 1; i < b.size(); ++i)
    if (!(b[i - 1] < b[i]))
      throw invalid_argument_error(std::string("cell_region: ") + name + " is not strictly " +
                                   "increasing at index " + std::to_string(i));
}

}  // namespace detail

// Throws invalid_argument_error unless r is a region as the header comment describes: finite,
// strictly increasing boundaries, one column per pair of x boundaries, and in every column
// sorted, non-empty, maximal runs inside the rows. O(boundaries + runs).
inline void check_cell_region(const cell_region& r) {
  detail::check_boundaries(r.xs, "xs");
  detail::check_boundaries(r.ys, "ys");
  // Corners keep grid indices in 32 bits, and UINT32_MAX marks "no more run ends".
  if (r.xs.size() >= UINT32_MAX || r.ys.size() >= UINT32_MAX)
    throw invalid_argument_error("cell_region: more than 2^32 - 2 columns or rows");
  if (r.xs.empty() || r.columns.size() != r.xs.size() - 1)
    throw invalid_argument_error("cell_region: " + std::to_string(r.columns.size()) +
                                 " columns need " + std::to_string(r.columns.size() + 1) +
                                 " x boundaries, got " + std::to_string(r.xs.size()));
  if (r.ys.empty()) throw invalid_argument_error("cell_region: no y boundaries");
  const std::size_t rows = r.ys.size() - 1;
  for (std::size_t k = 0; k < r.columns.size(); ++k) {
    const std::vector<cell_run>& runs = r.columns[k];
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const bool ordered = runs[i].lo < runs[i].hi && runs[i].hi <= rows &&
                           (i == 0 || runs[i - 1].hi < runs[i].lo);
      if (!ordered)
        throw invalid_argument_error("cell_region: run " + std::to_string(i) + " of column " +
                                     std::to_string(k) + " is empty, outside the " +
                                     std::to_string(rows) + " rows, or not after its " +
                                     "predecessor with a gap (runs must be sorted and maximal)");
    }
  }
}

namespace detail {

// Removes, from the runs of column k + 1 (`right`), every cell that meets a cell of column k
// (`left`) only at a corner; returns how many. Two kinds of contact, at a row boundary b:
//   - a left run ends at b and a right run starts at b: (k, b-1) and (k+1, b) meet at
//     (xs[k+1], ys[b]); the right cell (k+1, b) goes (the run starts one row higher);
//   - a left run starts at b and a right run ends at b: (k, b) and (k+1, b-1) meet; the right
//     cell (k+1, b-1) goes (the run ends one row lower).
// Removing a right cell never makes a new contact with column k (the cells beside it in column
// k are free), so one pass over the pair settles it; a new contact can appear only with column
// k + 2, which the next pair settles. Both tests read a run's original ends: a one-cell run
// with both contacts goes once.
inline std::size_t separate_from_right(const std::vector<cell_run>& left,
                                       std::vector<cell_run>& right) {
  std::size_t removed = 0, ending = 0, starting = 0;
  for (cell_run& run : right) {
    while (ending < left.size() && left[ending].hi < run.lo) ++ending;
    while (starting < left.size() && left[starting].lo < run.hi) ++starting;
    const bool meets_below = ending < left.size() && left[ending].hi == run.lo;
    const bool meets_above = starting < left.size() && left[starting].lo == run.hi;
    if (meets_below) {
      ++run.lo;
      ++removed;
    }
    if (meets_above && run.lo < run.hi) {
      --run.hi;
      ++removed;
    }
  }
  right.erase(std::remove_if(right.begin(), right.end(),
                             [](const cell_run& c) { return c.lo == c.hi; }),
              right.end());
  return removed;
}

}  // namespace detail

// Removes cells of r until no two of its cells meet only at a corner point (cells (k, j) and
// (k+1, j+1) held while (k+1, j) and (k, j+1) are not, or the mirror case); returns the number
// of cells removed. Why: a polygon whose ring touches itself or another ring at a point is
// invalid in orthowatch (check_polygon's defects self_intersection and rings_touch), and a
// region's pieces touch exactly where two cells meet at a corner. Removing is conservative on
// purpose: the result is a subset of the input, so whatever is planned inside it stays inside
// the free space it came from (pinching the contact open would add space that is not free).
//
// Deterministic: columns are settled left to right, and at each contact between columns k and
// k + 1 the cell of column k + 1 goes (a run shrinks by one cell at that end; a one-cell run
// disappears). Each contact costs one cell, except where a removal makes a new contact further
// right (a staircase), which then costs one more. O(runs).
inline std::size_t separate_corner_contacts(cell_region& r) {
  check_cell_region(r);
  std::size_t removed = 0;
  for (std::size_t k = 0; k + 1 < r.columns.size(); ++k)
    removed += detail::separate_from_right(r.columns[k], r.columns[k + 1]);
  return removed;
}

namespace detail {

// Union-find over the runs of a region (global run numbers), by size with path halving.
class run_components {
 public:
  explicit run_components(std::size_t n) : parent_(n), size_(n, 1) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = i;
  }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<std::size_t> parent_, size_;
};

// The first global run number of each column (and the total at the end).
inline std::vector<std::size_t> run_offsets(const cell_region& r) {
  std::vector<std::size_t> first(r.columns.size() + 1, 0);
  for (std::size_t k = 0; k < r.columns.size(); ++k)
    first[k + 1] = first[k] + r.columns[k].size();
  return first;
}

// Runs of neighbouring columns that share a side of positive length are one piece.
inline void join_side_neighbours(const cell_region& r, const std::vector<std::size_t>& first,
                                 run_components& pieces) {
  for (std::size_t k = 0; k + 1 < r.columns.size(); ++k) {
    const std::vector<cell_run>& a = r.columns[k];
    const std::vector<cell_run>& b = r.columns[k + 1];
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
      if (std::max(a[i].lo, b[j].lo) < std::min(a[i].hi, b[j].hi))
        pieces.join(first[k] + i, first[k + 1] + j);
      if (a[i].hi < b[j].hi) ++i;
      else ++j;
    }
  }
}

// A corner of the region's boundary: the grid point (k, j) where exactly one or exactly three
// of the four cells around it are held. It is an end of exactly one run: `run` (a global run
// number), in column k or k - 1, starting (`run_starts`) or ending at row j. 16 bytes, because a
// large noisy grid has tens of millions of corners and tracing jumps between them.
struct corner {
  std::uint32_t k = 0, j = 0;
  std::uint32_t next = 0;  // the corner after this one along its ring, the region on the left
  std::uint32_t run : 30;
  std::uint32_t run_starts : 1;
  std::uint32_t visited : 1;
};

// Corners and runs are numbered in 32 and 30 bits; a grid of fewer than 2^30 runs has fewer than
// 2^32 corners (each run end is a corner on at most two lines).
constexpr std::size_t max_runs = std::size_t{1} << 30;

inline invalid_argument_error corner_contact_error(std::size_t k, std::uint32_t j) {
  return invalid_argument_error(
      "region_pieces: cells meet only at the corner (column boundary " + std::to_string(k) +
      ", row boundary " + std::to_string(j) + "); call separate_corner_contacts first");
}

// Builds the boundary line by line, x = xs[0], xs[1], ...: on line k, between columns k - 1
// (`west`) and k (`east`), the corners are the ends of runs of one side that the other side does
// not share (an end both share is a straight horizontal boundary, or a corner contact).
//   - Vertical edges: consecutive corners of a line pair up, directed up when the held cells
//     are west of the edge, down when they are east (the region on the left).
//   - Horizontal edges: a corner made by an east run end is the left end of its row's edge and
//     waits in `waiting[j]`; the next corner on row j, made by a west run end, is its right end.
//     The edge runs west when the held cells are below it (that run ends at j), east when they
//     are above (it starts at j).
// Corners come out in (k, j) order. O(runs + rows) time, rows + 1 waiting slots.
class boundary_builder {
 public:
  explicit boundary_builder(std::size_t rows) : waiting_(rows + 1, none) {}

  void add_line(const std::vector<cell_run>& west, std::size_t west_first,
                const std::vector<cell_run>& east, std::size_t east_first, std::uint32_t k) {
    // Run ends as positions 2 i (lo of run i) and 2 i + 1 (hi of run i): strictly increasing.
    auto end_row = [](const std::vector<cell_run>& runs, std::size_t p) {
      return p % 2 == 0 ? runs[p / 2].lo : runs[p / 2].hi;
    };
    std::size_t pw = 0, pe = 0;
    bool west_held = false, on_lower_corner = true;
    std::uint32_t lower = 0;
    bool lower_west_held = false;
    while (pw < 2 * west.size() || pe < 2 * east.size()) {
      const std::uint32_t rw = pw < 2 * west.size() ? end_row(west, pw) : UINT32_MAX;
      const std::uint32_t re = pe < 2 * east.size() ? end_row(east, pe) : UINT32_MAX;
      if (rw == re) {  // both sides start a run here, or both end one: straight on
        if (pw % 2 != pe % 2) throw corner_contact_error(k, rw);
        ++pw;
        ++pe;
        west_held = !west_held;
        continue;
      }
      const bool from_west = rw < re;
      const std::size_t p = from_west ? pw++ : pe++;
      const std::uint32_t id = add_corner(k, from_west ? rw : re,
                                          (from_west ? west_first : east_first) + p / 2,
                                          p % 2 == 0);
      if (from_west) west_held = !west_held;
      link_horizontal(id, !from_west);
      if (on_lower_corner) {
        lower = id;
        lower_west_held = west_held;  // the state just above the lower corner holds on the edge
      } else if (lower_west_held) {
        corners[lower].next = id;  // up
      } else {
        corners[id].next = lower;  // down
      }
      on_lower_corner = !on_lower_corner;
    }
  }

  std::vector<corner> corners;

 private:
  static constexpr std::uint32_t none = UINT32_MAX;

  std::uint32_t add_corner(std::uint32_t k, std::uint32_t j, std::size_t run, bool starts) {
    corner c;
    c.k = k;
    c.j = j;
    c.run = static_cast<std::uint32_t>(run);
    c.run_starts = starts;
    c.visited = false;
    corners.push_back(c);
    return static_cast<std::uint32_t>(corners.size() - 1);
  }

  void link_horizontal(std::uint32_t id, bool left_end) {
    const std::uint32_t j = corners[id].j;
    if (left_end) {
      waiting_[j] = id;
      return;
    }
    const std::uint32_t left = waiting_[j];
    if (left == none)
      throw invalid_argument_error("region_pieces: inconsistent boundary at row boundary " +
                                   std::to_string(j) + " (the region is malformed)");
    waiting_[j] = none;
    if (corners[id].run_starts) corners[left].next = id;  // held cells above: east
    else corners[id].next = left;                          // held cells below: west
  }

  std::vector<std::uint32_t> waiting_;
};

inline std::vector<corner> region_boundary(const cell_region& r,
                                           const std::vector<std::size_t>& first) {
  static const std::vector<cell_run> no_runs;
  boundary_builder b(r.ys.size() - 1);
  // Each run end is a corner on at most two lines. Reserving the bound costs only address
  // space: the pages are touched as corners are written.
  b.corners.reserve(4 * first.back());
  const std::size_t columns = r.columns.size();
  for (std::size_t k = 0; k <= columns; ++k)
    b.add_line(k > 0 ? r.columns[k - 1] : no_runs, k > 0 ? first[k - 1] : 0,
               k < columns ? r.columns[k] : no_runs, k < columns ? first[k] : 0,
               static_cast<std::uint32_t>(k));
  return std::move(b.corners);
}

// The ring through corner `start`, as interleaved x, y taken from the grid's boundaries. Traced
// into `scratch` first, so that the ring gets one allocation of its exact size.
inline std::vector<double> trace_ring(const cell_region& r, std::vector<corner>& corners,
                                      std::uint32_t start, std::vector<double>& scratch) {
  scratch.clear();
  std::uint32_t id = start;
  do {
    corner& c = corners[id];
    c.visited = true;
    scratch.push_back(r.xs[c.k]);
    scratch.push_back(r.ys[c.j]);
    id = c.next;
  } while (id != start);
  return std::vector<double>(scratch.begin(), scratch.end());
}

// The run of column k that holds row j, if any.
inline const cell_run* run_holding(const std::vector<cell_run>& runs, std::size_t j) {
  const auto it = std::upper_bound(runs.begin(), runs.end(), j,
                                   [](std::size_t row, const cell_run& c) { return row < c.lo; });
  if (it == runs.begin() || j >= std::prev(it)->hi) return nullptr;
  return &*std::prev(it);
}

// The cells (first, last) whose closed extent along one axis holds v: one, or two when v is a
// boundary between them; empty (first > last) when v is outside the grid.
inline std::pair<std::size_t, std::size_t> cells_at(const std::vector<double>& bounds, double v) {
  if (bounds.empty() || !(bounds.front() <= v && v <= bounds.back())) return {1, 0};
  const std::size_t above = static_cast<std::size_t>(
      std::upper_bound(bounds.begin(), bounds.end(), v) - bounds.begin());  // first bound > v
  const std::size_t cells = bounds.size() - 1;
  const bool on_bound = bounds[above - 1] == v;
  const std::size_t last = std::min(above - 1, cells - 1);
  const std::size_t first_cell = on_bound && above >= 2 ? above - 2 : above - 1;
  return {std::min(first_cell, last), last};
}

}  // namespace detail

// The pieces of a region (region_pieces) and, for every run in column order (column 0's runs
// first), the index of its piece among them.
struct region_partition {
  std::vector<region_piece> pieces;
  std::vector<std::size_t> run_piece;
};

// The connected pieces of r (cells connected through shared sides of positive length), each as
// its outer ring (counter-clockwise) and holes (clockwise), interleaved x, y doubles taken from
// r.xs and r.ys exactly, with no repeated or collinear vertices, and `cells` its cell count.
// Sorted by cells, largest first; ties by the piece's lowest column, then its lowest row there.
// Holes come in the order of their lowest column, then row.
//
// Precondition: no corner contacts (separate_corner_contacts); invalid_argument_error
// otherwise, naming where. Then every boundary corner has one edge in and one out, so the rings
// follow from pairing corners along grid lines, and every piece passes check_polygon.
// O(runs + rows + columns), plus sorting the pieces.
inline region_partition partition_region(const cell_region& r) {
  check_cell_region(r);
  const std::vector<std::size_t> first = detail::run_offsets(r);
  const std::size_t runs = first.back();
  if (runs >= detail::max_runs)
    throw invalid_argument_error("region_pieces: more than 2^30 runs");
  detail::run_components components(runs);
  detail::join_side_neighbours(r, first, components);
  std::vector<detail::corner> corners = detail::region_boundary(r, first);

  // Corners in (k, j) order: the first unvisited corner is the lowest-leftmost corner of its
  // ring, where the ring goes up and east. The cell north-east of it is held (its run starts
  // there) iff the ring is its piece's outer ring; else that cell is in the hole. Pieces are
  // made in the order of their lowest column, then row.
  std::vector<region_piece> made;
  std::vector<std::size_t> piece_of_root(runs, SIZE_MAX);
  std::vector<double> scratch;
  for (std::uint32_t id = 0; id < corners.size(); ++id) {
    if (corners[id].visited) continue;
    const std::size_t root = components.find(corners[id].run);
    if (piece_of_root[root] == SIZE_MAX) {
      piece_of_root[root] = made.size();
      made.emplace_back();
    }
    region_piece& piece = made[piece_of_root[root]];
    const bool outer = corners[id].run_starts;
    std::vector<double> ring = detail::trace_ring(r, corners, id, scratch);
    if (outer) piece.outer = std::move(ring);
    else piece.holes.push_back(std::move(ring));
  }
  std::vector<std::size_t> run_made(runs);
  for (std::size_t k = 0; k < r.columns.size(); ++k)
    for (std::size_t i = 0; i < r.columns[k].size(); ++i) {
      run_made[first[k] + i] = piece_of_root[components.find(first[k] + i)];
      made[run_made[first[k] + i]].cells += r.columns[k][i].hi - r.columns[k][i].lo;
    }
  // Largest first; among equals the lowest column, then row, which is the order they were made.
  std::vector<std::pair<std::uint64_t, std::size_t>> order(made.size());  // (cells, made index)
  for (std::size_t p = 0; p < order.size(); ++p) order[p] = {made[p].cells, p};
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<std::size_t> rank(made.size());
  region_partition out;
  out.pieces.reserve(made.size());
  for (std::size_t p = 0; p < order.size(); ++p) {
    rank[order[p].second] = p;
    out.pieces.push_back(std::move(made[order[p].second]));
  }
  out.run_piece.resize(runs);
  for (std::size_t i = 0; i < runs; ++i) out.run_piece[i] = rank[run_made[i]];
  return out;
}

// The pieces alone: partition_region(r).pieces.
inline std::vector<region_piece> region_pieces(const cell_region& r) {
  return partition_region(r).pieces;
}

// The index of the piece of `p` (partition_region(r)) that holds the point (x, y), or none: the
// pieces are closed, so a point on a side or a corner of a held cell is held. Exact (the point
// is compared with the boundaries, O(log)); all the held cells at a point are in one piece,
// because none meet only at a corner.
inline std::optional<std::size_t> piece_at(const cell_region& r, const region_partition& p,
                                           double x, double y) {
  const auto [k_first, k_last] = detail::cells_at(r.xs, x);
  const auto [j_first, j_last] = detail::cells_at(r.ys, y);
  std::size_t run_number = 0;
  for (std::size_t k = 0; k < r.columns.size() && k <= k_last; ++k) {
    if (k >= k_first)
      for (std::size_t j = j_first; j <= j_last; ++j)
        if (const cell_run* run = detail::run_holding(r.columns[k], j))
          return p.run_piece[run_number + static_cast<std::size_t>(run - r.columns[k].data())];
    run_number += r.columns[k].size();
  }
  return std::nullopt;
}

// The number of cells of r's grid enclosed by a ring whose vertices are grid points of r (a ring
// of a piece of r, a hole for instance: the cells it encloses, whatever they hold). Exact: each
// vertex is looked up in r.xs and r.ys (invalid_argument_error if it is not a grid point), and
// the area is summed over indices in unsigned arithmetic, exact for any grid of fewer than 2^63
// cells. Either orientation.
inline std::uint64_t enclosed_cells(const cell_region& r, const std::vector<double>& ring) {
  auto index = [](const std::vector<double>& bounds, double v, const char* axis) {
    const auto it = std::lower_bound(bounds.begin(), bounds.end(), v);
    if (it == bounds.end() || *it != v)
      throw invalid_argument_error(std::string("enclosed_cells: ") + axis + " = " +
                                   detail::format_number(v) + " is not a boundary of the grid");
    return static_cast<std::uint64_t>(it - bounds.begin());
  };
  // Green's theorem on an orthogonal ring: the area is the sum of x dy over its vertical edges
  // (horizontal ones add x * 0). Summed modulo 2^64, which is exact once reduced: the true sum
  // is the signed area, of magnitude below 2^63, so its sign is its top bit.
  const std::size_t n = ring.size() / 2;
  std::uint64_t signed_area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t q = (i + 1) % n;
    const std::uint64_t x = index(r.xs, ring[2 * i], "x");
    signed_area += x * (index(r.ys, ring[2 * q + 1], "y") - index(r.ys, ring[2 * i + 1], "y"));
  }
  const bool negative = signed_area > (std::numeric_limits<std::uint64_t>::max() >> 1);
  return negative ? 0 - signed_area : signed_area;
}

}  // namespace orthowatch
