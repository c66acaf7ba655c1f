"""Tests of the exact brute-force optimum tests/oracles/brute_optimal.py.

Expected optima of the hand examples are worked out in comments (a lower bound from two points
of P that force the route's extent, and a route meeting it).  Every returned route is checked
with the independent coverage checker brute_coverage.covers; the search itself is checked
against a naive enumeration of all vertex sequences on the candidate grid, against the search
restricted to polygon coordinates (route-facts.md fact 2), and for invariance under mirroring
and reversing the vertex order.  The solver is never imported: the polygons come from a small
generator here, from tests/oracles/polyominoes.py, from tests/support/holed_shapes.py (polygons
with holes) and (in the sweep) from orthowatch.generate.  For polygons with holes, the optima of
three hand polygons are worked out in comments, the search is compared with the naive
enumeration, and brute_coverage's verdicts on shortened optimal routes are checked for
consistency, their witnesses with an exact point-in-polygon visibility test of their own.
"""

from __future__ import annotations

import logging
import math
import os
import random
import time
from fractions import Fraction as Fr

import pytest

from tests.oracles import brute_optimal as bo
from tests.oracles.brute_coverage import covers, route_inside, uncovered_witness
from tests.oracles.brute_optimal import optimum, route_bends, route_length
from tests.oracles.polyominoes import random_polyomino, trace, valid_polyomino
from tests.oracles.test_brute_coverage import HOLE_ERRORS
from tests.support.holed_shapes import holed_polygon, in_polygon, rings_of, stretched
from tests.support.shapes import COMB, PLUS, RECT, STAIR, Z_POLY

log = logging.getLogger(__name__)

# slabs [0,1]x[0,2], [1,2]x[0,4], [2,3]x[2.5,4]
STEP = [(0, 0), (2, 0), (2, 2.5), (3, 2.5), (3, 4), (1, 4), (1, 2), (0, 2)]


def check(poly, vis, start=None, **kw):
    """optimum() plus the invariants every answer must satisfy."""
    b, length, route = optimum(poly, vis, start=start, **kw)
    assert isinstance(length, Fr)
    assert route_inside(poly, route)
    assert covers(poly, route, vis), (poly, vis, start, route)
    assert route_bends(route) == b == max(len(route) - 2, 0)
    assert route_length(route) == length
    if start is not None:
        assert route[0] == tuple(Fr(c) for c in start)
    return b, length, route


# ------------------------------------------------------------------------------ hand examples


def test_z_axis():
    # Z = bottom bar [0,2]x[0,1], stem [1,2]x[0,3], top bar [1,3]x[2,3].
    # Optimum 0 bends, length 3: a vertical segment {x} x [0,3], x in [1,2], meets every
    # horizontal chord of P (all of them cross the stem).  No single segment is shorter: a
    # vertical one must meet the horizontal chords at every height y in (0,1) (the cells at
    # x < 1 have only those chords or vertical chords {x}x[0,1] that a segment at x in [1,2]
    # never meets) and at every height in (2,3), so it spans [0,3]; a horizontal segment misses
    # the vertical chords of either the bottom-left or the top-right cells.
    b, length, route = check(Z_POLY, "axis")
    assert (b, length) == (0, 3)
    assert route[0][0] == route[1][0] and 1 <= route[0][0] <= 2


def test_z_rect():
    # The issue's {1.5} x [1,2] has length 1, and so does the returned {x} x [1,2].  Lower
    # bound: a point p sees (0,0) only if the rectangle [0,px]x[0,py] is in P, so py <= 1; it
    # sees (3,3) only if [px,3]x[py,3] is in P, so py >= 2; a connected route containing both
    # kinds of point has length >= 1.  It is attained with 0 bends.
    b, length, route = check(Z_POLY, "rect")
    assert (b, length) == (0, 1)
    assert covers(Z_POLY, [(1.5, 1), (1.5, 2)], "rect")  # the route is optimal too


def test_step_rect_half():
    # Lower bound as for Z: seeing (0,0) needs py <= 2, seeing (3,4) needs py >= 2.5, so the
    # length is at least 1/2.  The issue's {1.5} x [2, 2.5] attains it (as does x = 1 or 2);
    # there is nothing shorter.
    b, length, route = check(STEP, "rect")
    assert (b, length) == (0, Fr(1, 2))
    assert covers(STEP, [(1.5, 2), (1.5, 2.5)], "rect")
    assert not covers(STEP, [(1.5, 2), (1.5, 2.4)], "rect")


def test_step_axis():
    # A cell point (x, y) of the left slab (x in (0,1), y in (0,2)) has the chords {x} x [0,2]
    # and [0,2] x {y}; so the route meets all vertical chords with x in (0,1) (x-extent reaching
    # 0) or all horizontal chords with y in (0,2).  Likewise for the right slab (x in (2,3),
    # y in (2.5,4): chords {x} x [2.5,4] and [1,3] x {y}).  No horizontal chord spans [0,3], so a
    # single horizontal segment fails; a vertical one must have y-extent [0,4]: length 4, which
    # {x} x [0,4], x in [1,2], attains.
    b, length, route = check(STEP, "axis")
    assert (b, length) == (0, 4)


def test_plus_rect_point():
    # Any point of the centre square sees all of the plus: the rectangle to a point of an arm
    # lies in the centre square plus that arm.
    b, length, route = check(PLUS, "rect")
    assert (b, length) == (0, 0) and len(route) == 1
    x, y = route[0]
    assert 1 <= x <= 2 and 1 <= y <= 2


def test_plus_axis():
    # Under "axis" a point sees no open cell, so a segment is needed; a horizontal segment must
    # meet the vertical chords of the left and right arms (x in (0,1) and (2,3)): length >= 3,
    # and [0,3] x {y}, y in [1,2], covers.  A vertical one is symmetric.
    b, length, route = check(PLUS, "axis")
    assert (b, length) == (0, 3)


def test_staircase_rect_point():
    # (4, 0) sees (x, y) in slab i (y <= i + 1): the rectangle [x,4] x [0,y] lies in slabs
    # i..3, all of height >= i + 1; and the last slab [4,5] x [0,5] is a rectangle containing
    # (4, 0).
    b, length, route = check(STAIR, "rect")
    assert (b, length) == (0, 0) and len(route) == 1
    assert covers(STAIR, [(4, 0)], "rect")


def test_comb_axis_fixed_uturn():
    # route-facts.md fact 1: from (1,1) the route (1,1) -> (0,1) -> (7,1) covers with one bend
    # (a U-turn).  0 bends: a horizontal segment from (1,1) stays on one side of x = 1 and misses
    # a tooth on the other side (its cells at heights (1,3) see only their own short horizontal
    # chords and the vertical chords {x} x [0,3]); the vertical one {1} x [0,3] misses the teeth
    # at x in [2,3].  Length: each end tooth's cells must be seen along all vertical chords (the
    # route reaches x = 0, resp. x = 7) or along all horizontal chords of heights (1,3) inside
    # the tooth (a climb of 2 and back down of 2); from x = 1 the cheapest is 1 + 7 = 8.
    b, length, route = check(COMB, "axis", start=(1, 1))
    assert (b, length) == (1, 8)
    assert route == [(1, 1), (0, 1), (7, 1)]


def test_comb_other_optima():
    # Float "axis": [0,7] x {y}, y in [0,1], meets every vertical chord: 0 bends, length 7 (the
    # x-extent must be [0,7]).  Float "rect": the teeth at x in [0,1] and [6,7] are seen only
    # from x <= 1 and x >= 6 (the rectangle to (0,3) / (7,3) must avoid the gaps), so >= 5;
    # [1,6] x {0} sees everything.  Fixed "rect" at (1,1): [1,6] x {1} works.
    assert check(COMB, "axis")[:2] == (0, 7)
    assert check(COMB, "rect")[:2] == (0, 5)
    assert check(COMB, "rect", start=(1, 1))[:2] == (0, 5)


def test_rectangle():
    # rect: one point; axis: a segment of full width or full height, whichever is shorter.
    assert check(RECT, "rect")[:2] == (0, 0)
    assert check(RECT, "axis")[:2] == (0, 1)
    # fixed at a corner: the corner itself (rect), the full-height edge (axis).
    assert check(RECT, "rect", start=(3, 1))[:2] == (0, 0)
    assert check(RECT, "axis", start=(3, 1))[:2] == (0, 1)
    # fixed in the middle of the bottom edge under axis: up to the top, 1 unit.
    assert check(RECT, "axis", start=(1.5, 0))[:2] == (0, 1)


def test_u_polygon_fixed_needs_bends():
    # U = [0,3]x[0,3] minus the slot (1,2)x(1,3].  Under "axis" from the top (0,3) of the left
    # arm, a single segment stays in the left arm or on the top edge and misses the right arm's
    # cells (their chords are [2,3] x {y} and {x} x [0,3], x > 2).  With one bend: down to the
    # base (y <= 1, length >= 2) and across to x = 3 (length 3) meets every vertical chord, so
    # it covers; reaching the right arm needs x-extent up to 3 or a climb inside the right arm,
    # both from the base, so 5 is the minimum.
    U = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    b, length, _ = check(U, "axis", start=(0, 3))
    assert (b, length) == (1, 5)


def test_interior_starts():
    """A start inside P (issue 20): the route begins there. Under "rect" a point sees the whole
    rectangle [0, 3] x [0, 1]; under "axis" the route must cross it from wall to wall, best
    vertically: to one wall (1/2), a U-turn, to the other (1)."""
    assert optimum(RECT, "rect", start=(1, 0.5))[:2] == (0, 0)
    bends, length, route = optimum(RECT, "axis", start=(1, 0.5))
    assert route[0] == (1, Fr(1, 2)) and (bends, length) == (1, Fr(3, 2))


def test_errors():
    with pytest.raises(ValueError):
        optimum(RECT, "weak")
    with pytest.raises(ValueError):
        optimum(RECT, "rect", start=(4, 0))  # outside
    with pytest.raises(ValueError):
        optimum(COMB, "axis", start=(1, 1), max_bends=0)


# ---------------------------------------------------------------------------- generators


def slab_polygon(rng: random.Random, m: int):
    """A random x-monotone orthogonal polygon with m slabs (CCW, integer coordinates)."""
    top = rng.randint(2, 6)
    lo = rng.randint(0, top - 1)
    hi = rng.randint(lo + 1, top)
    los, his = [lo], [hi]
    for _ in range(m - 1):
        while True:
            nlo, nhi = lo, hi
            which = rng.randrange(3)
            if which != 1:
                nlo = rng.randint(0, top - 1)
            if which != 0:
                nhi = rng.randint(1, top)
            if (nlo, nhi) != (lo, hi) and nlo < nhi and min(hi, nhi) > max(lo, nlo):
                break
        lo, hi = nlo, nhi
        los.append(lo)
        his.append(hi)
    x = [0]
    for _ in range(m):
        x.append(x[-1] + rng.randint(1, 3))
    pts = [(x[0], los[0])]
    for t in range(1, m):
        if los[t] != los[t - 1]:
            pts += [(x[t], los[t - 1]), (x[t], los[t])]
    pts += [(x[m], los[m - 1]), (x[m], his[m - 1])]
    for t in range(m - 1, 0, -1):
        if his[t] != his[t - 1]:
            pts += [(x[t], his[t]), (x[t], his[t - 1])]
    pts.append((x[0], his[0]))
    return pts


def polyomino(rng: random.Random):
    while True:
        cells = random_polyomino(rng)
        if valid_polyomino(cells):
            return trace(cells)


def boundary_starts(poly, rng: random.Random, k: int = 3):
    """k boundary points: vertices, edge midpoints and an edge point at a quarter."""
    n = len(poly)
    out = []
    for j in range(k):
        i = rng.randrange(n)
        a, b = poly[i], poly[(i + 1) % n]
        t = (Fr(0), Fr(1, 2), Fr(1, 4))[j % 3]
        out.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    return out


# -------------------------------------------------------------------- naive cross-check


def naive_optimum(poly, vis, start=None, max_bends=3):
    """(bends, length) by enumerating every vertex sequence on the candidate grid.

    Uses only the per-piece seen bitsets of brute_optimal (checked against brute_coverage in
    test_piece_bitsets_agree_with_brute_coverage), not its chord/visit search: every route is a
    sequence of candidate points, consecutive ones on a common line with the segment in P, each
    segment's direction different from the previous one (a turn or a U-turn); b bends = b + 1
    segments, or a single point.  Returns None if nothing covers within max_bends."""
    rings = bo._rings(poly)
    s = None if start is None else (Fr(start[0]), Fr(start[1]))
    CX = bo._candidates(bo._xs(rings), None if s is None else s[0])
    CY = bo._candidates(bo._ys(rings), None if s is None else s[1])
    inst = bo._Instance(rings, vis, CX, CY)
    inP, bits, FULL = inst.inP, inst.bits, inst.FULL
    U, V = inP.shape
    pts = [(u, v) for u in range(0, U, 2) for v in range(0, V, 2) if inP[u, v]]
    moves = {}
    for p in pts:
        mv = []
        for du, dv in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            u, v = p
            acc = bits[p]
            while 0 <= u + du < U and 0 <= v + dv < V and inP[u + du, v + dv]:
                u, v = u + du, v + dv
                acc |= bits[(u, v)]
                if u % 2 == 0 and v % 2 == 0:
                    ln = abs(CX[u // 2] - CX[p[0] // 2]) + abs(CY[v // 2] - CY[p[1] // 2])
                    mv.append(((du, dv), (u, v), acc, ln))
        moves[p] = mv
    starts = pts if s is None else [(2 * CX.index(s[0]), 2 * CY.index(s[1]))]
    for b in range(max_bends + 1):
        best = [None]

        def dfs(p, last, left, cov, ln):
            if best[0] is not None and ln >= best[0]:
                return
            if left == 0:
                if cov == FULL:
                    best[0] = ln
                return
            for d, q, seen, sl in moves[p]:
                if d != last:
                    dfs(q, d, left - 1, cov | seen, ln + sl)

        for p in starts:
            if b == 0 and bits[p] == FULL:
                best[0] = Fr(0)
            dfs(p, None, b + 1, bits[p], Fr(0))
        if best[0] is not None:
            return b, best[0]
    return None


def tiny_cases():
    rng = random.Random(20240611)
    cases = []
    for i in range(60):
        poly = slab_polygon(rng, 1 + i % 3) if i % 4 else polyomino(rng)
        cases.append((poly, None))
        if i % 2 == 0:
            cases.append((poly, boundary_starts(poly, rng, 1)[0]))
    return cases


@pytest.mark.parametrize("vis", ["rect", "axis"])
def test_agrees_with_naive_enumeration(vis):
    done = 0
    for poly, start in tiny_cases():
        cx, cy = bo.candidate_coordinates(poly, start)
        if len(cx) * len(cy) > 90:
            continue  # keep the naive enumeration quick
        want = naive_optimum(poly, vis, start, max_bends=3)
        if want is None:
            continue
        got = check(poly, vis, start)
        assert got[:2] == want, (poly, vis, start, got, want)
        done += 1
    assert done >= 40


def test_piece_bitsets_agree_with_brute_coverage():
    # The search decides coverage by ORing per-piece bitsets; compare that decision with the
    # independent checker on random walks along candidate lines and on truncated optima.
    rng = random.Random(7)
    n_cover = n_total = 0
    for i in range(80):
        poly = slab_polygon(rng, 1 + i % 5) if i % 3 else polyomino(rng)
        for vis in ("rect", "axis"):
            CX, CY = bo.candidate_coordinates(poly)
            inst = bo._Instance(bo._rings(poly), vis, CX, CY)
            inP, bits = inst.inP, inst.bits
            U, V = inP.shape
            pts = [(u, v) for u in range(0, U, 2) for v in range(0, V, 2) if inP[u, v]]
            for _ in range(6):
                p = rng.choice(pts)
                route, cov = [p], bits[p]
                for _ in range(rng.randint(0, 4)):
                    du, dv = rng.choice(((2, 0), (-2, 0), (0, 2), (0, -2)))
                    steps = rng.randint(1, 6)
                    u, v = route[-1]
                    for _ in range(steps):
                        if not (0 <= u + du < U and 0 <= v + dv < V and inP[u + du, v + dv]):
                            break
                        cov |= bits[(u + du // 2, v + dv // 2)] | bits[(u + du, v + dv)]
                        u, v = u + du, v + dv
                    route.append((u, v))
                r = [(CX[u // 2], CY[v // 2]) for u, v in route]
                want = covers(poly, r, vis)
                assert (cov == inst.FULL) == want, (poly, vis, r)
                n_cover += want
                n_total += 1
            b, length, route = optimum(poly, vis)
            if len(route) >= 2:
                # Halving the last segment keeps the bends and shortens the route, so by
                # optimality the result must not cover.
                (ax, ay), (zx, zy) = route[-2], route[-1]
                cut = route[:-1] + [((ax + zx) / 2, (ay + zy) / 2)]
                assert not covers(poly, cut, vis), (poly, vis, route)
    assert 0 < n_cover < n_total


def test_polygon_coordinates_suffice():
    # route-facts.md fact 2 / the module docstring: dropping the midpoints changes nothing.
    rng = random.Random(3)
    for i in range(120):
        poly = slab_polygon(rng, 1 + i % 6) if i % 3 else polyomino(rng)
        for vis in ("rect", "axis"):
            starts = [None] + ([boundary_starts(poly, rng, 1)[0]] if i % 2 else [])
            for st in starts:
                full = optimum(poly, vis, start=st)
                poly_only = optimum(poly, vis, start=st, midpoints=False)
                assert full[:2] == poly_only[:2], (poly, vis, st, full, poly_only)


# --------------------------------------------------------------------------- invariance


def mirrored(poly):
    return [(-x, y) for x, y in poly]


@pytest.mark.parametrize("vis", ["rect", "axis"])
def test_invariant_under_mirror_and_reversal(vis):
    rng = random.Random(11 if vis == "rect" else 12)
    for i in range(300):
        poly = slab_polygon(rng, 1 + i % 3)
        st = boundary_starts(poly, rng, 3)[i % 3] if i % 3 else None
        base = check(poly, vis, st)[:2]
        mst = None if st is None else (-st[0], st[1])
        assert check(mirrored(poly), vis, mst)[:2] == base, (poly, st)
        assert check(poly[::-1], vis, st)[:2] == base, (poly, st)
        # swapping x and y (a reflection in the diagonal) maps both models to themselves
        tst = None if st is None else (st[1], st[0])
        assert optimum([(y, x) for x, y in poly], vis, start=tst)[:2] == base


# ------------------------------------------------------------------------- sample + timing


def test_sample_routes_cover_and_timing():
    """Up to 8-slab polygons, both models, float and fixed starts: every route covers (checked
    inside check()); the time per call is logged, not asserted."""
    rng = random.Random(99)
    times = {"float": [], "fixed": []}
    for i in range(64):
        poly = slab_polygon(rng, 1 + i % 8)
        for vis in ("rect", "axis"):
            bo._CACHE.clear()
            t = time.perf_counter()
            b, length, route = optimum(poly, vis)
            times["float"].append(time.perf_counter() - t)
            covers(poly, route, vis) or pytest.fail(f"{poly} {vis}")
            for st in boundary_starts(poly, rng, 3):
                t = time.perf_counter()
                fb, flen, froute = check(poly, vis, st)
                times["fixed"].append(time.perf_counter() - t)
                # a fixed start can only make things worse
                assert (fb, flen) >= (b, length)
    for k, ts in times.items():
        log.info("brute_optimal %s: %d calls, mean %.1f ms, max %.1f ms", k, len(ts),
                 1000 * sum(ts) / len(ts), 1000 * max(ts))


@pytest.mark.slow
def test_sweep_generated_polygons():
    """orthowatch.generate polygons (1..8 slabs; 2000 in the full run), both models, float and
    four fixed starts (vertices, an edge midpoint, a quarter point): every optimum covers, a
    fixed start never beats the float optimum, and dropping the midpoints changes nothing."""
    from tests.support.sweep import boundary_starts as sweep_starts
    from tests.support.sweep import seeds, small_polygon

    for seed in seeds(sample=60, full=2000):
        P = small_polygon(10_000 + seed)
        poly = P.tolist()
        for vis in ("rect", "axis"):
            fb, flen, _ = check(poly, vis)
            assert optimum(poly, vis, midpoints=False)[:2] == (fb, flen)
            for st in sweep_starts(P, seed):
                b, length, _ = check(poly, vis, st)
                assert (b, length) >= (fb, flen)
                assert optimum(poly, vis, start=st, midpoints=False)[:2] == (b, length), (
                    poly, vis, st)


# ============================================================================ polygons with holes
#
# Notation for the hand examples: a *pillar* is a hole [a1, a2] x [b1, b2].  Rect lemma: if q
# lies beside a pillar -- say a1 < q_x < a2 and q_y >= b2 (above it) -- then q sees p under
# "rect" only if p_y >= b2: otherwise the rectangle with diagonal pq contains (q_x, y) for every
# y between max(p_y, b1) and b2, points of the pillar's interior.  Likewise below (p_y <= b1),
# left (p_x <= a1) and right (p_x >= a2).  A route is connected, so its horizontal length is at
# least its x-extent and its vertical length at least its y-extent.
# Axis chords: under "axis" the open region A x B (A, B open intervals) is seen iff the route
# meets every vertical chord through it or every horizontal one -- for all (x, y) in A x B the
# route meets chord_v(x) or chord_h(y), i.e. {x : chord_v(x) met} contains A or
# {y : chord_h(y) met} contains B.

PILLAR = {"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)], "holes": [[(1, 1), (1, 2), (2, 2), (2, 1)]]}
TWO_PILLARS = {"vertices": [(0, 0), (5, 0), (5, 3), (0, 3)],
               "holes": [[(1, 1), (2, 1), (2, 2), (1, 2)], [(3, 1), (4, 1), (4, 2), (3, 2)]]}
L_PILLAR = {"vertices": [(0, 0), (5, 0), (5, 3), (3, 3), (3, 5), (0, 5)],
            "holes": [[(1, 1), (2, 1), (2, 2), (1, 2)]]}


def test_pillar_rect():
    # P = bottom [0,3]x[0,1] + top [0,3]x[2,3] + left [0,1]x[0,3] + right [2,3]x[0,3]; a point
    # of a strip sees the strip.  By the rect lemma at (3/2, 1/2), (3/2, 5/2), (1/2, 3/2),
    # (5/2, 3/2) the route needs points with y <= 1, y >= 2, x <= 1 and x >= 2: no single
    # segment has them all (0 bends is impossible), and the length is >= 1 + 1.
    # (2,1) -> (1,1) -> (1,2) (or any turn at a pillar corner) has 1 bend, length 2 and passes
    # through (1,1) (bottom, left strip) and a point of the top and of the right strip.
    b, length, route = check(PILLAR, "rect")
    assert (b, length) == (1, 2)
    # From the corner (0,0): extents from 0 to >= 2 in x and y, so length >= 4 (and still a
    # bend); (0,0) -> (2,0) -> (2,2) meets it ((0,0): bottom, left; (2,2): top, right).
    assert check(PILLAR, "rect", start=(0, 0))[:2] == (1, 4)
    # From (3/2, 1) on the pillar's bottom wall: it must reach x <= 1 and x >= 2 on both
    # sides of x = 3/2 (horizontal length >= 1/2 + 1) and y >= 2 (vertical >= 1): >= 5/2.  One
    # bend is not enough: a horizontal first segment stays on one side of 3/2 and the vertical
    # one after it has one x; a vertical first segment ends at y <= 1 (the pillar is above) and
    # the horizontal after it stays there; a U-turn keeps one line.  (3/2,1) -> (1,1) -> (1,2)
    # -> (2,2): 2 bends, length 5/2.
    b, length, route = check(PILLAR, "rect", start=(1.5, 1))
    assert (b, length) == (2, Fr(5, 2))


def test_pillar_axis():
    # Chords: y in [0,1] or [2,3]: [0,3] x {y}; y in (1,2): [0,1] x {y} and [2,3] x {y}; the
    # same for x.  Regions and what they need (axis chords note above):
    #   corner squares, e.g. (0,1)^2:   x-proj of the route contains (0,1) or y-proj does;
    #   left middle (0,1) x (1,2):      x-proj contains (0,1), or the route meets [0,1] x {y}
    #                                   for every y in (1,2) ("a pass" through the left column);
    #   bottom middle (1,2) x (0,1):    y-proj contains (0,1), or the route meets {x} x [0,1]
    #                                   for every x in (1,2) (a pass under the pillar);
    #   and symmetrically right / top.
    # Lower bound 5 for every route (x-extent [a,b], y-extent [c,d]):
    #  - a <= 0 and b >= 3: the route crosses the columns x in (1,2) below or above the pillar.
    #    Only below: the top middle needs d >= 3, and c <= 1: length >= 3 + 2.  Both below
    #    and above: (1,2) is crossed twice, horizontal length >= 4, vertical >= 1.  Only
    #    above: symmetric.
    #  - a > 0 (b < 3 is symmetric): the left middle needs a pass through the left column, and
    #    the two left corner squares need y-proj containing (0,1) and (2,3): c <= 0, d >= 3.
    #    If b >= 3, the x-extent is >= 3 - 1: >= 3 + 2.  If b < 3, the right middle needs a
    #    second pass through (1,2) in the right column: vertical length >= 3 + 1, horizontal
    #    >= 2 - 1.
    # No single segment covers: a horizontal one at y in [0,1] misses the top middle (its
    # y-proj is one value, its x-proj over (1,2) is below the pillar); the others alike.
    # (0,0) -> (0,2) -> (3,2) reaches 5 with 1 bend, from the corner (0,0) too.
    assert check(PILLAR, "axis")[:2] == (1, 5)
    b, length, route = check(PILLAR, "axis", start=(0, 0))
    assert (b, length) == (1, 5)
    assert covers(PILLAR, [(0, 0), (0, 2), (3, 2)], "axis")


def test_two_pillars_rect():
    # Columns C0 = [0,1], C1 = [2,3], C2 = [4,5] (x) over [0,3], bands [0,1], [2,3] (y).  The rect
    # lemma at the points beside the pillars: x <= 1 (left of pillar 1), 2 <= x <= 3 (right of
    # 1 and left of 2), x >= 4, y <= 1, y >= 2.  Length >= (4 - 1) + (2 - 1) = 4, and one
    # segment cannot reach both y <= 1 and y >= 2 and x <= 1 and x >= 4.  (4,1) -> (1,1) ->
    # (1,2): 1 bend, length 4; its points (1,1), (5/2,1), (4,1), (1,2) lie in C0 and the bottom
    # band, in C1, in C2, in the top band, and each of these rectangles is seen from its point.
    assert check(TWO_PILLARS, "rect")[:2] == (1, 4)
    # From (0,0): x-extent >= 4, y-extent >= 2: >= 6; (0,0) -> (4,0) -> (4,2) attains it.
    assert check(TWO_PILLARS, "rect", start=(0, 0))[:2] == (1, 6)
    # From (3/2, 1) under pillar 1: x <= 1 and x >= 4 on both sides of 3/2 (horizontal >= 1/2 +
    # 3, going left first), y >= 2 (vertical >= 1): >= 9/2, and one bend is not enough (as for
    # the single pillar).  (3/2,1) -> (1,1) -> (4,1) -> (4,2): a U-turn and a turn, 9/2.
    b, length, route = check(TWO_PILLARS, "rect", start=(1.5, 1))
    assert (b, length) == (2, Fr(9, 2))


def test_two_pillars_axis():
    # Chords: horizontal [0,5] at y in [0,1] or [2,3], and [0,1], [2,3], [4,5] at y in (1,2);
    # vertical [0,3] at x in C0, C1, C2, and [0,1], [2,3] at x in (1,2) or (3,4).  Middles
    # (0,1)x(1,2), (2,3)x(1,2), (4,5)x(1,2) need the x-proj to contain their x-interval or a
    # pass through their column; the parts under/over a pillar, e.g. (1,2)x(0,1), need the
    # y-proj to contain (0,1) or a pass under the pillar; corner squares need x- or y-proj.
    # Lower bound 7:
    #  - y-extent [0,3]: at heights in (1,2) the route is in one column per connected piece, so
    #    some column has a pass; vertical length >= 3.  The two other middles each need the
    #    x-extent to reach them or a pass of their own (vertical length +1).  Pass in C0 (C2
    #    alike): x-proj containing (2,3) and b >= 5 gives 4 + 3; (2,3) and a pass in C2 gives
    #    3 + 4; a pass in C1 and b >= 5 gives 4 + 4; passes in C1 and C2 give 3 + 5.  Pass in
    #    C1 only: a <= 0 and b >= 5 (5 + 3), or an extra pass on one side (4 + 4) or both (3 + 5).
    #  - y-extent missing (2,3) (d < 3; c > 0 is symmetric): the top parts over both pillars need
    #    passes over them (y >= 2 reached), the corners (0,1)x(d,3) and (4,5)x(d,3) need a <= 0
    #    and b >= 5: horizontal >= 5.  If c <= 0 the vertical is >= 2 (7); otherwise the parts
    #    under the pillars need passes under them too: horizontal >= 5 + 1 + 1 and vertical >= 1.
    # One segment never covers (a horizontal one misses the parts under or over the pillars).
    # (5,0) -> (1,0) -> (1,3): x-proj [1,5], y-proj [0,3], a pass through C0 at x = 1: 1 bend, 7.
    assert check(TWO_PILLARS, "axis")[:2] == (1, 7)
    # From (0,0): (0,0) -> (4,0) -> (4,3) also has 7 (x-proj [0,4], a pass through C2).
    assert check(TWO_PILLARS, "axis", start=(0, 0))[:2] == (1, 7)
    assert covers(TWO_PILLARS, [(0, 0), (4, 0), (4, 3)], "axis")


def test_l_shaped_outer_ring_with_pillar_rect():
    # P = L minus the pillar [1,2]^2 = bottom [0,5]x[0,1] + left [0,1]x[0,5] + top [0,3]x[2,5] +
    # right [2,5]x[0,3] (convex pieces).  The rect lemma at the four sides of the pillar: points
    # with x <= 1, x >= 2, y <= 1, y >= 2, so length >= 2 and a bend; (2,1) -> (1,1) -> (1,2)
    # passes (2,1) (right), (1,1) (bottom, left), (1,2) (top).  From (0,0): extents >= 2 in x
    # and y: 4, by (0,0) -> (2,0) -> (2,2).
    assert check(L_PILLAR, "rect")[:2] == (1, 2)
    assert check(L_PILLAR, "rect", start=(0, 0))[:2] == (1, 4)


def test_l_shaped_outer_ring_with_pillar_axis():
    # x-breaks 0,1,2,3,5 (and y alike; P is symmetric in the diagonal).  Vertical chords: [0,5]
    # at x in [0,1] or [2,3]; [0,1] and [2,5] at x in (1,2); [0,3] at x in (3,5].  Conditions
    # of four regions (axis chords note): (3,5)x(2,3): b >= 5 or y-proj ⊇ (2,3);
    # (2,3)x(3,5): d >= 5 or x-proj ⊇ (2,3); (0,1)x(3,5): a <= 0 or d >= 5; (3,5)x(0,1): b >= 5
    # or c <= 0.  Lower bound 6:
    #  - b >= 5 and d >= 5: x = 5 only at y <= 3 and y = 5 only at x <= 3; (0,1)x(1,2) needs
    #    a <= 0 (horizontal 5, vertical >= 5 - 3) or a pass in the left column (4 + 4).
    #  - b >= 5, d < 5: a <= 0, so horizontal >= 5; (1,2)x(3,5) needs a pass over the pillar
    #    (y >= 2), and (1,2)x(0,1) needs c <= 0 (vertical >= 2) or a pass under it (horizontal
    #    >= 6, vertical >= 1).  d >= 5, b < 5: the same in the diagonal.
    #  - b < 5, d < 5: y-proj ⊇ (2,3), x-proj ⊇ (2,3), a <= 0, c <= 0: extents >= 3 + 3.
    # One segment cannot: a horizontal one needs b >= 5 (it has no y-extent), then a <= 0,
    # then a pass over the pillar (y in [2,3]) and one under it (y in [0,1]).
    # (0,3) -> (3,3) -> (3,0): 1 bend, 6; it meets every condition (check() verifies it covers).
    assert check(L_PILLAR, "axis")[:2] == (1, 6)
    # From (0,0), a = c = 0.  The last case needs more: the route needs a pass over the pillar
    # ((1,2)x(3,5) with d < 5) and a vertical pass at x >= 2 through heights (1,2) ((3,5)x(1,2)
    # with b < 5).  Going from (0,0) to the latter it crosses x in (1,2) below the pillar (then
    # the pass over it crosses (1,2) again: horizontal >= 3 + 1) or above it (then it climbed
    # through (1,2) at x <= 1 and comes down again at x >= 2: vertical >= 3 + 1): >= 7.  The
    # other cases give >= 7 as above.  (0,0) -> (2,0) -> (2,5): 1 bend, 7.
    assert check(L_PILLAR, "axis", start=(0, 0))[:2] == (1, 7)
    assert covers(L_PILLAR, [(0, 0), (2, 0), (2, 5)], "axis")


def test_holed_starts_and_errors():
    # A start on a hole's boundary is a start in P; one inside a hole (or outside the outer
    # ring) is not.
    assert optimum(PILLAR, "rect", start=(1, 1.5))[2][0] == (1, Fr(3, 2))
    for st in [(1.5, 1.5), (1.2, 1.9), (4, 0), (-1, 1)]:
        for vis in ("rect", "axis"):
            with pytest.raises(ValueError, match="not in the polygon"):
                optimum(PILLAR, vis, start=st)
    with pytest.raises(ValueError):
        optimum(PILLAR, "axis", max_bends=0)  # 1 bend is needed


@pytest.mark.parametrize("poly, fragments", HOLE_ERRORS)
def test_holes_validation(poly, fragments):
    # brute_optimal reads polygons with brute_coverage's parser: the same errors.
    for call in (lambda: optimum(poly, "rect"), lambda: bo.candidate_coordinates(poly)):
        with pytest.raises(ValueError) as info:
            call()
        for f in fragments:
            assert f in str(info.value), (f, str(info.value))


def test_holed_agrees_with_naive_enumeration():
    # The visit/chord search against the enumeration of every vertex sequence on the candidate
    # grid: the three hand polygons with float, corner, hole-wall and interior starts, and small
    # generated polygons with one hole (candidate grids of at most 150 points, up to 2 bends).
    done = 0
    for poly in (PILLAR, TWO_PILLARS, L_PILLAR):
        for vis in ("rect", "axis"):
            for st in (None, (0, 0), (1.5, 1), (0.5, 0.5)):
                want = naive_optimum(poly, vis, st, max_bends=3)
                assert want is not None
                assert check(poly, vis, st)[:2] == want, (poly, vis, st)
                done += 1
    rng = random.Random(4242)
    while done < 24 + 10:
        poly = holed_polygon(rng, holes=1)
        cx, cy = bo.candidate_coordinates(poly)
        if len(cx) * len(cy) > 150:
            continue
        vis = ("rect", "axis")[done % 2]
        want = naive_optimum(poly, vis, None, max_bends=2)
        got = check(poly, vis)
        if want is None:
            assert got[0] > 2, (poly, vis, got)
        else:
            assert got[:2] == want, (poly, vis, got, want)
        done += 1


# ----------------------------------------------------------- brute_coverage vs brute_optimal


def _reps(lo, hi):
    """Values of [lo, hi] meeting every face of the integer grid that [lo, hi] meets: its ends,
    the integers in it and a midpoint between each two consecutive of those."""
    pts = sorted({Fr(lo), Fr(hi)} | set(range(math.ceil(lo), math.floor(hi) + 1)))
    return pts + [(a + b) / 2 for a, b in zip(pts, pts[1:])]


def box_in_P(poly, x0, x1, y0, y1) -> bool:
    """Closed box inside P, for a polygon with integer vertices (a union of closed unit cells,
    so membership is constant on the faces of the integer grid)."""
    return all(in_polygon((x, y), poly) for x in _reps(x0, x1) for y in _reps(y0, y1))


def sees_independently(poly, q, route, vis) -> bool:
    """Does some point of the route see q?  Per segment s (or single point), the clamp p of q
    onto s: under "rect" rect(q, p) lies in every rect(q, p'), p' in s; under "axis" the points
    of s on q's two lines, if any, are beyond p on them (so the segment qp is the one to test).
    Membership by exact point-in-polygon: shares nothing with either brute force."""
    pts = [tuple(map(Fr, p)) for p in route]
    segs = list(zip(pts, pts[1:])) or [(pts[0], pts[0])]
    for a, b in segs:
        px = min(max(q[0], min(a[0], b[0])), max(a[0], b[0]))
        py = min(max(q[1], min(a[1], b[1])), max(a[1], b[1]))
        if vis == "axis" and px != q[0] and py != q[1]:
            continue
        if box_in_P(poly, min(px, q[0]), max(px, q[0]), min(py, q[1]), max(py, q[1])):
            return True
    return False


def holed_starts(poly, rng, k=2):
    """k starts: a point on a random ring (a vertex, an edge midpoint or a quarter point)."""
    rings = rings_of(poly)
    out = []
    for j in range(k):
        ring = rng.choice(rings)
        i = rng.randrange(len(ring))
        a, b = ring[i], ring[(i + 1) % len(ring)]
        t = (Fr(0), Fr(1, 2), Fr(1, 4))[j % 3]
        out.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    return out


def check_reductions(poly, vis, start, route, rng):
    """Removing the last point, or a random one, of an optimal route: brute_coverage's verdict
    must be consistent (covers == no witness; a witness lies in P and is unseen, checked
    independently) and, where optimality applies, negative."""
    n = len(route)
    if n < 2:
        return 0
    cuts = {n - 1, rng.randrange(n)}
    for i in sorted(cuts):
        cut = route[:i] + route[i + 1 :]
        diagonal = any(p[0] != r[0] and p[1] != r[1] for p, r in zip(cut, cut[1:]))
        if diagonal:  # removing a turn point joins its neighbours diagonally
            assert not route_inside(poly, cut) and not covers(poly, cut, vis)
            with pytest.raises(ValueError):
                uncovered_witness(poly, cut, vis)
            continue
        # An end point or the middle of a U-turn: the rest is still a route in P, with fewer
        # bends (or, from two points to one, length 0).  It keeps the start unless i == 0.
        assert route_inside(poly, cut), (poly, route, i)
        w = uncovered_witness(poly, cut, vis)
        assert covers(poly, cut, vis) == (w is None)
        if start is None or i > 0:
            assert w is not None, (poly, vis, start, route, i)  # else the optimum was not one
        if w is not None:
            assert in_polygon(w, poly) and not sees_independently(poly, w, cut, vis), (poly, cut, w)
    return len(cuts)


def test_holed_coverage_and_optimum_agree():
    """Sampled form of the sweep below: generated polygons with 1 to 3 holes, both models,
    float and two starts on rings."""
    rng = random.Random(777)
    cuts = 0
    for i in range(10):
        poly = holed_polygon(rng, holes=1 + i % 3)
        for vis in ("rect", "axis"):
            fb, flen, froute = check(poly, vis)
            cuts += check_reductions(poly, vis, None, froute, rng)
            for st in holed_starts(poly, rng, 2):
                b, length, route = check(poly, vis, st)
                assert (b, length) >= (fb, flen)  # a start can only make it worse
                cuts += check_reductions(poly, vis, st, route, rng)
    assert cuts >= 60


def transposed(poly):
    return {"vertices": [(y, x) for x, y in poly["vertices"]],
            "holes": [[(y, x) for x, y in h] for h in poly["holes"]]}


def test_holed_invariances_and_stretching():
    # Reflection in the diagonal maps both models to themselves; reversing ring orientations
    # and the hole order changes nothing; dropping the midpoints changes nothing (candidate
    # set argument); stretched() keeps the order type, hence the bends (the length changes).
    rng = random.Random(99)
    for i in range(8):
        poly = holed_polygon(rng, holes=1 + i % 3)
        flipped = {"vertices": poly["vertices"][::-1],
                   "holes": [h[::-1] for h in poly["holes"]][::-1]}
        st = holed_starts(poly, rng, 1)[0]
        for vis in ("rect", "axis"):
            base = check(poly, vis)[:2]
            assert optimum(transposed(poly), vis)[:2] == base
            assert optimum(flipped, vis)[:2] == base
            assert optimum(poly, vis, midpoints=False)[:2] == base
            fixed = check(poly, vis, st)[:2]
            assert optimum(poly, vis, start=st, midpoints=False)[:2] == fixed
            s = stretched(poly, random.Random(i))
            assert all(isinstance(c, float) for p in s["vertices"] for c in p)
            assert check(s, vis)[0] == base[0]
    # stretched keeps a hole-free vertex list a vertex list
    flat = stretched(STEP[:2] + [(2, 4), (0, 4)], random.Random(1))
    assert isinstance(flat, list) and check(flat, "rect")[:2] == (0, 0)


@pytest.mark.slow
def test_sweep_holed_polygons():
    """Generated polygons with 1 to 3 holes (12 sampled, 600 in the full run), both models,
    float and three starts on rings: every optimum covers, a start never beats the float
    optimum, the midpoints change nothing, and the reductions of every optimal route are judged
    consistently."""
    full = os.environ.get("ORTHOWATCH_SWEEP", "sample") == "full"
    rng = random.Random(31337)
    times = []
    for i in range(600 if full else 12):
        poly = holed_polygon(rng)
        for vis in ("rect", "axis"):
            t = time.perf_counter()
            fb, flen, froute = check(poly, vis)
            times.append(time.perf_counter() - t)
            assert optimum(poly, vis, midpoints=False)[:2] == (fb, flen)
            check_reductions(poly, vis, None, froute, rng)
            for st in holed_starts(poly, rng, 3):
                b, length, route = check(poly, vis, st)
                assert (b, length) >= (fb, flen)
                check_reductions(poly, vis, st, route, rng)
    log.info("brute_optimal on holed polygons: %d float calls, mean %.1f ms, max %.1f ms",
             len(times), 1000 * sum(times) / len(times), 1000 * max(times))
