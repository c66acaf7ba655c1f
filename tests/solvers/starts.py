"""Start points and Theorem 3's boxes, shared by the solver tests of the fixed variant.

``box_of``, ``wall_starts`` and ``starts_of`` came from test_optimal_start.py (Theorem 3), and are
also used by test_optimal_columns.py and test_optimal_rect_start.py (Theorem 9: the starts in
neither box); ``on_a_wall`` came from test_optimal_axis.py (Theorem 4) and is also used by
test_optimal_axis_start.py. The boxes are computed from tests/theory/end_constraints.py and
tests/theory/normal_form.py, not by the solver.
"""

from __future__ import annotations

from fractions import Fraction

from tests.support.sweep import boundary_starts
from tests.theory.end_constraints import as_fraction_ring, columns
from tests.theory.normal_form import funnel_ends


def box_of(polygon, start):
    """Which box of Theorem 3 holds the start: "left" (U_L), "right" (U_R, not U_L) or None."""
    cols = columns(as_fraction_ring([tuple(map(float, p)) for p in polygon]))
    A, B = funnel_ends(cols)
    x, y = Fraction(start[0]), Fraction(start[1])
    (lo_f, hi_f), (lo_l, hi_l) = cols[0][2:], cols[-1][2:]
    if x <= A and lo_f <= y <= hi_f:
        return "left"
    if x >= B and lo_l <= y <= hi_l:
        return "right"
    return None


def wall_starts(P):
    """The midpoints of the leftmost and the rightmost vertical edge of an x-monotone polygon
    (always in U_L and in U_R)."""
    x = P[:, 0]
    out = []
    for wall in (x.min(), x.max()):
        ys = P[x == wall, 1]
        out.append((float(wall), float((ys.min() + ys.max()) / 2)))
    return out


def starts_of(P, seed):
    """Boundary starts: the sweep's four (vertices, an edge midpoint, a quarter point), four
    more from another draw, and the midpoints of the two end walls."""
    return boundary_starts(P, seed, 4) + boundary_starts(P, seed + 1, 4) + wall_starts(P)


def on_a_wall(P, s):
    x = P[:, 0]
    for wall in (x.min(), x.max()):
        ys = P[x == wall, 1]
        if s[0] == wall and ys.min() <= s[1] <= ys.max():
            return True
    return False
