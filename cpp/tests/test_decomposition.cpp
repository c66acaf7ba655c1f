// Vertical decomposition of simple orthogonal polygons (orthowatch/decomposition.hpp).
#include <doctest/doctest.h>

#include <orthowatch/decompose/vertical.hpp>

#include "helpers.hpp"

using orthowatch::ring;
using orthowatch::vertical_decomposition;

namespace {

double total_area(const vertical_decomposition& d) {
  double a = 0;
  for (const auto& c : d.cells()) a += (c.x_right - c.x_left) * (c.y_top - c.y_bottom);
  return a;
}

}  // namespace

TEST_CASE("an x-monotone polygon decomposes into its slabs") {
  const auto xy = test::flat({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  const vertical_decomposition d(ring::from_xy(xy.data(), 8));
  REQUIRE(d.cells().size() == 3);
  CHECK(total_area(d) == 7);
  CHECK(d.right_of(0).size() == 1);
  CHECK(d.left_of(2).size() == 1);
}

TEST_CASE("a C shape open to the right: the spine and two arms, both orientations") {
  // Spine [0,1]x[0,3]; arms [1,3]x[0,1] and [1,3]x[2,3].
  auto xy = test::flat({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}});
  for (int pass = 0; pass < 2; ++pass) {
    const vertical_decomposition d(ring::from_xy(xy.data(), 8));
    REQUIRE(d.cells().size() == 3);
    CHECK(total_area(d) == 7);
    std::size_t spine = 0;
    for (std::size_t i = 0; i < 3; ++i)
      if (d.cells()[i].x_left == 0) spine = i;
    CHECK(d.right_of(spine).size() == 2);
    std::vector<double> rev;
    for (std::size_t i = 8; i-- > 0;) {
      rev.push_back(xy[2 * i]);
      rev.push_back(xy[2 * i + 1]);
    }
    xy = rev;
  }
}

TEST_CASE("point location honours the direction of the infinitesimal step") {
  const auto xy = test::flat({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  const vertical_decomposition d(ring::from_xy(xy.data(), 8));
  const auto found = d.locate({{1, 2, true, true}, {1, 2, false, true}, {1.5, 1, true, true},
                               {1.5, 1, true, false}, {5, 5, true, true}});
  CHECK_FALSE(found[0].has_value());  // right of (1, 2) is outside the U
  REQUIRE(found[1].has_value());      // left of it is the left arm
  CHECK(d.cells()[*found[1]].x_left == 0);
  CHECK_FALSE(found[2].has_value());  // just above the middle's top edge
  REQUIRE(found[3].has_value());
  CHECK(d.cells()[*found[3]].y_top == 1);
  CHECK_FALSE(found[4].has_value());
}

TEST_CASE("dual path of path polygons; a rectangle with three neighbours is named") {
  // Snake: corridors [0,9]x[0,1] and [0,9]x[2,3] joined by [9,10]x[0,3] on the right.
  const auto snake = test::flat({{0, 0}, {10, 0}, {10, 3}, {0, 3}, {0, 2}, {9, 2}, {9, 1}, {0, 1}});
  const ring s = ring::from_xy(snake.data(), 8);
  const vertical_decomposition ds(s);
  const auto order = orthowatch::dual_path(s, ds);
  REQUIRE(order.size() == 3);
  CHECK(ds.cells()[order[0]].y_top == 1);  // the lower corridor, the end with smaller y
  CHECK(ds.cells()[order[1]].x_left == 9);
  // E: a spine [0,1]x[0,5] with three arms to the right.
  const auto e = test::flat({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {1, 3},
                             {1, 4}, {3, 4}, {3, 5}, {0, 5}});
  const ring r = ring::from_xy(e.data(), 12);
  CHECK_THROWS_AS(orthowatch::dual_path(r, vertical_decomposition(r)),
                  orthowatch::not_path_polygon_error);
}
