"""algorithm="paper" on hand cases through the Python API. Each expected route is worked out in
the comment from docs/theory/paper-method.md; every route is also checked by the exact checker."""

from __future__ import annotations

import numpy as np
import pytest

from tests.support.paper_solve import paper_solve
from tests.support.sweep import assert_covers

RECTANGLE = [(0, 0), (3, 0), (3, 1), (0, 1)]
L_SHAPE = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
U = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
PLUS = [(1, 0), (2, 0), (2, 1), (3, 1), (3, 2), (2, 2), (2, 3), (1, 3), (1, 2), (0, 2), (0, 1),
        (1, 1)]
STAIRS = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 2), (1, 2), (1, 1), (0, 1)]
Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]

CASES = {
    # One slab [0,3]x[0,1], one group, y = M = 1. rect: a = x_1 = 3 > b = x_0 = 0, so the single
    # point (b, y) = (0, 1). axis: the untrimmed align.
    "rectangle": (RECTANGLE, {"rect": [(0, 1)], "axis": [(0, 1), (3, 1)]}),
    # Slabs [0,1]x[0,2], [1,2]x[0,1]: one group, corridor [0,1], y = 1. rect: slab 0 has
    # hi_0 = 2 >= hi_1 = 1, so a = x_1 = 1; from the right lo_1 <= lo_0, so b = x_1 = 1: a = b, the
    # single point (1, 1) (the reflex vertex, which sees all of the L).
    "L": (L_SHAPE, {"rect": [(1, 1)], "axis": [(0, 1), (2, 1)]}),
    # Slabs [0,3], [0,1], [0,3]: corridor [0,1], y = 1; a = x_1 = 1, b = x_2 = 2.
    "U": (U, {"rect": [(1, 1), (2, 1)], "axis": [(0, 1), (3, 1)]}),
    # Slabs [1,2], [0,3], [1,2]: corridor [1,2], y = 2; a = x_2 = 2 > b = x_1 = 1: point (1, 2).
    "plus": (PLUS, {"rect": [(1, 2)], "axis": [(0, 2), (3, 2)]}),
    # Slabs [0,1], [0,2], [0,3]: corridor [0,1], y = 1; lo_0 <= lo_1 gives a = 1; slab 2 is a local
    # maximum from the right, b = x_2 = 2.
    "3-step staircase": (STAIRS, {"rect": [(1, 1), (2, 1)], "axis": [(0, 1), (3, 1)]}),
    # Slabs [0,1], [0,3], [2,3]: groups {0,1} corridor [0,1] and {2} corridor [2,3]; y_1 = M_1 = 1
    # (group 2 is above), y_2 = m_2 = 2; Pi = (0,1),(2,1),(2,2),(3,2). rect: a = 1, b = x_2 = 2.
    "Z": (Z, {"rect": [(1, 1), (2, 1), (2, 2)], "axis": [(0, 1), (2, 1), (2, 2), (3, 2)]}),
}


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("visibility", ["rect", "axis"])
def test_hand_case(name, visibility):
    polygon, expected = CASES[name]
    route = paper_solve(polygon, visibility=visibility, orientation="x")
    assert route.points.tolist() == [list(p) for p in expected[visibility]]
    assert route.bends == max(len(expected[visibility]) - 2, 0)
    assert route.visibility == visibility and route.algorithm == "paper"
    assert_covers(np.array(polygon), route)


@pytest.mark.parametrize("name", sorted(CASES))
def test_hand_case_reversed_orientation(name):
    polygon, expected = CASES[name]
    route = paper_solve(polygon[::-1], orientation="x")
    assert route.points.tolist() == [list(p) for p in expected["rect"]]


FIXED = [
    # U under rect: T = (1,1)-(2,1) on Pi = (0,1)-(3,1).
    # Start (0,0): p = (0,1) lies before A, so s, p, then Pi on to B.
    ((0, 0), "rect", [(0, 0), (0, 1), (2, 1)]),
    # Start (3,3): p = (3,1) after B, so s, p, then Pi back to A.
    ((3, 3), "rect", [(3, 3), (3, 1), (1, 1)]),
    # Start (1.5,1) = p between A and B: both candidates have 1 bend and length 1.5; (i) wins.
    ((1.5, 1), "rect", [(1.5, 1), (1, 1), (2, 1)]),
    # Start (1.75,1): (ii) has length 0.25 + 1 < (i) 0.75 + 1.
    ((1.75, 1), "rect", [(1.75, 1), (2, 1), (1, 1)]),
    # Under axis T = Pi = (0,1)-(3,1); start (0,3): p = (0,1) = A, so s, p, then to B.
    ((0, 3), "axis", [(0, 3), (0, 1), (3, 1)]),
]


@pytest.mark.parametrize("start, visibility, expected", FIXED)
def test_fixed_variant_hand_cases(start, visibility, expected):
    route = paper_solve(U, visibility=visibility, start=start, orientation="x")
    assert route.points.tolist() == [list(p) for p in expected]
    assert_covers(np.array(U), route)
