// Exact coverage verification with CGAL (orthowatch/verify.hpp). Expected answers are worked out
// in the comments; the Python suite cross-checks verify against the brute-force checker.
#include <doctest/doctest.h>

#include <orthowatch/verify.hpp>

#include "helpers.hpp"

using orthowatch::point;
using orthowatch::visibility;

namespace {

const auto U = test::flat({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});

orthowatch::coverage check(const std::vector<double>& xy, std::vector<point> route, visibility v) {
  const auto r = orthowatch::simple_orthogonal_ring(xy.data(), xy.size() / 2);
  return orthowatch::verify(r, route, v);
}

}  // namespace

TEST_CASE("U polygon under rect") {
  CHECK(check(U, {{1, 1}, {2, 1}}, visibility::rect).covers);
  // One point (1.5, 1) sees the bottom bar only: both arms above y = 1 (area 2 + 2) stay unseen.
  const auto c = check(U, {{1.5, 1}}, visibility::rect);
  CHECK_FALSE(c.covers);
  CHECK(c.uncovered_area == 4);
  REQUIRE(c.witness.has_value());
  CHECK(c.witness->y() > 1);
}

TEST_CASE("U polygon under axis") {
  CHECK(check(U, {{0, 1}, {3, 1}}, visibility::axis).covers);
  // (1,1)-(2,1) sees only the middle column [1,2]x[0,1] with area (plus zero-area chords).
  const auto c = check(U, {{1, 1}, {2, 1}}, visibility::axis);
  CHECK_FALSE(c.covers);
  CHECK(c.uncovered_area == 6);
}

TEST_CASE("a segment sees only the chords through its own points") {
  // Rectangle [0,3]x[0,1] under axis: (1,1)-(2,1) sees [1,2]x[0,1] through vertical chords (and
  // the line y = 1), so [0,1]x[0,1] and [2,3]x[0,1] stay unseen: area 2. The same holds for a
  // vertical segment that does not span the full height: (1.5,0)-(1.5,0.5) sees [0,3]x[0,0.5].
  const auto R = test::flat({{0, 0}, {3, 0}, {3, 1}, {0, 1}});
  CHECK(check(R, {{1, 1}, {2, 1}}, visibility::axis).uncovered_area == 2);
  CHECK(check(R, {{1.5, 0}, {1.5, 0.5}}, visibility::axis).uncovered_area == 1.5);
  CHECK(check(R, {{1.5, 0}, {1.5, 1}}, visibility::axis).covers);
}

TEST_CASE("a non-monotone C polygon and a route with a U-turn") {
  // Spine [0,1]x[0,3], arms [1,3]x[0,1] and [1,3]x[2,3]. Under axis the segment x = 0.5 over the
  // full height covers (every horizontal chord crosses it); the route out along both arms at
  // heights 0.5 and 2.5 does not: (0.2, 0.2) has its chords at x = 0.2 and y = 0.2, both missed.
  // Under rect the spine point (0.5, 1.5) alone does not cover either.
  const auto C = test::flat({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}});
  CHECK(check(C, {{0.5, 0}, {0.5, 3}}, visibility::axis).covers);
  CHECK_FALSE(check(C, {{3, 0.5}, {0.5, 0.5}, {0.5, 2.5}, {3, 2.5}}, visibility::axis).covers);
  CHECK(check(C, {{0.5, 0}, {0.5, 3}}, visibility::rect).covers);  // each arm seen from its row
  CHECK_FALSE(check(C, {{0.5, 1.5}}, visibility::rect).covers);
}

TEST_CASE("routes that are not routes in P are rejected") {
  CHECK_THROWS_AS(check(U, {}, visibility::rect), orthowatch::invalid_route_error);
  CHECK_THROWS_AS(check(U, {{0, 0}, {1, 1}}, visibility::rect), orthowatch::invalid_route_error);
  CHECK_THROWS_AS(check(U, {{0.5, 2}, {2.5, 2}}, visibility::rect),
                  orthowatch::invalid_route_error);  // crosses the gap between the arms
  CHECK_THROWS_AS(check(U, {{5, 5}}, visibility::rect), orthowatch::invalid_route_error);
}
