// SPDX-License-Identifier: MIT
// orthowatch — polygons with holes (docs/definitions.md): the public input type polygon_view (the
// caller's rings, read in place), the validated polygon, and its exact checks.
//
// P is the closed region of the outer ring minus the open interiors of the holes. Rings are
// numbered as in a GeoJSON Polygon: ring 0 is the outer ring, ring k the k-th hole. Every ring
// must be a simple orthogonal ring; every hole must lie inside the outer ring, outside every other
// hole, and touch neither the outer ring nor another hole (not even at a point: P would not be
// simple there). Then P is the closure of its interior, and each hole is a separate component of
// the plane minus P.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "errors.hpp"
#include "polygon.hpp"
#include "simplicity.hpp"

namespace orthowatch {

// One ring of the caller's: n interleaved x, y doubles, only read.
struct ring_view {
  const double* xy = nullptr;
  std::size_t n = 0;
};

// The caller's polygon: the outer ring and the holes, each a view of the caller's memory (no
// copy). Either orientation for every ring; no closing repeat of the first vertex needed.
struct polygon_view {
  ring_view outer;
  std::vector<ring_view> holes;

  polygon_view() = default;
  polygon_view(const double* xy, std::size_t n) : outer{xy, n} {}  // a polygon without holes
  polygon_view(ring_view outer_ring, std::vector<ring_view> hole_rings)
      : outer(outer_ring), holes(std::move(hole_rings)) {}
};

// A polygon whose rings are normalised (ring::from_xy); check_polygon validates the rest.
class polygon {
 public:
  // A polygon without holes (the ring is copied: a view stays a view of the same memory).
  polygon(ring outer) { rings_.push_back(std::move(outer)); }  // NOLINT: implicit on purpose

  // Normalises every ring; an error names the ring (invalid_polygon_error::ring()) and the
  // vertex in the caller's ring.
  static polygon from_view(const polygon_view& v);

  const ring& outer() const noexcept { return rings_[0]; }
  bool has_holes() const noexcept { return rings_.size() > 1; }
  std::size_t hole_count() const noexcept { return rings_.size() - 1; }
  // Ring k: 0 the outer ring, k >= 1 the k-th hole.
  std::size_t ring_count() const noexcept { return rings_.size(); }
  const ring& ring_at(std::size_t k) const noexcept { return rings_[k]; }
  std::size_t vertex_count() const noexcept {
    std::size_t n = 0;
    for (const ring& r : rings_) n += r.size();
    return n;
  }
  std::vector<const ring*> ring_pointers() const {
    std::vector<const ring*> out;
    for (const ring& r : rings_) out.push_back(&r);
    return out;
  }

 private:
  polygon() = default;
  std::vector<ring> rings_;
};

namespace detail {

inline std::string ring_name(std::size_t k) {
  return k == 0 ? "the outer ring" : "hole " + std::to_string(k);
}

// An error of ring k's own, said of that ring: the outer ring's messages are unchanged.
inline invalid_polygon_error in_ring(const invalid_polygon_error& e, std::size_t k) {
  if (k == 0) return e;
  return invalid_polygon_error(e.which(), e.vertex(),
                               "hole " + std::to_string(k) + " (ring " + std::to_string(k) +
                                   "): " + e.what(),
                               k);
}

// Even-odd: is p, which is on no edge of r, inside r?
inline bool strictly_inside(const ring& r, point p) {
  bool inside = false;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const point a = r[i], b = r.at_cyclic(i + 1);
    if (a.x == b.x && a.x > p.x && std::min(a.y, b.y) <= p.y && p.y < std::max(a.y, b.y))
      inside = !inside;
  }
  return inside;
}

struct box {
  double x_min, x_max, y_min, y_max;
  bool contains(point p) const {
    return x_min <= p.x && p.x <= x_max && y_min <= p.y && p.y <= y_max;
  }
};

inline box bounding_box(const ring& r) {
  box b{r[0].x, r[0].x, r[0].y, r[0].y};
  for (std::size_t i = 1; i < r.size(); ++i) {
    b.x_min = std::min(b.x_min, r[i].x);
    b.x_max = std::max(b.x_max, r[i].x);
    b.y_min = std::min(b.y_min, r[i].y);
    b.y_max = std::max(b.y_max, r[i].y);
  }
  return b;
}

inline invalid_polygon_error rings_touch_error(const polygon& p, const edge_contact& c) {
  const std::size_t hole = std::max(c.ring_a, c.ring_b), other = std::min(c.ring_a, c.ring_b);
  const ring& h = p.ring_at(hole);
  const std::size_t edge = hole == c.ring_b ? c.edge_b : c.edge_a;
  std::size_t v = edge;  // a vertex of the hole at the contact, else its edge's first vertex
  for (std::size_t w : {edge, (edge + 1) % h.size()})
    if (h[w] == c.where) v = w;
  return invalid_polygon_error(
      defect::rings_touch, h.input_index(v),
      "hole " + std::to_string(hole) + " (ring " + std::to_string(hole) + ") meets " +
          ring_name(other) + " at " + format_point(c.where) + " (vertex " +
          std::to_string(h.input_index(v)) + " of the hole); holes must not touch the outer " +
          "ring or each other",
      hole);
}

inline invalid_polygon_error hole_outside_error(std::size_t hole, const ring& h,
                                                std::optional<std::size_t> inside_hole) {
  const std::string where = inside_hole ? "lies inside hole " + std::to_string(*inside_hole)
                                        : "is not inside the outer ring";
  return invalid_polygon_error(defect::hole_outside, h.input_index(0),
                               "hole " + std::to_string(hole) + " (ring " + std::to_string(hole) +
                                   ") " + where + " (vertex 0 " + format_point(h[0]) + ")",
                               hole);
}

}  // namespace detail

inline polygon polygon::from_view(const polygon_view& v) {
  polygon p;
  p.rings_.reserve(1 + v.holes.size());
  p.rings_.push_back(ring::from_xy(v.outer.xy, v.outer.n));
  for (std::size_t k = 0; k < v.holes.size(); ++k) {
    try {
      p.rings_.push_back(ring::from_xy(v.holes[k].xy, v.holes[k].n));
    } catch (const invalid_polygon_error& e) {
      throw detail::in_ring(e, k + 1);
    }
  }
  return p;
}

// Throws invalid_polygon_error unless p is valid (the header comment): a ring that is not simple
// (self_intersection), a hole meeting another ring (rings_touch), a hole outside the outer ring
// or inside another hole (hole_outside). O(n log n + h n) for n vertices and h holes.
inline void check_polygon(const polygon& p) {
  if (!p.has_holes()) {
    check_simple(p.outer());
    return;
  }
  if (auto c = detail::find_contact(p.ring_pointers())) {
    if (c->ring_a == c->ring_b)
      throw detail::in_ring(detail::self_intersection_error(p.ring_at(c->ring_a), *c), c->ring_a);
    throw detail::rings_touch_error(p, *c);
  }
  // No two rings meet, so a hole's vertex 0 is inside a ring iff the whole hole is.
  std::vector<detail::box> boxes;
  for (std::size_t k = 0; k < p.ring_count(); ++k) boxes.push_back(detail::bounding_box(p.ring_at(k)));
  for (std::size_t k = 1; k < p.ring_count(); ++k) {
    const point v = p.ring_at(k)[0];
    if (!boxes[0].contains(v) || !detail::strictly_inside(p.outer(), v))
      throw detail::hole_outside_error(k, p.ring_at(k), std::nullopt);
    for (std::size_t j = 1; j < p.ring_count(); ++j)
      if (j != k && boxes[j].contains(v) && detail::strictly_inside(p.ring_at(j), v))
        throw detail::hole_outside_error(k, p.ring_at(k), j);
  }
}

// True when q lies on the boundary of P: on an edge of any ring.
inline bool on_boundary(const polygon& p, point q) {
  for (std::size_t k = 0; k < p.ring_count(); ++k)
    if (on_boundary(p.ring_at(k), q)) return true;
  return false;
}

// Throws invalid_start_error unless q is a finite point of P: in the closed outer region and in
// the open interior of no hole.
inline void check_in_polygon(const polygon& p, point q) {
  check_in_polygon(p.outer(), q);
  for (std::size_t k = 1; k < p.ring_count(); ++k) {
    const ring& h = p.ring_at(k);
    if (!on_boundary(h, q) && detail::strictly_inside(h, q))
      throw invalid_start_error("start point " + detail::format_point(q) +
                                " is not in the polygon (it is inside hole " + std::to_string(k) +
                                ")");
  }
}

namespace detail {

// P with x and y swapped, every ring a view of `storage` (one buffer per ring).
inline polygon transposed_polygon(const polygon& p, std::vector<std::vector<double>>& storage) {
  storage.resize(p.ring_count());
  polygon_view v;
  for (std::size_t k = 0; k < p.ring_count(); ++k) {
    const ring& r = p.ring_at(k);
    storage[k].resize(2 * r.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
      storage[k][2 * i] = r[i].y;
      storage[k][2 * i + 1] = r[i].x;
    }
    const ring_view swapped{storage[k].data(), r.size()};
    if (k == 0) v.outer = swapped;
    else v.holes.push_back(swapped);
  }
  return polygon::from_view(v);
}

}  // namespace detail

}  // namespace orthowatch
