// SPDX-License-Identifier: GPL-3.0-or-later
// orthowatch — exact coverage verification of any orthogonal route in any simple orthogonal
// polygon, with CGAL's exact kernel and Boolean set operations (target orthowatch::verify).
//
// The seen region is built as orthogonal polygons by visibility.hpp (the derivation is there and
// in docs/verify.md); here it is joined into one Polygon_set_2 (aggregated join) and subtracted
// from P. All coordinates involved are input coordinates, held exactly by Epeck.
#pragma once

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "polygon.hpp"
#include "slabs.hpp"
#include "visibility.hpp"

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

inline cgal::polygon to_cgal(const orthogonal_polygon& poly) {
  cgal::polygon out;
  for (const point& p : poly) out.push_back(cgal::point(p.x, p.y));
  if (out.is_clockwise_oriented()) out.reverse_orientation();
  return out;
}

inline cgal::polygon to_cgal(const ring& r) {
  cgal::polygon out;
  for (std::size_t i = 0; i < r.size(); ++i) out.push_back(cgal::point(r[i].x, r[i].y));
  if (out.is_clockwise_oriented()) out.reverse_orientation();
  return out;
}

inline cgal::number area_of(const cgal::polygon_with_holes& p) {
  cgal::number a = p.outer_boundary().area();
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) a += h->area();  // holes are clockwise
  return a;
}

// Splits a ring at its repeated vertices into simple loops. CGAL's Boolean operations return
// "relatively simple" boundaries that may touch themselves at a vertex (two uncovered parts meeting
// at a corner); GeoJSON/OGC polygons must not, so the output is rebuilt from these loops.
inline std::vector<cgal::polygon> simple_loops(const cgal::polygon& ring) {
  std::vector<cgal::polygon> loops;
  std::vector<cgal::point> stack;
  for (const cgal::point& p : ring.vertices()) {
    auto again = std::find(stack.begin(), stack.end(), p);
    if (again != stack.end()) {
      loops.emplace_back(again, stack.end());
      stack.erase(again + 1, stack.end());
      continue;
    }
    stack.push_back(p);
  }
  if (stack.size() >= 3) loops.emplace_back(stack.begin(), stack.end());
  return loops;
}

// Rebuilds polygons with holes whose rings are all simple: counter-clockwise loops are shells,
// clockwise loops are holes of the smallest shell that contains them (tested at an edge midpoint,
// strictly inside because loops share no edge; the smallest, since an island's shell lies inside
// a hole of a larger shell).
inline std::vector<cgal::polygon_with_holes> with_simple_rings(
    const std::vector<cgal::polygon_with_holes>& pieces) {
  std::vector<cgal::polygon> shells, holes;
  auto sort_loops = [&](const cgal::polygon& ring) {
    for (auto& loop : simple_loops(ring))
      (loop.is_counterclockwise_oriented() ? shells : holes).push_back(std::move(loop));
  };
  for (const auto& piece : pieces) {
    sort_loops(piece.outer_boundary());
    for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) sort_loops(*h);
  }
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

// Checks exactly whether `route` covers the simple orthogonal polygon `r` under `model`.
// Throws invalid_route_error for a route that is not a route in P.
inline coverage verify(const ring& r, const std::vector<point>& route, visibility model) {
  const seen_region seen(r, route, model);
  cgal::polygon_set seen_set;
  std::vector<cgal::polygon> parts;
  parts.reserve(seen.polygons().size());
  for (const auto& poly : seen.polygons()) parts.push_back(detail::to_cgal(poly));
  seen_set.join(parts.begin(), parts.end());  // one aggregated union

  // Every seen polygon lies in P, so the route covers iff the union has P's area; only a route
  // that does not cover pays for the difference P minus the union.
  const cgal::polygon whole = detail::to_cgal(r);
  std::vector<cgal::polygon_with_holes> seen_pieces;
  seen_set.polygons_with_holes(std::back_inserter(seen_pieces));
  cgal::number seen_area = 0;
  for (const auto& piece : seen_pieces) seen_area += detail::area_of(piece);
  coverage out;
  out.covers = seen_area == whole.area();
  if (!out.covers) {
    cgal::polygon_set rest(whole);
    rest.difference(seen_set);
    std::vector<cgal::polygon_with_holes> pieces;
    rest.polygons_with_holes(std::back_inserter(pieces));
    out.uncovered = detail::with_simple_rings(pieces);
    for (const auto& piece : out.uncovered) out.uncovered_area += detail::area_of(piece);
  }
  if (!out.covers) {
    std::vector<cgal::number> xs, ys;
    for (std::size_t i = 0; i < r.size(); ++i) {
      xs.emplace_back(r[i].x);
      ys.emplace_back(r[i].y);
    }
    for (const point& p : route) {
      xs.emplace_back(p.x);
      ys.emplace_back(p.y);
    }
    out.witness = detail::interior_witness(out.uncovered.front(), xs, ys);
  }
  return out;
}

// Validates any simple orthogonal polygon (not only x-monotone) as orthowatch does: normalisation,
// then the O(n log n) simplicity sweep.
inline ring simple_orthogonal_ring(const double* xy, std::size_t n) {
  ring r = ring::from_xy(xy, n);
  if (auto contact = detail::find_self_contact(r)) throw detail::self_intersection_error(r, *contact);
  return r;
}

}  // namespace orthowatch
