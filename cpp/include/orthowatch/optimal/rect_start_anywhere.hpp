// SPDX-License-Identifier: MIT
// orthowatch — algorithm="optimal" for visibility "rect" from any start point (fixed variant):
// the exact programme of docs/theory/rect-start-anywhere.md, Theorem 9.
//
// Starts that see all of P on one side of them have Theorem 3's O(n) solver
// (rect_start_in_end_box.hpp). For every other start no normal form is proved, so this programme
// searches every route
// (detail/grid_search.hpp, on the grid of Lemma 3), with Lemma 1 as the coverage test: a
// connected route with x-extent [a, b] covers iff the slabs left of a and right of b nest and it
// meets each one's rectangle W_t = [a, X_t] x I_t (mirrored on the right). Lemma 14: along the
// nest the intervals I_t grow towards a while the reaches X_t shrink, so a point meets an index
// interval of the rectangles, and a route a union of such intervals. That union is the set
// stored with a state, interned as a list of disjoint intervals.
//
// Cost: O(S log S) for the S states reached, times the intervals of a set; polynomial per set
// of rectangles met, but nothing bounds the number of sets a route can leave behind. The search
// gives up with invalid_argument_error after `rect_start_anywhere_max_steps` steps.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "../core/errors.hpp"
#include "../core/route.hpp"
#include "../decompose/slabs.hpp"
#include "detail/grid_search.hpp"
#include "detail/step_limit.hpp"
#include "rect_start_in_end_box.hpp"

namespace orthowatch {

namespace optimal {
// The most steps (states reached, pairs of ends looked at) the fixed-variant "rect" programme
// may take.
inline constexpr std::size_t rect_start_anywhere_max_steps = std::size_t{1} << 22;
}  // namespace optimal

namespace detail {

// How far each slab's rectangle reaches: reach_right[t] = X_t, the largest x with I_t inside
// every slab from t to x (read from the slab's right end); reach_left[t] = X'_t, the mirror
// image. A slab q stops slab t's interval iff lo[q] > lo[t] or hi[q] < hi[t]; the first such
// slab on each side comes from two monotone stacks, O(k) in all.
struct rectangle_reaches {
  std::vector<double> reach_right, reach_left;

  explicit rectangle_reaches(const slabs& s) {
    const std::size_t k = s.size();
    reach_right.assign(k, s.x.back());
    reach_left.assign(k, s.x.front());
    for_each_first_stop(s, [](std::size_t r) { return r; },
                        [&](std::size_t t, std::size_t q) { reach_right[t] = s.x[q]; });
    for_each_first_stop(s, [k](std::size_t r) { return k - 1 - r; },
                        [&](std::size_t t, std::size_t q) { reach_left[t] = s.x[q + 1]; });
  }

 private:
  // Calls found(t, q) for every slab t that some later slab stops, q the first such, "later"
  // in the order at(0), ..., at(k - 1). Two monotone stacks of the slabs not stopped yet: one
  // waits for a higher lower end, one for a lower upper end; the earlier of the two wins.
  template <class At, class Found>
  static void for_each_first_stop(const slabs& s, At at, Found found) {
    const std::size_t k = s.size();
    std::vector<std::size_t> stop(k, k);  // per slab: the position r of its first stop
    std::vector<std::size_t> by_lo, by_hi;
    for (std::size_t r = 0; r < k; ++r) {
      const std::size_t q = at(r);
      for (; !by_lo.empty() && s.lo[q] > s.lo[by_lo.back()]; by_lo.pop_back())
        stop[by_lo.back()] = std::min(stop[by_lo.back()], r);
      for (; !by_hi.empty() && s.hi[q] < s.hi[by_hi.back()]; by_hi.pop_back())
        stop[by_hi.back()] = std::min(stop[by_hi.back()], r);
      by_lo.push_back(q);
      by_hi.push_back(q);
    }
    for (std::size_t t = 0; t < k; ++t)
      if (stop[t] != k) found(t, at(stop[t]));
  }
};

// Lemma 1's coverage test for one pair of ends, with the sets of rectangles met as interned
// lists of disjoint index intervals. Indices 0..left-1 are the slabs t < left (those starting
// left of a), in order; left..left+right-1 the slabs first_right.. (those ending right of b).
class rectangle_coverage {
 public:
  rectangle_coverage(const slabs& s, const start_grid& g, const rectangle_reaches& reaches,
                     std::size_t ia, std::size_t ib, step_budget& budget)
      : s_(s), g_(g), reaches_(reaches), budget_(budget) {
    const std::size_t k = s.size();
    left_ = std::min(k, static_cast<std::size_t>(
                            std::lower_bound(s.x.begin(), s.x.end(), g.x[ia]) - s.x.begin()));
    first_right_ = static_cast<std::size_t>(
                       std::upper_bound(s.x.begin(), s.x.end(), g.x[ib]) - s.x.begin()) - 1;
    right_ = k - first_right_;
    intern({});
  }

  std::uint64_t ids() const { return max_ids; }
  std::uint32_t none() const { return 0; }
  bool complete(std::uint32_t m) const {
    const std::vector<std::uint32_t>& set = sets_[m];
    const std::size_t total = left_ + right_;
    return total == 0 || (set.size() == 2 && set[0] == 0 && set[1] + 1 == total);
  }

  std::uint32_t after(std::uint32_t m, std::size_t i, std::size_t v) {
    const double x = g_.x[i], y = g_.y[v];
    std::uint32_t out = m;
    std::size_t lo, end;
    if (left_met(x, y, lo, end)) out = with(out, lo, end);
    if (right_met(x, y, lo, end)) out = with(out, left_ + lo, left_ + end);
    return out;
  }

 private:
  // Ids stay below 2^24, so that a state's key has room for the grid point (grid_search.hpp).
  static constexpr std::uint64_t max_ids = std::uint64_t{1} << 24;

  struct list_hash {
    std::size_t operator()(const std::vector<std::uint32_t>& v) const {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for (const std::uint32_t e : v) h = (h ^ e) * 0x100000001B3ull;
      return static_cast<std::size_t>(h);
    }
  };

  // The left rectangles (x, y) lies in: W_t for t in [lo, end). The slabs left of a nest, so
  // y in I_t holds from some t on, and their reaches X_t do not grow, so x <= X_t holds up to
  // some t (Lemma 14).
  bool left_met(double x, double y, std::size_t& lo, std::size_t& end) const {
    lo = first_index(0, left_, [&](std::size_t t) { return s_.lo[t] <= y && y <= s_.hi[t]; });
    end = first_index(0, left_, [&](std::size_t t) { return reaches_.reach_right[t] < x; });
    return lo < end;
  }
  // The right rectangles: W'_t for t in [first_right + lo, first_right + end). Along the mirror
  // nest I_t shrinks and X'_t does not grow.
  bool right_met(double x, double y, std::size_t& lo, std::size_t& end) const {
    const std::size_t f = first_right_;
    lo = first_index(f, f + right_, [&](std::size_t t) { return reaches_.reach_left[t] <= x; }) - f;
    end = first_index(f, f + right_,
                      [&](std::size_t t) { return !(s_.lo[t] <= y && y <= s_.hi[t]); }) - f;
    return lo < end;
  }
  // The first t in [from, to) with holds(t), for a predicate false then true; `to` if none.
  template <class Holds>
  static std::size_t first_index(std::size_t from, std::size_t to, Holds holds) {
    while (from < to) {
      const std::size_t mid = from + (to - from) / 2;
      if (holds(mid)) to = mid; else from = mid + 1;
    }
    return from;
  }

  // The set m with the indices [lo, end) added.
  std::uint32_t with(std::uint32_t m, std::size_t lo, std::size_t end) {
    const std::vector<std::uint32_t>& set = sets_[m];  // [first, last] pairs, sorted, apart
    const auto first = static_cast<std::uint32_t>(lo), last = static_cast<std::uint32_t>(end - 1);
    // The first interval that ends at or after first - 1 (it may touch or hold [first, last]).
    std::size_t p = 0;
    while (p < set.size() && set[p + 1] + 1 < first) p += 2;
    if (p < set.size() && set[p] <= first && last <= set[p + 1]) return m;
    std::vector<std::uint32_t> merged(set.begin(), set.begin() + static_cast<std::ptrdiff_t>(p));
    std::uint32_t from = first, to = last;
    std::size_t q = p;
    for (; q < set.size() && set[q] <= to + 1; q += 2) {
      from = std::min(from, set[q]);
      to = std::max(to, set[q + 1]);
    }
    merged.push_back(from);
    merged.push_back(to);
    merged.insert(merged.end(), set.begin() + static_cast<std::ptrdiff_t>(q), set.end());
    return intern(std::move(merged));
  }

  std::uint32_t intern(std::vector<std::uint32_t> set) {
    const auto found = index_.find(set);
    if (found != index_.end()) return found->second;
    if (sets_.size() + 1 >= max_ids) budget_.spend(budget_.left + 1);
    budget_.spend(1);  // a new set of rectangles met is a step too
    const auto id = static_cast<std::uint32_t>(sets_.size());
    sets_.push_back(set);
    index_.emplace(std::move(set), id);
    return id;
  }

  const slabs& s_;
  const start_grid& g_;
  const rectangle_reaches& reaches_;
  step_budget& budget_;
  std::size_t left_ = 0, first_right_ = 0, right_ = 0;
  std::vector<std::vector<std::uint32_t>> sets_;
  std::unordered_map<std::vector<std::uint32_t>, std::uint32_t, list_hash> index_;
};

}  // namespace detail

namespace optimal {

// An optimal route (fewest bends, then least length) under "rect" that starts at `start`, a
// point of P, for a validated x-monotone polygon given by its slabs (docs/theory/: Theorem
// 3's O(n) solver for a start in U_L or U_R, Theorem 9 for every other). Throws
// invalid_argument_error once the programme has taken `max_steps` steps.
inline route rect_start_anywhere(const slabs& s, point start,
                                std::size_t max_steps = rect_start_anywhere_max_steps) {
  if (std::optional<route> in_box = rect_start_in_end_box(s, start)) return std::move(*in_box);
  const detail::rectangle_reaches reaches(s);
  return detail::best_route_over_ends(
      s, start, max_steps, detail::rect_start_anywhere_limit,
      [&](const detail::start_grid& g, detail::step_budget& budget, std::size_t ia,
          std::size_t ib) {
        budget.spend(1);
        return detail::rectangle_coverage(s, g, reaches, ia, ib, budget);
      });
}

}  // namespace optimal
}  // namespace orthowatch
