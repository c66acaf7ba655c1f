"""Every simple orthogonal polygon gets a covering route (issue 20), with a proven lower bound.

- Small general floors (T, plus, H, E, combs, rooms on both sides of a corridor, corridor
  trees; tests/support/floor_shapes.py), in both models, without a start, from boundary starts
  and from an interior start: auto's route covers (the brute-force checker here, CGAL in
  conftest.py), never has fewer bends than the brute-force optimum nor more than 2 above it,
  reaches it in at least 90% of the cases, and its lower bound never exceeds the optimum.
- A sample of the shared office plans (tests/data/README.md): auto covers them under both
  models, and the bound stays below the route's bends.
- auto never fails on shape or on a step limit; "optimal" raises StepLimitError at its limit.

The brute-force sweep is slow: ORTHOWATCH_SWEEP=full runs 1,000 floors per model (README).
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
from tests.oracles.brute_optimal import optimum
from tests.oracles.polyominoes import trace, valid_polyomino
from tests.support.floor_shapes import KINDS, corners, floor
from tests.support.sweep import FULL

FLOORS_PER_MODEL = 1000 if FULL else 70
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
    """The centre of the unit cell at the ring's first vertex (traced polyominoes are
    counter-clockwise from their lowest leftmost corner, so that cell is inside)."""
    x, y = min(ring)
    return (x + 0.5, y + 0.5)


@pytest.mark.slow
@pytest.mark.parametrize("visibility", orthowatch.VISIBILITY_MODELS)
def test_auto_is_near_the_optimum_on_small_general_floors(visibility):
    over = Counter()
    general = 0
    for kind, ring, start in _floors():
        route = orthowatch.solve(ring, visibility=visibility, start=start)
        points = [tuple(p) for p in route.points.tolist()]
        assert covers(ring, points, visibility), (kind, ring, start)
        if start is not None:
            assert points[0] == start
        bends, _, _ = optimum(ring, visibility, start=start)
        assert route.bends_lower_bound <= bends <= route.bends <= bends + 2, (kind, ring, start)
        over[route.bends - bends] += 1
        general += route.solver == "heuristic::joined_route"
    cases = sum(over.values())
    assert general >= cases // 4  # the sweep reaches the joined route, not only the optimum
    assert over[0] >= 0.9 * cases, over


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


def test_interior_start_on_a_monotone_polygon():
    """The exact programmes take boundary starts; auto takes an interior start too, with the
    heuristic, and says so."""
    u = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    for visibility in orthowatch.VISIBILITY_MODELS:
        route = orthowatch.solve(u, visibility=visibility, start=(0.5, 2))
        assert route.points[0].tolist() == [0.5, 2] and route.algorithm == "heuristic"
        assert not route.proven_optimal
        bends, _, _ = optimum(u, visibility, start=(0.5, 2))
        assert route.bends_lower_bound <= bends <= route.bends
        with pytest.raises(orthowatch.InvalidStartError, match="boundary"):
            orthowatch.solve(u, visibility=visibility, start=(0.5, 2), algorithm="optimal")
    with pytest.raises(orthowatch.InvalidStartError, match=r"\(1.5, 2\) is not in the polygon"):
        orthowatch.solve(u, start=(1.5, 2))
    with pytest.raises(orthowatch.InvalidStartError, match="not in the polygon"):
        orthowatch.bends_lower_bound(u, start=(1.5, 2))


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
