// algorithm::optimal (orthowatch/optimal.hpp): the examples, worked out by hand with
// docs/theory/rect-float-two-windows.md, Corollary 1; random chains against the plain programme
// over every height, without a start and from the end walls (Theorem 3); "axis" from the end walls
// (Theorem 4), without a start (Theorem 7) and from other starts (Theorem 8); "rect" from starts in
// neither of Theorem 3's boxes (Theorem 9); the consistency of their A* bounds (Lemma 15); the
// default algorithm; coverage checked with covers.hpp; the refused inputs.
//
// The chain programme asserts Theorem 2's claims (ii) and (iii) as it goes: keep them on here.
#undef NDEBUG
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <utility>

#include <orthowatch/coverage/covers.hpp>

#include "helpers.hpp"

using orthowatch::point;
using orthowatch::visibility;

namespace {

orthowatch::solution optimal(const std::vector<double>& xy,
                             orthowatch::orientation frame = orthowatch::orientation::automatic) {
  orthowatch::solve_options o;
  o.method = orthowatch::algorithm::optimal;
  o.frame = frame;
  return orthowatch::solve_detailed(xy.data(), xy.size() / 2, o);
}

bool covers(const std::vector<double>& xy, const orthowatch::route& r) {
  const auto ring = orthowatch::ring::from_xy(xy.data(), xy.size() / 2);
  return orthowatch::covers(ring, r.points, visibility::rect);
}

bool axis_covers(const std::vector<double>& xy, const orthowatch::route& r) {
  const auto ring = orthowatch::ring::from_xy(xy.data(), xy.size() / 2);
  return orthowatch::covers(ring, r.points, visibility::axis);
}

orthowatch::solve_options optimal_axis_in_x() {
  orthowatch::solve_options o;
  o.method = orthowatch::algorithm::optimal;
  o.model = visibility::axis;
  o.frame = orthowatch::orientation::x;
  return o;
}

}  // namespace

TEST_CASE("Z: A = 2 >= B = 1, so one vertical segment from I_first = [0, 1] to I_last = [2, 3]") {
  const auto z = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});
  const auto s = optimal(z);
  CHECK(s.found.bends() == 0);
  CHECK(s.found.length() == 1.0);  // the gap between the two intervals
  CHECK(s.frame == orthowatch::orientation::x);
  CHECK(covers(z, s.found));
}

TEST_CASE("three slabs [0,1]x[0,2], [1,2]x[0,4], [2,3]x[2.5,4]: a vertical of length 1/2") {
  const auto p = test::flat({{0, 0}, {2, 0}, {2, 2.5}, {3, 2.5}, {3, 4}, {1, 4}, {1, 2}, {0, 2}});
  const auto s = optimal(p);
  CHECK(s.found.bends() == 0);
  CHECK(s.found.length() == 0.5);
  CHECK(covers(p, s.found));
}

TEST_CASE("plus and staircase: the end intervals overlap where A >= B, so one point") {
  const auto plus = test::flat({{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3},
                                {1, 2}, {0, 2}, {0, 1}, {1, 1}});
  const auto stairs = test::flat({{0, 0}, {5, 0}, {5, 5}, {4, 5}, {4, 4}, {3, 4}, {3, 3},
                                  {2, 3}, {2, 2}, {1, 2}, {1, 1}, {0, 1}});
  for (const auto* p : {&plus, &stairs}) {
    const auto s = optimal(*p);
    CHECK(s.found.points.size() == 1);
    CHECK(covers(*p, s.found));
  }
}

TEST_CASE("U: A = 1 < B = 2, one horizontal across the bottom") {
  const auto u = test::flat({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  const auto s = optimal(u);
  CHECK(s.found.bends() == 0);
  CHECK(s.found.length() == 1.0);
  CHECK(covers(u, s.found));
  CHECK(s.found.bends() <= test::solve(u, visibility::rect).bends());
}

TEST_CASE("a long corridor between two funnels needs bends: the programme picks the fewest") {
  // Columns: [0,1]x[0,1], [1,2]x[0,3], [2,3]x[2,3], [3,4]x[2,5], [4,5]x[4,5]. A = 2, B = 3 and
  // the strip [2, 3] has interval [2, 3]: one horizontal at y in [2, 3] from (2, y) to (3, y),
  // with verticals at x = 2 down to I_first = [0, 1] and at x = 3 up to I_last = [4, 5]: 2 bends,
  // length 1 (horizontal) + (y - 1) + (4 - y) = 4 for every such y. One bend cannot do: the
  // leftmost column's band [0, 1] reaches only to x = 2, where such a route is at y >= 2.
  const auto p = test::flat({{0, 0}, {2, 0}, {2, 2}, {4, 2}, {4, 4}, {5, 4}, {5, 5}, {3, 5},
                             {3, 3}, {1, 3}, {1, 1}, {0, 1}});
  const auto s = optimal(p);
  CHECK(s.found.bends() == 2);
  CHECK(s.found.length() == 4.0);
  CHECK(covers(p, s.found));
  CHECK(s.found.bends() <= test::solve(p, visibility::rect).bends());
}

namespace {

using interval = std::pair<long, long>;
using cost = std::pair<long, long>;  // (bends, vertical length), integers here

// The polygon whose unit-width columns have the vertical intervals `chain`.
std::vector<double> polygon_of(const std::vector<interval>& chain) {
  std::vector<point> bottom, top;
  for (std::size_t c = 0; c < chain.size(); ++c)
    for (std::size_t d : {c, c + 1}) {
      bottom.push_back({double(d), double(chain[c].first)});
      top.push_back({double(d), double(chain[c].second)});
    }
  std::reverse(top.begin(), top.end());
  bottom.insert(bottom.end(), top.begin(), top.end());
  std::vector<double> xy;
  for (const point& q : bottom) xy.insert(xy.end(), {q.x, q.y});
  return xy;
}

bool inside(long z, const interval& i) { return i.first <= z && z <= i.second; }

// Corollary 1 by its definitions, then the plain programme: the best (bends, length) at every
// height of every column, a change costing 2 bends (1 next to a window) and its distance.
bool nests(const interval& in, const interval& out) {
  return out.first <= in.first && in.second <= out.second;
}

// The slab boundary B of Corollary 1 (the columns right of it nest towards the right end).
std::size_t right_end(const std::vector<interval>& cols) {
  std::size_t b = cols.size() - 1;
  while (b > 0 && nests(cols[b], cols[b - 1])) --b;
  return b;
}

cost chain_optimum(const std::vector<interval>& chain);

cost plain_optimum(const std::vector<interval>& cols) {
  std::size_t a = 1, b = right_end(cols);  // slab boundaries A and B
  while (a < cols.size() && nests(cols[a - 1], cols[a])) ++a;
  const interval first = cols.front(), last = cols.back();
  if (a >= b) {
    const long gap = std::max({0L, first.first - last.second, last.first - first.second});
    return {0, gap};
  }
  std::vector<interval> chain{first};
  chain.insert(chain.end(), cols.begin() + long(a), cols.begin() + long(b));
  chain.push_back(last);
  cost best = chain_optimum(chain);
  best.second += long(b - a);  // the horizontal length B - A
  return best;
}

// Theorem 3 by its statement for a start (0, y) on the leftmost wall: past B a vertical into
// I_last, else the plain programme on the chain {y}, the columns left of B, {I_last}.
cost plain_optimum_from_wall(const std::vector<interval>& cols, long y) {
  const std::size_t b = right_end(cols);
  const interval last = cols.back();
  if (b == 0) return {0, std::max({0L, last.first - y, y - last.second})};
  std::vector<interval> chain{{y, y}};
  chain.insert(chain.end(), cols.begin(), cols.begin() + long(b));
  chain.push_back(last);
  cost best = chain_optimum(chain);
  best.second += long(b);  // the horizontal length B - 0
  return best;
}

// The plain programme: the best (bends, length) at every height of every column of the chain.
cost chain_optimum(const std::vector<interval>& chain) {
  const interval first = chain.front();
  std::vector<long> heights;
  for (const interval& i : chain) heights.insert(heights.end(), {i.first, i.second});
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  const cost none{1L << 40, 0};
  std::vector<cost> f(heights.size(), none);
  for (std::size_t i = 0; i < heights.size(); ++i)
    if (inside(heights[i], first)) f[i] = {0, 0};
  for (std::size_t c = 1; c < chain.size(); ++c) {
    const long step = (c == 1 || c + 1 == chain.size()) ? 1 : 2;
    std::vector<cost> g(heights.size(), none);
    for (std::size_t i = 0; i < heights.size(); ++i) {
      if (!inside(heights[i], chain[c])) continue;
      g[i] = f[i];  // keep the height (none if it was not in the previous column)
      for (std::size_t j = 0; j < heights.size(); ++j)
        if (f[j] != none)
          g[i] = std::min(g[i], cost{f[j].first + step,
                                     f[j].second + std::abs(heights[i] - heights[j])});
    }
    f = std::move(g);
  }
  return *std::min_element(f.begin(), f.end());
}

}  // namespace

TEST_CASE("random chains: the chain programme equals the plain programme over every height") {
  std::mt19937 rng(7);
  int bends_seen[8] = {};
  for (int trial = 0; trial < 600; ++trial) {
    const long span = std::vector<long>{4, 12, 200}[trial % 3];
    const long width = std::vector<long>{2, 6, 120}[trial % 3];
    std::vector<interval> cols;
    const std::size_t k = 3 + rng() % 38;
    while (cols.size() < k) {  // neighbours overlap in more than a point
      const long lo = long(rng() % (span + 1)), hi = lo + 1 + long(rng() % width);
      if (cols.empty() || (lo < cols.back().second && hi > cols.back().first))
        cols.push_back({lo, hi});
    }
    const auto p = polygon_of(cols);
    const auto s = optimal(p, orthowatch::orientation::x);
    const cost want = plain_optimum(cols);
    REQUIRE(long(s.found.bends()) == want.first);
    REQUIRE(s.found.length() == double(want.second));
    REQUIRE(covers(p, s.found));
    ++bends_seen[std::min<std::size_t>(s.found.bends(), 7)];
  }
  int kinds = 0;
  for (int n : bends_seen) kinds += n > 0;
  CHECK(kinds >= 4);  // not only the easy 0-bend chains
}

TEST_CASE("random chains from a wall: Theorem 3 equals the plain programme from the start") {
  std::mt19937 rng(11);
  int left_turns = 0, right_turns = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const long span = std::vector<long>{4, 12, 200}[trial % 3];
    const long width = std::vector<long>{2, 6, 120}[trial % 3];
    std::vector<interval> cols;
    const std::size_t k = 2 + rng() % 30;
    while (cols.size() < k) {
      const long lo = long(rng() % (span + 1)), hi = lo + 1 + long(rng() % width);
      if (cols.empty() || (lo < cols.back().second && hi > cols.back().first))
        cols.push_back({lo, hi});
    }
    const auto p = polygon_of(cols);
    orthowatch::solve_options o;
    o.method = orthowatch::algorithm::optimal;
    o.frame = orthowatch::orientation::x;
    // A point of the leftmost wall, and its mirror image on the rightmost wall (U_R).
    const long y = cols.front().first + long(rng() % (cols.front().second - cols.front().first + 1));
    o.start = point{0, double(y)};
    const auto from_left = orthowatch::solve(p.data(), p.size() / 2, o);
    const cost want = plain_optimum_from_wall(cols, y);
    REQUIRE(from_left.points.front() == *o.start);
    REQUIRE(long(from_left.bends()) == want.first);
    REQUIRE(from_left.length() == double(want.second));
    REQUIRE(covers(p, from_left));
    left_turns += from_left.bends() > 0;
    std::vector<interval> mirrored(cols.rbegin(), cols.rend());
    const long z = cols.back().first + long(rng() % (cols.back().second - cols.back().first + 1));
    o.start = point{double(k), double(z)};
    const auto from_right = orthowatch::solve(p.data(), p.size() / 2, o);
    const cost mirror_want = plain_optimum_from_wall(mirrored, z);
    REQUIRE(from_right.points.front() == *o.start);
    REQUIRE(long(from_right.bends()) == mirror_want.first);
    REQUIRE(from_right.length() == double(mirror_want.second));
    REQUIRE(covers(p, from_right));
    right_turns += from_right.bends() > 0;
  }
  CHECK(left_turns >= 100);  // real staircases, not only single segments
  CHECK(right_turns >= 100);
}

TEST_CASE("a y-monotone polygon that is not x-monotone is solved in the y frame") {
  // The U with x and y swapped: C-shaped, open to the right.
  const auto c = test::flat({{0, 0}, {0, 3}, {3, 3}, {3, 2}, {1, 2}, {1, 1}, {3, 1}, {3, 0}});
  const auto s = optimal(c);
  CHECK(s.frame == orthowatch::orientation::y);
  CHECK(s.found.bends() == 0);
  CHECK(s.found.length() == 1.0);
  CHECK(covers(c, s.found));
  // Pinned to the x frame no monotone programme applies: the search, with the same optimum.
  const auto in_x = optimal(c, orthowatch::orientation::x);
  CHECK(std::string(in_x.solver->function) == "optimal::simple_polygon_search");
  CHECK(in_x.found.length() == 1.0);
}

TEST_CASE("Theorem 3: a start that sees all of P on one side of it") {
  // Z: A = 2, B = 1, I_first = [0, 1], I_last = [2, 3]. From (0, 0) in U_L the route must reach a
  // height of I_last at x >= 1 (the rightmost column's rectangle starts there): right, then up.
  const auto z = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});
  orthowatch::solve_options o;
  o.method = orthowatch::algorithm::optimal;
  o.start = point{0, 0};
  const auto from_left = orthowatch::solve(z.data(), 8, o);
  CHECK(from_left.points.front().x == 0.0);
  CHECK(from_left.points.front().y == 0.0);
  CHECK(from_left.bends() == 1);
  CHECK(from_left.length() == 3.0);
  CHECK(covers(z, from_left));
  // The mirror image: from (3, 3) in U_R, left along the top, then down into I_first at x = 2.
  o.start = point{3, 3};
  const auto from_right = orthowatch::solve(z.data(), 8, o);
  CHECK(from_right.points.front().x == 3.0);
  CHECK(from_right.bends() == 1);
  CHECK(from_right.length() == 3.0);
  CHECK(covers(z, from_right));
  // (1, 0) lies in U_L and at x >= B: one vertical segment from it up into I_last.
  o.start = point{1, 0};
  const auto vertical = orthowatch::solve(z.data(), 8, o);
  CHECK(vertical.bends() == 0);
  CHECK(vertical.length() == 2.0);
  CHECK(covers(z, vertical));
}

TEST_CASE("Theorem 4: \"axis\" from a start on an end wall") {
  // Z: columns [0, 1] x [0, 1], [1, 2] x [0, 3], [2, 3] x [2, 3].
  const auto z = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});
  orthowatch::solve_options o = optimal_axis_in_x();
  // From (0, 0): the end b = 1 has R = [0, 3]; tail (i) sweeps it at x = 1 from y = 0.
  o.start = point{0, 0};
  const auto corner = orthowatch::solve(z.data(), 8, o);
  CHECK(corner.points == std::vector<point>{{0, 0}, {1, 0}, {1, 3}});
  CHECK(axis_covers(z, corner));
  // From (0, 0.5) a sweep at x = 1 would need a U-turn; the end b = 2 (R = [2, 3], due from
  // x = 1) costs one bend: along y = 0.5 to x = 2, then up to 3.
  o.start = point{0, 0.5};
  const auto middle = orthowatch::solve(z.data(), 8, o);
  CHECK(middle.points == std::vector<point>{{0, 0.5}, {2, 0.5}, {2, 3}});
  CHECK(axis_covers(z, middle));
  // The right wall is the mirror image of the left one.
  o.start = point{3, 3};
  const auto right = orthowatch::solve(z.data(), 8, o);
  CHECK(right.points == std::vector<point>{{3, 3}, {2, 3}, {2, 0}});
  CHECK(axis_covers(z, right));
  // Tail (ii): columns [-3, -1] x [4, 7], [-1, 1] x [6, 7], [1, 3] x [5, 7], [3, 5] x [6, 7].
  // From (-3, 4) the end b = 3 has R = [6, 7], and [-3, 3] x R lies in P (j_R = 0): the route
  // climbs the left wall through R, then runs along the top to b. One bend, length 3 + 6; a
  // sweep at b would cost a second bend.
  const auto t = test::flat({{-3, 4}, {-1, 4}, {-1, 6}, {1, 6}, {1, 5}, {3, 5}, {3, 6}, {5, 6},
                             {5, 7}, {-3, 7}});
  o.start = point{-3, 4};
  const auto sweep_first = orthowatch::solve(t.data(), 10, o);
  CHECK(sweep_first.points == std::vector<point>{{-3, 4}, {-3, 7}, {3, 7}});
  CHECK(axis_covers(t, sweep_first));
}

TEST_CASE("Theorem 8: \"axis\" from a start on neither end wall, and its state limit") {
  // Z from (1, 1.5), on the edge x = 1: the route must reach heights 0 and 3 (the far heights of
  // the two end columns); one vertical U-turn at x = 1 does, with 1 bend and length 1.5 + 3.
  const auto z = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});
  orthowatch::solve_options o = optimal_axis_in_x();
  o.start = point{1, 1.5};
  const auto u_turn = orthowatch::solve(z.data(), 8, o);
  CHECK(u_turn.points.front() == point{1, 1.5});
  CHECK(u_turn.bends() == 1);
  CHECK(u_turn.length() == 4.5);
  CHECK(axis_covers(z, u_turn));
  const auto ring = orthowatch::ring::from_xy(z.data(), 8);
  const orthowatch::slabs s = orthowatch::decompose_x_monotone(ring);
  CHECK(orthowatch::optimal::axis_start_anywhere(s, {1, 1.5}, 1000).points == u_turn.points);
  CHECK_THROWS_AS(orthowatch::optimal::axis_start_anywhere(s, {1, 1.5}, 5),
                  orthowatch::invalid_argument_error);
  // A start inside P, off its boundary: Theorem 8 holds for every start in P.
  o.start = point{0.5, 0.5};
  const auto inside = orthowatch::solve_detailed(z.data(), 8, o);
  CHECK(std::string(inside.solver->function) == "optimal::axis_start_anywhere");
  // The brute force's optimum (tests/oracles/brute_optimal.py): 2 bends, length 4.
  CHECK(inside.found.points == std::vector<point>{{0.5, 0.5}, {1, 0.5}, {1, 0}, {1, 3}});
  CHECK(axis_covers(z, inside.found));
}

TEST_CASE("Theorem 7: \"axis\" without a start, and its state limit") {
  const orthowatch::solve_options o = optimal_axis_in_x();
  // Z: A = 2 >= B = 1. The watch segments of the ends x_1 = x_2 = 1 are the heights 0 and 1 of
  // the column left of x = 1 and 2 and 3 of the one right of x = 2; one vertical segment at
  // x = 1 through [0, 3] meets all four: no bend, length 3.
  const auto z = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});
  const auto vertical = orthowatch::solve(z.data(), 8, o);
  CHECK(vertical.bends() == 0);
  CHECK(vertical.length() == 3.0);
  CHECK(axis_covers(z, vertical));
  // docs/theory/'s counterexample to Conjecture 4: with the ends 4 and 12, L = [0, 3] and
  // R' = [2, 5], and the chords at heights 2 and 3 from x = 4 reach x = 15, past 12. So
  // (4, 0) -> (4, 2) -> (12, 2) -> (12, 5) meets all four watch segments: 2 bends, length 13.
  // (4, 0) -> (4, 3) -> (12, 3) -> (12, 5) costs the same; either may be returned.
  const auto c4 = test::flat({{0, 0}, {4, 0}, {4, 1}, {6, 1}, {6, 2}, {15, 2}, {15, 4}, {18, 4},
                              {18, 5}, {12, 5}, {12, 4}, {11, 4}, {11, 3}, {9, 3}, {9, 4}, {7, 4},
                              {7, 3}, {6, 3}, {6, 4}, {4, 4}, {4, 3}, {3, 3}, {3, 1}, {0, 1}});
  const auto split = orthowatch::solve(c4.data(), 24, o);
  CHECK(split.bends() == 2);
  CHECK(split.length() == 13.0);
  CHECK(axis_covers(c4, split));
  // The programme gives up with invalid_argument_error once it has settled its limit of states.
  const auto ring = orthowatch::ring::from_xy(c4.data(), 24);
  const orthowatch::slabs s = orthowatch::decompose_x_monotone(ring);
  CHECK(orthowatch::optimal::axis_without_start(s, 1000).points == split.points);
  CHECK_THROWS_AS(orthowatch::optimal::axis_without_start(s, 5), orthowatch::invalid_argument_error);
}

TEST_CASE("Theorem 9: \"rect\" from a start in neither box, and its state limit") {
  // Z from (1, 1.5), on the edge x = 1, in neither U_L = [0, 2] x [0, 1] nor U_R = [1, 3] x [2, 3].
  // The route must meet [1, 2] x [0, 1] (the left column's rectangle) and [1, 3] x [2, 3] (the
  // right one's); a straight segment from the start meets at most one, and the vertical U-turn
  // at x = 1 through [1, 2] meets both: 1 bend, length 0.5 + 1.
  const auto z = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});
  orthowatch::solve_options o;
  o.method = orthowatch::algorithm::optimal;
  o.frame = orthowatch::orientation::x;
  o.start = point{1, 1.5};
  const auto u_turn = orthowatch::solve(z.data(), 8, o);
  CHECK(u_turn.points.front() == point{1, 1.5});
  CHECK(u_turn.bends() == 1);
  CHECK(u_turn.length() == 1.5);
  CHECK(covers(z, u_turn));
  const orthowatch::slabs s =
      orthowatch::decompose_x_monotone(orthowatch::ring::from_xy(z.data(), 8));
  CHECK(orthowatch::optimal::rect_start_anywhere(s, {1, 1.5}, 1000).points == u_turn.points);
  CHECK_THROWS_AS(orthowatch::optimal::rect_start_anywhere(s, {1, 1.5}, 5),
                  orthowatch::invalid_argument_error);
  o.max_steps = 5;  // the same limit through solve
  CHECK_THROWS_AS(orthowatch::solve(z.data(), 8, o), orthowatch::invalid_argument_error);
  o.max_steps = 1000;
  CHECK(orthowatch::solve(z.data(), 8, o).points == u_turn.points);
  o.max_steps.reset();
  // docs/theory/'s counterexample to the universal ends: from (4, 0.5) right along y = 0.5 to
  // x = 5, then up to 3, watching the leftmost column through [4, 5] x [1, 2]: 1 bend, 3.5.
  const auto ends = test::flat({{3, 1}, {4, 1}, {4, 0}, {5, 0}, {5, 1}, {6, 1}, {6, 3}, {7, 3},
                                {7, 4}, {5, 4}, {5, 2}, {3, 2}});
  o.start = point{4, 0.5};
  const auto across = orthowatch::solve(ends.data(), 12, o);
  CHECK(across.points == std::vector<point>{{4, 0.5}, {5, 0.5}, {5, 3}});
  CHECK(covers(ends, across));
  // ... and to the universal boxes: from (2, 1) up to 3 and right to 7, watching the rightmost
  // column [11, 12] x [1, 2] through [2, 12] x [1, 2] from the start: 1 bend, 7.
  const auto boxes = test::flat({{-2, 3}, {0, 3}, {0, 2}, {2, 2}, {2, 1}, {3, 1}, {3, 0},
                                 {10, 0}, {10, 1}, {12, 1}, {12, 2}, {11, 2}, {11, 4}, {7, 4},
                                 {7, 3}, {4, 3}, {4, 4}, {-2, 4}});
  o.start = point{2, 1};
  const auto up_right = orthowatch::solve(boxes.data(), 18, o);
  CHECK(up_right.points == std::vector<point>{{2, 1}, {2, 3}, {7, 3}});
  CHECK(covers(boxes, up_right));
}

TEST_CASE("Theorem 9's reaches: the monotone stacks equal a scan") {
  // X_t = the right end of the last slab from t on that holds I_t; X'_t the mirror image.
  std::mt19937 rng(9);
  for (int round = 0; round < 400; ++round) {
    orthowatch::slabs s;
    const int k = 1 + static_cast<int>(rng() % 12);
    for (int t = 0; t <= k; ++t) s.x.push_back(t);
    for (int t = 0; t < k; ++t) {
      const double lo = static_cast<double>(rng() % 5);
      s.lo.push_back(lo);
      s.hi.push_back(lo + 1 + static_cast<double>(rng() % 5));
    }
    const orthowatch::detail::rectangle_reaches reaches(s);
    auto holds = [&](int t, int q) { return s.lo[q] <= s.lo[t] && s.hi[t] <= s.hi[q]; };
    for (int t = 0; t < k; ++t) {
      int right = t, left = t;
      while (right + 1 < k && holds(t, right + 1)) ++right;
      while (left > 0 && holds(t, left - 1)) --left;
      CHECK(reaches.reach_right[t] == s.x[right + 1]);
      CHECK(reaches.reach_left[t] == s.x[left]);
    }
  }
}

TEST_CASE("Theorem 11: a polygon monotone in neither axis is searched; starts inside P") {
  const auto z = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});
  orthowatch::solve_options o;
  o.method = orthowatch::algorithm::optimal;
  o.start = point{0.5, 0.5};  // inside P, in U_L: Theorem 3 holds for every start in its box
  const auto inside = orthowatch::solve_detailed(z.data(), 8, o);
  CHECK(std::string(inside.solver->function) == "optimal::rect_start_in_end_box");
  CHECK(inside.found.points.front() == point{0.5, 0.5});
  CHECK(covers(z, inside.found));
  // The brute force's optimum (tests/oracles/brute_optimal.py): right to x = 1, where the
  // vertical chord meets both arms, then up to y = 2; one bend, length 2.
  CHECK(inside.found.points == std::vector<point>{{0.5, 0.5}, {1, 0.5}, {1, 2}});
  o.start = point{2.5, 0.5};  // outside P
  CHECK_THROWS_AS(orthowatch::solve(z.data(), 8, o), orthowatch::invalid_start_error);
  // A spiral is neither x- nor y-monotone; the search finds its optimum, and stops at a limit.
  const auto spiral = test::flat({{0, 0}, {5, 0}, {5, 5}, {1, 5}, {1, 2}, {3, 2}, {3, 3},
                                  {2, 3}, {2, 4}, {4, 4}, {4, 1}, {0, 1}});
  const auto searched = optimal(spiral);
  CHECK(std::string(searched.solver->function) == "optimal::simple_polygon_search");
  CHECK(searched.proven_optimal());
  CHECK(covers(spiral, searched.found));
  CHECK(searched.found.bends() <=
        test::solve(spiral, visibility::rect, {}, orthowatch::orientation::automatic).bends());
  orthowatch::solve_options limited;
  limited.method = orthowatch::algorithm::optimal;
  limited.max_steps = 10;
  CHECK_THROWS_AS(orthowatch::solve(spiral.data(), 12, limited), orthowatch::step_limit_error);
  CHECK(orthowatch::parse_algorithm("optimal") == orthowatch::algorithm::optimal);
}

TEST_CASE("the default, automatic, is optimal on monotone polygons and heuristic on the others") {
  const auto z = test::flat({{0, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 1}, {0, 1}});
  const orthowatch::solve_options defaults;
  CHECK(defaults.method == orthowatch::algorithm::automatic);
  const auto by_default = orthowatch::solve_detailed(z.data(), 8, defaults);
  CHECK(by_default.method == orthowatch::algorithm::optimal);
  CHECK(by_default.found.points == optimal(z).found.points);
  // A spiral is monotone in neither direction: the heuristic's route (the paper's path
  // method's, simplified), replaced by the search's optimum, which finishes in auto's steps.
  const auto spiral = test::flat({{0, 0}, {5, 0}, {5, 5}, {1, 5}, {1, 2}, {3, 2}, {3, 3},
                                  {2, 3}, {2, 4}, {4, 4}, {4, 1}, {0, 1}});
  const auto path = orthowatch::solve_detailed(spiral.data(), 12, defaults);
  CHECK(path.method == orthowatch::algorithm::optimal);
  CHECK(path.found.points == optimal(spiral).found.points);
  const auto paper = test::solve(spiral, visibility::rect, {}, orthowatch::orientation::automatic);
  CHECK(path.found.bends() <= paper.bends());
  CHECK(covers(spiral, path.found));
  // Pinned to the x frame, a y-monotone comb is not x-monotone: the search (which has no
  // frame); "auto" finds the y frame's programme.
  const auto comb = test::flat({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}});
  orthowatch::solve_options in_x;
  in_x.frame = orthowatch::orientation::x;
  CHECK(std::string(orthowatch::solve_detailed(comb.data(), 8, in_x).solver->function) ==
        "optimal::simple_polygon_search");
  const auto comb_auto = orthowatch::solve_detailed(comb.data(), 8, defaults);
  CHECK(comb_auto.method == orthowatch::algorithm::optimal);
  CHECK(comb_auto.frame == orthowatch::orientation::y);
  // At the step limit "optimal" raises step_limit_error; auto returns the heuristic's route.
  orthowatch::solve_options limited;
  limited.model = visibility::axis;
  limited.max_steps = 1;
  const auto fallback = orthowatch::solve_detailed(z.data(), 8, limited);
  CHECK(fallback.method == orthowatch::algorithm::heuristic);
  CHECK(axis_covers(z, fallback.found));
  limited.method = orthowatch::algorithm::optimal;
  CHECK_THROWS_AS(orthowatch::solve(z.data(), 8, limited), orthowatch::step_limit_error);
  CHECK(orthowatch::parse_algorithm("auto") == orthowatch::algorithm::automatic);
  CHECK(std::string(orthowatch::algorithm_name(orthowatch::algorithm::automatic)) == "auto");
}

TEST_CASE("Theorems 8 and 9's A* bounds are consistent: no move lowers them more than it costs") {
  // rest_bounds (detail/grid_search.hpp, docs/theory/ Lemma 15) on random slab lists: at
  // every state of random pairs of ends, for every move the search makes, bound(u) <= cost(u ->
  // w) + bound(w) in (bends, length) order, and both are 0 once both ends are reached.
  std::mt19937 rng(15);
  long moves = 0, tight = 0;
  for (int round = 0; round < 200; ++round) {
    orthowatch::slabs s;
    const int k = 1 + static_cast<int>(rng() % 10);
    s.x.push_back(0);
    for (int t = 0; t < k; ++t) {
      s.x.push_back(s.x.back() + 1 + static_cast<double>(rng() % 3));
      double lo, hi;
      do {  // neighbours overlap in more than a point
        lo = static_cast<double>(rng() % 7);
        hi = lo + 1 + static_cast<double>(rng() % 6);
      } while (t > 0 && !(lo < s.hi.back() && hi > s.lo.back()));
      s.lo.push_back(lo);
      s.hi.push_back(hi);
    }
    // A slab boundary, or halfway into the slab right of it (never past the last boundary:
    // start_grid's precondition, issue 23).
    const std::size_t at = rng() % s.x.size();
    const double into = at + 1 < s.x.size() ? 0.5 * static_cast<double>(rng() % 2) : 0.0;
    const point start{s.x[at] + into, s.lo[0]};
    const orthowatch::detail::start_grid g(s, start);
    const orthowatch::detail::rest_bounds rest(g);
    const std::size_t n = g.x.size();
    for (int pair = 0; pair < 6; ++pair) {
      std::size_t ia = rng() % n, ib = rng() % n;
      if (ia > ib) std::swap(ia, ib);
      const auto tables = rest.tables_for(ia, ib);
      auto bound = [&](std::size_t i, std::size_t v, unsigned d, unsigned f) {
        double length = 0;
        REQUIRE(rest.length(length, i, v, f, ia, ib, tables));
        return std::make_pair(rest.bends(i, v, d, f, ia, ib), length);
      };
      for (std::size_t i = ia; i <= ib; ++i)
        for (std::size_t v = g.cut_lo[i]; v <= g.cut_hi[i]; ++v)
          for (unsigned d = 0; d < 4; ++d)
            for (unsigned f = 0; f < 4; ++f) {
              if ((i == ia && !(f & 1u)) || (i == ib && !(f & 2u))) continue;
              const auto here = bound(i, v, d, f);
              if (f == 3) CHECK(here == std::make_pair(0, 0.0));
              for (unsigned dir = 0; dir < 4; ++dir) {
                std::size_t j = i, w = v;
                if (dir == 0 && (i == ib || v < g.run_lo[i] || v > g.run_hi[i])) continue;
                if (dir == 1 && (i == ia || v < g.run_lo[i - 1] || v > g.run_hi[i - 1]))
                  continue;
                if (dir == 2 && v == g.cut_hi[i]) continue;
                if (dir == 3 && v == g.cut_lo[i]) continue;
                if (dir == 0) ++j;
                if (dir == 1) --j;
                if (dir == 2) ++w;
                if (dir == 3) --w;
                const unsigned reached = f | (j == ia ? 1u : 0u) | (j == ib ? 2u : 0u);
                const auto there = bound(j, w, dir, reached);
                const int bends = dir == d ? 0 : 1;
                const double length = dir < 2 ? std::abs(g.x[j] - g.x[i])
                                              : std::abs(g.y[w] - g.y[v]);
                ++moves;
                REQUIRE(here.first <= bends + there.first);
                if (here.first == bends + there.first) {
                  REQUIRE(here.second <= length + there.second);
                  tight += here.second == length + there.second && here.second > 0;
                }
              }
            }
    }
  }
  CHECK(moves > 100000);
  CHECK(tight > 1000);  // the bounds are not trivially loose
}
