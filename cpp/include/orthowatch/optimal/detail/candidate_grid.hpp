// SPDX-License-Identifier: MIT
// orthowatch — the candidate grid of the search over every route (Theorem 11,
// docs/theory/simple-polygon-search.md): the lines through the polygon's coordinates (and the
// start's), the open grid cells inside P ("atoms"), the chords of P along the grid lines, and
// which atoms every stretch of a chord sees.
//
// Everything here is decided on grid indices: P is the closure of the union of its inside
// cells (holes too: they touch nothing, so P is the closure of its interior), so a closed grid edge or grid point is in P iff a cell next to it is inside, and a
// closed box spanned by a grid point and a cell centre is in P iff every cell it meets in its
// interior is inside (a prefix-sum count of outside cells). No new coordinate is made.
// - "axis": a route point on a grid line sees no cell centre (centres are off the lines), so
//   a horizontal stretch sees, in each column it runs through, the run of inside cells of that
//   column that touches its line; the same transposed for a vertical one.
// - "rect": the same, and every grid point of the stretch sees the cells c whose box from the
//   point to c's centre lies in P. By the clamping argument of the seen-region derivation
//   (coverage/seen_region.hpp) that is everything the stretch sees.
// Seeing is constant on an open cell for a route on the grid, and the unseen part of P is
// relatively open, so a route on the grid covers P iff it sees every atom (Lemma 11a).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "../../core/polygon.hpp"
#include "../../core/polygon_with_holes.hpp"
#include "../../core/visibility.hpp"
#include "step_limit.hpp"

namespace orthowatch {
namespace detail {

using atom_bits = std::vector<std::uint64_t>;

inline constexpr std::size_t no_chord = std::numeric_limits<std::size_t>::max();

// A chord of P on a grid line: the grid points lo..hi of line `line` (a row for a horizontal
// chord, a column for a vertical one), every edge between them in P, maximal.
struct grid_chord {
  bool vertical;
  std::size_t line, lo, hi;
  std::size_t positions() const { return hi - lo + 1; }
};

// a * b, or the largest size_t when that overflows (a budget check, not an allocation).
inline std::size_t saturated_product(std::size_t a, std::size_t b) {
  if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a)
    return std::numeric_limits<std::size_t>::max();
  return a * b;
}

class candidate_grid {
 public:
  // Throws step_limit_error (through `budget`) when building the grid would take more steps
  // than are left, before any of it is built: a step per cell, and per 64 cell tests.
  candidate_grid(const polygon& p, std::optional<point> start, visibility model,
                 step_budget& budget)
      : xs_(coordinates(p, start, true)), ys_(coordinates(p, start, false)) {
    const std::size_t points = saturated_product(xs_.size(), ys_.size());
    const std::size_t cells = saturated_product(xs_.size() - 1, ys_.size() - 1);
    budget.spend(cells);  // marking and tracing: a few words per cell
    if (model == visibility::rect) budget.spend(saturated_product(points, cells) / 64);
    mark_inside_cells(p);
    trace_chords();
    budget.spend(1 + seen_work() / 64);
    build_seen_sets(model);
  }

  const std::vector<double>& xs() const { return xs_; }
  const std::vector<double>& ys() const { return ys_; }
  std::size_t atoms() const { return atoms_; }
  std::size_t words() const { return words_; }
  const atom_bits& all_atoms() const { return all_; }
  const std::vector<grid_chord>& chords() const { return chords_; }

  std::size_t point_index(std::size_t i, std::size_t j) const { return i * ys_.size() + j; }
  bool point_in_p(std::size_t i, std::size_t j) const {
    return h_chord_[point_index(i, j)] != no_chord;
  }
  // The horizontal (vertical) chord through grid point (i, j), or no_chord outside P.
  std::size_t chord_through(std::size_t i, std::size_t j, bool vertical) const {
    return (vertical ? v_chord_ : h_chord_)[point_index(i, j)];
  }
  // The position of grid point (i, j) along a chord of that direction.
  static std::size_t position(std::size_t i, std::size_t j, bool vertical) {
    return vertical ? j : i;
  }
  // The atoms seen by the stretch of chord c between positions a <= b (grid indices).
  const std::uint64_t* seen(std::size_t c, std::size_t a, std::size_t b) const {
    const grid_chord& k = chords_[c];
    return &seen_[(seen_offset_[c] + (a - k.lo) * k.positions() + (b - k.lo)) * words_];
  }
  const std::uint64_t* seen_by_chord(std::size_t c) const {
    return seen(c, chords_[c].lo, chords_[c].hi);
  }
  // The atoms seen by the single grid point (i, j) of P ("rect"; none under "axis").
  const std::uint64_t* seen_by_point(std::size_t i, std::size_t j) const {
    const std::size_t c = chord_through(i, j, false);
    return seen(c, i, i);
  }

 private:
  static std::vector<double> coordinates(const polygon& p, std::optional<point> start, bool x) {
    std::vector<double> v;
    v.reserve(p.vertex_count() + 1);
    for (std::size_t k = 0; k < p.ring_count(); ++k) {
      const ring& r = p.ring_at(k);
      for (std::size_t i = 0; i < r.size(); ++i) v.push_back(x ? r[i].x : r[i].y);
    }
    if (start) v.push_back(x ? start->x : start->y);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  }
  static std::size_t rank(const std::vector<double>& v, double value) {
    return static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), value) - v.begin());
  }

  std::size_t columns() const { return xs_.size() - 1; }
  std::size_t rows() const { return ys_.size() - 1; }
  bool cell_inside(std::ptrdiff_t a, std::ptrdiff_t b) const {
    if (a < 0 || b < 0 || a >= static_cast<std::ptrdiff_t>(columns()) ||
        b >= static_cast<std::ptrdiff_t>(rows()))
      return false;
    return atom_[static_cast<std::size_t>(a) * rows() + static_cast<std::size_t>(b)] != no_chord;
  }
  // True iff every cell in columns [a0, a1] and rows [b0, b1] is inside.
  bool block_inside(std::size_t a0, std::size_t a1, std::size_t b0, std::size_t b1) const {
    const std::size_t w = rows() + 1;
    auto at = [&](std::size_t a, std::size_t b) { return outside_prefix_[a * w + b]; };
    return at(a1 + 1, b1 + 1) - at(a0, b1 + 1) - at(a1 + 1, b0) + at(a0, b0) == 0;
  }

  // Even-odd rule per row of cells: a vertical edge at column e (of any ring) toggles every
  // cell left of it.
  void mark_inside_cells(const polygon& p) {
    std::vector<std::uint8_t> toggles(xs_.size() * rows(), 0);
    for (std::size_t k = 0; k < p.ring_count(); ++k) {
      const ring& r = p.ring_at(k);
      for (std::size_t i = 0; i < r.size(); ++i) {
        const point a = r[i], b = r.at_cyclic(i + 1);
        if (a.x != b.x) continue;
        const std::size_t e = rank(xs_, a.x);
        const std::size_t lo = rank(ys_, std::min(a.y, b.y)), hi = rank(ys_, std::max(a.y, b.y));
        for (std::size_t row = lo; row < hi; ++row) toggles[e * rows() + row] ^= 1;
      }
    }
    atom_.assign(columns() * rows(), no_chord);
    for (std::size_t row = 0; row < rows(); ++row) {
      std::uint8_t parity = 0;
      for (std::size_t a = columns(); a-- > 0;) {
        parity ^= toggles[(a + 1) * rows() + row];
        if (parity) atom_[a * rows() + row] = atoms_++;
      }
    }
    words_ = (atoms_ + 63) / 64;
    all_.assign(words_, 0);
    for (std::size_t k = 0; k < atoms_; ++k) all_[k / 64] |= std::uint64_t{1} << (k % 64);
    const std::size_t w = rows() + 1;
    outside_prefix_.assign((columns() + 1) * w, 0);
    for (std::size_t a = 0; a < columns(); ++a)
      for (std::size_t b = 0; b < rows(); ++b)
        outside_prefix_[(a + 1) * w + b + 1] = outside_prefix_[a * w + b + 1] +
                                               outside_prefix_[(a + 1) * w + b] -
                                               outside_prefix_[a * w + b] + !cell_inside(a, b);
  }

  // An edge of the grid is in P iff a cell on either side of it is inside.
  bool edge_in_p(std::size_t i, std::size_t j, bool vertical) const {
    const auto a = static_cast<std::ptrdiff_t>(i), b = static_cast<std::ptrdiff_t>(j);
    return vertical ? cell_inside(a - 1, b) || cell_inside(a, b)
                    : cell_inside(a, b - 1) || cell_inside(a, b);
  }

  void trace_chords() {
    h_chord_.assign(xs_.size() * ys_.size(), no_chord);
    v_chord_ = h_chord_;
    for (bool vertical : {false, true}) {
      const std::size_t lines = vertical ? xs_.size() : ys_.size();
      const std::size_t along = vertical ? ys_.size() : xs_.size();
      for (std::size_t line = 0; line < lines; ++line) {
        for (std::size_t p = 0; p + 1 < along;) {
          auto edge = [&](std::size_t q) {
            return vertical ? edge_in_p(line, q, true) : edge_in_p(q, line, false);
          };
          if (!edge(p)) {
            ++p;
            continue;
          }
          std::size_t q = p;
          while (q + 1 < along && edge(q)) ++q;
          const std::size_t id = chords_.size();
          chords_.push_back({vertical, line, p, q});
          for (std::size_t s = p; s <= q; ++s)
            (vertical ? v_chord_ : h_chord_)[vertical ? point_index(line, s)
                                                      : point_index(s, line)] = id;
          p = q;
        }
      }
    }
  }

  std::size_t seen_work() const {
    std::size_t total = 0;
    for (const grid_chord& k : chords_) total += k.positions() * k.positions();
    return total * words_;
  }

  // The atoms seen from the open edge after position s of chord k: its column's (row's) run.
  void add_edge_view(const grid_chord& k, std::size_t s, std::uint64_t* out) const {
    const std::size_t a = s;  // the cell column (row, for a vertical chord) the edge runs over
    auto inside_at = [&](std::ptrdiff_t across) {
      return k.vertical ? cell_inside(across, static_cast<std::ptrdiff_t>(a))
                        : cell_inside(static_cast<std::ptrdiff_t>(a), across);
    };
    auto set = [&](std::ptrdiff_t across) {
      const std::size_t id = k.vertical ? atom_[static_cast<std::size_t>(across) * rows() + a]
                                        : atom_[a * rows() + static_cast<std::size_t>(across)];
      out[id / 64] |= std::uint64_t{1} << (id % 64);
    };
    const auto line = static_cast<std::ptrdiff_t>(k.line);
    for (std::ptrdiff_t c = line; inside_at(c); ++c) set(c);
    for (std::ptrdiff_t c = line - 1; inside_at(c); --c) set(c);
  }

  // "rect": the atoms whose box from grid point (i, j) to their centre lies in P.
  void add_point_view(std::size_t i, std::size_t j, std::uint64_t* out) const {
    for (std::size_t a = 0; a < columns(); ++a)
      for (std::size_t b = 0; b < rows(); ++b) {
        const std::size_t id = atom_[a * rows() + b];
        if (id == no_chord) continue;
        const std::size_t a0 = a >= i ? i : a, a1 = a >= i ? a : i - 1;
        const std::size_t b0 = b >= j ? j : b, b1 = b >= j ? b : j - 1;
        if (block_inside(a0, a1, b0, b1)) out[id / 64] |= std::uint64_t{1} << (id % 64);
      }
  }

  void build_seen_sets(visibility model) {
    seen_offset_.resize(chords_.size());
    std::size_t total = 0;
    for (std::size_t c = 0; c < chords_.size(); ++c) {
      seen_offset_[c] = total;
      total += chords_[c].positions() * chords_[c].positions();
    }
    seen_.assign(total * words_, 0);
    std::vector<std::uint64_t> point_view(words_), edge_view(words_);
    for (std::size_t c = 0; c < chords_.size(); ++c) {
      const grid_chord& k = chords_[c];
      std::vector<atom_bits> points(k.positions(), atom_bits(words_, 0));
      std::vector<atom_bits> edges(k.positions(), atom_bits(words_, 0));
      for (std::size_t s = k.lo; s <= k.hi; ++s) {
        if (model == visibility::rect)
          add_point_view(k.vertical ? k.line : s, k.vertical ? s : k.line,
                         points[s - k.lo].data());
        if (s < k.hi) add_edge_view(k, s, edges[s - k.lo].data());
      }
      for (std::size_t a = k.lo; a <= k.hi; ++a) {
        atom_bits running = points[a - k.lo];
        for (std::size_t b = a; b <= k.hi; ++b) {
          if (b > a)
            for (std::size_t w = 0; w < words_; ++w)
              running[w] |= edges[b - 1 - k.lo][w] | points[b - k.lo][w];
          std::copy(running.begin(), running.end(),
                    seen_.begin() + static_cast<std::ptrdiff_t>(
                                        (seen_offset_[c] + (a - k.lo) * k.positions() +
                                         (b - k.lo)) * words_));
        }
      }
    }
  }

  std::vector<double> xs_, ys_;
  std::vector<std::size_t> atom_;  // per cell (column-major), its atom id or no_chord outside
  std::size_t atoms_ = 0, words_ = 0;
  atom_bits all_;
  std::vector<std::size_t> outside_prefix_;
  std::vector<grid_chord> chords_;
  std::vector<std::size_t> h_chord_, v_chord_;
  std::vector<std::size_t> seen_offset_;
  std::vector<std::uint64_t> seen_;
};

}  // namespace detail
}  // namespace orthowatch
