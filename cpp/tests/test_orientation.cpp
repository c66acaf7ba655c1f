// orientation: x, y and automatic (orthowatch.hpp; docs/theory/paper-method.md section 8).
#include <doctest/doctest.h>

#include "helpers.hpp"

using orthowatch::orientation;
using orthowatch::point;
using orthowatch::visibility;

namespace {

// Bottom bar [0,2]x[0,1], stem [1,2]x[0,3], top bar [1,3]x[2,3].
const auto z = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});
// A spine [0,1]x[0,5] with three teeth to the right: y-monotone, not a vertical path polygon.
const auto e = test::flat({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {1, 3},
                           {1, 4}, {3, 4}, {3, 5}, {0, 5}});
// Neither decomposition is a path.
const auto neither = test::flat({{0, 0}, {4, 0}, {4, 1}, {3, 1}, {3, 2}, {4, 2}, {4, 3}, {2, 3},
                                 {2, 2}, {1, 2}, {1, 3}, {0, 3}});

std::vector<double> swapped(const std::vector<double>& xy) {
  std::vector<double> out(xy.size());
  for (std::size_t i = 0; i < xy.size(); i += 2) {
    out[i] = xy[i + 1];
    out[i + 1] = xy[i];
  }
  return out;
}

orthowatch::solution solve_detailed(const std::vector<double>& xy, visibility v,
                                    orientation frame) {
  orthowatch::solve_options o;
  o.method = orthowatch::algorithm::paper;
  o.model = v;
  o.frame = frame;
  return orthowatch::solve_detailed(xy.data(), xy.size() / 2, o);
}

}  // namespace

TEST_CASE("Z under axis: the y frame has 0 bends, the x frame 2; auto keeps y") {
  // Swapped, Z has slabs [0,1]x[0,2], [1,2]x[1,2], [2,3]x[1,3], one group, y = M_1 = 2: the
  // segment (0,2)-(3,2), that is (2,0)-(2,3).
  const auto in_y = solve_detailed(z, visibility::axis, orientation::y);
  CHECK(in_y.frame == orientation::y);
  CHECK(in_y.found.points == test::pts({{2, 0}, {2, 3}}));
  CHECK(test::solve(z, visibility::axis).bends() == 2);
  const auto best = solve_detailed(z, visibility::axis, orientation::automatic);
  CHECK(best.frame == orientation::y);
  CHECK(best.found.points == in_y.found.points);
}

TEST_CASE("the y frame is the x frame of the swapped polygon, swapped back") {
  for (auto v : {visibility::rect, visibility::axis}) {
    const auto in_y = test::solve(z, v, point{1.5, 3}, orientation::y);
    auto in_x = test::solve(swapped(z), v, point{3, 1.5}, orientation::x);
    for (auto& p : in_x.points) p = point{p.y, p.x};
    CHECK(in_y.points == in_x.points);
    CHECK(in_y.points.front() == point{1.5, 3});
  }
}

TEST_CASE("a tie keeps the x frame") {
  // The plus is symmetric under swapping x and y: both frames give the same bends and length.
  const auto plus = test::flat({{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3},
                                {1, 2}, {0, 2}, {0, 1}, {1, 1}});
  for (auto v : {visibility::rect, visibility::axis})
    CHECK(solve_detailed(plus, v, orientation::automatic).frame == orientation::x);
}

TEST_CASE("a y-monotone comb is solved with x and y swapped") {
  CHECK_THROWS_AS(test::solve(e, visibility::rect), orthowatch::not_path_polygon_error);
  const auto r = solve_detailed(e, visibility::rect, orientation::automatic);
  CHECK(r.frame == orientation::y);
  CHECK(r.found.bends() == 0);
}

TEST_CASE("neither frame: the x frame's error, extended by the y frame's") {
  std::string x_message, auto_message, y_message;
  std::size_t x_vertex = 0, auto_vertex = 1;
  try {
    test::solve(neither, visibility::rect);
  } catch (const orthowatch::not_path_polygon_error& err) {
    x_message = err.what();
    x_vertex = err.vertex();
  }
  try {
    test::solve(neither, visibility::rect, {}, orientation::y);
  } catch (const orthowatch::not_path_polygon_error& err) {
    y_message = err.what();
  }
  try {
    test::solve(neither, visibility::rect, {}, orientation::automatic);
  } catch (const orthowatch::not_path_polygon_error& err) {
    auto_message = err.what();
    auto_vertex = err.vertex();
  }
  REQUIRE(!x_message.empty());
  REQUIRE(!y_message.empty());
  CHECK(auto_vertex == x_vertex);
  CHECK(auto_message.rfind(x_message, 0) == 0);
  CHECK(auto_message.find(y_message) != std::string::npos);
  CHECK(y_message.find("horizontal decomposition") != std::string::npos);
}

TEST_CASE("parse_orientation") {
  CHECK(orthowatch::parse_orientation("auto") == orientation::automatic);
  CHECK(orthowatch::parse_orientation("x") == orientation::x);
  CHECK(orthowatch::parse_orientation("y") == orientation::y);
  CHECK_THROWS_AS(orthowatch::parse_orientation("z"), orthowatch::invalid_argument_error);
  CHECK(std::string(orthowatch::orientation_name(orientation::automatic)) == "auto");
}
