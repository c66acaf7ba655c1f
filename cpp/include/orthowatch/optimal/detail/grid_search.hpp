// SPDX-License-Identifier: MIT
// orthowatch — the exact search over every route from a start (docs/theory/, Theorems 8 and
// 9), shared by the two visibility models.
//
// Lemma 3: some optimal route from s has its vertices on the grid of the polygon's coordinates
// and s's. So per pair of grid x-values a <= s.x <= b, the optimum with x-extent [a, b] is a
// cheapest walk, fewest bends then least length, through the states (grid point, last move, whether
// x = a and x = b were reached, what the route has met so far), where a move goes to a
// neighbouring grid point inside P. What "met" means is the model's coverage test, a `Coverage`
// class (axis_start_anywhere.hpp: Lemma 13's four watch segments; rect_start_anywhere.hpp: Lemma
// 1's rectangles):
//
//   std::uint64_t ids() const;              // every set of things met is an id below this
//   std::uint32_t none() const;             // the id of the empty set
//   std::uint32_t after(std::uint32_t m, std::size_t i, std::size_t v);
//                                           // m and what grid point (x[i], y[v]) meets
//   bool complete(std::uint32_t m) const;   // does a route that met m (and both ends) cover?
//
// The search is A*, guided by rest_bounds (Lemma 15: what the rest of a route still needs, in
// bends and in length), so it settles far fewer states and finds the same optimum. Each pair's
// search stops as soon as its queue (cost plus bound) cannot beat the best route of the pairs
// before it.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../../core/errors.hpp"
#include "../../core/exact_sum.hpp"
#include "../../core/route.hpp"
#include "../../decompose/slabs.hpp"
#include "funnels.hpp"
#include "lengths.hpp"
#include "state_table.hpp"
#include "step_limit.hpp"

namespace orthowatch {
namespace detail {

// The grid of Lemma 3 for a start s: x-values the slab boundaries and s.x, heights the slabs'
// heights and s.y. Per grid x: the index range of the heights in P's section there, and the
// slabs just left and just right of it; per gap between consecutive grid x-values, the height
// range of the one slab it lies in.
struct start_grid {
  std::vector<double> x, y;
  std::vector<std::size_t> cut_lo, cut_hi;          // per grid x
  std::vector<std::size_t> slab_left, slab_right;   // per grid x (where such a slab exists)
  std::vector<std::size_t> run_lo, run_hi;          // per gap (x[i], x[i + 1])

  // Precondition: the start's x lies in the slabs' x-range (a start in P has it).
  start_grid(const slabs& s, point start) {
    assert(s.x.front() <= start.x && start.x <= s.x.back());
    x = s.x;
    x.push_back(start.x);
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end()), x.end());
    y = s.lo;
    y.insert(y.end(), s.hi.begin(), s.hi.end());
    y.push_back(start.y);
    std::sort(y.begin(), y.end());
    y.erase(std::unique(y.begin(), y.end()), y.end());
    const std::size_t k = s.size();
    for (const double v : x) {
      // The slab whose range (x_t, x_t+1] holds v, and the one whose [x_t, x_t+1) does.
      const auto below = std::lower_bound(s.x.begin(), s.x.end(), v) - s.x.begin();
      const auto above = std::upper_bound(s.x.begin(), s.x.end(), v) - s.x.begin();
      const std::size_t left = below > 0 ? static_cast<std::size_t>(below - 1) : 0;
      const std::size_t right = std::min(static_cast<std::size_t>(above - 1), k - 1);
      slab_left.push_back(left);
      slab_right.push_back(right);
      cut_lo.push_back(index(std::min(s.lo[left], s.lo[right])));
      cut_hi.push_back(index(std::max(s.hi[left], s.hi[right])));
    }
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      run_lo.push_back(index(s.lo[slab_right[i]]));
      run_hi.push_back(index(s.hi[slab_right[i]]));
    }
  }
  std::size_t index(double v) const {
    return static_cast<std::size_t>(std::lower_bound(y.begin(), y.end(), v) - y.begin());
  }
  std::size_t x_index(double v) const {
    return static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), v) - x.begin());
  }
};

// Lower bounds on what a route still needs from a state, ignoring coverage (docs/theory/,
// Lemma 15): A*'s heuristic for the search below. Bends: the rest of a route that must still
// reach x = x[ib] covers [x, x[ib]] with *pieces*, maximal runs of horizontal moves at one
// height joined by U-turns, each inside P; pieces are joined by vertical moves, two bends each.
// So it needs at least jumps(x, x[ib]) pieces, the fewest intervals [s, t] with K(s, t) nonempty
// that cover [x, x[ib]], found greedily: from grid x i the furthest reach R(i), then R(R(i)), ...
// With d(i) the jumps from i to the last grid x, jumps(i, ib) >= d(i) - d(ib). The piece a
// horizontal move is on is free as far as it reaches at its height, so a state moving right
// counts from that reach; the cases below make the bound consistent (h(u) <= cost(u, v) + h(v)
// for every move, checked in cpp/tests/test_optimal.cpp), so the first end state A* settles is
// optimal. Length: the horizontal distance to the ends not yet reached.
class rest_bounds {
 public:
  // A pair's tables of lazy climbs: per chain node (a forced move at gap t to its bottom or its
  // top), the vertical length of the rest of the lazy climb up to x[ib] (right) or x[ia] (left).
  struct climbs {
    std::vector<double> right, left;
    bool exact = true;
  };

  explicit rest_bounds(const start_grid& g) : g_(g) {
    const std::size_t gaps = g.x.size() - 1;
    build_blocks(gaps);
    jumps_right_.assign(g.x.size(), 0);
    jumps_left_.assign(g.x.size(), 0);
    const std::vector<std::size_t> right = furthest_reach(true), left = furthest_reach(false);
    for (std::size_t i = gaps; i-- > 0;) jumps_right_[i] = 1 + jumps_right_[right[i]];
    for (std::size_t i = 1; i <= gaps; ++i) jumps_left_[i] = 1 + jumps_left_[left[i]];
    build_chain(true);
    build_chain(false);
  }

  // At least this many more bends from grid point (i, v) after a move in direction d (0 right,
  // 1 left, 2 up, 3 down) with ends `f` reached (bit 0: x[ia], bit 1: x[ib]).
  int bends(std::size_t i, std::size_t v, unsigned d, unsigned f, std::size_t ia,
            std::size_t ib) const {
    const bool need_a = !(f & 1u), need_b = !(f & 2u);
    const int to_a = need_a ? toward(i, v, d, ia, false) : 0;
    const int to_b = need_b ? toward(i, v, d, ib, true) : 0;
    int h = std::max(to_a, to_b);
    if (need_a && need_b) {
      // One end first, then back across [a, b]: whatever the arrival, at least
      // 2 pieces(across) - 1 bends more (a U-turn on the arriving piece, or a vertical move).
      const int a_first = to_a + std::max(0, 2 * pieces(ia, ib, true) - 1);
      const int b_first = to_b + std::max(0, 2 * pieces(ib, ia, false) - 1);
      h = std::max(h, std::min(a_first, b_first));
    }
    return h;
  }

  // At least this much more length from grid point (i, v) with ends f reached, added to
  // `length`; false if an addition rounded (Length = double only). Horizontal: the distance to
  // the ends not reached. Vertical: the rest crosses every gap between them and x[i], each at a
  // height it holds, so it visits a height >= the highest gap bottom L and one <= the lowest gap
  // top H: from y[v] that is at least (top - bottom) + min(top - y, y - bottom), with
  // top = max(L, y), bottom = min(H, y).
  //
  // The lazy climb is stronger: moving only when a gap forces it, to the nearest height the gap
  // holds, costs the least vertical length through the gaps (a height that a gap holds stays
  // free until a gap does not). Its cost from a forced point on, to the end, is the pair's
  // table (`climbs`); when the tables could not be summed exactly, only the bound above is used.
  template <class Length>
  bool length(Length& length, std::size_t i, std::size_t v, unsigned f, std::size_t ia,
              std::size_t ib, const climbs& tables) const {
    if (f == 3) return true;
    const Length so_far = length;
    if (!extremes(length, i, v, f, ia, ib)) return false;
    if (!tables.exact) return true;
    Length horizontal = so_far;
    if (!add_horizontal(horizontal, i, f, ia, ib)) return false;
    if (!(f & 2u)) {
      Length to_b = horizontal;
      if (!climb(to_b, i, v, ib, true, tables.right)) return false;
      if (length_less(length, to_b)) length = to_b;
    }
    if (!(f & 1u)) {
      Length to_a = horizontal;
      if (!climb(to_a, i, v, ia, false, tables.left)) return false;
      if (length_less(length, to_a)) length = to_a;
    }
    return true;
  }

  climbs tables_for(std::size_t ia, std::size_t ib) const {
    climbs c;
    c.exact = chains_exact_;
    if (!c.exact) return c;
    const std::size_t nodes = right_next_.size();
    c.right.assign(nodes, 0.0);
    c.left.assign(nodes, 0.0);
    for (std::size_t node = std::min(nodes, 2 * ib); node-- > 0;) {
      const std::size_t next = right_next_[node];
      if (next == none || next / 2 >= ib) continue;
      double sum = c.right[next];
      if (!exact_sum::add_distance_exactly(sum, 0.0, right_step_[node])) return inexact(c);
      c.right[node] = sum;
    }
    for (std::size_t node = 2 * ia; node < nodes; ++node) {
      const std::size_t next = left_next_[node];
      if (next == none || next / 2 < ia) continue;
      double sum = c.left[next];
      if (!exact_sum::add_distance_exactly(sum, 0.0, left_step_[node])) return inexact(c);
      c.left[node] = sum;
    }
    return c;
  }

 private:
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

  static climbs inexact(climbs& c) {
    c.exact = false;
    c.right.clear();
    c.left.clear();
    return std::move(c);
  }

  // Adds the horizontal distance to the ends not reached: to the one end, or to the nearer one
  // and then across [a, b].
  template <class Length>
  bool add_horizontal(Length& length, std::size_t i, unsigned f, std::size_t ia,
                      std::size_t ib) const {
    const double x = g_.x[i], a = g_.x[ia], b = g_.x[ib];
    if (f == 1) return add_length(length, x, b);
    if (f == 2) return add_length(length, a, x);
    if (f != 0) return true;
    Length left_first = length, right_first = length;
    if (!add_length(left_first, a, x) || !add_length(left_first, a, b)) return false;
    if (!add_length(right_first, x, b) || !add_length(right_first, a, b)) return false;
    length = length_less(right_first, left_first) ? right_first : left_first;
    return true;
  }

  // Adds the lazy climb's vertical length from (i, v) to x[end] (right of i when `right`).
  template <class Length>
  bool climb(Length& length, std::size_t i, std::size_t v, std::size_t end, bool right,
             const std::vector<double>& table) const {
    const std::size_t j = reach(i, v, right);
    if (right ? j >= end : j <= end) return true;
    const std::size_t gap = right ? j : j - 1;
    const bool below = v < g_.run_lo[gap];
    const std::size_t to = below ? g_.run_lo[gap] : g_.run_hi[gap];
    if (!add_length(length, g_.y[v], g_.y[to])) return false;
    return add_length(length, 0.0, table[2 * gap + (below ? 0 : 1)]);
  }

  // The lazy climb's chain: from node 2t + side (at gap t's bottom, side 0, or top, side 1),
  // the next forced gap in the direction and the height moved there.
  void build_chain(bool right) {
    const std::size_t gaps = g_.x.size() - 1;
    std::vector<std::size_t>& next = right ? right_next_ : left_next_;
    std::vector<double>& step = right ? right_step_ : left_step_;
    next.assign(2 * gaps, none);
    step.assign(2 * gaps, 0.0);
    for (std::size_t t = 0; t < gaps; ++t) {
      for (std::size_t side = 0; side < 2; ++side) {
        const std::size_t h = side == 0 ? g_.run_lo[t] : g_.run_hi[t];
        const std::size_t j = reach(right ? t + 1 : t, h, right);
        if (right ? j >= gaps : j == 0) continue;
        const std::size_t forced = right ? j : j - 1;
        const bool below = h < g_.run_lo[forced];
        const std::size_t to = below ? g_.run_lo[forced] : g_.run_hi[forced];
        double d = 0;
        if (!exact_sum::add_distance_exactly(d, g_.y[h], g_.y[to])) chains_exact_ = false;
        next[2 * t + side] = 2 * forced + (below ? 0 : 1);
        step[2 * t + side] = d;
      }
    }
  }

  // extremes(): the bound from the highest bottom and the lowest top, with the horizontal part.
  template <class Length>
  bool extremes(Length& length, std::size_t i, std::size_t v, unsigned f, std::size_t ia,
                std::size_t ib) const {
    const std::size_t first = f == 2 ? ia : f == 1 ? i : ia, last = f == 2 ? i : ib;
    if (!add_horizontal(length, i, f, ia, ib)) return false;
    if (first == last) return true;
    std::uint32_t lo, hi;
    common_heights(first, last, lo, hi);
    const std::size_t top = std::max<std::size_t>(lo, v), bottom = std::min<std::size_t>(hi, v);
    if (top == bottom) return true;
    if (!add_length(length, g_.y[bottom], g_.y[top])) return false;
    Length up_first = length, down_first = length;
    if (!add_length(up_first, g_.y[v], g_.y[top])) return false;
    if (!add_length(down_first, g_.y[bottom], g_.y[v])) return false;
    length = length_less(down_first, up_first) ? down_first : up_first;
    return true;
  }

  // Lower bound on the pieces needed to cover [x[i], x[end]] (end right of i when `right`).
  int pieces(std::size_t i, std::size_t end, bool right) const {
    const std::vector<std::uint32_t>& j = right ? jumps_right_ : jumps_left_;
    return std::max(0, static_cast<int>(j[i]) - static_cast<int>(j[end]));
  }

  // The bends still needed to reach x[end] (to the right of (i, v) when `right`).
  int toward(std::size_t i, std::size_t v, unsigned d, std::size_t end, bool right) const {
    if (i == end) return 0;
    const unsigned forward = right ? 0u : 1u, backward = right ? 1u : 0u;
    if (d == forward) return 2 * pieces(reach(i, v, right), end, right);
    const int from_here = pieces(i, end, right);
    if (d != backward) return std::max(0, 2 * from_here - 1);  // vertical: turn, then pieces
    // Moving away: a U-turn on this piece, or a vertical move and then new pieces.
    return std::min(1 + 2 * pieces(reach(i, v, right), end, right), 2 * from_here);
  }

  // How far a horizontal move at height v from x[i] can go (to the right when `right`): the
  // first gap that does not hold v, by the blocks of 2^p gaps.
  std::size_t reach(std::size_t i, std::size_t v, bool right) const {
    const auto y = static_cast<std::uint32_t>(v);
    for (std::size_t p = block_lo_.size(); p-- > 0;) {
      const std::size_t w = std::size_t{1} << p;
      if (right ? i + w >= g_.x.size() : i < w) continue;
      const std::size_t first = right ? i : i - w;
      if (block_lo_[p][first] <= y && y <= block_hi_[p][first]) i = right ? i + w : i - w;
    }
    return i;
  }

  // block_lo_[p][t] / block_hi_[p][t]: the heights every gap t .. t + 2^p - 1 holds.
  void build_blocks(std::size_t gaps) {
    if (gaps == 0) return;
    block_lo_.emplace_back(g_.run_lo.begin(), g_.run_lo.end());
    block_hi_.emplace_back(g_.run_hi.begin(), g_.run_hi.end());
    for (std::size_t w = 2; w <= gaps; w *= 2) {
      const std::vector<std::uint32_t>& lo = block_lo_.back();
      const std::vector<std::uint32_t>& hi = block_hi_.back();
      std::vector<std::uint32_t> next_lo(gaps - w + 1), next_hi(gaps - w + 1);
      for (std::size_t t = 0; t + w <= gaps; ++t) {
        next_lo[t] = std::max(lo[t], lo[t + w / 2]);
        next_hi[t] = std::min(hi[t], hi[t + w / 2]);
      }
      block_lo_.push_back(std::move(next_lo));
      block_hi_.push_back(std::move(next_hi));
    }
  }

  // Per grid x i: the furthest grid x that one horizontal segment from x[i] reaches (right or
  // left), by two pointers: the reach only grows with i.
  std::vector<std::size_t> furthest_reach(bool right) const {
    const std::size_t n = g_.x.size(), gaps = n - 1;
    std::vector<std::size_t> out(n);
    if (right) {
      std::size_t j = 0;
      for (std::size_t i = 0; i < n; ++i) {
        j = std::max(j, i);
        while (j < gaps && common(i, j + 1)) ++j;
        out[i] = j;
      }
    } else {
      std::size_t j = n - 1;
      for (std::size_t i = n; i-- > 0;) {
        j = std::min(j, i);
        while (j > 0 && common(j - 1, i)) --j;
        out[i] = j;
      }
    }
    return out;
  }

  // The highest bottom (lo) and the lowest top (hi) of the gaps between grid x i and grid x j
  // (i < j), as height indices.
  void common_heights(std::size_t i, std::size_t j, std::uint32_t& lo, std::uint32_t& hi) const {
    lo = 0;
    hi = std::numeric_limits<std::uint32_t>::max();
    for (std::size_t p = block_lo_.size(); p-- > 0;) {
      const std::size_t w = std::size_t{1} << p;
      if (i + w > j) continue;
      lo = std::max(lo, block_lo_[p][i]);
      hi = std::min(hi, block_hi_[p][i]);
      i += w;
    }
  }

  // Do the gaps between grid x i and grid x j (i < j) hold a common height?
  bool common(std::size_t i, std::size_t j) const {
    std::uint32_t lo, hi;
    common_heights(i, j, lo, hi);
    return lo <= hi;
  }

  const start_grid& g_;
  std::vector<std::vector<std::uint32_t>> block_lo_, block_hi_;
  std::vector<std::uint32_t> jumps_right_, jumps_left_;
  std::vector<std::size_t> right_next_, left_next_;
  std::vector<double> right_step_, left_step_;
  bool chains_exact_ = true;
};

// The best covering route from the start with x-extent [x[ia], x[ib]] that beats `bound` (if
// given): A* on (bends, length) over (grid point, last move, ends reached, set met), with
// rest_bounds as the heuristic.
template <class Length, class Coverage>
class start_pair_search {
 public:
  start_pair_search(const start_grid& g, const rest_bounds& rest, std::size_t ia, std::size_t ib,
                    std::size_t i0, std::size_t v0, Coverage& coverage,
                    std::optional<std::pair<int, Length>> bound, step_budget& budget)
      : g_(g), rest_(rest), climbs_(rest.tables_for(ia, ib)), ia_(ia), ib_(ib), i0_(i0),
        v0_(v0), coverage_(coverage), bound_(std::move(bound)), budget_(budget),
        ids_(coverage.ids()) {
    // Keys are ((point * 4 + move) * 4 + ends) * ids + set: they must fit in 64 bits. Under
    // "rect" that allows 2^36 grid points per pair, some 2.6·10^5 values on each axis.
    const std::uint64_t points = static_cast<std::uint64_t>(ib - ia + 1) * g_.y.size();
    if (points > std::numeric_limits<std::uint64_t>::max() / 16 / ids_)
      throw invalid_argument_error(
          "algorithm 'optimal' from this start searches a grid of " + std::to_string(points) +
          " points for one pair of ends, more than its state keys can hold: use algorithm "
          "'heuristic' or 'paper'");
  }

  // Runs the search; false if a length addition rounded (Length = double only).
  bool run() {
    const unsigned f0 = reached(i0_, 0);
    const std::uint32_t m0 = coverage_.after(coverage_.none(), i0_, v0_);
    for (unsigned d = 0; d < 4; ++d) {
      auto& n = states_.at(key(i0_, v0_, d, f0, m0));
      n.bends = 0;
      n.length = Length{};
      if (!push(0, Length{}, key(i0_, v0_, d, f0, m0), i0_, v0_, d, f0)) return false;
    }
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), later{});
      const queued q = std::move(heap_.back());
      heap_.pop_back();
      auto& n = states_.at(q.key);
      if (n.settled || q.bends != n.bends || length_less(n.length, q.length)) continue;
      // The heap is ordered by the bounds of A*: no route through the states left beats this.
      if (bound_ && !better_than_bound(q.least_bends, q.least_length)) return true;
      n.settled = true;
      budget_.spend(1);
      const state st = decode(q.key);
      if (st.f == 3 && coverage_.complete(st.m)) {
        end_ = q.key;
        return true;
      }
      for (unsigned dir = 0; dir < 4; ++dir) {
        std::size_t i = st.i, v = st.v;
        if (!step(dir, i, v)) continue;
        Length length = q.length;
        const bool ok = dir < 2 ? add_length(length, g_.x[st.i], g_.x[i])
                                : add_length(length, g_.y[st.v], g_.y[v]);
        if (!ok) return false;
        const int bends = q.bends + (dir == st.d ? 0 : 1);
        const unsigned f = reached(i, st.f);
        const std::uint64_t next = key(i, v, dir, f, coverage_.after(st.m, i, v));
        auto& m = states_.at(next);
        if (m.settled || bends > m.bends || (bends == m.bends && !length_less(length, m.length)))
          continue;
        m.bends = bends;
        m.length = length;
        m.parent = q.key + 1;
        if (!push(bends, length, next, i, v, dir, f)) return false;
      }
    }
    return true;
  }

  bool found() const { return end_.has_value(); }

  route trace() {
    std::vector<point> pts;
    for (std::uint64_t k = *end_ + 1; k != 0; k = states_.at(k - 1).parent) {
      const state st = decode(k - 1);
      pts.push_back({g_.x[st.i], g_.y[st.v]});
    }
    std::reverse(pts.begin(), pts.end());
    return normalised_route(std::move(pts));
  }

 private:
  // Moves: right, left, up, down.
  struct state {
    std::size_t i, v;
    unsigned d, f;
    std::uint32_t m;
  };
  struct node {
    std::uint64_t key = 0;
    int bends = std::numeric_limits<int>::max();
    Length length{};
    std::uint64_t parent = 0;  // the previous state's key + 1; 0 at the start
    bool settled = false;
  };
  struct queued {
    int least_bends;      // bends so far plus rest_bounds' bound: A*'s order
    Length least_length;  // the same for the length, the second key
    int bends;
    Length length;
    std::uint64_t key;
  };
  struct later {
    bool operator()(const queued& x, const queued& y) const {
      if (x.least_bends != y.least_bends) return x.least_bends > y.least_bends;
      return length_less(y.least_length, x.least_length);
    }
  };

  bool better_than_bound(int bends, const Length& length) const {
    return bends < bound_->first || (bends == bound_->first && length_less(length, bound_->second));
  }
  // Queues state k, at grid point (i, v) after a move d with ends f reached; false if the
  // length bound rounded (Length = double only).
  bool push(int bends, const Length& length, std::uint64_t k, std::size_t i, std::size_t v,
            unsigned d, unsigned f) {
    Length least_length = length;
    if (!rest_.length(least_length, i, v, f, ia_, ib_, climbs_)) return false;
    heap_.push_back({bends + rest_.bends(i, v, d, f, ia_, ib_), least_length, bends, length, k});
    std::push_heap(heap_.begin(), heap_.end(), later{});
    return true;
  }
  unsigned reached(std::size_t i, unsigned f) const {
    return f | (i == ia_ ? 1u : 0u) | (i == ib_ ? 2u : 0u);
  }
  // One grid step in direction dir from (i, v), staying in P and in x[ia] <= x <= x[ib].
  bool step(unsigned dir, std::size_t& i, std::size_t& v) const {
    switch (dir) {
      case 0:  // right, at height v through the gap (x[i], x[i + 1])
        if (i == ib_ || v < g_.run_lo[i] || v > g_.run_hi[i]) return false;
        ++i;
        return true;
      case 1:  // left
        if (i == ia_ || v < g_.run_lo[i - 1] || v > g_.run_hi[i - 1]) return false;
        --i;
        return true;
      case 2:  // up, along x[i]
        if (v == g_.cut_hi[i]) return false;
        ++v;
        return true;
      default:  // down
        if (v == g_.cut_lo[i]) return false;
        --v;
        return true;
    }
  }
  std::uint64_t key(std::size_t i, std::size_t v, unsigned d, unsigned f, std::uint32_t m) const {
    const std::uint64_t point = static_cast<std::uint64_t>(i - ia_) * g_.y.size() + v;
    return ((point * 4 + d) * 4 + f) * ids_ + m;
  }
  state decode(std::uint64_t k) const {
    state st;
    st.m = static_cast<std::uint32_t>(k % ids_);
    k /= ids_;
    st.f = static_cast<unsigned>(k % 4);
    k /= 4;
    st.d = static_cast<unsigned>(k % 4);
    k /= 4;
    st.v = static_cast<std::size_t>(k % g_.y.size());
    st.i = ia_ + static_cast<std::size_t>(k / g_.y.size());
    return st;
  }

  const start_grid& g_;
  const rest_bounds& rest_;
  const rest_bounds::climbs climbs_;
  std::size_t ia_, ib_, i0_, v0_;
  Coverage& coverage_;
  std::optional<std::pair<int, Length>> bound_;
  step_budget& budget_;
  std::uint64_t ids_;
  state_table<node> states_;
  std::vector<queued> heap_;
  std::optional<std::uint64_t> end_;
};

// The best route with x-extent [x[ia], x[ib]] from the start that beats the best so far, if
// any: in doubles while every addition is exact, else in exact sums.
template <class Coverage>
std::optional<route> best_from_for_ends(const start_grid& g, const rest_bounds& rest,
                                        std::size_t ia, std::size_t ib, point start,
                                        Coverage& coverage, const std::optional<route>& best,
                                        step_budget& budget) {
  const std::size_t i0 = g.x_index(start.x), v0 = g.index(start.y);
  std::optional<std::pair<int, double>> fast_bound;
  std::optional<std::pair<int, exact_sum>> exact_bound;
  if (best) {
    const exact_sum length = best->exact_length();
    double d;
    if (length.exact_double(d)) fast_bound = std::make_pair(static_cast<int>(best->bends()), d);
    exact_bound = std::make_pair(static_cast<int>(best->bends()), length);
  }
  if (!best || fast_bound) {
    start_pair_search<double, Coverage> fast(g, rest, ia, ib, i0, v0, coverage, fast_bound,
                                             budget);
    if (fast.run()) {
      if (!fast.found()) return std::nullopt;
      return fast.trace();
    }
  }
  start_pair_search<exact_sum, Coverage> exact(g, rest, ia, ib, i0, v0, coverage, exact_bound,
                                               budget);
  exact.run();
  if (!exact.found()) return std::nullopt;
  return exact.trace();
}

// The best route from the start over every pair of ends a <= s.x <= b with a <= A and b >= B
// (the slabs left of a and right of b must nest: Lemma 1), on the grid of Lemma 3, within
// `max_steps` steps of `programme`; `coverage_for(g, budget, ia, ib)` makes the model's
// coverage test for the pair. The ends closest to the start come first: their routes are
// short, and they bound the others.
template <class CoverageFor>
route best_route_over_ends(const slabs& s, point start, std::size_t max_steps,
                           const step_limited_programme& programme, CoverageFor&& coverage_for) {
  const start_grid g(s, start);
  step_budget budget{max_steps, max_steps, &programme};
  const double A = s.x[left_funnel_end(s)], B = s.x[right_funnel_end(s)];
  const std::size_t is = g.x_index(start.x);
  const rest_bounds rest(g);
  std::optional<route> best;
  for (std::size_t ia = is + 1; ia-- > 0;) {
    if (g.x[ia] > A) continue;
    for (std::size_t ib = is; ib < g.x.size(); ++ib) {
      if (g.x[ib] < B) continue;
      auto coverage = coverage_for(g, budget, ia, ib);
      std::optional<route> found =
          best_from_for_ends(g, rest, ia, ib, start, coverage, best, budget);
      if (found && (!best || better(*found, *best))) best = std::move(found);
    }
  }
  if (!best) throw std::logic_error("orthowatch: no covering route from the start");
  return std::move(*best);
}

}  // namespace detail
}  // namespace orthowatch
