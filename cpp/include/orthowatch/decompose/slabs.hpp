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
// largest x. That is exactly "simple and x-monotone". Only when it fails do we pay O(n log n) to
// tell a self-intersection from a simple polygon that is not x-monotone.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "detail/bound_pair.hpp"
#include "../core/simplicity.hpp"
#include "../core/errors.hpp"
#include "../core/polygon.hpp"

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
// edge. The walk direction along the ring is a template parameter.
template <bool Forward>
struct chain_walk {
  const double* xy;
  std::size_t n;
  std::size_t at;  // vertex index of the current horizontal edge's left end

  std::size_t step(std::size_t i) const { return ahead<true>(i, 1); }
  std::size_t back2(std::size_t i) const {
    if constexpr (Forward) return i >= 2 ? i - 2 : i + n - 2;
    else return i + 2 >= n ? i + 2 - n : i + 2;
  }
  // The vertex k <= 3 places further along the chain. Without Wrap the caller knows that the
  // ring's end is not crossed (near_wrap is false), which saves a comparison per index.
  template <bool Wrap>
  std::size_t ahead(std::size_t i, std::size_t k) const {
    if constexpr (Forward) return Wrap && i + k >= n ? i + k - n : i + k;
    else return Wrap && i < k ? i + n - k : i - k;
  }
  // Whether ahead<false>(i, k) could be wrong for some k <= 3 (merge_position looks 3 ahead).
  bool near_wrap(std::size_t i) const {
    if constexpr (Forward) return i + 3 >= n;
    else return i < 3;
  }
  // Asks the cache for the vertex 64 places further along the chain. The merge's loads wait on
  // its own comparisons, so on rings larger than the cache the hardware prefetcher alone does not
  // run far enough ahead. The address is computed as an integer: it may lie outside the array,
  // which a prefetch ignores (it never faults) but a pointer may not point to.
  void prefetch_ahead(std::size_t i) const {
#if defined(__GNUC__) || defined(__clang__)
    constexpr std::uintptr_t distance = 64 * 2 * sizeof(double);
    const auto at = reinterpret_cast<std::uintptr_t>(xy + 2 * i);
    __builtin_prefetch(reinterpret_cast<const void*>(Forward ? at + distance : at - distance));
#else
    (void)i;
#endif
  }
  const double* x_at(std::size_t i) const { return xy + 2 * i; }
  const double* y_at(std::size_t i) const { return xy + 2 * i + 1; }
};

// Where both chains stand in the merge: their current horizontal edges and, loaded one step
// early, the next ones. With the next edges in registers, a step is a selection between values
// already there and the loads stay off the loop's critical dependency chain.
template <class Up, class Low>
struct merge_position {
  Up up;
  Low low;
  std::size_t up_next, low_next;  // left ends of the next horizontal edges (past the vertical)
  bound_pair h, x;                // heights of the current edges, x of their right ends
  bound_pair next_h, next_x;      // the same for the next edges

  // The edges `next` (the left end of a horizontal edge) and two further on.
  template <bool Wrap>
  void load_after(std::size_t u, std::size_t l, bound_pair& after_h, bound_pair& after_x) const {
    after_h = bound_pair::load(up.y_at(u), low.y_at(l));
    after_x = bound_pair::load(up.x_at(up.template ahead<Wrap>(u, 1)),
                               low.x_at(low.template ahead<Wrap>(l, 1)));
  }

  merge_position(Up u, Low l) : up(u), low(l) {
    up_next = up.template ahead<true>(up.at, 2);
    low_next = low.template ahead<true>(low.at, 2);
    load_after<true>(up.at, low.at, h, x);
    load_after<true>(up_next, low_next, next_h, next_x);
  }

  // Moves each chain whose `step` is set to its next edge. The edge after the next is loaded
  // either way (unconditional loads do not wait for the comparison that decides the step).
  template <bool Wrap>
  void advance(bound_mask step) {
    const int bits = step.bits();
    bound_pair after_h, after_x;
    load_after<Wrap>(up.template ahead<Wrap>(up_next, 2), low.template ahead<Wrap>(low_next, 2),
                     after_h, after_x);
    h = select(step, next_h, h);
    x = select(step, next_x, x);
    next_h = select(step, after_h, next_h);
    next_x = select(step, after_x, next_x);
    up_next = up.template ahead<Wrap>(up_next, static_cast<std::size_t>(bits << 1 & 2));
    low_next = low.template ahead<Wrap>(low_next, static_cast<std::size_t>(bits & 2));
    up.prefetch_ahead(up_next);
    low.prefetch_ahead(low_next);
  }
  std::size_t up_at() const { return up.back2(up_next); }
  std::size_t low_at() const { return low.back2(low_next); }
};

// The error of a failed merge step, found again with the checks in their documented order.
// `p` is taken by value: the merge's position must not have its address taken, or it would be
// kept in memory instead of registers.
template <class Position>
[[noreturn]] void reject_step(const ring& r, const Position p, double nx, bound_mask step) {
  const bool step_up = step.bits() & 1, step_low = step.bits() & 2;
  const bool up_back = step_up && !(p.next_x.up() > nx);
  const bool low_back = step_low && !(p.next_x.low() > nx);
  if (up_back || low_back)
    reject_not_monotone(r, up_back ? p.up.step(p.up_next) : p.low.step(p.low_next),
                        std::string("the ") + (up_back ? "upper" : "lower") +
                            " boundary chain turns back to the left");
  reject_not_monotone(r, step_up ? p.up_next : p.up_at(),
                      "the boundary chains meet at x = " + format_number(nx));
}

// The merge of the two chains by x (see for_each_slab). Which chain steps next is data-dependent
// and unpredictable, so both candidate steps are computed and selected without branches. The
// visitor is held by value and returned: a small visitor then lives in registers for the whole
// walk (through a reference, each of its stores to memory might alias its own state). It is
// called as visit(x_left, x_right, heights) with the slab's (hi, lo) as one bound_pair, so that
// a visitor working on pairs (paper_scan_state) takes the register as it is.
template <class Up, class Low, class Visit>
Visit merge_chains(const ring& r, Up up, Low low, Visit visit) {
  const double xmax = r.max_x();
  merge_position<Up, Low> p(up, low);
  double x = r[up.at].x;
  // Later columns are checked at the boundary before them (below), which also gives lo < hi.
  if (!(p.h.low() < p.h.up())) reject_not_monotone(r, up.at, "the boundary chains meet");
  for (;;) {
    const bound_pair other_x = swapped(p.x);
    const bound_pair nxs = min(p.x, other_x);  // both lanes equal to nx (up to the sign of 0)
    const double nx = nxs.up();                // ux < lx ? ux : lx
    visit(x, nx, p.h);
    if (nx == xmax) break;
    // The chains whose vertical edge is at nx step (ux <= lx is ux == nx).
    const bound_mask step = p.x <= other_x;
    // Past the vertical edge at nx each stepping chain must move right again, and the column
    // must still be one interval of positive length.
    const bound_mask back = step & not_greater(p.next_x, nxs);
    const bound_pair h_next = select(step, p.next_h, p.h);
    const double lo = p.h.low(), lo_next = h_next.low(), hi = p.h.up(), hi_next = h_next.up();
    const bool pinched = !((lo > lo_next ? lo : lo_next) < (hi < hi_next ? hi : hi_next));
    const bool turns_back = back.bits() != 0;
    if (turns_back | pinched) reject_step(r, p, nx, step);
    // Only near the ring's end (at most one chain crosses it, once) do indices need the wrap.
    const bool up_wraps = p.up.near_wrap(p.up_next), low_wraps = p.low.near_wrap(p.low_next);
    if (up_wraps | low_wraps) p.template advance<true>(step);
    else p.template advance<false>(step);
    x = nx;
  }
  // Both chains end at xmax; they must end at the two vertices of one vertical edge, or the ring
  // continues between them and some vertical line meets P more than once.
  const std::size_t up_end = up.step(p.up_at()), low_end = low.step(p.low_at());
  if (up.step(up_end) != low_end)
    reject_not_monotone(r, up.step(up_end),
                        "the vertical line at the rightmost x meets P more than once");
  return visit;
}

// for_each_slab's visitor, by reference (merge_chains copies what it is given), called with the
// heights as two doubles.
template <class Visit>
struct visit_by_reference {
  Visit* visit;
  void operator()(double x_left, double x_right, bound_pair h) const {
    (*visit)(x_left, x_right, h.low(), h.up());
  }
};

// for_each_slab with the visitor taken by value and returned, called as visit(x_left, x_right,
// (hi, lo)) (see merge_chains).
template <class Visit>
Visit walk_slabs(const ring& r, Visit visit) {
  const std::size_t n = r.size(), left = leftmost_edge(r);
  const std::size_t left_next = left + 1 == n ? 0 : left + 1;
  const double* xy = r.interleaved();
  if (r[left_next].y > r[left].y)  // upper chain runs forward along the ring
    return merge_chains(r, chain_walk<true>{xy, n, left_next}, chain_walk<false>{xy, n, left},
                        visit);
  return merge_chains(r, chain_walk<false>{xy, n, left}, chain_walk<true>{xy, n, left_next},
                      visit);
}

}  // namespace detail

// Validates that `r` is a simple x-monotone polygon and calls visit(x_left, x_right, lo, hi) for
// each slab from left to right. Throws not_monotone_error or invalid_polygon_error
// (self_intersection) naming the vertex; slabs already visited stay visited.
template <class Visit>
void for_each_slab(const ring& r, Visit&& visit) {
  detail::walk_slabs(r, detail::visit_by_reference<std::remove_reference_t<Visit>>{&visit});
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

// y-monotone iff exactly two horizontal edges are local extrema in y (for a simple polygon: one
// lowest and one highest chain end). Stops at the third, so most polygons are rejected after a
// few edges. Normalised rings alternate horizontal and vertical edges.
inline bool is_y_monotone(const ring& r) {
  const std::size_t n = r.size();
  std::size_t extrema = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const point a = r[i], b = r.at_cyclic(i + 1);
    if (a.y != b.y) continue;  // vertical edge
    const point before = r[(i + n - 1) % n], after = r.at_cyclic(i + 2);
    const bool comes_up = before.y < a.y, goes_up = after.y > b.y;
    if (comes_up != goes_up && ++extrema > 2) return false;
  }
  return extrema == 2;
}

}  // namespace orthowatch
