// The solver table, walked row by row (in the spirit of CGAL's one generic test run on every
// model): each row is reached through solve_detailed on a case of its kind, reports itself as
// the row that ran, and returns a route that starts where it must and covers P (covers.hpp).
// tests/solvers/test_solver_table.py checks every row's promise against the brute force.
#include <doctest/doctest.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <orthowatch/orthowatch.hpp>

namespace {

using orthowatch::algorithm;
using orthowatch::point;
using orthowatch::visibility;

// A U: x-monotone, not y-monotone; its left end box is [0, 1] x [0, 3], its right one
// [2, 3] x [0, 3], and (1.5, 0) is in neither.
const std::vector<double> u_shape = {0, 0, 3, 0, 3, 3, 2, 3, 2, 1, 1, 1, 1, 3, 0, 3};
// An H with a room across the end of one leg: monotone in neither direction, and a path polygon
// in neither frame.
const std::vector<double> h_room = {-1, -1, 2, -1, 2, 0, 1, 0, 1, 1, 4, 1, 4, 0, 5, 0,
                                    5, 4, 6, 4, 6, 5, 3, 5, 3, 4, 4, 4, 4, 2, 1, 2,
                                    1, 4, 0, 4, 0, 0, -1, 0};
// A spiral: a path polygon monotone in neither direction.
const std::vector<double> spiral = {0, -1, 4, -1, 4, 7, -4, 7, -4, -4, 8, -4,
                                    8, -2, -2, -2, -2, 5, 2, 5, 2, 1, 0, 1};

struct walk_case {
  const std::vector<double>* polygon;
  algorithm method;
  visibility model;
  std::optional<point> start;
};

const std::vector<walk_case> cases = {
    {&u_shape, algorithm::optimal, visibility::rect, std::nullopt},
    {&u_shape, algorithm::optimal, visibility::rect, point{0, 0}},
    {&u_shape, algorithm::optimal, visibility::rect, point{1.5, 0}},
    {&u_shape, algorithm::optimal, visibility::axis, std::nullopt},
    {&u_shape, algorithm::optimal, visibility::axis, point{0, 0}},
    {&u_shape, algorithm::optimal, visibility::axis, point{1.5, 0}},
    {&u_shape, algorithm::paper, visibility::rect, std::nullopt},
    {&u_shape, algorithm::paper, visibility::axis, point{1.5, 0}},
    {&spiral, algorithm::paper, visibility::rect, std::nullopt},
    {&spiral, algorithm::paper, visibility::axis, point{0, -1}},
    {&u_shape, algorithm::heuristic, visibility::rect, std::nullopt},
    {&spiral, algorithm::heuristic, visibility::axis, std::nullopt},
    {&h_room, algorithm::heuristic, visibility::rect, std::nullopt},
    {&h_room, algorithm::heuristic, visibility::axis, point{1, 0.5}},  // an interior start
    {&h_room, algorithm::optimal, visibility::rect, std::nullopt},
    {&h_room, algorithm::automatic, visibility::axis, point{1, 0.5}},
    {&u_shape, algorithm::optimal, visibility::axis, point{0.5, 2}},  // monotone, inside
};

}  // namespace

TEST_CASE("every row of the solver table is reached and keeps to its tags") {
  std::set<const orthowatch::solver_case*> reached;
  for (const walk_case& c : cases) {
    orthowatch::solve_options o;
    o.method = c.method;
    o.model = c.model;
    o.start = c.start;
    const std::size_t n = c.polygon->size() / 2;
    const orthowatch::solution s = orthowatch::solve_detailed(c.polygon->data(), n, o);
    REQUIRE(s.solver != nullptr);
    const orthowatch::solver_case& row = *s.solver;
    CAPTURE(row.function);
    CHECK((row.method == c.method || c.method == algorithm::automatic));
    CHECK(orthowatch::takes_model(row.model, c.model));
    CHECK(orthowatch::takes_start(row.start, c.start.has_value()));
    CHECK(s.proven_optimal() == (row.promise == orthowatch::guarantee::proven_optimal));
    if (c.start) CHECK(s.found.points.front() == *c.start);
    const auto& p = s.found.points;
    CHECK(orthowatch::covers(c.polygon->data(), n, p.data(), p.size(), c.model));
    reached.insert(&row);
  }
  CHECK(reached.size() == orthowatch::solver_table().size());
}

TEST_CASE("the table's rows are well formed and in dispatch order") {
  for (const orthowatch::solver_case& row : orthowatch::solver_table()) {
    CHECK(std::string(row.function).find("::") != std::string::npos);
    CHECK((row.default_max_steps == 0 || row.promise == orthowatch::guarantee::proven_optimal));
    CHECK(row.auto_max_steps <= row.default_max_steps);
    CHECK(std::string(row.doc).rfind("docs/theory/", 0) == 0);
  }
  // Among the rows of one algorithm and model that take a start, the linear ones come before
  // the step-limited searches: a start a linear row takes never pays for a search.
  const auto& rows = orthowatch::solver_table();
  const auto takes_a_start = [](const orthowatch::solver_case& r) {
    return r.start != orthowatch::start_kind::none;
  };
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = i + 1; j < rows.size(); ++j)
      if (rows[i].method == rows[j].method && rows[i].model == rows[j].model &&
          takes_a_start(rows[i]) && takes_a_start(rows[j]))
        CHECK_FALSE((rows[i].default_max_steps != 0 && rows[j].default_max_steps == 0));
}

TEST_CASE("the lower bound never exceeds a covering route's bends, and checks its start") {
  const std::size_t n = h_room.size() / 2;
  for (visibility model : {visibility::rect, visibility::axis}) {
    orthowatch::solve_options o;
    o.model = model;
    const orthowatch::route r = orthowatch::solve(h_room.data(), n, o);
    CHECK(orthowatch::bends_lower_bound(h_room.data(), n) <= r.bends());
    o.start = point{1, 0.5};
    const orthowatch::route from = orthowatch::solve(h_room.data(), n, o);
    CHECK(orthowatch::bends_lower_bound(h_room.data(), n, o.start) <= from.bends());
  }
  // Two rooms no chord sees together: at least one bend.
  CHECK(orthowatch::bends_lower_bound(h_room.data(), n) >= 1);
  const std::vector<double> square = {0, 0, 1, 0, 1, 1, 0, 1};
  CHECK(orthowatch::bends_lower_bound(square.data(), 4) == 0);
  CHECK_THROWS_AS(orthowatch::bends_lower_bound(square.data(), 4, point{2, 0}),
                  orthowatch::invalid_start_error);
}
