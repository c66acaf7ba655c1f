// SPDX-License-Identifier: MIT
// orthowatch — algorithm="optimal" for visibility "axis" from any start point (fixed variant):
// the exact programme of docs/optimal.md, Theorem 8.
//
// Starts on an end wall have Theorem 4's O(n) solver (optimal_axis.hpp). For every other start
// no normal form is proved, so this programme searches every route, and needs only two facts:
// - Lemma 3: some optimal route from s has its vertices on the grid of the polygon's coordinates
//   and s's;
// - Lemma 13: a connected route with x-extent [a, b] covers iff the slabs left of a and right of
//   b nest and it meets four horizontal watch segments (two heights per end, each within the
//   reach of its chord).
// So per pair of grid x-values a <= s.x <= b, the optimum is a shortest path, fewest bends then
// least length, over the states (grid point, last move, whether x = a and x = b were reached,
// watch segments met), where a move goes to a neighbouring grid point inside P. Each pair's
// search stops as soon as it cannot beat the best route of the pairs before it.
//
// Cost: O(S log S) for the S states reached, at most 256 per grid point per pair of ends:
// polynomial, not near-linear. The search gives up with invalid_argument_error after
// `axis_start_state_limit` steps; a reached state costs about 40 bytes until its pair is done.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "optimal.hpp"
#include "optimal_axis.hpp"
#include "optimal_axis_float.hpp"
#include "route.hpp"
#include "slabs.hpp"

namespace orthowatch {

// The most steps (states reached) the fixed-variant "axis" programme may take.
inline constexpr std::size_t axis_start_state_limit = std::size_t{1} << 22;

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

  start_grid(const slabs& s, point start) {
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

[[noreturn]] inline void throw_over_start_limit(std::size_t limit) {
  throw invalid_argument_error(
      "algorithm 'optimal' under visibility 'axis' from a start point off the end walls runs an "
      "exact polynomial programme (docs/optimal.md, Theorem 8); this polygon needs more than its "
      "limit of " + std::to_string(limit) +
      " steps (states reached): use algorithm 'heuristic' or 'paper', or a start point on an "
      "end wall");
}

// One watch segment on the grid: the height y[height], met at a grid x in [from, to].
struct grid_watch {
  std::size_t height;
  double from, to;
};

// Lemma 13's watch segments for the ends a = x[ia] <= b = x[ib] (which must nest).
inline std::vector<grid_watch> grid_watch_segments(const slabs& s, const start_grid& g,
                                                   std::size_t ia, std::size_t ib) {
  std::vector<grid_watch> out;
  const double a = g.x[ia], b = g.x[ib];
  const std::size_t k = s.size();
  if (a > s.x.front()) {
    const std::size_t t = g.slab_left[ia];  // L is its interval
    for (const double h : {s.lo[t], s.hi[t]}) {
      std::size_t reach = t + 1;  // the chord at h reaches x_reach (read up to b)
      while (reach < k && s.x[reach] < b && s.lo[reach] <= h && h <= s.hi[reach]) ++reach;
      out.push_back({g.index(h), a, std::min(s.x[reach], b)});
    }
  }
  if (b < s.x.back()) {
    const std::size_t u = g.slab_right[ib];  // R' is its interval
    for (const double h : {s.lo[u], s.hi[u]}) {
      std::size_t reach = u;  // the chord at h reaches back to x_reach (read down to a)
      while (reach > 0 && s.x[reach] > a && s.lo[reach - 1] <= h && h <= s.hi[reach - 1]) --reach;
      out.push_back({g.index(h), std::max(s.x[reach], a), b});
    }
  }
  return out;
}

// The best covering route from the start with x-extent [x[ia], x[ib]] that beats `bound` (if
// given): Dijkstra on (bends, length) over (grid point, last move, ends reached, segments met).
template <class Length>
class start_pair_search {
 public:
  start_pair_search(const start_grid& g, std::size_t ia, std::size_t ib, std::size_t i0,
                    std::size_t v0, std::vector<grid_watch> watch,
                    std::optional<std::pair<int, Length>> bound, std::size_t& budget,
                    std::size_t limit)
      : g_(g), ia_(ia), ib_(ib), i0_(i0), v0_(v0), watch_(std::move(watch)),
        bound_(std::move(bound)), budget_(budget), limit_(limit),
        masks_(std::size_t{1} << watch_.size()), full_(static_cast<unsigned>(masks_ - 1)) {}

  // Runs the search; false if a length addition rounded (Length = double only).
  bool run() {
    const unsigned f0 = reached(i0_, 0), m0 = met_at(i0_, v0_, 0);
    for (unsigned d = 0; d < 4; ++d) {
      auto& n = states_.at(key(i0_, v0_, d, f0, m0));
      n.bends = 0;
      n.length = Length{};
      push(0, Length{}, key(i0_, v0_, d, f0, m0));
    }
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), later{});
      const queued q = std::move(heap_.back());
      heap_.pop_back();
      auto& n = states_.at(q.key);
      if (n.settled || q.bends != n.bends || length_less(n.length, q.length)) continue;
      if (bound_ && !better_than_bound(q.bends, q.length)) return true;
      n.settled = true;
      if (budget_ == 0) throw_over_start_limit(limit_);
      --budget_;
      const state st = decode(q.key);
      if (st.f == 3 && st.m == full_) {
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
        const std::uint64_t next = key(i, v, dir, reached(i, st.f), met_at(i, v, st.m));
        auto& m = states_.at(next);
        if (m.settled || bends > m.bends || (bends == m.bends && !length_less(length, m.length)))
          continue;
        m.bends = bends;
        m.length = length;
        m.parent = q.key + 1;
        push(bends, length, next);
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
    unsigned d, f, m;
  };
  struct node {
    std::uint64_t key = 0;
    int bends = std::numeric_limits<int>::max();
    Length length{};
    std::uint64_t parent = 0;  // the previous state's key + 1; 0 at the start
    bool settled = false;
  };
  struct queued {
    int bends;
    Length length;
    std::uint64_t key;
  };
  struct later {
    bool operator()(const queued& x, const queued& y) const {
      if (x.bends != y.bends) return x.bends > y.bends;
      return length_less(y.length, x.length);
    }
  };

  bool better_than_bound(int bends, const Length& length) const {
    return bends < bound_->first || (bends == bound_->first && length_less(length, bound_->second));
  }
  void push(int bends, const Length& length, std::uint64_t k) {
    heap_.push_back({bends, length, k});
    std::push_heap(heap_.begin(), heap_.end(), later{});
  }
  unsigned reached(std::size_t i, unsigned f) const {
    return f | (i == ia_ ? 1u : 0u) | (i == ib_ ? 2u : 0u);
  }
  unsigned met_at(std::size_t i, std::size_t v, unsigned m) const {
    for (std::size_t w = 0; w < watch_.size(); ++w)
      if (watch_[w].height == v && watch_[w].from <= g_.x[i] && g_.x[i] <= watch_[w].to)
        m |= 1u << w;
    return m;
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
  std::uint64_t key(std::size_t i, std::size_t v, unsigned d, unsigned f, unsigned m) const {
    const std::uint64_t point = static_cast<std::uint64_t>(i - ia_) * g_.y.size() + v;
    return ((point * 4 + d) * 4 + f) * masks_ + m;
  }
  state decode(std::uint64_t k) const {
    state st;
    st.m = static_cast<unsigned>(k % masks_);
    k /= masks_;
    st.f = static_cast<unsigned>(k % 4);
    k /= 4;
    st.d = static_cast<unsigned>(k % 4);
    k /= 4;
    st.v = static_cast<std::size_t>(k % g_.y.size());
    st.i = ia_ + static_cast<std::size_t>(k / g_.y.size());
    return st;
  }

  const start_grid& g_;
  std::size_t ia_, ib_, i0_, v0_;
  std::vector<grid_watch> watch_;
  std::optional<std::pair<int, Length>> bound_;
  std::size_t& budget_;
  std::size_t limit_;
  std::size_t masks_;
  unsigned full_;
  state_table<node> states_;
  std::vector<queued> heap_;
  std::optional<std::uint64_t> end_;
};

// The best route for one pair of ends that beats the best so far, if any.
inline std::optional<route> best_from_for_ends(const slabs& s, const start_grid& g,
                                               std::size_t ia, std::size_t ib, point start,
                                               const std::optional<route>& best,
                                               std::size_t& budget, std::size_t limit) {
  const std::size_t setup = ib - ia + 1;  // the watch segments' scans read up to this many slabs
  if (setup > budget) throw_over_start_limit(limit);
  budget -= setup;
  const std::vector<grid_watch> watch = grid_watch_segments(s, g, ia, ib);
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
    start_pair_search<double> fast(g, ia, ib, i0, v0, watch, fast_bound, budget, limit);
    if (fast.run()) {
      if (!fast.found()) return std::nullopt;
      return fast.trace();
    }
  }
  start_pair_search<exact_sum> exact(g, ia, ib, i0, v0, watch, exact_bound, budget, limit);
  exact.run();
  if (!exact.found()) return std::nullopt;
  return exact.trace();
}

}  // namespace detail

// An optimal route (fewest bends, then least length) under "axis" that starts at `start`, a
// point of P, for a validated x-monotone polygon given by its slabs (docs/optimal.md, Theorem 8
// in general; Theorem 4's O(n) solver for a start on an end wall). Throws
// invalid_argument_error once the programme has taken `state_limit` steps.
inline route optimal_route_axis_from_anywhere(const slabs& s, point start,
                                              std::size_t state_limit = axis_start_state_limit) {
  if (std::optional<route> on_wall = optimal_route_axis_from(s, start)) return std::move(*on_wall);
  const detail::start_grid g(s, start);
  const double A = s.x[detail::left_funnel_end(s)], B = s.x[detail::right_funnel_end(s)];
  const std::size_t is = g.x_index(start.x);
  std::size_t budget = state_limit;
  std::optional<route> best;
  // The ends closest to the start first: their routes are short, and they bound the others.
  for (std::size_t ia = is + 1; ia-- > 0;) {
    if (g.x[ia] > A) continue;  // the slabs left of a must nest (Lemma 13)
    for (std::size_t ib = is; ib < g.x.size(); ++ib) {
      if (g.x[ib] < B) continue;
      std::optional<route> found =
          detail::best_from_for_ends(s, g, ia, ib, start, best, budget, state_limit);
      if (found && (!best || detail::better(*found, *best))) best = std::move(found);
    }
  }
  if (!best) throw std::logic_error("orthowatch: no covering route from the start");
  return std::move(*best);
}

}  // namespace orthowatch
