// Vertical slab decomposition of x-monotone polygons (orthowatch/slabs.hpp).
#include <doctest/doctest.h>

#include "helpers.hpp"

TEST_CASE("slabs of the U polygon, either orientation") {
  auto xy = test::flat({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  for (int pass = 0; pass < 2; ++pass) {
    const auto r = orthowatch::ring::from_xy(xy.data(), xy.size() / 2);
    const auto s = orthowatch::decompose_x_monotone(r);
    REQUIRE(s.size() == 3);
    CHECK(s.x == std::vector<double>{0, 1, 2, 3});
    CHECK(s.lo == std::vector<double>{0, 0, 0});
    CHECK(s.hi == std::vector<double>{3, 1, 3});
    // Reverse the orientation for the second pass.
    std::vector<double> rev;
    for (std::size_t i = xy.size() / 2; i-- > 0;) {
      rev.push_back(xy[2 * i]);
      rev.push_back(xy[2 * i + 1]);
    }
    xy = rev;
  }
}

TEST_CASE("both chains stepping at the same x make one boundary") {
  const auto xy = test::flat({{0, 0}, {1, 0}, {1, -1}, {2, -1}, {2, 3}, {1, 3}, {1, 2}, {0, 2}});
  const auto r = orthowatch::ring::from_xy(xy.data(), xy.size() / 2);
  const auto s = orthowatch::decompose_x_monotone(r);
  CHECK(s.x == std::vector<double>{0, 1, 2});
  CHECK(s.lo == std::vector<double>{0, -1});
  CHECK(s.hi == std::vector<double>{2, 3});
}

TEST_CASE("chains that touch at a boundary are a self-intersection, not a valid polygon") {
  // Slabs [0,1]x[0,1] and [1,2]x[1,2] meet in the single point (1, 1).
  const auto xy = test::flat({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}});
  const auto r = orthowatch::ring::from_xy(xy.data(), xy.size() / 2);
  CHECK_THROWS_AS(orthowatch::decompose_x_monotone(r), orthowatch::invalid_polygon_error);
}
