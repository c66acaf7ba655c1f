// SPDX-License-Identifier: MIT
// orthowatch — algorithm="paper" on path polygons (the paper's section IV), made to cover.
//
// A path polygon is a simple orthogonal polygon whose vertical decomposition has a path as dual
// graph (decomposition.hpp). Walk the dual path: a cell whose two neighbours lie on the same side
// is a *reflex rectangle*; between reflex rectangles the path runs in one x-direction (a *run*),
// and a run is an x-monotone sequence of slabs. The route is a chain of horizontal legs joined by
// vertical segments at shared x:
// - on each run, the paper's method (Algorithm 1 groups, Algorithm 3 aligns; mirrored for runs
//   going left): one leg per group;
// - across each reflex rectangle, out to its far side at the previous height clamped into the
//   rectangle, and back at that height clamped into the cut towards the next cell (the paper only
//   "connects the pieces with vertical segments", which leaves reflex rectangles unseen).
// Every cell's full x-range is traversed by a leg at a height inside the cell, so every vertical
// chord of P meets the route and it covers P under both models. Under "rect" the paper's cuts
// (Algorithm 2) trim the first run's start and the last run's end (their funnel argument only uses
// the run's own cells). docs/theory/paper-method.md, section 7, is the contract.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include "../decompose/vertical.hpp"
#include "x_monotone.hpp"

namespace orthowatch {
namespace detail {

struct leg {
  double x_from, x_to, y;  // horizontal, in the direction of travel
};

// The untrimmed chain of legs as a polyline (points 2i, 2i+1 = leg i) with positions on it.
class leg_polyline {
 public:
  explicit leg_polyline(const std::vector<leg>& legs) {
    pts_.reserve(2 * legs.size());
    for (const leg& l : legs) {
      pts_.push_back({l.x_from, l.y});
      pts_.push_back({l.x_to, l.y});
    }
  }
  using position = polyline_position;

  position first() const { return {0, pts_.front()}; }
  position last() const { return {pts_.size() - 2, pts_.back()}; }
  position on_leg(std::size_t i, double x) const { return {2 * i, {x, pts_[2 * i].y}}; }

  bool before(const position& u, const position& v) const {
    if (u.seg != v.seg) return u.seg < v.seg;
    const point a = pts_[u.seg], b = pts_[u.seg + 1];
    if (a == b) return false;
    if (a.y == b.y) return a.x < b.x ? u.at.x < v.at.x : u.at.x > v.at.x;
    return a.y < b.y ? u.at.y < v.at.y : u.at.y > v.at.y;
  }

  // The chain from u to v (u not after v): u, the vertices strictly between, v.
  std::vector<point> forward(const position& u, const position& v) const {
    return polyline_stretch(pts_, u, v);
  }

 private:
  std::vector<point> pts_;
};

// The legs of one run: cells `run` (in path order, all stepping in direction `dir`, +1 right).
// Returns the legs and the paper's cuts in the run's own frame mapped back to x.
struct run_legs {
  std::vector<leg> legs;
  std::vector<std::size_t> leg_of_cell;  // for each cell of the run, the leg traversing it
  double start_cut, end_cut;  // where Algorithm 2 would trim the run's start and end (rect)
};

inline run_legs legs_of_run(const vertical_decomposition& d, const std::vector<std::size_t>& run,
                            int dir) {
  // In the run's frame x' = dir * x the cells go left to right.
  std::vector<double> xl, xr, lo, hi;
  for (std::size_t c : run) {
    const cell& k = d.cells()[c];
    xl.push_back(dir > 0 ? k.x_left : -k.x_right);
    xr.push_back(dir > 0 ? k.x_right : -k.x_left);
    lo.push_back(k.y_bottom);
    hi.push_back(k.y_top);
  }
  paper_scan scan(run.size());
  for (std::size_t i = 0; i < run.size(); ++i) scan(xl[i], xr[i], lo[i], hi[i]);
  double a, b;
  const group_table groups = scan.finish(a, b);
  const std::vector<double> y = align_heights(groups);
  run_legs out;
  for (std::size_t g = 0; g < groups.size(); ++g)
    out.legs.push_back({dir * groups[g].x_start, dir * groups[g].x_end, y[g]});
  // Groups are consecutive runs of cells, in order: one pass pairs each cell with its group.
  std::size_t g = 0;
  for (std::size_t i = 0; i < run.size(); ++i) {
    while (groups[g].x_end < xr[i]) ++g;
    out.leg_of_cell.push_back(g);
  }
  // Right cut of the last group: b' = max(b, X_k^start) (docs/theory/paper-errata.md, note 4).
  out.start_cut = dir * a;
  out.end_cut = dir * std::max(b, groups[groups.size() - 1].x_start);
  return out;
}

inline double clamp_into(double y, double lo, double hi) { return std::min(std::max(y, lo), hi); }

}  // namespace detail

namespace paper {

// The paper's route for a path polygon `r` that is not x-monotone. Throws not_path_polygon_error
// when the dual graph is not a path, invalid_start_error for a bad start.
inline route path_polygon_route(const ring& r, visibility vis,
                                const std::optional<point>& start = {}) {
  const vertical_decomposition d(r);
  const std::vector<std::size_t> order = dual_path(r, d);
  const auto& cells = d.cells();
  const std::size_t m = order.size();
  auto step = [&](std::size_t k) {  // direction from path cell k to k + 1
    return cells[order[k + 1]].x_left == cells[order[k]].x_right ? 1 : -1;
  };
  std::vector<detail::leg> legs;
  std::vector<std::size_t> leg_of_cell(cells.size());
  double start_cut = 0, end_cut = 0;
  bool first_run = true;
  for (std::size_t k = 0; k < m;) {
    const bool reflex = k > 0 && k + 1 < m && step(k - 1) != step(k);
    if (reflex) {
      // Out to the far side and back; both neighbours are on the near side.
      const cell& c = cells[order[k]];
      const cell& next = cells[order[k + 1]];
      const int dir = step(k - 1);
      const double near = dir > 0 ? c.x_left : c.x_right, far = dir > 0 ? c.x_right : c.x_left;
      const double out = detail::clamp_into(legs.back().y, c.y_bottom, c.y_top);
      const double back = detail::clamp_into(out, std::max(c.y_bottom, next.y_bottom),
                                             std::min(c.y_top, next.y_top));
      leg_of_cell[order[k]] = legs.size();
      legs.push_back({near, far, out});
      legs.push_back({far, near, back});
      ++k;
      continue;
    }
    std::size_t end = k;  // the run: non-reflex cells k..end
    while (end + 1 < m && !(end + 1 + 1 < m && step(end) != step(end + 1))) ++end;
    const int dir = k + 1 < m ? step(k) : step(k - 1);
    const std::vector<std::size_t> run(order.begin() + k, order.begin() + end + 1);
    detail::run_legs rl = detail::legs_of_run(d, run, dir);
    for (std::size_t i = 0; i < run.size(); ++i) leg_of_cell[run[i]] = legs.size() + rl.leg_of_cell[i];
    if (first_run) {
      start_cut = rl.start_cut;
      first_run = false;
    }
    end_cut = rl.end_cut;
    legs.insert(legs.end(), rl.legs.begin(), rl.legs.end());
    k = end + 1;
  }
  const detail::leg_polyline pi(legs);
  detail::trimmed_stretch t{pi.first(), pi.last()};
  if (vis == visibility::rect)  // the first leg is the first run's first group, the last likewise
    t = {pi.on_leg(0, start_cut), pi.on_leg(legs.size() - 1, end_cut)};
  if (!start) return detail::normalised_route(pi.forward(t.from, t.to));
  check_start(r, *start);
  // Fixed variant: drop vertically from s onto the leg that traverses s's cell, then as in the
  // monotone case (section 6 of the contract).
  const point s = *start;
  std::vector<vertical_decomposition::query> q;
  for (bool right : {true, false})
    for (bool up : {true, false}) q.push_back({s.x, s.y, right, up});
  const auto found = d.locate(q);
  std::size_t c = cells.size();
  for (const auto& f : found)
    if (f) {
      c = *f;
      break;
    }
  const std::size_t li = leg_of_cell[c];
  const auto p = pi.on_leg(li, s.x);
  const std::vector<point> head{s};
  if (!pi.before(t.from, p))
    return detail::normalised_route(detail::joined(head, pi.forward(p, t.to)));
  if (!pi.before(p, t.to))
    return detail::normalised_route(detail::joined(head, detail::reversed(pi.forward(t.from, p))));
  const std::vector<point> whole = pi.forward(t.from, t.to);
  const route via_a = detail::normalised_route(
      detail::joined(detail::joined(head, detail::reversed(pi.forward(t.from, p))), whole));
  const route via_b = detail::normalised_route(
      detail::joined(detail::joined(head, pi.forward(p, t.to)), detail::reversed(whole)));
  return detail::better(via_b, via_a) ? via_b : via_a;
}

}  // namespace paper
}  // namespace orthowatch
