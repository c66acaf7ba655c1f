// algorithm::heuristic (orthowatch/heuristic.hpp): never worse than the paper, still covering.
#include <doctest/doctest.h>

#include <orthowatch/coverage/covers.hpp>

#include "helpers.hpp"

using orthowatch::point;
using orthowatch::visibility;

namespace {

const auto z_xy = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});

orthowatch::route heuristic(const std::vector<double>& xy, visibility v,
                            std::optional<point> start = {}) {
  orthowatch::solve_options o;
  o.model = v;
  o.start = start;
  o.method = orthowatch::algorithm::heuristic;
  o.frame = orthowatch::orientation::x;
  return orthowatch::solve(xy.data(), xy.size() / 2, o);
}

}  // namespace

TEST_CASE("Z under rect: the paper's (1,1),(2,1),(2,2) loses its first point") {
  // {2} x [1, 2] sees the bottom bar through (2, 1) and the top bar through (2, 2).
  CHECK(test::solve(z_xy, visibility::rect).points == test::pts({{1, 1}, {2, 1}, {2, 2}}));
  CHECK(heuristic(z_xy, visibility::rect).points == test::pts({{2, 1}, {2, 2}}));
}

TEST_CASE("heuristic routes cover and keep the start") {
  const auto r = orthowatch::ring::from_xy(z_xy.data(), z_xy.size() / 2);
  for (auto v : {visibility::rect, visibility::axis}) {
    const auto h = heuristic(z_xy, v, point{0, 0.5});
    CHECK(h.points.front() == point{0, 0.5});
    CHECK(orthowatch::covers(r, h.points, v));
    CHECK(h.bends() <= test::solve(z_xy, v, point{0, 0.5}).bends());
  }
}

TEST_CASE("the size limit is an invalid_argument_error") {
  std::vector<double> big;
  // a staircase with 1001 steps: 2004 vertices
  big.insert(big.end(), {0, 0, 1002, 0});
  for (int i = 1001; i >= 1; --i) big.insert(big.end(), {double(i + 1), double(i + 1), double(i), double(i + 1)});
  big.insert(big.end(), {1, 1, 0, 1});
  CHECK(big.size() / 2 > orthowatch::heuristic::max_vertices);
  CHECK_THROWS_AS(heuristic(big, visibility::rect), orthowatch::invalid_argument_error);
}
