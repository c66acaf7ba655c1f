// Polygons with holes: the polygon_view input, exact validation naming the ring and the vertex,
// the decomposition's cycles, the coverage test, and every algorithm on them. Verdicts are worked
// out by hand from docs/definitions.md.
#include <doctest/doctest.h>

#include <orthowatch/orthowatch.hpp>

#include <string>
#include <vector>

#include "helpers.hpp"

using orthowatch::point;
using orthowatch::polygon_view;
using orthowatch::visibility;

namespace {

// The square [0, 3]^2 with the pillar [1, 2]^2 (clockwise, as a hole usually runs).
const auto square = test::flat({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
const auto pillar = test::flat({{1, 1}, {1, 2}, {2, 2}, {2, 1}});

polygon_view with_holes(const std::vector<double>& outer,
                        const std::vector<const std::vector<double>*>& holes) {
  polygon_view v(outer.data(), outer.size() / 2);
  for (const auto* h : holes) v.holes.push_back({h->data(), h->size() / 2});
  return v;
}

const polygon_view pillared = with_holes(square, {&pillar});

// The error check_polygon raises, or none.
std::optional<orthowatch::invalid_polygon_error> defect_of(const polygon_view& v) {
  try {
    orthowatch::checked_polygon(v);
  } catch (const orthowatch::invalid_polygon_error& e) {
    return e;
  }
  return std::nullopt;
}

bool covers(const std::vector<point>& route, visibility v, const polygon_view& p = pillared) {
  return orthowatch::covers(p, route.data(), route.size(), v);
}

orthowatch::solution solve(orthowatch::algorithm a, visibility v, const polygon_view& p = pillared,
                           std::optional<point> start = {}) {
  orthowatch::solve_options o;
  o.method = a;
  o.model = v;
  o.start = start;
  return orthowatch::solve_detailed(p, o);
}

}  // namespace

TEST_CASE("clean rings are viewed in place, holes included") {
  const orthowatch::polygon p = orthowatch::checked_polygon(pillared);
  REQUIRE(p.hole_count() == 1);
  CHECK(p.outer().is_view());
  CHECK(p.ring_at(1).is_view());
  CHECK(p.ring_at(1).interleaved() == pillar.data());
  CHECK(p.vertex_count() == 8);
}

TEST_CASE("each defect of a hole names the defect, the ring and the caller's vertex") {
  using orthowatch::defect;
  // Below the pillar: one leaves the square (its edge 0-1 crosses the wall), one lies on the wall.
  const auto crossing = test::flat({{1, 0.25}, {4, 0.25}, {4, 0.75}, {1, 0.75}});
  const auto touching = test::flat({{1, 0.25}, {3, 0.25}, {3, 0.75}, {1, 0.75}});
  const auto outside = test::flat({{5, 5}, {6, 5}, {6, 6}, {5, 6}});
  const auto nested = test::flat({{1.25, 1.25}, {1.5, 1.25}, {1.5, 1.5}, {1.25, 1.5}});
  const auto corner = test::flat({{2, 2}, {2.5, 2}, {2.5, 2.5}, {2, 2.5}});  // meets the pillar
  const auto diagonal = test::flat({{0.5, 0.5}, {0.75, 0.5}, {0.75, 0.75}, {0.6, 0.8}});
  struct expected {
    const std::vector<double>* second;
    defect which;
    std::size_t ring, vertex;
  };
  for (const expected& e : {expected{&crossing, defect::rings_touch, 2, 0},
                            expected{&touching, defect::rings_touch, 2, 1},
                            expected{&outside, defect::hole_outside, 2, 0},
                            expected{&nested, defect::hole_outside, 2, 0},
                            expected{&corner, defect::rings_touch, 2, 0},
                            expected{&diagonal, defect::not_axis_parallel, 2, 2}}) {
    const auto error = defect_of(with_holes(square, {&pillar, e.second}));
    REQUIRE(error);
    CHECK(error->which() == e.which);
    CHECK(error->ring() == e.ring);
    CHECK(error->vertex() == e.vertex);
    CHECK(std::string(error->what()).find("hole 2 (ring 2)") == 0);
  }
  CHECK_FALSE(defect_of(pillared));
  // A hole that touches itself: a figure eight of two unit squares meeting at (2, 2).
  const auto eight = test::flat({{0.5, 0.5}, {2, 0.5}, {2, 2}, {2.5, 2}, {2.5, 2.5}, {2, 2.5},
                                 {2, 2}, {0.5, 2}});
  const auto self = defect_of(with_holes(test::flat({{0, 0}, {3, 0}, {3, 3}, {0, 3}}), {&eight}));
  REQUIRE(self);
  CHECK(self->which() == defect::self_intersection);
  CHECK(self->ring() == 1);
}

TEST_CASE("the pillar's decomposition has four cells round one cycle") {
  const auto d = orthowatch::decompose(pillared);
  REQUIRE(d.vertical.cells().size() == 4);
  std::size_t links = 0;
  for (std::size_t c = 0; c < 4; ++c) links += d.vertical.right_of(c).size();
  CHECK(links == 4);  // cells - 1 + holes
  CHECK_FALSE(d.path_order);
  REQUIRE(d.not_path);
}

TEST_CASE("coverage sees round the pillar, not through it") {
  CHECK_FALSE(covers({{0, 0}}, visibility::rect));  // the corner (3, 3) is behind the pillar
  CHECK(covers({{1, 2}, {2, 2}, {2, 1}}, visibility::rect));
  CHECK_FALSE(covers({{1, 2}, {2, 2}}, visibility::rect));  // below the pillar's right is hidden
  CHECK(covers({{0, 0}, {2, 0}, {2, 3}}, visibility::axis));
  CHECK_FALSE(covers({{0, 0}, {2, 0}, {2, 2}}, visibility::axis));  // (0.5, 2.5) unseen
  CHECK_THROWS_AS(covers({{0.5, 1.5}, {2.5, 1.5}}, visibility::rect),
                  orthowatch::invalid_route_error);  // through the pillar
}

TEST_CASE("every algorithm but the paper's solves the pillared square, from any start in P") {
  for (visibility v : {visibility::rect, visibility::axis}) {
    for (auto a : {orthowatch::algorithm::heuristic, orthowatch::algorithm::optimal,
                   orthowatch::algorithm::automatic}) {
      const orthowatch::solution s = solve(a, v);
      CHECK(covers(s.found.points, v));
      CHECK(s.found.bends() == 1);  // no segment sees all four sides of the pillar
      CHECK(s.proven_optimal() == (a != orthowatch::algorithm::heuristic));
      const orthowatch::solution from = solve(a, v, pillared, point{0.5, 1.5});
      CHECK(from.found.points.front() == point{0.5, 1.5});
      CHECK(covers(from.found.points, v));
    }
    CHECK_THROWS_AS(solve(orthowatch::algorithm::paper, v), orthowatch::not_path_polygon_error);
    CHECK_THROWS_WITH_AS(solve(orthowatch::algorithm::automatic, v, pillared, point{1.5, 1.5}),
                         "start point (1.5, 1.5) is not in the polygon (it is inside hole 1)",
                         orthowatch::invalid_start_error);
  }
  CHECK(orthowatch::bends_lower_bound(pillared) <= 1);
}
