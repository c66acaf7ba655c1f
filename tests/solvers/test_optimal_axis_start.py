"""algorithm="optimal" under "axis" from any start (docs/theory/axis-start-anywhere.md, Theorem 8).

Starts on an end wall have Theorem 4's solver (tests/solvers/test_optimal_axis.py). Every other start is
solved by a search over every route on the grid of Lemma 3, with Lemma 13's four watch segments
as the coverage test (optimal_axis_start.hpp); nothing about the route's shape is assumed.

- Against the exact brute force (tests/oracles/brute_optimal.py): equal bends and exactly equal length,
  the route starting at s and covering (brute_coverage), at four boundary starts (two vertices,
  an edge midpoint, a quarter point) of 1,500 generated polygons of 1-8 slabs, and at two of
  120 column polygons and 120 two-sided polygons, in CI (3,000 / 600 / 600 polygons in the full
  sweep, the generated ones of up to 10 slabs).
- Against Theorem 8 in Python (tests/theory/extreme_visits.py, Fractions) on larger polygons, at
  extreme magnitudes and with non-integer coordinates; in the y frame; the Z polygon by hand;
  the step limit. (Never worse than the paper's or the heuristic's route from the same start:
  tests/solvers/test_optimal_axis.py, for wall starts and others alike.)
Every route is also checked by the exact CGAL verifier (conftest.py).
"""

from __future__ import annotations

import numpy as np
import pytest

import orthowatch

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum
from tests.solvers.starts import on_a_wall
from tests.support.columns import column_polygon, two_sided_polygon
from tests.support.sweep import FULL, boundary_starts, exact_length, remapped
from tests.theory.extreme_visits import best_route_from

N_GENERATED = 3000 if FULL else 1500
N_COLUMNS = 600 if FULL else 120


def solve_from(P, s, **options):
    return orthowatch.solve(np.asarray(P, dtype=float), visibility="axis", algorithm="optimal",
                            start=s, **options)


def cost(route):
    return route.bends, exact_length(route.points)


def assert_optimal_from(P, s):
    route = solve_from(P, s, orientation="x")
    ring = np.asarray(P).tolist()
    expected = optimum(ring, "axis", start=s)
    assert tuple(route.points[0]) == tuple(s), (ring, s, route.points)
    assert cost(route) == expected[:2], (ring, s, route.points, expected)
    assert covers(ring, route.points.tolist(), "axis"), (ring, s)
    return route


@pytest.mark.parametrize("block", range(0, N_GENERATED, 500))
def test_optimal_axis_from_any_start_equals_the_brute_force(block):
    slabs = 10 if FULL else 8
    bends_seen, off_walls, turning_back = set(), 0, 0
    for i in range(block, min(block + 500, N_GENERATED)):
        P = orthowatch.generate(slabs=1 + i % slabs, seed=1100000 + i)
        for s in boundary_starts(P, i, 4):
            route = assert_optimal_from(P, s)
            bends_seen.add(route.bends)
            off_walls += not on_a_wall(P, s)
            xs = route.points[:, 0]
            turning_back += bool(np.any(np.diff(xs) > 0) and np.any(np.diff(xs) < 0))
    assert len(bends_seen) >= 4, bends_seen
    assert off_walls >= 1000, off_walls
    assert turning_back >= 20, turning_back  # optima that run one way, then the other


@pytest.mark.parametrize("family", ["columns", "two-sided"])
def test_optimal_axis_from_any_start_on_column_polygons(family):
    make = column_polygon if family == "columns" else two_sided_polygon
    bends_seen = set()
    for i in range(N_COLUMNS):
        P = np.array(make(1200000 + i), dtype=float)
        for s in boundary_starts(P, i, 2):
            bends_seen.add(assert_optimal_from(P, s).bends)
    assert len(bends_seen) >= 4, bends_seen


def test_optimal_axis_from_any_start_on_larger_polygons_equals_theorem_8_in_python():
    for i in range(30 if FULL else 6):
        P = orthowatch.generate(20 + 4 * i, seed=1300000 + i)
        for s in boundary_starts(P, i, 2):
            assert cost(solve_from(P, s, orientation="x")) == best_route_from(P.tolist(), s)[:2]


def test_optimal_axis_from_any_start_in_the_y_frame():
    """Combs and snakes are y-monotone only: the route is found with x and y swapped."""
    for kind in ("comb", "snake"):
        for i in range(6):
            P = orthowatch.generate(16 + 4 * i, kind=kind, seed=1400000 + i)
            for s in boundary_starts(P, i, 2):
                route = solve_from(P, s)
                assert route.orientation == "y" and tuple(route.points[0]) == s
                want = best_route_from(P[:, ::-1].tolist(), (s[1], s[0]))
                assert cost(route) == want[:2], (kind, P.tolist(), s)


def test_optimal_axis_from_any_start_is_exact_at_extreme_magnitudes():
    """x near 1e-300 and y near 1e300 with an offset: the search takes the exact_sum path."""
    for i in range(20):
        P = orthowatch.generate(slabs=2 + i % 6, seed=1500000 + i).astype(float)
        high = P[:, 1] > np.median(P[:, 1])
        Q = np.column_stack([P[:, 0] * 1e-300, P[:, 1] * 1e300 + 7e299 * high])
        for s in boundary_starts(Q, i, 2):
            s = tuple(Q[np.argmin(np.abs(Q[:, 0] - s[0]) + np.abs(Q[:, 1] - s[1]))])  # a vertex
            route = solve_from(Q, s, orientation="x")
            assert cost(route) == best_route_from(Q.tolist(), s)[:2], (Q.tolist(), s)


def test_optimal_axis_from_any_start_with_non_integer_coordinates():
    rng = np.random.default_rng(9)
    for i in range(30):
        Q = remapped(orthowatch.generate(slabs=2 + i % 8, seed=1600000 + i), rng)
        for s in boundary_starts(Q, i, 2):
            route = solve_from(Q, s, orientation="x")
            assert cost(route) == best_route_from(Q.tolist(), s)[:2], (Q.tolist(), s)


def test_optimal_axis_from_the_middle_of_the_z_polygon_by_hand():
    """Z = (0,0),(2,0),(2,2),(3,2),(3,3),(1,3),(1,1),(0,1) from (1, 1.5), on the edge x = 1 and on
    neither end wall. The route must reach heights 0 and 3 (the end columns' far heights) and
    cannot do so from (1, 1.5) with one segment: one vertical U-turn at x = 1 costs 1 bend and
    1.5 + 3."""
    Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
    route = solve_from(Z, (1, 1.5), orientation="x")
    assert (route.bends, route.length) == (1, 4.5)
    assert optimum(Z, "axis", start=(1, 1.5))[:2] == (1, 4.5)


def test_optimal_axis_from_any_start_stops_at_its_state_limit():
    """About 2 s: 10^5 vertices need more than 2^22 states from a start off the walls."""
    P = orthowatch.generate(100_000, seed=3)
    s = boundary_starts(P, 1, 1)[0]
    assert not on_a_wall(P, s)
    with pytest.raises(orthowatch.InvalidArgumentError,
                       match=r"Theorem 8\); this polygon needs more than its limit of 4194304 "
                             r"steps"):
        orthowatch._api.solve(P, visibility="axis", algorithm="optimal", start=s,
                              orientation="x")  # not verified: large
