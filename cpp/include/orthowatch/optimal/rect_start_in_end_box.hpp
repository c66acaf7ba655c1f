// SPDX-License-Identifier: MIT
// orthowatch — algorithm="optimal" for visibility "rect" from a start point that sees all of P
// on one side of it (docs/theory/rect-start-in-box.md, Theorem 3), in O(n).
//
//
// Theorem 3: a start point s in U_L = [x_min, A] x I_first sees every point of P left of it, and
// an optimal route from s is a staircase to the right: the same chain with the virtual first
// column {s.y} at x = s.x (or, when s.x >= B, one vertical segment from s into I_last). A start
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>

#include "../core/route.hpp"
#include "../decompose/slabs.hpp"
#include "detail/chain_programme.hpp"
#include "detail/funnels.hpp"

namespace orthowatch {
namespace detail {

// Does the start lie in U_L = [x_min, A] x I_first (it then sees all of P left of it)?
inline bool in_left_box(const slabs& s, point start) {
  return start.x <= s.x[left_funnel_end(s)] && s.lo.front() <= start.y &&
         start.y <= s.hi.front();
}

// In U_R = [B, x_max] x I_last (it then sees all of P right of it)?
inline bool in_right_box(const slabs& s, point start) {
  return start.x >= s.x[right_funnel_end(s)] && s.lo.back() <= start.y && start.y <= s.hi.back();
}

// Theorem 3 for a start in U_L: past B, one vertical segment from the start into I_last (or
// the start alone); otherwise the chain from {start.y} at start.x to {I_last} at B.
inline route optimal_from_left_box(const slabs& s, point start) {
  const std::size_t b = right_funnel_end(s);
  if (start.x >= s.x[b]) {
    const double to = std::clamp(start.y, s.lo.back(), s.hi.back());
    return normalised_route({start, point{start.x, to}});
  }
  // The slab holding the start's x (the first with x[j] <= start.x < x[j + 1]).
  const std::size_t j =
      static_cast<std::size_t>(std::upper_bound(s.x.begin(), s.x.end(), start.x) - s.x.begin()) - 1;
  return window_staircase(s, j, b - j, {start.x, start.y, start.y}).solve();
}

}  // namespace detail

namespace optimal {

// An optimal route from `start` (fixed variant) under "rect" if the start sees all of P on one
// side of it, that is lies in U_L = [x_min, A] x I_first or in U_R = [B, x_max] x I_last
// (docs/theory/rect-start-in-box.md, Theorem 3); std::nullopt for other starts, for which nothing
// is proved yet. The start must be a point of P (check_start checks that it is on the boundary).
inline std::optional<route> rect_start_in_end_box(const slabs& s, point start) {
  if (detail::in_left_box(s, start)) return detail::optimal_from_left_box(s, start);
  if (!detail::in_right_box(s, start)) return std::nullopt;
  // The mirror image puts the start in U_L.
  return detail::mirrored(detail::optimal_from_left_box(detail::mirrored(s), {-start.x, start.y}));
}

}  // namespace optimal
}  // namespace orthowatch
