"""Theorem 5 of docs/theory/: in the float variant the fewest bends are the same under "axis"
as under "rect".

- At least as many under "axis": a route that covers under "axis" covers under "rect".
- No more: the proof turns an optimal "rect" staircase (Corollary 1: from {A} x I_first to
  {B} x I_last) into a route that covers under "axis" with as many bends. A horizontal end
  segment runs on to the wall. A vertical end segment at x = A, from I_first to h, moves left to
  the first column boundary x_j whose right column holds h, and starts at the far end of the
  interval of the column left of x_j, which it then passes.

Checked here on the C++ "rect" optimum: the construction's route lies in P, covers under "axis"
(brute_coverage, independent of the solver), and has exactly the "rect" optimum's bends, which
equal the brute-force "axis" optimum's bends. CI: 600 generated and 300 column polygons; the full
sweep: 3,000 of each.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

import orthowatch

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum, route_bends
from tests.support.columns import column_polygon
from tests.support.sweep import FULL
from tests.theory.end_constraints import as_fraction_ring, columns, inside
from tests.theory.normal_form import funnel_ends, simplify

N_POLYGONS = 3000 if FULL else 600


def _mirror(points):
    return [(-x, y) for x, y in points]


def _mirror_columns(cols):
    return [(-x1, -x0, lo, hi) for x0, x1, lo, hi in reversed(cols)]


def _left_end_for_axis(cols, route):
    """Theorem 5's change at the left end of a staircase that starts on {A} x I_first."""
    (x0, y0), (x1, y1) = route[0], route[1]
    if y0 == y1:  # horizontal: run on at y0 (in I_first, so in every column left of A) to x_min
        return [(cols[0][0], y0)] + route[1:]
    up = y1 > y0
    j = next((j for j, col in enumerate(cols) if col[0] < x0 and 0 < j
              and (col[3] >= y1 if up else col[2] <= y1)), None)
    if j is None:  # no column left of A holds y1: pass the column just left of A at x = A
        j = next(j for j, col in enumerate(cols) if col[0] == x0)
    left = cols[j - 1]
    start = (cols[j][0], left[2] if up else left[3])
    return [start, (cols[j][0], y1)] + route[2:]


def route_for_axis(ring, rect_route, move_verticals=True):
    """The proof's route: as many bends as the "rect" staircase, covering under "axis".
    ``move_verticals=False`` only runs horizontal end segments on to the walls (the tests show
    that this does not cover)."""
    cols = columns(ring)
    A, B = funnel_ends(cols)
    pts = simplify([(Fraction(x), Fraction(y)) for x, y in rect_route])
    if pts[0][0] > pts[-1][0]:
        pts = pts[::-1]
    if A >= B:  # one vertical segment at some x in [B, A] through P's section there
        x = pts[0][0]
        lo = min(c[2] for c in cols if c[0] <= x <= c[1])
        hi = max(c[3] for c in cols if c[0] <= x <= c[1])
        return [(x, lo), (x, hi)]
    assert (pts[0][0], pts[-1][0]) == (A, B), (pts, A, B)
    change = _left_end_for_axis if move_verticals else _run_on_if_horizontal
    pts = change(cols, pts)
    pts = _mirror(change(_mirror_columns(cols), _mirror(pts[::-1])))[::-1]
    return simplify(pts)


def _run_on_if_horizontal(cols, route):
    return _left_end_for_axis(cols, route) if route[0][1] == route[1][1] else route


def check(P):
    ring = as_fraction_ring(P)
    rect = orthowatch.solve(np.asarray(P), visibility="rect", algorithm="optimal",
                            orientation="x")
    R = route_for_axis(ring, rect.points.tolist())
    assert inside(columns(ring), R), (P, rect.points.tolist(), R)
    assert covers(P, R, "axis"), (P, rect.points.tolist(), R)
    assert route_bends(R) == rect.bends, (P, rect.points.tolist(), R)
    return rect.bends


@pytest.mark.parametrize("family", ["generated", "columns"])
def test_the_fewest_bends_are_the_same_under_both_models(family):
    count = N_POLYGONS if family == "generated" else N_POLYGONS // 2
    bends = set()
    for i in range(count):
        if family == "generated":
            P = orthowatch.generate(slabs=1 + i % 10, seed=630000 + i).tolist()
        else:
            P = column_polygon(640000 + i)
        b = check(P)
        if i % 3 == 0:  # the brute force agrees (the construction gives the upper bound)
            assert optimum(P, "axis")[0] == b, P
        bends.add(b)
    assert len(bends) >= 5, bends


def test_vertical_ends_must_move():
    """Left at x = A, a vertical end segment does not watch the wider columns left of A."""
    broken = 0
    for i in range(300):
        P = orthowatch.generate(slabs=2 + i % 8, seed=660000 + i).tolist()
        rect = orthowatch.solve(np.asarray(P), visibility="rect", algorithm="optimal",
                                orientation="x")
        R = route_for_axis(as_fraction_ring(P), rect.points.tolist(), move_verticals=False)
        broken += not covers(P, R, "axis")
    assert broken >= 10, broken


def test_larger_polygons():
    """The construction is O(n); on larger polygons it is checked against brute_coverage only."""
    for i in range(30):
        check(orthowatch.generate(40 + 10 * i, seed=650000 + i).tolist())


def test_no_axis_route_has_fewer_bends_than_theorem_5_allows():
    """Every covering "axis" route has at least the "rect" optimum's bends: the library's own
    "paper" and "heuristic" routes (verified by the CGAL checker, conftest.py) are no exception,
    and the paper's has more on some polygons."""
    more = 0
    for i in range(200):
        P = (orthowatch.generate(slabs=2 + i % 9, seed=670000 + i) if i % 2 else
             np.array(column_polygon(680000 + i), dtype=np.int64))
        fewest = orthowatch.solve(P, visibility="rect", algorithm="optimal",
                                  orientation="x").bends
        for algorithm in ("paper", "heuristic"):
            route = orthowatch.solve(P, visibility="axis", algorithm=algorithm, orientation="x")
            assert route.bends >= fewest, (P.tolist(), algorithm, route.points.tolist())
            more += algorithm == "paper" and route.bends > fewest
    assert more >= 10, more
