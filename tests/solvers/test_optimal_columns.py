"""Every case algorithm="optimal" ships, against the exact brute force on the column polygons of
tests/support/columns.py (wider height ranges than ``orthowatch.generate``; 1-14 columns).

- "rect" without a start (Theorem 1, Corollary 1, Theorem 2);
- "rect" from boundary starts that see all of P on one side (Theorem 3), and from the others
  (Theorem 9);
- "axis" from the corners and the midpoints of both end walls (Lemma 7, Theorem 4);
- "axis" without a start (Theorem 7), and from two boundary starts (Theorem 8, or Theorem 4 when
  a start lies on an end wall).

Equal bends, exactly equal length, the route starts at s, and it covers by brute_coverage (and by
the CGAL verifier, conftest.py). CI: 300 polygons; the full sweep: 3,000.
"""

from __future__ import annotations

import numpy as np
import pytest

import orthowatch

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum
from tests.solvers.starts import box_of
from tests.support.columns import column_polygon
from tests.support.sweep import FULL, boundary_starts, exact_length

N_POLYGONS = 3000 if FULL else 300


def end_wall_points(P):
    """The two corners and the midpoint of the leftmost and of the rightmost wall."""
    x = P[:, 0]
    out = []
    for wall in (x.min(), x.max()):
        ys = P[x == wall, 1]
        lo, hi = float(ys.min()), float(ys.max())
        out += [(float(wall), y) for y in (lo, hi, (lo + hi) / 2)]
    return out


def assert_optimal(P, visibility, start=None):
    route = orthowatch.solve(P, visibility=visibility, algorithm="optimal", start=start,
                             orientation="x")
    expected = optimum(P.tolist(), visibility, start=start)[:2]
    got = (route.bends, exact_length(route.points))
    assert got == expected, (P.tolist(), visibility, start, route.points.tolist(), expected)
    assert covers(P.tolist(), route.points.tolist(), visibility), (P.tolist(), visibility, start)
    if start is not None:
        assert tuple(route.points[0]) == start, (P.tolist(), start, route.points.tolist())
    return route


@pytest.mark.parametrize("block", range(0, N_POLYGONS, 150))
def test_optimal_equals_the_brute_force_on_column_polygons(block):
    seen = {"rect": 0, "rect from a start": 0, "rect from neither box": 0, "axis from a wall": 0,
            "axis": 0, "axis from a start": 0}
    bends = set()
    for i in range(block, min(block + 150, N_POLYGONS)):
        P = np.array(column_polygon(470000 + i), dtype=np.int64)
        bends.add(assert_optimal(P, "rect").bends)
        seen["rect"] += 1
        for s in boundary_starts(P, i, 4) + end_wall_points(P)[::2]:
            assert_optimal(P, "rect", s)
            seen["rect from a start" if box_of(P, s) is not None else "rect from neither box"] += 1
        for s in end_wall_points(P):
            bends.add(assert_optimal(P, "axis", s).bends)
            seen["axis from a wall"] += 1
        bends.add(assert_optimal(P, "axis").bends)
        seen["axis"] += 1
        for s in boundary_starts(P, i, 2):
            assert_optimal(P, "axis", s)
            seen["axis from a start"] += 1
    assert min(seen.values()) >= 50, seen
    assert len(bends) >= 5, bends
