// SPDX-License-Identifier: MIT
// orthowatch — dispatch: which row of the solver table runs, in which frame. Within a frame the
// rows of the algorithm and the model are tried in table order; the first that takes the start
// and returns a route wins. Which frames are tried depends on the guarantee: an optimum in one
// frame is an optimum (routes, bends and lengths are the same in every frame), so "optimal"
// needs one frame in which P is monotone; the paper's route is not, so it is found in every
// frame that applies and the better one kept.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "../core/errors.hpp"
#include "../core/polygon.hpp"
#include "../core/polygon_with_holes.hpp"
#include "../core/route.hpp"
#include "../core/simplicity.hpp"
#include "../decompose/slabs.hpp"
#include "../heuristic/joined_route.hpp"
#include "../heuristic/simplified_route.hpp"
#include "../options.hpp"
#include "frame.hpp"
#include "table.hpp"

namespace orthowatch {

// A route, the frame it was found in, the algorithm that found it (never `automatic`) and the
// row of the solver table that ran.
struct solution {
  route found;
  orientation frame = orientation::x;
  algorithm method = algorithm::paper;
  const solver_case* solver = nullptr;
  bool proven_optimal() const { return solver && solver->promise == guarantee::proven_optimal; }
};

namespace detail {

struct framed_route {
  route found;
  const solver_case* row;
};

// Which rows a frame may try. monotone: the rows for x-monotone polygons and path polygons.
// linear_only: those of them without a step limit. any_polygon: the rows for any polygon,
// holes allowed.
enum class rows_allowed { monotone, linear_only, any_polygon };

inline bool row_allowed(const solver_case& row, rows_allowed allowed) {
  if ((row.shape == polygon_class::any) != (allowed == rows_allowed::any_polygon)) return false;
  return allowed != rows_allowed::linear_only || row.default_max_steps == 0;
}

// The first row of `method` and the model, in table order, that takes the start and returns a
// route for ring r (in the frame given). A row for x-monotone polygons that finds r is not
// x-monotone (not_monotone_error) hands r to the rows of other polygon classes; when none is
// left, that error goes to the caller.
inline std::optional<framed_route> solve_in_frame(const ring& r, const std::optional<point>& start,
                                                  const solve_options& options, algorithm method,
                                                  rows_allowed allowed = rows_allowed::monotone) {
  const frame_input in(r, start, options.model);
  std::optional<not_monotone_error> not_x_monotone;
  for (const solver_case& row : solver_table()) {
    if (row.method != method || !takes_model(row.model, options.model)) continue;
    if (!takes_start(row.start, start.has_value())) continue;
    if (!row_allowed(row, allowed)) continue;
    if (not_x_monotone && row.shape == polygon_class::x_monotone) continue;
    try {
      const std::size_t max_steps = options.max_steps.value_or(row.default_max_steps);
      if (std::optional<route> found = row.run(in, max_steps))
        return framed_route{std::move(*found), &row};
    } catch (const not_path_polygon_error&) {
      throw;
    } catch (const not_monotone_error& e) {
      if (row.shape != polygon_class::x_monotone) throw;
      not_x_monotone = e;
    }
  }
  if (not_x_monotone) throw *not_x_monotone;
  return std::nullopt;
}

inline std::optional<framed_route> solve_in_y_frame(const double* xy, std::size_t n,
                                                    const solve_options& options, algorithm method,
                                                    rows_allowed allowed = rows_allowed::monotone) {
  return in_y_frame(xy, n, options.start, [&](const ring& r, const std::optional<point>& start) {
    return solve_in_frame(r, start, options, method, allowed);
  });
}

// The paper's route in the frame(s) that `options.frame` asks for.
inline solution paper_solution(const double* xy, std::size_t n, const solve_options& options) {
  const algorithm paper = algorithm::paper;
  if (options.frame == orientation::y) {
    framed_route in_y = *solve_in_y_frame(xy, n, options, paper);
    return {std::move(in_y.found), orientation::y, paper, in_y.row};
  }
  const ring r = ring::from_xy(xy, n);
  if (options.frame == orientation::x) {
    framed_route in_x = *solve_in_frame(r, options.start, options, paper);
    return {std::move(in_x.found), orientation::x, paper, in_x.row};
  }
  std::optional<framed_route> in_x;
  std::optional<not_path_polygon_error> x_error;
  try {
    in_x = solve_in_frame(r, options.start, options, paper);
  } catch (const not_path_polygon_error& e) {
    x_error = e;
  }
  // An x-monotone polygon is only tried in the y frame when it is y-monotone too (an O(n) check
  // that usually stops early); looking for a horizontal path dual would cost O(n log n) on
  // every input.
  const bool x_monotone = in_x && in_x->row->shape == polygon_class::x_monotone;
  if (x_monotone && !is_y_monotone(r))
    return {std::move(in_x->found), orientation::x, paper, in_x->row};
  try {
    framed_route in_y = *solve_in_y_frame(xy, n, options, paper);
    if (!in_x || better(in_y.found, in_x->found))
      return {std::move(in_y.found), orientation::y, paper, in_y.row};
  } catch (const not_path_polygon_error& e) {
    if (!in_x)
      throw not_path_polygon_error(
          x_error->vertex(),
          std::string(x_error->what()) + "; nor is it y-monotone or a path polygon of its " +
              "horizontal decomposition: " + e.what(),
          x_error->rectangle());
  }
  return {std::move(in_x->found), orientation::x, paper, in_x->row};
}

// The optimal route of a monotone polygon, from no start or any start in P: one frame in which
// P is monotone, x first. Under "rect" with a start outside the x frame's end boxes, a polygon
// monotone in both directions tries the y frame's linear rows (its end boxes, Theorem 3) before
// the x frame's search (Theorem 9).
inline solution monotone_optimal_solution(const double* xy, std::size_t n,
                                          const solve_options& options) {
  const algorithm optimal = algorithm::optimal;
  const std::optional<point>& start = options.start;
  if (options.frame != orientation::y) {
    const ring r = ring::from_xy(xy, n);
    try {
      const bool y_boxes_first = options.frame == orientation::automatic && start &&
                                 options.model == visibility::rect && is_y_monotone(r);
      const rows_allowed first =
          y_boxes_first ? rows_allowed::linear_only : rows_allowed::monotone;
      if (std::optional<framed_route> in_x = solve_in_frame(r, start, options, optimal, first))
        return {std::move(in_x->found), orientation::x, optimal, in_x->row};
      if (std::optional<framed_route> in_y =
              solve_in_y_frame(xy, n, options, optimal, rows_allowed::linear_only))
        return {std::move(in_y->found), orientation::y, optimal, in_y->row};
      framed_route in_x = *solve_in_frame(r, start, options, optimal);
      return {std::move(in_x.found), orientation::x, optimal, in_x.row};
    } catch (const not_monotone_error& e) {
      if (options.frame == orientation::x) throw;
      if (!is_y_monotone(r))
        throw not_monotone_error(e.vertex(), std::string(e.what()) +
                                                 "; nor is it y-monotone, and algorithm "
                                                 "'optimal' needs a polygon monotone in x or in y");
    }
  }
  framed_route in_y = *solve_in_y_frame(xy, n, options, optimal);
  return {std::move(in_y.found), orientation::y, optimal, in_y.row};
}

// Whose step limit a search runs under when the caller sets none: the row's default (algorithm
// "optimal") or its auto_max_steps (algorithm "auto").
enum class search_limit { optimal, automatic };

// The search over every route on the grid (a polygon monotone in neither direction, or with
// holes), on the caller's own polygon (validated), from `incumbent` when one is known. The
// search checks that the start is in P.
inline solution searched_solution(const polygon& p, const solve_options& options,
                                  const route* incumbent = nullptr,
                                  search_limit limits = search_limit::optimal) {
  frame_input in(p, options.start, options.model);
  in.set_incumbent(incumbent);
  for (const solver_case& row : solver_table()) {
    if (row.method != algorithm::optimal || !takes_model(row.model, options.model)) continue;
    if (!row_allowed(row, rows_allowed::any_polygon)) continue;
    const bool automatic = limits == search_limit::automatic && row.auto_max_steps != 0;
    const std::size_t limit =
        options.max_steps.value_or(automatic ? row.auto_max_steps : row.default_max_steps);
    if (std::optional<route> found = row.run(in, limit))
      return {std::move(*found), orientation::x, algorithm::optimal, &row};
  }
  throw std::logic_error("orthowatch: the solver table has no search for simple polygons");
}

// The caller's own polygon without holes, validated.
inline polygon checked_polygon(const double* xy, std::size_t n) {
  ring r = ring::from_xy(xy, n);
  check_simple(r);
  return polygon(std::move(r));
}

// The optimal route: the monotone programmes where they apply, else the search.
inline solution optimal_solution(const double* xy, std::size_t n, const solve_options& options) {
  try {
    return monotone_optimal_solution(xy, n, options);
  } catch (const not_monotone_error&) {
    // monotone in neither direction, or not in the frame asked for: the search has no frame
  }
  return searched_solution(checked_polygon(xy, n), options);
}

// The joined route (any polygon, holes allowed, any start in P), on the caller's own polygon
// (validated).
inline solution joined_solution(const polygon& p, const solve_options& options) {
  const frame_input in(p, options.start, options.model);
  const solver_case& row = solver_row(algorithm::heuristic, options.model, start_kind::any_point);
  return {*row.run(in, 0), orientation::x, algorithm::heuristic, &row};
}

// The heuristic: the paper's route simplified on the caller's own polygon where the paper's
// method applies (a path polygon, or x- or y-monotone, with the start on the boundary), else
// the joined route. With `simplify` false (auto, above heuristic::simplify_max_vertices, where
// the simplification can take seconds) the paper's route is returned as it is.
inline solution heuristic_solution(const double* xy, std::size_t n, const solve_options& options,
                                   bool simplify = true) {
  std::optional<solution> paper;
  try {
    paper = paper_solution(xy, n, options);
  } catch (const not_path_polygon_error&) {
    return joined_solution(checked_polygon(xy, n), options);
  } catch (const invalid_start_error&) {
    // an interior start, or one outside P (it says so)
    return joined_solution(checked_polygon(xy, n), options);
  }
  if (!simplify) return *paper;
  paper->found = heuristic::simplified_route(ring::from_xy(xy, n), std::move(paper->found),
                                             options.model, options.start.has_value());
  paper->method = algorithm::heuristic;
  paper->solver = &solver_row(algorithm::heuristic, options.model, start_kind::any);
  return *paper;
}

// auto's last step: the search's optimum from `best` within auto's steps, else `best`.
inline solution searched_or(solution best, const polygon& p, const solve_options& options) {
  try {
    return searched_solution(p, options, &best.found, search_limit::automatic);
  } catch (const step_limit_error&) {
    return best;  // the search did not finish in auto's steps
  }
}

}  // namespace detail

// Solves for `n` vertices given as interleaved x, y doubles, reading the memory only.
// automatic: optimal when P is monotone in a frame that `options.frame` allows, else the
// heuristic's route, replaced by the search's optimum when the search finishes within the
// table's auto_max_steps; when an exact programme stops at its step limit, the heuristic (the
// paper's route for path polygons above heuristic::simplify_max_vertices vertices). It fails
// only on input that is not a simple orthogonal polygon, or a start outside P.
inline solution dispatch(const double* xy, std::size_t n, const solve_options& options) {
  switch (options.method) {
    case algorithm::paper: return detail::paper_solution(xy, n, options);
    case algorithm::heuristic: return detail::heuristic_solution(xy, n, options);
    case algorithm::optimal: return detail::optimal_solution(xy, n, options);
    case algorithm::automatic: break;
  }
  const bool simplify = n <= heuristic::simplify_max_vertices;
  try {
    return detail::monotone_optimal_solution(xy, n, options);
  } catch (const not_monotone_error&) {
    // No programme for monotone polygons applies: the search, from the heuristic's route.
  } catch (const step_limit_error&) {
    return detail::heuristic_solution(xy, n, options, simplify);
  }
  solution best = detail::heuristic_solution(xy, n, options, simplify);
  return detail::searched_or(std::move(best), detail::checked_polygon(xy, n), options);
}

// Solves a polygon with holes or without. A polygon with holes is never x-monotone and never a
// path polygon: "paper" refuses it, "heuristic" is the joined route, "optimal" the search, and
// "auto" the joined route replaced by the search's optimum when the search finishes within its
// auto_max_steps. Without holes, as above.
inline solution dispatch(const polygon_view& input, const solve_options& options) {
  if (input.holes.empty()) return dispatch(input.outer.xy, input.outer.n, options);
  polygon p = polygon::from_view(input);
  check_polygon(p);
  if (options.start && options.method != algorithm::paper) check_in_polygon(p, *options.start);
  switch (options.method) {
    case algorithm::paper:
      throw not_path_polygon_error(
          invalid_polygon_error::no_vertex,
          "polygon has holes, so it is neither x-monotone nor a path polygon, and algorithm "
          "'paper' needs one; 'heuristic', 'optimal' and 'auto' take polygons with holes");
    case algorithm::heuristic: return detail::joined_solution(p, options);
    case algorithm::optimal: return detail::searched_solution(p, options);
    case algorithm::automatic: break;
  }
  solution joined = detail::joined_solution(p, options);
  return detail::searched_or(std::move(joined), p, options);
}

}  // namespace orthowatch
