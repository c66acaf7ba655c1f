"""algorithm="optimal" under "axis" from a start on an end wall (docs/theory/axis-start-on-wall.md, Theorem 4).

Lemma 7: from a start s on the leftmost wall some optimal route is a staircase going right.
Theorem 4: the best one is a chain route with one of two tails, which the C++ core
(optimal_axis.hpp) reads off Theorem 2's entries in O(n). A start on the rightmost wall is the
mirror image. Other starts are Theorem 8's (tests/solvers/test_optimal_axis_start.py), and "axis"
without a start is Theorem 7's (tests/solvers/test_optimal_axis_float.py).

- Against the exact brute force (tests/oracles/brute_optimal.py, which searches every route from s):
  equal bends and exactly equal length, the route starting at s and covering (brute_coverage,
  independent of the solver), at the two corners, the midpoint and a quarter point of both walls
  of 2,000 generated polygons of 1-8 slabs (3,000 of 1-10 slabs in the full sweep).
- Against tests/theory/wall_tail.py (Theorem 4's candidates priced by a plain programme over every
  height, in Python) on larger polygons, and in the y frame.
- Never worse than the paper's or the heuristic's route from the same start.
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
from tests.support.sweep import FULL, boundary_starts, exact_length, remapped
from tests.theory.end_constraints import as_fraction_ring
from tests.theory.wall_tail import best_from_wall_by_tails

N_POLYGONS = 3000 if FULL else 2000


def wall_points(P):
    """Starts on the two end walls of an x-monotone polygon: the corners, the midpoint and a
    quarter point of each."""
    x = P[:, 0]
    out = []
    for wall in (x.min(), x.max()):
        ys = P[x == wall, 1]
        lo, hi = float(ys.min()), float(ys.max())
        out += [(float(wall), y) for y in (lo, hi, (lo + hi) / 2, lo + (hi - lo) / 4)]
    return out


def reference_cost(P, s):
    """Theorem 4 priced by tests/theory/wall_tail.py; the rightmost wall by reflecting P in x."""
    if s[0] == P[:, 0].min():
        return best_from_wall_by_tails(as_fraction_ring(P.tolist()), s)
    mirrored = (np.asarray(P) * [-1, 1]).tolist()
    return best_from_wall_by_tails(as_fraction_ring(mirrored), (-s[0], s[1]))


def cost(route):
    return route.bends, exact_length(route.points)


@pytest.mark.parametrize("block", range(0, N_POLYGONS, 500))
def test_optimal_axis_from_a_wall_equals_the_brute_force(block):
    slabs = 10 if FULL else 8
    bends_seen, short = set(), 0
    for i in range(block, min(block + 500, N_POLYGONS)):
        P = orthowatch.generate(slabs=1 + i % slabs, seed=870000 + i)
        for s in wall_points(P):
            route = orthowatch.solve(P, visibility="axis", algorithm="optimal", start=s,
                                     orientation="x")
            expected = optimum(P.tolist(), "axis", start=s)
            assert tuple(route.points[0]) == s, (P.tolist(), s, route.points)
            assert cost(route) == expected[:2], (P.tolist(), s, route.points, expected)
            assert covers(P.tolist(), route.points.tolist(), "axis"), (P.tolist(), s)
            bends_seen.add(route.bends)
            # routes that stop short of the far wall and watch its columns from outside
            short += route.points[:, 0].max() - route.points[:, 0].min() < np.ptp(P[:, 0])
    assert len(bends_seen) >= 4, bends_seen
    assert short >= 100, short


def test_optimal_axis_on_larger_polygons_equals_theorem_4_in_python():
    for i in range(80):
        P = orthowatch.generate(10 + 2 * (i + i // 2), seed=880000 + i)
        for s in wall_points(P)[1::2]:  # the upper corner and the quarter point of each wall
            route = orthowatch.solve(P, visibility="axis", algorithm="optimal", start=s,
                                     orientation="x")
            assert tuple(route.points[0]) == s
            assert cost(route) == reference_cost(P, s), (P.tolist(), s, route.points)


def test_optimal_axis_in_the_y_frame():
    """Combs and snakes are y-monotone only: their walls are the bottom and the top edges, and
    the route is found with x and y swapped."""
    for kind in ("comb", "snake"):
        for i in range(12):
            P = orthowatch.generate(24 + 8 * i, kind=kind, seed=890000 + i)
            swapped = P[:, ::-1]
            for t in wall_points(swapped):
                s = (t[1], t[0])
                route = orthowatch.solve(P, visibility="axis", algorithm="optimal", start=s)
                assert route.orientation == "y" and tuple(route.points[0]) == s
                assert cost(route) == reference_cost(swapped, t), (kind, P.tolist(), s)


def test_optimal_axis_in_any_frame_equals_the_brute_force():
    """orientation="auto": every start is answered (Theorem 4 on the walls, Theorem 8
    elsewhere), with the optimum."""
    answered = 0
    for i in range(300):
        P = orthowatch.generate(slabs=2 + i % 6, seed=900000 + i)
        for s in boundary_starts(P, i, 4) + wall_points(P)[:2]:
            route = orthowatch.solve(P, visibility="axis", algorithm="optimal", start=s)
            assert cost(route) == optimum(P.tolist(), "axis", start=s)[:2], (P.tolist(), s)
            answered += 1
    assert answered == 300 * 6, answered


def test_optimal_axis_refuses_a_start_outside_p():
    """Theorem 8 takes every start in P (test_optimal_interior_start.py), none outside it."""
    Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
    with pytest.raises(orthowatch.InvalidStartError, match=r"\(2\.5, 0\.5\) is not in"):
        orthowatch.solve(Z, visibility="axis", algorithm="optimal", start=(2.5, 0.5))


def test_optimal_axis_is_never_worse_than_the_paper_or_the_heuristic():
    better = total = 0
    for i in range(150):
        P = orthowatch.generate(slabs=2 + i % 8, seed=910000 + i)
        for s in wall_points(P)[::2] + boundary_starts(P, i, 2):  # Theorems 4 and 8
            best = cost(orthowatch.solve(P, visibility="axis", algorithm="optimal", start=s,
                                         orientation="x"))
            for algorithm in ("paper", "heuristic"):
                other = cost(orthowatch.solve(P, visibility="axis", algorithm=algorithm,
                                              start=s, orientation="x"))
                assert best <= other, (P.tolist(), s, algorithm)
                better += best < other
                total += 1
    assert better >= total // 10, (better, total)


def test_optimal_axis_on_the_z_polygon_by_hand():
    """Z = (0,0),(2,0),(2,2),(3,2),(3,3),(1,3),(1,1),(0,1), columns [0, 1] x [0, 1],
    [1, 2] x [0, 3], [2, 3] x [2, 3].
    - From (0, 0): the end b = 1 works (the columns right of it nest), R = [0, 3], and tail (i)
      sweeps it at x = 1 from y = 0: 1 bend, length 1 + 3.
    - From (0, 0.5): at b = 1 the sweep from 0.5 would need a U-turn. The end b = 2 has
      R = [2, 3], due from x = 1 on; the run along y = 0.5 to x = 2 and the climb to 3 cost
      1 bend, length 2 + 2.5."""
    Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
    route = orthowatch.solve(Z, visibility="axis", algorithm="optimal", start=(0, 0),
                             orientation="x")
    assert route.points.tolist() == [[0, 0], [1, 0], [1, 3]]
    route = orthowatch.solve(Z, visibility="axis", algorithm="optimal", start=(0, 0.5),
                             orientation="x")
    assert (route.bends, route.length) == (1, 4.5)
    assert optimum(Z, "axis", start=(0, 0.5))[:2] == (1, 4.5)


def test_cli_runs_optimal_axis_from_a_wall(tmp_path):
    path = tmp_path / "z.json"
    path.write_text(json.dumps({"vertices": [[0, 0], [2, 0], [2, 2], [3, 2], [3, 3], [1, 3],
                                             [1, 1], [0, 1]]}))
    base = [sys.executable, "-m", "orthowatch", "solve", str(path), "--algorithm", "optimal",
            "--visibility", "axis", "--orientation", "x", "--json"]
    out = subprocess.run(base + ["--start", "0", "0"], capture_output=True, text=True, check=True)
    result = json.loads(out.stdout)
    assert result["algorithm"] == "optimal" and result["route"] == [[0, 0], [1, 0], [1, 3]]
    bad = subprocess.run(base + ["--start", "2.5", "0.5"], capture_output=True, text=True)
    assert bad.returncode == 2  # outside P
    assert len(bad.stderr.strip().splitlines()) == 1 and "not in the polygon" in bad.stderr


def test_optimal_axis_lengths_are_exact_at_extreme_magnitudes():
    """x near 1e-300 and y near 1e300 with an offset: the candidates' lengths do not add exactly
    in doubles, so the comparisons take exact_sum's exact path."""
    for i in range(60):
        P = orthowatch.generate(slabs=2 + i % 7, seed=930000 + i).astype(float)
        high = P[:, 1] > np.median(P[:, 1])
        Q = np.column_stack([P[:, 0] * 1e-300, P[:, 1] * 1e300 + 7e299 * high])
        x = Q[:, 0]
        for wall in (x.min(), x.max()):
            ys = Q[x == wall, 1]
            for s in ((float(wall), float(ys.min())), (float(wall), float(ys.max()))):
                route = orthowatch.solve(Q, visibility="axis", algorithm="optimal", start=s,
                                         orientation="x")
                assert tuple(route.points[0]) == s
                assert cost(route) == reference_cost(Q, s), (Q.tolist(), s, route.points)


def test_optimal_axis_with_non_integer_coordinates():
    """Each axis remapped by a random increasing map with non-integer steps: the same polygon
    shapes, with ties between heights broken or kept at random."""
    rng = np.random.default_rng(5)
    for i in range(80):
        Q = remapped(orthowatch.generate(slabs=2 + i % 12, seed=940000 + i), rng)
        for s in wall_points(Q)[::2] + wall_points(Q)[1::4]:
            route = orthowatch.solve(Q, visibility="axis", algorithm="optimal", start=s,
                                     orientation="x")
            assert tuple(route.points[0]) == s
            assert cost(route) == reference_cost(Q, s), (Q.tolist(), s, route.points)
