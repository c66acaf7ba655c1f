// SPDX-License-Identifier: MIT
// orthowatch — an orthogonal path inside P between two points, through the cells of the dual
// tree between theirs.
//
// The cells on the tree path c_0, ..., c_k meet at closed windows (the shared parts of their
// vertical sides). The path keeps its height while the next window admits it; otherwise, inside
// the current cell, it moves vertically to a height that the most following windows admit
// (the end point's own height when that reaches the end), and goes on. Every horizontal move
// stays in one cell at a height in its y-range, every vertical move at an x inside one cell, so
// the path lies in P. Heights are window ends or the end point's: input coordinates only.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "../../core/polygon.hpp"
#include "../../decompose/vertical.hpp"
#include "path_pieces.hpp"

namespace orthowatch {
namespace detail {

class connector {
 public:
  connector(const vertical_decomposition& d, const rooted_tree& t) : d_(d), t_(t) {}

  // The cells from a to b along the tree.
  std::vector<std::size_t> cell_path(std::size_t a, std::size_t b) const {
    std::vector<std::size_t> front, back;
    while (a != b) {
      if (t_.depth[a] >= t_.depth[b]) {
        front.push_back(a);
        a = t_.parent[a];
      } else {
        back.push_back(b);
        b = t_.parent[b];
      }
    }
    front.push_back(a);
    front.insert(front.end(), back.rbegin(), back.rend());
    return front;
  }

  // The points of an orthogonal path from `from` (in cell `from_cell`) to `to` (in `to_cell`),
  // both points included.
  std::vector<point> path(point from, std::size_t from_cell, point to, std::size_t to_cell) const {
    const std::vector<std::size_t> cells = cell_path(from_cell, to_cell);
    std::vector<window> windows;
    for (std::size_t i = 0; i + 1 < cells.size(); ++i)
      windows.push_back(shared_window(d_.cells()[cells[i]], d_.cells()[cells[i + 1]]));
    std::vector<point> out{from};
    point at = from;
    for (std::size_t i = 0; i < windows.size();) {
      if (windows[i].low <= at.y && at.y <= windows[i].high) {
        at = {windows[i].x, at.y};
        out.push_back(at);
        ++i;
        continue;
      }
      at = {at.x, height_for(windows, i, at.y, to.y)};
      out.push_back(at);
    }
    if (at.x != to.x && at.y != to.y) out.push_back({to.x, at.y});
    out.push_back(to);
    return out;
  }

 private:
  // A height admitted by windows i, i+1, ..., as many as possible: the one nearest to `now`, or
  // `target` when it is admitted by all the remaining windows.
  static double height_for(const std::vector<window>& windows, std::size_t i, double now,
                           double target) {
    double low = windows[i].low, high = windows[i].high;
    std::size_t j = i + 1;
    for (; j < windows.size(); ++j) {
      const double l = std::max(low, windows[j].low), h = std::min(high, windows[j].high);
      if (l > h) break;
      low = l;
      high = h;
    }
    if (j == windows.size() && low <= target && target <= high) return target;
    return now < low ? low : high;
  }

  const vertical_decomposition& d_;
  const rooted_tree& t_;
};

}  // namespace detail
}  // namespace orthowatch
