"""algorithm="optimal" under "rect" from a start in neither of Theorem 3's boxes (docs/theory/,
Lemma 14 and Theorem 9).

Starts in U_L or U_R have Theorem 3's O(n) solver (tests/solvers/test_optimal_start.py). Every other
start is solved by a search over every route on the grid of Lemma 3, with Lemma 1's rectangles
as the coverage test (optimal_rect_start.hpp); nothing about the route's shape is assumed.

- Lemma 14 (a grid point meets an index interval of the left rectangles, and one of the right
  ones; a route can meet a union of several) against tests/theory/rect_start.py's rectangles, which are
  computed per column from Lemma 1 directly.
- Against the exact brute force (tests/oracles/brute_optimal.py): equal bends and exactly equal length,
  the route starting at s and covering (brute_coverage), at every start outside both boxes among
  eight boundary starts of 1,500 generated polygons of 1-8 slabs, and at two of 120 column and
  120 two-sided polygons, in CI (3,000 / 600 / 600 polygons in the full sweep, the generated
  ones of up to 10 slabs).
- Against Theorem 9 in Python (tests/theory/rect_start.py, Fractions, one bit per column) on larger
  polygons, at extreme magnitudes and with non-integer coordinates; in the y frame; the Z
  polygon by hand; never worse than the paper's or the heuristic's route; the step limit.
- Conjecture 5: the same Python search restricted to one interval per side finds the optimum.
Every route is also checked by the exact CGAL verifier (conftest.py).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

import orthowatch

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum
from tests.solvers.starts import box_of, starts_of
from tests.support.columns import column_polygon, two_sided_polygon
from tests.support.sweep import FULL, boundary_starts, exact_length, remapped
from tests.theory.end_constraints import as_fraction_ring, columns
from tests.theory.rect_start import best_rect_route_from, met_columns, witness_rectangles

N_GENERATED = 3000 if FULL else 1500
N_COLUMNS = 600 if FULL else 120


def solve_from(P, s, **options):
    return orthowatch.solve(np.asarray(P, dtype=float), algorithm="optimal", start=s, **options)


def cost(route):
    return route.bends, exact_length(route.points)


def turns_back(route) -> bool:
    """Does the route move both right and left?"""
    steps = np.diff(route.points[:, 0])
    return bool(np.any(steps > 0) and np.any(steps < 0))


def assert_optimal_from(P, s):
    route = solve_from(P, s, orientation="x")
    ring = np.asarray(P).tolist()
    expected = optimum(ring, "rect", start=s)
    assert tuple(route.points[0]) == tuple(s), (ring, s, route.points)
    assert cost(route) == expected[:2], (ring, s, route.points, expected)
    assert covers(ring, route.points.tolist(), "rect"), (ring, s)
    return route


def outside_starts(P, seed):
    return [s for s in starts_of(P, seed) if box_of(P, s) is None]


def grid_of(cols):
    xs = sorted({c[0] for c in cols} | {cols[-1][1]})
    ys = sorted({v for c in cols for v in c[2:]})
    return xs, ys


def index_runs(indices):
    """The number of maximal runs of consecutive integers in a sorted list."""
    return sum(1 for k, j in enumerate(indices) if k == 0 or indices[k - 1] + 1 != j)


def test_a_grid_point_meets_an_interval_of_the_rectangles_on_each_side():
    """Lemma 14: along the nest left of a the intervals I_j grow towards a while the reaches X_j
    shrink, so the left rectangles a point lies in are consecutive; likewise on the right."""
    points = 0
    for i in range(300):
        P = orthowatch.generate(slabs=2 + i % 8, seed=1700000 + i)
        cols = columns(as_fraction_ring(P.tolist()))
        xs, ys = grid_of(cols)
        for a in xs:
            for b in (x for x in xs if x >= a):
                ends = witness_rectangles(cols, a, b)
                if ends is None:
                    continue
                for x in (x for x in xs if a <= x <= b):
                    for y in ys:
                        for side in ends:
                            assert index_runs(met_columns(side, (x, y))) <= 1, (P.tolist(), a, b)
                        points += 1
    assert points >= 10_000, points


# Columns [0, 1] x [4, 5], [1, 2] x [3, 6], [2, 3] x [2, 7], [3, 4] x [2, 6], [4, 6] x [2, 5],
# [6, 7] x [2, 3]: for a = 3 the left rectangles are [3, 6] x [4, 5], [3, 4] x [3, 6] and
# [3, 3] x [2, 7].
SPLIT = [(0, 4), (1, 4), (1, 3), (2, 3), (2, 2), (7, 2), (7, 3), (6, 3), (6, 5), (4, 5), (4, 6),
         (3, 6), (3, 7), (2, 7), (2, 6), (1, 6), (1, 5), (0, 5)]


def test_a_route_can_meet_a_union_of_intervals():
    """(3, 2) -> (6, 2) -> (6, 4) meets the first left rectangle (at (6, 4)) and the third (at
    (3, 2)) but not the second, which it passes to the right of x = 4 and below y = 3: so a
    state of Theorem 9's search must keep a union of index intervals. (The optimum from (3, 2)
    is the vertical segment to (3, 4), which meets all three at x = 3 and every right one at
    (3, 2).)"""
    cols = columns(as_fraction_ring(SPLIT))
    left, _ = witness_rectangles(cols, 3, 6)
    assert left == [(3, 6, 4, 5), (3, 4, 3, 6), (3, 3, 2, 7)]
    met = set()
    for p in grid_points_on([(3, 2), (6, 2), (6, 4)], cols):
        met |= set(met_columns(left, p))
    assert sorted(met) == [0, 2]
    route = assert_optimal_from(np.array(SPLIT, dtype=float), (3.0, 2.0))
    assert route.points.tolist() == [[3, 2], [3, 4]]


def grid_points_on(route, cols):
    """The grid points the route passes, in order."""
    xs, ys = grid_of(cols)
    xs = sorted(set(xs) | {p[0] for p in route})
    ys = sorted(set(ys) | {p[1] for p in route})
    out = [route[0]]
    for p, q in zip(route, route[1:]):
        if p[1] == q[1]:
            line = [x for x in xs if min(p[0], q[0]) <= x <= max(p[0], q[0])]
            out += [(x, p[1]) for x in (line if q[0] > p[0] else line[::-1])][1:]
        else:
            line = [y for y in ys if min(p[1], q[1]) <= y <= max(p[1], q[1])]
            out += [(p[0], y) for y in (line if q[1] > p[1] else line[::-1])][1:]
    return out


def test_conjecture_5_one_interval_per_side_at_every_prefix_loses_nothing():
    """Conjecture 5 (checked, not proved): the search restricted to routes whose every prefix
    meets one run of left rectangles and one of right ones finds the optimum. (By hand: all
    3,491 outside starts of 300 generated, 300 column and 300 two-sided polygons.)"""
    checked = 0
    for i in range(120 if FULL else 40):
        for P in (orthowatch.generate(slabs=2 + i % 7, seed=2800000 + i),
                  np.array(column_polygon(2900000 + i), dtype=float),
                  np.array(two_sided_polygon(2950000 + i), dtype=float)):
            for s in outside_starts(P, i)[:2]:
                route = solve_from(P, s, orientation="x")
                restricted = best_rect_route_from(P.tolist(), s, one_interval=True)
                assert restricted is not None and restricted[:2] == cost(route), (P.tolist(), s)
                checked += 1
    assert checked >= 100, checked


@pytest.mark.parametrize("block", range(0, N_GENERATED, 500))
def test_optimal_rect_from_any_start_equals_the_brute_force(block):
    slabs = 10 if FULL else 8
    bends_seen, starts, turning_back = set(), 0, 0
    for i in range(block, min(block + 500, N_GENERATED)):
        P = orthowatch.generate(slabs=1 + i % slabs, seed=1800000 + i)
        for s in outside_starts(P, i):
            route = assert_optimal_from(P, s)
            bends_seen.add(route.bends)
            starts += 1
            turning_back += turns_back(route)
    assert len(bends_seen) >= 4, bends_seen
    assert starts >= 1000, starts
    assert turning_back >= 20, turning_back  # optima that run one way, then the other


@pytest.mark.parametrize("family", ["columns", "two-sided"])
def test_optimal_rect_from_any_start_on_column_polygons(family):
    make = column_polygon if family == "columns" else two_sided_polygon
    bends_seen, outside = set(), 0
    for i in range(N_COLUMNS):
        P = np.array(make(1900000 + i), dtype=float)
        for s in boundary_starts(P, i, 2):
            bends_seen.add(assert_optimal_from(P, s).bends)
            outside += box_of(P, s) is None
    assert len(bends_seen) >= 4, bends_seen
    assert outside >= N_COLUMNS // 2, outside


def test_optimal_rect_from_any_start_on_larger_polygons_equals_theorem_9_in_python():
    checked = 0
    for i in range(30 if FULL else 8):
        P = orthowatch.generate(20 + 4 * i, seed=2000000 + i)
        for s in outside_starts(P, i)[:2]:
            want = best_rect_route_from(P.tolist(), s)
            assert cost(solve_from(P, s, orientation="x")) == want[:2], (P.tolist(), s)
            checked += 1
    assert checked >= 10, checked


def test_optimal_rect_from_any_start_in_the_y_frame():
    """Combs and snakes are y-monotone only: the route is found with x and y swapped."""
    searched = 0
    for kind in ("comb", "snake"):
        for i in range(6):
            P = orthowatch.generate(16 + 4 * i, kind=kind, seed=2100000 + i)
            for s in boundary_starts(P, i, 2):
                route = solve_from(P, s)
                assert route.orientation == "y" and tuple(route.points[0]) == s
                want = best_rect_route_from(P[:, ::-1].tolist(), (s[1], s[0]))
                assert cost(route) == want[:2], (kind, P.tolist(), s)
                searched += box_of(P[:, ::-1], (s[1], s[0])) is None
    assert searched >= 6, searched


def test_optimal_rect_from_any_start_is_exact_at_extreme_magnitudes():
    """x near 1e-300 and y near 1e300 with an offset: the search takes the exact_sum path."""
    checked = 0
    for i in range(20):
        P = orthowatch.generate(slabs=2 + i % 6, seed=2200000 + i).astype(float)
        high = P[:, 1] > np.median(P[:, 1])
        Q = np.column_stack([P[:, 0] * 1e-300, P[:, 1] * 1e300 + 7e299 * high])
        for s in [tuple(v) for v in Q[:: max(1, len(Q) // 3)]]:  # vertices
            if box_of(Q, s) is not None:
                continue
            route = solve_from(Q, s, orientation="x")
            assert cost(route) == best_rect_route_from(Q.tolist(), s)[:2], (Q.tolist(), s)
            checked += 1
    assert checked >= 10, checked


def test_optimal_rect_from_any_start_with_non_integer_coordinates():
    rng = np.random.default_rng(11)
    checked = 0
    for i in range(30):
        Q = remapped(orthowatch.generate(slabs=2 + i % 8, seed=2300000 + i), rng)
        for s in outside_starts(Q, i)[:2]:
            route = solve_from(Q, s, orientation="x")
            assert cost(route) == best_rect_route_from(Q.tolist(), s)[:2], (Q.tolist(), s)
            checked += 1
    assert checked >= 20, checked


def test_optimal_rect_from_any_start_is_never_worse_than_paper_or_heuristic():
    strictly = compared = 0
    for seed in range(40):
        P = orthowatch.generate(20 + 10 * (seed % 8), seed=2400000 + seed)
        for s in outside_starts(P, seed)[:3]:
            best = solve_from(P, s, orientation="x")
            for algorithm in ("paper", "heuristic"):
                other = orthowatch.solve(P, algorithm=algorithm, start=s, orientation="x")
                assert cost(best) <= cost(other), (seed, s, algorithm)
                strictly += cost(best) < cost(other)
                compared += 1
    assert compared >= 100 and strictly >= compared // 4, (compared, strictly)


def test_optimal_rect_from_the_middle_of_the_z_polygon_by_hand():
    """Z = (0,0),(2,0),(2,2),(3,2),(3,3),(1,3),(1,1),(0,1) from (1, 1.5), in neither box. The
    route must meet [1, 2] x [0, 1] (the left column's rectangle) and [1, 3] x [2, 3] (the right
    one's); a straight segment from (1, 1.5) meets one of them at most, and the vertical U-turn
    at x = 1 meets both: 1 bend, length 1/2 + 1."""
    Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
    route = solve_from(Z, (1, 1.5), orientation="x")
    assert (route.bends, route.length) == (1, 1.5)
    assert optimum(Z, "rect", start=(1, 1.5))[:2] == (1, Fraction(3, 2))


def test_optimal_rect_from_any_start_stops_at_its_state_limit():
    """About 6 s: a start in the middle of 3·10^5 vertices needs more than 2^22 steps (A*'s
    bounds let 10^5 vertices finish from most such starts). Its height is outside the end
    walls' intervals I_first and I_last, so it is in neither box."""
    P = orthowatch.generate(300_000, seed=3)
    x = P[:, 0]
    walls = [P[x == end, 1] for end in (x.min(), x.max())]
    middle = [tuple(map(float, p)) for p in P[len(P) // 2:]
              if all(not ys.min() <= p[1] <= ys.max() for ys in walls)]
    with pytest.raises(orthowatch.InvalidArgumentError,
                       match=r"Theorem 9\); this polygon needs more than its limit of 4194304 "
                             r"steps"):
        orthowatch._api.solve(P, visibility="rect", algorithm="optimal", start=middle[0],
                              orientation="x")  # not verified: large
