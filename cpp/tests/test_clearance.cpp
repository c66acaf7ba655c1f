// The clearance erosion and the clearance route (clearance/).
#include <doctest/doctest.h>

#include <cmath>
#include <optional>
#include <vector>

#include <orthowatch/clearance/erosion.hpp>
#include <orthowatch/orthowatch.hpp>

#include "helpers.hpp"

namespace {

using orthowatch::cell_region;
using orthowatch::point;

orthowatch::polygon checked(const std::vector<double>& xy) {
  return orthowatch::checked_polygon(orthowatch::polygon_view(xy.data(), xy.size() / 2));
}

// Is q, which lies on no grid line, in the region?
bool holds(const cell_region& r, point q) {
  for (std::size_t k = 0; k + 1 < r.xs.size(); ++k) {
    if (!(r.xs[k] < q.x && q.x < r.xs[k + 1])) continue;
    for (const orthowatch::cell_run& run : r.columns[k])
      if (r.ys[run.lo] < q.y && q.y < r.ys[run.hi]) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("a square erodes to the square shrunk by r on every side") {
  const auto sq = test::flat({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const cell_region e = orthowatch::eroded_region(checked(sq), 1);
  CHECK(e.xs == std::vector<double>{1, 3});
  CHECK(e.ys == std::vector<double>{1, 3});
  REQUIRE(e.columns.size() == 1);
  REQUIRE(e.columns[0].size() == 1);
  CHECK(e.columns[0][0].lo == 0);
  CHECK(e.columns[0][0].hi == 1);
}

TEST_CASE("a door exactly 2r wide is closed; a wider one is open") {
  // two 4x4 rooms joined by a corridor of height h from y = 1.5 to 1.5 + h
  auto rooms = [](double h) {
    return test::flat({{0, 0}, {4, 0}, {4, 1.5}, {6, 1.5}, {6, 0}, {10, 0}, {10, 4}, {6, 4},
                       {6, 1.5 + h}, {4, 1.5 + h}, {4, 4}, {0, 4}});
  };
  const cell_region closed = orthowatch::eroded_region(checked(rooms(1)), 0.5);
  CHECK_FALSE(holds(closed, {5, 2}));
  CHECK(holds(closed, {2, 2}));
  CHECK(holds(closed, {8, 2}));
  const cell_region open = orthowatch::eroded_region(checked(rooms(1.25)), 0.5);
  CHECK(holds(open, {5, 2.1}));
}

TEST_CASE("a pillar pushes the centre away by r on every side") {
  const auto outer = test::flat({{0, 0}, {6, 0}, {6, 6}, {0, 6}});
  const auto pillar = test::flat({{2, 2}, {4, 2}, {4, 4}, {2, 4}});
  const orthowatch::polygon p = orthowatch::checked_polygon(
      {{outer.data(), 4}, {{pillar.data(), 4}}});
  const cell_region e = orthowatch::eroded_region(p, 0.5);
  CHECK(holds(e, {1, 1}));
  CHECK_FALSE(holds(e, {1.6, 3}));  // 1.6 + 0.5 = 2.1 > 2: the square would meet the pillar
  CHECK(holds(e, {1.4, 3}));
  CHECK_FALSE(holds(e, {3, 3}));
  CHECK_FALSE(holds(e, {0.25, 3}));
}

TEST_CASE("ends that are not doubles are rounded inwards, to the nearest double inside") {
  const auto sq = test::flat({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const cell_region e = orthowatch::eroded_region(checked(sq), 0.1);
  REQUIRE(e.xs.size() == 2);
  CHECK(e.xs[0] == 0.1);  // 0 + 0.1 is exact
  const long double exact_high = 1.0L - static_cast<long double>(0.1);  // exact in 64 bits
  CHECK(static_cast<long double>(e.xs[1]) < exact_high);
  CHECK(static_cast<long double>(std::nextafter(e.xs[1], 2.0)) > exact_high);
  CHECK(e.xs[1] == e.ys[1]);
}

TEST_CASE("a clearance that is negative or not finite is an invalid argument") {
  const auto sq = test::flat({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  CHECK_THROWS_AS(orthowatch::eroded_region(checked(sq), -1), orthowatch::invalid_argument_error);
  CHECK_THROWS_AS(orthowatch::eroded_region(checked(sq), NAN), orthowatch::invalid_argument_error);
  CHECK_THROWS_AS(orthowatch::eroded_region(checked(sq), INFINITY),
                  orthowatch::invalid_argument_error);
  CHECK(orthowatch::eroded_region(checked(sq), 0.5).columns.empty());  // fits only on a point
  const orthowatch::polygon_view view(sq.data(), sq.size() / 2);
  CHECK(orthowatch::eroded(view, 0.5).empty());
  CHECK(orthowatch::eroded(view, 0.25).size() == 1);
}

namespace {

// The square of half-width r around every route segment stays in P (a brute check on the
// polygon's own edges: no edge meets the open swept box).
bool keeps_clearance(const std::vector<double>& ring_xy, const std::vector<point>& route, double r) {
  const std::size_t n = ring_xy.size() / 2;
  for (std::size_t i = 0; i + 1 < std::max<std::size_t>(route.size(), 2); ++i) {
    const point a = route[i], b = route.size() > 1 ? route[i + 1] : route[i];
    const double x0 = std::min(a.x, b.x) - r, x1 = std::max(a.x, b.x) + r;
    const double y0 = std::min(a.y, b.y) - r, y1 = std::max(a.y, b.y) + r;
    for (std::size_t j = 0; j < n; ++j) {
      const point p{ring_xy[2 * j], ring_xy[2 * j + 1]};
      const point q{ring_xy[2 * ((j + 1) % n)], ring_xy[2 * ((j + 1) % n) + 1]};
      if (x0 < std::max(p.x, q.x) && std::min(p.x, q.x) < x1 && y0 < std::max(p.y, q.y) &&
          std::min(p.y, q.y) < y1)
        return false;
    }
  }
  return true;
}

orthowatch::solve_options model(orthowatch::visibility v, std::optional<point> start = {}) {
  orthowatch::solve_options o;
  o.model = v;
  o.start = start;
  return o;
}

// Two 4 x 4 rooms joined by a corridor 2 long and h high.
std::vector<double> two_rooms(double h) {
  return test::flat({{0, 0}, {4, 0}, {4, 1.5}, {6, 1.5}, {6, 0}, {10, 0}, {10, 4}, {6, 4},
                     {6, 1.5 + h}, {4, 1.5 + h}, {4, 4}, {0, 4}});
}

}  // namespace

TEST_CASE("a clearance route keeps the square inside P and covers P under rect") {
  const std::vector<double> xy = two_rooms(1.5);
  const auto rect = orthowatch::visibility::rect;
  const orthowatch::clearance_solution s =
      orthowatch::solve_with_clearance({xy.data(), xy.size() / 2}, 0.5, false, model(rect));
  CHECK(s.pieces == 1);
  CHECK(s.unseen.empty());
  CHECK(keeps_clearance(xy, s.planned.found.points, 0.5));
  CHECK(orthowatch::covers(xy.data(), xy.size() / 2, s.planned.found.points.data(),
                           s.planned.found.points.size(), rect));
}

TEST_CASE("under axis the corners within r of two walls are seen from nowhere the robot goes") {
  const std::vector<double> xy = two_rooms(1.5);
  const orthowatch::polygon_view view(xy.data(), xy.size() / 2);
  const auto axis = model(orthowatch::visibility::axis);
  try {
    orthowatch::solve_with_clearance(view, 0.5, false, axis);
    FAIL("no error");
  } catch (const orthowatch::clearance_error& e) {
    CHECK(e.why() == orthowatch::clearance_error::reason::unseeable);
  }
  const orthowatch::clearance_solution s = orthowatch::solve_with_clearance(view, 0.5, true, axis);
  CHECK(s.unseeable);
  CHECK(s.detours > 0);  // the margins along the walls are seen by drives across the rooms
  REQUIRE_FALSE(s.unseen.empty());
  for (const orthowatch::rectangle& u : s.unseen) {  // 0.5 x 0.5 squares in convex corners
    CHECK(u.x_max - u.x_min <= 0.5);
    CHECK(u.y_max - u.y_min <= 0.5);
  }
  CHECK(keeps_clearance(xy, s.planned.found.points, 0.5));
}

TEST_CASE("a door exactly as wide as the robot splits its space: an error, or the unseen room") {
  const std::vector<double> xy = two_rooms(1);
  const orthowatch::polygon_view view(xy.data(), xy.size() / 2);
  const auto rect = model(orthowatch::visibility::rect, point{2, 2});
  CHECK_THROWS_AS(orthowatch::solve_with_clearance(view, 0.5, false, rect),
                  orthowatch::clearance_error);
  try {
    orthowatch::solve_with_clearance(view, 0.5, false, rect);
  } catch (const orthowatch::clearance_error& e) {
    CHECK(e.why() == orthowatch::clearance_error::reason::part_unseen);
    CHECK(e.pieces() == 2);
    CHECK(e.has_witness());
  }
  const orthowatch::clearance_solution s = orthowatch::solve_with_clearance(view, 0.5, true, rect);
  REQUIRE_FALSE(s.unseen.empty());
  CHECK(s.planned.found.points.front() == point{2, 2});
  for (const orthowatch::rectangle& u : s.unseen) CHECK(u.x_max > 6);  // only the far room
  CHECK(keeps_clearance(xy, s.planned.found.points, 0.5));
}

TEST_CASE("a gap narrower than the robot is seen from outside it, by a detour if need be") {
  // a 6 x 4 room with a closet 0.5 wide and 2 deep above its middle: the robot (r = 0.5) cannot
  // enter it but sees into it from below under both models
  const std::vector<double> xy =
      test::flat({{0, 0}, {6, 0}, {6, 4}, {3.25, 4}, {3.25, 6}, {2.75, 6}, {2.75, 4}, {0, 4}});
  const orthowatch::polygon_view view(xy.data(), xy.size() / 2);
  const auto rect = orthowatch::visibility::rect;
  const orthowatch::clearance_solution s =
      orthowatch::solve_with_clearance(view, 0.5, false, model(rect));
  CHECK(s.unseen.empty());
  CHECK(keeps_clearance(xy, s.planned.found.points, 0.5));
  CHECK(orthowatch::covers(xy.data(), xy.size() / 2, s.planned.found.points.data(),
                           s.planned.found.points.size(), rect));
  // under axis only the room's corners stay unseen: the closet is seen along its chords
  const orthowatch::clearance_solution a =
      orthowatch::solve_with_clearance(view, 0.5, true, model(orthowatch::visibility::axis));
  REQUIRE_FALSE(a.unseen.empty());
  for (const orthowatch::rectangle& u : a.unseen) CHECK(u.y_max <= 4);
  CHECK(keeps_clearance(xy, a.planned.found.points, 0.5));
}

TEST_CASE("a robot that fits nowhere, and a start where it does not fit, are errors") {
  const std::vector<double> xy = two_rooms(1.5);
  const orthowatch::polygon_view view(xy.data(), xy.size() / 2);
  try {
    orthowatch::solve_with_clearance(view, 2, false, model(orthowatch::visibility::rect));
    FAIL("no error");
  } catch (const orthowatch::clearance_error& e) {
    CHECK(e.why() == orthowatch::clearance_error::reason::does_not_fit);
  }
  CHECK_THROWS_AS(orthowatch::solve_with_clearance(
                      view, 0.5, false, model(orthowatch::visibility::rect, point{0.25, 2})),
                  orthowatch::invalid_start_error);
  CHECK_THROWS_AS(orthowatch::solve_with_clearance(view, 0, false, {}),
                  orthowatch::invalid_argument_error);
}

TEST_CASE("two rooms meeting at a corner of their free space both stay, minus a small corner") {
  // the robot's free space is [0.5, 3.5]^2 and [3.5, 6.5]^2, touching at (3.5, 3.5)
  const auto xy = test::flat({{0, 0}, {4, 0}, {4, 3}, {7, 3}, {7, 7}, {3, 7}, {3, 4}, {0, 4}});
  const std::vector<orthowatch::region_piece> pieces =
      orthowatch::eroded({xy.data(), xy.size() / 2}, 0.5);
  REQUIRE(pieces.size() == 2);
  auto area = [](const orthowatch::region_piece& p) {
    double twice = 0;
    const std::size_t n = p.outer.size() / 2;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      twice += p.outer[2 * i] * p.outer[2 * j + 1] - p.outer[2 * j] * p.outer[2 * i + 1];
    }
    return twice / 2;
  };
  const double a = std::min(area(pieces[0]), area(pieces[1]));
  const double b = std::max(area(pieces[0]), area(pieces[1]));
  CHECK(b == 9);
  CHECK(a == 9 - 3.0 / 16 * 3.0 / 16);  // the corner removed is 3/16 by 3/16
  orthowatch::solve_options o;
  o.start = point{5, 5};
  const orthowatch::clearance_solution s =
      orthowatch::solve_with_clearance({xy.data(), xy.size() / 2}, 0.5, true, o);
  CHECK(s.pieces == 2);
  CHECK(s.planned.found.points.front() == point{5, 5});
}
