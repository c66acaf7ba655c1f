// SPDX-License-Identifier: MIT
// orthowatch — algorithm="heuristic": the paper's route, then simplified greedily while an exact
// coverage test (covers.hpp) says it still covers. Best effort: it never returns a route that
// does not cover, and never one worse than the paper's, but it is not optimal
// (docs/theory/heuristic.md measures the gap to the exact optimum).
//
// Moves, each kept only when the new route covers P and has fewer bends, or as many and is
// exactly shorter:
// - drop an end point (the start is kept in the fixed variant);
// - replace the two middle points of four consecutive points a, b, c, d by one corner
//   (a.x, d.y) or (d.x, a.y), or by nothing when a and d are on one axis-parallel line;
// - pull an end point along its segment to the nearest polygon coordinate that still covers
//   (coverage only shrinks as the segment shrinks, so a binary search finds it);
// - replace the first two segments by one segment perpendicular to the third, placed on the
//   third's line (extended) at one of the nearest polygon coordinates, with the shortest extent
//   that covers (the same at the last end).
// Every test is O((n + k) log(n + k)) for n polygon and k route vertices, and a pass tries O(k)
// moves, so the mode is limited to polygons of at most max_vertices vertices.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "../coverage/covers.hpp"
#include "../core/errors.hpp"
#include "../core/interrupt.hpp"
#include "../core/polygon.hpp"
#include "../core/route.hpp"

namespace orthowatch {

namespace heuristic {
inline constexpr std::size_t max_vertices = 2000;
}  // namespace heuristic

namespace detail {

class route_simplifier {
 public:
  // `max_work` (0: none) caps one run(): once the coverage tests have looked at that many
  // polygon and route vertices in all, every further move is declined, so the run ends with
  // the best route found so far (still covering).
  route_simplifier(polygon p, visibility model, bool fixed_start, std::size_t max_work = 0)
      : polygon_(std::move(p)), model_(model), fixed_(fixed_start), max_work_(max_work) {
    for (std::size_t k = 0; k < polygon_.ring_count(); ++k) {
      const ring& r = polygon_.ring_at(k);
      for (std::size_t i = 0; i < r.size(); ++i) {
        xs_.push_back(r[i].x);
        ys_.push_back(r[i].y);
      }
    }
    for (auto* v : {&xs_, &ys_}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
  }

  // Routes from the start that may beat `current` after run(): to the far end of one of its
  // four axis-parallel rays inside P (a polygon coordinate) and back, then on as `current`
  // does (more bends, but more seen, so that run() may simplify them below `current`); and
  // the start's whole chord along either axis, with a U-turn at one end, when it covers (a
  // robot docked in a room often does best by first backing to the wall).
  std::vector<route> start_excursions(const route& current) const {
    std::vector<route> out;
    const point s = current.points.front();
    for (bool along_x : {true, false}) {
      std::optional<point> ends[2];
      for (bool up : {false, true}) {
        ends[up] = ray_end(s, along_x, up);
        if (!ends[up]) continue;
        std::vector<point> q{s, *ends[up]};
        q.insert(q.end(), current.points.begin(), current.points.end());
        out.push_back(normalised_route(std::move(q)));
      }
      for (bool first : {false, true}) {
        if (!ends[first] || !ends[!first]) continue;
        route chord = normalised_route({s, *ends[first], *ends[!first]});
        if (covering(chord)) out.push_back(std::move(chord));
      }
    }
    return out;
  }

  route run(route current) const {
    work_ = 0;
    for (bool changed = true; changed;) {
      // Every pass tries all four, in this order (one statement each: the operands of | would
      // be unsequenced, and the order would be the compiler's).
      const bool dropped = drop_ends(current);
      const bool cut = cut_corners(current);
      const bool pulled = pull_ends(current);
      const bool swapped = swap_ends(current);
      changed = dropped || cut || pulled || swapped;
    }
    return current;
  }

 private:
  // The farthest polygon coordinate from s along x (or y), upwards or downwards, with the
  // segment from s to it inside P.
  std::optional<point> ray_end(point s, bool along_x, bool up) const {
    const std::vector<double>& values = along_x ? xs_ : ys_;
    const double at = along_x ? s.x : s.y;
    std::vector<double> side;  // candidate ends, nearest first
    for (double v : values)
      if (up ? v > at : v < at) side.push_back(v);
    if (!up) std::reverse(side.begin(), side.end());
    auto towards = [&](double v) { return along_x ? point{v, s.y} : point{s.x, v}; };
    std::size_t lo = 0, hi = side.size();  // the largest k with [s, side[k - 1]] inside P
    while (lo < hi) {
      const std::size_t mid = (lo + hi + 1) / 2;
      if (inside({s, towards(side[mid - 1])}))
        lo = mid;
      else
        hi = mid - 1;
    }
    if (lo == 0) return std::nullopt;
    return towards(side[lo - 1]);
  }

  bool inside(std::vector<point> points) const {
    try {
      seen_region(polygon_, std::move(points), model_);
      return true;
    } catch (const invalid_route_error&) {
      return false;
    }
  }

  bool covering(const route& candidate) const {
    if (max_work_ != 0 && work_ > max_work_) return false;
    work_ += polygon_.vertex_count() + candidate.points.size();
    poll_interrupt(interrupt_poll_work);  // a coverage test is long enough to ask every time
    try {
      return covers(polygon_, candidate.points, model_);
    } catch (const invalid_route_error&) {
      return false;  // the candidate leaves P
    }
  }

  // Takes `candidate` if it covers and beats `current`.
  bool take_if_better(route& current, std::vector<point> candidate_points) const {
    route candidate = normalised_route(std::move(candidate_points));
    if (!better(candidate, current) || !covering(candidate)) return false;
    current = std::move(candidate);
    return true;
  }

  bool drop_ends(route& current) const {
    bool any = false;
    for (bool again = true; again && current.points.size() >= 2;) {
      again = false;
      const auto& p = current.points;
      if (!fixed_ && take_if_better(current, {p.begin() + 1, p.end()})) again = true;
      if (current.points.size() >= 2 &&
          take_if_better(current, {current.points.begin(), current.points.end() - 1}))
        again = true;
      any |= again;
    }
    return any;
  }

  bool cut_corners(route& current) const {
    bool any = false;
    for (std::size_t i = 0; i + 3 < current.points.size(); ++i) {
      const auto& p = current.points;
      const point a = p[i], d = p[i + 3];
      std::vector<std::optional<point>> corners;
      if (a.x == d.x || a.y == d.y) corners.push_back(std::nullopt);  // straight from a to d
      corners.push_back(point{a.x, d.y});
      corners.push_back(point{d.x, a.y});
      for (const auto& corner : corners) {
        std::vector<point> q(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        if (corner) q.push_back(*corner);
        q.insert(q.end(), p.begin() + static_cast<std::ptrdiff_t>(i) + 3, p.end());
        if (take_if_better(current, std::move(q))) {
          any = true;
          break;
        }
      }
    }
    return any;
  }

  // Moves the end point at `index` (0 or last) towards its neighbour.
  bool pull_end(route& current, bool front) const {
    const auto& p = current.points;
    if (p.size() < 2) return false;
    const point end = front ? p.front() : p.back();
    const point next = front ? p[1] : p[p.size() - 2];
    const bool along_x = end.y == next.y;
    const std::vector<double>& values = along_x ? xs_ : ys_;
    const double from = along_x ? end.x : end.y, to = along_x ? next.x : next.y;
    // Candidate positions strictly between, ordered from the end towards the neighbour.
    std::vector<double> between;
    for (double v : values)
      if ((from < v && v < to) || (to < v && v < from)) between.push_back(v);
    if (from > to) std::reverse(between.begin(), between.end());
    auto moved = [&](double v) {
      std::vector<point> q = p;
      point& e = front ? q.front() : q.back();
      (along_x ? e.x : e.y) = v;
      return normalised_route(std::move(q));
    };
    // Largest k such that moving to between[k - 1] still covers (monotone in k).
    std::size_t lo = 0, hi = between.size();
    while (lo < hi) {
      const std::size_t mid = (lo + hi + 1) / 2;
      if (covering(moved(between[mid - 1])))
        lo = mid;
      else
        hi = mid - 1;
    }
    if (lo == 0) return false;
    route candidate = moved(between[lo - 1]);
    if (!better(candidate, current)) return false;
    current = std::move(candidate);
    return true;
  }

  // How many polygon coordinates next to the old corner a swapped end segment may sit at.
  static constexpr std::size_t swap_positions = 12;

  // The first two segments p0-p1, p1-p2 become one segment q-r perpendicular to p2-p3, with r
  // on the line of p2-p3: r = (t, p2.y) for a horizontal p2-p3 (t near p2.x), q = (t, y').
  bool swap_front(route& current) const {
    const auto& p = current.points;
    if (p.size() < 4) return false;
    const bool horizontal = p[2].y == p[3].y;
    if ((p[0].y == p[1].y) != horizontal || (p[1].y == p[2].y) == horizontal) return false;
    const std::vector<double>& along = horizontal ? xs_ : ys_;
    const std::vector<double>& across = horizontal ? ys_ : xs_;
    const double corner = horizontal ? p[2].x : p[2].y, level = horizontal ? p[2].y : p[2].x;
    const double far = horizontal ? p[3].x : p[3].y;
    std::vector<double> positions;
    for (double t : along)
      if (t != far) positions.push_back(t);
    std::sort(positions.begin(), positions.end(), [&](double a, double b) {
      return std::abs(a - corner) < std::abs(b - corner);
    });
    if (positions.size() > swap_positions) positions.resize(swap_positions);
    auto build = [&](double t, double extent) {
      std::vector<point> q;
      q.push_back(horizontal ? point{t, extent} : point{extent, t});
      q.push_back(horizontal ? point{t, level} : point{level, t});
      q.insert(q.end(), p.begin() + 3, p.end());
      return normalised_route(std::move(q));
    };
    std::optional<route> best;
    for (double t : positions) {
      for (bool upwards : {true, false}) {
        std::vector<double> extents;  // candidate ends, nearest to `level` first
        for (double v : across)
          if (upwards ? v > level : v < level) extents.push_back(v);
        if (!upwards) std::reverse(extents.begin(), extents.end());
        // covers-or-leaves-P is monotone in the extent: find its first true
        std::size_t lo = 0, hi = extents.size();
        while (lo < hi) {
          const std::size_t mid = (lo + hi) / 2;
          const route candidate = build(t, extents[mid]);
          if (covering_or_outside(candidate))
            hi = mid;
          else
            lo = mid + 1;
        }
        if (lo == extents.size()) continue;
        route candidate = build(t, extents[lo]);
        if (!covering(candidate)) continue;
        if (!best || better(candidate, *best)) best = std::move(candidate);
      }
    }
    if (!best || !better(*best, current)) return false;
    current = std::move(*best);
    return true;
  }

  bool swap_ends(route& current) const {
    bool any = false;
    if (!fixed_) any |= swap_front(current);
    std::reverse(current.points.begin(), current.points.end());
    any |= swap_front(current);
    std::reverse(current.points.begin(), current.points.end());
    return any;
  }

  bool covering_or_outside(const route& candidate) const {
    try {
      return covers(polygon_, candidate.points, model_);
    } catch (const invalid_route_error&) {
      return true;
    }
  }

  bool pull_ends(route& current) const {
    bool any = pull_end(current, false);
    if (!fixed_) any |= pull_end(current, true);
    return any;
  }

  polygon polygon_;  // a copy of a view is a view: cheap
  visibility model_;
  bool fixed_;
  std::vector<double> xs_, ys_;
  std::size_t max_work_;
  mutable std::size_t work_ = 0;
};

}  // namespace detail

namespace heuristic {

// Simplifies a covering route of `r` (it must cover; the start, if fixed, stays first).
inline route simplified_route(const ring& r, route paper, visibility model, bool fixed_start) {
  if (r.size() > max_vertices)
    throw invalid_argument_error("algorithm 'heuristic' is limited to " +
                                 std::to_string(max_vertices) +
                                 " vertices (each step runs an exact coverage test); this "
                                 "polygon has " + std::to_string(r.size()));
  return detail::route_simplifier(r, model, fixed_start).run(std::move(paper));
}

}  // namespace heuristic
}  // namespace orthowatch
