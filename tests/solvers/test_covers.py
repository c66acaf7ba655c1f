"""The CGAL-free exact coverage test (cpp/include/orthowatch/covers.hpp) that
algorithm="heuristic" relies on, against the brute-force checker.

Random connected routes in x-monotone polygons (as in test_end_constraints.py), and routes in
path polygons: the paper's route, and that route truncated at either end or with one point
shifted (often not covering). Both verdicts must occur often.
"""

from __future__ import annotations

import random

import numpy as np
import pytest

import orthowatch

from tests.oracles.brute_coverage import covers, route_inside
from tests.support.sweep import FULL
from tests.theory.end_constraints import as_fraction_ring, columns
from tests.theory.random_routes import random_short_route as random_route

MODELS = ("rect", "axis")


def core_covers(P, route, visibility):
    return orthowatch._core.covers(np.array(P, dtype=np.float64),
                                   np.array([[float(x), float(y)] for x, y in route]), visibility)


@pytest.mark.parametrize("visibility", MODELS)
def test_random_routes_in_monotone_polygons(visibility):
    rng = random.Random(99)
    verdicts = {True: 0, False: 0}
    for i in range(600 if FULL else 120):
        P = orthowatch.generate(slabs=1 + i % 8, seed=500 + i).tolist()
        cols = columns(as_fraction_ring(P))
        for _ in range(10):
            route = random_route(rng, as_fraction_ring(P), cols)
            expected = covers(P, route, visibility)
            assert core_covers(P, route, visibility) == expected, (P, route)
            verdicts[expected] += 1
    assert min(verdicts.values()) > 200, verdicts


def _variants(points):
    """The route, truncated at each end, and with one middle point moved along its segment."""
    out = [points]
    if len(points) >= 2:
        out += [points[1:], points[:-1]]
        (ax, ay), (bx, by) = points[0], points[1]
        out.append([((ax + bx) / 2, (ay + by) / 2)] + points[1:])
        (ax, ay), (bx, by) = points[-2], points[-1]
        out.append(points[:-1] + [((ax + bx) / 2, (ay + by) / 2)])
    return out


@pytest.mark.parametrize("visibility", MODELS)
def test_paper_routes_and_their_truncations_in_path_polygons(visibility):
    verdicts = {True: 0, False: 0}
    polygons = [orthowatch.generate(n, kind=k, seed=s).tolist()
                for k, ns in (("spiral", (10, 14, 20, 30)), ("snake", (8, 12, 20)),
                              ("comb", (12, 16, 24)))
                for n in ns for s in range(4)]
    for P in polygons:
        points = orthowatch.solve(P, visibility=visibility).points.tolist()
        for route in _variants([tuple(p) for p in points]):
            if not route_inside(P, route):
                continue
            expected = covers(P, route, visibility)
            assert core_covers(P, route, visibility) == expected, (P, route)
            verdicts[expected] += 1
    assert verdicts[True] >= len(polygons) and verdicts[False] >= len(polygons), verdicts


def test_route_outside_the_polygon_is_an_error():
    U = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    with pytest.raises(orthowatch.InvalidRouteError):
        core_covers(U, [(0.5, 2), (2.5, 2)], "rect")  # crosses the notch
