// SPDX-License-Identifier: MIT
// orthowatch — routes: orthogonal polylines, their bends and their exact length.
#pragma once

#include <cstddef>
#include <vector>

#include "detail/exact_sum.hpp"
#include "polygon.hpp"

namespace orthowatch {

enum class visibility { rect, axis };

inline const char* visibility_name(visibility v) { return v == visibility::rect ? "rect" : "axis"; }

// A route as returned: no repeated consecutive points and no middle point where the direction
// continues, so every middle point is a bend (a 90-degree turn or a U-turn).
struct route {
  std::vector<point> points;

  std::size_t bends() const noexcept { return points.size() > 2 ? points.size() - 2 : 0; }
  double length() const { return exact_length().value(); }
  detail::exact_sum exact_length() const {
    detail::exact_sum s;
    for (std::size_t i = 1; i < points.size(); ++i) {
      s.add_distance(points[i - 1].x, points[i].x);
      s.add_distance(points[i - 1].y, points[i].y);
    }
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
inline route normalised_route(const std::vector<point>& pts) {
  route r;
  r.points.reserve(pts.size());
  for (const point& p : pts) {
    if (!r.points.empty() && r.points.back() == p) continue;
    while (r.points.size() >= 2 &&
           continues_straight(r.points[r.points.size() - 2], r.points.back(), p))
      r.points.pop_back();
    r.points.push_back(p);
  }
  return r;
}

}  // namespace detail
}  // namespace orthowatch
