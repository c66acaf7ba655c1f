"""Tests of the exact brute-force optimum tests/oracles/brute_optimal.py.

Expected optima of the hand examples are worked out in comments (a lower bound from two points
of P that force the route's extent, and a route meeting it).  Every returned route is checked
with the independent coverage checker brute_coverage.covers; the search itself is checked
against a naive enumeration of all vertex sequences on the candidate grid, against the search
restricted to polygon coordinates (route-facts.md fact 2), and for invariance under mirroring
and reversing the vertex order.  The solver is never imported: the polygons come from a small
generator here, from tests/oracles/polyominoes.py and (in the sweep) from orthowatch.generate.
"""

from __future__ import annotations

import logging
import random
import time
from fractions import Fraction as Fr

import pytest

from tests.oracles import brute_optimal as bo
from tests.oracles.brute_coverage import covers, route_inside
from tests.oracles.brute_optimal import optimum, route_bends, route_length
from tests.oracles.polyominoes import random_polyomino, trace, valid_polyomino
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
    ring = bo._ring(poly)
    s = None if start is None else (Fr(start[0]), Fr(start[1]))
    CX = bo._candidates([p[0] for p in ring], None if s is None else s[0])
    CY = bo._candidates([p[1] for p in ring], None if s is None else s[1])
    inst = bo._Instance(ring, vis, CX, CY)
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
        ring = bo._ring(poly)
        if len(bo.candidate_coordinates(ring, start)[0]) * len(
                bo.candidate_coordinates(ring, start)[1]) > 90:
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
            ring = bo._ring(poly)
            CX, CY = bo.candidate_coordinates(ring)
            inst = bo._Instance(ring, vis, CX, CY)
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
