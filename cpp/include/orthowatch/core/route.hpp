// SPDX-License-Identifier: MIT
// orthowatch — routes: orthogonal polylines, their bends and their exact length.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "errors.hpp"
#include "exact_sum.hpp"
#include "polygon.hpp"
#include "visibility.hpp"

namespace orthowatch {

// A route as returned: no repeated consecutive points and no middle point where the direction
// continues, so every middle point is a bend (a 90-degree turn or a U-turn).
struct route {
  std::vector<point> points;

  std::size_t bends() const noexcept { return points.size() > 2 ? points.size() - 2 : 0; }
  double length() const { return exact_length().value(); }
  exact_sum exact_length() const {
    exact_sum s;
    s.add_polyline(points.data(), points.size());
    return s;
  }
};

namespace detail {

// True when b lies on the straight continuation from a through b to c (same axis, same sign).
inline bool continues_straight(point a, point b, point c) {
  const bool ab_h = a.y == b.y, bc_h = b.y == c.y;
  if (ab_h != bc_h) return false;
  return step_sign(a, b) == step_sign(b, c);
}

// Builds a route from an orthogonal point sequence: drops repeats and straight-through points.
// Works in place (the kept points are compacted to the front), so no second buffer is needed.
//
// Most points turn: the edge into them has the other axis than the edge before. That case is
// decided from the last kept point and the last edge's axis held in registers; any other point
// (a repeat, a straight or diagonal step, fewer than two kept points) takes the general steps.
inline route normalised_route(std::vector<point> pts) {
  point* const out = pts.data();  // size and data in locals: the loop stores through `out`
  const std::size_t n = pts.size();
  std::size_t kept = 0;
  point last{};                 // out[kept - 1] while kept >= 2
  bool last_horizontal = false;  // out[kept - 2].y == out[kept - 1].y while kept >= 2
  for (std::size_t i = 0; i < n; ++i) {
    const point p = out[i];
    const bool same_x = last.x == p.x, same_y = last.y == p.y;
    // Not a repeat, and the new edge's "horizontal" differs from the last edge's, so
    // continues_straight is false: the general steps below would just keep p.
    if ((kept >= 2) & !(same_x & same_y) & (same_y != last_horizontal)) {
      out[kept++] = p;
      last = p;
      last_horizontal = same_y;
      continue;
    }
    if (kept > 0 && out[kept - 1] == p) continue;
    while (kept >= 2 && continues_straight(out[kept - 2], out[kept - 1], p)) --kept;
    out[kept++] = p;
    if (kept >= 2) {
      last = p;
      last_horizontal = out[kept - 2].y == p.y;
    }
  }
  pts.resize(kept);
  return route{std::move(pts)};
}

// True when route x is better than y: fewer bends, then exactly shorter.
inline bool better(const route& x, const route& y) {
  if (x.bends() != y.bends()) return x.bends() < y.bends();
  return compare(x.exact_length(), y.exact_length()) < 0;
}

}  // namespace detail
}  // namespace orthowatch
