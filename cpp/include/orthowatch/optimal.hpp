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
// keeps, per height, the best (bends, exact length); a height change comes from the previous
// column's lowest bend count, from the nearest height of the best run there. The heights of a
// column are kept as runs on which the length is one line (window_staircase below), so a column
// costs O(r^2 log h) exact comparisons for r runs and h distinct y-values. r is a handful on
// every polygon measured (at most 11), but no bound on it is proved yet, hence
// optimal_run_limit.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "detail/exact_sum.hpp"
#include "errors.hpp"
#include "route.hpp"
#include "slabs.hpp"

namespace orthowatch {

// Larger polygons get invalid_argument_error (the benchmark's largest size).
inline constexpr std::size_t optimal_vertex_limit = 10000000;

// A column whose heights fall into more runs than this gets invalid_argument_error instead of an
// unbounded running time: no bound on the runs is proved, and the most ever measured is 11.
inline constexpr std::size_t optimal_run_limit = 64;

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

// A run of the chain programme: the heights first..last (indices into the sorted heights) of one
// column that share a bend count and whose lengths lie on one line, and how they were reached:
// kept from the same height of the previous column, or moved there from the nearest height of
// the previous column's run `source`. Lengths are sums of constants and distances |y - y'|, so
// every line has slope -1, 0 or +1.
struct run_shape {
  std::uint32_t first, last;
  bool moved;
  std::uint32_t source;
};

struct chain_run {
  run_shape shape;
  int bends;
  exact_sum length;  // at heights[first]
  int slope;         // length(y) = length + slope * (y - heights[first])
};

// One height's best way in: (bends, exact length), its provenance and the slope of its line.
struct chain_candidate {
  int bends;
  exact_sum length;
  bool moved;
  std::uint32_t source;
  int slope;
};

inline bool cheaper(const chain_candidate& a, const chain_candidate& b) {
  if (a.bends != b.bends) return a.bends < b.bends;
  return compare(a.length, b.length) < 0;
}

inline bool same_provenance(const chain_candidate& a, const chain_candidate& b) {
  return a.moved == b.moved && (!a.moved || a.source == b.source);
}

// The staircase programme between the windows (see the file comment). Columns of the chain:
// 0 = {I_first}, 1..k = slabs first..first+k-1, k + 1 = {I_last}. Each column is a short list of
// runs (a handful on every polygon measured: tests/chain_structure.py), so a column costs a few
// exact comparisons per run plus a bisection where two candidates trade places.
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
    const std::size_t columns = count_ + 2;
    std::vector<chain_run> runs{first_column()};
    record(runs);
    for (std::size_t c = 1; c < columns; ++c) {
      const int step_bends = (c == 1 || c + 1 == columns) ? 1 : 2;
      runs = step(c, step_bends, runs);
      if (runs.size() > optimal_run_limit)
        throw invalid_argument_error(
            "algorithm 'optimal' stopped: the heights of column " + std::to_string(c) +
            " fall into " + std::to_string(runs.size()) + " runs, more than the " +
            std::to_string(optimal_run_limit) +
            " it allows (never seen before; please report this polygon)");
      record(runs);
    }
    // Lengths are linear on a run, so the best height of the last column is a run's end.
    std::uint32_t end = runs.front().shape.first;
    chain_candidate best = kept(runs.front(), end);
    for (const chain_run& r : runs)
      for (std::uint32_t i : {r.shape.first, r.shape.last}) {
        const chain_candidate c = kept(r, i);
        if (cheaper(c, best)) {
          best = c;
          end = i;
        }
      }
    return trace(end);
  }

 private:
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
  // The indices of the heights in column c's interval (its ends are heights, so it is nonempty).
  std::uint32_t lowest_index(std::size_t c) const {
    return static_cast<std::uint32_t>(
        std::lower_bound(heights_.begin(), heights_.end(), lo(c)) - heights_.begin());
  }
  std::uint32_t highest_index(std::size_t c) const {
    return static_cast<std::uint32_t>(
        std::upper_bound(heights_.begin(), heights_.end(), hi(c)) - heights_.begin() - 1);
  }

  chain_run first_column() const {
    return chain_run{{lowest_index(0), highest_index(0), false, 0}, 0, exact_sum{}, 0};
  }

  // run.length + slope * (heights[i] - heights[first]), exactly.
  exact_sum length_at(const chain_run& r, std::uint32_t i) const {
    exact_sum out = r.length;
    if (r.slope == 0 || i == r.shape.first) return out;
    exact_sum d;
    d.add_distance(heights_[r.shape.first], heights_[i]);
    const bool up = heights_[i] > heights_[r.shape.first];
    out.add_sum(d, (r.slope > 0) != up);  // the line rises towards i: add, else subtract
    return out;
  }

  chain_candidate kept(const chain_run& r, std::uint32_t i) const {
    return {r.bends, length_at(r, i), false, 0, r.slope};
  }

  // From the nearest height of source run r: its length there plus the distance.
  chain_candidate moved(const std::vector<chain_run>& prev, std::uint32_t source,
                        std::uint32_t i, int bends) const {
    const chain_run& r = prev[source];
    const std::uint32_t j = i < r.shape.first ? r.shape.first : i > r.shape.last ? r.shape.last : i;
    exact_sum length = length_at(r, j);
    length.add_distance(heights_[j], heights_[i]);
    const int slope = i < r.shape.first ? -1 : i > r.shape.last ? 1 : r.slope;
    return {bends, std::move(length), true, source, slope};
  }

  // Height i of the next column: kept from `keep` (if i is in a previous run) or moved from the
  // best run of the lowest bend count. Ties keep, then take the earlier source.
  chain_candidate best_at(const std::vector<chain_run>& prev, const chain_run* keep,
                          const std::vector<std::uint32_t>& sources, int moved_bends,
                          std::uint32_t i) const {
    chain_candidate best = moved(prev, sources.front(), i, moved_bends);
    for (std::size_t k = 1; k < sources.size(); ++k) {
      chain_candidate c = moved(prev, sources[k], i, moved_bends);
      if (cheaper(c, best)) best = std::move(c);
    }
    if (keep) {
      chain_candidate c = kept(*keep, i);
      if (!cheaper(best, c)) best = std::move(c);
    }
    return best;
  }

  std::vector<chain_run> step(std::size_t c, int step_bends, const std::vector<chain_run>& prev) {
    int lowest = std::numeric_limits<int>::max();
    for (const chain_run& r : prev) lowest = r.bends < lowest ? r.bends : lowest;
    std::vector<std::uint32_t> sources;
    for (std::uint32_t k = 0; k < prev.size(); ++k)
      if (prev[k].bends == lowest) sources.push_back(k);
    const std::uint32_t lo_i = lowest_index(c), hi_i = highest_index(c);
    // Within a segment between these cuts every candidate is one line: the kept run does not
    // change, nor does any height's side of any source run.
    std::vector<std::uint32_t> cuts{lo_i, hi_i + 1};
    for (const chain_run& r : prev)
      for (std::uint32_t e : {r.shape.first, r.shape.last + 1})
        if (lo_i < e && e <= hi_i) cuts.push_back(e);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    std::vector<chain_run> out;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const std::uint32_t a = cuts[k], b = cuts[k + 1] - 1;
      const chain_run* keep = nullptr;
      for (const chain_run& r : prev)
        if (r.shape.first <= a && b <= r.shape.last) keep = &r;
      const int moved_bends = lowest + step_bends;
      // Lines cross at most once each, so every candidate wins on one interval of the segment.
      for (std::uint32_t i = a; i <= b;) {
        chain_candidate here = best_at(prev, keep, sources, moved_bends, i);
        std::uint32_t last = i, high = b;
        while (last < high) {
          const std::uint32_t mid = last + (high - last + 1) / 2;
          if (same_provenance(best_at(prev, keep, sources, moved_bends, mid), here)) last = mid;
          else high = mid - 1;
        }
        append(out, i, last, std::move(here));
        i = last + 1;
      }
    }
    return out;
  }

  // Adds heights first..last with one line, joining the previous run when it continues it.
  void append(std::vector<chain_run>& out, std::uint32_t first, std::uint32_t last,
              chain_candidate c) const {
    if (!out.empty()) {
      chain_run& p = out.back();
      if (p.shape.last + 1 == first && p.bends == c.bends && p.shape.moved == c.moved &&
          (!c.moved || p.shape.source == c.source) && (p.slope == c.slope) &&
          compare(length_at(p, first), c.length) == 0) {
        p.shape.last = last;
        return;
      }
    }
    out.push_back(chain_run{{first, last, c.moved, c.source}, c.bends, std::move(c.length), c.slope});
  }

  void record(const std::vector<chain_run>& runs) {
    offsets_.push_back(shapes_.size());
    for (const chain_run& r : runs) shapes_.push_back(r.shape);
  }

  route trace(std::uint32_t end) const {
    const std::size_t columns = count_ + 2;
    std::vector<std::uint32_t> z(columns);
    z[columns - 1] = end;
    for (std::size_t c = columns - 1; c > 0; --c) {
      const run_shape& r = shape_holding(c, z[c]);
      const std::uint32_t i = z[c];
      if (!r.moved) {
        z[c - 1] = i;
        continue;
      }
      const run_shape& src = shapes_[offsets_[c - 1] + r.source];
      z[c - 1] = i < src.first ? src.first : i > src.last ? src.last : i;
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

  const run_shape& shape_holding(std::size_t c, std::uint32_t i) const {
    const std::size_t end = c + 1 < offsets_.size() ? offsets_[c + 1] : shapes_.size();
    std::size_t k = offsets_[c];
    while (k + 1 < end && shapes_[k].last < i) ++k;  // runs are sorted and cover the column
    return shapes_[k];
  }

  const slabs& s_;
  std::size_t first_, count_;
  std::vector<double> heights_;
  std::vector<run_shape> shapes_;     // every column's runs, for the trace back
  std::vector<std::size_t> offsets_;  // where each column's runs start in shapes_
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
