// Routes: normalisation, bends and exact lengths (orthowatch/route.hpp, detail/exact_sum.hpp).
#include <doctest/doctest.h>

#include <cmath>

#include "helpers.hpp"

using orthowatch::point;
using orthowatch::exact_sum;
using orthowatch::detail::normalised_route;

TEST_CASE("normalisation drops repeats and straight-through points, keeps U-turns") {
  const auto r = normalised_route({{0, 0}, {0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 3}, {2, 2}});
  CHECK(r.points == test::pts({{0, 0}, {2, 0}, {2, 3}, {2, 2}}));
  CHECK(r.bends() == 2);  // a turn at (2,0) and a U-turn at (2,3)
  CHECK(r.length() == 6);
  CHECK(normalised_route({{1, 1}, {1, 1}}).points.size() == 1);
  CHECK(normalised_route({{1, 1}}).bends() == 0);
}

TEST_CASE("exact sums compare exactly where doubles would not") {
  exact_sum a, b;
  a.add_distance(0, 0.1);
  a.add_distance(0, 0.2);  // exactly 0.1 + 0.2 of the doubles, a little above 0.3
  b.add_distance(0, 0.3);  // the double 0.3, a little below 3/10
  CHECK(orthowatch::compare(a, b) > 0);
  CHECK(orthowatch::compare(b, a) < 0);
  CHECK(orthowatch::compare(a, a) == 0);
  exact_sum big;
  big.add_distance(0, 1e16);
  big.add_distance(1e16, 1e16 + 2);
  big.add_distance(0, 1);  // 1e16 + 3 is not a double; the sum keeps it
  exact_sum other;
  other.add_distance(0, 1e16 + 2);
  other.add_distance(0, 1);
  CHECK(orthowatch::compare(big, other) == 0);
}

TEST_CASE("a length beyond the double range is +infinity, not NaN") {
  const auto r = normalised_route({{-1e308, 0}, {1e308, 0}});
  CHECK(std::isinf(r.length()));
}
