// SPDX-License-Identifier: MIT
// orthowatch — x-monotone validation and the vertical slab decomposition.
//
// For an x-monotone orthogonal polygon with distinct vertex x-coordinates x_0 < ... < x_m, slab t
// is the rectangle [x_t, x_{t+1}] x [lo_t, hi_t] between the lower and the upper boundary chain.
// These are the rectangles of the vertical decomposition (the paper's R_1..R_m).
//
// Validation is one O(n) walk: from the leftmost vertical edge, walk the upper and the lower chain
// (each must move right on every horizontal edge) and merge them by x, requiring the upper chain
// strictly above the lower one at every x in between and both to end on one vertical edge at the
// largest x. That is exactly "simple and x-monotone". Only when it fails do we pay O(n log n) to tell a self-intersection from a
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

// The leftmost vertical edge, as the index of its first vertex. The ring's first vertex with the
// smallest x has its vertical neighbour at the same x; if more vertices lie on that line the chain
// walk finds a chain turning back to the left.
inline std::size_t leftmost_edge(const ring& r) {
  const std::size_t n = r.size(), first = r.leftmost_vertex();
  const double xmin = r[first].x;
  return (first == 0 && r[n - 1].x == xmin) ? n - 1 : first;
}

// One boundary chain walked from the leftmost edge, standing at the left end of a horizontal
// edge. The walk direction along the ring is a template parameter, so a step is one conditional
// wrap.
template <bool Forward>
struct chain_walk {
  const double* xy;
  std::size_t n;
  std::size_t at;  // vertex index of the current horizontal edge's left end

  std::size_t step(std::size_t i) const {
    if constexpr (Forward) return i + 1 == n ? 0 : i + 1;
    else return i == 0 ? n - 1 : i - 1;
  }
  std::size_t step2(std::size_t i) const {
    if constexpr (Forward) return i + 2 >= n ? i + 2 - n : i + 2;
    else return i >= 2 ? i - 2 : i + n - 2;
  }
  double x(std::size_t i) const { return xy[2 * i]; }
  double y(std::size_t i) const { return xy[2 * i + 1]; }
};

// The merge of the two chains by x (see for_each_slab). Which chain steps next is data-dependent
// and unpredictable, so both candidate steps are computed and selected without branches.
template <class Up, class Low, class Visit>
void merge_chains(const ring& r, Up up, Low low, Visit& visit) {
  const double xmax = r.max_x();
  double x = r[up.at].x;
  double uh = up.y(up.at), lh = low.y(low.at);
  double ux = up.x(up.step(up.at)), lx = low.x(low.step(low.at));
  for (;;) {
    if (!(lh < uh)) reject_not_monotone(r, up.at, "the boundary chains meet");
    const double nx = ux < lx ? ux : lx;
    visit(x, nx, lh, uh);
    if (nx == xmax) break;
    // Candidate next horizontal edges of both chains, past the vertical edge at nx.
    const std::size_t u2 = up.step2(up.at), l2 = low.step2(low.at);
    const double u2h = up.y(u2), u2x = up.x(up.step(u2));
    const double l2h = low.y(l2), l2x = low.x(low.step(l2));
    const bool step_up = ux == nx, step_low = lx == nx;
    const bool up_back = step_up & !(u2x > nx), low_back = step_low & !(l2x > nx);
    if (up_back | low_back)
      reject_not_monotone(r, up_back ? up.step(u2) : low.step(l2),
                          std::string("the ") + (up_back ? "upper" : "lower") +
                              " boundary chain turns back to the left");
    const double uh_next = step_up ? u2h : uh, lh_next = step_low ? l2h : lh;
    // At the boundary the column must still be one interval of positive length.
    if (!((lh > lh_next ? lh : lh_next) < (uh < uh_next ? uh : uh_next)))
      reject_not_monotone(r, step_up ? u2 : up.at,
                          "the boundary chains meet at x = " + format_number(nx));
    up.at = step_up ? u2 : up.at;
    low.at = step_low ? l2 : low.at;
    ux = step_up ? u2x : ux;
    lx = step_low ? l2x : lx;
    uh = uh_next;
    lh = lh_next;
    x = nx;
  }
  // Both chains end at xmax; they must end at the two vertices of one vertical edge, or the ring
  // continues between them and some vertical line meets P more than once.
  const std::size_t up_end = up.step(up.at), low_end = low.step(low.at);
  if (up.step(up_end) != low_end)
    reject_not_monotone(r, up.step(up_end),
                        "the vertical line at the rightmost x meets P more than once");
}

}  // namespace detail

// Validates that `r` is a simple x-monotone polygon and calls visit(x_left, x_right, lo, hi) for
// each slab from left to right. Throws not_monotone_error or invalid_polygon_error
// (self_intersection) naming the vertex; slabs already visited stay visited.
template <class Visit>
void for_each_slab(const ring& r, Visit&& visit) {
  const std::size_t n = r.size(), left = detail::leftmost_edge(r);
  const std::size_t left_next = left + 1 == n ? 0 : left + 1;
  const double* xy = r.interleaved();
  if (r[left_next].y > r[left].y)  // upper chain runs forward along the ring
    detail::merge_chains(r, detail::chain_walk<true>{xy, n, left_next},
                         detail::chain_walk<false>{xy, n, left}, visit);
  else
    detail::merge_chains(r, detail::chain_walk<false>{xy, n, left},
                         detail::chain_walk<true>{xy, n, left_next}, visit);
}

// Validates `r` (see for_each_slab) and returns its slabs as arrays.
inline slabs decompose_x_monotone(const ring& r) {
  slabs s;
  s.x.reserve(r.size() / 2);
  s.lo.reserve(r.size() / 2);
  s.hi.reserve(r.size() / 2);
  bool first = true;
  for_each_slab(r, [&](double x_left, double x_right, double lo, double hi) {
    if (first) s.x.push_back(x_left);
    first = false;
    s.x.push_back(x_right);
    s.lo.push_back(lo);
    s.hi.push_back(hi);
  });
  return s;
}

}  // namespace orthowatch
