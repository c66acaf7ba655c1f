"""algorithm="optimal" ("rect", float variant; docs/theory/, Theorems 1 and 2, Corollary 1).

- Against the exact brute force (tests/oracles/brute_optimal.py, which searches every route): equal
  bends and exactly equal length on 2,000 generated polygons of 1-8 slabs (3,000 of 1-10 slabs in
  the full sweep).
- Against the pure-Python reference of the reduced problem (tests/theory/normal_form.py, a Dijkstra on
  Fractions, written independently of optimal.hpp's programme) on larger polygons, on polygons
  made from random chains of columns, in both frames.
- Never worse than the paper's or the heuristic's route.
Every route obtained from ``orthowatch.solve`` is also checked by the exact CGAL verifier (the
autouse fixture in conftest.py).
"""

from __future__ import annotations

import json
import random
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest

import orthowatch

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum
from tests.support.sweep import FULL
from tests.theory.chain_structure import random_chain
from tests.theory.end_constraints import as_fraction_ring
from tests.theory.normal_form import optimal_rect_float

N_POLYGONS = 3000 if FULL else 2000


def exact_length(points) -> Fraction:
    pts = [(Fraction(float(x)), Fraction(float(y))) for x, y in points]
    return sum((abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in zip(pts, pts[1:])), Fraction(0))


def better_or_equal(a, b) -> bool:
    """Is route a at least as good as route b: fewer bends, or as many and no longer?"""
    return (a.bends, exact_length(a.points)) <= (b.bends, exact_length(b.points))


@pytest.mark.parametrize("block", range(0, N_POLYGONS, 500))
def test_optimal_equals_the_brute_force(block):
    slabs = 10 if FULL else 8
    bends_seen = {}
    for i in range(block, min(block + 500, N_POLYGONS)):
        P = orthowatch.generate(slabs=1 + i % slabs, seed=810000 + i).tolist()
        route = orthowatch.solve(P, algorithm="optimal")
        expected = optimum(P, "rect")
        assert route.bends == expected[0], (P, route.points, expected)
        assert exact_length(route.points) == expected[1], (P, route.points, expected)
        assert covers(P, route.points.tolist(), "rect"), (P, route.points)
        bends_seen[route.bends] = bends_seen.get(route.bends, 0) + 1
    assert len(bends_seen) >= 4, bends_seen  # not only the easy 0-bend polygons


@pytest.mark.parametrize("n", [40, 120, 400])
def test_optimal_equals_the_reference_on_larger_polygons(n):
    for seed in range(6):
        P = orthowatch.generate(n, seed=seed)
        route = orthowatch.solve(P, algorithm="optimal")
        bends, length, _ = optimal_rect_float(as_fraction_ring(P.tolist()))
        assert (route.bends, exact_length(route.points)) == (bends, length), (n, seed)


def polygon_of_chain(chain):
    """The x-monotone polygon whose unit-width columns have the vertical intervals `chain`."""
    bottom, top = [], []
    for c, (lo, hi) in enumerate(chain):
        bottom += [(c, lo), (c + 1, lo)]
        top += [(c, hi), (c + 1, hi)]
    return [(float(x), float(y)) for x, y in bottom + top[::-1]]


@pytest.mark.parametrize("span, width", [(4, 2), (12, 6), (200, 120)])
def test_optimal_equals_the_reference_on_random_chains(span, width):
    """Columns drawn at random (neighbours overlapping), from few distinct heights (many ties)
    to many: entries of Theorem 2 die and are replaced at many bend counts here."""
    rng = random.Random(span)
    for _ in range(120):
        chain = random_chain(rng, rng.randint(3, 40), span, width)
        P = polygon_of_chain(chain)
        route = orthowatch.solve(P, algorithm="optimal", orientation="x")
        bends, length, _ = optimal_rect_float(as_fraction_ring(P))
        assert (route.bends, exact_length(route.points)) == (bends, length), chain


def test_optimal_in_the_y_frame_equals_the_reference():
    """Combs and snakes are y-monotone but not x-monotone: solved with x and y swapped."""
    for kind in ("comb", "snake"):
        for n in (24, 60, 152):
            P = orthowatch.generate(n, kind=kind, seed=n)
            route = orthowatch.solve(P, algorithm="optimal")
            assert route.orientation == "y"
            bends, length, _ = optimal_rect_float(as_fraction_ring(P[:, ::-1].tolist()))
            assert (route.bends, exact_length(route.points)) == (bends, length), (kind, n)


def test_optimal_is_never_worse_than_paper_or_heuristic():
    strictly = 0
    for seed in range(40):
        P = orthowatch.generate(20 + 10 * (seed % 8), seed=seed)
        best = orthowatch.solve(P, algorithm="optimal")
        for algorithm in ("paper", "heuristic"):
            other = orthowatch.solve(P, algorithm=algorithm)
            assert better_or_equal(best, other), (seed, algorithm)
            strictly += not better_or_equal(other, best)
    assert strictly >= 10, strictly  # the paper is often beaten


def test_optimal_handles_all_distinct_heights():
    """Many distinct y-values (the programme's worst case) and non-integer coordinates."""
    rng = np.random.default_rng(3)
    k = 300
    lo = rng.uniform(0, 1e3, k)
    hi = lo + rng.uniform(1, 1e3, k)
    for i in range(1, k):  # neighbouring columns must overlap
        hi[i] = max(hi[i], lo[i - 1] + 1)
        lo[i] = min(lo[i], hi[i - 1] - 1)
    xs = np.arange(k + 1, dtype=np.float64) * 0.1
    bottom = [(xs[i + d], lo[i]) for i in range(k) for d in (0, 1)]
    top = [(xs[i + d], hi[i]) for i in range(k) for d in (0, 1)]
    P = np.array(bottom + top[::-1])
    route = orthowatch.solve(P, algorithm="optimal")
    bends, length, _ = optimal_rect_float(as_fraction_ring(P.tolist()))
    assert (route.bends, exact_length(route.points)) == (bends, length)


def test_optimal_on_a_large_non_monotone_polygon_stops_at_its_step_limit():
    """A polygon monotone in neither direction goes to the search over every route
    (Theorem 11), exponential in the bends: a 40-vertex spiral is over its limit."""
    spiral = orthowatch.generate(40, kind="spiral", seed=2)
    with pytest.raises(orthowatch.StepLimitError, match="neither direction.*Theorem 11"):
        orthowatch.solve(spiral, algorithm="optimal")


def test_cli_runs_the_optimal_algorithm(tmp_path):
    path = tmp_path / "u.json"
    path.write_text(json.dumps({"vertices": [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1],
                                             [1, 3], [0, 3]]}))
    out = subprocess.run([sys.executable, "-m", "orthowatch", "solve", str(path), "--algorithm",
                          "optimal", "--json"], capture_output=True, text=True, check=True)
    result = json.loads(out.stdout)
    assert result["algorithm"] == "optimal"
    assert result["bends"] == 0 and result["length"] == 1.0
    bad = subprocess.run([sys.executable, "-m", "orthowatch", "solve", str(path), "--algorithm",
                          "optimal", "--start", "1.5", "2"],  # in the notch, outside P
                         capture_output=True, text=True)
    assert bad.returncode == 2
    assert len(bad.stderr.strip().splitlines()) == 1 and "not in the polygon" in bad.stderr


def test_optimal_lengths_are_exact_at_extreme_magnitudes():
    """x near 1e-300 and y near 1e300: the length comparisons take exact_sum's exact path."""
    base = [(0, 0), (2, 0), (2, 2), (4, 2), (4, 4), (5, 4), (5, 5), (3, 5), (3, 3), (1, 3),
            (1, 1), (0, 1)]
    P = np.array([(x * 1e-300, y * 1e300 + (7e299 if y > 2 else 0)) for x, y in base])
    route = orthowatch.solve(P, algorithm="optimal")
    bends, length, _ = optimal_rect_float(as_fraction_ring(P.tolist()))
    assert (route.bends, exact_length(route.points)) == (bends, length) and bends == 2


def test_max_steps_replaces_the_step_limit_of_the_exact_programmes():
    Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
    cases = [("rect", (1, 1.5), "Theorem 9"), ("axis", (1, 1.5), "Theorem 8"),
             ("axis", None, "Theorem 7")]
    for visibility, start, theorem in cases:
        with pytest.raises(orthowatch.InvalidArgumentError,
                           match=theorem + r".*limit of 3 steps.*raise it \(max_steps\)"):
            orthowatch.solve(Z, visibility=visibility, algorithm="optimal", start=start,
                             orientation="x", max_steps=3)
        default = orthowatch.solve(Z, visibility=visibility, algorithm="optimal", start=start,
                                   orientation="x")
        for limit in (10_000, np.int64(10_000), 2**63 - 1):
            route = orthowatch.solve(Z, visibility=visibility, algorithm="optimal", start=start,
                                     orientation="x", max_steps=limit)
            assert route.points.tolist() == default.points.tolist()
    # The O(n) cases take no steps.
    assert orthowatch.solve(Z, algorithm="optimal", max_steps=1).bends == 0
    assert orthowatch.solve(Z, algorithm="optimal", start=(0, 0), max_steps=1).bends == 1


@pytest.mark.parametrize("bad", [0, -1, 2**63, 1.5, True, "10", None])
def test_max_steps_must_be_a_positive_integer_for_algorithm_optimal(bad):
    Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
    if bad is None:  # a limit for an algorithm that has none
        with pytest.raises(orthowatch.InvalidArgumentError,
                           match=r"'optimal' \(or 'auto'\) only, not 'paper'"):
            orthowatch.solve(Z, algorithm="paper", max_steps=100)
        return
    with pytest.raises(orthowatch.InvalidArgumentError, match="max_steps must be"):
        orthowatch.solve(Z, algorithm="optimal", max_steps=bad)


def test_cli_takes_max_steps(tmp_path):
    path = tmp_path / "z.json"
    path.write_text(json.dumps({"vertices": [[0, 0], [2, 0], [2, 2], [3, 2], [3, 3], [1, 3],
                                             [1, 1], [0, 1]]}))
    cmd = [sys.executable, "-m", "orthowatch", "solve", str(path), "--algorithm", "optimal",
           "--visibility", "axis", "--json", "--max-steps"]
    out = subprocess.run(cmd + ["100000"], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout)["bends"] == 0
    bad = subprocess.run(cmd + ["3"], capture_output=True, text=True)
    assert bad.returncode == 2
    assert len(bad.stderr.strip().splitlines()) == 1 and "limit of 3 steps" in bad.stderr


@pytest.mark.parametrize("visibility", ["rect", "axis"])
def test_the_default_runs_optimal_on_monotone_polygons_and_paper_on_path_polygons(visibility):
    """algorithm="auto" (the default) is "optimal" when the polygon is x- or y-monotone in a
    frame the orientation allows, or when the search over every route finishes within auto's
    steps; else the heuristic. Route.algorithm says which ran."""
    monotone = [orthowatch.generate(slabs=1 + seed % 8, seed=seed) for seed in range(40)]
    combs = [np.array(P)[:, ::-1] for P in monotone[:10]]  # y-monotone, mostly not x-monotone
    for P in monotone + combs:
        for start in (None, tuple(P[0])):
            got = orthowatch.solve(P, visibility=visibility, start=start)
            want = orthowatch.solve(P, visibility=visibility, start=start, algorithm="optimal")
            assert got.algorithm == "optimal"
            assert (got.points.tolist(), got.orientation) == (want.points.tolist(),
                                                              want.orientation)
    paths = [orthowatch.generate(40, kind=kind, seed=seed)
             for kind in ("snake", "spiral") for seed in range(5)]
    search = next(r for r in orthowatch.solver_table()
                  if r["function"] == "optimal::simple_polygon_search")
    ran = set()
    for P in paths:  # snakes are y-monotone, spirals monotone in neither direction
        got = orthowatch.solve(P, visibility=visibility)
        if got.algorithm == "optimal":
            want = orthowatch.solve(P, visibility=visibility, algorithm="optimal")
        else:  # the search did not finish within auto's steps: the heuristic's route
            with pytest.raises(orthowatch.StepLimitError, match="Theorem 11"):
                orthowatch.solve(P, visibility=visibility, algorithm="optimal",
                                 max_steps=search["auto_max_steps"])
            want = orthowatch.solve(P, visibility=visibility, algorithm="heuristic")
        assert got.algorithm == want.algorithm
        assert got.points.tolist() == want.points.tolist()
        ran.add(got.algorithm)
    assert ran == {"optimal", "heuristic"}
    # A pinned frame counts for the monotone programmes: the comb is y-monotone, not
    # x-monotone, so in the x frame the search (which has no frame) answers.
    comb = [(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (3, 2), (3, 3), (0, 3)]
    in_x = orthowatch.solve(comb, visibility=visibility, orientation="x")
    assert in_x.solver == "optimal::simple_polygon_search"
    in_y = orthowatch.solve(comb, visibility=visibility)
    assert (in_y.algorithm, in_y.orientation) == ("optimal", "y")


def test_the_default_answers_with_the_heuristic_at_the_step_limit():
    """Issue 20: only algorithm="optimal" raises at the limit; auto returns its best covering
    route, labelled with the algorithm that found it."""
    Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
    with pytest.raises(orthowatch.StepLimitError, match="Theorem 7.*limit of 3 steps"):
        orthowatch.solve(Z, visibility="axis", orientation="x", max_steps=3, algorithm="optimal")
    limited = orthowatch.solve(Z, visibility="axis", orientation="x", max_steps=3)
    assert limited.algorithm == "heuristic" and not limited.proven_optimal
    route = orthowatch.solve(Z, visibility="axis", algorithm="auto", max_steps=10_000)
    assert (route.algorithm, route.bends) == ("optimal", 0) and limited.bends >= route.bends
    with pytest.raises(orthowatch.InvalidArgumentError, match="unknown algorithm"):
        orthowatch.solve(Z, algorithm="best")
