// SPDX-License-Identifier: MIT
// orthowatch — an exact coverage test without CGAL: does the seen region fill P?
//
// visibility.hpp gives the seen region V' as closed rectangles of positive area, and P is the
// union of the cells of its vertical decomposition. Both are unions of closed boxes with sides on
// input coordinates, so P \ V' is empty iff no open elementary box of the common grid (between
// consecutive x-values of all boxes, and consecutive y-values) lies in a cell but in no rectangle;
// and, as in verify.hpp, the route covers P iff P \ V' has zero area (the unseen set is
// relatively open in P). A sweep over x with a segment tree over the y-grid counts, in every open
// x-slab, the elementary y-intervals that are in P but not in V'. Only comparisons of input
// values are made, so the answer is exact. Cost O(m log m) for m boxes.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "../decompose/vertical.hpp"
#include "../core/polygon.hpp"
#include "../core/route.hpp"
#include "seen_region.hpp"

namespace orthowatch {
namespace detail {

// Counts, over the elementary y-intervals, those covered by some cell ("P") and by no rectangle.
// Counts at a node are not pushed down (the classic union-of-rectangles tree): a node's own
// counters cover its whole range.
class uncovered_counter {
 public:
  explicit uncovered_counter(std::size_t leaves) : n_(leaves), node_(4 * std::max<std::size_t>(leaves, 1)) {}

  void add(bool is_rectangle, std::size_t lo, std::size_t hi, int delta) {
    if (lo < hi) update(1, 0, n_, lo, hi, is_rectangle, delta);
  }
  std::size_t uncovered() const { return node_[1].uncovered; }

 private:
  struct node {
    int rectangles = 0, cells = 0;
    std::size_t seen = 0;       // leaves below covered by a rectangle counted at or below here
    std::size_t uncovered = 0;  // leaves below in a cell and in no rectangle (at or below here)
  };

  void update(std::size_t v, std::size_t l, std::size_t r, std::size_t lo, std::size_t hi,
              bool is_rectangle, int delta) {
    if (hi <= l || r <= lo) return;
    if (lo <= l && r <= hi) {
      (is_rectangle ? node_[v].rectangles : node_[v].cells) += delta;
    } else {
      const std::size_t m = (l + r) / 2;
      update(2 * v, l, m, lo, hi, is_rectangle, delta);
      update(2 * v + 1, m, r, lo, hi, is_rectangle, delta);
    }
    pull(v, l, r);
  }

  void pull(std::size_t v, std::size_t l, std::size_t r) {
    node& k = node_[v];
    const bool leaf = r - l == 1;
    const std::size_t below_seen = leaf ? 0 : node_[2 * v].seen + node_[2 * v + 1].seen;
    const std::size_t below_uncovered =
        leaf ? 0 : node_[2 * v].uncovered + node_[2 * v + 1].uncovered;
    k.seen = k.rectangles > 0 ? r - l : below_seen;
    if (k.rectangles > 0)
      k.uncovered = 0;
    else if (k.cells > 0)
      k.uncovered = (r - l) - below_seen;
    else
      k.uncovered = below_uncovered;
  }

  std::size_t n_;
  std::vector<node> node_;
};

// The sweep over x of boxes of two kinds, the seen rectangles and P's cells: the distinct heights
// of all their sides, and for every box an event where it starts (+1) and one where it ends
// (-1), over the elementary y-intervals [lo, hi) between those heights; sorted by x.
struct box_event {
  double x;
  int delta;
  bool is_rectangle;
  std::size_t lo, hi;
};

struct box_sweep {
  std::vector<double> ys;
  std::vector<box_event> events;
};

inline box_sweep sweep_of(const std::vector<rectangle>& seen, const std::vector<cell>& cells) {
  box_sweep out;
  std::vector<double>& ys = out.ys;
  ys.reserve(2 * (seen.size() + cells.size()));
  for (const rectangle& r : seen) ys.insert(ys.end(), {r.y_min, r.y_max});
  for (const cell& c : cells) ys.insert(ys.end(), {c.y_bottom, c.y_top});
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  auto rank = [&](double y) {
    return static_cast<std::size_t>(std::lower_bound(ys.begin(), ys.end(), y) - ys.begin());
  };
  out.events.reserve(2 * (seen.size() + cells.size()));
  for (const rectangle& r : seen) {
    out.events.push_back({r.x_min, +1, true, rank(r.y_min), rank(r.y_max)});
    out.events.push_back({r.x_max, -1, true, rank(r.y_min), rank(r.y_max)});
  }
  for (const cell& c : cells) {
    out.events.push_back({c.x_left, +1, false, rank(c.y_bottom), rank(c.y_top)});
    out.events.push_back({c.x_right, -1, false, rank(c.y_bottom), rank(c.y_top)});
  }
  std::sort(out.events.begin(), out.events.end(),
            [](const box_event& a, const box_event& b) { return a.x < b.x; });
  return out;
}

// True iff the union of `seen` contains the union of `cells` (closed boxes of positive area).
inline bool boxes_cover(const std::vector<rectangle>& seen, const std::vector<cell>& cells) {
  const box_sweep sweep = sweep_of(seen, cells);
  const std::vector<double>& ys = sweep.ys;
  const std::vector<box_event>& events = sweep.events;
  uncovered_counter counter(ys.size() > 1 ? ys.size() - 1 : 1);
  for (std::size_t i = 0; i < events.size();) {
    const double x = events[i].x;
    for (; i < events.size() && events[i].x == x; ++i)
      counter.add(events[i].is_rectangle, events[i].lo, events[i].hi, events[i].delta);
    // the open slab between x and the next event x
    if (i < events.size() && counter.uncovered() > 0) return false;
  }
  return true;
}

}  // namespace detail

// Exact: does the route cover the valid polygon `p` (check_polygon; a ring converts) under
// `model`? Throws invalid_route_error like seen_region when the route is not a route in P.
inline bool covers(const polygon& p, const std::vector<point>& route, visibility model) {
  const seen_region seen(p, route, model);
  return detail::boxes_cover(seen.rectangles(), seen.vertical().cells());
}

}  // namespace orthowatch
