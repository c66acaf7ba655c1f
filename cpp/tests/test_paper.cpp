// algorithm="paper" on hand cases; each expected route is worked out from
// docs/theory/paper-method.md in the comment above it.
#include <doctest/doctest.h>

#include "helpers.hpp"

using orthowatch::point;
using orthowatch::visibility;

namespace {

const auto U = test::flat({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
const auto Z = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});
const auto plus = test::flat({{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2},
                              {2, 3}, {1, 3}, {1, 2}, {0, 2}, {0, 1}, {1, 1}});
const auto stairs = test::flat({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 2}, {1, 2}, {1, 1}, {0, 1}});
const auto rectangle = test::flat({{0, 0}, {3, 0}, {3, 1}, {0, 1}});

}  // namespace

TEST_CASE("rectangle") {
  // One slab, one group, y = M = 1. rect: a = x_1 = 3 > b = x_0 = 0, so the single point (0, 1).
  CHECK(test::solve(rectangle, visibility::rect).points == test::pts({{0, 1}}));
  // axis: no trimming, the align from x = 0 to 3.
  const auto r = test::solve(rectangle, visibility::axis);
  CHECK(r.points == test::pts({{0, 1}, {3, 1}}));
  CHECK(r.bends() == 0);
  CHECK(r.length() == 3);
}

TEST_CASE("U polygon") {
  // Slabs [0,3], [0,1], [0,3]: one group with corridor [0,1], y = 1. rect: slab 0 is a local
  // maximum (3 >= 1) so a = 1; from the right slab 2 is one, b = 2.
  CHECK(test::solve(U, visibility::rect).points == test::pts({{1, 1}, {2, 1}}));
  CHECK(test::solve(U, visibility::axis).points == test::pts({{0, 1}, {3, 1}}));
}

TEST_CASE("Z polygon") {
  // Slabs [0,1], [0,3], [2,3]: groups {0,1} with corridor [0,1] and {2} with [2,3]; y_1 = M_1 = 1
  // (group 2 is above), y_2 = m_2 = 2. Pi = (0,1),(2,1),(2,2),(3,2). rect: a = x_1 = 1 (lo_0 <=
  // lo_1), b = x_2 = 2 = X_2^start.
  const auto r = test::solve(Z, visibility::rect);
  CHECK(r.points == test::pts({{1, 1}, {2, 1}, {2, 2}}));
  CHECK(r.bends() == 1);
  CHECK(r.length() == 2);
  const auto a = test::solve(Z, visibility::axis);
  CHECK(a.points == test::pts({{0, 1}, {2, 1}, {2, 2}, {3, 2}}));
  CHECK(a.bends() == 2);
  CHECK(a.length() == 4);
}

TEST_CASE("plus polygon") {
  // Slabs [1,2], [0,3], [1,2]: one group, corridor [1,2], y = 2. Both funnels end at slab 1:
  // a = x_2 = 2 > b = x_1 = 1, so the single point (1, 2).
  CHECK(test::solve(plus, visibility::rect).points == test::pts({{1, 2}}));
  CHECK(test::solve(plus, visibility::axis).points == test::pts({{0, 2}, {3, 2}}));
}

TEST_CASE("3-step staircase") {
  // Slabs [0,1], [0,2], [0,3]: one group, corridor [0,1], y = 1; lo_0 <= lo_1 gives a = 1, and
  // slab 2 is a local maximum from the right, b = 2.
  CHECK(test::solve(stairs, visibility::rect).points == test::pts({{1, 1}, {2, 1}}));
  CHECK(test::solve(stairs, visibility::axis).points == test::pts({{0, 1}, {3, 1}}));
}

TEST_CASE("fixed variant: every branch of section 6") {
  // U under rect: T = (1,1)-(2,1) on Pi = (0,1)-(3,1).
  SUBCASE("attach point before A") {
    const auto r = test::solve(U, visibility::rect, point{0, 0});
    CHECK(r.points == test::pts({{0, 0}, {0, 1}, {2, 1}}));
    CHECK(r.length() == 3);
  }
  SUBCASE("attach point after B") {
    const auto r = test::solve(U, visibility::rect, point{3, 3});
    CHECK(r.points == test::pts({{3, 3}, {3, 1}, {1, 1}}));
  }
  SUBCASE("between A and B, a tie in length keeps the U-turn at A") {
    const auto r = test::solve(U, visibility::rect, point{1.5, 1});
    CHECK(r.points == test::pts({{1.5, 1}, {1, 1}, {2, 1}}));
    CHECK(r.bends() == 1);
  }
  SUBCASE("between A and B, the shorter U-turn at B wins") {
    const auto r = test::solve(U, visibility::rect, point{1.75, 1});
    CHECK(r.points == test::pts({{1.75, 1}, {2, 1}, {1, 1}}));
    CHECK(r.length() == 1.25);
  }
  SUBCASE("start on a connector column clamps onto the connector") {
    // Z under axis: Pi = (0,1),(2,1),(2,2),(3,2); start (2,0) attaches at (2,1) = a corner.
    const auto r = test::solve(Z, visibility::axis, point{2, 0});
    CHECK(r.points.front() == point{2, 0});
    CHECK(r.points[1] == point{2, 1});
  }
  SUBCASE("a start off the boundary is rejected") {
    CHECK_THROWS_AS(test::solve(U, visibility::rect, point{0.5, 0.5}),
                    orthowatch::invalid_start_error);
  }
}
