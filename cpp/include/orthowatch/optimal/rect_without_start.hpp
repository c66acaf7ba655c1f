// SPDX-License-Identifier: MIT
// orthowatch — algorithm="optimal" for visibility "rect": a route with the fewest bends and, among
// those, the least length, over all routes (docs/theory/), without a start point (Theorem 1,
// Corollary 1).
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
// ends with a vertical segment), and |z_c - z_{c+1}| of length. window_staircase solves this
// chain exactly in O(k) for k columns (docs/theory/chain-programme-linear.md, Theorem 2), with
// exact lengths; so the whole solve is O(n) after the slab decomposition.
#pragma once

#include <cstddef>

#include "../core/route.hpp"
#include "../decompose/slabs.hpp"
#include "detail/chain_programme.hpp"
#include "detail/funnels.hpp"

namespace orthowatch {
namespace optimal {

// An optimal route (fewest bends, then least length) for a validated x-monotone polygon given by
// its slabs, under "rect", float variant.
inline route rect_without_start(const slabs& s) {
  const std::size_t a = detail::left_funnel_end(s), b = detail::right_funnel_end(s);
  if (a >= b) return detail::vertical_between_ends(s, s.x[b]);
  return detail::window_staircase(s, a, b - a, {s.x[a], s.lo.front(), s.hi.front()}).solve();
}

}  // namespace optimal
}  // namespace orthowatch
