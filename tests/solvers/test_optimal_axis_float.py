"""algorithm="optimal" under "axis" without a start (docs/theory/axis-float-programme.md, Theorem 7).

Theorem 6 (every optimum is an x-monotone staircase) and Lemma 13 (a route covers iff it meets
four watch segments) make the optimum a shortest path over (boundary, height, segments met, last
move) per pair of ends; the C++ core (optimal_axis_float.hpp) searches it.

- Against the exact brute force (tests/oracles/brute_optimal.py, which searches every route): equal
  bends and exactly equal length, and the route covers (brute_coverage, independent of the
  solver), on 2,000 generated polygons of 1-8 slabs, 300 column polygons and 300 two-sided
  polygons (3,000, 1,000 and 1,000 of them in the full sweep).
- Against the Python programmes on larger polygons: tests/theory/extreme_visits.py (Theorem 7 in
  Fractions) and tests/theory/staircase_dp.py (built on Lemma 2, not on Lemma 13).
- In the y frame, at extreme magnitudes (exact_sum's exact path), with non-integer
  coordinates, and never worse than the paper's or the heuristic's route.
- The state limit: a polygon beyond it is refused, with the limit in the message.
Every route is also checked by the exact CGAL verifier (conftest.py).
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

import orthowatch

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum
from tests.support.columns import column_polygon, two_sided_polygon
from tests.support.sweep import FULL, exact_length, remapped
from tests.theory.extreme_visits import best_staircase_by_extremes
from tests.theory.staircase_dp import best_staircase_axis

N_GENERATED = 3000 if FULL else 2000
N_COLUMNS = 1000 if FULL else 300


def solve_axis(P, **options):
    return orthowatch.solve(np.asarray(P, dtype=float), visibility="axis", algorithm="optimal",
                            **options)


def cost(route):
    return route.bends, exact_length(route.points)


def assert_optimal(P):
    route = solve_axis(P, orientation="x")
    expected = optimum(np.asarray(P).tolist(), "axis")
    assert cost(route) == expected[:2], (np.asarray(P).tolist(), route.points, expected)
    assert covers(np.asarray(P).tolist(), route.points.tolist(), "axis"), np.asarray(P).tolist()
    return route


@pytest.mark.parametrize("block", range(0, N_GENERATED, 500))
def test_optimal_axis_float_equals_the_brute_force(block):
    slabs = 10 if FULL else 8
    bends_seen, short = set(), 0
    for i in range(block, min(block + 500, N_GENERATED)):
        P = orthowatch.generate(slabs=1 + i % slabs, seed=990000 + i)
        route = assert_optimal(P)
        bends_seen.add(route.bends)
        # routes that watch an end column from outside it
        short += np.ptp(route.points[:, 0]) < np.ptp(P[:, 0])
    assert len(bends_seen) >= 4, bends_seen
    assert short >= 100, short


@pytest.mark.parametrize("family", ["columns", "two-sided"])
def test_optimal_axis_float_on_column_polygons_equals_the_brute_force(family):
    make = column_polygon if family == "columns" else two_sided_polygon
    bends_seen = set()
    for i in range(N_COLUMNS):
        bends_seen.add(assert_optimal(make(1000000 + i)).bends)
    assert len(bends_seen) >= 5, bends_seen


def test_optimal_axis_float_on_larger_polygons_equals_the_python_programmes():
    for i in range(60 if FULL else 24):
        P = orthowatch.generate(20 + 4 * i, seed=1010000 + i)
        assert cost(solve_axis(P, orientation="x")) == best_staircase_by_extremes(P.tolist())[:2]
    for i in range(40 if FULL else 12):
        P = column_polygon(1020000 + i, 16)
        assert cost(solve_axis(P, orientation="x")) == best_staircase_axis(P)[:2], P


def test_optimal_axis_float_in_the_y_frame():
    """Combs and snakes are y-monotone only: the route is found with x and y swapped."""
    for kind in ("comb", "snake"):
        for i in range(10):
            P = orthowatch.generate(24 + 8 * i, kind=kind, seed=1030000 + i)
            route = solve_axis(P)
            assert route.orientation == "y"
            want = best_staircase_by_extremes(P[:, ::-1].tolist())
            assert cost(route) == want[:2], (kind, P.tolist())


def test_optimal_axis_float_lengths_are_exact_at_extreme_magnitudes():
    """x near 1e-300 and y near 1e300 with an offset: the lengths do not add exactly in doubles,
    so the search takes the exact_sum path."""
    for i in range(40):
        P = orthowatch.generate(slabs=2 + i % 7, seed=1040000 + i).astype(float)
        high = P[:, 1] > np.median(P[:, 1])
        Q = np.column_stack([P[:, 0] * 1e-300, P[:, 1] * 1e300 + 7e299 * high])
        assert cost(solve_axis(Q, orientation="x")) == best_staircase_by_extremes(Q.tolist())[:2]


def test_optimal_axis_float_with_non_integer_coordinates():
    rng = np.random.default_rng(7)
    for i in range(60):
        Q = remapped(orthowatch.generate(slabs=2 + i % 12, seed=1050000 + i), rng)
        assert cost(solve_axis(Q, orientation="x")) == best_staircase_by_extremes(Q.tolist())[:2]


def test_optimal_axis_float_is_never_worse_than_the_paper_or_the_heuristic():
    better = total = 0
    for i in range(150):
        P = orthowatch.generate(slabs=2 + i % 8, seed=1060000 + i)
        best = cost(solve_axis(P, orientation="x"))
        for algorithm in ("paper", "heuristic"):
            other = cost(orthowatch.solve(P, visibility="axis", algorithm=algorithm,
                                          orientation="x"))
            assert best <= other, (P.tolist(), algorithm)
            better += best < other
            total += 1
    assert better >= total // 10, (better, total)


def test_optimal_axis_float_on_the_issue_examples_by_hand():
    """The Z polygon: one vertical segment at some x in [1, 2] from y = 0 to y = 3 covers it
    (0 bends, length 3), and nothing shorter does: the route must reach heights 0 and 3 (the
    two end columns' far heights). The paper's route has 2 bends."""
    Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
    route = solve_axis(Z, orientation="x")
    assert (route.bends, route.length) == (0, 3.0)
    assert route.points[0, 0] == route.points[1, 0] and 1 <= route.points[0, 0] <= 2
    assert sorted(route.points[:, 1].tolist()) == [0.0, 3.0]


def test_optimal_axis_float_refuses_beyond_its_state_limit():
    """About 6 s: the search gives up after 2^25 steps (generate(n) needs about 10n; 10^6
    vertices are solved in about 2.5 s)."""
    P = orthowatch.generate(6_000_000, seed=1)
    with pytest.raises(orthowatch.InvalidArgumentError,
                       match=r"Theorem 7\); this polygon needs more than its limit of "
                             r"33554432 steps"):
        orthowatch._api.solve(P, visibility="axis", algorithm="optimal")  # not verified: large


def test_cli_runs_optimal_axis_without_a_start(tmp_path):
    path = tmp_path / "z.json"
    path.write_text(json.dumps({"vertices": [[0, 0], [2, 0], [2, 2], [3, 2], [3, 3], [1, 3],
                                             [1, 1], [0, 1]]}))
    out = subprocess.run([sys.executable, "-m", "orthowatch", "solve", str(path), "--algorithm",
                          "optimal", "--visibility", "axis", "--orientation", "x", "--json"],
                         capture_output=True, text=True, check=True)
    result = json.loads(out.stdout)
    assert result["algorithm"] == "optimal" and (result["bends"], result["length"]) == (0, 3.0)
