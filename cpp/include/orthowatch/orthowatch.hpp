// SPDX-License-Identifier: MIT
// orthowatch — watchman routes with few bends in orthogonal polygons. The one public entry header.
//
//   #include <orthowatch/orthowatch.hpp>
//   std::vector<std::array<double, 2>> floor = {{0, 0}, {3, 0}, {3, 3}, {2, 3},
//                                               {2, 1}, {1, 1}, {1, 3}, {0, 3}};
//   orthowatch::route r = orthowatch::solve(floor);   // covers P under "rect"
//   // r.points, r.bends(), r.length()
//
// Header-only, C++17, no dependencies. Terms are those of docs/definitions.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "errors.hpp"
#include "heuristic.hpp"
#include "optimal.hpp"
#include "optimal_axis.hpp"
#include "optimal_axis_float.hpp"
#include "optimal_axis_start.hpp"
#include "optimal_rect_start.hpp"
#include "paper.hpp"
#include "path.hpp"
#include "polygon.hpp"
#include "route.hpp"
#include "slabs.hpp"

#define ORTHOWATCH_VERSION_MAJOR 0
#define ORTHOWATCH_VERSION_MINOR 1
#define ORTHOWATCH_VERSION_PATCH 0

namespace orthowatch {

inline constexpr const char* version = "0.1.0";

// paper: the seed paper's method (docs/paper-algorithm.md). heuristic: the paper's route,
// simplified while an exact coverage test allows (heuristic.hpp, docs/heuristic.md); best effort,
// not optimal. optimal: fewest bends, then least length, over all routes (optimal.hpp,
// optimal_axis.hpp, optimal_axis_float.hpp, optimal_axis_start.hpp, optimal_rect_start.hpp,
// docs/optimal.md) for x- or y-monotone polygons, in both models, with and without a start
// point: O(n) under "rect" without a start and from a start that sees all of P on one side of
// it, and from an end wall under "axis"; otherwise by exact programmes with a step limit.
// automatic (the default, "auto"): optimal when the polygon is monotone in a frame that the
// orientation allows, else paper (path polygons). The choice depends on the polygon's shape
// only: a step-limit error of optimal is raised, never answered by paper instead.
enum class algorithm { automatic, paper, heuristic, optimal };

inline const char* algorithm_name(algorithm a) {
  switch (a) {
    case algorithm::automatic: return "auto";
    case algorithm::paper: return "paper";
    case algorithm::heuristic: return "heuristic";
    case algorithm::optimal: break;
  }
  return "optimal";
}

inline algorithm parse_algorithm(const std::string& name) {
  if (name == "auto") return algorithm::automatic;
  if (name == "paper") return algorithm::paper;
  if (name == "heuristic") return algorithm::heuristic;
  if (name == "optimal") return algorithm::optimal;
  throw invalid_argument_error("unknown algorithm '" + name +
                               "' (expected 'auto', 'paper', 'heuristic' or 'optimal')");
}

// Which frame a polygon is solved in. `x`: as given (x-monotone, else a path polygon of the
// vertical decomposition). `y`: with x and y swapped (y-monotone, else a path polygon of the
// horizontal decomposition), the route swapped back. `automatic`: every frame that applies, the
// better route winning (fewer bends, then exactly shorter; the x frame on a tie). See
// docs/paper-algorithm.md section 8.
enum class orientation { automatic, x, y };

inline const char* orientation_name(orientation o) {
  return o == orientation::automatic ? "auto" : o == orientation::x ? "x" : "y";
}

inline orientation parse_orientation(const std::string& name) {
  if (name == "auto") return orientation::automatic;
  if (name == "x") return orientation::x;
  if (name == "y") return orientation::y;
  throw invalid_argument_error("unknown orientation '" + name + "' (expected 'auto', 'x' or 'y')");
}

struct solve_options {
  visibility model = visibility::rect;
  algorithm method = algorithm::automatic;
  std::optional<point> start;  // fixed variant: a point on the boundary of P
  orientation frame = orientation::automatic;
  // algorithm::optimal (and automatic when it picks optimal): the step limit of the exact
  // programmes (Theorems 7, 8 and 9), after which they stop with invalid_argument_error; empty
  // for each one's default
  // (axis_staircase_state_limit, axis_start_state_limit, rect_start_state_limit).
  std::optional<std::size_t> step_limit;
};

// A route, the frame it was found in and the algorithm that found it (neither `automatic`).
struct solution {
  route path;
  orientation frame = orientation::x;
  algorithm method = algorithm::paper;
};

namespace detail {

struct framed_route {
  route path;
  bool x_monotone;  // solved by the O(n) x-monotone method
};

// The x frame: x-monotone polygons take the O(n) path; a simple polygon that is not x-monotone is
// solved as a path polygon (path.hpp) if it is one, else not_path_polygon_error says which
// rectangle of its vertical decomposition has three or more neighbours.
inline framed_route solve_x_frame(const ring& r, const solve_options& options,
                                  const std::optional<point>& start) {
  try {
    return {paper_route(r, options.model, start), true};
  } catch (const not_path_polygon_error&) {
    throw;
  } catch (const not_monotone_error&) {
    return {paper_route_path(r, options.model, start), false};
  }
}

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

// The y frame's work: the route found on the transposed vertices, swapped back. A failure of the
// frame itself is reported in the caller's coordinates, as a rectangle of the horizontal
// decomposition.
inline route solve_y_frame_swapped(const double* xy, std::size_t n, const solve_options& options) {
  const std::vector<double> yx = transposed(xy, n);
  const ring r = ring::from_xy(yx.data(), n);
  try {
    return swapped(solve_x_frame(r, options, swapped(options.start)).path);
  } catch (const not_path_polygon_error& e) {
    const auto& k = e.rectangle();
    const not_path_polygon_error::offending_rectangle back{
        k.y_bottom, k.y_top, k.x_left, k.x_right, k.neighbours, k.vertex_y, k.vertex_x};
    throw not_path_polygon_error(e.vertex(), not_path_message(back, e.vertex(), "horizontal"),
                                 back);
  }
}

// Runs `solve` (which works on the transposed vertices) and reports a bad start point or a
// self-intersection in the caller's coordinates: on those errors only, the check is redone on
// the caller's own vertices.
template <class Solve>
auto in_caller_coordinates(const double* xy, std::size_t n, const std::optional<point>& start,
                           Solve&& solve) -> decltype(solve()) {
  try {
    return solve();
  } catch (const invalid_start_error&) {
    check_start(ring::from_xy(xy, n), *start);
    throw;
  } catch (const invalid_polygon_error& e) {
    if (e.which() != defect::self_intersection) throw;
    const ring r = ring::from_xy(xy, n);
    if (auto contact = find_self_contact(r)) throw self_intersection_error(r, *contact);
    throw;
  }
}

// The y frame on the caller's raw vertices. A failure of the frame itself is reported in the
// caller's coordinates, as a rectangle of the horizontal decomposition.
inline route solve_y_frame(const double* xy, std::size_t n, const solve_options& options) {
  return in_caller_coordinates(xy, n, options.start,
                               [&] { return solve_y_frame_swapped(xy, n, options); });
}

// y-monotone iff exactly two horizontal edges are local extrema in y (for a simple polygon: one
// lowest and one highest chain end). Stops at the third, so most polygons are rejected after a
// few edges. Normalised rings alternate horizontal and vertical edges.
inline bool is_y_monotone(const ring& r) {
  const std::size_t n = r.size();
  std::size_t extrema = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const point a = r[i], b = r.at_cyclic(i + 1);
    if (a.y != b.y) continue;  // vertical edge
    const point before = r[(i + n - 1) % n], after = r.at_cyclic(i + 2);
    const bool comes_up = before.y < a.y, goes_up = after.y > b.y;
    if (comes_up != goes_up && ++extrema > 2) return false;
  }
  return extrema == 2;
}

// The paper's route in the frame(s) that `options.frame` asks for.
inline solution paper_solution(const double* xy, std::size_t n, const solve_options& options) {
  if (options.frame == orientation::y) return {solve_y_frame(xy, n, options), orientation::y};
  const ring r = ring::from_xy(xy, n);
  if (options.frame == orientation::x)
    return {solve_x_frame(r, options, options.start).path, orientation::x};
  // automatic
  std::optional<framed_route> in_x;
  std::optional<not_path_polygon_error> x_error;
  try {
    in_x = solve_x_frame(r, options, options.start);
  } catch (const not_path_polygon_error& e) {
    x_error = e;
  }
  // An x-monotone polygon is only tried in the y frame when it is y-monotone too (an O(n) check
  // that usually stops early); looking for a horizontal path dual would cost O(n log n) on
  // every input.
  if (in_x && in_x->x_monotone && !is_y_monotone(r)) return {std::move(in_x->path), orientation::x};
  try {
    route in_y = solve_y_frame(xy, n, options);
    if (!in_x || better(in_y, in_x->path)) return {std::move(in_y), orientation::y};
  } catch (const not_path_polygon_error& e) {
    if (!in_x)
      throw not_path_polygon_error(
          x_error->vertex(),
          std::string(x_error->what()) + "; nor is it y-monotone or a path polygon of its " +
              "horizontal decomposition: " + e.what(),
          x_error->rectangle());
  }
  return {std::move(in_x->path), orientation::x};
}

// The optimal route in the x frame of ring r, from the start if there is one. Under "rect" a
// start outside Theorem 3's boxes takes the exact search of Theorem 9, or, if `search` is false,
// std::nullopt (the caller tries the y frame's boxes first).
inline std::optional<route> optimal_in_x_frame(const ring& r, const std::optional<point>& start,
                                               const solve_options& options, bool search) {
  const slabs s = decompose_x_monotone(r);
  const std::optional<std::size_t>& limit = options.step_limit;
  if (!start) {
    if (options.model == visibility::rect) return optimal_route_rect(s);
    return optimal_route_axis(s, limit.value_or(axis_staircase_state_limit));
  }
  check_start(r, *start);
  if (options.model == visibility::axis)
    return optimal_route_axis_from_anywhere(s, *start, limit.value_or(axis_start_state_limit));
  if (search)
    return optimal_route_rect_from_anywhere(s, *start, limit.value_or(rect_start_state_limit));
  return optimal_route_rect_from(s, *start);
}

inline std::optional<route> optimal_in_y_frame(const double* xy, std::size_t n,
                                               const std::optional<point>& start,
                                               const solve_options& options, bool search) {
  return in_caller_coordinates(xy, n, start, [&] {
    const std::vector<double> yx = transposed(xy, n);
    const ring r = ring::from_xy(yx.data(), n);
    try {
      std::optional<route> found = optimal_in_x_frame(r, swapped(start), options, search);
      if (found) *found = swapped(std::move(*found));
      return found;
    } catch (const not_monotone_error& e) {
      throw not_monotone_error(e.vertex(), "polygon is not y-monotone (orientation 'y'; vertex " +
                                               std::to_string(e.vertex()) + ")");
    }
  });
}

// Theorems 1, 3, 4, 6, 7, 8 and 9 are about every route in P, so one monotone frame is enough: x
// when the polygon is x-monotone, else y when it is y-monotone. Under "rect" with a start point
// outside the x frame's boxes, a polygon monotone in both directions tries the y frame's boxes
// (Theorem 3, O(n)) before the search of Theorem 9. Path polygons are not covered by the theory
// yet.
inline solution optimal_solution(const double* xy, std::size_t n, const solve_options& options) {
  const std::optional<point>& start = options.start;
  if (options.frame != orientation::y) {
    const ring r = ring::from_xy(xy, n);
    try {
      const bool y_boxes_first = options.frame == orientation::automatic && start &&
                                 options.model == visibility::rect && is_y_monotone(r);
      if (std::optional<route> in_x = optimal_in_x_frame(r, start, options, !y_boxes_first))
        return {std::move(*in_x), orientation::x};
      if (std::optional<route> in_y = optimal_in_y_frame(xy, n, start, options, false))
        return {std::move(*in_y), orientation::y};
      return {std::move(*optimal_in_x_frame(r, start, options, true)), orientation::x};
    } catch (const not_monotone_error& e) {
      if (options.frame == orientation::x) throw;
      if (!is_y_monotone(r))
        throw not_monotone_error(e.vertex(), std::string(e.what()) +
                                                 "; nor is it y-monotone, and algorithm "
                                                 "'optimal' needs a polygon monotone in x or in y");
    }
  }
  return {std::move(*optimal_in_y_frame(xy, n, start, options, true)), orientation::y};
}

}  // namespace detail

// Solves for `n` vertices given as interleaved x, y doubles. The memory is only read.
inline solution solve_detailed(const double* xy, std::size_t n, const solve_options& options = {}) {
  if (options.method == algorithm::optimal || options.method == algorithm::automatic) {
    try {
      solution found = detail::optimal_solution(xy, n, options);
      found.method = algorithm::optimal;
      return found;
    } catch (const not_monotone_error&) {
      // No theorem covers a polygon monotone in neither allowed frame: automatic falls back to
      // the paper's method, which also solves path polygons.
      if (options.method == algorithm::optimal) throw;
    }
  }
  solution found = detail::paper_solution(xy, n, options);
  if (options.method == algorithm::heuristic) {
    found.path = simplified_route(ring::from_xy(xy, n), std::move(found.path), options.model,
                                  options.start.has_value());
    found.method = algorithm::heuristic;
  }
  return found;
}

inline route solve(const double* xy, std::size_t n, const solve_options& options = {}) {
  return solve_detailed(xy, n, options).path;
}

// Solves for any container of points with x and y accessible as p[0], p[1] (std::array, ...).
template <class Points>
route solve(const Points& vertices, const solve_options& options = {}) {
  std::vector<double> xy;
  xy.reserve(2 * vertices.size());
  for (const auto& v : vertices) {
    xy.push_back(static_cast<double>(v[0]));
    xy.push_back(static_cast<double>(v[1]));
  }
  return solve(xy.data(), vertices.size(), options);
}

}  // namespace orthowatch
