// algorithm="paper" on path polygons (orthowatch/path.hpp); expected routes worked out from
// section 7 of docs/theory/paper-method.md.
#include <doctest/doctest.h>

#include "helpers.hpp"

using orthowatch::point;
using orthowatch::visibility;

namespace {

// Corridors [0,9]x[0,1] and [0,9]x[2,3] joined by the reflex rectangle [9,10]x[0,3].
const auto snake = test::flat({{0, 0}, {10, 0}, {10, 3}, {0, 3}, {0, 2}, {9, 2}, {9, 1}, {0, 1}});

}  // namespace

TEST_CASE("snake: runs, the reflex rectangle crossed and back, trimmed ends under rect") {
  // axis: bottom align y = 1 over [0, 9]; out at y = 1 to x = 10; back at y = 2 (1 clamped into
  // the cut [2, 3]); top align y = 3 over [9, 0].
  CHECK(test::solve(snake, visibility::axis).points ==
        test::pts({{0, 1}, {10, 1}, {10, 2}, {9, 2}, {9, 3}, {0, 3}}));
  // rect: the one-slab runs are cut at x = 9 at both ends of the path.
  CHECK(test::solve(snake, visibility::rect).points ==
        test::pts({{9, 1}, {10, 1}, {10, 2}, {9, 2}, {9, 3}}));
}

TEST_CASE("fixed variant on a path polygon starts at the start") {
  const auto r = test::solve(snake, visibility::axis, point{5, 0});
  CHECK(r.points.front() == point{5, 0});
  CHECK(r.points[1] == point{5, 1});
}

TEST_CASE("a polygon that is neither x-monotone nor a path polygon") {
  const auto e = test::flat({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {1, 3},
                             {1, 4}, {3, 4}, {3, 5}, {0, 5}});
  CHECK_THROWS_AS(test::solve(e, visibility::rect), orthowatch::not_path_polygon_error);
  CHECK_THROWS_AS(test::solve(e, visibility::rect), orthowatch::not_monotone_error);
}
