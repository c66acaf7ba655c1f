"""algorithm="optimal" with a start point ("rect"; docs/theory/rect-start-in-box.md, Theorem 3).

Theorem 3: a start s in U_L = [x_min, A] x I_first sees all of P left of it, and an optimal route
from s is a staircase to the right into {B} x I_last (or one vertical segment from s into I_last
when s.x >= B); a start in U_R = [B, x_max] x I_last is the mirror image. Other starts take the
exact search of Theorem 9 (tests/solvers/test_optimal_rect_start.py); here they appear only where a
frame's boxes decide which theorem answers.

- Against the exact brute force (tests/oracles/brute_optimal.py, which searches every route from s):
  equal bends and exactly equal length at every boundary start in U_L or U_R of 2,000 generated
  polygons of 1-8 slabs (3,000 of 1-10 slabs in the full sweep). The boxes are computed here
  from tests/theory/end_constraints.py, not by the solver.
- Against an independent Dijkstra (``fixed_through_boxes`` in tests/theory/normal_form.py: the best
  route from s that meets both boxes, which for s in a box is Theorem 3's optimum) on larger
  polygons, and in the y frame.
- Never worse than the paper's or the heuristic's route from the same start.
Every route is also checked by the exact CGAL verifier (conftest.py) and must start at s.
"""

from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest

import orthowatch

from tests.oracles.brute_optimal import optimum
from tests.solvers.starts import box_of, starts_of, wall_starts
from tests.support.floor_shapes import monotone
from tests.support.sweep import FULL, boundary_starts, exact_length
from tests.theory.end_constraints import as_fraction_ring
from tests.theory.normal_form import fixed_through_boxes

N_POLYGONS = 3000 if FULL else 2000


def cost(route):
    return route.bends, exact_length(route.points)


def same_cost(route, expected) -> bool:
    return cost(route) == (expected[0], expected[1])


@pytest.mark.parametrize("block", range(0, N_POLYGONS, 500))
def test_optimal_from_a_start_equals_the_brute_force(block):
    slabs = 10 if FULL else 8
    seen = {"left": 0, "right": 0, "no bend": 0, "bends": 0}
    for i in range(block, min(block + 500, N_POLYGONS)):
        P = orthowatch.generate(slabs=1 + i % slabs, seed=830000 + i)
        for s in starts_of(P, i):
            box = box_of(P, s)
            if box is None:
                continue
            route = orthowatch.solve(P, algorithm="optimal", start=s, orientation="x")
            expected = optimum(P.tolist(), "rect", start=s)
            assert tuple(route.points[0]) == s, (P.tolist(), s, route.points)
            assert same_cost(route, expected), (P.tolist(), s, route.points, expected)
            seen[box] += 1
            seen["no bend" if route.bends == 0 else "bends"] += 1
    # both boxes, single segments (Theorem 3 (1) among them) and real staircases all occur
    assert min(seen.values()) >= 50, seen


def test_optimal_from_a_start_in_any_frame_equals_the_brute_force():
    """orientation="auto" also tries the y frame, whose boxes differ, before Theorem 9's search:
    whatever it returns must be the optimum from the start."""
    seen = {"x boxes": 0, "y boxes": 0, "neither": 0}
    for i in range(400):
        P = orthowatch.generate(slabs=2 + i % 6, seed=850000 + i)
        for s in boundary_starts(P, i, 4):
            route = orthowatch.solve(P, algorithm="optimal", start=s)
            assert tuple(route.points[0]) == s
            assert same_cost(route, optimum(P.tolist(), "rect", start=s)), (P.tolist(), s)
            if box_of(P, s) is not None:
                seen["x boxes"] += 1
            elif not not_y_monotone(P) and box_of(P[:, ::-1], s[::-1]) is not None:
                seen["y boxes"] += 1
                assert route.orientation == "y"
            else:
                seen["neither"] += 1
    assert seen["x boxes"] >= 300 and min(seen.values()) >= 20, seen


def not_y_monotone(P) -> bool:
    """Is P not y-monotone (so that the y frame's boxes do not apply)?"""
    return not monotone([tuple(p) for p in P.tolist()], 1)


@pytest.mark.parametrize("n", [40, 120, 400])
def test_optimal_from_a_start_equals_the_reference_on_larger_polygons(n):
    checked = 0
    for seed in range(10):
        P = orthowatch.generate(n, seed=seed)
        for s in starts_of(P, seed):
            if box_of(P, s) is None:
                continue
            route = orthowatch.solve(P, algorithm="optimal", start=s, orientation="x")
            expected = fixed_through_boxes(as_fraction_ring(P.tolist()), s)
            assert tuple(route.points[0]) == s
            assert same_cost(route, expected), (n, seed, s)
            checked += 1
    assert checked >= 20, checked


def test_optimal_from_a_start_in_the_y_frame_equals_the_reference():
    """Combs and snakes are y-monotone only: their boxes are those of the swapped polygon."""
    checked = 0
    for kind in ("comb", "snake"):
        for n in (24, 60, 152):
            P = orthowatch.generate(n, kind=kind, seed=n)
            swapped = P[:, ::-1]
            walls = [(x, y) for y, x in wall_starts(swapped)]
            for s in boundary_starts(P, n, 4) + boundary_starts(P, n + 1, 4) + walls:
                if box_of(swapped, s[::-1]) is None:
                    continue  # Theorem 9: tests/solvers/test_optimal_rect_start.py
                route = orthowatch.solve(P, algorithm="optimal", start=s)
                assert route.orientation == "y" and tuple(route.points[0]) == s
                expected = fixed_through_boxes(as_fraction_ring(swapped.tolist()), s[::-1])
                assert same_cost(route, expected), (kind, n, s)
                checked += 1
    assert checked >= 10, checked


def test_optimal_from_a_start_is_never_worse_than_paper_or_heuristic():
    strictly = compared = 0
    for seed in range(60):
        P = orthowatch.generate(20 + 10 * (seed % 8), seed=seed)
        for s in starts_of(P, seed):
            if box_of(P, s) is None:
                continue
            best = orthowatch.solve(P, algorithm="optimal", start=s, orientation="x")
            for algorithm in ("paper", "heuristic"):
                other = orthowatch.solve(P, algorithm=algorithm, start=s, orientation="x")
                assert cost(best) <= cost(other), (seed, s, algorithm)
                strictly += cost(best) < cost(other)
                compared += 1
    assert compared >= 100 and strictly >= compared // 4, (compared, strictly)


def test_cli_runs_the_optimal_algorithm_from_a_start(tmp_path):
    path = tmp_path / "z.json"
    path.write_text(json.dumps({"vertices": [[0, 0], [2, 0], [2, 2], [3, 2], [3, 3], [1, 3],
                                             [1, 1], [0, 1]]}))
    cmd = [sys.executable, "-m", "orthowatch", "solve", str(path), "--algorithm", "optimal",
           "--orientation", "x", "--json", "--start"]
    out = subprocess.run(cmd + ["0", "0"], capture_output=True, text=True, check=True)
    result = json.loads(out.stdout)
    assert result["bends"] == 1 and result["length"] == 3.0
    assert result["route"][0] == [0, 0]
    bad = subprocess.run(cmd + ["2.5", "0.5"], capture_output=True, text=True)  # outside P
    assert bad.returncode == 2
    assert len(bad.stderr.strip().splitlines()) == 1 and "not in the polygon" in bad.stderr


def test_the_boxes_of_the_z_polygon():
    """The worked example of docs/theory/rect-start-in-box.md, Theorem 3."""
    Z = np.array([(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)], dtype=float)
    assert [box_of(Z, s) for s in [(0, 0), (1, 0), (3, 3), (1, 1.5)]] == [
        "left", "left", "right", None]
    route = orthowatch.solve(Z, algorithm="optimal", start=(0, 0), orientation="x")
    assert route.points.tolist() == [[0, 0], [1, 0], [1, 2]]
    # (1, 1.5) is in neither box: Theorem 9's search finds the vertical U-turn through [1, 2]
    # at x = 1, which meets both end columns' rectangles [1, 2] x [0, 1] and [1, 3] x [2, 3].
    route = orthowatch.solve(Z, algorithm="optimal", start=(1, 1.5), orientation="x")
    assert cost(route) == (1, Fraction(3, 2)) and route.points[0].tolist() == [1, 1.5]


def test_a_start_outside_the_y_frames_boxes_is_searched_in_the_y_frame():
    """A comb with a spine [0, 2] x [0, 10] and two teeth to the right: in its y frame the rows
    below y = 5 nest upwards and those above y = 6 downwards, so U_L = [0, 2] x [0, 5] and
    U_R = [0, 2] x [6, 10] in the caller's coordinates. A start on a tooth is in neither, and
    the comb is not x-monotone: Theorem 9 searches the y frame."""
    comb = [(0, 0), (2, 0), (2, 3), (19, 3), (19, 5), (2, 5), (2, 6), (21, 6), (21, 9), (2, 9),
            (2, 10), (0, 10)]
    for s in [(10.5, 3), (0, 1)]:
        route = orthowatch.solve(comb, algorithm="optimal", start=s)
        assert route.orientation == "y" and route.points[0].tolist() == list(s)
        assert same_cost(route, optimum(comb, "rect", start=s)), (s, route.points.tolist())
