// SPDX-License-Identifier: MIT
// orthowatch — algorithm="paper": the seed paper's route for x-monotone orthogonal polygons,
// with the corrections that make it cover P. docs/paper-algorithm.md is the contract this file
// implements rule by rule; docs/paper-notes.md explains every deviation from the printed paper.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include "route.hpp"
#include "slabs.hpp"

namespace orthowatch {
namespace detail {

// A balanced sub-polygon: consecutive slabs whose closed intervals share the corridor [low, high].
struct balanced_group {
  std::size_t first_slab, last_slab;
  double low;   // m_g, the highest lower edge
  double high;  // M_g, the lowest upper edge
};

// Algorithm 1 with line 3 read as intended: a group ends when the next slab's closed interval does
// not meet the running corridor.
inline std::vector<balanced_group> balanced_groups(const slabs& s) {
  std::vector<balanced_group> groups;
  balanced_group g{0, 0, s.lo[0], s.hi[0]};
  for (std::size_t t = 1; t < s.size(); ++t) {
    if (s.hi[t] < g.low || s.lo[t] > g.high) {
      groups.push_back(g);
      g = {t, t, s.lo[t], s.hi[t]};
      continue;
    }
    g.last_slab = t;
    g.low = std::max(g.low, s.lo[t]);
    g.high = std::min(g.high, s.hi[t]);
  }
  groups.push_back(g);
  return groups;
}

// Algorithm 3: align heights minimising the total connector length.
inline std::vector<double> align_heights(const std::vector<balanced_group>& g) {
  const std::size_t k = g.size();
  std::vector<double> y(k);
  if (k == 1) {
    y[0] = g[0].high;  // the paper leaves k = 1 open; take the top of the corridor
    return y;
  }
  y[0] = g[0].high < g[1].high ? g[0].high : g[0].low;
  y[k - 1] = g[k - 1].high < g[k - 2].high ? g[k - 1].high : g[k - 1].low;
  for (std::size_t i = 1; i + 1 < k; ++i) {
    const bool peak = g[i - 1].high < g[i].high && g[i].high > g[i + 1].high;
    y[i] = peak ? g[i].low : g[i].high;
  }
  return y;
}

// The untrimmed path Pi and the arithmetic of positions along it.
class align_path {
 public:
  align_path(const slabs& s, const std::vector<balanced_group>& groups,
             const std::vector<double>& y) {
    pts_.reserve(2 * groups.size());
    ends_.reserve(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g) {
      pts_.push_back({s.x[groups[g].first_slab], y[g]});
      pts_.push_back({s.x[groups[g].last_slab + 1], y[g]});
      ends_.push_back(s.x[groups[g].last_slab + 1]);
    }
  }

  // A point on Pi: the smallest index of a segment (from vertex seg to seg + 1) that holds it.
  struct position {
    std::size_t seg;
    point at;
  };

  const std::vector<point>& points() const { return pts_; }
  std::size_t groups() const { return ends_.size(); }
  position first() const { return {0, pts_.front()}; }
  position last() const { return {pts_.size() - 2, pts_.back()}; }  // Pi has 2k >= 2 points

  // The point of Pi in column x nearest to height y (x within Pi's x-range).
  position attach(double x, double y) const {
    const std::size_t g = group_reaching(x);
    const double yg = pts_[2 * g].y;
    if (x < ends_[g] || g + 1 == groups()) return {2 * g, {x, yg}};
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

  // Pi from u to v (u not after v): u, the vertices strictly between, v.
  std::vector<point> forward(const position& u, const position& v) const {
    std::vector<point> out;
    out.reserve(v.seg - u.seg + 2);
    out.push_back(u.at);
    for (std::size_t i = u.seg + 1; i <= v.seg; ++i) out.push_back(pts_[i]);
    out.push_back(v.at);
    return out;
  }

 private:
  // The first group whose x-range reaches x.
  std::size_t group_reaching(double x) const {
    const auto it = std::lower_bound(ends_.begin(), ends_.end(), x);
    return static_cast<std::size_t>(std::min<std::ptrdiff_t>(it - ends_.begin(),
                                                             static_cast<std::ptrdiff_t>(ends_.size()) - 1));
  }
  position locate_on_column(std::size_t g, double x, double y) const {
    if (y == pts_[2 * g].y) return {2 * g, {x, y}};  // the right end of align g
    return {2 * g + 1, {x, y}};                     // on the connector
  }

  std::vector<point> pts_;
  std::vector<double> ends_;  // X_g^end for every group
};

// The float route T as a stretch [from, to] of Pi (section 5 of docs/paper-algorithm.md).
struct trimmed_stretch {
  align_path::position from, to;
};

// Algorithm 2 under "rect": the first slab from the left (right) whose upper edge is a local
// maximum or whose lower edge is a local minimum.
inline std::size_t left_extremal_slab(const slabs& s) {
  const std::size_t m = s.size();
  for (std::size_t t = 0; t + 1 < m; ++t)
    if (s.hi[t] >= s.hi[t + 1] || s.lo[t] <= s.lo[t + 1]) return t;
  return m - 1;
}

inline std::size_t right_extremal_slab(const slabs& s) {
  for (std::size_t t = s.size() - 1; t > 0; --t)
    if (s.hi[t] >= s.hi[t - 1] || s.lo[t] <= s.lo[t - 1]) return t;
  return 0;
}

inline trimmed_stretch trim(const slabs& s, const align_path& pi, visibility vis) {
  if (vis == visibility::axis) return {pi.first(), pi.last()};  // no sound cut exists in general
  const std::size_t k = pi.groups();
  const double a = s.x[left_extremal_slab(s) + 1];
  const double b = s.x[right_extremal_slab(s)];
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

// True when route x is better than y: fewer bends, then exactly shorter.
inline bool better(const route& x, const route& y) {
  if (x.bends() != y.bends()) return x.bends() < y.bends();
  return compare(x.exact_length(), y.exact_length()) < 0;
}

// Section 6: start at s, drop vertically onto Pi, then run along Pi so that T is traversed.
inline route fixed_route(const align_path& pi, const trimmed_stretch& t, point s) {
  const align_path::position p = pi.attach(s.x, s.y);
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

}  // namespace detail

// The paper's route for the x-monotone polygon with slabs `s`. `start`, if given, must lie on the
// boundary of P (checked by the caller).
inline route paper_route(const slabs& s, visibility vis, const std::optional<point>& start = {}) {
  const auto groups = detail::balanced_groups(s);
  const detail::align_path pi(s, groups, detail::align_heights(groups));
  const detail::trimmed_stretch t = detail::trim(s, pi, vis);
  if (start) return detail::fixed_route(pi, t, *start);
  return detail::normalised_route(pi.forward(t.from, t.to));
}

}  // namespace orthowatch
