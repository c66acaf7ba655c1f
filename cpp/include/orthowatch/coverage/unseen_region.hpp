// SPDX-License-Identifier: MIT
// orthowatch — the part of P a route leaves unseen, as rectangles, without CGAL.
//
// As in covers.hpp, P is the union of its vertical decomposition's cells and the seen region V'
// the union of closed rectangles, all with sides on input coordinates; so P \ V' is, up to a set
// of zero area, the union of the open elementary boxes of their common grid that lie in a cell
// and in no rectangle. Its closure is returned as rectangles, each an x-slab of the grid times a
// maximal run of such elementary y-intervals, with slabs that continue one another joined. The
// route covers P iff the list is empty (the unseen set is relatively open, so it is empty iff
// it has zero area). Only input values are compared. Cost O(m * k) for m boxes and k distinct
// heights: it is for routes that fail, not for the coverage test itself.
#pragma once

#include <algorithm>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

#include "../core/interrupt.hpp"
#include "../core/polygon_with_holes.hpp"
#include "../core/route.hpp"
#include "../decompose/vertical.hpp"
#include "covers.hpp"
#include "seen_region.hpp"

namespace orthowatch {
namespace detail {

inline std::vector<rectangle> unseen_boxes(const std::vector<rectangle>& seen,
                                           const std::vector<cell>& cells) {
  const box_sweep sweep = sweep_of(seen, cells);
  const std::vector<double>& ys = sweep.ys;
  const std::vector<box_event>& events = sweep.events;
  const std::size_t rows = ys.empty() ? 0 : ys.size() - 1;
  std::vector<int> in_cells(rows, 0), in_seen(rows, 0);
  std::vector<rectangle> out;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> open;  // run -> rectangle in out
  for (std::size_t i = 0; i < events.size();) {
    poll_interrupt(rows);
    const double x = events[i].x;
    for (; i < events.size() && events[i].x == x; ++i) {
      std::vector<int>& count = events[i].is_rectangle ? in_seen : in_cells;
      for (std::size_t j = events[i].lo; j < events[i].hi; ++j) count[j] += events[i].delta;
    }
    if (i == events.size()) break;
    const double next_x = events[i].x;  // the open slab (x, next_x)
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> still_open;
    for (std::size_t j = 0; j < rows;) {
      if (!(in_cells[j] > 0 && in_seen[j] == 0)) {
        ++j;
        continue;
      }
      std::size_t k = j;
      while (k < rows && in_cells[k] > 0 && in_seen[k] == 0) ++k;
      const auto run = std::make_pair(j, k);
      const auto continued = open.find(run);
      if (continued != open.end()) {
        out[continued->second].x_max = next_x;
        still_open[run] = continued->second;
      } else {
        still_open[run] = out.size();
        out.push_back({x, next_x, ys[j], ys[k]});
      }
      j = k;
    }
    open = std::move(still_open);
  }
  return out;
}

}  // namespace detail

// The part of the valid polygon `p` that `route` leaves unseen under `model`, as closed
// rectangles with disjoint interiors (empty iff the route covers P). Throws invalid_route_error
// like covers() when the route is not a route in P.
inline std::vector<rectangle> unseen_region(const polygon& p, const std::vector<point>& route,
                                            visibility model) {
  const seen_region seen(p, route, model);
  return detail::unseen_boxes(seen.rectangles(), seen.vertical().cells());
}

}  // namespace orthowatch
