// SPDX-License-Identifier: MIT
// orthowatch — the exact search over every route from a start (docs/optimal.md, Theorems 8 and
// 9), shared by the two visibility models.
//
// Lemma 3: some optimal route from s has its vertices on the grid of the polygon's coordinates
// and s's. So per pair of grid x-values a <= s.x <= b, the optimum with x-extent [a, b] is a
// shortest path, fewest bends then least length, over the states (grid point, last move, whether
// x = a and x = b were reached, what the route has met so far), where a move goes to a
// neighbouring grid point inside P. What "met" means is the model's coverage test, a `Coverage`
// class (optimal_axis_start.hpp: Lemma 13's four watch segments; optimal_rect_start.hpp: Lemma
// 1's rectangles):
//
//   std::uint64_t ids() const;              // every set of things met is an id below this
//   std::uint32_t none() const;             // the id of the empty set
//   std::uint32_t after(std::uint32_t m, std::size_t i, std::size_t v);
//                                           // m and what grid point (x[i], y[v]) meets
//   bool complete(std::uint32_t m) const;   // does a route that met m (and both ends) cover?
//
// Each pair's search stops as soon as it cannot beat the best route of the pairs before it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../errors.hpp"
#include "../optimal.hpp"
#include "../optimal_axis_float.hpp"
#include "../route.hpp"
#include "../slabs.hpp"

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

// The step budget of one solve: `left` steps remain of `limit`; `exhausted` throws the model's
// error (invalid_argument_error naming the programme and the limit).
struct step_budget {
  std::size_t left, limit;
  void (*exhausted)(std::size_t limit);
  void spend(std::size_t steps) {
    if (steps > left) {
      exhausted(limit);
      throw std::logic_error("orthowatch: a step budget's `exhausted` returned");
    }
    left -= steps;
  }
};

// The best covering route from the start with x-extent [x[ia], x[ib]] that beats `bound` (if
// given): Dijkstra on (bends, length) over (grid point, last move, ends reached, set met).
template <class Length, class Coverage>
class start_pair_search {
 public:
  start_pair_search(const start_grid& g, std::size_t ia, std::size_t ib, std::size_t i0,
                    std::size_t v0, Coverage& coverage,
                    std::optional<std::pair<int, Length>> bound, step_budget& budget)
      : g_(g), ia_(ia), ib_(ib), i0_(i0), v0_(v0), coverage_(coverage),
        bound_(std::move(bound)), budget_(budget), ids_(coverage.ids()) {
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
        const std::uint64_t next = key(i, v, dir, reached(i, st.f), coverage_.after(st.m, i, v));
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
std::optional<route> best_from_for_ends(const start_grid& g, std::size_t ia, std::size_t ib,
                                        point start, Coverage& coverage,
                                        const std::optional<route>& best, step_budget& budget) {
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
    start_pair_search<double, Coverage> fast(g, ia, ib, i0, v0, coverage, fast_bound, budget);
    if (fast.run()) {
      if (!fast.found()) return std::nullopt;
      return fast.trace();
    }
  }
  start_pair_search<exact_sum, Coverage> exact(g, ia, ib, i0, v0, coverage, exact_bound, budget);
  exact.run();
  if (!exact.found()) return std::nullopt;
  return exact.trace();
}

// The best route from the start over every pair of ends a <= s.x <= b with a <= A and b >= B
// (the slabs left of a and right of b must nest: Lemma 1); `coverage_for(ia, ib)` makes the
// model's coverage test for the pair. The ends closest to the start come first: their routes
// are short, and they bound the others.
template <class CoverageFor>
route best_route_over_ends(const slabs& s, const start_grid& g, point start,
                           step_budget& budget, CoverageFor&& coverage_for) {
  const double A = s.x[left_funnel_end(s)], B = s.x[right_funnel_end(s)];
  const std::size_t is = g.x_index(start.x);
  std::optional<route> best;
  for (std::size_t ia = is + 1; ia-- > 0;) {
    if (g.x[ia] > A) continue;
    for (std::size_t ib = is; ib < g.x.size(); ++ib) {
      if (g.x[ib] < B) continue;
      auto coverage = coverage_for(ia, ib);
      std::optional<route> found = best_from_for_ends(g, ia, ib, start, coverage, best, budget);
      if (found && (!best || better(*found, *best))) best = std::move(found);
    }
  }
  if (!best) throw std::logic_error("orthowatch: no covering route from the start");
  return std::move(*best);
}

}  // namespace detail
}  // namespace orthowatch
