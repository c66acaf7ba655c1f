// SPDX-License-Identifier: MIT
// orthowatch — the region of P seen from a route, as orthogonal polygons (no CGAL here).
//
// Derivation (docs/theory/exact-verification.md has it in full). Write V(s) for the points of P
// seen from a route segment s, and use the vertical decomposition D_v (cells bounded above and
// below by polygon edges) and the horizontal decomposition D_h (the same with x and y exchanged).
// - "axis", s horizontal at height y: q is seen iff its vertical chord meets s or its horizontal
//   chord does. The vertical chords through the points of s are, up to the chords on cut lines
//   (which have zero area), the cells of D_v that s runs through, clipped to s's x-range; the
//   horizontal chord through s is a segment. So V(s) = union of those clipped cells, up to a set
//   of zero area.
// - "axis", s vertical: the same with D_h.
// - "rect": for q and s, the point of s nearest to q coordinate-wise (q clamped onto s) gives the
//   smallest rectangle R(q, p), contained in every other, so V(s) = V_chord(s) ∪ V(a) ∪ V(b) for
//   the end points a, b of s, where V_chord(s) is the axis region above (q with x inside s's
//   x-range sees (q.x, y) through a vertical segment) and V(p) for a point p is the union of its
//   four quadrant staircases: in the north-east quadrant q is seen iff every column between p.x
//   and q.x is inside P from p.y up to q.y, i.e. q.y <= min of the tops of the D_v cells met by
//   the ray from p going right just above p.y.
// The seen region V' built here is contained in the true seen region V and differs from it by a set
// of zero area only. Since the unseen part of P is relatively open in P (the seen set is closed),
// it is empty iff it has zero area, so P minus V' with regularised Boolean operations decides
// coverage exactly.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "../decompose/vertical.hpp"
#include "../core/errors.hpp"
#include "../core/interrupt.hpp"
#include "../core/polygon.hpp"
#include "../core/polygon_with_holes.hpp"
#include "../core/route.hpp"

namespace orthowatch {

// A closed axis-parallel rectangle [x_min, x_max] x [y_min, y_max] of positive area.
struct rectangle {
  double x_min, x_max, y_min, y_max;
};

namespace detail {

inline point transposed(point p) { return {p.y, p.x}; }

// The seen region in one decomposition's frame (for D_h everything is transposed), as rectangles.
class seen_region_builder {
 public:
  seen_region_builder(const vertical_decomposition& d, bool transposed_frame)
      : d_(d), transposed_(transposed_frame) {}

  // Cells along the horizontal segment from (x1, y) to (x2, y), x1 < x2, starting in `start`;
  // nothing when the segment leaves P.
  std::optional<std::vector<std::size_t>> cells_along(std::size_t start, double x2,
                                                       double y) const {
    std::vector<std::size_t> run{start};
    while (d_.cells()[run.back()].x_right < x2) {
      auto next = d_.neighbour_at(run.back(), true, y, true);
      if (!next) next = d_.neighbour_at(run.back(), true, y, false);
      if (!next) return std::nullopt;
      run.push_back(*next);
    }
    return run;
  }

  // The vertical chords through the points of the segment [x1, x2] x {y} that runs through the
  // chain of cells `run`: those cells clipped to [x1, x2].
  void add_chords(const std::vector<std::size_t>& run, double x1, double x2,
                  std::vector<rectangle>& out) const {
    for (std::size_t c : run) {
      const cell& k = d_.cells()[c];
      emit({std::max(k.x_left, x1), std::min(k.x_right, x2), k.y_bottom, k.y_top}, out);
    }
  }

  // The quadrant staircase of p: the cells met by the ray from p (going right or left, just above
  // or below p.y) in `start`'s direction, each clipped to the running minimum extent: the
  // rectangles between consecutive cell sides and from p.y to that extent.
  void add_staircase(point p, std::size_t start, bool rightwards, bool upwards,
                     std::vector<rectangle>& out) const {
    double reach = upwards ? d_.cells()[start].y_top : d_.cells()[start].y_bottom;
    double near = p.x;
    for (std::optional<std::size_t> c = start; c;
         c = d_.neighbour_at(*c, rightwards, p.y, upwards)) {
      const cell& k = d_.cells()[*c];
      reach = upwards ? std::min(reach, k.y_top) : std::max(reach, k.y_bottom);
      const double far = rightwards ? k.x_right : k.x_left;
      emit({std::min(near, far), std::max(near, far), std::min(p.y, reach), std::max(p.y, reach)},
           out);
      near = far;
    }
  }

 private:
  void emit(rectangle r, std::vector<rectangle>& out) const {
    if (!(r.x_min < r.x_max) || !(r.y_min < r.y_max)) return;  // zero area
    if (transposed_) r = {r.y_min, r.y_max, r.x_min, r.x_max};
    out.push_back(r);
  }

  const vertical_decomposition& d_;
  bool transposed_;
};

}  // namespace detail

// Computes the seen region V' (see the header comment) of `route` in the valid polygon `p`
// (check_polygon; a ring converts) under `model`, as a list of rectangles inside P whose union is V'. Throws
// invalid_route_error when the route is empty, not finite, has a diagonal segment or leaves P.
class seen_region {
 public:
  seen_region(const polygon& p, std::vector<point> route, visibility model)
      : route_(std::move(route)), vertical_(p), horizontal_(transposed(p)) {
    check_route_shape();
    build(model);
  }

  // Rectangles whose union is V'; each lies in P.
  const std::vector<rectangle>& rectangles() const { return rectangles_; }
  const vertical_decomposition& vertical() const { return vertical_; }

 private:
  static vertical_decomposition transposed(const polygon& p) {
    std::vector<std::vector<double>> storage;
    return vertical_decomposition(detail::transposed_polygon(p, storage));
  }

  void check_route_shape() const {
    if (route_.empty()) throw invalid_route_error(invalid_route_error::no_point, "route has no points");
    for (std::size_t i = 0; i < route_.size(); ++i) {
      if (!std::isfinite(route_[i].x) || !std::isfinite(route_[i].y))
        throw invalid_route_error(i, "route point " + std::to_string(i) +
                                         " has a non-finite coordinate");
      if (i > 0 && route_[i - 1].x != route_[i].x && route_[i - 1].y != route_[i].y)
        throw invalid_route_error(i, "route segment from point " + std::to_string(i - 1) + " " +
                                         detail::format_point(route_[i - 1]) + " to point " +
                                         std::to_string(i) + " " +
                                         detail::format_point(route_[i]) + " is not axis-parallel");
    }
  }

  // A stretch of the route on one line, in the frame of the decomposition that walks along it:
  // from.x <= to.x, from.y == to.y (in the frame). `route_index` is the last route point of
  // its segment (for errors).
  struct piece {
    std::size_t route_index;
    point from, to;
    bool in_horizontal_frame;
  };

  // The route's segments of positive length, each in its frame.
  std::vector<piece> segments() const {
    std::vector<piece> out;
    for (std::size_t i = 0; i + 1 < route_.size(); ++i) {
      point a = route_[i], b = route_[i + 1];
      if (a == b) continue;
      const bool vertical = a.x == b.x;
      if (vertical) {
        a = detail::transposed(a);
        b = detail::transposed(b);
      }
      if (b.x < a.x) std::swap(a, b);
      out.push_back({i + 1, a, b, vertical});
    }
    return out;
  }

  // The segments merged into maximal stretches per line where they overlap or touch: the seen
  // set of a set is the union of its points' seen sets, so a stretch sees what its segments
  // see. Repeated points, collinear runs, U-turns and a route driven over and over collapse
  // here, so that the geometry below grows with the distinct stretches, not the route's points.
  static std::vector<piece> stretches(std::vector<piece> pieces) {
    std::sort(pieces.begin(), pieces.end(), [](const piece& a, const piece& b) {
      if (a.in_horizontal_frame != b.in_horizontal_frame) return a.in_horizontal_frame;
      if (a.from.y != b.from.y) return a.from.y < b.from.y;
      return a.from.x < b.from.x;
    });
    std::vector<piece> out;
    for (const piece& p : pieces) {
      if (!out.empty() && out.back().in_horizontal_frame == p.in_horizontal_frame &&
          out.back().from.y == p.from.y && p.from.x <= out.back().to.x) {
        out.back().to.x = std::max(out.back().to.x, p.to.x);
        continue;
      }
      out.push_back(p);
    }
    return out;
  }

  // The cells of the decomposition along each piece, or the first piece (in `pieces`' order)
  // that leaves P.
  struct walked {
    std::vector<std::vector<std::size_t>> runs;
    std::optional<std::size_t> leaving;
  };
  walked walk(const std::vector<piece>& pieces) const {
    std::vector<vertical_decomposition::query> qv, qh;
    for (const piece& p : pieces) {
      auto& q = p.in_horizontal_frame ? qh : qv;
      q.push_back({p.from.x, p.from.y, true, true});
      q.push_back({p.from.x, p.from.y, true, false});
    }
    const auto found_v = vertical_.locate(qv), found_h = horizontal_.locate(qh);
    const detail::seen_region_builder in_v(vertical_, false), in_h(horizontal_, true);
    walked out;
    std::size_t iv = 0, ih = 0;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      const piece& p = pieces[k];
      const auto& found = p.in_horizontal_frame ? found_h : found_v;
      std::size_t& at = p.in_horizontal_frame ? ih : iv;
      const std::optional<std::size_t> start = found[at] ? found[at] : found[at + 1];
      at += 2;
      std::optional<std::vector<std::size_t>> run;
      if (start) run = (p.in_horizontal_frame ? in_h : in_v).cells_along(*start, p.to.x, p.from.y);
      if (!run) {
        out.leaving = k;
        return out;
      }
      out.runs.push_back(std::move(*run));
    }
    return out;
  }

  // The points whose quadrant staircases the "rect" region needs, with the quadrants needed
  // (0 NE, 1 SE, 2 NW, 3 SW): the ends of the stretches, or the route's one point. A quadrant
  // that contains the direction of a stretch leaving the point is redundant: for q in it, if q
  // is within the stretch's extent the stretch's chord region sees q; beyond, its far end sees
  // q through a smaller rectangle. A point inside a stretch needs none (the clamping argument).
  std::vector<std::pair<point, std::array<bool, 4>>> corner_points(
      const std::vector<piece>& stretches) const {
    std::vector<std::pair<point, std::array<bool, 4>>> out;
    if (stretches.empty()) {
      out.push_back({route_.front(), {true, true, true, true}});
      return out;
    }
    for (const piece& p : stretches) {
      point a = p.from, b = p.to;
      if (p.in_horizontal_frame) {
        a = detail::transposed(a);
        b = detail::transposed(b);
      }
      out.push_back({a, quadrants_away_from(a, b)});
      out.push_back({b, quadrants_away_from(b, a)});
    }
    auto before = [](const auto& u, const auto& v) {
      return u.first.x != v.first.x ? u.first.x < v.first.x : u.first.y < v.first.y;
    };
    std::sort(out.begin(), out.end(), before);
    std::vector<std::pair<point, std::array<bool, 4>>> merged;
    for (const auto& e : out) {
      if (!merged.empty() && merged.back().first == e.first) {
        for (int q = 0; q < 4; ++q) merged.back().second[q] &= e.second[q];
        continue;
      }
      merged.push_back(e);
    }
    return merged;
  }

  static std::array<bool, 4> quadrants_away_from(point p, point to) {
    std::array<bool, 4> q{true, true, true, true};
    if (to.x > p.x) q[0] = q[1] = false;
    if (to.x < p.x) q[2] = q[3] = false;
    if (to.y > p.y) q[0] = q[2] = false;
    if (to.y < p.y) q[1] = q[3] = false;
    return q;
  }

  void build(visibility model) {
    const std::vector<piece> merged = stretches(segments());
    const walked along = walk(merged);
    if (along.leaving) throw leaves(first_leaving_segment());
    const detail::seen_region_builder in_v(vertical_, false), in_h(horizontal_, true);
    for (std::size_t k = 0; k < merged.size(); ++k) {
      const piece& p = merged[k];
      (p.in_horizontal_frame ? in_h : in_v).add_chords(along.runs[k], p.from.x, p.to.x,
                                                       rectangles_);
      detail::poll_interrupt(along.runs[k].size());
    }
    const auto corners = corner_points(merged);
    std::vector<vertical_decomposition::query> qv;
    for (const auto& [p, needed] : corners)
      for (bool right : {true, false})
        for (bool up : {true, false}) qv.push_back({p.x, p.y, right, up});
    const auto found_v = vertical_.locate(qv);
    std::size_t iv = 0;
    for (const auto& [p, needed] : corners) {
      bool inside = false;
      for (int quadrant = 0; quadrant < 4; ++quadrant, ++iv) {
        if (!found_v[iv]) continue;
        inside = true;
        if (model == visibility::rect && needed[quadrant])
          in_v.add_staircase(p, *found_v[iv], quadrant < 2, quadrant % 2 == 0, rectangles_);
      }
      if (!inside) throw leaves(merged.empty() ? 0 : first_leaving_segment());
      detail::poll_interrupt(4);
    }
  }

  // The route point to name when the route leaves P: the last point of its first segment that
  // leaves (the segments one by one, in route order: only on this error path).
  std::size_t first_leaving_segment() const {
    const std::vector<piece> each = segments();
    const walked along = walk(each);
    return along.leaving ? each[*along.leaving].route_index : 0;
  }

  invalid_route_error leaves(std::size_t i) const {
    return invalid_route_error(i, "route leaves the polygon at point " + std::to_string(i) + " " +
                                      detail::format_point(route_[i]) +
                                      (i > 0 ? " or on the segment before it" : ""));
  }

  std::vector<point> route_;
  vertical_decomposition vertical_, horizontal_;
  std::vector<rectangle> rectangles_;
};

}  // namespace orthowatch
