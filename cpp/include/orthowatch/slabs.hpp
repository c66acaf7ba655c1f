// SPDX-License-Identifier: MIT
// orthowatch — x-monotone validation and the vertical slab decomposition.
//
// For an x-monotone orthogonal polygon with distinct vertex x-coordinates x_0 < ... < x_m, slab t
// is the rectangle [x_t, x_{t+1}] x [lo_t, hi_t] between the lower and the upper boundary chain.
// These are the rectangles of the vertical decomposition (the paper's R_1..R_m).
//
// Validation is one O(n) walk: find the leftmost and rightmost vertical edges, walk the upper and
// the lower chain between them (each must move right on every horizontal edge) and merge them by x,
// requiring the upper chain strictly above the lower one at every x in between. That is exactly
// "simple and x-monotone". Only when it fails do we pay O(n log n) to tell a self-intersection from a
// simple polygon that is not x-monotone.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "detail/simplicity.hpp"
#include "errors.hpp"
#include "polygon.hpp"

namespace orthowatch {

struct slabs {
  std::vector<double> x;   // m + 1 strictly increasing slab boundaries
  std::vector<double> lo;  // m lower heights
  std::vector<double> hi;  // m upper heights, hi[t] > lo[t]
  std::size_t size() const noexcept { return lo.size(); }
};

namespace detail {

[[noreturn]] inline void reject_not_monotone(const ring& r, std::size_t vertex,
                                             const std::string& reason) {
  if (auto contact = find_self_contact(r)) throw self_intersection_error(r, *contact);
  const std::size_t v = r.input_index(vertex);
  throw not_monotone_error(v, "polygon is not x-monotone: " + reason + " (vertex " +
                                  std::to_string(v) + " " + format_point(r[vertex]) + ")");
}

// The leftmost vertical edge (as the index of its first vertex), after checking that the extreme
// x-coordinates each carry exactly one vertical edge.
inline std::size_t leftmost_edge(const ring& r, double& xmin, double& xmax) {
  const std::size_t n = r.size();
  xmin = r[0].x;
  xmax = r[0].x;
  for (std::size_t i = 1; i < n; ++i) {
    const double x = r[i].x;
    if (x < xmin) xmin = x;
    if (x > xmax) xmax = x;
  }
  std::size_t count_min = 0, count_max = 0, first = n;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = r[i].x;
    if (x == xmin) {
      if (++count_min > 2)
        reject_not_monotone(r, i, "the vertical line at the leftmost x meets P more than once");
      if (first == n) first = i;
    }
    if (x == xmax && ++count_max > 2)
      reject_not_monotone(r, i, "the vertical line at the rightmost x meets P more than once");
  }
  // Vertices at xmin come in pairs joined by a vertical edge, so exactly two are adjacent.
  return (first == 0 && r[n - 1].x == xmin) ? n - 1 : first;
}

// A cursor on one boundary chain, standing at the left end of a horizontal edge.
struct chain_cursor {
  const ring* r;
  std::size_t at;  // vertex index of the edge's left end
  int step;        // +1 or -1 along the ring
  double height() const { return (*r)[at].y; }
  std::size_t next(std::size_t i) const {
    const std::size_t n = r->size();
    return step > 0 ? (i + 1 == n ? 0 : i + 1) : (i == 0 ? n - 1 : i - 1);
  }
  double end_x() const { return (*r)[next(at)].x; }
};

// Moves the cursor over the vertical edge at its edge's right end to the next horizontal edge.
inline void advance(chain_cursor& c, const char* chain_name) {
  const std::size_t corner = c.next(c.at);
  c.at = c.next(corner);
  const std::size_t end = c.next(c.at);
  if (!((*c.r)[end].x > (*c.r)[c.at].x))
    reject_not_monotone(*c.r, end,
                        std::string("the ") + chain_name + " boundary chain turns back to the left");
}

}  // namespace detail

// Validates that `r` is a simple x-monotone polygon and returns its slabs. Throws
// not_monotone_error or invalid_polygon_error (self_intersection) naming the vertex.
inline slabs decompose_x_monotone(const ring& r) {
  double xmin, xmax;
  const std::size_t a = detail::leftmost_edge(r, xmin, xmax);
  const std::size_t b = (a + 1) % r.size();
  detail::chain_cursor upper{&r, b, +1}, lower{&r, a, -1};
  if (r[b].y < r[a].y) {
    upper = {&r, a, -1};
    lower = {&r, b, +1};
  }
  slabs s;
  s.x.reserve(r.size() / 2);
  s.lo.reserve(r.size() / 2);
  s.hi.reserve(r.size() / 2);
  s.x.push_back(xmin);
  for (;;) {
    const double uh = upper.height(), lh = lower.height();
    if (!(lh < uh))
      detail::reject_not_monotone(r, upper.at, "the boundary chains meet between the extreme edges");
    const double ux = upper.end_x(), lx = lower.end_x();
    const double next_x = std::min(ux, lx);
    s.lo.push_back(lh);
    s.hi.push_back(uh);
    s.x.push_back(next_x);
    if (next_x == xmax) break;
    if (ux == next_x) detail::advance(upper, "upper");
    if (lx == next_x) detail::advance(lower, "lower");
    // At the boundary both chains may step; the column there must still be one open interval.
    const double top_low = std::min(uh, upper.height()), bottom_high = std::max(lh, lower.height());
    if (!(bottom_high < top_low))
      detail::reject_not_monotone(r, upper.at, "the boundary chains meet at x = " +
                                                   detail::format_number(next_x));
  }
  return s;
}

}  // namespace orthowatch
