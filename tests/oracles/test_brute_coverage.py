"""Tests of the brute-force coverage checker tests/oracles/brute_coverage.py.

Every expected answer is worked out by hand in the test (comments give the reasoning) or by an
independent slow oracle on a fine rational sample grid, for polygons with holes too (hand cases
around a pillar, the validation errors of each defect, random polygons of
tests/support/holed_shapes.py against a sample-grid oracle).  orthowatch is deliberately not
imported.
"""

from __future__ import annotations

import random
from fractions import Fraction as Fr

import numpy as np
import pytest

from tests.oracles.brute_coverage import covers, route_inside, uncovered_witness
from tests.oracles.polyominoes import point_in_polygon, random_polyomino, trace, valid_polyomino
from tests.support.holed_shapes import holed_cells, in_polygon
from tests.support.shapes import COMB, PLUS, RECT, STAIR, U_POLY, Z_POLY



def in_P_pieces(q, pieces):
    """q in a union of closed rectangles (x0, x1, y0, y1) -- for hand-checking witnesses."""
    return any(x0 <= q[0] <= x1 and y0 <= q[1] <= y1 for x0, x1, y0, y1 in pieces)


def assert_witness(poly, route, vis, pieces, unseen):
    """The witness exists, is a Fraction pair, lies in P, and is unseen by the hand rule."""
    w = uncovered_witness(poly, route, vis)
    assert w is not None
    assert all(isinstance(c, Fr) for c in w)
    assert in_P_pieces(w, pieces), w
    assert unseen(w), w
    return w


# ------------------------------------------------------------------------------- rectangle


@pytest.mark.parametrize("p", [(0, 0), (3, 1), (1.5, 0.5), (3, 0.25), (Fr(1, 3), 1), (2, 0)])
def test_rectangle_single_point_covers_under_rect(p):
    # P is a rectangle: the rectangle with diagonal pq has both corners in P, so it is in P.
    assert covers(RECT, [p], "rect")
    assert uncovered_witness(RECT, [p], "rect") is None


@pytest.mark.parametrize("x", [0, 1.5, 3, Fr(7, 3)])
def test_rectangle_axis_full_height_vertical_segment_covers(x):
    # Every horizontal chord of P is the full width [0, 3] at height y in [0, 1]; it contains
    # the route point (x, y).
    assert covers(RECT, [(x, 0), (x, 1)], "axis")
    assert covers(RECT, [(x, 1), (x, 0)], "axis")


@pytest.mark.parametrize("y", [0, 0.5, 1, Fr(1, 7)])
def test_rectangle_axis_full_width_horizontal_segment_covers(y):
    # Every vertical chord is x = c, 0 <= y <= 1, and contains the route point (c, y).
    assert covers(RECT, [(0, y), (3, y)], "axis")
    assert covers(RECT, [(3, y), (0, y)], "axis")


def test_rectangle_axis_short_horizontal_segment_fails():
    route = [(0, 0.5), (2, 0.5)]
    assert route_inside(RECT, route)
    assert not covers(RECT, route, "axis")
    # q = (qx, qy) sees the route vertically iff qx <= 2 (its vertical chord x = qx meets the
    # route only if qx is in [0, 2]) and horizontally iff qy = 1/2.  So unseen iff qx > 2 and
    # qy != 1/2.
    assert_witness(RECT, route, "axis", [(0, 3, 0, 1)], lambda w: w[0] > 2 and w[1] != Fr(1, 2))
    # The same segment covers under "rect" (any single point of it does).
    assert covers(RECT, route, "rect")


def test_rectangle_axis_short_vertical_segment_and_single_point_fail():
    route = [(1, 0), (1, 0.5)]
    assert not covers(RECT, route, "axis")
    # unseen iff the horizontal chord y = qy misses the route (qy > 1/2) and qx != 1.
    assert_witness(RECT, route, "axis", [(0, 3, 0, 1)], lambda w: w[1] > Fr(1, 2) and w[0] != 1)
    # a single point (1, 0) sees only the cross x = 1 or y = 0
    assert not covers(RECT, [(1, 0)], "axis")
    assert_witness(RECT, [(1, 0)], "axis", [(0, 3, 0, 1)], lambda w: w[0] != 1 and w[1] != 0)


def test_rectangle_axis_route_along_boundary():
    # Routes on the boundary are allowed: the bottom edge spans the full width.
    assert route_inside(RECT, [(0, 0), (3, 0)])
    assert covers(RECT, [(0, 0), (3, 0)], "axis")
    assert covers(RECT, [(3, 0), (3, 1)], "axis")  # right edge spans the full height


# ------------------------------------------------------------------------------- U polygon

U_PIECES = [(0, 3, 0, 1), (0, 1, 0, 3), (2, 3, 0, 3)]


def test_u_bottom_of_notch_covers_under_rect():
    # q in the left arm [0,1]x[0,3]: clamp p = (1, 1); the rectangle lies in the left arm.
    # q in the base [0,3]x[0,1]: p = (clamp(qx, 1, 2), 1); the rectangle lies in the base.
    # right arm: symmetric with p = (2, 1).
    route = [(1, 1), (2, 1)]
    assert route_inside(U_POLY, route)
    assert covers(U_POLY, route, "rect")
    assert covers(U_POLY, route[::-1], "rect")


def test_u_bottom_of_notch_fails_under_axis():
    route = [(1, 1), (2, 1)]
    assert not covers(U_POLY, route, "axis")

    # q sees the route iff (qy = 1 and its horizontal chord reaches [1, 2], i.e. always at
    # qy = 1) or (qx in [1, 2] and its vertical chord reaches y = 1, i.e. always).
    def unseen(w):
        return w[1] != 1 and not (1 <= w[0] <= 2)

    assert_witness(U_POLY, route, "axis", U_PIECES, unseen)
    assert not covers(U_POLY, [(1.5, 1)], "axis")


def test_u_full_width_line_covers_under_axis():
    # every vertical chord (x in [0,1] or [2,3]: y in [0,3]; x in (1,2): y in [0,1]) contains
    # (x, 1), which is on the route.
    assert covers(U_POLY, [(0, 1), (3, 1)], "axis")
    assert covers(U_POLY, [(0, 0.5), (3, 0.5)], "axis")
    # y = 1.5 crosses the notch: the route leaves P.
    assert not route_inside(U_POLY, [(0, 1.5), (3, 1.5)])
    assert not covers(U_POLY, [(0, 1.5), (3, 1.5)], "axis")
    # truncated: q with qx in (2.9, 3] and qy != 1 is unseen (its vertical chord meets the route
    # only if qx <= 2.9; its horizontal chord holds a route point only if qy = 1).
    assert_witness(U_POLY, [(0, 1), (2.9, 1)], "axis", U_PIECES,
                   lambda w: w[0] > Fr(2.9) and w[1] != 1)  # fmt: skip


# ------------------------------------------------------------------------------- Z polygon

Z_PIECES = [(0, 2, 0, 1), (1, 2, 0, 3), (1, 3, 2, 3)]


def test_z_axis_vertical_line():
    # Horizontal chords: y in [0,1]: [0,2]; y in (1,2): [1,2]; y in [2,3]: [1,3].  All contain
    # x in [1, 2], so a full-height vertical segment at any x in [1, 2] covers.
    for x in (1.5, 1, 2, 1.2):
        assert covers(Z_POLY, [(x, 0), (x, 3)], "axis"), x
    # Shifted sideways out of [1, 2]: leaves P.
    assert not covers(Z_POLY, [(2.5, 0), (2.5, 3)], "axis")
    assert not covers(Z_POLY, [(0.5, 0), (0.5, 3)], "axis")
    # Shifted up: leaves P.
    assert not route_inside(Z_POLY, [(1.5, 0.5), (1.5, 3.5)])
    # Truncated at the top: q with qy > 2.9 and qx != 1.5 is unseen.
    assert_witness(Z_POLY, [(1.5, 0), (1.5, 2.9)], "axis", Z_PIECES,
                   lambda w: w[1] > Fr(2.9) and w[0] != Fr(3, 2))  # fmt: skip
    # Truncated at the bottom: q with qy < 0.1 and qx != 1.5 is unseen.
    assert_witness(Z_POLY, [(1.5, 0.1), (1.5, 3)], "axis", Z_PIECES,
                   lambda w: w[1] < Fr(0.1) and w[0] != Fr(3, 2))  # fmt: skip
    # Both ends shrunk: shifted down inside P.
    assert not covers(Z_POLY, [(1.5, 0), (1.5, 2)], "axis")


def test_z_rect_middle_segment():
    # {1.5} x [1, 2]: bottom part q: p = (1.5, 1), rectangle in [0,2]x[0,1]; middle: p = (1.5,
    # qy); top: p = (1.5, 2), rectangle in [1,3]x[2,3].  Any x in [1, 2] works the same way.
    for x in (1.5, 1, 2, Fr(4, 3)):
        assert covers(Z_POLY, [(x, 1), (x, 2)], "rect"), x

    # Shifted up to [1.1, 2.1]: q in the bottom part with qx < 1 needs the rectangle with
    # corner p = (1.5, 1.1), which contains (qx, 1.1), outside P.  Unseen iff qx < 1, qy <= 1.
    def unseen_up(w):
        return w[0] < 1 and w[1] <= 1

    assert_witness(Z_POLY, [(1.5, 1.1), (1.5, 2.1)], "rect", Z_PIECES, unseen_up)

    # Truncated to [1, 1.9]: q in the top part with qx > 2 needs corner (qx, 1.9), outside.
    def unseen_trunc(w):
        return w[0] > 2 and w[1] >= 2

    assert_witness(Z_POLY, [(1.5, 1), (1.5, 1.9)], "rect", Z_PIECES, unseen_trunc)
    # A single point does not cover the Z (it cannot see both (0, 0) and (3, 3)).
    assert not covers(Z_POLY, [(1.5, 1.5)], "rect")
    # Shifted sideways out of [1, 2]: leaves P.
    assert not covers(Z_POLY, [(2.5, 1), (2.5, 2)], "rect")
    assert not covers(Z_POLY, [(0.5, 1), (0.5, 2)], "rect")


# -------------------------------------------------------------------------------- plus

PLUS_PIECES = [(1, 2, 0, 3), (0, 3, 1, 2)]


def test_plus():
    # Centre point c: q in an arm, say the bottom arm [1,2]x[0,1]: the rectangle with diagonal
    # cq has x-range in [1, 2], so it lies in the vertical bar [1,2]x[0,3].
    for c in [(1.5, 1.5), (1, 1), (2, 2), (1, 2), (Fr(5, 4), Fr(7, 4))]:
        assert covers(PLUS, [c], "rect"), c
    # A point in the left arm cannot see the bottom arm: corner (px, qy) is outside.
    assert not covers(PLUS, [(0.5, 1.5)], "rect")
    # Under axis the centre point sees only the cross through it.
    assert not covers(PLUS, [(1.5, 1.5)], "axis")
    assert_witness(PLUS, [(1.5, 1.5)], "axis", PLUS_PIECES,
                   lambda w: w[0] != Fr(3, 2) and w[1] != Fr(3, 2))  # fmt: skip
    # The full cross covers under axis: every horizontal chord at y in [1,2] is [0,3] and
    # meets x = 1.5; at y in [0,1) or (2,3] it is [1,2] and meets x = 1.5 too.
    assert covers(PLUS, [(1.5, 0), (1.5, 3)], "axis")
    assert covers(PLUS, [(0, 1.5), (3, 1.5)], "axis")


# ------------------------------------------------------------------------------ staircase

STAIR_PIECES = [(i, i + 1, 0, i + 1) for i in range(5)]


def test_staircase_single_point():
    # P = {0 <= x <= 5, 0 <= y <= h(x)}, h(x) = floor(x) + 1 (h(5) = 5), h nondecreasing, so
    # [a,b]x[c,d] is in P iff c >= 0 and d <= h(a).  p sees q iff max(py, qy) <= h(min(px, qx)).
    # q = (0, 1) forces py <= 1; q = (4.5, 5) forces min(px, 4.5) >= 4, i.e. px >= 4.  Any p in
    # [4,5]x[0,1] covers: if qx <= px then h(qx) >= qy and h(qx) >= 1 >= py; if qx > px >= 4
    # then h(px) >= 5 >= qy.  So the covering points are exactly [4, 5] x [0, 1].
    for p in [(4, 0), (5, 1), (4.5, 0.5), (4, 1), (5, 0)]:
        assert covers(STAIR, [p], "rect"), p
    # (1, 1) (the guess in the brief) does not: it misses the top of the last step.
    assert_witness(STAIR, [(1, 1)], "rect", STAIR_PIECES, lambda w: w[1] > 2)
    # Just left of x = 4: points above y = 4 are unseen.
    assert_witness(STAIR, [(3.9, 0)], "rect", STAIR_PIECES, lambda w: w[1] > 4)
    # Just above y = 1: q with qx < 1 needs max(1.1, qy) <= h(qx) = 1: never, so the first
    # slab (minus its right edge x = 1, where h = 2) is unseen; every other q is seen.
    assert_witness(STAIR, [(4, 1.1)], "rect", STAIR_PIECES, lambda w: w[0] < 1)


# ---------------------------------------------------------------------------------- comb


def test_comb_u_turn_route_covers_under_axis():
    # route-facts.md fact 1: (1,1) -> (0,1) -> (7,1) is one line y = 1, x in [0, 7]; every
    # vertical chord (teeth: y in [0, 3]; gaps: y in [0, 1]) contains (x, 1).
    route = [(1, 1), (0, 1), (7, 1)]
    assert route_inside(COMB, route)
    assert covers(COMB, route, "axis")
    assert covers(COMB, [(0, 1), (7, 1)], "axis")
    # Without the reversal, starting at (1, 1) and going right misses the first tooth: q with
    # qx < 1 has vertical chord x = qx (the route needs x >= 1) and its horizontal chord holds
    # a route point only if qy = 1.  So unseen iff qx < 1 and qy != 1.
    pieces = [(0, 7, 0, 1)] + [(i, i + 1, 0, 3) for i in (0, 2, 4, 6)]
    assert_witness(COMB, [(1, 1), (7, 1)], "axis", pieces, lambda w: w[0] < 1 and w[1] != 1)
    # The reversal stopping short of x = 0 is just as bad.
    assert not covers(COMB, [(1, 1), (0.5, 1), (7, 1)], "axis")
    # Truncated on the right.
    assert not covers(COMB, [(1, 1), (0, 1), (6.5, 1)], "axis")
    # Shifted up to y = 1.5: crosses the gaps outside P.
    assert not covers(COMB, [(1, 1.5), (0, 1.5), (7, 1.5)], "axis")
    # Under rect a single point of the base does not see all teeth tops, but the line does.
    assert covers(COMB, [(0, 1), (7, 1)], "rect")
    assert not covers(COMB, [(3.5, 0.5)], "rect")


# ------------------------------------------------------------------ thin (near zero) leftovers


@pytest.mark.parametrize("eps", [2.0**-50, Fr(1, 10**30), Fr(1, 3)])
def test_thin_pocket_axis(eps):
    # Base [0,3]x[0,1] with a pocket [1, 1+eps] x [1, 2] on top.  The route goes up the left
    # side and along the top of the base to x = 1.  Base points see (0, qy) horizontally; pocket
    # points at x = 1 see (1, 1) vertically; pocket points with x in (1, 1+eps] and y > 1 have
    # vertical chord x = qx (route stops at x = 1) and horizontal chord [1, 1+eps] (no route
    # point): an unseen sliver of width eps.  Extending the route to x = 1 + eps covers P.
    e = Fr(eps)
    poly = [(0, 0), (3, 0), (3, 1), (1 + e, 1), (1 + e, 2), (1, 2), (1, 1), (0, 1)]
    pieces = [(0, 3, 0, 1), (1, 1 + e, 1, 2)]
    short = [(0, 0), (0, 1), (1, 1)]
    assert route_inside(poly, short)
    assert not covers(poly, short, "axis")
    assert_witness(poly, short, "axis", pieces, lambda w: 1 < w[0] <= 1 + e and w[1] > 1)
    assert covers(poly, [(0, 0), (0, 1), (1 + e, 1)], "axis")
    assert covers(poly, [(0, 0), (0, 1), (3, 1)], "axis")
    # the same with float coordinates when eps is a float
    if isinstance(eps, float):
        fpoly = [(float(x), float(y)) for x, y in poly]
        assert not covers(fpoly, short, "axis")
        assert covers(fpoly, [(0, 0), (0, 1), (1 + eps, 1)], "axis")


@pytest.mark.parametrize("eps", [2.0**-50, Fr(1, 10**30)])
def test_thin_pocket_rect(eps):
    # Same polygon.  A point p = (px, 1/2) with px in [1, 1+eps] sees the pocket (the rectangle
    # stays in [1, 1+eps] x [0, 2]) and the base.  From px = 1 + 2 eps the rectangle to any
    # pocket point above y = 1 contains (px, qy) outside P: an unseen strip of width eps.
    e = Fr(eps)
    poly = [(0, 0), (3, 0), (3, 1), (1 + e, 1), (1 + e, 2), (1, 2), (1, 1), (0, 1)]
    pieces = [(0, 3, 0, 1), (1, 1 + e, 1, 2)]
    assert covers(poly, [(1, 0.5)], "rect")
    assert covers(poly, [(1 + e, 0.5)], "rect")
    assert not covers(poly, [(1 + 2 * e, 0.5)], "rect")
    assert_witness(poly, [(1 + 2 * e, 0.5)], "rect", pieces, lambda w: w[1] > 1)
    assert not covers(poly, [(1 - e, 0.5)], "rect")


def test_zero_width_limit_is_not_a_polygon():
    # The eps -> 0 limit of the thin pocket (a pocket of zero width whose "far edge" would be a
    # single segment) is a zero-width spike: not a simple polygon, so it is an error.
    # Zero-area leftovers are in fact impossible (module docstring, point 3): the checker
    # tests every edge and vertex face anyway and self-checks that claim.
    with pytest.raises(ValueError):
        covers([(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (1, 1), (0, 1)], [(0, 0)], "axis")


def test_float_exactness():
    # 0.1 + 0.2 != 0.3 in doubles; the checker must see the sliver between them.
    w = 0.1 + 0.2
    poly = [(0, 0), (w, 0), (w, 1), (0, 1)]
    assert not covers(poly, [(0, 0.5), (0.3, 0.5)], "axis")
    assert covers(poly, [(0, 0.5), (w, 0.5)], "axis")
    wit = uncovered_witness(poly, [(0, 0.5), (0.3, 0.5)], "axis")
    assert Fr(0.3) < wit[0] < Fr(w)
    # route point just outside the polygon
    assert not route_inside(poly, [(0.30000000000000010, 0.5)])


# ------------------------------------------------------------------------- broken routes


def test_route_leaving_polygon():
    assert not route_inside(U_POLY, [(0, 2), (3, 2)])  # crosses the notch
    assert not covers(U_POLY, [(0, 2), (3, 2)], "rect")
    assert not route_inside(U_POLY, [(1.5, 2)])  # single point in the notch
    assert not covers(U_POLY, [(1.5, 2)], "rect")
    assert not route_inside(RECT, [(0, 0), (4, 0)])  # beyond the right edge
    assert not route_inside(RECT, [(-1, 0.5)])
    assert not route_inside(U_POLY, [(0.5, 2), (0.5, 3), (2.5, 3)])  # along y = 3 over the gap
    assert route_inside(U_POLY, [(0.5, 2), (0.5, 1), (2.5, 1), (2.5, 3)])
    with pytest.raises(ValueError):
        uncovered_witness(U_POLY, [(0, 2), (3, 2)], "rect")


def test_diagonal_segments_rejected():
    assert not route_inside(RECT, [(0, 0), (1, 1)])
    assert not covers(RECT, [(0, 0), (1, 1)], "rect")
    assert not covers(RECT, [(0, 0), (3, 0), (2, 1)], "axis")
    with pytest.raises(ValueError):
        uncovered_witness(RECT, [(0, 0), (1, 1)], "rect")


def test_degenerate_routes_allowed():
    # repeated points and a U-turn are fine
    assert covers(RECT, [(1, 0), (1, 0), (1, 1), (1, 1)], "axis")
    assert covers(RECT, [(1, 0), (1, 1), (1, 0.5)], "axis")


@pytest.mark.parametrize(
    "poly, route, vis",
    [
        (RECT, [(0, 0)], "weak"),
        (RECT, [(0, 0)], None),
        (RECT, [], "rect"),
        (RECT, [(0, 0, 0)], "rect"),
        (RECT, [(0,)], "rect"),
        (RECT, [("0", 0)], "rect"),
        (RECT, "ab", "rect"),
        (RECT, [(float("nan"), 0)], "rect"),
        (RECT, [(float("inf"), 0)], "rect"),
        (RECT, [(True, 0)], "rect"),
        (RECT, 5, "rect"),
        ([(0, 0), (3, 0), (3, 1)], [(0, 0)], "rect"),  # too few vertices
        ([(0, 0), (3, 0), (2, 1), (0, 1)], [(0, 0)], "rect"),  # diagonal edge
        ([(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (1, 2), (1, 1), (0, 1)], [(0, 0)], "rect"),
        ([(0, 0), (2, 0), (2, 2), (1, 2), (1, -1), (0, -1)], [(0, 0)], "rect"),  # crossing
        ([(0, 0), (3, 0), (3, 1), (4, 1), (3, 1), (0, 1)], [(0, 0)], "rect"),  # spike
        ([(0, 0), (0, 0), (0, 0), (0, 0)], [(0, 0)], "rect"),
    ],
)
def test_malformed_arguments(poly, route, vis):
    with pytest.raises(ValueError):
        covers(poly, route, vis)
    with pytest.raises(ValueError):
        uncovered_witness(poly, route, vis)
    if vis in ("rect", "axis"):
        with pytest.raises(ValueError):
            route_inside(poly, route)


def test_normalisation_and_orientation():
    # closing vertex repeated, collinear middle vertices, clockwise, rotated start, numpy input
    variants = [
        U_POLY,
        U_POLY + [U_POLY[0]],
        U_POLY[::-1],
        U_POLY[3:] + U_POLY[:3],
        [(0, 0), (1.5, 0), (3, 0), (3, 2), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3), (0, 1)],
        [(Fr(x), Fr(y)) for x, y in U_POLY],
        np.array(U_POLY, dtype=float),
        np.array(U_POLY, dtype=np.int64),
    ]
    for poly in variants:
        assert covers(poly, [(1, 1), (2, 1)], "rect")
        assert not covers(poly, [(1, 1), (2, 1)], "axis")
        assert covers(poly, np.array([(0, 1), (3, 1)]), "axis")


# ------------------------------------------------------------- randomized vs a slow oracle
#
# Polygons are polyominoes on an integer grid (simply connected, no pinch vertex); routes have
# half-integer vertices.  Scaled by 4, the oracle works on the integer sample grid S of all
# multiples of 1/4.  It is exact: every face of the checker's doubled grid (lines at multiples
# of 1/2, open intervals between them) contains a point of S; a closed rectangle with corners in
# S that meets the outside of P (a union of open unit cells, open unit edges and vertices of
# the integer grid) meets it in a point of S; a route point seeing q can be replaced by one in
# S (for "rect" the clamp of q onto the segment, for "axis" the crossing point of the route with
# q's line, both in S).  Membership of a sample point is "in some closed unit cell of the
# polyomino", cross-checked with exact point-in-polygon on the traced vertex list.


class Oracle:
    def __init__(self, cells, ring):
        xs = [c[0] for c in cells]
        ys = [c[1] for c in cells]
        self.W, self.H = max(xs) + 2, max(ys) + 2
        n, m = 4 * self.W + 1, 4 * self.H + 1
        M = np.zeros((n, m), dtype=bool)
        for i, j in cells:
            M[4 * i : 4 * i + 5, 4 * j : 4 * j + 5] = True
        ring4 = [(4 * x, 4 * y) for x, y in ring]
        for a in range(n):
            for b in range(m):
                assert M[a, b] == point_in_polygon((a, b), ring4), (a, b)
        self.M = M

    def route_samples(self, route4):
        """All sample points of a route given in units of 1/4; None if it has a diagonal."""
        pts = [route4[0]]
        for (a0, b0), (a1, b1) in zip(route4, route4[1:]):
            if a0 != a1 and b0 != b1:
                return None
            steps = max(abs(a1 - a0), abs(b1 - b0))
            for t in range(1, steps + 1):
                pts.append((a0 + (a1 - a0) * t // steps, b0 + (b1 - b0) * t // steps))
        return sorted(set(pts))

    def inside(self, a, b):
        return 0 <= a < self.M.shape[0] and 0 <= b < self.M.shape[1] and self.M[a, b]

    def route_inside(self, route4):
        pts = self.route_samples(route4)
        return pts is not None and all(self.inside(a, b) for a, b in pts)

    def unseen(self, route4, vis):
        """All unseen sample points (route assumed inside P)."""
        M = self.M
        pts = self.route_samples(route4)
        bad = []
        for a in range(M.shape[0]):
            for b in range(M.shape[1]):
                if not M[a, b]:
                    continue
                ok = False
                for pa, pb in pts:
                    if vis == "rect":
                        ok = M[min(a, pa) : max(a, pa) + 1, min(b, pb) : max(b, pb) + 1].all()
                    elif pa == a:
                        ok = M[a, min(b, pb) : max(b, pb) + 1].all()
                    elif pb == b:
                        ok = M[min(a, pa) : max(a, pa) + 1, b].all()
                    if ok:
                        break
                if not ok:
                    bad.append((a, b))
        return bad


def random_route(rng, oracle, inside_bias):
    """A random orthogonal route with half-integer vertices (returned in units of 1/4)."""
    W, H = oracle.W, oracle.H
    inside_pts = [(a, b) for a in range(0, 4 * W + 1, 2) for b in range(0, 4 * H + 1, 2)
                  if oracle.inside(a, b)]  # fmt: skip
    p = rng.choice(inside_pts)
    route = [p]
    for _ in range(rng.choice([0, 0, 1, 1, 2, 3, 4, 6])):
        for _attempt in range(10):
            a, b = route[-1]
            if rng.random() < 0.5:
                q = (2 * rng.randint(0, 2 * W), b)
            else:
                q = (a, 2 * rng.randint(0, 2 * H))
            if rng.random() > inside_bias or oracle.route_inside([route[-1], q]):
                route.append(q)
                break
    if rng.random() < 0.03 and len(route) >= 2:  # a diagonal segment
        a, b = route[-1]
        route.append((a + 2, b + 2))
    return route


def monotone_map(rng, n, kind):
    """Strictly monotone map on sample indices 0..n (units of 1/4), as floats or Fractions."""
    vals, v = [], Fr(rng.randint(-5, 5), rng.randint(1, 3))
    for _ in range(n + 1):
        vals.append(v)
        v += Fr(rng.randint(1, 9), rng.choice([1, 2, 3, 7, 1024]))
    if kind == "float":
        vals = [float(x) for x in vals]
        assert all(a < b for a, b in zip(vals, vals[1:]))
    if rng.random() < 0.5:
        vals = [-x for x in vals]
    return vals


def test_random_against_oracle():
    rng = random.Random(20240607)
    stats = {"cover": 0, "nocover": 0, "outside": 0}
    cases = 0
    while cases < 300:
        cells = random_polyomino(rng)
        if not valid_polyomino(cells):
            continue
        ring = trace(cells)  # unit-step vertices: includes collinear ones on purpose
        if rng.random() < 0.5:
            ring = ring[::-1]
        oracle = Oracle(cells, ring)
        for _ in range(3):
            vis = rng.choice(["rect", "axis"])
            route4 = random_route(rng, oracle, inside_bias=0.9)
            route = [(Fr(a, 4), Fr(b, 4)) for a, b in route4]
            inside = oracle.route_inside(route4)
            assert route_inside(ring, route) == inside, (ring, route)
            if not inside:
                stats["outside"] += 1
                assert not covers(ring, route, vis)
                with pytest.raises(ValueError):
                    uncovered_witness(ring, route, vis)
                continue
            bad = oracle.unseen(route4, vis)
            expected = not bad
            assert covers(ring, route, vis) == expected, (ring, route, vis, bad[:5])
            w = uncovered_witness(ring, route, vis)
            if expected:
                stats["cover"] += 1
                assert w is None
            else:
                stats["nocover"] += 1
                assert w is not None
                assert (4 * w[0], 4 * w[1]) in set(bad), (w, bad[:5])
                # zero-area leftovers are impossible: some open unit/2 cell is unseen entirely
                assert any(a % 2 == 1 and b % 2 == 1 for a, b in bad)

            # metamorphic: monotone per-axis reparametrisation, maybe transposed, float/Fraction
            kind = rng.choice(["float", "fraction"])
            fx = monotone_map(rng, 4 * oracle.W, kind)
            fy = monotone_map(rng, 4 * oracle.H, kind)
            tr = rng.random() < 0.5

            def f(a, b):
                return (fy[b], fx[a]) if tr else (fx[a], fy[b])

            ring2 = [f(4 * x, 4 * y) for x, y in ring]
            shift = rng.randrange(len(ring2))
            ring2 = ring2[shift:] + ring2[:shift]
            route2 = [f(a, b) for a, b in route4]
            assert covers(ring2, route2, vis) == expected
            cases += 1
    # the random cases must exercise both answers
    assert stats["cover"] > 60 and stats["nocover"] > 60 and stats["outside"] > 10, stats


# ----------------------------------------------------------------------------- speed sanity


def slab_polygon(lo, hi):
    """x-monotone polygon of slabs [i, i+1] x [lo[i], hi[i]]."""
    bottom = [pt for i, y in enumerate(lo) for pt in ((i, y), (i + 1, y))]
    top = [pt for i, y in enumerate(hi) for pt in ((i, y), (i + 1, y))]
    return bottom + top[::-1]


def test_speed_sanity_eight_slabs():
    # Not a timed assertion: thousands of checks must stay cheap.  Slabs overlap in y in [4, 5],
    # so the horizontal line y = 4.5 across all slabs is a route; under "axis" it covers iff every
    # vertical chord meets it (always: each slab's column contains y = 4.5).
    rng = random.Random(5)
    for _ in range(200):
        lo = [rng.randint(0, 4) for _ in range(8)]
        hi = [rng.randint(5, 9) for _ in range(8)]
        poly = slab_polygon(lo, hi)
        line = [(0, 4.5), (8, 4.5)]
        assert covers(poly, line, "axis")
        zig = [(0, 4)]
        for k in range(9):
            x, y = zig[-1]
            zig.append((x + 1, y) if k % 2 == 0 else (x, 9 - y))
        assert route_inside(poly, zig)
        for vis in ("rect", "axis"):
            assert covers(poly, zig, vis) == (uncovered_witness(poly, zig, vis) is None)


# ============================================================================ polygons with holes
#
# P = the closed outer region minus the open hole interiors (module docstring).  PILLAR is the
# 3x3 square with a 1x1 pillar in the middle: P is the union of the four closed strips
# bottom [0,3]x[0,1], top [0,3]x[2,3], left [0,1]x[0,3] and right [2,3]x[0,3].

PILLAR = {"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)], "holes": [[(1, 1), (1, 2), (2, 2), (2, 1)]]}
PILLAR_PIECES = [(0, 3, 0, 1), (0, 3, 2, 3), (0, 1, 0, 3), (2, 3, 0, 3)]


def test_pillar_single_corner_point_does_not_cover():
    # "rect": a rectangle with corner (0, 0) lies in P iff it lies in the bottom or the left
    # strip (otherwise it contains the pillar's interior point near (1, 1) + (e, e)).  So (0, 0)
    # sees exactly those strips, and the unseen points are those with x > 1 and y > 1: the
    # L-shaped part of P behind the pillar.
    assert route_inside(PILLAR, [(0, 0)])
    assert not covers(PILLAR, [(0, 0)], "rect")
    w = assert_witness(PILLAR, [(0, 0)], "rect", PILLAR_PIECES,
                       lambda w: w[0] > 1 and w[1] > 1)  # fmt: skip
    assert w[0] >= 2 or w[1] >= 2  # not in the pillar: behind it
    # "axis": (0, 0) sees the lines x = 0 and y = 0 only.
    assert not covers(PILLAR, [(0, 0)], "axis")
    assert_witness(PILLAR, [(0, 0)], "axis", PILLAR_PIECES, lambda w: w[0] != 0 and w[1] != 0)
    # Every corner of P is alike.  The pillar's corner (1, 1) sees the bottom and left strips
    # under "rect" and, like (0, 0), misses every point with x > 1 and y > 1: the rectangle
    # [1, qx] x [1, qy] contains pillar points near (1, 1).
    for c in [(3, 0), (3, 3), (0, 3), (1, 1)]:
        assert not covers(PILLAR, [c], "rect") and not covers(PILLAR, [c], "axis"), c
    assert_witness(PILLAR, [(1, 1)], "rect", PILLAR_PIECES, lambda w: w[0] > 1 and w[1] > 1)


def test_pillar_routes_that_cover():
    # "rect": a point of a strip sees the whole strip (a convex subset of P); (1, 1) is in the
    # bottom and left strips, (2, 2) in the top and right ones, so a route through both covers.
    # The shortest such route runs along the pillar: (1,1) -> (2,1) -> (2,2).
    for route in ([(1, 1), (2, 1), (2, 2)], [(2, 2), (1, 2), (1, 1)],
                  [(0, 0), (0, 2), (2, 2)], [(0.5, 0.5), (2.5, 0.5), (2.5, 2.5)]):  # fmt: skip
        assert route_inside(PILLAR, route), route
        assert covers(PILLAR, route, "rect"), route
        assert uncovered_witness(PILLAR, route, "rect") is None
    # The loop along the outer walls: every vertical chord ({x} x [0,3] for x in [0,1] or
    # [2,3]; {x} x [0,1] and {x} x [2,3] for x in (1,2)) contains a point of the bottom or top
    # wall, so it covers under "axis", and under "rect" it contains (0,0) and (3,3), which see
    # the four strips.
    walls = [(0, 0), (3, 0), (3, 3), (0, 3), (0, 0)]
    assert covers(PILLAR, walls, "axis") and covers(PILLAR, walls, "rect")
    # "axis", short routes: y = 1 from x = 0 to 3 meets every vertical chord except the upper
    # ones {x} x [2,3], x in (1,2); their points (x, y), y in (2,3], lie on the horizontal
    # chords [0,3] x {y}, which the climb x = 3, y in [1,3] meets.  Likewise (0,0) -> (0,2) ->
    # (3,2): y = 2 meets every vertical chord but the lower ones over (1,2), whose points have
    # the chords [0,3] x {y}, y in [0,1), met by x = 0.
    for route in ([(0, 1), (3, 1), (3, 3)], [(0, 0), (0, 2), (3, 2)]):
        assert covers(PILLAR, route, "axis"), route
    # Without the climb, the top middle (1,2) x (2,3] is unseen.
    assert_witness(PILLAR, [(0, 1), (3, 1), (3, 2)], "axis", PILLAR_PIECES,
                   lambda w: 1 < w[0] < 2 and w[1] > 2)  # fmt: skip


def test_pillar_loop_around_the_hole():
    # The pillar's own boundary is a route (on the boundary of P).  Under "rect" it contains
    # (1,1) and (2,2), so it covers.  Under "axis" a point q sees it iff q's vertical chord or
    # horizontal chord meets the square [1,2]^2: the chords at x in [1,2] or y in [1,2] do (a
    # chord at x in (1,2) ends on the pillar), the others are the full lines [0,3] at
    # x, y outside [1,2].  So the unseen points are the four corner squares.
    loop = [(1, 1), (2, 1), (2, 2), (1, 2), (1, 1)]
    assert route_inside(PILLAR, loop)
    assert covers(PILLAR, loop, "rect")
    assert not covers(PILLAR, loop, "axis")
    assert_witness(PILLAR, loop, "axis", PILLAR_PIECES,
                   lambda w: not 1 <= w[0] <= 2 and not 1 <= w[1] <= 2)  # fmt: skip


def test_pillar_route_along_one_side_of_the_hole():
    # x = 1, y in [0, 3]: along the left wall of the pillar, a valid route.  Under "rect" a
    # point q with x >= 2 and 1 < y < 2 (right of the pillar) is unseen: every rectangle from q
    # to a point (1, y') contains (3/2, q_y), inside the pillar.  Every other q is seen from
    # (1, q_y) (a horizontal segment in a strip) or lies in the left strip.
    route = [(1, 0), (1, 3)]
    assert route_inside(PILLAR, route)
    assert not covers(PILLAR, route, "rect")
    assert_witness(PILLAR, route, "rect", PILLAR_PIECES, lambda w: w[0] >= 2 and 1 < w[1] < 2)


def test_route_through_a_hole_is_not_a_route():
    # A segment across the pillar, a point inside it, a segment ending inside it: none lies in
    # P, so route_inside and covers say False and uncovered_witness raises ValueError (there is
    # no valid route to witness against).  The same segment stopped at the pillar's wall is fine.
    for route in ([(0, 1.5), (3, 1.5)], [(1.5, 1.5)], [(1.5, 0), (1.5, 1.5)],
                  [(0, 0), (0, 1.5), (1.5, 1.5), (1.5, 3)]):  # fmt: skip
        assert not route_inside(PILLAR, route), route
        for vis in ("rect", "axis"):
            assert not covers(PILLAR, route, vis), route
            with pytest.raises(ValueError):
                uncovered_witness(PILLAR, route, vis)
    assert route_inside(PILLAR, [(0, 1.5), (1, 1.5)])
    assert route_inside(PILLAR, [(1.5, 0), (1.5, 1)])


def test_two_holes_and_a_non_convex_outer_ring():
    # Outer L (0,0),(5,0),(5,3),(3,3),(3,5),(0,5) with the pillar [1,2]^2.  It is the union of
    # the convex pieces [0,5]x[0,1], [0,1]x[0,5], [0,3]x[2,5] and [2,5]x[0,3]; (1,1) lies in
    # the first two, (2,1) in the fourth, (1,2) in the third, so (2,1) -> (1,1) -> (1,2) covers
    # under "rect"; dropping (1,2) leaves the part above the pillar with 1 < x < 2 unseen (a
    # rectangle from there to a point with y <= 1 crosses the pillar, and so does one to a point
    # of the route with x <= 1 or x >= 2 -- all route points have y <= 1 or x <= 1).
    L = {"vertices": [(0, 0), (5, 0), (5, 3), (3, 3), (3, 5), (0, 5)],
         "holes": [[(1, 1), (2, 1), (2, 2), (1, 2)]]}  # fmt: skip
    assert covers(L, [(2, 1), (1, 1), (1, 2)], "rect")
    w = uncovered_witness(L, [(2, 1), (1, 1), (1, 1.5)], "rect")
    assert w is not None and 1 < w[0] < 2 and w[1] > 2
    # Two pillars in [0,5]x[0,3]: the middle column [2,3]x[0,3] between them is seen under
    # "rect" only from points with 2 <= x <= 3 for its middle part; a route from (1,1) to (4,1)
    # passes there.  Stopping at x = 3.5 leaves [4,5] x (1,2) unseen: a rectangle from there to
    # a route point (all have x <= 3.5) contains points of pillar 2 at the height of q.
    two = {"vertices": [(0, 0), (5, 0), (5, 3), (0, 3)],
           "holes": [[(1, 1), (2, 1), (2, 2), (1, 2)], [(3, 1), (4, 1), (4, 2), (3, 2)]]}
    assert covers(two, [(4, 1), (1, 1), (1, 2)], "rect")
    assert_witness(two, [(3.5, 1), (1, 1), (1, 2)], "rect", [(0, 5, 0, 1), (0, 5, 2, 3)] + [
        (a, a + 1, 0, 3) for a in (0, 2, 4)], lambda w: w[0] >= 4 and 1 < w[1] < 2)
    # A route from the left column to the right one through the band 1 < y < 2 would cross
    # both pillars.
    assert not route_inside(two, [(0.5, 1.5), (4.5, 1.5)])


def test_holes_input_forms():
    # Either orientation per ring, a closing copy, collinear middle vertices, rotated starts,
    # numpy arrays, tuples, Fractions, floats; the mapping without holes is the plain polygon.
    sq = [(0, 0), (3, 0), (3, 3), (0, 3)]
    pil = [(1, 1), (1, 2), (2, 2), (2, 1)]
    variants = [
        PILLAR,
        {"vertices": sq[::-1], "holes": [pil[::-1]]},
        {"vertices": sq + [sq[0]], "holes": [pil + [pil[0]]]},
        {"vertices": [(0, 0), (1.5, 0), (3, 0), (3, 3), (0, 3), (0, 1)],
         "holes": [[(1, 1), (1, 1.5), (1, 2), (2, 2), (2, 1), (1.5, 1)]]},
        {"vertices": sq[2:] + sq[:2], "holes": (tuple(pil[1:] + pil[:1]),)},
        {"vertices": np.array(sq, dtype=float), "holes": np.array([pil], dtype=np.int64)},
        {"holes": [[(Fr(x), Fr(y)) for x, y in pil]], "vertices": [(Fr(x), Fr(y)) for x, y in sq]},
    ]
    for poly in variants:
        assert covers(poly, [(1, 1), (2, 1), (2, 2)], "rect")
        assert not covers(poly, [(1, 1), (2, 1), (2, 1.5)], "rect")
        assert covers(poly, [(0, 1), (3, 1), (3, 3)], "axis")
        assert not route_inside(poly, [(1.5, 1.5)])
    for poly in ({"vertices": sq}, {"vertices": sq, "holes": []}, sq):
        assert covers(poly, [(1.5, 1.5)], "rect")  # no pillar: a point sees the square
        assert route_inside(poly, [(0, 1.5), (3, 1.5)])


HOLE_ERRORS = [
    # (polygon, fragments the message must contain)
    ({"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)], "holes": [[(4, 1), (5, 1), (5, 2), (4, 2)]]},
     ["ring 1", "not inside the outer ring", "vertex 0"]),  # hole outside
    ({"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)], "holes": [[(2, 1), (4, 1), (4, 2), (2, 2)]]},
     ["ring 1", "touches or crosses the outer ring", "vertex"]),  # hole crossing the outer ring
    ({"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)], "holes": [[(1, 1), (3, 1), (3, 2), (1, 2)]]},
     ["ring 1", "touches or crosses the outer ring"]),  # touching along an edge
    ({"vertices": [(0, 0), (4, 0), (4, 2), (2, 2), (2, 4), (0, 4)],
      "holes": [[(1, 1), (2, 1), (2, 2), (1, 2)]]},
     ["ring 1", "touches or crosses the outer ring"]),  # touching at a point: a reflex corner
    ({"vertices": [(0, 0), (4, 0), (4, 4), (0, 4)],
      "holes": [[(1, 1), (2, 1), (2, 2), (1, 2)], [(2, 2), (3, 2), (3, 3), (2, 3)]]},
     ["ring 2", "touches or crosses hole 1"]),  # two holes touching at a point
    ({"vertices": [(0, 0), (5, 0), (5, 3), (0, 3)],
      "holes": [[(1, 1), (2, 1), (2, 2), (1, 2)], [(2, 1), (4, 1), (4, 2), (2, 2)]]},
     ["ring 2", "touches or crosses hole 1"]),  # two holes sharing an edge
    ({"vertices": [(0, 0), (5, 0), (5, 3), (0, 3)],
      "holes": [[(1, 1), (3, 1), (3, 2), (1, 2)], [(2, 1.5), (4, 1.5), (4, 1.7), (2, 1.7)]]},
     ["ring 2", "touches or crosses hole 1"]),  # two holes overlapping
    ({"vertices": [(0, 0), (6, 0), (6, 6), (0, 6)],
      "holes": [[(1, 1), (5, 1), (5, 5), (1, 5)], [(2, 2), (3, 2), (3, 3), (2, 3)]]},
     ["ring 2", "lies inside hole 1"]),  # nested: hole 2 inside hole 1
    ({"vertices": [(0, 0), (6, 0), (6, 6), (0, 6)],
      "holes": [[(2, 2), (3, 2), (3, 3), (2, 3)], [(1, 1), (5, 1), (5, 5), (1, 5)]]},
     ["ring 1", "lies inside hole 2"]),  # nested the other way round
    ({"vertices": [(1, 1), (2, 1), (2, 2), (1, 2)], "holes": [[(0, 0), (3, 0), (3, 3), (0, 3)]]},
     ["ring 1", "not inside the outer ring"]),  # the "hole" encloses the outer ring
    ({"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)], "hole": [[(1, 1), (2, 1), (2, 2), (1, 2)]]},
     ["unknown key", "'hole'"]),
    ({"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)], "holes": [], "name": "x"},
     ["unknown key", "'name'"]),
    ({"holes": [[(1, 1), (2, 1), (2, 2), (1, 2)]]}, ["'vertices'"]),
    ({"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)], "holes": 5}, ["'holes'"]),
    ({"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)], "holes": [[(1, 1), (1, 1), (2, 1), (2, 2),
                                                               (1, 2.5)]]},
     ["ring 1", "vertex 3", "not axis-parallel"]),  # the index is the caller's (after a repeat)
    ({"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)],
      "holes": [[(1, 1), (2, 1), (2, 2), (2.5, 2), (2, 2), (1, 2)]]},
     ["ring 1", "turns back", "vertex 3"]),  # a spike in a hole
    ({"vertices": [(0, 0), (9, 0), (9, 9), (0, 9)],
      "holes": [[(1, 1), (3, 1), (3, 3), (2, 3), (2, 0.5), (1, 0.5)]]},
     ["ring 1", "not simple"]),  # a self-crossing hole
    ({"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)], "holes": [[(1, 1), (2, 1), (2, 1)]]},
     ["ring 1", "at least 4 vertices"]),
    ({"vertices": [(0, 0), (3, 0), (3, 3), (1, 3), (1, -1), (0, -1)],
      "holes": [[(1.5, 1), (2, 1), (2, 2), (1.5, 2)]]},
     ["ring 0", "not simple"]),  # a bad outer ring is named too
]


@pytest.mark.parametrize("poly, fragments", HOLE_ERRORS)
def test_holes_validation(poly, fragments):
    for call in (lambda: covers(poly, [(0, 0)], "rect"),
                 lambda: uncovered_witness(poly, [(0, 0)], "axis"),
                 lambda: route_inside(poly, [(0, 0)])):  # fmt: skip
        with pytest.raises(ValueError) as info:
            call()
        for f in fragments:
            assert f in str(info.value), (f, str(info.value))


# A slow oracle for holed polygons: the generator's polygons are unions of closed unit cells
# (tests/support/holed_shapes.py), routes have integer vertices, and the sample grid is the
# half-integers (units of 1/2).  Exact for the same reasons as Oracle above, one level coarser:
# every face of the checker's doubled grid (integer lines, open unit intervals) holds a
# half-integer point; a closed rectangle with half-integer corners that meets the outside of P
# (a union of open unit cells, open unit edges and integer points) meets it in a sample point;
# the clamp of a sample point onto a route segment with integer ends is a sample point.
# Membership is "in a closed cell of P", cross-checked at every sample point with exact
# point-in-polygon against the rings (in the outer ring, not strictly inside a hole).


class HoledOracle(Oracle):
    def __init__(self, cells, polygon):
        xs = [c[0] for c in cells]
        ys = [c[1] for c in cells]
        self.W, self.H = max(xs) + 2, max(ys) + 2
        n, m = 2 * self.W + 1, 2 * self.H + 1
        M = np.zeros((n, m), dtype=bool)
        for i, j in cells:
            M[2 * i : 2 * i + 3, 2 * j : 2 * j + 3] = True
        doubled = {"vertices": [(2 * x, 2 * y) for x, y in polygon["vertices"]],
                   "holes": [[(2 * x, 2 * y) for x, y in h] for h in polygon["holes"]]}
        for a in range(n):
            for b in range(m):
                assert M[a, b] == in_polygon((a, b), doubled), (a, b)
        self.M = M


def random_integer_route(rng, oracle, inside_bias, segments):
    """A random orthogonal route with integer vertices, in units of 1/2."""
    pts = [(a, b) for a in range(0, 2 * oracle.W + 1, 2) for b in range(0, 2 * oracle.H + 1, 2)
           if oracle.inside(a, b)]  # fmt: skip
    route = [rng.choice(pts)]
    for _ in range(segments):
        for _attempt in range(10):
            a, b = route[-1]
            if rng.random() < 0.5:
                q = (2 * rng.randint(0, oracle.W), b)
            else:
                q = (a, 2 * rng.randint(0, oracle.H))
            if q == route[-1]:
                continue
            if rng.random() > inside_bias or oracle.route_inside([route[-1], q]):
                route.append(q)
                break
    return route


def test_holed_random_against_oracle():
    rng = random.Random(20250101)
    stats = {"cover": 0, "nocover": 0, "outside": 0}
    for case in range(72):
        polygon, cells = holed_cells(rng, holes=1 + case % 3)
        oracle = HoledOracle(cells, polygon)
        vis = ("rect", "axis")[case % 2]
        # short routes (rarely inside everything), long walks (often covering under "rect")
        long = case % 3 != 0
        route2 = random_integer_route(rng, oracle, 1.0 if long else 0.6,
                                      rng.randint(8, 30) if long else rng.randint(0, 4))
        route = [(a // 2, b // 2) for a, b in route2]
        inside = oracle.route_inside(route2)
        assert route_inside(polygon, route) == inside, (polygon, route)
        if not inside:
            stats["outside"] += 1
            assert not covers(polygon, route, vis)
            with pytest.raises(ValueError):
                uncovered_witness(polygon, route, vis)
            continue
        bad = oracle.unseen(route2, vis)
        expected = not bad
        assert covers(polygon, route, vis) == expected, (polygon, route, vis, bad[:5])
        w = uncovered_witness(polygon, route, vis)
        if expected:
            stats["cover"] += 1
            assert w is None
        else:
            stats["nocover"] += 1
            assert (2 * w[0], 2 * w[1]) in set(bad), (w, bad[:5])
            assert any(a % 2 == 1 and b % 2 == 1 for a, b in bad)  # an open cell is unseen
        # metamorphic: an increasing map per axis (floats or Fractions, maybe transposed) keeps
        # the answer; holes stay inside and apart
        kind = rng.choice(["float", "fraction"])
        fx, fy = monotone_map(rng, oracle.W, kind), monotone_map(rng, oracle.H, kind)
        tr = rng.random() < 0.5

        def f(p):
            return (fy[p[1]], fx[p[0]]) if tr else (fx[p[0]], fy[p[1]])

        mapped = {"vertices": [f(p) for p in polygon["vertices"]],
                  "holes": [[f(p) for p in h][::-1] for h in polygon["holes"]]}  # fmt: skip
        assert covers(mapped, [f(p) for p in route], vis) == expected
    assert stats["cover"] >= 10 and stats["nocover"] >= 20 and stats["outside"] >= 5, stats
