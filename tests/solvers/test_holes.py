"""Polygons with holes (issue 21): exact coverage, covering routes, the bound, and exact optima.

- Coverage: on random polygons with 1 to 3 holes (tests/support/holed_shapes.py), half of them
  with non-integer coordinates, the CGAL-free test (``_core.covers``), ``verify`` (CGAL) and the
  independent brute force (tests/oracles/brute_coverage.py) give the same verdict on covering
  routes and on routes cut short, and refuse the same routes that leave P.
- "optimal" equals the brute-force optimum (tests/oracles/brute_optimal.py): its bends and
  exactly its length, in both models, without a start and from a start in P (an interior cell
  centre or a point on a hole's boundary), labelled proven optimal.
- auto and the heuristic: covering routes, the bound never above the optimum, auto's proven
  optima equal to the brute force's.
- The shared office plans with holes (a sample, tests/data/README.md): auto covers them under
  both models, within the bound.

The brute-force sweeps are slow: ORTHOWATCH_SWEEP=full runs 500 polygons per model (README).
"""

from __future__ import annotations

import gzip
import json
import random
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

import orthowatch
from tests.oracles.brute_coverage import covers, route_inside
from tests.oracles.brute_optimal import optimum, route_length
from tests.support.holed_shapes import holed_polygon, stretched
from tests.support.sweep import FULL

POLYGONS = 500 if FULL else 30
COVERAGE_POLYGONS = 2000 if FULL else 120
SAMPLE = Path(__file__).resolve().parent.parent / "data" / "office-plans-holes-sample.json.gz"


def _polygons(count, seed):
    """Random polygons with 1 to 3 holes, every second one stretched to non-integer values."""
    rng = random.Random(seed)
    for i in range(count):
        polygon = holed_polygon(rng)
        yield stretched(polygon, rng) if i % 2 else polygon


def _arrays(polygon):
    outer = np.asarray(polygon["vertices"], dtype=np.float64)
    return outer, [np.asarray(h, dtype=np.float64) for h in polygon["holes"]]


def _starts(polygon, i):
    """A start in P: the centre of the grid cell at the outer ring's lowest leftmost corner
    (inside P: holes keep a cell of clearance), or the midpoint of a hole's edge."""
    outer = polygon["vertices"]
    if i % 2:
        hole = polygon["holes"][i % len(polygon["holes"])]
        a, b = hole[i % len(hole)], hole[(i + 1) % len(hole)]
        return ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
    x, y = min(outer)
    xs = sorted({p[0] for r in [outer, *polygon["holes"]] for p in r})
    ys = sorted({p[1] for r in [outer, *polygon["holes"]] for p in r})
    return ((x + xs[xs.index(x) + 1]) / 2, (y + ys[ys.index(y) + 1]) / 2)


def _verdicts(polygon, route, visibility):
    """(CGAL-free core, CGAL verify, brute force) on one route; None where the route is no
    route in P (the core and verify raise InvalidRouteError, the brute force says not inside)."""
    outer, holes = _arrays(polygon)
    points = np.asarray(route, dtype=np.float64).reshape(-1, 2)
    try:
        core = orthowatch._core.covers(outer, points, visibility, holes)
    except orthowatch.InvalidRouteError:
        core = None
    try:
        cgal = orthowatch.verify(polygon, points, visibility=visibility).covers
    except orthowatch.InvalidRouteError:
        cgal = None
    exact = [tuple(p) for p in points.tolist()]
    brute = covers(polygon, exact, visibility) if route_inside(polygon, exact) else None
    return core, cgal, brute


@pytest.mark.slow
@pytest.mark.parametrize("visibility", orthowatch.VISIBILITY_MODELS)
def test_coverage_tests_agree_with_the_brute_force(visibility):
    seen = Counter()
    for i, polygon in enumerate(_polygons(COVERAGE_POLYGONS, 2100)):
        route = orthowatch.solve(polygon, visibility=visibility, algorithm="heuristic").points
        k = len(route)
        # The route, its first half, all but its last point, its first point, and a route
        # shifted across a hole's wall (often leaving P).
        hole = polygon["holes"][0]
        candidates = [route, route[: max(1, k // 2)], route[: max(1, k - 1)], route[:1],
                      [hole[i % len(hole)], hole[(i + 1) % len(hole)]],
                      [[(hole[0][0] + hole[2][0]) / 2, hole[0][1]], list(hole[2])]]
        for candidate in candidates:
            core, cgal, brute = _verdicts(polygon, candidate, visibility)
            assert core == cgal == brute, (polygon, candidate)
            seen[brute] += 1
    assert seen[True] >= COVERAGE_POLYGONS and seen[False] >= COVERAGE_POLYGONS // 2, seen
    assert seen[None] >= COVERAGE_POLYGONS // 10, seen


@pytest.mark.slow
@pytest.mark.parametrize("visibility", orthowatch.VISIBILITY_MODELS)
def test_optimal_equals_the_brute_force_with_holes(visibility):
    cases = Counter()
    for i, polygon in enumerate(_polygons(POLYGONS, 2200)):
        for start in (None, _starts(polygon, i)):
            route = orthowatch.solve(polygon, visibility=visibility, algorithm="optimal",
                                     start=start)
            points = [tuple(p) for p in route.points.tolist()]
            assert covers(polygon, points, visibility), (polygon, start)
            if start is not None:
                assert points[0] == tuple(start)
            bends, length, _ = optimum(polygon, visibility, start=start)
            assert (route.bends, route_length(points)) == (bends, length), (polygon, start)
            assert route.proven_optimal and route.solver == "optimal::simple_polygon_search"
            assert orthowatch.bends_lower_bound(polygon, start=start) <= bends
            cases["fixed" if start else "float"] += 1
            cases[f"{len(polygon['holes'])} holes"] += 1
    assert cases["float"] == cases["fixed"] == POLYGONS
    assert all(cases[f"{h} holes"] > 0 for h in (1, 2, 3)), cases


@pytest.mark.slow
@pytest.mark.parametrize("visibility", orthowatch.VISIBILITY_MODELS)
def test_auto_and_the_heuristic_with_holes(visibility):
    proven = 0
    for i, polygon in enumerate(_polygons(POLYGONS // 2, 2300)):
        start = _starts(polygon, i) if i % 3 == 0 else None
        bends, length, _ = optimum(polygon, visibility, start=start)
        for algorithm in ("auto", "heuristic"):
            route = orthowatch.solve(polygon, visibility=visibility, algorithm=algorithm,
                                     start=start)
            points = [tuple(p) for p in route.points.tolist()]
            assert covers(polygon, points, visibility), (polygon, start)
            assert route.bends_lower_bound <= bends <= route.bends, (polygon, start)
            if route.proven_optimal:
                assert (route.bends, route_length(points)) == (bends, length)
                proven += 1
            else:
                assert route.solver == "heuristic::joined_route"
    assert proven >= 0.9 * (POLYGONS // 2)  # auto's search finishes on nearly all of them


def test_office_plans_with_holes_are_covered_within_the_bound():
    with gzip.open(SAMPLE, "rt") as f:
        plans = json.load(f)
    assert len(plans) == 6
    for plan in plans:
        polygon = {"vertices": plan["vertices"], "holes": plan["holes"]}
        for visibility in orthowatch.VISIBILITY_MODELS:
            route = orthowatch.solve(polygon, visibility=visibility)  # verified in conftest.py
            assert route.bends_lower_bound <= route.bends
            assert route.proven_optimal == (route.solver == "optimal::simple_polygon_search")
        hole = plan["holes"][0]
        start = ((hole[0][0] + hole[1][0]) / 2, (hole[0][1] + hole[1][1]) / 2)  # on its wall
        route = orthowatch.solve(polygon, visibility="axis", start=start)
        assert tuple(route.points[0]) == start


def test_the_pillared_square():
    """By hand: a 3 x 3 square with the pillar [1, 2]^2. A point sees round at most two sides
    of the pillar, so no route without a bend covers; under "rect" the L round the pillar's
    corner, (1, 2)-(2, 2)-(2, 1), covers in length 2 (one bend, and a route of one bend that
    sees the far corners of two opposite sides of the pillar needs both legs of length >= 1);
    under "axis" a route must meet every row and every column, in length 5. The corner (0, 0)
    alone does not cover: the far corner's neighbourhood behind the pillar is unseen."""
    square, pillar = [(0, 0), (3, 0), (3, 3), (0, 3)], [(1, 1), (2, 1), (2, 2), (1, 2)]
    polygon = {"vertices": square, "holes": [pillar]}
    for visibility, length in (("rect", 2), ("axis", 5)):
        route = orthowatch.solve(polygon, visibility=visibility)
        assert (route.bends, route.length, route.proven_optimal) == (1, length, True)
        assert optimum(polygon, visibility)[:2] == (1, length)
        assert not orthowatch.verify(polygon, [(0, 0)], visibility=visibility).covers
    with pytest.raises(orthowatch.NotPathPolygonError, match="holes"):
        orthowatch.solve(polygon, algorithm="paper")
    with pytest.raises(orthowatch.InvalidStartError, match="inside hole 1"):
        orthowatch.solve(polygon, start=(1.5, 1.5))
