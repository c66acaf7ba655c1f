"""Every simple orthogonal polygon gets a covering route (issue 20), with a proven lower bound,
and "optimal" gets the exact optimum where its search finishes.

- "optimal" on small polygons monotone in neither direction (T, plus, H, E and comb shapes,
  rooms on both sides of a corridor, corridor trees; tests/support/floor_shapes.py), half of
  them with non-integer coordinates, in both models, without a start and from a boundary or an
  interior start: the brute-force optimum's bends and exactly its length, a covering route (the
  brute-force checker here, CGAL in conftest.py), labelled proven optimal.
- auto on small general floors: where it says proven optimal, the brute-force optimum; the
  heuristic never has fewer bends than the optimum nor more than 2 above it, reaches it in at
  least 90% of the cases, and the lower bound never exceeds the optimum.
- A sample of the shared office plans (tests/data/README.md): auto covers them under both
  models, and the bound stays below the route's bends.
- auto never fails on shape or on a step limit; "optimal" raises StepLimitError at its limit.

The brute-force sweeps are slow: ORTHOWATCH_SWEEP=full runs 1,000 polygons per model (README).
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
from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum, route_length
from tests.oracles.polyominoes import trace, valid_polyomino
from tests.support.floor_shapes import KINDS, corners, floor, monotone, stretched
from tests.support.sweep import FULL

FLOORS_PER_MODEL = 1000 if FULL else 70
GENERAL_POLYGONS = 1000 if FULL else 60
SAMPLE = Path(__file__).resolve().parent.parent / "data" / "office-plans-sample.json.gz"


def _floors():
    """(kind, ring, start) cases: each floor without a start, and every third one from a
    boundary vertex or edge midpoint, or from the centre of a grid cell inside it."""
    rng = random.Random(2026)
    kinds = sorted(KINDS)
    for i in range(FLOORS_PER_MODEL):
        kind = kinds[i % len(kinds)]
        ring = floor(kind, rng)
        yield kind, ring, None
        if i % 3 == 1:
            a, b = ring[i % len(ring)], ring[(i + 1) % len(ring)]
            yield kind, ring, ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
        elif i % 3 == 2:
            yield kind, ring, _cell_centre(ring)


def _cell_centre(ring):
    """The centre of the grid cell at the ring's lowest leftmost vertex (traced polyominoes are
    counter-clockwise from their lowest leftmost corner, and stretching keeps that, so the cell
    is inside): its next x and y values are the nearest ones above."""
    x, y = min(ring)
    x1 = min(p[0] for p in ring if p[0] > x)
    y1 = min(p[1] for p in ring if p[1] > y)
    return ((x + x1) / 2, (y + y1) / 2)


def _general_polygons():
    """(kind, ring, start) cases: polygons monotone in neither direction, every second one
    stretched to non-integer coordinates; each without a start, and from an edge midpoint or
    from the centre of a grid cell inside it, alternately."""
    rng = random.Random(2027)
    kinds = sorted(KINDS)
    made = 0
    for i in range(100 * GENERAL_POLYGONS):
        if made == GENERAL_POLYGONS:
            return
        kind = kinds[i % len(kinds)]
        ring = floor(kind, rng)
        if monotone(ring, 0) or monotone(ring, 1):
            continue
        if made % 2:
            ring = stretched(ring, rng)
        yield kind, ring, None
        if made % 4 < 2:
            a, b = ring[made % len(ring)], ring[(made + 1) % len(ring)]
            yield kind, ring, ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
        else:
            yield kind, ring, _cell_centre(ring)
        made += 1
    raise AssertionError("too few polygons monotone in neither direction")


def _assert_route_from(route, ring, start, visibility):
    points = [tuple(p) for p in route.points.tolist()]
    assert covers(ring, points, visibility), (ring, start)
    if start is not None:
        assert points[0] == tuple(start)
    return points


@pytest.mark.slow
@pytest.mark.parametrize("visibility", orthowatch.VISIBILITY_MODELS)
def test_optimal_equals_the_brute_force_on_small_general_polygons(visibility):
    cases = Counter()
    for kind, ring, start in _general_polygons():
        route = orthowatch.solve(ring, visibility=visibility, algorithm="optimal", start=start)
        points = _assert_route_from(route, ring, start, visibility)
        bends, length, _ = optimum(ring, visibility, start=start)
        assert (route.bends, route_length(points)) == (bends, length), (kind, ring, start)
        assert route.proven_optimal and route.algorithm == "optimal"
        assert route.solver == "optimal::simple_polygon_search"
        assert route.bends_lower_bound <= bends
        cases["fixed" if start else "float"] += 1
        cases["stretched"] += any(x != int(x) for p in ring for x in p)
    assert cases["float"] == GENERAL_POLYGONS and cases["fixed"] == GENERAL_POLYGONS
    assert cases["stretched"] == GENERAL_POLYGONS  # every second polygon, twice


@pytest.mark.slow
@pytest.mark.parametrize("visibility", orthowatch.VISIBILITY_MODELS)
def test_auto_and_the_heuristic_on_small_general_floors(visibility):
    over, proven, joined = Counter(), 0, 0
    for kind, ring, start in _floors():
        bends, length, _ = optimum(ring, visibility, start=start)
        route = orthowatch.solve(ring, visibility=visibility, start=start)
        points = _assert_route_from(route, ring, start, visibility)
        assert route.bends_lower_bound <= bends <= route.bends, (kind, ring, start)
        if route.proven_optimal:
            assert (route.bends, route_length(points)) == (bends, length), (kind, ring, start)
            proven += 1
        else:
            assert route.algorithm == "heuristic"
        heuristic = orthowatch.solve(ring, visibility=visibility, start=start,
                                     algorithm="heuristic")
        _assert_route_from(heuristic, ring, start, visibility)
        assert not heuristic.proven_optimal
        assert bends <= heuristic.bends <= bends + 2, (kind, ring, start)
        over[heuristic.bends - bends] += 1
        joined += heuristic.solver == "heuristic::joined_route"
    cases = sum(over.values())
    assert joined >= cases // 4  # the sweep reaches the joined route, not only the paper's
    assert over[0] >= 0.9 * cases, over
    assert proven >= 0.99 * cases  # auto's search finishes on nearly every small floor


def test_office_plans_are_covered_with_a_bound():
    with gzip.open(SAMPLE, "rt") as f:
        plans = json.load(f)
    assert len(plans) == 9
    for plan in plans:
        vertices = np.asarray(plan["vertices"], dtype=np.float64)
        for visibility in orthowatch.VISIBILITY_MODELS:
            route = orthowatch.solve(vertices, visibility=visibility)  # verified in conftest.py
            assert route.algorithm == "heuristic" and route.solver == "heuristic::joined_route"
            assert not route.proven_optimal
            assert 0 < route.bends_lower_bound < route.bends
        start = vertices[len(vertices) // 2].tolist()
        route = orthowatch.solve(vertices, visibility="axis", start=start)
        assert route.points[0].tolist() == start
        assert route.bends_lower_bound == orthowatch.bends_lower_bound(vertices, start=start)


def test_a_school_floor_gets_a_route():
    """A school floor like the one of issue 20, which no solver took before: a U-shaped
    corridor with six rooms behind one-cell doors (three inside the U, three outside)."""
    cells = {(i, 0) for i in range(9)}
    cells |= {(0, j) for j in range(1, 7)} | {(8, j) for j in range(1, 7)}
    for i in (2, 6):
        cells |= {(i, -1), (i - 1, -2), (i, -2), (i + 1, -2)}
    cells |= {(1, 4), (2, 3), (2, 4), (2, 5)} | {(7, 4), (6, 3), (6, 4), (6, 5)}
    cells |= {(-1, 3), (-2, 2), (-2, 3), (-2, 4)} | {(9, 3), (10, 2), (10, 3), (10, 4)}
    assert valid_polyomino(cells)
    ring = corners(trace(cells))
    for visibility in orthowatch.VISIBILITY_MODELS:
        with pytest.raises(orthowatch.NotPathPolygonError):
            orthowatch.solve(ring, visibility=visibility, algorithm="paper")
        for algorithm in ("auto", "heuristic"):
            route = orthowatch.solve(ring, visibility=visibility, algorithm=algorithm)
            assert covers(ring, route.points.tolist(), visibility)  # 56 vertices: no brute
            assert 6 <= route.bends_lower_bound <= route.bends  # force optimum; a bound instead


def test_interior_start_on_a_general_floor():
    """From a start inside a polygon monotone in neither direction "optimal" (and so auto)
    runs the search over every route, and the heuristic the joined route; a start outside P is
    refused by every algorithm, naming the point. (Interior starts of monotone polygons:
    test_optimal_interior_start.py.)"""
    _, ring, _ = next(_general_polygons())
    start = _cell_centre(ring)
    for visibility in orthowatch.VISIBILITY_MODELS:
        bends, length, _ = optimum(ring, visibility, start=start)
        for algorithm in ("auto", "optimal"):
            route = orthowatch.solve(ring, visibility=visibility, start=start,
                                     algorithm=algorithm)
            assert route.points[0].tolist() == list(start) and route.algorithm == "optimal"
            assert route.proven_optimal and route.solver == "optimal::simple_polygon_search"
            assert (route.bends, route_length(route.points.tolist())) == (bends, length)
        heuristic = orthowatch.solve(ring, visibility=visibility, start=start,
                                     algorithm="heuristic")
        assert heuristic.solver == "heuristic::joined_route" and not heuristic.proven_optimal
        assert heuristic.bends_lower_bound <= bends <= heuristic.bends
    u = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    for algorithm in ("auto", "optimal", "heuristic", "paper"):
        with pytest.raises(orthowatch.InvalidStartError, match=r"\(1.5, 2\) is not in the"):
            orthowatch.solve(u, start=(1.5, 2), algorithm=algorithm)
    with pytest.raises(orthowatch.InvalidStartError, match="not on the boundary"):
        orthowatch.solve(u, start=(0.5, 2), algorithm="paper")
    with pytest.raises(orthowatch.InvalidStartError, match="not in the polygon"):
        orthowatch.bends_lower_bound(u, start=(1.5, 2))


def test_optimal_stops_at_its_step_limit_on_an_office_plan():
    """The search is exponential in the bends: on a 72-vertex office plan it stops at its
    limit with StepLimitError naming Theorem 11, and auto returns the heuristic's route."""
    plan = orthowatch.generate(30, kind="office", seed=0)
    for visibility in orthowatch.VISIBILITY_MODELS:
        with pytest.raises(orthowatch.StepLimitError, match="Theorem 11") as info:
            orthowatch.solve(plan, visibility=visibility, algorithm="optimal")
        assert "monotone in neither direction" in str(info.value)
        route = orthowatch.solve(plan, visibility=visibility)
        assert route.algorithm == "heuristic" and not route.proven_optimal
        assert route.solver == "heuristic::joined_route"
    _, small, _ = next(_general_polygons())
    with pytest.raises(orthowatch.StepLimitError, match="Theorem 11"):
        orthowatch.solve(small, algorithm="optimal", max_steps=1)
    assert orthowatch.solve(small, algorithm="optimal").proven_optimal


def test_auto_returns_its_best_route_at_the_step_limit():
    """At the step limit "optimal" raises StepLimitError; auto returns the best covering route
    it has, labelled with the algorithm that found it."""
    polygon = orthowatch.generate(60, seed=3)
    with pytest.raises(orthowatch.StepLimitError) as info:
        orthowatch.solve(polygon, visibility="axis", algorithm="optimal", max_steps=1)
    assert isinstance(info.value, orthowatch.InvalidArgumentError)
    route = orthowatch.solve(polygon, visibility="axis", max_steps=1)
    assert route.algorithm == "heuristic" and not route.proven_optimal
    exact = orthowatch.solve(polygon, visibility="axis")
    assert exact.proven_optimal and exact.bends <= route.bends
    assert route.bends_lower_bound <= exact.bends
