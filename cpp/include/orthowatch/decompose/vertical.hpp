// SPDX-License-Identifier: MIT
// orthowatch — vertical decomposition of any orthogonal polygon, with or without holes.
//
// The cells are the rectangles obtained by extending the vertical edge at every reflex vertex into
// the interior until it meets the boundary: each cell is bounded above and below by polygon edges
// and left and right by polygon edges or by those cuts. Two cells are neighbours when they share a
// part of positive length of a vertical side. Built by one left-to-right sweep in O(n log n).
// Holes need nothing of their own: each vertical edge opens P or closes it for the sweep, by the
// orientation of its ring (a hole has P outside it). The dual graph is a tree when P has no
// holes; each hole adds a cycle.
//
// Facts used by the users of this header: the vertical chord of P through a point that is not on
// a cut or a vertical edge is exactly the vertical side-to-side extent of its cell; cells at the
// same x are separated by gaps of positive height (a horizontal edge has P on one side only).
#pragma once

#include <algorithm>
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "../core/interrupt.hpp"
#include "../core/polygon.hpp"
#include "../core/polygon_with_holes.hpp"

namespace orthowatch {

struct cell {
  double x_left, x_right, y_bottom, y_top;
};

class vertical_decomposition {
 public:
  // `r` must be a simple orthogonal ring (validate first); either orientation.
  explicit vertical_decomposition(const ring& r) { build({&r}); }
  // `p` must be valid (check_polygon); rings of either orientation.
  explicit vertical_decomposition(const polygon& p) { build(p.ring_pointers()); }

  const std::vector<cell>& cells() const noexcept { return cells_; }
  // Neighbours across the right (left) side of cell c, sorted by y.
  const std::vector<std::size_t>& right_of(std::size_t c) const { return right_[c]; }
  const std::vector<std::size_t>& left_of(std::size_t c) const { return left_[c]; }

  // The neighbour of c across its right (or left) side that contains height y, where `above`
  // says whether the point just above y (yb <= y < yt) or just below (yb < y <= yt) counts.
  std::optional<std::size_t> neighbour_at(std::size_t c, bool rightwards, double y,
                                          bool above) const {
    for (std::size_t n : rightwards ? right_[c] : left_[c])
      if (contains_height(cells_[n], y, above)) return n;
    return std::nullopt;
  }

  static bool contains_height(const cell& k, double y, bool above) {
    return above ? (k.y_bottom <= y && y < k.y_top) : (k.y_bottom < y && y <= k.y_top);
  }

  // For each query point, the cell containing the point displaced by an infinitesimal step to
  // the right (right = true) or left and up (up = true) or down, or nothing if that point is
  // outside P. One sweep: O((cells + queries) log cells).
  struct query {
    double x, y;
    bool right, up;
  };
  std::vector<std::optional<std::size_t>> locate(const std::vector<query>& qs) const;

 private:
  struct vertical_edge {
    double x, y_low, y_high;
    bool opens;  // P lies to its right
  };
  struct interval {
    double bottom, top;
  };

  void build(const std::vector<const ring*>& rings);  // rings[0] outer, the rest holes
  void process_column(double x, const std::vector<vertical_edge>& edges);
  std::size_t open_cell(double x, interval iv) {
    cells_.push_back({x, x, iv.bottom, iv.top});
    right_.emplace_back();
    left_.emplace_back();
    return cells_.size() - 1;
  }

  std::vector<cell> cells_;
  std::vector<std::vector<std::size_t>> right_, left_;
  std::map<double, std::size_t> active_;  // bottom -> open cell (its x_right is not yet known)
};

namespace detail {

// True when the ring runs counter-clockwise: at its lowest leftmost vertex (a convex corner with
// the interior up and to the right) a counter-clockwise walk leaves along the bottom edge.
inline bool counter_clockwise(const ring& r) {
  const std::size_t n = r.size();
  std::size_t v = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (r[i].x < r[v].x || (r[i].x == r[v].x && r[i].y < r[v].y)) v = i;
  return r.at_cyclic(v + 1).y == r[v].y;
}

}  // namespace detail

inline void vertical_decomposition::build(const std::vector<const ring*>& rings) {
  std::vector<vertical_edge> edges;
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const ring& r = *rings[k];
    // P is inside the outer ring and outside a hole: a hole runs as if reversed.
    const bool ccw = detail::counter_clockwise(r) == (k == 0);
    edges.reserve(edges.size() + r.size() / 2);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const point a = r[i], b = r.at_cyclic(i + 1);
      if (a.x != b.x) continue;
      // Counter-clockwise, P is on the left of each edge: a downward edge has it on the right
      // (east), so the edge opens P for a sweep moving right.
      const bool down = b.y < a.y;
      edges.push_back({a.x, std::min(a.y, b.y), std::max(a.y, b.y), down == ccw});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const vertical_edge& p, const vertical_edge& q) { return p.x < q.x; });
  std::vector<vertical_edge> column;
  for (std::size_t i = 0; i < edges.size();) {
    column.clear();
    std::size_t j = i;
    for (; j < edges.size() && edges[j].x == edges[i].x; ++j) column.push_back(edges[j]);
    process_column(edges[i].x, column);
    detail::poll_interrupt(column.size());
    i = j;
  }
}

// The sweep line at x: active intervals touched by an edge at x end their cells; the new intervals
// (old ones minus closing edges, plus opening edges, merged where they touch) start new cells.
inline void vertical_decomposition::process_column(double x,
                                                   const std::vector<vertical_edge>& edges) {
  // 1. Active intervals that meet (or touch) an edge at x.
  std::vector<std::size_t> touched;
  for (const vertical_edge& e : edges) {
    auto it = active_.upper_bound(e.y_high);
    while (it != active_.begin()) {
      --it;
      if (cells_[it->second].y_top < e.y_low) break;
      touched.push_back(it->second);
    }
  }
  std::sort(touched.begin(), touched.end(), [this](std::size_t a, std::size_t b) {
    return cells_[a].y_bottom < cells_[b].y_bottom;
  });
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());

  // 2. The new intervals: touched intervals minus closing spans, plus opening spans. Each closing
  //    span lies inside one touched interval; both lists are sorted by y, so one merge-like pass
  //    (a column may carry many edges: a snake has one at x = 0 per corridor).
  std::vector<interval> closing, pieces;
  for (const vertical_edge& e : edges)
    if (!e.opens) closing.push_back({e.y_low, e.y_high});
  std::sort(closing.begin(), closing.end(),
            [](const interval& a, const interval& b) { return a.bottom < b.bottom; });
  std::size_t next_span = 0;
  for (std::size_t c : touched) {
    double from = cells_[c].y_bottom;
    const double to = cells_[c].y_top;
    for (; next_span < closing.size() && closing[next_span].bottom < to; ++next_span) {
      if (from < closing[next_span].bottom) pieces.push_back({from, closing[next_span].bottom});
      from = std::max(from, closing[next_span].top);
    }
    if (from < to) pieces.push_back({from, to});
  }
  for (const vertical_edge& e : edges)
    if (e.opens) pieces.push_back({e.y_low, e.y_high});
  std::sort(pieces.begin(), pieces.end(),
            [](const interval& a, const interval& b) { return a.bottom < b.bottom; });
  std::vector<interval> merged;
  for (const interval& p : pieces) {
    if (!merged.empty() && p.bottom <= merged.back().top)
      merged.back().top = std::max(merged.back().top, p.top);
    else
      merged.push_back(p);
  }

  // 3. Close the touched cells, open the new ones, and link neighbours across x.
  for (std::size_t c : touched) {
    cells_[c].x_right = x;
    active_.erase(cells_[c].y_bottom);
  }
  std::vector<std::size_t> opened;
  for (const interval& iv : merged) {
    const std::size_t c = open_cell(x, iv);
    active_[iv.bottom] = c;
    opened.push_back(c);
  }
  std::size_t i = 0, j = 0;  // both lists sorted by y: link overlaps of positive length
  while (i < touched.size() && j < opened.size()) {
    const cell &a = cells_[touched[i]], &b = cells_[opened[j]];
    if (std::max(a.y_bottom, b.y_bottom) < std::min(a.y_top, b.y_top)) {
      right_[touched[i]].push_back(opened[j]);
      left_[opened[j]].push_back(touched[i]);
    }
    if (a.y_top < b.y_top) ++i;
    else ++j;
  }
}

inline std::vector<std::optional<std::size_t>> vertical_decomposition::locate(
    const std::vector<query>& qs) const {
  // Events at equal x: leftward queries (xl < x <= xr), removals, insertions, rightward queries
  // (xl <= x < xr).
  enum { left_query = 0, removal = 1, insertion = 2, right_query = 3 };
  struct event {
    double x;
    int kind;
    std::size_t index;
  };
  std::vector<event> events;
  events.reserve(2 * cells_.size() + qs.size());
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    events.push_back({cells_[c].x_left, insertion, c});
    events.push_back({cells_[c].x_right, removal, c});
  }
  for (std::size_t q = 0; q < qs.size(); ++q)
    events.push_back({qs[q].x, qs[q].right ? right_query : left_query, q});
  std::sort(events.begin(), events.end(), [](const event& a, const event& b) {
    return a.x != b.x ? a.x < b.x : a.kind < b.kind;
  });
  std::vector<std::optional<std::size_t>> found(qs.size());
  std::map<double, std::size_t> active;  // bottom -> cell; disjoint in y at any x
  for (const event& e : events) {
    if (e.kind == insertion) {
      active[cells_[e.index].y_bottom] = e.index;
    } else if (e.kind == removal) {
      active.erase(cells_[e.index].y_bottom);
    } else {
      const query& q = qs[e.index];
      // The last cell whose bottom is <= y (above) or < y (below).
      auto it = q.up ? active.upper_bound(q.y) : active.lower_bound(q.y);
      if (it == active.begin()) continue;
      --it;
      if (contains_height(cells_[it->second], q.y, q.up)) found[e.index] = it->second;
    }
  }
  return found;
}

// The cells in the order of the dual path, if the dual graph (cells, adjacent when they share a
// vertical side of positive length) is a path: the polygon is then a *path polygon*. The dual
// graph of a simple polygon's decomposition is a tree, so it is a path iff no cell has three or
// more neighbours; otherwise not_path_polygon_error names such a cell, where it is, and a polygon
// vertex on its boundary.
namespace detail {

// `decomposition` is "vertical", or "horizontal" when the rectangle is given in the caller's
// frame after solving with x and y swapped.
inline std::string not_path_message(const not_path_polygon_error::offending_rectangle& k,
                                    std::size_t vertex, const char* decomposition) {
  return "polygon is not a path polygon: the rectangle [" + format_number(k.x_left) + ", " +
         format_number(k.x_right) + "] x [" + format_number(k.y_bottom) + ", " +
         format_number(k.y_top) + "] of its " + decomposition + " decomposition has " +
         std::to_string(k.neighbours) + " neighbours (vertex " + std::to_string(vertex) + " " +
         format_point(point{k.vertex_x, k.vertex_y}) + " is on its boundary)";
}

}  // namespace detail

inline std::vector<std::size_t> dual_path(const ring& r, const vertical_decomposition& d) {
  const std::size_t m = d.cells().size();
  auto degree = [&](std::size_t c) { return d.left_of(c).size() + d.right_of(c).size(); };
  std::size_t end = m;  // the path starts at its end cell with the smallest (x_left, y_bottom)
  for (std::size_t c = 0; c < m; ++c) {
    if (degree(c) >= 3) {
      const cell& k = d.cells()[c];
      std::size_t vertex = 0;  // a vertex on the cell's boundary (a side is an edge or a cut)
      point where = r[0];
      for (std::size_t i = 0; i < r.size(); ++i) {
        const point p = r[i];
        const bool on_x = p.x == k.x_left || p.x == k.x_right;
        const bool on_y = p.y == k.y_bottom || p.y == k.y_top;
        const bool in_x = k.x_left <= p.x && p.x <= k.x_right;
        const bool in_y = k.y_bottom <= p.y && p.y <= k.y_top;
        if ((on_x && in_y) || (on_y && in_x)) {
          vertex = r.input_index(i);
          where = p;
          break;
        }
      }
      const not_path_polygon_error::offending_rectangle found{
          k.x_left, k.x_right, k.y_bottom, k.y_top, degree(c), where.x, where.y};
      throw not_path_polygon_error(vertex, detail::not_path_message(found, vertex, "vertical"),
                                   found);
    }
    const bool smaller = end == m || d.cells()[c].x_left < d.cells()[end].x_left ||
                         (d.cells()[c].x_left == d.cells()[end].x_left &&
                          d.cells()[c].y_bottom < d.cells()[end].y_bottom);
    if (degree(c) <= 1 && smaller) end = c;
  }
  std::vector<std::size_t> order;
  order.reserve(m);
  std::size_t previous = m, current = end;
  while (order.size() < m) {
    order.push_back(current);
    std::size_t next = m;
    for (const auto* side : {&d.left_of(current), &d.right_of(current)})
      for (std::size_t n : *side)
        if (n != previous) next = n;
    if (next == m) break;
    previous = current;
    current = next;
  }
  return order;
}

}  // namespace orthowatch
