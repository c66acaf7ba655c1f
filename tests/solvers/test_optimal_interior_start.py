"""algorithm="optimal" from a start inside a monotone polygon (issue 20: a robot's dock is not
always on a wall).

Theorems 3, 8 and 9 hold for every start in P, not only on its boundary
(docs/theory/rect-start-in-box.md, axis-start-anywhere.md, rect-start-anywhere.md): their
proofs use only that s is a point of P with its coordinates on the grid. So the monotone
programmes answer interior starts, and the search over every route (Theorem 11) is not needed.

Against the exact brute force (tests/oracles/brute_optimal.py): equal bends and exactly equal
length, in both models, from interior starts of generated x-monotone polygons (1-6 slabs, half
of them remapped to non-integer coordinates): grid cell centres, interior grid points and
points a third of the way across a cell, which add new coordinates. Every route starts at s,
is labelled proven optimal by a monotone programme's row, and is verified by CGAL
(conftest.py). The full sweep (ORTHOWATCH_SWEEP=full) runs 1,000 polygons, the sample 120.
"""

from __future__ import annotations

from collections import Counter
from fractions import Fraction

import numpy as np
import pytest

import orthowatch
from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum
from tests.oracles.polyominoes import point_in_polygon
from tests.support.sweep import FULL, exact_length, remapped

POLYGONS = 1000 if FULL else 120
MONOTONE_ROWS = {"optimal::rect_start_in_end_box", "optimal::rect_start_anywhere",
                 "optimal::axis_start_anywhere"}


def _strictly_inside(point, ring):
    """In P and on no edge of it."""
    x, y = point
    n = len(ring)
    for k in range(n):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
        if min(x0, x1) <= x <= max(x0, x1) and min(y0, y1) <= y <= max(y0, y1):
            return False
    return point_in_polygon(point, ring)


def _interior_starts(P, rng):
    """Up to three interior starts: a grid cell's centre, an interior grid point, and a point a
    third of the way across a cell (its coordinates are not polygon coordinates)."""
    ring = [(Fraction(a), Fraction(b)) for a, b in P.tolist()]
    xs, ys = np.unique(P[:, 0]), np.unique(P[:, 1])
    cells = [(i, j) for i in range(len(xs) - 1) for j in range(len(ys) - 1)]
    rng.shuffle(cells)
    found = {}
    for i, j in cells:
        x0, x1, y0, y1 = xs[i], xs[i + 1], ys[j], ys[j + 1]
        centre = ((x0 + x1) / 2, (y0 + y1) / 2)
        if not _strictly_inside((Fraction(centre[0]), Fraction(centre[1])), ring):
            continue
        found.setdefault("centre", centre)
        found.setdefault("third", (x0 + (x1 - x0) / 3, y0 + 2 * (y1 - y0) / 3))
        if _strictly_inside((Fraction(x0), Fraction(y0)), ring):
            found.setdefault("grid point", (x0, y0))
    return [(kind, (float(p[0]), float(p[1]))) for kind, p in found.items()]


@pytest.mark.slow
@pytest.mark.parametrize("visibility", orthowatch.VISIBILITY_MODELS)
def test_optimal_from_an_interior_start_equals_the_brute_force(visibility):
    rng = np.random.default_rng(2030)
    kinds, rows = Counter(), Counter()
    for i in range(POLYGONS):
        P = orthowatch.generate(slabs=1 + i % 6, seed=840000 + i).astype(np.float64)
        if i % 2:
            P = remapped(P, rng)
        for kind, s in _interior_starts(P, rng):
            route = orthowatch.solve(P, visibility=visibility, algorithm="optimal", start=s)
            points = route.points.tolist()
            assert points[0] == list(s)
            assert covers(P.tolist(), points, visibility), (P.tolist(), s)
            bends, length, _ = optimum(P.tolist(), visibility, start=s)
            assert (route.bends, exact_length(points)) == (bends, length), (P.tolist(), s)
            assert route.proven_optimal and route.solver in MONOTONE_ROWS, route.solver
            assert route.bends_lower_bound <= bends
            kinds[kind] += 1
            rows[route.solver] += 1
    assert min(kinds.values()) >= POLYGONS // 4, kinds  # every kind of start is exercised
    assert len(rows) == (2 if visibility == "rect" else 1), rows


def test_auto_takes_the_programme_for_an_interior_start():
    """auto from an interior start of a monotone polygon is the programme's optimum, not the
    heuristic's route; a start outside P is refused, naming the point."""
    z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
    for visibility in orthowatch.VISIBILITY_MODELS:
        route = orthowatch.solve(z, visibility=visibility, start=(1.5, 1.5))
        assert route.algorithm == "optimal" and route.solver in MONOTONE_ROWS
        bends, length, _ = optimum(z, visibility, start=(1.5, 1.5))
        assert (route.bends, exact_length(route.points.tolist())) == (bends, length)
        with pytest.raises(orthowatch.InvalidStartError, match=r"\(2.5, 0.5\) is not in"):
            orthowatch.solve(z, visibility=visibility, start=(2.5, 0.5), algorithm="optimal")
