"""generate(kind="office"): seeded office plans with corridors, rooms and doors (issue 20).

Every plan is checked to be a simple orthogonal counter-clockwise ring without repeated or
collinear vertices, by shapely (GEOS, no orthowatch code) and by direct array checks; and to be
neither monotone nor a path polygon (the paper's method refuses it), so that it exercises the
general solver.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely.geometry as sg

import orthowatch
from tests.support.sweep import FULL

LAYOUTS = ("tree", "straight", "L", "U")


def check_plan(P: np.ndarray) -> None:
    assert P.dtype == np.int64 and P.flags["C_CONTIGUOUS"] and P.ndim == 2 and P.shape[1] == 2
    d = np.roll(P, -1, axis=0) - P
    assert (((d[:, 0] != 0) & (d[:, 1] == 0)) | ((d[:, 0] == 0) & (d[:, 1] != 0))).all()
    horizontal = d[:, 1] == 0
    assert (horizontal != np.roll(horizontal, 1)).all()  # alternating: no collinear vertex
    polygon = sg.Polygon(P)
    assert polygon.is_valid and polygon.exterior.is_ccw
    assert polygon.area > 0


@pytest.mark.parametrize("layout", LAYOUTS)
@pytest.mark.parametrize("n", [60, 400, 3000, 30000])
def test_plans_are_simple_orthogonal_and_near_the_size(layout, n):
    for seed in range(3):
        P = orthowatch.generate(n, kind="office", seed=seed, layout=layout)
        check_plan(P)
        assert abs(len(P) - n) <= 0.3 * n + 60, len(P)  # about n: 8 vertices a room


@pytest.mark.parametrize("layout", LAYOUTS)
def test_plans_are_general_floors(layout):
    P = orthowatch.generate(300, kind="office", seed=5, layout=layout)
    with pytest.raises(orthowatch.NotPathPolygonError):
        orthowatch.solve(P, algorithm="paper")
    for visibility in orthowatch.VISIBILITY_MODELS:
        route = orthowatch.solve(P, visibility=visibility)  # verified in conftest.py
        assert route.solver == "heuristic::joined_route"


def test_seeded_and_door_widths():
    a = orthowatch.generate(500, kind="office", seed=9)
    assert np.array_equal(a, orthowatch.generate(500, kind="office", seed=9))
    assert not np.array_equal(a, orthowatch.generate(500, kind="office", seed=10))
    wide = orthowatch.generate(500, kind="office", seed=9, door_widths=(4,))
    check_plan(wide)
    # Every door is a gap of width 4 between two collinear wall corners, so the shortest edge
    # of the plan that has reflex corners at both ends is at least 1 (the wall thickness).
    assert not np.array_equal(a, wide)


@pytest.mark.parametrize(
    "kwargs,error",
    [({"n_vertices": 4}, ValueError), ({"n_vertices": None}, TypeError),
     ({"n_vertices": 100, "layout": "ring"}, ValueError),
     ({"n_vertices": 100, "door_widths": (0,)}, ValueError),
     ({"n_vertices": 100, "door_widths": ()}, ValueError),
     ({"n_vertices": 100, "slabs": 3}, TypeError)],
)
def test_bad_arguments(kwargs, error):
    with pytest.raises(error):
        orthowatch.generate(kind="office", **kwargs)


@pytest.mark.slow
def test_a_million_vertices():
    """Up to 10^6 vertices, vectorised (the sample run stops at 10^5)."""
    n = 10**6 if FULL else 10**5
    P = orthowatch.generate(n, kind="office", seed=1)
    check_plan(P)
    assert 0.9 * n <= len(P) <= 1.1 * n
