// SPDX-License-Identifier: MIT
// orthowatch — O(n log n) simplicity test for normalised orthogonal rings.
//
// Used to classify a polygon that fails the O(n) x-monotone test: if two non-adjacent edges meet,
// the polygon is not simple (self-intersection); otherwise it is simple but not x-monotone. It
// works for any orthogonal ring, not only x-monotone ones.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "errors.hpp"
#include "polygon.hpp"

namespace orthowatch::detail {

// Two edges (by index: edge i of a ring runs from vertex i to vertex i+1) that share a point
// although they are not neighbours on one ring, and the shared point. The rings are indices into
// the list of rings searched (one ring, or the outer ring and the holes).
struct edge_contact {
  std::size_t edge_a;
  std::size_t edge_b;
  point where;
  std::size_t ring_a = 0, ring_b = 0;
};

struct axis_segment {
  double fixed;   // y of a horizontal edge, x of a vertical one
  double lo, hi;  // extent along the other axis
  std::size_t edge;
  std::size_t ring = 0;
};

inline bool edges_adjacent(std::size_t a, std::size_t b, std::size_t n) {
  return (a + 1) % n == b || (b + 1) % n == a;
}

inline bool edges_adjacent(const axis_segment& a, const axis_segment& b,
                           const std::vector<std::size_t>& ring_sizes) {
  return a.ring == b.ring && edges_adjacent(a.edge, b.edge, ring_sizes[a.ring]);
}

// Collinear edges on the same line that overlap or touch. Consecutive edges are never collinear in
// a normalised ring, so any contact between two of them is a defect.
inline std::optional<edge_contact> collinear_contact(std::vector<axis_segment> segs,
                                                     bool horizontal) {
  std::sort(segs.begin(), segs.end(), [](const axis_segment& a, const axis_segment& b) {
    return a.fixed != b.fixed ? a.fixed < b.fixed : a.lo < b.lo;
  });
  std::size_t i = 0;
  while (i < segs.size()) {
    std::size_t far = i;  // the segment reaching furthest on this line so far
    std::size_t j = i + 1;
    for (; j < segs.size() && segs[j].fixed == segs[i].fixed; ++j) {
      if (segs[j].lo <= segs[far].hi) {
        const double at = segs[j].lo;
        const point p = horizontal ? point{at, segs[j].fixed} : point{segs[j].fixed, at};
        return edge_contact{segs[far].edge, segs[j].edge, p, segs[far].ring, segs[j].ring};
      }
      if (segs[j].hi > segs[far].hi) far = j;
    }
    i = j;
  }
  return std::nullopt;
}

// Horizontal against vertical edges by a left-to-right sweep over x with the active horizontals
// ordered by y; closed segments, so touching counts.
inline std::optional<edge_contact> crossing_contact(const std::vector<axis_segment>& hs,
                                                    const std::vector<axis_segment>& vs,
                                                    const std::vector<std::size_t>& ring_sizes) {
  enum kind { insert = 0, query = 1, erase = 2 };
  struct event {
    double x;
    int k;
    std::size_t idx;
  };
  std::vector<event> events;
  events.reserve(2 * hs.size() + vs.size());
  for (std::size_t i = 0; i < hs.size(); ++i) {
    events.push_back({hs[i].lo, insert, i});
    events.push_back({hs[i].hi, erase, i});
  }
  for (std::size_t i = 0; i < vs.size(); ++i) events.push_back({vs[i].fixed, query, i});
  std::sort(events.begin(), events.end(), [](const event& a, const event& b) {
    return a.x != b.x ? a.x < b.x : a.k < b.k;
  });
  std::set<std::pair<double, std::size_t>> active;  // (y, index into hs)
  for (const event& e : events) {
    if (e.k == insert) {
      active.insert({hs[e.idx].fixed, e.idx});
    } else if (e.k == erase) {
      active.erase({hs[e.idx].fixed, e.idx});
    } else {
      const axis_segment& v = vs[e.idx];
      // At most two active horizontals are the vertical edge's neighbours; skip those.
      for (auto it = active.lower_bound({v.lo, 0}); it != active.end() && it->first <= v.hi;
           ++it) {
        const axis_segment& h = hs[it->second];
        if (edges_adjacent(h, v, ring_sizes)) continue;
        return edge_contact{h.edge, v.edge, point{v.fixed, h.fixed}, h.ring, v.ring};
      }
    }
  }
  return std::nullopt;
}

// The first contact found between two edges of the rings that are not neighbours on one ring, or
// nothing if every ring is simple and no two rings meet. One sweep over all edges.
inline std::optional<edge_contact> find_contact(const std::vector<const ring*>& rings) {
  std::size_t total = 0;
  std::vector<std::size_t> sizes;
  for (const ring* r : rings) {
    sizes.push_back(r->size());
    total += r->size();
  }
  std::vector<axis_segment> hs, vs;
  hs.reserve(total / 2 + 1);
  vs.reserve(total / 2 + 1);
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const ring& r = *rings[k];
    for (std::size_t i = 0; i < r.size(); ++i) {
      const point a = r[i], b = r.at_cyclic(i + 1);
      if (a.y == b.y)
        hs.push_back({a.y, std::min(a.x, b.x), std::max(a.x, b.x), i, k});
      else
        vs.push_back({a.x, std::min(a.y, b.y), std::max(a.y, b.y), i, k});
    }
  }
  if (auto c = collinear_contact(hs, true)) return c;
  if (auto c = collinear_contact(vs, false)) return c;
  return crossing_contact(hs, vs, sizes);
}

// The first contact found between two non-adjacent edges, or nothing if the ring is simple.
inline std::optional<edge_contact> find_self_contact(const ring& r) { return find_contact({&r}); }

// The vertex to name for a contact: an endpoint of either edge that lies at the contact point
// (a vertex touching another edge), else the first vertex of the later edge.
inline std::size_t contact_vertex(const ring& r, const edge_contact& c) {
  const std::size_t n = r.size();
  for (std::size_t e : {c.edge_a, c.edge_b})
    for (std::size_t v : {e, (e + 1) % n})
      if (r[v] == c.where) return v;
  return std::max(c.edge_a, c.edge_b);
}

inline invalid_polygon_error self_intersection_error(const ring& r, const edge_contact& c) {
  const std::size_t n = r.size();
  const std::size_t v = contact_vertex(r, c);
  auto edge_text = [&](std::size_t e) {
    return std::to_string(r.input_index(e)) + "-" + std::to_string(r.input_index((e + 1) % n));
  };
  return invalid_polygon_error(
      defect::self_intersection, r.input_index(v),
      "polygon is not simple: edge " + edge_text(c.edge_a) + " meets edge " + edge_text(c.edge_b) +
          " at " + format_point(c.where) + " (vertex " + std::to_string(r.input_index(v)) + ")");
}

}  // namespace orthowatch::detail

namespace orthowatch {

// Throws invalid_polygon_error (defect::self_intersection, naming the caller's vertex) unless the
// normalised orthogonal ring is simple. O(n log n).
inline void check_simple(const ring& r) {
  if (auto contact = detail::find_self_contact(r)) throw detail::self_intersection_error(r, *contact);
}

}  // namespace orthowatch
