// SPDX-License-Identifier: MIT
// orthowatch — the funnel ends A and B of an x-monotone polygon's slabs (docs/theory/,
// Corollary 1), the vertical segment that is optimal when A >= B, and the mirror image in x that
// turns every right-hand case into a left-hand one.
#pragma once

#include <cstddef>

#include "../../core/route.hpp"
#include "../../decompose/slabs.hpp"

namespace orthowatch {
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

// P mirrored in x (x -> -x, exact), so that U_R becomes U_L.
inline slabs mirrored(const slabs& s) {
  slabs m;
  m.x.assign(s.x.rbegin(), s.x.rend());
  for (double& x : m.x) x = -x;
  m.lo.assign(s.lo.rbegin(), s.lo.rend());
  m.hi.assign(s.hi.rbegin(), s.hi.rend());
  return m;
}

inline route mirrored(route r) {
  for (point& p : r.points) p.x = -p.x;
  return r;  // a reflection keeps every turn a turn: the route stays normalised
}


}  // namespace detail
}  // namespace orthowatch
