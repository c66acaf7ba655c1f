// SPDX-License-Identifier: MIT
// orthowatch — watchman routes with few bends in orthogonal polygons. The one public entry header.
//
//   #include <orthowatch/orthowatch.hpp>
//   std::vector<std::array<double, 2>> floor = {{0, 0}, {3, 0}, {3, 3}, {2, 3},
//                                               {2, 1}, {1, 1}, {1, 3}, {0, 3}};
//   orthowatch::route r = orthowatch::solve(floor);   // covers P under "rect"
//   // r.points, r.bends(), r.length()
//
// Header-only, C++17, no dependencies. Terms are those of docs/definitions.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "errors.hpp"
#include "paper.hpp"
#include "path.hpp"
#include "polygon.hpp"
#include "route.hpp"
#include "slabs.hpp"

#define ORTHOWATCH_VERSION_MAJOR 0
#define ORTHOWATCH_VERSION_MINOR 1
#define ORTHOWATCH_VERSION_PATCH 0

namespace orthowatch {

inline constexpr const char* version = "0.1.0";

enum class algorithm { paper };

inline const char* algorithm_name(algorithm a) { return a == algorithm::paper ? "paper" : "?"; }

inline algorithm parse_algorithm(const std::string& name) {
  if (name == "paper") return algorithm::paper;
  throw invalid_argument_error("unknown algorithm '" + name + "' (expected 'paper')");
}

struct solve_options {
  visibility model = visibility::rect;
  algorithm method = algorithm::paper;
  std::optional<point> start;  // fixed variant: a point on the boundary of P
};

// Solves for `n` vertices given as interleaved x, y doubles. The memory is only read.
//
// x-monotone polygons take the O(n) path; a simple polygon that is not x-monotone is solved as a
// path polygon (path.hpp) if it is one, else not_path_polygon_error says which rectangle of its
// vertical decomposition has three or more neighbours.
inline route solve(const double* xy, std::size_t n, const solve_options& options = {}) {
  const ring r = ring::from_xy(xy, n);
  try {
    return paper_route(r, options.model, options.start);
  } catch (const not_path_polygon_error&) {
    throw;
  } catch (const not_monotone_error&) {
    return paper_route_path(r, options.model, options.start);
  }
}

// Solves for any container of points with x and y accessible as p[0], p[1] (std::array, ...).
template <class Points>
route solve(const Points& vertices, const solve_options& options = {}) {
  std::vector<double> xy;
  xy.reserve(2 * vertices.size());
  for (const auto& v : vertices) {
    xy.push_back(static_cast<double>(v[0]));
    xy.push_back(static_cast<double>(v[1]));
  }
  return solve(xy.data(), vertices.size(), options);
}

}  // namespace orthowatch
