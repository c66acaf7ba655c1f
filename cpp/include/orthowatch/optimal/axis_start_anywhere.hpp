// SPDX-License-Identifier: MIT
// orthowatch — algorithm="optimal" for visibility "axis" from any start point (fixed variant):
// the exact programme of docs/theory/axis-start-anywhere.md, Theorem 8.
//
// Starts on an end wall have Theorem 4's O(n) solver (axis_start_on_end_wall.hpp). For every other
// start no normal form is proved, so this programme searches every route (detail/grid_search.hpp,
// on the grid of Lemma 3), with Lemma 13 as the coverage test: a connected route with x-extent
// [a, b] covers iff the slabs left of a and right of b nest and it meets four horizontal watch
// segments (two heights per end, each within the reach of its chord). The set met is a 4-bit
// mask.
//
// Cost: O(S log S) for the S states reached, at most 256 per grid point per pair of ends:
// polynomial, not near-linear. The search gives up with invalid_argument_error after
// `axis_start_anywhere_max_steps` steps; a reached state costs about 40 bytes until its pair is
// done.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../core/route.hpp"
#include "../decompose/slabs.hpp"
#include "axis_start_on_end_wall.hpp"
#include "detail/grid_search.hpp"
#include "detail/step_limit.hpp"

namespace orthowatch {

namespace optimal {
// The most steps (states reached) the fixed-variant "axis" programme may take.
inline constexpr std::size_t axis_start_anywhere_max_steps = std::size_t{1} << 22;
}  // namespace optimal

namespace detail {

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

// Lemma 13's coverage test for one pair of ends: the watch segments met, as a bit mask.
class watch_coverage {
 public:
  watch_coverage(const start_grid& g, std::vector<grid_watch> watch)
      : g_(g), watch_(std::move(watch)) {}
  std::uint64_t ids() const { return std::uint64_t{1} << watch_.size(); }
  std::uint32_t none() const { return 0; }
  std::uint32_t after(std::uint32_t m, std::size_t i, std::size_t v) const {
    for (std::size_t w = 0; w < watch_.size(); ++w)
      if (watch_[w].height == v && watch_[w].from <= g_.x[i] && g_.x[i] <= watch_[w].to)
        m |= 1u << w;
    return m;
  }
  bool complete(std::uint32_t m) const { return m + 1 == ids(); }

 private:
  const start_grid& g_;
  std::vector<grid_watch> watch_;
};

}  // namespace detail

namespace optimal {

// An optimal route (fewest bends, then least length) under "axis" that starts at `start`, a
// point of P, for a validated x-monotone polygon given by its slabs
// (docs/theory/axis-start-anywhere.md, Theorem 8 in general; Theorem 4's O(n) solver for a start on
// an end wall). Throws invalid_argument_error once the programme has taken `max_steps` steps.
inline route axis_start_anywhere(const slabs& s, point start,
                                std::size_t max_steps = axis_start_anywhere_max_steps) {
  if (std::optional<route> on_wall = axis_start_on_end_wall(s, start)) return std::move(*on_wall);
  return detail::best_route_over_ends(
      s, start, max_steps, detail::axis_start_anywhere_limit,
      [&](const detail::start_grid& g, detail::step_budget& budget, std::size_t ia,
          std::size_t ib) {
        budget.spend(ib - ia + 1);  // the watch segments' scans read up to this many slabs
        return detail::watch_coverage(g, detail::grid_watch_segments(s, g, ia, ib));
      });
}

}  // namespace optimal
}  // namespace orthowatch
