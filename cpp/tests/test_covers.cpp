// The CGAL-free exact coverage test (orthowatch/covers.hpp); the verdicts are worked out from
// docs/theory/ Lemma 1 (rect) and the definitions (axis).
#include <doctest/doctest.h>

#include <orthowatch/coverage/covers.hpp>

#include "helpers.hpp"

using orthowatch::point;
using orthowatch::visibility;

namespace {

// Bottom bar [0,2]x[0,1], stem [1,2]x[0,3], top bar [1,3]x[2,3].
const auto z_xy = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});

bool covers(const std::vector<point>& route, visibility v) {
  const auto r = orthowatch::ring::from_xy(z_xy.data(), z_xy.size() / 2);
  return orthowatch::covers(r, route, v);
}

}  // namespace

TEST_CASE("Z: a vertical segment in the stem covers under rect iff it spans [1, 2]") {
  CHECK(covers({{1.5, 1}, {1.5, 2}}, visibility::rect));
  CHECK_FALSE(covers({{1.5, 1}, {1.5, 1.9}}, visibility::rect));  // misses corner (3, 3)
  CHECK_FALSE(covers({{1.5, 1.1}, {1.5, 2}}, visibility::rect));  // misses corner (0, 0)
}

TEST_CASE("Z: under axis the segment must span the whole stem") {
  CHECK(covers({{1.5, 0}, {1.5, 3}}, visibility::axis));
  CHECK_FALSE(covers({{1.5, 0}, {1.5, 2.9}}, visibility::axis));
  CHECK_FALSE(covers({{1.5, 1}, {1.5, 2}}, visibility::axis));
}

TEST_CASE("a route leaving P is an invalid route, not a verdict") {
  CHECK_THROWS_AS(covers({{0.5, 0.5}, {0.5, 2.5}}, visibility::rect),
                  orthowatch::invalid_route_error);
}

TEST_CASE("boxes_cover on hand boxes") {
  using orthowatch::cell;
  using orthowatch::rectangle;
  const std::vector<cell> two = {{0, 1, 0, 1}, {1, 2, 0, 2}};
  CHECK(orthowatch::detail::boxes_cover({{0, 2, 0, 2}}, two));
  CHECK(orthowatch::detail::boxes_cover({{0, 1, 0, 1}, {1, 2, 0, 1}, {1, 2, 1, 2}}, two));
  CHECK_FALSE(orthowatch::detail::boxes_cover({{0, 1, 0, 1}, {1, 2, 0, 1}}, two));
  CHECK_FALSE(orthowatch::detail::boxes_cover({{0, 1.5, 0, 2}, {1.6, 2, 0, 2}}, two));
}
