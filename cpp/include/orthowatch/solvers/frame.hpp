// SPDX-License-Identifier: MIT
// orthowatch — the x/y frame adapter, written once: a polygon is solved as given (the x frame)
// or with x and y swapped (the y frame), the route swapped back, and every error reported in the
// caller's coordinates and vertex indices.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../core/errors.hpp"
#include "../core/polygon.hpp"
#include "../core/route.hpp"
#include "../core/simplicity.hpp"
#include "../decompose/vertical.hpp"

namespace orthowatch {
namespace detail {

inline std::optional<point> swapped(const std::optional<point>& p) {
  if (!p) return std::nullopt;
  return point{p->y, p->x};
}

inline route swapped(route r) {
  for (point& p : r.points) p = point{p.y, p.x};
  return r;  // swapping the axes keeps every turn a turn: the route stays normalised
}

// The vertices with x and y swapped, in the caller's order (so that error messages keep the
// caller's vertex indices).
inline std::vector<double> transposed(const double* xy, std::size_t n) {
  std::vector<double> yx(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    yx[2 * i] = xy[2 * i + 1];
    yx[2 * i + 1] = xy[2 * i];
  }
  return yx;
}

// A frame's failure in the caller's words: a rectangle of the horizontal decomposition for a
// polygon that is no path polygon there, "not y-monotone" for one that is not monotone there.
[[noreturn]] inline void rethrow_in_caller_frame(const not_monotone_error& e) {
  if (const auto* p = dynamic_cast<const not_path_polygon_error*>(&e)) {
    const auto& k = p->rectangle();
    const not_path_polygon_error::offending_rectangle back{
        k.y_bottom, k.y_top, k.x_left, k.x_right, k.neighbours, k.vertex_y, k.vertex_x};
    throw not_path_polygon_error(p->vertex(), not_path_message(back, p->vertex(), "horizontal"),
                                 back);
  }
  throw not_monotone_error(e.vertex(), "polygon is not y-monotone (orientation 'y'; vertex " +
                                           std::to_string(e.vertex()) + ")");
}

// Runs `solve` in the y frame: `solve(ring, start)` gets the transposed polygon and start and
// returns an optional route (or a value with a `.found` route) there, which comes back swapped.
// A bad start point or a self-intersection is reported in the caller's coordinates: on those
// errors only, the check is redone on the caller's own vertices.
template <class Solve>
auto in_y_frame(const double* xy, std::size_t n, const std::optional<point>& start,
                Solve&& solve) {
  try {
    const std::vector<double> yx = transposed(xy, n);
    const ring r = ring::from_xy(yx.data(), n);
    try {
      auto found = solve(r, swapped(start));
      if (found) found->found = swapped(std::move(found->found));
      return found;
    } catch (const not_monotone_error& e) {
      rethrow_in_caller_frame(e);
    }
  } catch (const invalid_start_error&) {
    check_start(ring::from_xy(xy, n), *start);  // outside P, or (the paper's) inside it
    throw;
  } catch (const invalid_polygon_error& e) {
    if (e.which() != defect::self_intersection) throw;
    check_simple(ring::from_xy(xy, n));
    throw;
  }
}

}  // namespace detail
}  // namespace orthowatch
