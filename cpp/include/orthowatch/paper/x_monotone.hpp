// SPDX-License-Identifier: MIT
// orthowatch — algorithm="paper": the seed paper's route for x-monotone orthogonal polygons,
// with the corrections that make it cover P. docs/theory/paper-method.md is the contract this file
// implements rule by rule; docs/theory/paper-errata.md explains every deviation from the printed
// paper.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "../decompose/detail/bound_pair.hpp"
#include "../core/route.hpp"
#include "../decompose/slabs.hpp"

namespace orthowatch {
namespace detail {

// A balanced sub-polygon: consecutive slabs whose closed intervals share the corridor [low, high].
// The heights are in the lane order of a bound_pair (upper first), so that the scan stores its
// corridor register as it is.
struct balanced_group {
  double x_start, x_end;  // X_g^start, X_g^end
  double high;            // M_g, the lowest upper edge
  double low;             // m_g, the highest lower edge
};

// The groups found by the scan, in the scan's own buffer (no copy: on large inputs every fresh
// buffer costs page faults).
struct group_table {
  std::unique_ptr<balanced_group[]> slots;
  std::size_t count = 0;
  std::size_t size() const noexcept { return count; }
  const balanced_group& operator[](std::size_t i) const noexcept { return slots[i]; }
};

// One left-to-right pass over the slabs collecting everything the paper's method needs: the
// balanced groups (Algorithm 1) and the two trimming cuts (Algorithm 2 under "rect").
//
// Whether a slab opens a new group or moves the right cut is data-dependent and close to random,
// so the per-slab work is written as branch-free selections (bound_pair.hpp): the current group
// is always written to the slot at `closed` and that count advances only when a new group opens.
// A slab (hi, lo) and the corridor (high, low) are bound_pairs, so that each test of an upper
// against a lower value is one comparison of pairs.
//
// The state is trivially copyable and holds the group buffer by a plain pointer, so that the slab
// walk can keep all of it in registers (detail::walk_slabs takes its visitor by value).
struct paper_scan_state {
  balanced_group* slots;  // the first `closed` are finished groups
  std::size_t closed = 0;
  double x_start = 0, x_end = 0;  // the current group's X^start, X^end
  bound_pair corridor{};          // its (M_g, m_g): the lowest upper and the highest lower edge
  bound_pair prev{};              // the previous slab's (hi, lo)
  bool started = false, left_cut_found = false;
  double left_cut = 0, right_cut = 0;

  balanced_group current() const { return {x_start, x_end, corridor.up(), corridor.low()}; }

  // A slab [x_left, x_right] x [lo, hi] given as slab = (hi, lo).
  void operator()(double x_left, double x_right, bound_pair slab) {
    if (!started) {
      start(x_left, x_right, slab);
      return;
    }
    const bound_pair prev_hi_lo = combined(prev, slab), hi_prev_lo = combined(slab, prev);
    // Left cut: the first slab t with hi_t >= hi_{t+1} or lo_t <= lo_{t+1} (its upper edge a local
    // maximum or its lower edge a local minimum); a = x_{t+1}, the left end of this slab. Per
    // lane: hi <= prev_hi, prev_lo <= lo.
    if (!left_cut_found && (hi_prev_lo <= prev_hi_lo).bits() != 0) {
      left_cut_found = true;
      left_cut = x_left;
    }
    // Right cut: the last slab t with hi_t >= hi_{t-1} or lo_t <= lo_{t-1}; b = x_t. Per lane:
    // prev_hi <= hi, lo <= prev_lo.
    right_cut = select(either(prev_hi_lo <= hi_prev_lo), x_left, right_cut);
    // Algorithm 1, line 3 read as intended: a slab whose closed interval misses the corridor
    // starts a new group. Per lane: hi < low, high < lo.
    const bound_pair flipped = swapped(corridor);  // (low, high)
    const bound_mask opens = either(combined(slab, flipped) < combined(flipped, slab));
    slots[closed] = current();
    closed += static_cast<std::size_t>(opens.bits() & 1);
    // Otherwise the corridor narrows to (min(high, hi), max(low, lo)).
    const bound_pair narrowed = combined(min(corridor, slab), max(corridor, slab));
    corridor = select(opens, slab, narrowed);
    x_start = select(opens, x_left, x_start);
    x_end = x_right;
    prev = slab;
  }

 private:
  void start(double x_left, double x_right, bound_pair slab) {
    started = true;
    x_start = x_left;
    x_end = x_right;
    corridor = slab;
    right_cut = x_left;  // t = 0: b = x_0
    prev = slab;
  }
};

// The scan with its group buffer.
class paper_scan {
 public:
  // Slots are left uninitialised (balanced_group is trivial): only the used ones are touched.
  explicit paper_scan(std::size_t max_slabs)
      : slots_(new balanced_group[max_slabs + 1]), state_{slots_.get()} {}

  void operator()(double x_left, double x_right, double lo, double hi) {
    state_(x_left, x_right, bound_pair::of(hi, lo));
  }
  // All slabs of a ring, validating it (see for_each_slab).
  void scan_ring(const ring& r) { state_ = walk_slabs(r, state_); }

  // Closes the scan; returns the groups, and the cuts a and b through the arguments.
  group_table finish(double& left_cut, double& right_cut) {
    state_.slots[state_.closed] = state_.current();
    left_cut = state_.left_cut_found ? state_.left_cut : state_.x_end;  // t = m - 1: a = x_m
    right_cut = state_.right_cut;
    return {std::move(slots_), state_.closed + 1};
  }

 private:
  std::unique_ptr<balanced_group[]> slots_;
  paper_scan_state state_;
};

// Algorithm 3: the height of group i's align, minimising the total connector length.
inline double align_height(const group_table& g, std::size_t i) {
  const std::size_t k = g.size();
  if (k == 1) return g[0].high;  // the paper leaves k = 1 open; take the top of the corridor
  if (i == 0) return g[0].high < g[1].high ? g[0].high : g[0].low;
  if (i == k - 1) return g[k - 1].high < g[k - 2].high ? g[k - 1].high : g[k - 1].low;
  // A middle group: peaks are close to random, so no branch.
  const bool rises = g[i - 1].high < g[i].high, falls = g[i].high > g[i + 1].high;
  const bool peak = rises & falls;
  return select_if(peak, g[i].low, g[i].high);
}

// Algorithm 3 for all groups.
inline std::vector<double> align_heights(const group_table& g) {
  std::vector<double> y(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) y[i] = align_height(g, i);
  return y;
}

// A point on a polyline: the smallest index of a segment (from vertex seg to seg + 1) that holds
// it.
struct polyline_position {
  std::size_t seg;
  point at;
};

// The polyline `pts` from u to v (u not after v): u, the vertices strictly between, v.
inline std::vector<point> polyline_stretch(const std::vector<point>& pts,
                                           const polyline_position& u,
                                           const polyline_position& v) {
  std::vector<point> out;
  out.reserve(v.seg - u.seg + 2);
  out.push_back(u.at);
  for (std::size_t i = u.seg + 1; i <= v.seg; ++i) out.push_back(pts[i]);
  out.push_back(v.at);
  return out;
}

// The untrimmed polyline Pi and the arithmetic of positions along it.
class align_polyline {
 public:
  // The heights are found on the way (align_height), without a buffer of their own.
  explicit align_polyline(const group_table& groups) : groups_(&groups) {
    pts_.reserve(2 * groups.size());  // not resize: zero-filling first would be a second pass
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const double y = align_height(groups, g);
      pts_.push_back({groups[g].x_start, y});
      pts_.push_back({groups[g].x_end, y});
    }
  }

  using position = polyline_position;

  const std::vector<point>& points() const { return pts_; }
  std::size_t groups() const { return groups_->size(); }
  position first() const { return {0, pts_.front()}; }
  position last() const { return {pts_.size() - 2, pts_.back()}; }  // Pi has 2k >= 2 points

  // The point of Pi in column x nearest to height y (x within Pi's x-range).
  position attach(double x, double y) const {
    const std::size_t g = group_reaching(x);
    const double yg = pts_[2 * g].y;
    if (x < (*groups_)[g].x_end || g + 1 == groups()) return {2 * g, {x, yg}};
    const double yn = pts_[2 * g + 2].y;  // x is the connector column between g and g + 1
    const double clamped = std::clamp(y, std::min(yg, yn), std::max(yg, yn));
    return locate_on_column(g, x, clamped);
  }

  // Position of a point known to lie on group g's align (including its ends).
  position on_align(std::size_t g, double x) const {
    if (g > 0 && x == pts_[2 * g].x) return {2 * g - 1, pts_[2 * g]};
    return {2 * g, {x, pts_[2 * g].y}};
  }

  bool before(const position& u, const position& v) const {
    if (u.seg != v.seg) return u.seg < v.seg;
    const point a = pts_[u.seg], b = pts_[u.seg + 1];
    if (a.y == b.y) return a.x < b.x ? u.at.x < v.at.x : u.at.x > v.at.x;
    return a.y < b.y ? u.at.y < v.at.y : u.at.y > v.at.y;
  }

  // The same stretch as forward(u, v), made from Pi's own buffer (Pi is used up), and already
  // a normalised route: Pi's segments alternate between horizontal and vertical and none is
  // empty (a group starts because its slab misses the corridor holding the previous group's
  // height, so consecutive heights differ), so the only repeats are u or v coinciding with
  // the neighbouring vertex of Pi. This saves normalised_route's pass over the whole route.
  std::vector<point> take_normalised(const position& u, const position& v) && {
    const bool drop_u = u.seg < v.seg && u.at == pts_[u.seg + 1];
    const bool drop_v = u.seg < v.seg ? v.at == pts_[v.seg] : v.at == u.at;
    std::vector<point> out = std::move(pts_);
    out.resize(v.seg + 1);
    out[u.seg] = u.at;  // Pi's vertex u.seg is at or before u: replaced by u
    if (!drop_v) out.push_back(v.at);
    const std::size_t first = u.seg + (drop_u ? 1 : 0);
    if (first > 0) out.erase(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(first));
    return out;
  }

  // Pi from u to v (u not after v): u, the vertices strictly between, v.
  std::vector<point> forward(const position& u, const position& v) const {
    return polyline_stretch(pts_, u, v);
  }

 private:
  // The first group whose x-range reaches x.
  std::size_t group_reaching(double x) const {
    std::size_t lo = 0, hi = groups() - 1;  // the last group always reaches x
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if ((*groups_)[mid].x_end < x) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }
  position locate_on_column(std::size_t g, double x, double y) const {
    if (y == pts_[2 * g].y) return {2 * g, {x, y}};  // the right end of align g
    return {2 * g + 1, {x, y}};                     // on the connector
  }

  std::vector<point> pts_;
  const group_table* groups_;
};

// The float route T as a stretch [from, to] of Pi (section 5 of docs/theory/paper-method.md).
struct trimmed_stretch {
  align_polyline::position from, to;
};

// Algorithm 2, corrected (section 5 of docs/theory/paper-method.md). a and b are the paper's cuts.
inline trimmed_stretch trim(const align_polyline& pi, visibility vis, double a, double b) {
  if (vis == visibility::axis) return {pi.first(), pi.last()};  // no sound cut exists in general
  const std::size_t k = pi.groups();
  if (k == 1) {
    if (a <= b) return {pi.on_align(0, a), pi.on_align(0, b)};
    const auto p = pi.on_align(0, b);  // the funnels overlap in one slab: one point sees P
    return {p, p};
  }
  // The right funnel may reach into earlier groups; its slabs are seen only from the last align.
  const double b_last = std::max(b, pi.points()[2 * k - 2].x);
  return {pi.on_align(0, a), pi.on_align(k - 1, b_last)};
}

inline std::vector<point> reversed(std::vector<point> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

inline std::vector<point> joined(std::vector<point> a, const std::vector<point>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Section 6: start at s, drop vertically onto Pi, then run along Pi so that T is traversed.
inline route fixed_route(const align_polyline& pi, const trimmed_stretch& t, point s) {
  const align_polyline::position p = pi.attach(s.x, s.y);
  const std::vector<point> start{s};
  if (!pi.before(t.from, p))  // p at or before A
    return normalised_route(joined(start, pi.forward(p, t.to)));
  if (!pi.before(p, t.to))  // p at or after B
    return normalised_route(joined(start, reversed(pi.forward(t.from, p))));
  const std::vector<point> whole = pi.forward(t.from, t.to);
  const route via_a =
      normalised_route(joined(joined(start, reversed(pi.forward(t.from, p))), whole));
  const route via_b = normalised_route(joined(joined(start, pi.forward(p, t.to)), reversed(whole)));
  return better(via_b, via_a) ? via_b : via_a;
}

inline route paper_route_from_scan(paper_scan& scan, visibility vis,
                                   const std::optional<point>& start) {
  double a, b;
  const group_table groups = scan.finish(a, b);
  align_polyline pi(groups);
  const trimmed_stretch t = trim(pi, vis, a, b);
  if (start) return fixed_route(pi, t, *start);
  return route{std::move(pi).take_normalised(t.from, t.to)};
}

}  // namespace detail

namespace paper {

// The paper's route for a validated x-monotone polygon given by its slabs. `start`, if given, must
// lie on the boundary of P (the caller checks).
inline route x_monotone_route(const slabs& s, visibility vis,
                              const std::optional<point>& start = {}) {
  detail::paper_scan scan(s.size());
  for (std::size_t t = 0; t < s.size(); ++t) scan(s.x[t], s.x[t + 1], s.lo[t], s.hi[t]);
  return detail::paper_route_from_scan(scan, vis, start);
}

// The paper's route straight from a ring: validation, slabs and the scan in one pass, no slab
// arrays. Throws like decompose_x_monotone, then invalid_start_error for a bad start.
inline route x_monotone_route(const ring& r, visibility vis,
                              const std::optional<point>& start = {}) {
  detail::paper_scan scan(r.size() / 2);  // a ring of n vertices has at most n/2 - 1 slabs
  scan.scan_ring(r);
  if (start) check_start(r, *start);
  return detail::paper_route_from_scan(scan, vis, start);
}

}  // namespace paper
}  // namespace orthowatch
