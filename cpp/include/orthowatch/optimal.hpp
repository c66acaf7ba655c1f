// SPDX-License-Identifier: MIT
// orthowatch — algorithm="optimal" for visibility "rect" without a start point: a route with the
// fewest bends and, among those, the least length, over all routes (docs/optimal.md, Theorem 1
// and Corollary 1).
//
// Corollary 1 reduces the problem to a staircase between two fixed windows. Let A be the largest
// x such that the columns left of it nest (each inside the next), B the smallest x such that the
// columns right of it nest towards the right end, I_first and I_last the leftmost and rightmost
// columns' intervals. If A >= B, a vertical segment at x = B from I_first to I_last (a point when
// they overlap) is optimal. Otherwise an optimal route is an x-monotone staircase from
// {A} x I_first to {B} x I_last with the fewest bends, then the least vertical travel (its
// horizontal length is B - A whatever it does).
//
// The staircase is a height z_c per column of a chain: a virtual column holding I_first, the
// columns between A and B, a virtual column holding I_last. Changing height between two real
// columns costs two bends (H V H), between a virtual and a real column one (the route starts or
// ends with a vertical segment), and |z_c - z_{c+1}| of length. A left-to-right dynamic
// programme over the polygon's y-values (optimal heights are among them: the interval ends)
// keeps, per height, the best (bends, exact length); a height change comes from the cheapest
// height of the previous column's lowest bend count, found for all heights by one upward and one
// downward sweep. Time O(k h) and memory O(k h) bytes of back pointers for k columns and h
// distinct y-values, so the mode is limited to optimal_vertex_limit vertices.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "detail/exact_sum.hpp"
#include "route.hpp"
#include "slabs.hpp"

namespace orthowatch {

// Larger polygons get invalid_argument_error: the programme is quadratic.
inline constexpr std::size_t optimal_vertex_limit = 10000;

namespace detail {

// A, as the index of the slab boundary: the columns 0..m nest, column m + 1 does not contain
// column m (or there is none).
inline std::size_t left_funnel_end(const slabs& s) {
  std::size_t m = 0;
  while (m + 1 < s.size() && s.lo[m + 1] <= s.lo[m] && s.hi[m] <= s.hi[m + 1]) ++m;
  return m + 1;
}

// B, as the index of the slab boundary.
inline std::size_t right_funnel_end(const slabs& s) {
  std::size_t r = s.size() - 1;
  while (r > 0 && s.lo[r - 1] <= s.lo[r] && s.hi[r] <= s.hi[r - 1]) --r;
  return r;
}

// The A >= B case: one vertical segment (or a point) at x = B joining the two end intervals.
inline route vertical_between_ends(const slabs& s, double x) {
  const double lo0 = s.lo.front(), hi0 = s.hi.front();
  const double lo1 = s.lo.back(), hi1 = s.hi.back();
  if (hi0 < lo1) return route{{point{x, hi0}, point{x, lo1}}};
  if (hi1 < lo0) return route{{point{x, lo0}, point{x, hi1}}};
  return route{{point{x, lo0 > lo1 ? lo0 : lo1}}};
}

struct chain_cost {
  int bends = std::numeric_limits<int>::max();  // max: unreachable
  exact_sum length;
  bool reachable() const { return bends != std::numeric_limits<int>::max(); }
};

// (bends, length) lexicographic order, lengths compared exactly.
inline bool cheaper(const chain_cost& a, const chain_cost& b) {
  if (a.bends != b.bends) return a.bends < b.bends;
  return compare(a.length, b.length) < 0;
}

// The staircase programme between the windows (see the file comment). Columns of the chain:
// 0 = {I_first}, 1..k = slabs first..first+k-1, k + 1 = {I_last}.
class window_staircase {
 public:
  window_staircase(const slabs& s, std::size_t first, std::size_t count)
      : s_(s), first_(first), count_(count) {
    for (std::size_t t = 0; t < s.size(); ++t) {
      heights_.push_back(s.lo[t]);
      heights_.push_back(s.hi[t]);
    }
    std::sort(heights_.begin(), heights_.end());
    heights_.erase(std::unique(heights_.begin(), heights_.end()), heights_.end());
  }

  route solve() {
    const std::size_t h = heights_.size(), columns = count_ + 2;
    from_.assign(columns * h, keep);
    std::vector<chain_cost> cost(h), next(h);
    for (std::size_t j = 0; j < h; ++j)
      if (allowed(0, j)) cost[j].bends = 0;
    for (std::size_t c = 1; c < columns; ++c) {
      const int step_bends = (c == 1 || c + 1 == columns) ? 1 : 2;
      step(c, step_bends, cost, next);
      cost.swap(next);
    }
    std::size_t end = h;
    for (std::size_t j = 0; j < h; ++j)
      if (cost[j].reachable() && (end == h || cheaper(cost[j], cost[end]))) end = j;
    return trace(end);
  }

 private:
  static constexpr std::uint32_t keep = std::numeric_limits<std::uint32_t>::max();

  double lo(std::size_t c) const {
    if (c == 0) return s_.lo.front();
    if (c == count_ + 1) return s_.lo.back();
    return s_.lo[first_ + c - 1];
  }
  double hi(std::size_t c) const {
    if (c == 0) return s_.hi.front();
    if (c == count_ + 1) return s_.hi.back();
    return s_.hi[first_ + c - 1];
  }
  bool allowed(std::size_t c, std::size_t j) const {
    return lo(c) <= heights_[j] && heights_[j] <= hi(c);
  }

  // Column c from column c - 1: keep the height, or change it (step_bends more) coming from the
  // cheapest height of the previous column's lowest bend count.
  void step(std::size_t c, int step_bends, const std::vector<chain_cost>& prev,
            std::vector<chain_cost>& cur) {
    const std::size_t h = heights_.size();
    int lowest = std::numeric_limits<int>::max();
    for (const chain_cost& p : prev) lowest = p.bends < lowest ? p.bends : lowest;
    // Column c - 1 always has a reachable height: every column can be entered by a change.
    const std::vector<std::uint32_t> up = best_sources(prev, lowest, true);
    const std::vector<std::uint32_t> down = best_sources(prev, lowest, false);
    for (std::size_t j = 0; j < h; ++j) {
      cur[j] = chain_cost{};
      std::uint32_t& from = from_[c * h + j];
      from = keep;
      if (!allowed(c, j)) continue;
      if (prev[j].reachable()) cur[j] = prev[j];  // keep the height (allowed in both columns)
      const std::uint32_t src = closer_source(prev, up[j], down[j], j);
      if (src == keep) continue;
      chain_cost moved{lowest + step_bends, prev[src].length};
      moved.length.add_distance(heights_[src], heights_[j]);
      if (cheaper(moved, cur[j])) {
        cur[j] = moved;
        from = src;
      }
    }
  }

  // For every height j, the source height at the lowest bend count on one side of j (below when
  // `upward`, above otherwise) minimising length + distance to j, by one sweep.
  std::vector<std::uint32_t> best_sources(const std::vector<chain_cost>& prev, int lowest,
                                          bool upward) const {
    const std::size_t h = heights_.size();
    std::vector<std::uint32_t> best(h, keep);
    std::uint32_t current = keep;
    for (std::size_t step = 0; step < h; ++step) {
      const std::size_t j = upward ? step : h - 1 - step;
      if (prev[j].bends == lowest && (current == keep || !via_is_cheaper(prev, current, j)))
        current = static_cast<std::uint32_t>(j);
      best[j] = current;
    }
    return best;
  }

  // Is going from `via` to j's height no longer than starting at j? (length(via) + |via - j|
  // <= length(j); comparing at j orders the candidates for every height beyond j as well.)
  bool via_is_cheaper(const std::vector<chain_cost>& prev, std::uint32_t via,
                      std::size_t j) const {
    exact_sum through = prev[via].length;
    through.add_distance(heights_[via], heights_[j]);
    return compare(through, prev[j].length) < 0;
  }

  std::uint32_t closer_source(const std::vector<chain_cost>& prev, std::uint32_t a,
                              std::uint32_t b, std::size_t j) const {
    if (a == keep) return b;
    if (b == keep) return a;
    exact_sum da = prev[a].length, db = prev[b].length;
    da.add_distance(heights_[a], heights_[j]);
    db.add_distance(heights_[b], heights_[j]);
    return compare(db, da) < 0 ? b : a;
  }

  route trace(std::size_t end) const {
    const std::size_t h = heights_.size(), columns = count_ + 2;
    std::vector<std::size_t> z(columns);
    z[columns - 1] = end;
    for (std::size_t c = columns - 1; c > 0; --c) {
      const std::uint32_t from = from_[c * h + z[c]];
      z[c - 1] = from == keep ? z[c] : from;
    }
    std::vector<point> pts{{s_.x[first_], heights_[z[0]]}};
    for (std::size_t c = 1; c + 1 < columns; ++c) {
      const double left = s_.x[first_ + c - 1], right = s_.x[first_ + c];
      if (z[c] != z[c - 1]) pts.push_back({left, heights_[z[c]]});
      pts.push_back({right, heights_[z[c]]});
    }
    if (z[columns - 1] != z[columns - 2])
      pts.push_back({s_.x[first_ + count_], heights_[z[columns - 1]]});
    return normalised_route(std::move(pts));
  }

  const slabs& s_;
  std::size_t first_, count_;
  std::vector<double> heights_;
  std::vector<std::uint32_t> from_;  // per (column, height): keep, or the height it came from
};

}  // namespace detail

// An optimal route (fewest bends, then least length) for a validated x-monotone polygon given by
// its slabs, under "rect", float variant.
inline route optimal_route_rect(const slabs& s) {
  const std::size_t a = detail::left_funnel_end(s), b = detail::right_funnel_end(s);
  if (a >= b) return detail::vertical_between_ends(s, s.x[b]);
  return detail::window_staircase(s, a, b - a).solve();
}

}  // namespace orthowatch
