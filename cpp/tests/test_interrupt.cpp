// Stopping long calls (core/interrupt.hpp): the caller's hook stops any call with
// `interrupted`, and the time limit stops the exact programmes with step_limit_error, while
// auto returns its covering route.
#include <doctest/doctest.h>

#include <orthowatch/orthowatch.hpp>

#include <vector>

#include "helpers.hpp"

namespace {

// A comb of hooked teeth (stems [a, a + 1] x [0, 4], hooks [a, a + 2] x [3, 4]) on a bar:
// monotone in neither direction, so "optimal" runs the search over every route, which needs
// far more than a few steps here.
std::vector<double> hooks() {
  const int teeth = 8;
  const double width = 3.0 * teeth + 1;
  std::vector<orthowatch::point> pts{{0, -1}, {width, -1}, {width, 0}};
  for (int i = teeth - 1; i >= 0; --i) {
    const double a = 3.0 * i + 1;
    for (const orthowatch::point& p : {orthowatch::point{a + 1, 0}, {a + 1, 3}, {a + 2, 3},
                                       {a + 2, 4}, {a, 4}, {a, 0}})
      pts.push_back(p);
  }
  pts.push_back({0, 0});
  std::vector<double> xy;
  for (const auto& p : pts) {
    xy.push_back(p.x);
    xy.push_back(p.y);
  }
  return xy;
}

}  // namespace

TEST_CASE("a hook that says stop stops every algorithm with `interrupted`") {
  const auto xy = hooks();
  for (auto a : {orthowatch::algorithm::optimal, orthowatch::algorithm::heuristic,
                 orthowatch::algorithm::automatic}) {
    orthowatch::solve_options o;
    o.method = a;
    o.model = orthowatch::visibility::axis;
    int asked = 0;
    o.interrupt = [&asked]() { return ++asked >= 1; };
    CHECK_THROWS_AS(orthowatch::solve(xy.data(), xy.size() / 2, o), orthowatch::interrupted);
    CHECK(asked == 1);
  }
}

TEST_CASE("the time limit stops the search; auto keeps its covering route") {
  const auto xy = hooks();
  orthowatch::solve_options o;
  o.method = orthowatch::algorithm::optimal;
  o.max_steps = std::size_t{1} << 50;
  o.time_limit = 1e-9;
  CHECK_THROWS_WITH_AS(orthowatch::solve(xy.data(), xy.size() / 2, o),
                       doctest::Contains("time limit"), orthowatch::step_limit_error);
  o.method = orthowatch::algorithm::automatic;
  const orthowatch::solution s = orthowatch::solve_detailed(xy.data(), xy.size() / 2, o);
  CHECK(s.method == orthowatch::algorithm::heuristic);
  CHECK(orthowatch::covers(xy.data(), xy.size() / 2, s.found.points.data(), s.found.points.size(),
                           orthowatch::visibility::rect));
  o.time_limit.reset();  // and without one, a hook that never stops changes nothing
  o.interrupt = []() { return false; };
  o.max_steps = 1;
  CHECK(orthowatch::solve_detailed(xy.data(), xy.size() / 2, o).found.points ==
        s.found.points);
}
