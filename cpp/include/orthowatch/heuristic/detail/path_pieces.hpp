// SPDX-License-Identifier: MIT
// orthowatch — the pieces of the joined route: the vertical decomposition's dual tree cut into
// the fewest paths, and the polygon each path of cells bounds.
//
// The dual tree (cells adjacent when they share a vertical side of positive length; with holes
// the dual graph has cycles, and the tree is a spanning tree of it, found by a depth-first walk)
// is cut into a minimum path cover by the classic greedy: in post-order every cell joins the
// paths of at most two of its children that end at the child. Each path of cells is a *piece*:
// the union of its cells. Without holes it is a polygon inside P whose own dual graph is a path
// (two cells of one path that share a side are consecutive on it, or the tree would have a
// cycle). With holes two cells of a path may share a side off the path, where the path closes
// round a hole; and the union can pinch at a corner, where two cells of the path touch at a
// point only. piece_ring then says so and the caller splits the piece, down to single cells.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "../../core/polygon.hpp"
#include "../../decompose/vertical.hpp"

namespace orthowatch {
namespace detail {

// The cells adjacent to c in the dual tree.
inline std::vector<std::size_t> dual_neighbours(const vertical_decomposition& d, std::size_t c) {
  std::vector<std::size_t> out(d.left_of(c));
  out.insert(out.end(), d.right_of(c).begin(), d.right_of(c).end());
  return out;
}

// A rooted view of the dual tree: parent (root: itself), depth and a pre-order.
struct rooted_tree {
  std::vector<std::size_t> parent, depth, preorder;
};

inline rooted_tree root_dual_tree(const vertical_decomposition& d, std::size_t root) {
  const std::size_t m = d.cells().size();
  rooted_tree t{std::vector<std::size_t>(m, m), std::vector<std::size_t>(m, 0), {}};
  t.preorder.reserve(m);
  std::vector<std::size_t> stack{root};
  t.parent[root] = root;
  while (!stack.empty()) {
    const std::size_t c = stack.back();
    stack.pop_back();
    t.preorder.push_back(c);
    for (std::size_t n : dual_neighbours(d, c)) {
      if (t.parent[n] != m) continue;
      t.parent[n] = c;
      t.depth[n] = t.depth[c] + 1;
      stack.push_back(n);
    }
  }
  return t;
}

// The fewest paths of cells covering every cell once, each in path order.
inline std::vector<std::vector<std::size_t>> minimum_path_cover(const vertical_decomposition& d,
                                                                const rooted_tree& t) {
  const std::size_t m = d.cells().size();
  std::vector<std::vector<std::size_t>> link(m);  // the cells next to c on its path
  for (std::size_t i = m; i-- > 0;) {
    const std::size_t c = t.preorder[i];
    for (std::size_t n : dual_neighbours(d, c)) {
      if (t.parent[n] != c || n == c || link[c].size() == 2) continue;
      if (link[n].size() < 2) {  // n ends its path, so c can carry it on
        link[c].push_back(n);
        link[n].push_back(c);
      }
    }
  }
  std::vector<std::vector<std::size_t>> paths;
  std::vector<bool> taken(m, false);
  for (std::size_t c = 0; c < m; ++c) {
    if (taken[c] || link[c].size() == 2) continue;
    std::vector<std::size_t> path;
    for (std::size_t previous = m, at = c;;) {
      path.push_back(at);
      taken[at] = true;
      std::size_t next = m;
      for (std::size_t n : link[at])
        if (n != previous) next = n;
      if (next == m) break;
      previous = at;
      at = next;
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

// The closed window two neighbouring cells share: its x and its y-range.
struct window {
  double x, low, high;
};

inline window shared_window(const cell& a, const cell& b) {
  const double x = a.x_right == b.x_left ? a.x_right : a.x_left;
  return {x, std::max(a.y_bottom, b.y_bottom), std::min(a.y_top, b.y_top)};
}

// True when two cells of the path share a side but are not consecutive on it (only with holes).
inline bool shares_side_off_path(const vertical_decomposition& d,
                                 const std::vector<std::size_t>& path) {
  std::vector<std::size_t> sorted(path);
  std::sort(sorted.begin(), sorted.end());
  auto on_path = [&](std::size_t c) { return std::binary_search(sorted.begin(), sorted.end(), c); };
  for (std::size_t i = 0; i < path.size(); ++i)
    for (std::size_t n : dual_neighbours(d, path[i])) {
      const bool consecutive = (i > 0 && path[i - 1] == n) || (i + 1 < path.size() && path[i + 1] == n);
      if (!consecutive && on_path(n)) return true;
    }
  return false;
}

// The boundary of the union of a path of cells as a counter-clockwise vertex list (collinear
// vertices included; ring::from_xy removes them), or nothing when the union pinches at a point.
inline std::optional<std::vector<point>> piece_ring(const vertical_decomposition& d,
                                                    const std::vector<std::size_t>& path) {
  if (shares_side_off_path(d, path)) return std::nullopt;
  struct edge {
    point from, to;
  };
  std::vector<edge> edges;
  // A vertical side of cell c at x from y0 to y1 (upwards when `up`), minus the windows it
  // shares with its neighbours on the path.
  auto add_side = [&](const cell& k, double x, bool up, std::vector<window> windows) {
    std::sort(windows.begin(), windows.end(),
              [](const window& a, const window& b) { return a.low < b.low; });
    std::vector<std::pair<double, double>> open;
    double from = k.y_bottom;
    for (const window& w : windows) {
      if (from < w.low) open.push_back({from, w.low});
      from = std::max(from, w.high);
    }
    if (from < k.y_top) open.push_back({from, k.y_top});
    for (const auto& [lo, hi] : open)
      edges.push_back(up ? edge{{x, lo}, {x, hi}} : edge{{x, hi}, {x, lo}});
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const cell& k = d.cells()[path[i]];
    std::vector<window> left, right;
    for (std::size_t j : {i - 1, i + 1}) {
      if (j >= path.size()) continue;  // i - 1 wraps round for i == 0
      const window w = shared_window(k, d.cells()[path[j]]);
      (w.x == k.x_right ? right : left).push_back(w);
    }
    edges.push_back({{k.x_left, k.y_bottom}, {k.x_right, k.y_bottom}});
    add_side(k, k.x_right, true, right);
    edges.push_back({{k.x_right, k.y_top}, {k.x_left, k.y_top}});
    add_side(k, k.x_left, false, left);
  }
  // Chain the edges: each vertex must start exactly one edge, or the union pinches there.
  auto before = [](point a, point b) { return a.x != b.x ? a.x < b.x : a.y < b.y; };
  std::sort(edges.begin(), edges.end(),
            [&](const edge& a, const edge& b) { return before(a.from, b.from); });
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].from == edges[i - 1].from) return std::nullopt;
  std::vector<point> out;
  out.reserve(edges.size());
  std::size_t at = 0;
  for (std::size_t steps = 0; steps < edges.size(); ++steps) {
    out.push_back(edges[at].from);
    const point to = edges[at].to;
    auto it = std::lower_bound(edges.begin(), edges.end(), to,
                               [&](const edge& e, point p) { return before(e.from, p); });
    if (it == edges.end() || it->from != to) return std::nullopt;
    at = static_cast<std::size_t>(it - edges.begin());
    if (at == 0 && steps + 1 < edges.size()) return std::nullopt;  // more than one cycle
  }
  if (at != 0) return std::nullopt;
  return out;
}

}  // namespace detail
}  // namespace orthowatch
