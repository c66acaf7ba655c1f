// SPDX-License-Identifier: GPL-3.0-or-later
// orthowatch — exact coverage verification of any orthogonal route in any orthogonal polygon
// (holes allowed), with CGAL's exact kernel and Boolean set operations (target orthowatch::verify).
//
// The seen region is built as rectangles by coverage/seen_region.hpp (the derivation is there
// and in docs/theory/exact-verification.md); here it is joined with CGAL's Boolean set operations,
// strip by strip, and compared with P. All coordinates involved are input coordinates, held exactly
// by Epeck.
#pragma once

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cassert>
#include <map>
#include <utility>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <orthowatch/core/interrupt.hpp>
#include <orthowatch/core/polygon.hpp>
#include <orthowatch/core/polygon_with_holes.hpp>
#include <orthowatch/core/simplicity.hpp>
#include <orthowatch/coverage/seen_region.hpp>

namespace orthowatch {

namespace cgal {
using kernel = CGAL::Epeck;
using number = kernel::FT;
using point = kernel::Point_2;
using polygon = CGAL::Polygon_2<kernel>;
using polygon_with_holes = CGAL::Polygon_with_holes_2<kernel>;
using polygon_set = CGAL::Polygon_set_2<kernel>;
}  // namespace cgal

// An exact rational as text "p/q" (or "p"), for callers without CGAL's number types.
inline std::string exact_text(const cgal::number& v) {
  std::ostringstream s;
  s << CGAL::exact(v);
  return s.str();
}

struct coverage {
  bool covers = false;
  std::vector<cgal::polygon_with_holes> uncovered;  // P minus the seen region (regularised)
  cgal::number uncovered_area = 0;
  std::optional<cgal::point> witness;  // a point of P that no route point sees
};

namespace detail {

inline cgal::polygon to_cgal(const rectangle& r) {
  cgal::polygon out;
  out.push_back(cgal::point(r.x_min, r.y_min));
  out.push_back(cgal::point(r.x_max, r.y_min));
  out.push_back(cgal::point(r.x_max, r.y_max));
  out.push_back(cgal::point(r.x_min, r.y_max));
  return out;
}

inline cgal::number area_of(const rectangle& r) {
  return (cgal::number(r.x_max) - r.x_min) * (cgal::number(r.y_max) - r.y_min);
}

// Vertical strips that partition P's x-range, each meeting about `cells_per_strip` cells of the
// vertical decomposition; their sides are cell sides, so no coordinate is new.
inline std::vector<double> strip_sides(const vertical_decomposition& d,
                                       std::size_t cells_per_strip) {
  std::vector<double> xs;
  for (const cell& c : d.cells()) {
    xs.push_back(c.x_left);
    xs.push_back(c.x_right);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<double> sides;
  for (std::size_t i = 0; i < xs.size(); i += cells_per_strip) sides.push_back(xs[i]);
  if (sides.back() != xs.back()) sides.push_back(xs.back());
  return sides;
}

// Rectangles clipped to each strip [sides[j], sides[j+1]] (positive width only).
inline std::vector<std::vector<rectangle>> clip_to_strips(const std::vector<rectangle>& rects,
                                                          const std::vector<double>& sides) {
  std::vector<std::vector<rectangle>> strips(sides.size() - 1);
  for (const rectangle& r : rects) {
    // The first strip whose right side is beyond r's left side.
    std::size_t j = static_cast<std::size_t>(
        std::upper_bound(sides.begin(), sides.end(), r.x_min) - sides.begin());
    j = j == 0 ? 0 : j - 1;
    for (; j + 1 < sides.size() && sides[j] < r.x_max; ++j) {
      const rectangle part{std::max(r.x_min, sides[j]), std::min(r.x_max, sides[j + 1]), r.y_min,
                           r.y_max};
      if (part.x_min < part.x_max) strips[j].push_back(part);
    }
  }
  return strips;
}

inline cgal::polygon to_cgal(const ring& r) {
  cgal::polygon out;
  for (std::size_t i = 0; i < r.size(); ++i) out.push_back(cgal::point(r[i].x, r[i].y));
  if (out.is_clockwise_oriented()) out.reverse_orientation();
  return out;
}

// CGAL's exact number type behind Epeck's lazy one.
using exact_number = std::decay_t<decltype(CGAL::exact(std::declval<cgal::number>()))>;

// Twice the signed area of a ring, summed in the exact type. (Polygon_2::area() builds a lazy
// sum as deep as the ring is long, and forcing it later recursed that deep: a stack overflow at
// 10^5 vertices.)
inline exact_number twice_area(const cgal::polygon& ring) {
  exact_number twice = 0;
  for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e) {
    const cgal::point &p = e->source(), &q = e->target();
    twice += CGAL::exact(p.x()) * CGAL::exact(q.y()) - CGAL::exact(q.x()) * CGAL::exact(p.y());
  }
  return twice;
}

inline exact_number exact_area_of(const cgal::polygon_with_holes& p) {
  exact_number twice = twice_area(p.outer_boundary());
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) twice += twice_area(*h);  // clockwise
  return twice / 2;
}

inline cgal::number area_of(const cgal::polygon_with_holes& p) {
  return cgal::number(exact_area_of(p));
}

// Splits a ring at its repeated vertices into simple loops. CGAL's Boolean operations return
// "relatively simple" boundaries that may touch themselves at a vertex (two uncovered parts meeting
// at a corner); GeoJSON/OGC polygons must not, so the output is rebuilt from these loops.
// Drops the vertices where a loop goes straight on (left behind by joins, e.g. at strip cuts).
inline cgal::polygon without_straight_vertices(const std::vector<cgal::point>& loop) {
  cgal::polygon out;
  const std::size_t m = loop.size();
  for (std::size_t i = 0; i < m; ++i)
    if (!CGAL::collinear(loop[(i + m - 1) % m], loop[i], loop[(i + 1) % m])) out.push_back(loop[i]);
  return out;
}

struct less_xy {
  bool operator()(const cgal::point& a, const cgal::point& b) const {
    return CGAL::compare_xy(a, b) == CGAL::SMALLER;
  }
};

inline std::vector<cgal::polygon> simple_loops(const cgal::polygon& ring) {
  std::vector<cgal::polygon> loops;
  std::vector<cgal::point> stack;
  std::map<cgal::point, std::size_t, less_xy> place;  // where each stacked point is: O(n log n)
  for (const cgal::point& p : ring.vertices()) {
    auto again = place.find(p);
    if (again != place.end()) {
      const auto from = stack.begin() + static_cast<std::ptrdiff_t>(again->second);
      if (stack.end() - from >= 3) loops.push_back(without_straight_vertices({from, stack.end()}));
      for (auto q = from + 1; q != stack.end(); ++q) place.erase(*q);
      stack.erase(from + 1, stack.end());
      continue;
    }
    place.emplace(p, stack.size());
    stack.push_back(p);
  }
  if (stack.size() >= 3) loops.push_back(without_straight_vertices(stack));
  return loops;
}

// Rebuilds polygons with holes whose rings are all simple from closed boundary walks (interior
// on the left): counter-clockwise loops are shells, clockwise loops are holes of the smallest
// shell that contains them (tested at an edge midpoint, strictly inside because loops share no
// edge; the smallest, since an island's shell lies inside a hole of a larger shell).
inline std::vector<cgal::polygon_with_holes> with_simple_rings(
    const std::vector<cgal::polygon>& walks) {
  std::vector<cgal::polygon> shells, holes;
  for (const cgal::polygon& walk : walks)
    for (auto& loop : simple_loops(walk))
      (loop.is_counterclockwise_oriented() ? shells : holes).push_back(std::move(loop));
  std::vector<std::vector<cgal::polygon>> holes_of(shells.size());
  for (auto& hole : holes) {
    const auto a = hole.vertex(0), b = hole.vertex(1);
    const cgal::point mid((a.x() + b.x()) / 2, (a.y() + b.y()) / 2);
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < shells.size(); ++i)
      if (shells[i].bounded_side(mid) == CGAL::ON_BOUNDED_SIDE &&
          (!best || shells[i].area() < shells[*best].area()))
        best = i;
    if (best) holes_of[*best].push_back(std::move(hole));
  }
  std::vector<cgal::polygon_with_holes> out;
  for (std::size_t i = 0; i < shells.size(); ++i)
    out.emplace_back(shells[i], holes_of[i].begin(), holes_of[i].end());
  return out;
}

// The boundary of the union of axis-parallel polygons with pairwise disjoint interiors (the
// strips' uncovered parts), as closed walks with the interior on the left, without a Boolean
// operation: CGAL's aggregated join of the parts grew much faster than linearly once they were
// one large region (0.98 s at 4 * 10^4 vertices, 7.3 s at 10^5; a pairwise join was slower
// still). Where two parts meet along a line, one's edge runs up (or east) and the other's down
// (or west) over the shared stretch, with interior on both sides: that stretch is no boundary.
// So on each line the directions of the edges on it are summed along it (each point is covered
// by at most one edge of each direction, the interiors being disjoint), and the stretches whose
// sum is not 0 are the union's boundary there, merged into maximal edges. Those edges form a
// graph with as many edges in as out at every vertex (two of each where parts touch at a
// corner), so a walk along unused edges always closes; at a corner contact it may take either
// edge, since simple_loops splits every walk at its repeated vertices. O(E log E), exact.
struct axis_edge {
  cgal::number line, from, to;  // on x = line (vertical) or y = line; from -> to along it
};

inline void add_ring_edges(const cgal::polygon& ring, std::vector<axis_edge>& vertical,
                           std::vector<axis_edge>& horizontal) {
  const std::size_t m = ring.size();
  for (std::size_t i = 0; i < m; ++i) {
    const cgal::point& a = ring.vertex(static_cast<int>(i));
    const cgal::point& b = ring.vertex(static_cast<int>((i + 1) % m));
    if (a.x() == b.x()) {
      if (a.y() != b.y()) vertical.push_back({a.x(), a.y(), b.y()});
    } else {
      horizontal.push_back({a.y(), a.x(), b.x()});
    }
  }
}

// The stretches of each line whose summed direction is not 0, merged, as directed edges.
inline std::vector<axis_edge> boundary_stretches(std::vector<axis_edge> edges) {
  struct change {
    const cgal::number* line;
    const cgal::number* at;
    int delta;
  };
  std::vector<change> changes;
  changes.reserve(2 * edges.size());
  for (const axis_edge& e : edges) {
    const int up = e.from < e.to ? 1 : -1;
    changes.push_back({&e.line, up > 0 ? &e.from : &e.to, up});
    changes.push_back({&e.line, up > 0 ? &e.to : &e.from, -up});
  }
  std::sort(changes.begin(), changes.end(), [](const change& a, const change& b) {
    return *a.line < *b.line || (*a.line == *b.line && *a.at < *b.at);
  });
  std::vector<axis_edge> out;
  std::size_t i = 0;
  while (i < changes.size()) {  // one line at a time
    const cgal::number& line = *changes[i].line;
    int sum = 0, open_sum = 0;
    const cgal::number* open_at = nullptr;
    for (; i < changes.size() && *changes[i].line == line;) {
      const cgal::number& at = *changes[i].at;
      for (; i < changes.size() && *changes[i].line == line && *changes[i].at == at; ++i)
        sum += changes[i].delta;
      if (sum == open_sum) continue;  // the stretch goes on (or none was open)
      if (open_sum != 0) out.push_back(open_sum > 0 ? axis_edge{line, *open_at, at}
                                                    : axis_edge{line, at, *open_at});
      open_sum = sum;
      open_at = &at;
    }
  }
  return out;
}

inline std::vector<cgal::polygon> union_boundary(
    const std::vector<cgal::polygon_with_holes>& parts) {
  std::vector<axis_edge> vertical, horizontal;
  for (const auto& part : parts) {
    add_ring_edges(part.outer_boundary(), vertical, horizontal);
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h)
      add_ring_edges(*h, vertical, horizontal);
  }
  struct directed {
    cgal::point from, to;
  };
  std::vector<directed> edges;
  for (const axis_edge& e : boundary_stretches(std::move(vertical)))
    edges.push_back({cgal::point(e.line, e.from), cgal::point(e.line, e.to)});
  for (const axis_edge& e : boundary_stretches(std::move(horizontal)))
    edges.push_back({cgal::point(e.from, e.line), cgal::point(e.to, e.line)});
  std::multimap<cgal::point, std::size_t, less_xy> leaving;  // unused edges by start
  for (std::size_t k = 0; k < edges.size(); ++k) leaving.emplace(edges[k].from, k);
  std::vector<cgal::polygon> walks;
  while (!leaving.empty()) {
    const auto first = leaving.begin();
    const cgal::point start = first->first;
    std::size_t k = first->second;
    leaving.erase(first);
    cgal::polygon walk;
    walk.push_back(start);
    for (cgal::point at = edges[k].to; !(at == start);) {
      walk.push_back(at);
      const auto next = leaving.find(at);  // present: every vertex has an unused edge out
      assert(next != leaving.end());
      if (next == leaving.end()) break;  // never (see above); no undefined behaviour if it did
      k = next->second;
      leaving.erase(next);
      at = edges[k].to;
    }
    poll_interrupt(walk.size());
    walks.push_back(std::move(walk));
  }
  return walks;
}

// A point in the interior of the uncovered region, off every polygon, route and region
// coordinate line: such a point lies in an open cell of the grid of all those lines, where
// coverage is constant, so it is unseen indeed. It is the lowest-leftmost vertex of an outer
// boundary (a convex corner, interior up and right) moved half way to the next coordinates.
inline cgal::point interior_witness(const cgal::polygon_with_holes& piece,
                                    const std::vector<cgal::number>& xs,
                                    const std::vector<cgal::number>& ys) {
  const cgal::polygon& outer = piece.outer_boundary();
  cgal::point v = *outer.vertices_begin();
  for (const cgal::point& p : outer.vertices())
    if (p.x() < v.x() || (p.x() == v.x() && p.y() < v.y())) v = p;
  std::optional<cgal::number> next_x, next_y;
  auto consider = [&](const cgal::number& x, const cgal::number& y) {
    if (x > v.x() && (!next_x || x < *next_x)) next_x = x;
    if (y > v.y() && (!next_y || y < *next_y)) next_y = y;
  };
  for (const cgal::point& p : outer.vertices()) consider(p.x(), p.y());
  for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h)
    for (const cgal::point& p : h->vertices()) consider(p.x(), p.y());
  for (const auto& x : xs) consider(x, v.y());
  for (const auto& y : ys) consider(v.x(), y);
  return cgal::point((v.x() + *next_x) / 2, (v.y() + *next_y) / 2);
}

}  // namespace detail

// Checks exactly whether `route` covers the valid polygon `p` (check_polygon; holes allowed; a
// ring converts) under `model`. Throws invalid_route_error for a route that is not a route in P.
//
// The work is done strip by strip: P's x-range is cut into vertical strips along cell sides of
// the vertical decomposition, and in each strip the seen rectangles are joined into one
// Polygon_set_2 (aggregated join) whose exact area is compared with the area of P in the strip
// (the sum of its cells' clipped areas). Every seen rectangle lies in P, so the route covers iff
// every strip is full. CGAL's aggregated join of many adjacent rectangles grows much faster than
// linearly (50k rectangles: 42 s; 5k: 0.4 s), so one global join would not scale; strips of a
// bounded number of cells keep the total near-linear. Only a strip that is not full pays for the
// difference P minus the seen set; the uncovered pieces of all strips are finally glued along
// the strip cuts (detail::union_boundary), so that the reported region does not carry them.
inline coverage verify(const polygon& p, const std::vector<point>& route, visibility model,
                       std::size_t cells_per_strip = 64) {
  const seen_region seen(p, route, model);
  const vertical_decomposition& d = seen.vertical();
  std::vector<rectangle> cells;
  cells.reserve(d.cells().size());
  for (const cell& c : d.cells()) cells.push_back({c.x_left, c.x_right, c.y_bottom, c.y_top});
  const std::vector<double> sides = detail::strip_sides(d, cells_per_strip);
  const auto seen_by_strip = detail::clip_to_strips(seen.rectangles(), sides);
  const auto cells_by_strip = detail::clip_to_strips(cells, sides);

  coverage out;
  std::vector<cgal::polygon_with_holes> uncovered_parts;  // per strip, joined at the end
  for (std::size_t j = 0; j + 1 < sides.size(); ++j) {
    detail::poll_interrupt(detail::interrupt_poll_work);  // a strip's joins take a while
    std::vector<cgal::polygon> parts;
    for (const rectangle& q : seen_by_strip[j]) parts.push_back(detail::to_cgal(q));
    cgal::polygon_set seen_set;
    seen_set.join(parts.begin(), parts.end());
    std::vector<cgal::polygon_with_holes> pieces;
    seen_set.polygons_with_holes(std::back_inserter(pieces));
    detail::exact_number seen_area = 0, strip_area = 0;
    for (const auto& piece : pieces) seen_area += detail::exact_area_of(piece);
    for (const rectangle& q : cells_by_strip[j]) strip_area += CGAL::exact(detail::area_of(q));
    if (seen_area == strip_area) continue;
    std::vector<cgal::polygon> whole;
    for (const rectangle& q : cells_by_strip[j]) whole.push_back(detail::to_cgal(q));
    cgal::polygon_set rest;
    rest.join(whole.begin(), whole.end());
    rest.difference(seen_set);
    rest.polygons_with_holes(std::back_inserter(uncovered_parts));
  }
  out.covers = uncovered_parts.empty();
  if (!out.covers) {
    out.uncovered = detail::with_simple_rings(detail::union_boundary(uncovered_parts));
    detail::exact_number area = 0;  // the strips' parts: exact, whatever the gluing does
    for (const auto& part : uncovered_parts) area += detail::exact_area_of(part);
    out.uncovered_area = cgal::number(area);
    std::vector<cgal::number> xs, ys;
    for (std::size_t k = 0; k < p.ring_count(); ++k) {
      const ring& r = p.ring_at(k);
      for (std::size_t i = 0; i < r.size(); ++i) {
        xs.emplace_back(r[i].x);
        ys.emplace_back(r[i].y);
      }
    }
    for (const point& p : route) {
      xs.emplace_back(p.x);
      ys.emplace_back(p.y);
    }
    out.witness = detail::interior_witness(out.uncovered.front(), xs, ys);
  }
  return out;
}

namespace detail {

// Does the closed axis-parallel edge from a to b meet the open box (x0, x1) x (y0, y1)?
inline bool edge_meets_open_box(point a, point b, const cgal::number& x0, const cgal::number& x1,
                                const cgal::number& y0, const cgal::number& y1) {
  const double lo_x = std::min(a.x, b.x), hi_x = std::max(a.x, b.x);
  const double lo_y = std::min(a.y, b.y), hi_y = std::max(a.y, b.y);
  return x0 < hi_x && lo_x < x1 && y0 < hi_y && lo_y < y1;
}

}  // namespace detail

// Clearance, checked exactly and without the solver's erosion: the first route point i such
// that the square [-r, r]^2 swept along the segment from point i to point i + 1 (or around the
// point, for a one-point route) leaves P, or nothing when the whole footprint stays in P.
// The route must be a route in P (verify checks that). The swept square is the closed box
// [min x - r, max x + r] x [min y - r, max y + r]; since its centre line lies in P and the box's
// interior is connected, the box lies in P iff no edge of P meets its interior. The box's sides
// are exact (CGAL's exact numbers), compared with the edges' input coordinates.
inline std::optional<std::size_t> first_clearance_violation(const polygon& p,
                                                            const std::vector<point>& route,
                                                            double r) {
  const std::size_t segments = route.size() > 1 ? route.size() - 1 : route.size();
  for (std::size_t i = 0; i < segments; ++i) {
    detail::poll_interrupt(p.vertex_count());
    const point a = route[i], b = route.size() > 1 ? route[i + 1] : route[i];
    const cgal::number x0 = cgal::number(std::min(a.x, b.x)) - r;
    const cgal::number x1 = cgal::number(std::max(a.x, b.x)) + r;
    const cgal::number y0 = cgal::number(std::min(a.y, b.y)) - r;
    const cgal::number y1 = cgal::number(std::max(a.y, b.y)) + r;
    for (std::size_t k = 0; k < p.ring_count(); ++k) {
      const ring& ring_k = p.ring_at(k);
      for (std::size_t j = 0; j < ring_k.size(); ++j)
        if (detail::edge_meets_open_box(ring_k[j], ring_k.at_cyclic(j + 1), x0, x1, y0, y1))
          return i;
    }
  }
  return std::nullopt;
}

// Validates any orthogonal polygon (not only x-monotone; holes allowed) as orthowatch does:
// normalisation of every ring, then the O(n log n) sweep for contacts and the holes' places.
inline polygon valid_polygon(const polygon_view& v) {
  polygon p = polygon::from_view(v);
  check_polygon(p);
  return p;
}

inline ring simple_orthogonal_ring(const double* xy, std::size_t n) {
  ring r = ring::from_xy(xy, n);
  check_simple(r);
  return r;
}

}  // namespace orthowatch
