// Normalisation and validation errors (orthowatch/polygon.hpp, detail/simplicity.hpp).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "helpers.hpp"

using orthowatch::defect;
using orthowatch::invalid_polygon_error;
using orthowatch::ring;

namespace {

// The defect and input vertex an input is rejected with (by ring + slab validation).
std::pair<defect, std::size_t> rejection(const std::vector<double>& xy) {
  try {
    const ring r = ring::from_xy(xy.data(), xy.size() / 2);
    orthowatch::decompose_x_monotone(r);
  } catch (const invalid_polygon_error& e) {
    return {e.which(), e.vertex()};
  }
  FAIL("polygon was accepted");
  return {};
}

}  // namespace

TEST_CASE("a clean ring is used in place, without a copy") {
  const auto xy = test::flat({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  const ring r = ring::from_xy(xy.data(), 4);
  CHECK(r.is_view());
  CHECK(r.size() == 4);
}

TEST_CASE("repeated, closing and collinear vertices are removed; indices stay the caller's") {
  const auto xy = test::flat({{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}, {0, 0}});
  const ring r = ring::from_xy(xy.data(), 7);
  REQUIRE(r.size() == 4);
  CHECK(r[0] == orthowatch::point{0, 0});
  CHECK(r[1] == orthowatch::point{2, 0});
  CHECK(r.input_index(1) == 3);
  CHECK(r.input_index(3) == 5);
}

TEST_CASE("collinear vertices at the seam are removed") {
  const auto xy = test::flat({{1, 0}, {2, 0}, {2, 1}, {0, 1}, {0, 0}});
  const ring r = ring::from_xy(xy.data(), 5);
  CHECK(r.size() == 4);
}

TEST_CASE("each defect is named with its vertex") {
  SUBCASE("fewer than 4 vertices") {
    CHECK(rejection(test::flat({{0, 0}, {1, 0}, {1, 1}})).first == defect::too_few_vertices);
  }
  SUBCASE("fewer than 4 after normalisation") {
    CHECK(rejection(test::flat({{0, 0}, {0, 0}, {1, 0}, {1, 0}})).first ==
          defect::too_few_vertices);
  }
  SUBCASE("diagonal edge") {
    const auto r = rejection(test::flat({{0, 0}, {2, 0}, {2, 2}, {1, 3}, {0, 2}}));
    CHECK(r.first == defect::not_axis_parallel);
    CHECK(r.second == 2);
  }
  SUBCASE("NaN and infinity") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(rejection(test::flat({{0, 0}, {1, 0}, {1, nan}, {0, 1}})) ==
          std::pair{defect::non_finite, std::size_t{2}});
    CHECK(rejection(test::flat({{0, 0}, {inf, 0}, {1, 1}, {0, 1}})) ==
          std::pair{defect::non_finite, std::size_t{1}});
  }
  SUBCASE("zero-width spike") {
    const auto r = rejection(test::flat({{0, 0}, {3, 0}, {1, 0}, {1, 1}, {0, 1}}));
    CHECK(r == std::pair{defect::spike, std::size_t{1}});
  }
  SUBCASE("self-intersection (bow tie of rectangles)") {
    const auto r = rejection(test::flat({{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, -1}, {0, -1}}));
    CHECK(r.first == defect::self_intersection);
  }
  SUBCASE("a duplicate vertex that touches another edge") {
    // Two squares sharing the corner (1, 1): the vertex repeats and touches the other square.
    const auto r = rejection(test::flat(
        {{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}));
    CHECK(r.first == defect::self_intersection);
    CHECK((r.second == 2 || r.second == 6));
  }
  SUBCASE("a vertex touching an edge interior") {
    const auto r = rejection(test::flat(
        {{0, 0}, {4, 0}, {4, 2}, {3, 2}, {3, 1}, {2, 1}, {2, 0}, {1, 0}, {1, 2}, {0, 2}}));
    CHECK(r.first == defect::self_intersection);
  }
  SUBCASE("not x-monotone: a C shape opening to the right") {
    const auto xy = test::flat({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}});
    const auto r = rejection(xy);
    CHECK(r.first == defect::not_monotone);
    try {
      const ring g = ring::from_xy(xy.data(), 8);
      orthowatch::decompose_x_monotone(g);
    } catch (const orthowatch::not_monotone_error&) {
      CHECK(true);
    }
  }
}

TEST_CASE("on_boundary is exact") {
  const auto xy = test::flat({{0, 0}, {3, 0}, {3, 1}, {0, 1}});
  const ring r = ring::from_xy(xy.data(), 4);
  CHECK(orthowatch::on_boundary(r, {1.5, 0}));
  CHECK(orthowatch::on_boundary(r, {3, 0.25}));
  CHECK_FALSE(orthowatch::on_boundary(r, {1.5, 0.5}));
  CHECK_FALSE(orthowatch::on_boundary(r, {3.0000000000000004, 0.5}));
}
