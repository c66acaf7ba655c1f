// SPDX-License-Identifier: MIT
// orthowatch — a proven lower bound on the bends of every covering route: a packing of witness
// points no two of which one chord sees (docs/theory/chord-packing-bound.md has the proof).
//
// Every segment of a route lies in a maximal chord of P, and sees no more than that chord. A
// maximal horizontal chord that is not on a horizontal side of a cell of the horizontal
// decomposition D_h lies inside one cell of D_h, and the chord on that cell's top side sees
// everything it sees (in both models). So it suffices to look at the *candidate chords*: the
// maximal chords made of D_h cells' horizontal sides and of D_v cells' vertical sides.
// A candidate chord sees a point w (not on any grid line of the polygon's coordinates) iff it
// crosses w's vertical chord V(w) (a horizontal chord) or its horizontal chord H(w) (a vertical
// one), in both models: under "rect" the rectangle spanned by w and a point p at height Y
// contains the vertical segment from w to height Y. If no candidate chord sees two of the
// witnesses w_1, ..., w_m, a covering route has at least m segments, so at least m - 1 bends,
// in the float variant and so in the fixed variant too.
//
// Stronger: replacing every chord of a route by its candidate chord keeps consecutive chords
// crossing, so the route walks the *chord graph* (candidate chords, joined when they cross).
// Between the first chords that see two witnesses in a row it takes at least as many steps as
// the graph distance between their chord sets, so its segments number at least 1 plus the
// length of a path through all the witnesses in that metric, which is at least the weight of a
// minimum spanning tree over them. The fixed variant adds the start as a terminal: its route's
// first chord is one through the start. The tree is Mehlhorn's: one breadth-first search from
// all terminals at once, and Kruskal over the edges between their regions.
//
// Witnesses are tried at the four corners of every cell of D_v, those seen by the fewest
// candidate chords first, and kept greedily while their chords are unused. The work is capped
// (packing_max_work chords looked at, graph_max_edges crossings); a cap reached only makes the
// bound weaker: past the second, the bound is the packing's m - 1.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include "../core/interrupt.hpp"
#include "../core/polygon.hpp"
#include "../core/polygon_with_holes.hpp"
#include "../decompose/vertical.hpp"

namespace orthowatch {
namespace bounds {

inline constexpr std::size_t packing_max_work = 4000000;
inline constexpr std::size_t graph_max_edges = 4000000;

}  // namespace bounds

namespace detail {

// The candidate chords along one axis, from the cells of a decomposition in its own frame: the
// cells' left and right sides, merged per x where they overlap or touch. A chord is (x, low,
// high); chords are numbered from `first_id`.
class candidate_chords {
 public:
  candidate_chords(const vertical_decomposition& d, std::size_t first_id) : first_id_(first_id) {
    std::vector<chord> sides;
    sides.reserve(2 * d.cells().size());
    for (const cell& k : d.cells()) {
      sides.push_back({k.x_left, k.y_bottom, k.y_top});
      sides.push_back({k.x_right, k.y_bottom, k.y_top});
    }
    std::sort(sides.begin(), sides.end(), [](const chord& a, const chord& b) {
      return a.x != b.x ? a.x < b.x : a.low < b.low;
    });
    for (const chord& s : sides) {
      if (!chords_.empty() && chords_.back().x == s.x && s.low <= chords_.back().high) {
        chords_.back().high = std::max(chords_.back().high, s.high);
        continue;
      }
      if (chords_.empty() || chords_.back().x != s.x) level_start_.push_back(chords_.size());
      chords_.push_back(s);
    }
    level_start_.push_back(chords_.size());
    for (std::size_t i = 0; i + 1 < level_start_.size(); ++i)
      levels_.push_back(chords_[level_start_[i]].x);
  }

  std::size_t size() const { return chords_.size(); }
  std::size_t first_id() const { return first_id_; }

  // The chord with this id: its level x and its extent [low, high] across it.
  double level(std::size_t id) const { return chords_[id - first_id_].x; }
  double low(std::size_t id) const { return chords_[id - first_id_].low; }
  double high(std::size_t id) const { return chords_[id - first_id_].high; }

  // How many levels (x values with chords) lie in [low, high].
  std::size_t levels_in(double low, double high) const {
    return static_cast<std::size_t>(std::upper_bound(levels_.begin(), levels_.end(), high) -
                                    std::lower_bound(levels_.begin(), levels_.end(), low));
  }

  // Calls f(id) for the chord at each level in [low, high] that contains t: strictly inside
  // when `open` (t is then no chord's end), else with its ends (chords at one level are apart,
  // so at most one contains t).
  template <class F>
  void crossing(double low, double high, double t, bool open, F&& f) const {
    const auto first = std::lower_bound(levels_.begin(), levels_.end(), low);
    for (auto level = first; level != levels_.end() && *level <= high; ++level) {
      const auto i = static_cast<std::size_t>(level - levels_.begin());
      if (std::optional<std::size_t> id = at_level(i, t, open)) f(*id);
    }
  }

  // The chord at level x containing t (ends included), if any.
  std::optional<std::size_t> containing(double x, double t) const {
    const auto level = std::lower_bound(levels_.begin(), levels_.end(), x);
    if (level == levels_.end() || *level != x) return std::nullopt;
    return at_level(static_cast<std::size_t>(level - levels_.begin()), t, false);
  }

 private:
  struct chord {
    double x, low, high;
  };

  std::optional<std::size_t> at_level(std::size_t i, double t, bool open) const {
    const auto begin = chords_.begin() + static_cast<std::ptrdiff_t>(level_start_[i]);
    const auto end = chords_.begin() + static_cast<std::ptrdiff_t>(level_start_[i + 1]);
    auto it = std::upper_bound(begin, end, t, [](double v, const chord& c) { return v < c.low; });
    if (it == begin) return std::nullopt;
    --it;
    if (open ? !(t < it->high) : !(t <= it->high)) return std::nullopt;
    return first_id_ + static_cast<std::size_t>(it - chords_.begin());
  }

  std::size_t first_id_;
  std::vector<chord> chords_;
  std::vector<std::size_t> level_start_;  // chords of level i: [level_start_[i], [i + 1])
  std::vector<double> levels_;
};

// A value strictly between a and b (a < b), if a double lies there.
inline bool strictly_between(double a, double b, double& out) {
  out = a / 2 + b / 2;
  return a < out && out < b;
}

class chord_packing {
 public:
  explicit chord_packing(const polygon& p)
      : vertical_(p), horizontal_(transposed_polygon(p, storage_)),
        vertical_chords_(vertical_, 0), horizontal_chords_(horizontal_, vertical_chords_.size()) {
    for (std::size_t k = 0; k < p.ring_count(); ++k) {
      const ring& r = p.ring_at(k);
      for (std::size_t i = 0; i < r.size(); ++i) {
        xs_.push_back(r[i].x);
        ys_.push_back(r[i].y);
      }
    }
    for (auto* v : {&xs_, &ys_}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
  }

  std::size_t chords() const { return vertical_chords_.size() + horizontal_chords_.size(); }

  // The chord sets of packed witnesses: pairwise disjoint, each the candidate chords that see
  // its witness.
  std::vector<std::vector<std::size_t>> witnesses(std::size_t max_work) const {
    std::vector<witness> candidates = corner_witnesses();
    std::sort(candidates.begin(), candidates.end(),
              [](const witness& a, const witness& b) { return a.estimate < b.estimate; });
    std::vector<bool> used(chords(), false);
    std::vector<std::vector<std::size_t>> packed;
    std::size_t work = 0;
    for (const witness& w : candidates) {
      work += w.estimate;
      if (work > max_work) break;
      poll_interrupt(w.estimate + 1);
      std::vector<std::size_t> seeing;
      auto add = [&](std::size_t id) { seeing.push_back(id); };
      // Horizontal chords crossing V(w), which spans w's D_v cell (D_h's frame is transposed),
      // and vertical chords crossing H(w).
      horizontal_chords_.crossing(w.v_low, w.v_high, w.at.x, true, add);
      vertical_chords_.crossing(w.h_low, w.h_high, w.at.y, true, add);
      if (std::any_of(seeing.begin(), seeing.end(), [&](std::size_t c) { return used[c]; }))
        continue;
      for (std::size_t c : seeing) used[c] = true;
      packed.push_back(std::move(seeing));
    }
    return packed;
  }

  // Candidate chords that hold the first chord of every route from s (a point of P): the
  // chords through s, and the chords on the sides of the cells that contain s (they stand for
  // the chords inside those cells).
  std::vector<std::size_t> through(point s) const {
    std::vector<std::size_t> out;
    auto add = [&](std::optional<std::size_t> id) {
      if (id) out.push_back(*id);
    };
    add(vertical_chords_.containing(s.x, s.y));
    add(horizontal_chords_.containing(s.y, s.x));
    for (const cell& k : vertical_.cells())
      if (k.x_left <= s.x && s.x <= k.x_right && k.y_bottom <= s.y && s.y <= k.y_top)
        add(vertical_chords_.containing(k.x_right, k.y_bottom));
    for (const cell& k : horizontal_.cells())
      if (k.x_left <= s.y && s.y <= k.x_right && k.y_bottom <= s.x && s.x <= k.y_top)
        add(horizontal_chords_.containing(k.x_right, k.y_bottom));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // The chord graph's adjacency into `adjacent`; false (and `adjacent` unusable) when it has
  // more than max_edges crossings. (An out-parameter: GCC 12 warns falsely about freeing an
  // optional's vector of vectors returned from here.)
  bool graph(std::size_t max_edges, std::vector<std::vector<std::size_t>>& adjacent) const {
    adjacent.assign(chords(), {});
    std::size_t edges = 0;
    for (std::size_t h = horizontal_chords_.first_id(); h < chords(); ++h) {
      const std::size_t levels =
          vertical_chords_.levels_in(horizontal_chords_.low(h), horizontal_chords_.high(h));
      edges += levels;
      if (edges > max_edges) return false;
      poll_interrupt(levels + 1);
      vertical_chords_.crossing(horizontal_chords_.low(h), horizontal_chords_.high(h),
                                horizontal_chords_.level(h), false, [&](std::size_t v) {
                                  adjacent[h].push_back(v);
                                  adjacent[v].push_back(h);
                                });
    }
    return true;
  }

 private:
  struct witness {
    point at;
    double v_low, v_high, h_low, h_high;  // the extents of V(w) in y and of H(w) in x
    std::size_t estimate;                 // the levels its chords are looked for at
  };

  // The grid value next to v inwards: above v when `up`, else below.
  static double next_value(const std::vector<double>& grid, double v, bool up) {
    if (up) return *std::upper_bound(grid.begin(), grid.end(), v);
    return *(std::lower_bound(grid.begin(), grid.end(), v) - 1);
  }

  // Points in the open grid cells at the four corners of every D_v cell, with their chords'
  // extents: V(w) is the cell's side-to-side height, H(w) the width of w's D_h cell.
  std::vector<witness> corner_witnesses() const {
    std::vector<witness> out;
    std::vector<vertical_decomposition::query> in_horizontal;
    for (const cell& k : vertical_.cells()) {
      for (bool right : {false, true}) {
        for (bool top : {false, true}) {
          const double cx = right ? k.x_right : k.x_left, cy = top ? k.y_top : k.y_bottom;
          const double nx = next_value(xs_, cx, !right), ny = next_value(ys_, cy, !top);
          point w;
          if (!strictly_between(std::min(cx, nx), std::max(cx, nx), w.x) ||
              !strictly_between(std::min(cy, ny), std::max(cy, ny), w.y))
            continue;
          out.push_back({w, k.y_bottom, k.y_top, 0, 0, 0});
          in_horizontal.push_back({w.y, w.x, true, true});
        }
      }
    }
    const auto found = horizontal_.locate(in_horizontal);
    std::vector<witness> located;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (!found[i]) continue;  // cannot happen: w is inside a cell of D_v
      const cell& h = horizontal_.cells()[*found[i]];
      witness w = out[i];
      w.h_low = h.y_bottom;
      w.h_high = h.y_top;
      w.estimate = horizontal_chords_.levels_in(w.v_low, w.v_high) +
                   vertical_chords_.levels_in(w.h_low, w.h_high);
      located.push_back(w);
    }
    return located;
  }

  std::vector<std::vector<double>> storage_;  // the transposed rings (declared first: built first)
  vertical_decomposition vertical_, horizontal_;
  candidate_chords vertical_chords_, horizontal_chords_;
  std::vector<double> xs_, ys_;
};

// The weight of a minimum spanning tree over the terminals (sets of graph nodes) in the graph
// metric between sets (0 for sets that share a node): Mehlhorn's construction, one
// breadth-first search from all terminals, then Kruskal over the edges between their regions.
inline std::size_t spanning_tree_weight(const std::vector<std::vector<std::size_t>>& adjacent,
                                        const std::vector<std::vector<std::size_t>>& terminals) {
  const std::size_t none = static_cast<std::size_t>(-1);
  std::vector<std::size_t> owner(adjacent.size(), none), dist(adjacent.size(), 0);
  struct link {
    std::size_t weight, a, b;
  };
  std::vector<link> links;
  std::vector<std::size_t> queue;
  for (std::size_t t = 0; t < terminals.size(); ++t) {
    for (std::size_t v : terminals[t]) {
      if (owner[v] == none) {
        owner[v] = t;
        queue.push_back(v);
      } else if (owner[v] != t) {
        links.push_back({0, owner[v], t});
      }
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t u = queue[head];
    for (std::size_t v : adjacent[u]) {
      if (owner[v] != none) continue;
      owner[v] = owner[u];
      dist[v] = dist[u] + 1;
      queue.push_back(v);
    }
  }
  for (std::size_t u = 0; u < adjacent.size(); ++u)
    for (std::size_t v : adjacent[u])
      if (u < v && owner[u] != none && owner[v] != none && owner[u] != owner[v])
        links.push_back({dist[u] + 1 + dist[v], owner[u], owner[v]});
  std::sort(links.begin(), links.end(),
            [](const link& x, const link& y) { return x.weight < y.weight; });
  std::vector<std::size_t> parent(terminals.size());
  for (std::size_t t = 0; t < parent.size(); ++t) parent[t] = t;
  auto find = [&](std::size_t t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];
    return t;
  };
  std::size_t weight = 0;
  for (const link& l : links) {
    const std::size_t a = find(l.a), b = find(l.b);
    if (a == b) continue;
    parent[a] = b;
    weight += l.weight;
  }
  return weight;
}

}  // namespace detail

namespace bounds {

// A lower bound on the bends of every route covering the valid polygon `p` (check_polygon first;
// a ring converts), in both models, starting at `start` when given (a point of P).
inline std::size_t chord_packing_bound(const polygon& p, const std::optional<point>& start = {},
                                       std::size_t max_work = packing_max_work,
                                       std::size_t max_edges = graph_max_edges) {
  const detail::chord_packing packing(p);
  std::vector<std::vector<std::size_t>> terminals = packing.witnesses(max_work);
  const std::size_t packed = terminals.size();
  if (start) terminals.push_back(packing.through(*start));
  std::vector<std::vector<std::size_t>> graph;
  if (!packing.graph(max_edges, graph)) return packed > 0 ? packed - 1 : 0;
  // Without a start the tree has packed - 1 edges of weight at least 1 each, so it is never
  // weaker than the packing alone.
  return detail::spanning_tree_weight(graph, terminals);
}

}  // namespace bounds
}  // namespace orthowatch
