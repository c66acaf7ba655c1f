// SPDX-License-Identifier: MIT
// orthowatch — the solver table: for every case (algorithm, visibility model, start kind, polygon
// class) the function that solves it, what it guarantees, what it costs and where it stops.
// Dispatch (solvers/dispatch.hpp) reads this table and nothing else to choose a solver; the docs
// (docs/reference/solvers.md) quote it, generated from it, and one test walks every row
// (tests/solvers/test_solver_table.py). In the spirit of CGAL's Visibility_2: one concept (a row's
// `run`: a route in the frame, or std::nullopt when the row does not take this start), one
// header per algorithm, and tags saying what each supports.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "../core/polygon.hpp"
#include "../core/polygon_with_holes.hpp"
#include "../core/route.hpp"
#include "../core/visibility.hpp"
#include "../decompose/slabs.hpp"
#include "../heuristic/joined_route.hpp"
#include "../heuristic/simplified_route.hpp"
#include "../optimal/axis_start_anywhere.hpp"
#include "../optimal/axis_start_on_end_wall.hpp"
#include "../optimal/axis_without_start.hpp"
#include "../optimal/rect_start_anywhere.hpp"
#include "../optimal/rect_start_in_end_box.hpp"
#include "../optimal/rect_without_start.hpp"
#include "../optimal/simple_polygon_search.hpp"
#include "../options.hpp"
#include "../paper/path_polygon.hpp"
#include "../paper/x_monotone.hpp"

namespace orthowatch {

// The start a row takes. none: the float variant. end_box ("rect"): a start that sees all of P
// on one side of it, U_L or U_R (Theorem 3). end_wall ("axis"): a start on the leftmost or the
// rightmost wall (Theorem 4). anywhere: any point of P, on the boundary or inside. any: none, or
// any point on the boundary of P. any_point: none, or any point of P.
enum class start_kind { none, end_box, end_wall, anywhere, any, any_point };

// The visibility models a row takes.
enum class models { rect, axis, both };

// The polygons a row takes, in the frame it is solved in.
// any: every orthogonal polygon, with holes or without (docs/definitions.md).
enum class polygon_class { x_monotone, path_polygon, x_monotone_or_path_polygon, any };

// proven_optimal: the fewest bends, then the least length, over every covering route (docs/
// theory/). covering: a route that covers P, best effort, with no claim on its bends.
enum class guarantee { proven_optimal, covering };

inline const char* start_kind_name(start_kind k) {
  switch (k) {
    case start_kind::none: return "none";
    case start_kind::end_box: return "end box";
    case start_kind::end_wall: return "end wall";
    case start_kind::anywhere: return "anywhere";
    case start_kind::any: return "any";
    case start_kind::any_point: break;
  }
  return "any point";
}

inline const char* models_name(models m) {
  return m == models::both ? "rect, axis" : m == models::rect ? "rect" : "axis";
}

inline bool takes_model(models m, visibility v) {
  return m == models::both || (m == models::rect) == (v == visibility::rect);
}

inline const char* polygon_class_name(polygon_class c) {
  switch (c) {
    case polygon_class::x_monotone: return "x-monotone";
    case polygon_class::path_polygon: return "path polygon";
    case polygon_class::x_monotone_or_path_polygon: return "x-monotone or path polygon";
    case polygon_class::any: break;
  }
  return "any, holes allowed";
}

inline const char* guarantee_name(guarantee g) {
  return g == guarantee::proven_optimal ? "proven optimal" : "covering, best effort";
}

// What a row is given: P in the frame it is solved in, the start there, and the model. The
// slabs and the start check are computed once, on first use, so that several rows share them;
// a polygon that is not x-monotone makes x_monotone_slabs() throw not_monotone_error, and so
// does a polygon with holes (never x-monotone, never a path polygon) asking for its ring.
class frame_input {
 public:
  frame_input(orthowatch::polygon p, std::optional<point> start, visibility model)
      : polygon_(std::move(p)), start_(start), model_(model) {}

  // P, holes included (the rows for any polygon).
  const orthowatch::polygon& polygon() const { return polygon_; }
  // P's one ring (the rows for x-monotone polygons and path polygons).
  const ring& outer_ring() const {
    if (polygon_.has_holes())
      throw not_monotone_error(invalid_polygon_error::no_vertex,
                               "polygon has holes, so it is neither x-monotone nor a path polygon");
    return polygon_.outer();
  }
  const std::optional<point>& start() const { return start_; }
  visibility model() const { return model_; }

  const slabs& x_monotone_slabs() const {
    if (!slabs_) slabs_ = decompose_x_monotone(outer_ring());
    return *slabs_;
  }
  // A covering route already found (by dispatch), for a search to start from; or null.
  const route* incumbent() const { return incumbent_; }
  void set_incumbent(const route* found) { incumbent_ = found; }
  // The start, checked to lie in P (invalid_start_error otherwise).
  point checked_start() const {
    if (!start_checked_) check_in_polygon(polygon_, *start_);
    start_checked_ = true;
    return *start_;
  }

 private:
  orthowatch::polygon polygon_;  // a copy of a view is a view
  std::optional<point> start_;
  visibility model_;
  mutable std::optional<slabs> slabs_;
  mutable bool start_checked_ = false;
  const route* incumbent_ = nullptr;
};

// One row. `run` returns the route in the frame, or std::nullopt when the start is not of the
// row's kind (end_box, end_wall); `max_steps` is the caller's step limit or the row's default.
struct solver_case {
  algorithm method;
  models model;
  start_kind start;
  polygon_class shape;
  const char* function;  // the engine, as namespace::name
  guarantee promise;
  const char* cost;
  std::size_t default_max_steps;  // 0: not step-limited
  std::size_t auto_max_steps;     // the limit under algorithm "auto"; 0: default_max_steps
  std::size_t max_vertices;       // 0: no limit on the polygon's size
  const char* basis;              // the result it rests on
  const char* doc;                // where that is written down
  std::optional<route> (*run)(const frame_input&, std::size_t max_steps);
};

namespace detail {

inline std::optional<route> run_rect_without_start(const frame_input& in, std::size_t) {
  return optimal::rect_without_start(in.x_monotone_slabs());
}
inline std::optional<route> run_rect_start_in_end_box(const frame_input& in, std::size_t) {
  const slabs& s = in.x_monotone_slabs();
  return optimal::rect_start_in_end_box(s, in.checked_start());
}
inline std::optional<route> run_rect_start_anywhere(const frame_input& in, std::size_t limit) {
  const slabs& s = in.x_monotone_slabs();
  return optimal::rect_start_anywhere(s, in.checked_start(), limit);
}
inline std::optional<route> run_axis_without_start(const frame_input& in, std::size_t limit) {
  return optimal::axis_without_start(in.x_monotone_slabs(), limit);
}
inline std::optional<route> run_axis_start_on_end_wall(const frame_input& in, std::size_t) {
  const slabs& s = in.x_monotone_slabs();
  return optimal::axis_start_on_end_wall(s, in.checked_start());
}
inline std::optional<route> run_axis_start_anywhere(const frame_input& in, std::size_t limit) {
  const slabs& s = in.x_monotone_slabs();
  return optimal::axis_start_anywhere(s, in.checked_start(), limit);
}
// The paper's x-monotone method validates, decomposes and scans in one pass of its own.
inline std::optional<route> run_paper_x_monotone(const frame_input& in, std::size_t) {
  return paper::x_monotone_route(in.outer_ring(), in.model(), in.start());
}
inline std::optional<route> run_paper_path_polygon(const frame_input& in, std::size_t) {
  return paper::path_polygon_route(in.outer_ring(), in.model(), in.start());
}
// The heuristic refines the paper's route on the caller's polygon (dispatch does that, after
// the paper's frames are chosen), so its rows have no frame solver of their own.
inline std::optional<route> run_refinement(const frame_input&, std::size_t) { return std::nullopt; }
// Defined below the table: its pieces are solved by the table's own rows.
inline std::optional<route> run_joined(const frame_input& in, std::size_t);
// Defined below the table: the joined route is its incumbent.
inline std::optional<route> run_simple_polygon_search(const frame_input& in, std::size_t limit);

}  // namespace detail

inline constexpr std::size_t solver_count = 11;

// The table, in dispatch order: within one algorithm and model the first row that takes the
// start and returns a route wins.
inline const std::array<solver_case, solver_count>& solver_table() {
  using a = algorithm;
  using v = models;
  using k = start_kind;
  using c = polygon_class;
  static const std::array<solver_case, solver_count> rows{{
      {a::optimal, v::rect, k::none, c::x_monotone, "optimal::rect_without_start",
       guarantee::proven_optimal, "O(n)", 0, 0, 0, "Theorems 1 and 2",
       "docs/theory/chain-programme-linear.md", &detail::run_rect_without_start},
      {a::optimal, v::rect, k::end_box, c::x_monotone, "optimal::rect_start_in_end_box",
       guarantee::proven_optimal, "O(n)", 0, 0, 0, "Theorem 3", "docs/theory/rect-start-in-box.md",
       &detail::run_rect_start_in_end_box},
      {a::optimal, v::rect, k::anywhere, c::x_monotone, "optimal::rect_start_anywhere",
       guarantee::proven_optimal, "A* over every route; finite, no polynomial bound proved",
       optimal::rect_start_anywhere_max_steps, 0, 0, "Theorem 9",
       "docs/theory/rect-start-anywhere.md", &detail::run_rect_start_anywhere},
      {a::optimal, v::axis, k::none, c::x_monotone, "optimal::axis_without_start",
       guarantee::proven_optimal, "exact staircase programme, polynomial",
       optimal::axis_without_start_max_steps, 0, 0, "Theorem 7",
       "docs/theory/axis-float-programme.md", &detail::run_axis_without_start},
      {a::optimal, v::axis, k::end_wall, c::x_monotone, "optimal::axis_start_on_end_wall",
       guarantee::proven_optimal, "O(n)", 0, 0, 0, "Theorem 4", "docs/theory/axis-start-on-wall.md",
       &detail::run_axis_start_on_end_wall},
      {a::optimal, v::axis, k::anywhere, c::x_monotone, "optimal::axis_start_anywhere",
       guarantee::proven_optimal, "A* over every route, polynomial",
       optimal::axis_start_anywhere_max_steps, 0, 0, "Theorem 8",
       "docs/theory/axis-start-anywhere.md", &detail::run_axis_start_anywhere},
      {a::optimal, v::both, k::any_point, c::any, "optimal::simple_polygon_search",
       guarantee::proven_optimal,
       "exhaustive search over the grid's routes, pruned by bounds; exponential in the bends",
       optimal::simple_polygon_search_max_steps, optimal::simple_polygon_search_auto_max_steps, 0,
       "Theorem 11",
       "docs/theory/simple-polygon-search.md", &detail::run_simple_polygon_search},
      {a::paper, v::both, k::any, c::x_monotone, "paper::x_monotone_route", guarantee::covering,
       "O(n)", 0, 0, 0, "the seed paper, corrected", "docs/theory/paper-method.md",
       &detail::run_paper_x_monotone},
      {a::paper, v::both, k::any, c::path_polygon, "paper::path_polygon_route",
       guarantee::covering, "O(n log n)", 0, 0, 0, "the seed paper's section IV, corrected",
       "docs/theory/paper-method.md", &detail::run_paper_path_polygon},
      {a::heuristic, v::both, k::any, c::x_monotone_or_path_polygon,
       "heuristic::simplified_route", guarantee::covering,
       "O((n + k) log(n + k)) per move tried", 0, 0,
       heuristic::max_vertices,
       "the paper's route, simplified while it covers", "docs/theory/heuristic.md",
       &detail::run_refinement},
      {a::heuristic, v::both, k::any_point, c::any, "heuristic::joined_route",
       guarantee::covering,
       "O(n log n) and the pieces' rows; then O((n + k) log(n + k)) per move tried, n <= 400",
       0, 0, 0, "path pieces of the dual tree, solved by the rows above and joined",
       "docs/theory/joined-route.md", &detail::run_joined},
  }};
  return rows;
}

// Does a row of kind `kind` take this start (before its own test, for end_box and end_wall)?
inline bool takes_start(start_kind kind, bool has_start) {
  if (kind == start_kind::any || kind == start_kind::any_point) return true;
  return (kind == start_kind::none) != has_start;
}

// The row of `method` and `model` for start kind `kind`.
inline const solver_case& solver_row(algorithm method, visibility model, start_kind kind) {
  for (const solver_case& row : solver_table())
    if (row.method == method && takes_model(row.model, model) && row.start == kind) return row;
  throw std::logic_error("orthowatch: the solver table has no such row");
}

namespace detail {

// A piece of the joined route, solved by the first float-variant row of "optimal" that solves
// it, in the x frame or else the y frame, or else by the paper's rows; nothing when none does.
inline std::optional<route> solve_piece_by_rows(const double* xy, std::size_t n,
                                                visibility model) {
  std::vector<double> swapped(xy, xy + 2 * n);
  for (std::size_t i = 0; i < n; ++i) std::swap(swapped[2 * i], swapped[2 * i + 1]);
  for (algorithm method : {algorithm::optimal, algorithm::paper}) {
    for (bool y_frame : {false, true}) {
      const ring r = ring::from_xy(y_frame ? swapped.data() : xy, n);
      const frame_input in(r, std::nullopt, model);
      for (const solver_case& row : solver_table()) {
        if (row.method != method || !takes_model(row.model, model) ||
            (row.start != start_kind::none && row.start != start_kind::any))
          continue;
        try {
          std::optional<route> found = row.run(in, row.default_max_steps);
          if (!found) continue;
          if (y_frame)
            for (point& p : found->points) std::swap(p.x, p.y);
          return found;
        } catch (const error&) {
          // not of this row's class, or over its step limit: the next row
        }
      }
    }
  }
  return std::nullopt;
}

inline std::optional<route> run_joined(const frame_input& in, std::size_t) {
  const visibility model = in.model();
  const heuristic::piece_solver pieces = [model](const double* xy, std::size_t n) {
    return solve_piece_by_rows(xy, n, model);
  };
  return heuristic::joined_route(in.polygon(), model, in.start(), pieces);
}

inline std::optional<route> run_simple_polygon_search(const frame_input& in, std::size_t limit) {
  const optimal::incumbent_route joined = [&in]() -> std::optional<route> {
    if (in.incumbent()) return *in.incumbent();
    return run_joined(in, 0);
  };
  return optimal::simple_polygon_search(in.polygon(), in.model(), in.start(), limit, joined);
}

}  // namespace detail

}  // namespace orthowatch
