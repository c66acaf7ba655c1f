// SPDX-License-Identifier: MIT
// orthowatch — where a square robot's centre may go: the erosion of P by the square [-r, r]^2.
//
// E = { c : c + [-r, r]^2 ⊆ P }. The square is the Minkowski sum of a horizontal and a vertical
// segment of half-length r, so E is the erosion of P by one, then by the other
// (docs/theory/clearance.md, Lemma C1):
// 1. Horizontally: the cells of the horizontal decomposition of P (the vertical decomposition of
//    P transposed) are rectangles [a, b] x [y0, y1] whose x-extent is the whole horizontal chord
//    of P at every height strictly between y0 and y1. Eroding the chord by r leaves
//    [a + r, b - r] x [y0, y1] when a + r < b - r. Their union is Q.
// 2. Vertically: in every column between consecutive x-ends of those rectangles, Q's vertical
//    section is a union of intervals; rectangles stacked at a common height join into one
//    (their interiors meet across it), and each maximal interval [c, d] erodes to
//    [c + r, d - r] when c + r < d - r.
// What comes out is the closure of E's interior ("regularised"): where E is a segment or a point
// (a door exactly 2r wide), the robot would scrape both jambs, and that counts as closed.
//
// Exactness. x + r is rarely a double. Every end is rounded towards the inside of its interval
// (a + r up, b - r down, TwoSum telling exactly whether the double sum was exact), so the region
// computed is contained in the exact one: a centre inside it keeps the whole square inside P,
// exactly. It equals the exact erosion when every sum is exact (coordinates and r on a common
// binary grid, such as integers and r = 0.5); otherwise it is smaller by less than one rounding
// unit of the coordinates, so a door wider than 2r by less than that counts as closed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "../core/interrupt.hpp"
#include "../core/polygon_with_holes.hpp"
#include "../decompose/vertical.hpp"
#include "../region/cell_region.hpp"

namespace orthowatch {
namespace detail {

// a + r rounded up (the exact sum, or the next double above the rounded one), and a - r rounded
// down: the ends of an interval eroded towards its inside. TwoSum (Knuth) gives the rounding
// error of the double sum exactly; infinities propagate and then close the interval.
inline double plus_rounded_up(double a, double r) {
  const double s = a + r;
  if (!std::isfinite(s)) return s;
  const double r_part = s - a, a_part = s - r_part;
  const double error = (a - a_part) + (r - r_part);
  return error > 0 ? std::nextafter(s, std::numeric_limits<double>::infinity()) : s;
}

inline double minus_rounded_down(double b, double r) {
  return -plus_rounded_up(-b, r);
}

struct eroded_interval {
  double lo, hi;
};

// The interval [lo, hi] eroded by r towards its inside, if anything of positive length is left.
inline bool erode(double lo, double hi, double r, eroded_interval& out) {
  out = {plus_rounded_up(lo, r), minus_rounded_down(hi, r)};
  return out.lo < out.hi;
}

// Step 1: Q as rectangles, each eroded horizontally.
inline std::vector<cell> horizontally_eroded(const polygon& p, double r) {
  std::vector<std::vector<double>> storage;
  const vertical_decomposition across(detail::transposed_polygon(p, storage));
  std::vector<cell> q;
  for (const cell& c : across.cells()) {
    // transposed: the cell's x-range is a y-range of P, its y-range the horizontal chord
    eroded_interval chord;
    if (erode(c.y_bottom, c.y_top, r, chord)) q.push_back({chord.lo, chord.hi, c.x_left, c.x_right});
  }
  return q;
}

// Step 2, one column: the maximal intervals of the active rectangles' y-ranges, each eroded.
inline std::vector<eroded_interval> eroded_section(const std::vector<const cell*>& active,
                                                   double r) {
  std::vector<eroded_interval> out;
  std::size_t i = 0;
  while (i < active.size()) {
    double lo = active[i]->y_bottom, hi = active[i]->y_top;
    for (++i; i < active.size() && active[i]->y_bottom <= hi; ++i) hi = std::max(hi, active[i]->y_top);
    eroded_interval e;
    if (erode(lo, hi, r, e)) out.push_back(e);
  }
  return out;
}

// Step 2 for every column, as (x_left, x_right, intervals); consecutive columns may be equal.
struct eroded_column {
  double x_left, x_right;
  std::vector<eroded_interval> section;
};

inline std::vector<eroded_column> vertically_eroded(const std::vector<cell>& q, double r) {
  std::vector<double> xs;
  for (const cell& c : q) {
    xs.push_back(c.x_left);
    xs.push_back(c.x_right);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());

  std::vector<const cell*> by_left;
  for (const cell& c : q) by_left.push_back(&c);
  std::sort(by_left.begin(), by_left.end(),
            [](const cell* a, const cell* b) { return a->x_left < b->x_left; });

  // active rectangles ordered by their bottom (then by address, to keep equal bottoms apart)
  auto lower = [](const cell* a, const cell* b) {
    return a->y_bottom != b->y_bottom ? a->y_bottom < b->y_bottom : a < b;
  };
  std::set<const cell*, decltype(lower)> active(lower);
  std::vector<eroded_column> out;
  std::size_t next = 0;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    poll_interrupt();
    for (auto it = active.begin(); it != active.end();)
      it = (*it)->x_right <= xs[k] ? active.erase(it) : std::next(it);
    for (; next < by_left.size() && by_left[next]->x_left <= xs[k]; ++next) active.insert(by_left[next]);
    const std::vector<const cell*> in_column(active.begin(), active.end());
    out.push_back({xs[k], xs[k + 1], eroded_section(in_column, r)});
  }
  return out;
}

// The columns as a cell_region: rows between the distinct interval ends.
inline cell_region as_cell_region(const std::vector<eroded_column>& columns) {
  cell_region region;
  for (const eroded_column& c : columns)
    for (const eroded_interval& e : c.section) {
      region.ys.push_back(e.lo);
      region.ys.push_back(e.hi);
    }
  std::sort(region.ys.begin(), region.ys.end());
  region.ys.erase(std::unique(region.ys.begin(), region.ys.end()), region.ys.end());
  auto row = [&](double y) {
    return static_cast<std::uint32_t>(std::lower_bound(region.ys.begin(), region.ys.end(), y) -
                                      region.ys.begin());
  };
  if (region.ys.empty()) return cell_region{{0}, {0}, {}};  // empty: no column, no row
  region.xs.push_back(columns.front().x_left);
  for (const eroded_column& c : columns) {
    region.xs.push_back(c.x_right);
    std::vector<cell_run> runs;
    for (const eroded_interval& e : c.section) runs.push_back({row(e.lo), row(e.hi)});
    region.columns.push_back(std::move(runs));
  }
  return region;
}

// A boundary strictly between a and b, a sixteenth of the way from a (or none when no double
// lies strictly between them far enough from both).
inline std::optional<double> near_boundary(double a, double b) {
  const double m = a + (b - a) / 16;
  if (a < m && m < b) return m;
  return std::nullopt;
}

// The places where cells of columns k and k + 1 meet only at a corner: (k, row boundary b,
// whether the right column's cell there is above b).
struct contact {
  std::size_t column;
  std::uint32_t boundary;
  bool right_above;
};

inline std::vector<contact> corner_contacts(const cell_region& g) {
  std::vector<contact> out;
  for (std::size_t k = 0; k + 1 < g.columns.size(); ++k) {
    std::vector<std::uint32_t> left_lo, left_hi;
    for (const cell_run& run : g.columns[k]) {
      left_lo.push_back(run.lo);
      left_hi.push_back(run.hi);
    }
    for (const cell_run& run : g.columns[k + 1]) {
      if (std::binary_search(left_hi.begin(), left_hi.end(), run.lo)) out.push_back({k, run.lo, true});
      if (std::binary_search(left_lo.begin(), left_lo.end(), run.hi)) out.push_back({k, run.hi, false});
    }
  }
  return out;
}

// The region on a finer grid: every boundary of `more_xs` and `more_ys` added (the region itself
// is unchanged; runs are renumbered, and a split column repeats its runs).
inline cell_region refined(const cell_region& g, std::vector<double> more_xs,
                           std::vector<double> more_ys) {
  cell_region out;
  out.xs = g.xs;
  out.xs.insert(out.xs.end(), more_xs.begin(), more_xs.end());
  std::sort(out.xs.begin(), out.xs.end());
  out.xs.erase(std::unique(out.xs.begin(), out.xs.end()), out.xs.end());
  out.ys = g.ys;
  out.ys.insert(out.ys.end(), more_ys.begin(), more_ys.end());
  std::sort(out.ys.begin(), out.ys.end());
  out.ys.erase(std::unique(out.ys.begin(), out.ys.end()), out.ys.end());
  auto row = [&](std::uint32_t old_boundary) {
    const double y = g.ys[old_boundary];
    return static_cast<std::uint32_t>(std::lower_bound(out.ys.begin(), out.ys.end(), y) -
                                      out.ys.begin());
  };
  std::size_t old_column = 0;
  for (std::size_t k = 0; k + 1 < out.xs.size(); ++k) {
    while (g.xs[old_column + 1] <= out.xs[k]) ++old_column;
    std::vector<cell_run> runs;
    for (const cell_run& run : g.columns[old_column]) runs.push_back({row(run.lo), row(run.hi)});
    out.columns.push_back(std::move(runs));
  }
  return out;
}

// Before separate_corner_contacts removes a cell at each corner contact, the cells there are
// made small: the erosion's cells can be whole rooms, and removing one would lose the room. The
// right column's cell at a contact is split a sixteenth of its width and height from the contact,
// so what is removed is that small corner (still a subset: conservative).
inline cell_region with_small_cells_at_contacts(cell_region g) {
  const std::vector<contact> contacts = corner_contacts(g);
  if (contacts.empty()) return g;
  std::vector<double> more_xs, more_ys;
  for (const contact& c : contacts) {
    const std::size_t k = c.column + 1;
    if (auto x = near_boundary(g.xs[k], g.xs[k + 1])) more_xs.push_back(*x);
    const std::uint32_t b = c.boundary;
    const auto y = c.right_above ? near_boundary(g.ys[b], g.ys[b + 1])
                                 : near_boundary(g.ys[b], g.ys[b - 1]);
    if (y) more_ys.push_back(*y);
  }
  return refined(g, std::move(more_xs), std::move(more_ys));
}

}  // namespace detail

// The erosion of the valid polygon `p` (check_polygon) by the square [-r, r]^2, regularised and
// rounded inwards (see the header comment), on the grid of its own coordinates (refined near
// corner contacts, so that separating them removes only small cells). r must be finite and
// non-negative (r = 0 gives P itself).
inline cell_region eroded_region(const polygon& p, double r) {
  if (!(r >= 0) || !std::isfinite(r))
    throw invalid_argument_error("clearance must be finite and non-negative");
  return detail::with_small_cells_at_contacts(
      detail::as_cell_region(detail::vertically_eroded(detail::horizontally_eroded(p, r), r)));
}

}  // namespace orthowatch
