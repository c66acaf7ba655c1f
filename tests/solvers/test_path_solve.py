"""algorithm="paper" on path polygons that are not x-monotone (cpp/include/orthowatch/path.hpp):
every route covers (both exact checkers), fixed routes start at the start, and bends and length
are compared with the exact brute-force optimum (the gap is printed; the paper's route is never
better than the optimum)."""

from __future__ import annotations

import random
from collections import Counter
from fractions import Fraction

import pytest

import orthowatch

from tests.oracles import brute_coverage
from tests.oracles.brute_optimal import optimum
from tests.solvers.path_cases import POLYGONS
from tests.support.paper_solve import paper_solve

# Corridors [0,9]x[0,1] (bottom) and [0,9]x[2,3] (top) joined by [9,10]x[0,3] on the right.
SNAKE = [(0, 0), (10, 0), (10, 3), (0, 3), (0, 2), (9, 2), (9, 1), (0, 1)]


def test_snake_hand_case():
    # Dual path: bottom corridor (a run going right), the reflex rectangle [9,10]x[0,3], the top
    # corridor (a run going left). "axis": the bottom run's align at its corridor's top y = 1 from
    # x = 0 to 9; out across the reflex rectangle at y = 1 to x = 10, back at y = 1 clamped into
    # the cut [2, 3] towards the top corridor, i.e. y = 2, to x = 9; the top run's align at its
    # top y = 3 from x = 9 to 0 (a vertical step from 2 to 3 at x = 9).
    # (orientation="x": the snake is also y-monotone, and this case pins the path method.)
    axis = paper_solve(SNAKE, visibility="axis", orientation="x")
    assert axis.points.tolist() == [[0, 1], [10, 1], [10, 2], [9, 2], [9, 3], [0, 3]]
    # "rect": the same legs, the first run's start cut to x = 9 (a one-slab run: a = x_1) and the
    # last run's end cut to x = 9 (b' = max(b, X_k^start) in its mirrored frame).
    rect = paper_solve(SNAKE, visibility="rect", orientation="x")
    assert rect.points.tolist() == [[9, 1], [10, 1], [10, 2], [9, 2], [9, 3]]
    for route in (axis, rect):
        assert brute_coverage.covers(SNAKE, route.points.tolist(), route.visibility)


def test_not_a_path_polygon_is_refused_by_solve():
    e = [(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (3, 2), (3, 3), (1, 3), (1, 4), (3, 4), (3, 5),
         (0, 5)]
    with pytest.raises(orthowatch.NotPathPolygonError):
        paper_solve(e, orientation="x")
    # The E is y-monotone, so the default orientation="auto" solves it with x and y swapped.
    route = paper_solve(e)
    assert route.orientation == "y"
    assert brute_coverage.covers(e, route.points.tolist(), route.visibility)


@pytest.mark.parametrize("visibility", ["rect", "axis"])
def test_path_polygons_cover_and_compare_with_the_optimum(visibility):
    extra_bends, extra_length = Counter(), []
    for ring in POLYGONS:
        route = paper_solve(ring, visibility=visibility)  # verified by the conftest fixture
        points = route.points.tolist()
        assert brute_coverage.covers(ring, points, visibility)
        bends, length, _ = optimum(ring, visibility)
        assert route.bends >= bends
        extra_bends[route.bends - bends] += 1
        if route.bends == bends:
            assert Fraction(route.length) >= length
            extra_length.append(Fraction(route.length) - length)
    equal = extra_bends[0]
    longer = sum(1 for d in extra_length if d > 0)
    print(f"\npath polygons, {visibility}: {len(POLYGONS)} polygons; extra bends over the optimum "
          f"{dict(sorted(extra_bends.items()))}; with equal bends {longer} of {equal} longer "
          f"(mean excess {float(sum(extra_length) / max(len(extra_length), 1)):.3f})")


@pytest.mark.parametrize("visibility", ["rect", "axis"])
def test_path_polygons_fixed_variant(visibility):
    rng = random.Random(3)
    for ring in POLYGONS[:150]:
        n = len(ring)
        i = rng.randrange(n)
        a, b = ring[i], ring[(i + 1) % n]
        for start in (a, ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)):
            route = paper_solve(ring, visibility=visibility, start=start)
            points = route.points.tolist()
            assert points[0] == [float(start[0]), float(start[1])]
            assert brute_coverage.covers(ring, points, visibility)


@pytest.mark.parametrize("n", [8, 40, 400, 4000])
def test_generated_snakes_cover(n):
    vertices = orthowatch.generate(n, kind="snake", seed=n)
    for visibility in ("rect", "axis"):
        route = paper_solve(vertices, visibility=visibility)  # verified by the fixture
        assert orthowatch.verify(vertices, route, visibility=visibility).covers
        start = tuple(vertices[n // 2].tolist())
        fixed = paper_solve(vertices, visibility=visibility, start=start)
        assert fixed.points[0].tolist() == list(start)
