// SPDX-License-Identifier: MIT
// orthowatch — algorithm="optimal" for visibility "axis" without a start point (float variant):
// the exact staircase programme of docs/theory/axis-float-programme.md, Theorem 7.
//
// Three facts make the problem finite and small:
// - Theorem 6: every optimal route is an x-monotone staircase, from some x_a to some x_b;
// - Lemma 13: such a staircase covers iff the slabs left of x_a and right of x_b nest and it meets
//   four horizontal *watch segments*: the bottom and the top height of the slab just left of
//   x_a, each from x_a as far right as its chord reaches, and the mirror image at x_b;
// - Lemma 3: the route's vertices can be polygon coordinates.
// So, per pair of ends, the optimum is a cheapest walk, fewest bends then least length, through
// the states (boundary c, polygon height v, watch segments met, last move), where a move goes one
// height up or down along x = x_c or one slab to the right. Theorem 5 gives the optimum's bend
// count in O(n) beforehand (the "rect" optimum's), so no state with more bends is queued.
//
// Cost: O(S log S) for the S states settled, at most the sum over the end pairs of
// sum_{c=a..b} 48 h_c, h_c the polygon heights in P's section at x_c; 5 bytes per settled state
// for the trace. That is polynomial, not the near-linear bound the other cases meet
// (docs/theory/ says what is open), so the search gives up with invalid_argument_error after
// `axis_without_start_max_steps` steps. Cuts keep S small without changing the answer: a state is
// dropped when its bends plus the fewest bends still needed to reach x_b exceed the optimum's
// (known in advance), or when its length plus x_b - x_c is not below the best route found for
// other ends; a pair of ends is skipped when its span plus its watch heights' range is not.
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

#include "../core/errors.hpp"
#include "../core/exact_sum.hpp"
#include "../core/route.hpp"
#include "../decompose/slabs.hpp"
#include "detail/funnels.hpp"
#include "detail/lengths.hpp"
#include "detail/state_table.hpp"
#include "detail/step_limit.hpp"
#include "rect_without_start.hpp"

namespace orthowatch {

namespace optimal {
// The most steps the exact "axis" programme may take (states settled, plus the boundaries and
// start heights of each pair of ends searched); beyond it solve() raises invalid_argument_error
// instead of running for minutes. A settled state keeps 5 bytes of trace until its pair of ends
// is done, so the limit also bounds the memory (about 170 MB).
inline constexpr std::size_t axis_without_start_max_steps = std::size_t{1} << 25;
}  // namespace optimal

namespace detail {

// The polygon's distinct heights, and for every slab and every slab boundary the index range of
// the heights in it: slab t holds [lo_t, hi_t], boundary c the union of its neighbours'.
struct height_grid {
  std::vector<double> y;
  std::vector<std::size_t> run_lo, run_hi;  // per slab
  std::vector<std::size_t> cut_lo, cut_hi;  // per boundary

  explicit height_grid(const slabs& s) {
    y = s.lo;
    y.insert(y.end(), s.hi.begin(), s.hi.end());
    std::sort(y.begin(), y.end());
    y.erase(std::unique(y.begin(), y.end()), y.end());
    const std::size_t k = s.size();
    run_lo.resize(k);
    run_hi.resize(k);
    for (std::size_t t = 0; t < k; ++t) {
      run_lo[t] = index(s.lo[t]);
      run_hi[t] = index(s.hi[t]);
    }
    cut_lo.resize(k + 1);
    cut_hi.resize(k + 1);
    for (std::size_t c = 0; c <= k; ++c) {
      const std::size_t left = c > 0 ? c - 1 : 0, right = c < k ? c : k - 1;
      cut_lo[c] = std::min(run_lo[left], run_lo[right]);
      cut_hi[c] = std::max(run_hi[left], run_hi[right]);
    }
  }
  std::size_t index(double v) const {
    return static_cast<std::size_t>(std::lower_bound(y.begin(), y.end(), v) - y.begin());
  }
  std::size_t cut_size(std::size_t c) const { return cut_hi[c] - cut_lo[c] + 1; }
};

// reach[c]: the largest t such that one horizontal run crosses slabs c..t-1 (their intervals
// share a height). Two pointers with monotone queues for the largest lo and the smallest hi.
inline std::vector<std::size_t> run_reach(const slabs& s) {
  const std::size_t k = s.size();
  std::vector<std::size_t> reach(k + 1, k);
  std::vector<std::size_t> lows, highs;  // slab indices; s.lo decreasing, s.hi increasing
  std::size_t low_head = 0, high_head = 0, t = 0;
  for (std::size_t c = 0; c < k; ++c) {
    if (t < c) t = c;
    while (t < k) {  // try to add slab t
      double lo = s.lo[t], hi = s.hi[t];
      if (low_head < lows.size()) lo = std::max(lo, s.lo[lows[low_head]]);
      if (high_head < highs.size()) hi = std::min(hi, s.hi[highs[high_head]]);
      if (lo > hi) break;
      while (lows.size() > low_head && s.lo[lows.back()] <= s.lo[t]) lows.pop_back();
      lows.push_back(t);
      while (highs.size() > high_head && s.hi[highs.back()] >= s.hi[t]) highs.pop_back();
      highs.push_back(t);
      ++t;
    }
    reach[c] = t;
    if (low_head < lows.size() && lows[low_head] == c) ++low_head;
    if (high_head < highs.size() && highs[high_head] == c) ++high_head;
  }
  return reach;
}

// One of Lemma 13's watch segments: the height y[height], to be met at a boundary in [from, to].
struct watch_segment {
  std::size_t height, from, to;
};

// Lemma 13's watch segments for the ends x_a <= x_b (the slabs left of a and right of b nest).
inline std::vector<watch_segment> watch_segments(const slabs& s, const height_grid& g,
                                                 std::size_t a, std::size_t b) {
  std::vector<watch_segment> out;
  const std::size_t k = s.size();
  if (a > 0) {
    for (const double h : {s.lo[a - 1], s.hi[a - 1]}) {
      std::size_t reach = a;  // the chord at h runs from x_a to x_reach (read up to x_b)
      while (reach < b && s.lo[reach] <= h && h <= s.hi[reach]) ++reach;
      out.push_back({g.index(h), a, reach});
    }
  }
  if (b < k) {
    for (const double h : {s.lo[b], s.hi[b]}) {
      std::size_t reach = b;
      while (reach > a && s.lo[reach - 1] <= h && h <= s.hi[reach - 1]) --reach;
      out.push_back({g.index(h), reach, b});
    }
  }
  return out;
}

// A reached state of the staircase search of one boundary.
template <class Length>
struct boundary_node {
  std::uint64_t key = 0;  // the state's index + 1; 0 marks an empty slot
  int bends = std::numeric_limits<int>::max();
  Length length{};
  std::uint8_t parent = 0;
  bool settled = false;
  std::uint64_t index() const { return key - 1; }
};

template <class Length>
using boundary_states = state_table<boundary_node<Length>>;

// The best covering staircase with x-extent [x_a, x_b] and at most max_bends bends that is
// shorter than `length_bound` (if given): Dijkstra on (bends, length), one boundary at a time.
// The route is x-monotone, so the states of boundary c are reached only from boundary c - 1 (a
// move right) and from boundary c itself (a move along x_c); while boundary c is settled, its
// moves right fill boundary c + 1's table. The work counts against `budget` (one unit per
// settled state, and per boundary and start height); when it runs out, invalid_argument_error.
template <class Length>
class staircase_pair_search {
 public:
  staircase_pair_search(const slabs& s, const height_grid& g, std::size_t a, std::size_t b,
                        const std::vector<std::size_t>& reach, std::vector<watch_segment> watch,
                        int max_bends, std::optional<double> length_bound, std::size_t& budget,
                        std::size_t limit)
      : s_(s), g_(g), a_(a), b_(b), watch_(std::move(watch)), max_bends_(max_bends),
        length_bound_(length_bound), budget_(budget), limit_(limit),
        masks_(std::size_t{1} << watch_.size()), full_(static_cast<unsigned>(masks_ - 1)),
        runs_(b - a + 1, 0) {
    spend(b - a + 1 + g_.cut_size(a));
    for (std::size_t c = b; c-- > a;)  // the greedy cover of slabs c..b-1 by runs is the fewest
      runs_[c - a] = 1 + (reach[c] >= b ? 0 : runs_[reach[c] - a]);
  }

  // Runs the search; false if a length addition rounded (Length = double only).
  bool run() {
    boundary_states<Length> states, next;
    for (std::size_t v = g_.cut_lo[a_]; v <= g_.cut_hi[a_]; ++v)
      for (unsigned d = 0; d < moves; ++d)
        offer(states, a_, local(a_, v, met_at(a_, v, 0), d), 0, Length{}, code(start_code, 0, 0));
    for (std::size_t c = a_; c <= b_; ++c) {
      if (!settle_boundary(c, states, next)) return false;
      if (end_) return true;
      std::swap(states, next);
      next.clear();
    }
    return true;
  }

  bool found() const { return end_.has_value(); }

  route trace() const {
    std::vector<point> pts;
    std::size_t c = b_, v = end_->v;
    unsigned m = end_->m, d = end_->d;
    for (;;) {
      pts.push_back({s_.x[c], g_.y[v]});
      const std::uint8_t code = parent_of(c, local(c, v, m, d));
      const unsigned how = code & 3u;
      if (how == start_code) break;
      m = (code >> 2) & 15u;
      d = code >> 6;
      if (how == from_left) --c;
      else if (how == from_below) --v;
      else ++v;
    }
    std::reverse(pts.begin(), pts.end());
    return normalised_route(std::move(pts));
  }

 private:
  static constexpr unsigned moves = 3;  // the last move: right, up, down
  static constexpr unsigned right = 0, up = 1, down = 2;
  // How a state was reached (the low two bits of its trace byte; then the previous state's met
  // set, four bits, and its last move, two bits).
  static constexpr unsigned start_code = 0, from_left = 1, from_below = 2, from_above = 3;

  struct queued {
    int bends;
    Length length;
    std::uint64_t index;
  };
  struct later {
    bool operator()(const queued& x, const queued& y) const {
      if (x.bends != y.bends) return x.bends > y.bends;
      return length_less(y.length, x.length);
    }
  };
  struct end_state {
    std::size_t v;
    unsigned m, d;
  };

  void spend(std::size_t work) {
    if (work > budget_) throw_step_limit(axis_without_start_limit, limit_);
    budget_ -= work;
    poll_deadline(work);  // the caller's interrupt hook and time limit
  }
  unsigned met_at(std::size_t c, std::size_t v, unsigned m) const {
    for (std::size_t i = 0; i < watch_.size(); ++i)
      if (watch_[i].height == v && watch_[i].from <= c && c <= watch_[i].to) m |= 1u << i;
    return m;
  }
  // A watch segment not met and whose window has passed: no covering route from here.
  bool hopeless(std::size_t c, unsigned m) const {
    for (std::size_t i = 0; i < watch_.size(); ++i)
      if (!(m >> i & 1u) && watch_[i].to < c) return true;
    return false;
  }
  // The fewest bends any route from a state at boundary c with last move d still needs: it must
  // cross slabs c..b-1 in at least runs_ horizontal runs, with two bends between consecutive
  // runs and one to turn into the first from a vertical move.
  int bends_to_go(std::size_t c, unsigned d) const {
    const std::size_t runs = runs_[c - a_];
    if (runs == 0) return 0;
    return static_cast<int>(2 * (runs - 1)) + (d == right ? 0 : 1);
  }
  // Can no route through a state at boundary c with this length be shorter than the bound?
  // Every route from there still runs x_b - x_c to the right. Decided only when the sum is
  // exact in doubles; otherwise the state is kept, which is always safe.
  bool too_long(std::size_t c, const Length& length) const {
    double at_least;
    if (!length_bound_ || !exact_double(length, at_least)) return false;
    return exact_sum::add_distance_exactly(at_least, s_.x[c], s_.x[b_]) &&
           at_least >= *length_bound_;
  }
  std::uint64_t local(std::size_t c, std::size_t v, unsigned m, unsigned d) const {
    return (static_cast<std::uint64_t>(v - g_.cut_lo[c]) * masks_ + m) * moves + d;
  }
  static std::uint8_t code(unsigned how, unsigned prev_m, unsigned prev_d) {
    return static_cast<std::uint8_t>(how | prev_m << 2 | prev_d << 6);
  }
  // The trace: every settled state's index at its boundary and its trace byte, five bytes a
  // state (a boundary's indices fit in 32 bits, checked when its states are settled). Boundary
  // c's states are trace_index_[trace_start_[c - a] .. trace_start_[c - a + 1]), sorted.
  std::uint8_t parent_of(std::size_t c, std::uint64_t index) const {
    const auto first = trace_index_.begin() + static_cast<std::ptrdiff_t>(trace_start_[c - a_]);
    const auto last = trace_index_.begin() + static_cast<std::ptrdiff_t>(trace_start_[c - a_ + 1]);
    const auto it = std::lower_bound(first, last, static_cast<std::uint32_t>(index));
    return trace_parent_[static_cast<std::size_t>(it - trace_index_.begin())];
  }
  void keep_trace() {  // settled_ holds index << 8 | trace byte of one boundary's states
    std::sort(settled_.begin(), settled_.end());
    for (const std::uint64_t e : settled_) {
      trace_index_.push_back(static_cast<std::uint32_t>(e >> 8));
      trace_parent_.push_back(static_cast<std::uint8_t>(e & 0xffu));
    }
    trace_start_.push_back(trace_index_.size());
    settled_.clear();
  }

  // Records a way to the state `i` of boundary c unless it is cut or no better than the known
  // one. Returns whether the table changed.
  bool offer(boundary_states<Length>& states, std::size_t c, std::uint64_t i, int bends,
             const Length& length, std::uint8_t from) const {
    const unsigned d = static_cast<unsigned>(i % moves);
    const unsigned m = static_cast<unsigned>(i / moves % masks_);
    if (bends + bends_to_go(c, d) > max_bends_ || hopeless(c, m) || too_long(c, length))
      return false;
    auto& n = states.at(i);
    if (n.settled || bends > n.bends || (bends == n.bends && !length_less(length, n.length)))
      return false;
    n.bends = bends;
    n.length = length;
    n.parent = from;
    return true;
  }

  // Dijkstra over boundary c's states; the moves right go to `next`, boundary c + 1's table.
  bool settle_boundary(std::size_t c, boundary_states<Length>& states,
                       boundary_states<Length>& next) {
    if (static_cast<std::uint64_t>(g_.cut_size(c)) * masks_ * moves >= (std::uint64_t{1} << 32))
      throw_step_limit(axis_without_start_limit, limit_);  // some 10^8 heights at one boundary
    heap_.clear();
    states.for_each([&](const auto& n) { push(n.bends, n.length, n.index()); });
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), later{});
      const queued q = std::move(heap_.back());
      heap_.pop_back();
      auto& n = states.at(q.index);
      if (n.settled || q.bends != n.bends || length_less(n.length, q.length)) continue;
      n.settled = true;
      spend(1);
      settled_.push_back(q.index << 8 | n.parent);
      const unsigned d = static_cast<unsigned>(q.index % moves);
      const unsigned m = static_cast<unsigned>((q.index / moves) % masks_);
      const std::size_t v = g_.cut_lo[c] + static_cast<std::size_t>(q.index / (masks_ * moves));
      if (c == b_ && m == full_) {
        end_ = end_state{v, m, d};
        break;
      }
      for (const unsigned dir : {up, down}) {
        if (dir == up ? v == g_.cut_hi[c] : v == g_.cut_lo[c]) continue;
        const std::size_t w = dir == up ? v + 1 : v - 1;
        Length length = q.length;
        if (!add_length(length, g_.y[v], g_.y[w])) return false;
        const std::uint64_t i = local(c, w, met_at(c, w, m), dir);
        const int bends = q.bends + (d == dir ? 0 : 1);
        if (offer(states, c, i, bends, length, code(dir == up ? from_below : from_above, m, d)))
          push(bends, length, i);
      }
      if (c < b_ && g_.run_lo[c] <= v && v <= g_.run_hi[c]) {
        Length length = q.length;
        if (!add_length(length, s_.x[c], s_.x[c + 1])) return false;
        offer(next, c + 1, local(c + 1, v, met_at(c + 1, v, m), right),
              q.bends + (d == right ? 0 : 1), length, code(from_left, m, d));
      }
    }
    keep_trace();
    return true;
  }
  void push(int bends, const Length& length, std::uint64_t index) {
    heap_.push_back({bends, length, index});
    std::push_heap(heap_.begin(), heap_.end(), later{});
  }

  const slabs& s_;
  const height_grid& g_;
  std::size_t a_, b_;
  std::vector<watch_segment> watch_;
  int max_bends_;
  std::optional<double> length_bound_;
  std::size_t& budget_;
  std::size_t limit_;  // budget_'s start, for the message
  std::size_t masks_;  // 2^(watch segments)
  unsigned full_;
  std::vector<std::size_t> runs_;  // per boundary a..b: the fewest runs across slabs c..b-1
  std::vector<queued> heap_;             // one boundary's queue (a binary heap)
  std::vector<std::uint64_t> settled_;  // one boundary's settled states, for keep_trace
  std::vector<std::uint32_t> trace_index_;
  std::vector<std::uint8_t> trace_parent_;
  std::vector<std::size_t> trace_start_{0};
  std::optional<end_state> end_;
};

// The best covering staircase for the ends x_a, x_b with at most max_bends bends and shorter
// than length_bound (if given), if any.
inline std::optional<route> best_staircase_for_ends(const slabs& s, const height_grid& g,
                                                    const std::vector<std::size_t>& reach,
                                                    std::size_t a, std::size_t b, int max_bends,
                                                    std::optional<double> length_bound,
                                                    std::size_t& budget, std::size_t limit) {
  const std::vector<watch_segment> watch = watch_segments(s, g, a, b);
  staircase_pair_search<double> fast(s, g, a, b, reach, watch, max_bends, length_bound, budget,
                                     limit);
  if (fast.run()) {
    if (!fast.found()) return std::nullopt;
    return fast.trace();
  }
  staircase_pair_search<exact_sum> exact(s, g, a, b, reach, watch, max_bends, length_bound,
                                         budget, limit);
  exact.run();
  if (!exact.found()) return std::nullopt;
  return exact.trace();
}

// Is x_b - x_a at least `length`? Then no route with these ends is shorter.
inline bool span_at_least(const slabs& s, std::size_t a, std::size_t b, const exact_sum& length) {
  exact_sum span;
  span.add_distance(s.x[a], s.x[b]);
  return compare(span, length) >= 0;
}

// Is x_b - x_a plus the height range of the ends' watch segments at least `length`? A covering
// route with these ends passes every watch height (Lemma 13), so it is at least that long.
inline bool watch_bound_at_least(const slabs& s, std::size_t a, std::size_t b,
                                 const exact_sum& length) {
  const std::size_t k = s.size();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  if (a > 0) lo = s.lo[a - 1], hi = s.hi[a - 1];
  if (b < k) lo = std::min(lo, s.lo[b]), hi = std::max(hi, s.hi[b]);
  exact_sum bound;
  bound.add_distance(s.x[a], s.x[b]);
  if (lo <= hi) bound.add_distance(lo, hi);
  return compare(bound, length) >= 0;
}

}  // namespace detail

namespace optimal {

// An optimal route (fewest bends, then least length) under "axis", float variant, for a
// validated x-monotone polygon given by its slabs (docs/theory/axis-float-programme.md, Theorem 7).
// Throws invalid_argument_error once the programme has taken `max_steps` steps.
inline route axis_without_start(const slabs& s,
                                std::size_t max_steps = axis_without_start_max_steps) {
  const detail::height_grid g(s);
  const std::size_t k = s.size();
  const std::size_t A = detail::left_funnel_end(s), B = detail::right_funnel_end(s);
  // Theorem 5: the optimum has exactly the "rect" optimum's bends.
  const int fewest = static_cast<int>(rect_without_start(s).bends());
  const std::vector<std::size_t> reach = detail::run_reach(s);
  std::size_t budget = max_steps;
  std::optional<route> best;
  exact_sum best_length;
  std::optional<double> length_bound;  // best_length, when a double holds it exactly
  // The ends a <= A, b >= B with the shortest span first: x_a falls and x_b grows. Every route
  // found has exactly `fewest` bends and is at least its span x_b - x_a long, so once one is
  // found, ends at least as far apart as its length are not searched.
  for (std::size_t a = A + 1; a-- > 0;) {
    if (best && detail::span_at_least(s, a, std::max(a, B), best_length)) break;
    for (std::size_t b = std::max(a, B); b <= k; ++b) {
      if (best && detail::span_at_least(s, a, b, best_length)) break;
      if (budget == 0) detail::throw_step_limit(detail::axis_without_start_limit, max_steps);
      --budget;  // every pair of ends looked at is a step
      detail::poll_deadline();
      if (best && detail::watch_bound_at_least(s, a, b, best_length)) continue;
      std::optional<route> found =
          detail::best_staircase_for_ends(s, g, reach, a, b, fewest, length_bound, budget,
                                          max_steps);
      if (found && (!best || detail::better(*found, *best))) {
        best = std::move(found);
        best_length = best->exact_length();
        double exact;
        length_bound = best_length.exact_double(exact) ? std::optional<double>(exact)
                                                       : std::nullopt;
      }
    }
  }
  if (!best)
    throw std::logic_error("orthowatch: no covering staircase with the fewest bends (Theorem 5)");
  return std::move(*best);
}

}  // namespace optimal
}  // namespace orthowatch
