// SPDX-License-Identifier: MIT
// orthowatch — a covering route for every orthogonal polygon, with or without holes: solve
// path-shaped pieces, join their routes (docs/theory/joined-route.md).
//
// 1. Cut the dual tree of the vertical decomposition (with holes: a spanning tree of its dual
//    graph) into the fewest paths of cells (pieces, detail/path_pieces.hpp). Each piece is a
//    polygon inside P without holes whose dual graph is a path.
// 2. Solve every piece on its own with the piece solver the caller passes (the solver table's
//    rows for monotone polygons and path polygons). A piece that it cannot solve, or whose union
//    pinches at a corner, is cut in two, down to single cells, which a segment across the cell
//    covers under both models.
// 3. Join the piece routes in the order a depth-first walk of the dual tree meets the pieces,
//    each by an orthogonal path inside P (detail/connector.hpp) to the nearer end of the next
//    route; in the fixed variant the route starts with a path from the start.
// 4. Simplify the joined route greedily while the exact coverage test says it still covers
//    (heuristic/simplified_route.hpp), on polygons of at most simplify_max_vertices vertices
//    and for at most simplify_max_work vertices looked at by the coverage tests;
//    on polygons of at most 64, do 1 to 4 from every cell as the root, and keep the best;
//    in the fixed variant also try the best route after a first trip from the start to a wall
//    and back (route_simplifier::start_excursions).
// Coverage: a point that a piece route sees within the piece it also sees within P (the piece
// lies in P), and the pieces fill P; the connectors only add points. Best effort: no claim on the
// number of bends, which bounds/chord_packing.hpp bounds from below.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "../core/errors.hpp"
#include "../core/interrupt.hpp"
#include "../core/polygon.hpp"
#include "../core/route.hpp"
#include "../core/visibility.hpp"
#include "../decompose/vertical.hpp"
#include "detail/connector.hpp"
#include "detail/path_pieces.hpp"
#include "simplified_route.hpp"

namespace orthowatch {
namespace heuristic {

// Above this many vertices the joined route is returned without the simplification pass.
inline constexpr std::size_t simplify_max_vertices = 400;
// The simplification's work cap per run (route_simplifier): about half a second at 400
// vertices, where the joined route's own cost is a few milliseconds.
inline constexpr std::size_t simplify_max_work = 3000000;

// Solves one piece, given as n interleaved x, y doubles: a route covering it in its own right,
// or nothing when it cannot.
using piece_solver = std::function<std::optional<route>(const double* xy, std::size_t n)>;

}  // namespace heuristic

namespace detail {

class route_joiner {
 public:
  route_joiner(const polygon& p, const heuristic::piece_solver& solve_piece)
      : decomposition_(p), solve_piece_(solve_piece) {}

  std::size_t cells() const { return decomposition_.cells().size(); }

  // The joined route, starting at `start` when there is one (any point of P); the dual tree is
  // rooted at `root`, or by default at the start's cell (else cell 0).
  route run(const std::optional<point>& start, std::optional<std::size_t> root = {}) {
    std::optional<std::size_t> start_cell;
    if (start) {
      start_cell = locate({*start})[0];
      if (!start_cell)
        throw invalid_start_error("start point " + format_point(*start) +
                                  " is not in the polygon");
    }
    tree_ = root_dual_tree(decomposition_, root ? *root : start_cell.value_or(0));
    pieces_.clear();
    for (std::vector<std::size_t>& path : minimum_path_cover(decomposition_, tree_))
      solve(std::move(path));
    return join(start, start_cell);
  }

 private:
  struct solved_piece {
    std::vector<std::size_t> cells;
    route found;
  };

  // Solves a path of cells, cutting it in two while it cannot be solved whole.
  void solve(std::vector<std::size_t> path) {
    poll_interrupt(path.size());
    if (path.size() == 1) {
      pieces_.push_back({path, across(decomposition_.cells()[path[0]])});
      return;
    }
    if (std::optional<std::vector<point>> boundary = piece_ring(decomposition_, path)) {
      std::vector<double> xy;
      xy.reserve(2 * boundary->size());
      for (const point& p : *boundary) {
        xy.push_back(p.x);
        xy.push_back(p.y);
      }
      if (std::optional<route> found = solve_piece_(xy.data(), boundary->size())) {
        pieces_.push_back({std::move(path), std::move(*found)});
        return;
      }
    }
    const auto middle = path.begin() + static_cast<std::ptrdiff_t>(path.size() / 2);
    solve(std::vector<std::size_t>(path.begin(), middle));
    solve(std::vector<std::size_t>(middle, path.end()));
  }

  // A horizontal segment across a cell: every vertical chord of the cell meets it.
  static route across(const cell& k) {
    return route{{{k.x_left, k.y_bottom}, {k.x_right, k.y_bottom}}};
  }

  // For each point, a cell that contains it (closed), or nothing when it is outside P.
  std::vector<std::optional<std::size_t>> locate(const std::vector<point>& points) const {
    std::vector<vertical_decomposition::query> queries;
    for (const point& p : points)
      for (bool right : {true, false})
        for (bool up : {true, false}) queries.push_back({p.x, p.y, right, up});
    const auto found = decomposition_.locate(queries);
    std::vector<std::optional<std::size_t>> out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      for (std::size_t q = 4 * i; q < 4 * i + 4 && !out[i]; ++q) out[i] = found[q];
    return out;
  }

  // The pieces in the order a depth-first walk from the root cell meets them.
  std::vector<std::size_t> piece_order() const {
    std::vector<std::size_t> piece_of(decomposition_.cells().size());
    for (std::size_t p = 0; p < pieces_.size(); ++p)
      for (std::size_t c : pieces_[p].cells) piece_of[c] = p;
    std::vector<std::size_t> order;
    std::vector<bool> seen(pieces_.size(), false);
    for (std::size_t c : tree_.preorder) {
      if (seen[piece_of[c]]) continue;
      seen[piece_of[c]] = true;
      order.push_back(piece_of[c]);
    }
    return order;
  }

  route join(const std::optional<point>& start, const std::optional<std::size_t>& start_cell) {
    std::vector<point> ends;
    for (const solved_piece& p : pieces_) {
      ends.push_back(p.found.points.front());
      ends.push_back(p.found.points.back());
    }
    const std::vector<std::optional<std::size_t>> end_cells = locate(ends);
    const connector link(decomposition_, tree_);
    std::vector<point> out;
    std::size_t at_cell = 0;
    if (start) {
      out.push_back(*start);
      at_cell = *start_cell;
    }
    for (std::size_t p : piece_order()) {
      std::vector<point> next = pieces_[p].found.points;
      std::size_t first = *end_cells[2 * p], last = *end_cells[2 * p + 1];
      if (!out.empty()) {
        std::vector<point> forward = link.path(out.back(), at_cell, next.front(), first);
        std::vector<point> backward = link.path(out.back(), at_cell, next.back(), last);
        if (backward.size() < forward.size()) {
          std::reverse(next.begin(), next.end());
          std::swap(first, last);
          forward = std::move(backward);
        }
        out.insert(out.end(), forward.begin() + 1, forward.end() - 1);
      }
      out.insert(out.end(), next.begin(), next.end());
      at_cell = last;
    }
    return normalised_route(std::move(out));
  }

  vertical_decomposition decomposition_;
  const heuristic::piece_solver& solve_piece_;
  rooted_tree tree_;
  std::vector<solved_piece> pieces_;
};

}  // namespace detail

namespace heuristic {

// A route covering the valid polygon `p` (check_polygon first; a ring converts) under `model`,
// starting at `start` when given: any point of P, on the boundary or inside (invalid_start_error
// when it is outside P or not finite).
inline route joined_route(const polygon& p, visibility model, const std::optional<point>& start,
                          const piece_solver& solve_piece) {
  if (start && (!std::isfinite(start->x) || !std::isfinite(start->y)))
    throw invalid_start_error("start point has a non-finite coordinate");
  detail::route_joiner joiner(p, solve_piece);
  route joined = joiner.run(start);
  const std::size_t n = p.vertex_count();
  if (n > simplify_max_vertices) return joined;
  const detail::route_simplifier simplifier(p, model, start.has_value(), simplify_max_work);
  route best = simplifier.run(std::move(joined));
  // Small polygons: every cell as the root of the dual tree, the best route kept.
  const std::size_t roots = n > 64 ? 0 : joiner.cells();
  for (std::size_t root = 0; root < roots; ++root) {
    route other = simplifier.run(joiner.run(start, root));
    if (detail::better(other, best)) best = std::move(other);
  }
  if (start && roots > 0) {
    for (route& excursion : simplifier.start_excursions(best)) {
      route other = simplifier.run(std::move(excursion));
      if (detail::better(other, best)) best = std::move(other);
    }
  }
  return best;
}

}  // namespace heuristic
}  // namespace orthowatch
