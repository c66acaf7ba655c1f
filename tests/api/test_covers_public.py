"""orthowatch.covers, the public CGAL-free check: the same verdict as verify on covering and
cut-short routes (holes included), every input form verify takes, and verify's typed errors."""

from __future__ import annotations

import random
from collections import Counter

import numpy as np
import pytest
from shapely.geometry import LineString, Point, Polygon

import orthowatch
from orthowatch import _covers
from tests.support.holed_shapes import holed_polygon, stretched
from tests.support.shapes import NEITHER, U_POLY

MODELS = orthowatch.VISIBILITY_MODELS


def _cut_short(points):
    """The route and shorter ones: halves, without an end, one point, and a midpoint start."""
    k = len(points)
    out = [points, points[: max(1, k // 2)], points[max(0, k // 2):], points[: max(1, k - 1)],
           points[:1], points[-1:]]
    if k >= 2:
        (ax, ay), (bx, by) = points[0], points[1]
        out.append([[(ax + bx) / 2, (ay + by) / 2]] + [list(p) for p in points[1:]])
    return out


def _both(polygon, route, visibility):
    """(covers, verify's verdict), or the errors' (type, message) when either raises."""
    answers = []
    for check in (lambda: orthowatch.covers(polygon, route, visibility=visibility),
                  lambda: orthowatch.verify(polygon, route, visibility=visibility).covers):
        try:
            answers.append(check())
        except orthowatch.OrthowatchError as exc:
            answers.append((type(exc), str(exc)))
    return answers



@pytest.mark.parametrize("visibility", MODELS)
def test_agrees_with_verify_on_holed_polygons(visibility):
    rng = random.Random(2200 + len(visibility))
    seen = Counter()
    for i in range(40):
        polygon = holed_polygon(rng)
        if i % 2:
            polygon = stretched(polygon, rng)
        points = orthowatch.solve(polygon, visibility=visibility).points.tolist()
        for route in _cut_short(points):
            fast, exact = _both(polygon, route, visibility)
            assert fast == exact, (polygon, route)
            assert type(fast) is bool
            seen[fast] += 1
    assert seen[True] >= 40 and seen[False] >= 40, seen


@pytest.mark.parametrize("visibility", MODELS)
def test_agrees_with_verify_on_generated_plans(visibility):
    seen = Counter()
    for kind, n in (("office", 120), ("spiral", 30), ("snake", 24), ("comb", 16)):
        for seed in range(3):
            polygon = orthowatch.generate(n, kind=kind, seed=seed)
            points = orthowatch.solve(polygon, visibility=visibility).points.tolist()
            for route in _cut_short(points):
                fast, exact = _both(polygon, route, visibility)
                assert fast == exact, (kind, seed, route)
                seen[fast] += 1
    assert seen[True] >= 12 and seen[False] >= 24, seen


def test_every_route_and_polygon_form():
    u = [list(p) for p in U_POLY]
    route = orthowatch.solve(u)
    pts = route.points.tolist()
    geometry = {"type": "LineString", "coordinates": pts}
    polygon_forms = [u, np.asarray(u, dtype=np.float64), {"vertices": u},
                     {"type": "Polygon", "coordinates": [u + [u[0]]]}, Polygon(u),
                     {"type": "Feature", "geometry": {"type": "Polygon",
                                                      "coordinates": [u + [u[0]]]}}]
    route_forms = [route, pts, np.asarray(pts), {"route": pts}, geometry,
                   {"type": "Feature", "geometry": geometry, "properties": {}},
                   LineString(pts)]
    for p in polygon_forms:
        for r in route_forms:
            assert orthowatch.covers(p, r) is True
    for one_point in ([1.5, 1], (1.5, 1), Point(1.5, 1), {"type": "Point",
                                                          "coordinates": [1.5, 1]}):
        assert orthowatch.covers(u, one_point) is False
    holed = {"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)],
             "holes": [[(1, 1), (2, 1), (2, 2), (1, 2)]]}
    around = orthowatch.solve(holed)
    assert orthowatch.covers(holed, around) and not orthowatch.covers(holed, around.points[:1])
    shapely_holed = Polygon(holed["vertices"], holed["holes"])
    assert orthowatch.covers(shapely_holed, around)


@pytest.mark.parametrize("polygon, route, visibility", [
    (U_POLY, [(0, 0), (1, 1)], "rect"),                # diagonal
    (U_POLY, [(5, 5)], "rect"),                        # outside
    (U_POLY, [(0.5, 2), (2.5, 2)], "axis"),            # crosses the notch
    (U_POLY, [], "rect"),                              # no points
    (U_POLY, [(float("nan"), 0)], "rect"),             # non-finite
    (U_POLY, [(0, 0, 0)], "rect"),                     # wrong shape
    (U_POLY, [(2**53 + 1, 0)], "rect"),                # not a double
    (U_POLY, {"type": "Polygon"}, "rect"),             # not a route
    (U_POLY[:3], [(0, 0)], "rect"),                    # too few vertices
    (NEITHER[:-1] + [(0, 5)], [(0, 0)], "rect"),       # not orthogonal
    ({"vertices": U_POLY, "pillars": []}, [(0, 0)], "rect"),  # unknown key
    ({"vertices": [(0, 0), (9, 0), (9, 9), (0, 9)],
      "holes": [[(0, 2), (3, 2), (3, 3), (0, 3)]]}, [(5, 5)], "rect"),  # hole meets outer ring
    (U_POLY, [(0, 0)], "weak"),                        # unknown model
])
def test_typed_errors_are_verifys(polygon, route, visibility):
    fast, exact = _both(polygon, route, visibility)
    assert isinstance(fast, tuple), fast  # an error, not a verdict
    assert fast == exact
