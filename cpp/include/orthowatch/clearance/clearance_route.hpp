// SPDX-License-Identifier: MIT
// orthowatch — a route for a robot with a square footprint of half-width r: its centre stays in
// the erosion E of P (erosion.hpp), and it sees P, all of it, from there.
//
// The plan (docs/theory/clearance.md):
// 1. E, rounded inwards, split into pieces; the robot's piece is the one holding the start, or
//    else the largest. A robot that fits nowhere is a clearance_error.
// 2. A route covering that piece, by the solver table (any algorithm), in the piece.
// 3. It is checked exactly against P itself (coverage/unseen_region.hpp). Under "rect" it sees
//    everything within r of the piece (Lemma C2), so what it misses is where the robot's body
//    never reaches: gaps narrower than 2r, and other pieces. Then drives: where a cell of P and
//    a cell of the piece overlap, a straight drive across the overlap sees the whole of P's
//    cell there (its chords), under both models (Lemma C3); the route drives on, through the
//    piece, across the nearest such overlap that meets what is unseen, each at most once.
// 4. What is still unseen is reported as rectangles (or is a clearance_error, the default);
//    under "axis" it is then seen from no point of the piece at all.
// The route lies in the piece, so the robot's square stays in P, exactly; coverage is decided
// exactly on P. Nothing here claims optimality: the solver's guarantee was for the piece.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../core/errors.hpp"
#include "../core/polygon_with_holes.hpp"
#include "../core/route.hpp"
#include "../coverage/unseen_region.hpp"
#include "../decompose/vertical.hpp"
#include "../heuristic/detail/connector.hpp"
#include "../heuristic/detail/path_pieces.hpp"
#include "../region/cell_region.hpp"
#include "../solvers/dispatch.hpp"
#include "erosion.hpp"

namespace orthowatch {

// The outcome of clearance_route.
struct clearance_solution {
  solution planned;               // the route (centre of the robot) and the solver that ran
  region_piece reachable;         // where the centre may go: the robot's piece of E
  std::size_t pieces = 0;         // how many pieces E falls into
  std::size_t detours = 0;        // how many detours step 3 added
  std::vector<rectangle> unseen;  // parts of P the route does not see; empty iff it covers P
  // The unseen parts are seen from no point of the piece at all (proven under "axis" only).
  bool unseeable = false;
};

namespace detail {

inline std::optional<std::size_t> cell_holding(const vertical_decomposition& d, point q) {
  std::vector<vertical_decomposition::query> queries;
  for (bool right : {true, false})
    for (bool up : {true, false}) queries.push_back({q.x, q.y, right, up});
  for (const std::optional<std::size_t>& c : d.locate(queries))
    if (c) return c;
  return std::nullopt;
}

inline double shoelace_area(const std::vector<double>& xy) {
  double twice = 0;
  const std::size_t n = xy.size() / 2;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    twice += xy[2 * i] * xy[2 * j + 1] - xy[2 * j] * xy[2 * i + 1];
  }
  return std::abs(twice) / 2;
}

// The area of a piece, only to rank pieces (rounded; never used in a decision about coverage).
inline double piece_area(const region_piece& piece) {
  double a = shoelace_area(piece.outer);
  for (const std::vector<double>& h : piece.holes) a -= shoelace_area(h);
  return a;
}

inline polygon piece_polygon(const region_piece& piece) {
  polygon_view v({piece.outer.data(), piece.outer.size() / 2}, {});
  for (const std::vector<double>& h : piece.holes) v.holes.push_back({h.data(), h.size() / 2});
  return polygon::from_view(v);
}

inline bool piece_holds(const region_piece& piece, point q) {
  const polygon p = piece_polygon(piece);
  try {
    check_in_polygon(p, q);
    return true;
  } catch (const invalid_start_error&) {
    return false;
  }
}

// The pieces of E, the robot's one first.
inline std::size_t robot_piece(const std::vector<region_piece>& pieces,
                               const std::optional<point>& start, double r) {
  if (start) {
    for (std::size_t i = 0; i < pieces.size(); ++i)
      if (piece_holds(pieces[i], *start)) return i;
    throw invalid_start_error("start point " + format_point(*start) +
                              " is where a robot of half-width " + format_number(r) +
                              " does not fit (closer than that to a wall)");
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < pieces.size(); ++i)
    if (piece_area(pieces[i]) > piece_area(pieces[best])) best = i;
  return best;
}

// A part of P that a point of the robot's piece sees along chords: `seen` is c's x-range where
// the piece overlaps cell c of P, times c's whole vertical chord (in the frame of the
// decomposition); a horizontal drive across that x-range inside the piece, at a height of the
// overlap, sees all of it, under both models. In the transposed frame, x and y swap.
struct chord_target {
  rectangle seen;
  double drive_low, drive_high;  // heights of the piece's overlap with the cell
  bool transposed;
};

// Every chord_target of one frame: a pair of a cell of P and a cell of the piece that overlap
// in a rectangle (the piece lies in P, and cells of P are bounded above and below by edges, so
// overlaps of zero area do not occur).
inline void add_chord_targets(const vertical_decomposition& p_cells,
                              const vertical_decomposition& piece_cells, bool transposed,
                              std::vector<chord_target>& out) {
  std::vector<const cell*> by_left;
  for (const cell& e : piece_cells.cells()) by_left.push_back(&e);
  std::sort(by_left.begin(), by_left.end(),
            [](const cell* a, const cell* b) { return a->x_left < b->x_left; });
  for (const cell& c : p_cells.cells()) {
    poll_interrupt(by_left.size());
    for (const cell* e : by_left) {
      if (e->x_left >= c.x_right) break;
      const double x0 = std::max(c.x_left, e->x_left), x1 = std::min(c.x_right, e->x_right);
      const double y0 = std::max(c.y_bottom, e->y_bottom), y1 = std::min(c.y_top, e->y_top);
      if (x0 < x1 && y0 < y1) out.push_back({{x0, x1, c.y_bottom, c.y_top}, y0, y1, transposed});
    }
  }
}

// The boxes minus the closed box b: each box that meets b's interior splits into the parts of
// positive area left of, right of, below and above b.
inline std::vector<rectangle> without(const std::vector<rectangle>& boxes, const rectangle& b) {
  std::vector<rectangle> out;
  for (const rectangle& u : boxes) {
    const bool meets = std::max(u.x_min, b.x_min) < std::min(u.x_max, b.x_max) &&
                       std::max(u.y_min, b.y_min) < std::min(u.y_max, b.y_max);
    if (!meets) {
      out.push_back(u);
      continue;
    }
    if (u.x_min < b.x_min) out.push_back({u.x_min, b.x_min, u.y_min, u.y_max});
    if (b.x_max < u.x_max) out.push_back({b.x_max, u.x_max, u.y_min, u.y_max});
    const double x0 = std::max(u.x_min, b.x_min), x1 = std::min(u.x_max, b.x_max);
    if (u.y_min < b.y_min) out.push_back({x0, x1, u.y_min, b.y_min});
    if (b.y_max < u.y_max) out.push_back({x0, x1, b.y_max, u.y_max});
  }
  return out;
}

inline rectangle in_frame(const rectangle& r, bool transposed) {
  return transposed ? rectangle{r.y_min, r.y_max, r.x_min, r.x_max} : r;
}

inline bool overlap(const rectangle& a, const rectangle& b) {
  return std::max(a.x_min, b.x_min) < std::min(a.x_max, b.x_max) &&
         std::max(a.y_min, b.y_min) < std::min(a.y_max, b.y_max);
}

// Step 3: drives through the robot's piece across the chord targets that meet what P still
// has unseen. Each drive sees its target whole, so a target is driven at most once, and what
// is left unseen at the end is outside every target: under "axis", seen from no point of the
// piece at all.
class detour_planner {
 public:
  detour_planner(const polygon& p, const polygon& piece, visibility model)
      : p_(p), model_(model), piece_cells_(piece), tree_(root_dual_tree(piece_cells_, 0)) {
    std::vector<std::vector<double>> p_storage, piece_storage;
    add_chord_targets(vertical_decomposition(p), piece_cells_, false, targets_);
    add_chord_targets(vertical_decomposition(detail::transposed_polygon(p, p_storage)),
                      vertical_decomposition(detail::transposed_polygon(piece, piece_storage)),
                      true, targets_);
    driven_.assign(targets_.size(), false);
  }

  // The route extended by at most `limit` drives; `added` counts them. `unseen` is what the
  // final route leaves unseen.
  // While a target meets what is unseen, the route drives across the nearest; what a drive
  // sees is at least its target, so the estimate of what is unseen loses the target (exact
  // once more at the end).
  std::vector<point> extend(std::vector<point> route, std::size_t& added,
                            std::vector<rectangle>& unseen) {
    added = 0;
    unseen = unseen_region(p_, route, model_);
    std::vector<rectangle> estimate = unseen;
    while (!estimate.empty()) {
      const std::optional<std::size_t> t = nearest_useful_target(estimate, route.back());
      if (!t) break;
      driven_[*t] = true;
      drive_across(route, targets_[*t]);
      ++added;
      estimate = without(estimate, in_frame(targets_[*t].seen, targets_[*t].transposed));
    }
    if (added > 0) unseen = unseen_region(p_, route, model_);
    return route;
  }

  // Whether every unseen rectangle lies outside all the targets (so no point of the piece sees
  // it along a chord).
  bool outside_every_target(const std::vector<rectangle>& unseen) const {
    for (const chord_target& t : targets_)
      for (const rectangle& u : unseen)
        if (overlap(in_frame(t.seen, t.transposed), u)) return false;
    return true;
  }

 private:
  std::optional<std::size_t> nearest_useful_target(const std::vector<rectangle>& unseen,
                                                   point from) const {
    std::optional<std::size_t> best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < targets_.size(); ++i) {
      if (driven_[i]) continue;
      const rectangle seen = in_frame(targets_[i].seen, targets_[i].transposed);
      const bool useful = std::any_of(unseen.begin(), unseen.end(),
                                      [&](const rectangle& u) { return overlap(seen, u); });
      if (!useful) continue;
      const point a = drive_end(targets_[i], from, true);
      const double d = std::abs(a.x - from.x) + std::abs(a.y - from.y);
      if (d < best_distance) {
        best_distance = d;
        best = i;
      }
    }
    return best;
  }

  // An end of the target's drive (its near end from `from`, or the far one), in P's frame.
  static point drive_end(const chord_target& t, point from, bool near) {
    const point f = t.transposed ? point{from.y, from.x} : from;
    const double height = std::clamp(f.y, t.drive_low, t.drive_high);
    const bool left_is_near = std::abs(f.x - t.seen.x_min) <= std::abs(f.x - t.seen.x_max);
    const double x = (left_is_near == near) ? t.seen.x_min : t.seen.x_max;
    return t.transposed ? point{height, x} : point{x, height};
  }

  void drive_across(std::vector<point>& route, const chord_target& t) const {
    const point near = drive_end(t, route.back(), true), far = drive_end(t, route.back(), false);
    append_path(route, near);
    append_path(route, far);
  }

  void append_path(std::vector<point>& route, point goal) const {
    const std::size_t from_cell = *cell_holding(piece_cells_, route.back());
    const std::size_t to_cell = *cell_holding(piece_cells_, goal);
    const connector link(piece_cells_, tree_);
    std::vector<point> path = link.path(route.back(), from_cell, goal, to_cell);
    route.insert(route.end(), path.begin() + 1, path.end());
    route = normalised_route(std::move(route)).points;
  }

  const polygon& p_;
  visibility model_;
  vertical_decomposition piece_cells_;
  rooted_tree tree_;
  std::vector<chord_target> targets_;
  std::vector<bool> driven_;
};

inline double rectangles_area(const std::vector<rectangle>& boxes) {
  double a = 0;
  for (const rectangle& b : boxes) a += (b.x_max - b.x_min) * (b.y_max - b.y_min);
  return a;
}

inline std::string approximately(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

inline clearance_error unseen_error(const clearance_solution& s, double r) {
  const rectangle& u = s.unseen.front();
  const point w{u.x_min + (u.x_max - u.x_min) / 2, u.y_min + (u.y_max - u.y_min) / 2};
  std::string message = "with clearance " + format_number(r) + " part of the polygon ";
  message += s.unseeable ? "is seen from nowhere the robot can go" : "stays unseen from the route";
  message += " (area about " + approximately(rectangles_area(s.unseen)) + ", e.g. around " +
             format_point(w) + ")";
  if (s.pieces > 1)
    message += "; the robot's free space falls into " + std::to_string(s.pieces) +
               " pieces (a door narrower than 2r?) and it can reach one";
  const auto why = s.unseeable ? clearance_error::reason::unseeable
                               : clearance_error::reason::part_unseen;
  return clearance_error(why, message, s.pieces, true, w.x, w.y);
}

}  // namespace detail

// A route for the centre of a robot whose square footprint [-r, r]^2 must stay inside the valid
// polygon `p`, seeing P under options.model (header comment). r > 0. With report_unseen false a
// route that leaves part of P unseen is a clearance_error; with it true the route comes back
// with the unseen part. Throws invalid_start_error when options.start is not where the robot
// fits, and whatever the solver throws for the piece.
inline clearance_solution clearance_route(const polygon& p, double r, bool report_unseen,
                                          const solve_options& options) {
  if (!(r > 0) || !std::isfinite(r))
    throw invalid_argument_error("clearance must be finite and positive");
  if (options.start) check_in_polygon(p, *options.start);
  cell_region free_space = eroded_region(p, r);
  separate_corner_contacts(free_space);
  std::vector<region_piece> pieces = region_pieces(free_space);
  if (pieces.empty())
    throw clearance_error(clearance_error::reason::does_not_fit,
                          "a robot of half-width " + detail::format_number(r) +
                              " fits nowhere in the polygon");
  clearance_solution out;
  out.pieces = pieces.size();
  out.reachable = std::move(pieces[detail::robot_piece(pieces, options.start, r)]);
  const polygon piece = detail::piece_polygon(out.reachable);
  polygon_view view({out.reachable.outer.data(), out.reachable.outer.size() / 2}, {});
  for (const std::vector<double>& h : out.reachable.holes) view.holes.push_back({h.data(), h.size() / 2});
  out.planned = dispatch(view, options);
  if (covers(p, out.planned.found.points, options.model)) return out;
  detail::detour_planner detours(p, piece, options.model);
  out.planned.found.points =
      detours.extend(std::move(out.planned.found.points), out.detours, out.unseen);
  out.unseeable = options.model == visibility::axis && detours.outside_every_target(out.unseen);
  if (!out.unseen.empty() && !report_unseen) throw detail::unseen_error(out, r);
  return out;
}

}  // namespace orthowatch
