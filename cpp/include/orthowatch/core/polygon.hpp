// SPDX-License-Identifier: MIT
// orthowatch — polygon input: normalisation and orthogonality (docs/definitions.md).
//
// A `ring` is the caller's vertex list after removing repeated consecutive vertices and collinear
// middle vertices. When the input needs no change the ring is a view of the caller's memory (no
// copy); otherwise it owns the normalised vertices and remembers each one's input index, so that
// every later error can name the vertex the caller knows.
#pragma once

#include <cmath>
#include <cstddef>
#include <algorithm>
#include <cstdio>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <string>
#include <utility>
#include <vector>

#include "errors.hpp"

namespace orthowatch {

struct point {
  double x;
  double y;
};

inline bool operator==(const point& a, const point& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const point& a, const point& b) { return !(a == b); }

namespace detail {

inline std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string format_point(point p) {
  return "(" + format_number(p.x) + ", " + format_number(p.y) + ")";
}

// Orientation of the edge from a to b. `zero` is a repeated vertex, `diagonal` an error.
enum class edge_kind { zero, horizontal, vertical, diagonal };

inline edge_kind classify_edge(point a, point b) {
  const bool same_x = a.x == b.x, same_y = a.y == b.y;
  if (same_x && same_y) return edge_kind::zero;
  if (same_y) return edge_kind::horizontal;
  if (same_x) return edge_kind::vertical;
  return edge_kind::diagonal;
}

// Sign of the step from a to b along its axis (+1 or -1); a != b, edge axis-parallel. Both
// comparisons are evaluated (`|`, not `||`): on a route the direction is close to random.
inline int step_sign(point a, point b) {
  return ((a.x < b.x) | (a.y < b.y)) ? 1 : -1;
}

}  // namespace detail

// A normalised orthogonal ring: at least 4 vertices, no repeated consecutive vertices, edges
// alternately horizontal and vertical (so no collinear middle vertex).
class ring {
 public:
  ring() = default;
  ring(ring&&) noexcept = default;  // moving a std::vector keeps its buffer, so xy_ stays valid
  ring& operator=(ring&&) noexcept = default;
  // A copy of a view is a view of the same memory; a copy of an owning ring owns a copy.
  ring(const ring& other)
      : xy_(other.xy_), size_(other.size_), owned_(other.owned_),
        input_index_(other.input_index_), leftmost_(other.leftmost_), max_x_(other.max_x_) {
    if (!owned_.empty()) xy_ = owned_.data();
  }
  ring& operator=(const ring& other) {
    if (this != &other) *this = ring(other);
    return *this;
  }

  std::size_t size() const noexcept { return size_; }
  point operator[](std::size_t i) const noexcept { return {xy_[2 * i], xy_[2 * i + 1]}; }
  point at_cyclic(std::size_t i) const noexcept { return (*this)[i % size_]; }
  const double* interleaved() const noexcept { return xy_; }  // x0, y0, x1, y1, ...
  // Index in the caller's input of normalised vertex i.
  std::size_t input_index(std::size_t i) const noexcept {
    return input_index_.empty() ? i : input_index_[i];
  }
  bool is_view() const noexcept { return owned_.empty(); }
  // The first vertex with the smallest x, and the largest x.
  std::size_t leftmost_vertex() const noexcept { return leftmost_; }
  double max_x() const noexcept { return max_x_; }

  // Normalises `n` interleaved (x, y) pairs. Throws invalid_polygon_error for fewer than 4
  // vertices, non-finite coordinates, diagonal edges and zero-width spikes.
  static ring from_xy(const double* xy, std::size_t n);

 private:
  const double* xy_ = nullptr;
  std::size_t size_ = 0;
  std::vector<double> owned_;
  std::vector<std::size_t> input_index_;
  std::size_t leftmost_ = 0;
  double max_x_ = 0;

  void find_extremes();
  void set_extremes(double min_x, double max_x);
};

namespace detail {

inline invalid_polygon_error too_few(std::size_t count, bool after_normalisation) {
  return invalid_polygon_error(
      defect::too_few_vertices, invalid_polygon_error::no_vertex,
      "polygon has " + std::to_string(count) +
          (after_normalisation ? " distinct non-collinear vertices" : " vertices") +
          "; an orthogonal polygon needs at least 4");
}

// Detailed pass over the raw input: throws for non-finite coordinates and diagonal edges (naming
// the first offending vertex) and tells whether the input already is a normalised ring.
inline bool check_raw_input_detailed(const double* xy, std::size_t n) {
  auto at = [xy](std::size_t i) { return point{xy[2 * i], xy[2 * i + 1]}; };
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(xy[2 * i]) || !std::isfinite(xy[2 * i + 1]))
      throw invalid_polygon_error(defect::non_finite, i,
                                  "vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  bool already_normal = true;
  edge_kind prev = classify_edge(at(n - 1), at(0));
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1 == n ? 0 : i + 1;
    const edge_kind k = classify_edge(at(i), at(j));
    if (k == edge_kind::diagonal)
      throw invalid_polygon_error(
          defect::not_axis_parallel, i,
          "edge from vertex " + std::to_string(i) + " " + format_point(at(i)) + " to vertex " +
              std::to_string(j) + " " + format_point(at(j)) + " is not axis-parallel");
    if (k == edge_kind::zero || k == prev) already_normal = false;
    prev = k;
  }
  return already_normal;
}

// The common case in one branch-free pass: every coordinate finite and every edge non-zero,
// axis-parallel and of the other orientation than the previous one. Anything else goes to the
// detailed pass, which names the defect. The same pass finds the smallest and largest x.
//
// In the interleaved array a = x0 y0 x1 y1 ..., a clean ring whose edge 0 is horizontal has
// a[k] == a[k+2] exactly for k = 1, 2 (mod 4) (y0 == y1, x1 == x2, ...) and a[k] != a[k+2] for
// k = 0, 3 (mod 4); with edge 0 vertical the pattern is the opposite.
struct clean_scan {
  bool clean;
  double min_x, max_x;
};

inline bool finite_difference_zero(double v) { return v - v == 0.0; }  // false for inf and NaN

// Edges n-2 and n-1 close the ring; edge n-2 has the orientation of edge 0 (n even).
inline bool closing_edges_clean(const double* a, std::size_t n, bool first_horizontal) {
  const std::size_t len = 2 * n;
  const double xa = a[len - 4], ya = a[len - 3], xb = a[len - 2], yb = a[len - 1];
  // Bitwise on bools, without branches; the calls are evaluated first (clang's -Wall warns on
  // a call as an operand of a bitwise operator on bools).
  const bool finite_xa = finite_difference_zero(xa), finite_ya = finite_difference_zero(ya),
             finite_xb = finite_difference_zero(xb), finite_yb = finite_difference_zero(yb);
  return finite_xa & finite_ya & finite_xb & finite_yb & ((ya == yb) == first_horizontal) &
         ((xa == xb) != first_horizontal) & ((yb == a[1]) != first_horizontal) &
         ((xb == a[0]) == first_horizontal);
}

inline clean_scan scan_clean_ring(const double* a, std::size_t n) {
  if (n % 2 != 0) return {false, 0, 0};  // alternating edges come in pairs
  const bool fh = a[1] == a[3];
  const std::size_t len = 2 * n;
  std::size_t k = 0;
#if defined(__SSE2__)
  // Lanes (a[k], a[k+1]) against (a[k+2], a[k+3]) and (a[k+4], a[k+5]), two vertices at a time.
  // Every test accumulates in registers and is read once at the end: `mismatch` collects the
  // lanes whose equality differs from the expected pattern (all ones there); lane 0 of the
  // extremes holds x, lane 1 y.
  //
  // Finiteness needs no test of its own. In the pattern every coordinate is expected equal to a
  // neighbour's (x along its vertical edge, y along its horizontal one), and a NaN equals
  // nothing, so a NaN is a mismatch. An infinity is its lane's minimum or maximum (min and max
  // keep -inf and +inf whatever the order), so finite extremes mean finite coordinates.
  const __m128d expect_ab = fh ? _mm_castsi128_pd(_mm_set_epi64x(-1, 0))   // y equal, x not
                               : _mm_castsi128_pd(_mm_set_epi64x(0, -1));  // x equal, y not
  const __m128d expect_bc =  // the next edge has the other axis
      _mm_xor_pd(expect_ab, _mm_castsi128_pd(_mm_set1_epi64x(-1)));
  __m128d mismatch = _mm_setzero_pd();
  __m128d lo = _mm_loadu_pd(a), hi = lo;
  auto two_vertices = [&](const double* p, __m128d& lo_acc, __m128d& hi_acc) {
    const __m128d A = _mm_loadu_pd(p), B = _mm_loadu_pd(p + 2), C = _mm_loadu_pd(p + 4);
    mismatch = _mm_or_pd(mismatch, _mm_or_pd(_mm_xor_pd(_mm_cmpeq_pd(A, B), expect_ab),
                                             _mm_xor_pd(_mm_cmpeq_pd(B, C), expect_bc)));
    lo_acc = _mm_min_pd(lo_acc, _mm_min_pd(A, B));
    hi_acc = _mm_max_pd(hi_acc, _mm_max_pd(A, B));
  };
  // Four vertices per step into two pairs of extremes: each min/max chain then waits for one
  // comparison per four vertices, not per two. (Which of -0 and +0 an extreme keeps depends on
  // the order; the extremes are only ever compared, never reported.)
  __m128d lo2 = lo, hi2 = hi;
  for (; k + 9 < len; k += 8) {
    two_vertices(a + k, lo, hi);
    two_vertices(a + k + 4, lo2, hi2);
  }
  for (; k + 5 < len; k += 4) two_vertices(a + k, lo, hi);
  lo = _mm_min_pd(lo, lo2);
  hi = _mm_max_pd(hi, hi2);
  double min_x = _mm_cvtsd_f64(lo), max_x = _mm_cvtsd_f64(hi);  // lane 0 holds the x values
  // v - v is +0 (no bits set) exactly for finite v, NaN otherwise.
  const __m128i finite_bits = _mm_castpd_si128(_mm_or_pd(_mm_sub_pd(lo, lo), _mm_sub_pd(hi, hi)));
  bool ok = _mm_movemask_pd(mismatch) == 0 &&
            _mm_movemask_epi8(_mm_cmpeq_epi8(finite_bits, _mm_setzero_si128())) == 0xFFFF;
#else
  bool ok = true;
  double min_x = a[0], max_x = a[0];
  for (; k + 5 < len; k += 4) {
    ok &= finite_difference_zero(a[k]) & finite_difference_zero(a[k + 1]) &
          finite_difference_zero(a[k + 2]) & finite_difference_zero(a[k + 3]) &
          ((a[k + 1] == a[k + 3]) == fh) & ((a[k + 2] == a[k + 4]) == fh) &
          ((a[k] == a[k + 2]) != fh) & ((a[k + 3] == a[k + 5]) != fh);
    min_x = std::min(min_x, std::min(a[k], a[k + 2]));
    max_x = std::max(max_x, std::max(a[k], a[k + 2]));
  }
#endif
  for (; k < len; k += 2) {  // the last two vertices
    min_x = std::min(min_x, a[k]);
    max_x = std::max(max_x, a[k]);
  }
  ok &= closing_edges_clean(a, n, fh);
  return {ok, min_x, max_x};
}

inline invalid_polygon_error spike_at(std::size_t input_vertex, point p) {
  return invalid_polygon_error(defect::spike, input_vertex,
                               "boundary turns back on itself at vertex " +
                                   std::to_string(input_vertex) + " " + format_point(p) +
                                   " (a zero-width spike)");
}

// Removes repeated consecutive vertices and straight-through collinear vertices with a stack,
// then repairs the seam between the last and the first kept vertex.
inline void normalise_into(const double* xy, std::size_t n, std::vector<point>& pts,
                           std::vector<std::size_t>& index) {
  auto push = [&](point p, std::size_t input_i) {
    if (!pts.empty() && pts.back() == p) return;  // repeated consecutive vertex
    while (pts.size() >= 2) {
      const point a = pts[pts.size() - 2], b = pts.back();
      const edge_kind k1 = classify_edge(a, b), k2 = classify_edge(b, p);
      if (k1 != k2) break;
      if (step_sign(a, b) != step_sign(b, p)) throw spike_at(index.back(), b);
      pts.pop_back();  // b is a collinear middle vertex
      index.pop_back();
    }
    if (!pts.empty() && pts.back() == p) return;
    pts.push_back(p);
    index.push_back(input_i);
  };
  for (std::size_t i = 0; i < n; ++i) push({xy[2 * i], xy[2 * i + 1]}, i);
  // Seam: the ring closes from pts.back() to pts.front(); remove vertices there until stable.
  bool changed = true;
  while (changed && pts.size() >= 3) {
    changed = false;
    if (pts.back() == pts.front()) {
      pts.pop_back();
      index.pop_back();
      changed = true;
      continue;
    }
    const std::size_t m = pts.size();
    // Middle vertex = last: neighbours pts[m-2], pts[0].
    if (classify_edge(pts[m - 2], pts[m - 1]) == classify_edge(pts[m - 1], pts[0])) {
      if (step_sign(pts[m - 2], pts[m - 1]) != step_sign(pts[m - 1], pts[0]))
        throw spike_at(index[m - 1], pts[m - 1]);
      pts.pop_back();
      index.pop_back();
      changed = true;
      continue;
    }
    // Middle vertex = first: neighbours pts[m-1], pts[1].
    if (classify_edge(pts[m - 1], pts[0]) == classify_edge(pts[0], pts[1])) {
      if (step_sign(pts[m - 1], pts[0]) != step_sign(pts[0], pts[1]))
        throw spike_at(index[0], pts[0]);
      pts.erase(pts.begin());
      index.erase(index.begin());
      changed = true;
    }
  }
}

}  // namespace detail

inline ring ring::from_xy(const double* xy, std::size_t n) {
  if (n < 4) throw detail::too_few(n, false);
  ring r;
  const detail::clean_scan scan = detail::scan_clean_ring(xy, n);
  if (scan.clean) {
    r.xy_ = xy;
    r.size_ = n;
    r.set_extremes(scan.min_x, scan.max_x);
    return r;
  }
  if (detail::check_raw_input_detailed(xy, n)) {
    r.xy_ = xy;
    r.size_ = n;
    r.find_extremes();
    return r;
  }
  std::vector<point> pts;
  pts.reserve(n);
  detail::normalise_into(xy, n, pts, r.input_index_);
  if (pts.size() < 4) throw detail::too_few(pts.size(), true);
  r.owned_.resize(2 * pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    r.owned_[2 * i] = pts[i].x;
    r.owned_[2 * i + 1] = pts[i].y;
  }
  r.xy_ = r.owned_.data();
  r.size_ = pts.size();
  r.find_extremes();
  return r;
}

inline void ring::set_extremes(double min_x, double max_x) {
  std::size_t first = 0;
  while (xy_[2 * first] != min_x) ++first;
  leftmost_ = first;
  max_x_ = max_x;
}

inline void ring::find_extremes() {
  double min_x = xy_[0], max_x = xy_[0];
  std::size_t first = 0;
  for (std::size_t i = 1; i < size_; ++i) {
    const double x = xy_[2 * i];
    if (x < min_x) {
      min_x = x;
      first = i;
    }
    max_x = x > max_x ? x : max_x;
  }
  leftmost_ = first;
  max_x_ = max_x;
}

}  // namespace orthowatch

namespace orthowatch {

// True when p lies on the boundary of the ring (exact comparisons only).
inline bool on_boundary(const ring& r, point p) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    const point a = r[i], b = r.at_cyclic(i + 1);
    if (a.y == b.y) {
      if (p.y == a.y && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x)) return true;
    } else if (p.x == a.x && std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y)) {
      return true;
    }
  }
  return false;
}

// Throws invalid_start_error unless p is a finite point of P (the closed region of the ring):
// on the boundary, or inside by the even-odd rule on a ray to the right.
inline void check_in_polygon(const ring& r, point p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    throw invalid_start_error("start point has a non-finite coordinate");
  if (on_boundary(r, p)) return;
  bool inside = false;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const point a = r[i], b = r.at_cyclic(i + 1);
    if (a.x == b.x && a.x > p.x && std::min(a.y, b.y) <= p.y && p.y < std::max(a.y, b.y))
      inside = !inside;
  }
  if (!inside)
    throw invalid_start_error("start point " + detail::format_point(p) +
                              " is not in the polygon");
}

// Throws invalid_start_error unless p is a finite point on the boundary of the ring (saying
// whether it is outside P or inside it).
inline void check_start(const ring& r, point p) {
  check_in_polygon(r, p);
  if (!on_boundary(r, p))
    throw invalid_start_error("start point " + detail::format_point(p) +
                              " is not on the boundary of the polygon (it is inside)");
}

}  // namespace orthowatch
