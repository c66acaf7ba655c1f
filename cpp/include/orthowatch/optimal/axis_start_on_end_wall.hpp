// SPDX-License-Identifier: MIT
// orthowatch — algorithm="optimal" for visibility "axis" from a start on an end wall
// (docs/theory/wall-start-staircase.md, Lemma 7 and Theorem 4).
//
// From a start s on the leftmost wall an optimal route is a staircase going right (Lemma 7) to
// some end b: the right wall x_max, or a slab boundary x_c right of which the slabs nest. For
// b = x_c the route must visit every height y of R = I_c = [r0, r1] at some x in [X'(y), b],
// where the horizontal chord at y from b reaches back to X'(y). Theorem 4: the best such
// staircase is a *chain route* (the free staircase of Theorem 2, from the point {s.y} at x_min)
// with one of two tails:
//   (i)  it arrives at b at height z and sweeps R there: one vertical up to r1 or down to r0,
//        or, for z strictly inside R, a U-turn;
//   (ii) its last change of height passes all of R at x_j, j = j_R(c) the smallest j with
//        [x_j, b] x R in P, from a height w <= r0 up to r1 (or w >= r1 down to r0), and it runs
//        flat to b.
// Both are read off the chain programme's live entries: (i) at slab c - 1, (ii) at slab j - 1.
// j_R(c) does not grow with c, so one pass finds them all; each end costs O(1), the solve O(n).
// A start on the rightmost wall is the mirror image.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "../core/exact_sum.hpp"
#include "../core/route.hpp"
#include "../decompose/slabs.hpp"
#include "detail/chain_programme.hpp"
#include "detail/funnels.hpp"

namespace orthowatch {

namespace detail {

// One way to finish, priced: the chain route to chain column `columns` - 1 at `height` (it
// changed into chain column `change` from height `from` of step record `source`; the flat route
// is record 0), which ends at x = `chain_end_x`, then the `tail` points.
struct wall_candidate {
  int bends = std::numeric_limits<int>::max();
  std::size_t source = 0, change = 0, columns = 1;
  double from = 0.0, height = 0.0, chain_end_x = 0.0;
  std::array<point, 2> tail{};
  std::size_t tail_size = 0;
};

// A live entry of the chain programme, or the flat one, as the candidates need it.
struct entry_view {
  int bends;
  bool up;
  double bottom, top, from;
  std::size_t source, change;
  double nearest() const { return up ? bottom : top; }
};

// The live entries of one column: at most the flat one and six (no allocation per column).
struct entry_views {
  std::array<entry_view, 7> items;
  std::size_t size = 0;
  void push_back(const entry_view& v) { items[size++] = v; }
  const entry_view* begin() const { return items.data(); }
  const entry_view* end() const { return items.data() + size; }
};

class wall_chain : chain_state {
  // The live entries of one chain column, kept for a later end's tail (ii).
  struct snapshot {
    std::array<chain_entry, 6> entries;
    double flat_lo, flat_hi;
  };

 public:
  wall_chain(const slabs& s, double start_y) : s_(s), start_y_(start_y) {}

  route solve() {
    const std::size_t k = s_.size();
    const std::size_t first_end = right_funnel_end(s_);  // ends x_c need c >= first_end
    const std::vector<std::size_t> sweep_at = leftmost_sweep_boundaries(first_end);
    // The chain columns whose entries tail (ii) of some end reads later.
    constexpr std::size_t none = static_cast<std::size_t>(-1);
    std::vector<std::size_t> kept_at(k + 1, none);
    std::vector<snapshot> kept;
    for (std::size_t c = first_end; c < k; ++c)
      if (sweep_at[c] >= 1 && sweep_at[c] < c) kept_at[sweep_at[c]] = 0;

    if (first_end == 0) consider_start_wall();
    begin(start_y_, start_y_);
    for (std::size_t t = 1; t <= k; ++t) {  // chain column t is slab t - 1
      advance(t, s_.lo[t - 1], s_.hi[t - 1], t == 1 ? 1 : 2);
      extend_reach();
      if (kept_at[t] != none) {
        kept_at[t] = kept.size();
        kept.push_back(snapshot{entries_, flat_lo_, flat_hi_});
      }
      if (t == k) {
        consider_far_wall(k);
      } else if (t >= first_end) {  // the end b = x_t
        consider_sweep_at_end(t);
        const std::size_t j = sweep_at[t];
        if (j == 0) {
          entry_views start;
          start.push_back(start_view());
          consider_sweep_before_end(t, 0, start);
        } else if (j < t) {
          const snapshot& at = kept[kept_at[j]];
          consider_sweep_before_end(t, j, views(at.entries, {at.flat_lo, at.flat_hi}));
        }
      }
    }
    return trace(best_);
  }

 private:
  // j_R(c) for every end c >= first_end: the smallest j such that slabs j..c-1 all hold I_c.
  // It does not increase with c (the I_c shrink), so one pointer walks left once.
  std::vector<std::size_t> leftmost_sweep_boundaries(std::size_t first_end) const {
    const std::size_t k = s_.size();
    std::vector<std::size_t> out(k, 0);
    std::size_t j = first_end;
    for (std::size_t c = first_end; c < k; ++c) {
      while (j > 0 && s_.lo[j - 1] <= s_.lo[c] && s_.hi[c] <= s_.hi[j - 1]) --j;
      out[c] = j;
    }
    return out;
  }

  // reach_[r]: the exact length of step record r's route up to its change (record 0: none).
  void extend_reach() {
    while (reach_.size() < steps_.size()) {
      const std::size_t r = reach_.size();
      exact_sum e;
      const std::size_t src = steps_[r].source;
      if (r != 0 && src != 0) {
        e = reach_[src];
        e.add_distance(steps_[src].from, steps_[r].from);
      }
      reach_.push_back(e);
    }
  }

  entry_view start_view() const {
    return entry_view{0, true, start_y_, start_y_, start_y_, 0, 0};
  }

  entry_views views(const std::array<chain_entry, 6>& entries,
                    std::pair<double, double> flat) const {
    entry_views out;
    if (flat.first <= flat.second) out.push_back(start_view());
    for (const chain_entry& e : entries)
      if (e.alive) out.push_back(entry_view{e.bends, e.up, e.bottom, e.top, e.from, e.source, e.column});
    return out;
  }

  entry_views live_views() const { return views(entries_, {flat_lo_, flat_hi_}); }

  wall_candidate from_entry(const entry_view& v, double height, std::size_t columns,
                            int extra_bends) const {
    wall_candidate c;
    c.bends = v.bends + extra_bends;
    c.source = v.source;
    c.change = v.change;
    c.from = v.from;
    c.height = height;
    c.columns = columns;
    c.chain_end_x = s_.x[columns - 1];
    return c;
  }

  // b = x_max: nothing is left to watch; each entry at its height of least length.
  void consider_far_wall(std::size_t k) {
    for (const entry_view& v : live_views()) offer(from_entry(v, v.nearest(), k + 1, 0));
  }

  // b = x_min (every slab nests): a vertical segment at x_min from s.y through I_0.
  void consider_start_wall() {
    const double r0 = s_.lo.front(), r1 = s_.hi.front(), x = s_.x.front();
    wall_candidate c = from_entry(start_view(), start_y_, 1, 0);
    if (start_y_ == r0 || start_y_ == r1) {
      c.tail = {point{x, start_y_ == r0 ? r1 : r0}, point{}};
      c.tail_size = 1;
      offer(c);
      return;
    }
    c.bends = 1;
    c.tail_size = 2;
    c.tail = {point{x, r1}, point{x, r0}};
    offer(c);
    c.tail = {point{x, r0}, point{x, r1}};
    offer(c);
  }

  // Tail (i) for b = x_t: the chain route crosses slab t - 1 at z, then at x_t a vertical segment
  // visits r0 and r1 of R = I_t. On an entry the length plus the sweep is linear or concave
  // between its ends and r0, r1, so those heights suffice.
  void consider_sweep_at_end(std::size_t t) {
    const double r0 = s_.lo[t], r1 = s_.hi[t], b = s_.x[t];
    for (const entry_view& v : live_views()) {
      const double zs[4] = {v.bottom, v.top, v.top < r0 ? v.top : r0, v.bottom > r1 ? v.bottom : r1};
      for (const double z : zs) {
        if (z < v.bottom || z > v.top) continue;
        wall_candidate c = from_entry(v, z, t + 1, 1);
        if (z <= r0 || z >= r1) {
          c.tail = {point{b, z <= r0 ? r1 : r0}, point{}};
          c.tail_size = 1;
          offer(c);
          continue;
        }
        c.bends += 1;  // a U-turn at x = b: try both orders
        c.tail_size = 2;
        c.tail = {point{b, r1}, point{b, r0}};
        offer(c);
        c.tail = {point{b, r0}, point{b, r1}};
        offer(c);
      }
    }
  }

  // Tail (ii) for b = x_t: the last change, at x_j, passes all of R = I_t, from w <= r0 up to
  // r1 or from w >= r1 down to r0; then flat to b. `sources` are the entries of chain column j
  // (slab j - 1), or the start for j = 0. Up entries cost the same at every w, down entries
  // least at the highest (and mirrored for the sweep down).
  void consider_sweep_before_end(std::size_t t, std::size_t j, const entry_views& sources) {
    const double r0 = s_.lo[t], r1 = s_.hi[t], xj = s_.x[j], b = s_.x[t];
    const int step = j == 0 ? 1 : 2;
    for (const entry_view& v : sources) {
      if (v.bottom <= r0) {
        const double w = v.up ? v.bottom : (v.top < r0 ? v.top : r0);
        wall_candidate c = from_entry(v, w, j + 1, step);
        c.tail = {point{xj, r1}, point{b, r1}};
        c.tail_size = 2;
        offer(c);
      }
      if (v.top >= r1) {
        const double w = v.up ? (v.bottom > r1 ? v.bottom : r1) : v.top;
        wall_candidate c = from_entry(v, w, j + 1, step);
        c.tail = {point{xj, r0}, point{b, r0}};
        c.tail_size = 2;
        offer(c);
      }
    }
  }

  // The candidate's length: its chain route's (the source record's, then the change), the
  // horizontal run from x_min, then the tail. As a double when every step is exact.
  bool quick_length(const wall_candidate& c, double& out) const {
    double sum = 0.0;
    if (c.source != 0) {
      if (!reach_[c.source].exact_double(sum)) return false;
      if (!exact_sum::add_distance_exactly(sum, steps_[c.source].from, c.from)) return false;
    }
    if (!exact_sum::add_distance_exactly(sum, c.from, c.height) ||
        !exact_sum::add_distance_exactly(sum, s_.x.front(), c.chain_end_x))
      return false;
    point at{c.chain_end_x, c.height};
    for (std::size_t i = 0; i < c.tail_size; ++i) {
      const point p = c.tail[i];
      if (!exact_sum::add_distance_exactly(sum, at.x, p.x) ||
          !exact_sum::add_distance_exactly(sum, at.y, p.y))
        return false;
      at = p;
    }
    out = sum;
    return true;
  }

  exact_sum exact_length(const wall_candidate& c) const {
    exact_sum e;
    if (c.source != 0) {
      e = reach_[c.source];
      e.add_distance(steps_[c.source].from, c.from);
    }
    e.add_distance(c.from, c.height);
    e.add_distance(s_.x.front(), c.chain_end_x);
    point at{c.chain_end_x, c.height};
    for (std::size_t i = 0; i < c.tail_size; ++i) {
      e.add_distance(at.x, c.tail[i].x);
      e.add_distance(at.y, c.tail[i].y);
      at = c.tail[i];
    }
    return e;
  }

  bool shorter(const wall_candidate& a, const wall_candidate& b) const {
    double la = 0.0, lb = 0.0;
    if (quick_length(a, la) && quick_length(b, lb)) return la < lb;
    return compare(exact_length(a), exact_length(b)) < 0;
  }

  void offer(const wall_candidate& c) {
    if (c.bends < best_.bends || (c.bends == best_.bends && shorter(c, best_))) best_ = c;
  }

  route trace(const wall_candidate& c) const {
    const std::vector<double> z = heights(c.columns, c.source, c.change, c.from, c.height);
    std::vector<point> pts{{s_.x.front(), z[0]}};
    for (std::size_t col = 1; col < c.columns; ++col) {
      if (z[col] != z[col - 1]) pts.push_back({s_.x[col - 1], z[col]});
      pts.push_back({s_.x[col], z[col]});
    }
    for (std::size_t i = 0; i < c.tail_size; ++i) pts.push_back(c.tail[i]);
    return normalised_route(std::move(pts));
  }

  const slabs& s_;
  double start_y_;
  std::vector<exact_sum> reach_;
  wall_candidate best_;
};

}  // namespace detail

namespace optimal {

// An optimal route under "axis" from `start` (fixed variant) if the start lies on the leftmost
// or the rightmost wall of the slabs (docs/theory/axis-start-on-wall.md, Theorem 4); std::nullopt
// for other starts, for which nothing is proved yet. The start must be a point of P.
inline std::optional<route> axis_start_on_end_wall(const slabs& s, point start) {
  const auto on_wall = [&](double x, double lo, double hi) {
    return start.x == x && lo <= start.y && start.y <= hi;
  };
  if (on_wall(s.x.front(), s.lo.front(), s.hi.front()))
    return detail::wall_chain(s, start.y).solve();
  if (!on_wall(s.x.back(), s.lo.back(), s.hi.back())) return std::nullopt;
  const slabs m = detail::mirrored(s);
  return detail::mirrored(detail::wall_chain(m, start.y).solve());
}

}  // namespace optimal
}  // namespace orthowatch
