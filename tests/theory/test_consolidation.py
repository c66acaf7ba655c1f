"""Lemma 12 of docs/theory/ ("axis", float variant): consolidating a route's watching at two
vertical lines.

Let R cover P under "axis" with x-extent [a, b], and let [s, m] be the x-range of its vertical
segments. Write L for the interval of the column just left of a and R' for that of the column
just right of b (none at the polygon's ends). Lemma 12 says:

(i) L lies in K(a, s) and R' in K(m, b): every left height is still watchable at x = s and
    every right height at x = m;
(ii) for any s' <= s, m' >= m in [a, b] and any height g in K(s', m'), the route
     run(a -> s') . A . run(g: s' -> m') . B . run(m' -> b)
     covers P, where A is a vertical path at x = s' through L ending at g and B one at x = m'
     from g through R'. It has at most 7 segments, A and B at most 2 each, and its length is
     (b - a) plus their vertical length.

Checked on random covering routes (U-turns included) for every such g on the polygon's
coordinate grid, by the brute-force checker and the end constraints. Swapping the two paths
(L watched at m' together with R') breaks coverage on many samples, so the check can fail.
"""

from __future__ import annotations

import logging
import random
from fractions import Fraction as Fr

import orthowatch  # only the polygon generator

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import route_length
from tests.support.columns import column_polygon
from tests.support.sweep import FULL
from tests.theory.end_constraints import (
    _column_at, _corridor, _in_k, as_fraction_ring, columns, covers_by_end_constraints, inside)
from tests.theory.normal_form import simplify
from tests.theory.random_routes import random_route

N_POLYGONS = 600 if FULL else 120
ROUTES_PER_POLYGON = 40
log = logging.getLogger(__name__)


def _end_intervals(cols, a, b):
    """(L, R'): the intervals of the columns that hold P just left of a and just right of b
    (a and b may lie inside a column), or None at the polygon's ends."""
    left = next(((l, u) for x0, x1, l, u in cols if x0 < a <= x1), None)
    right = next(((l, u) for x0, x1, l, u in cols if x0 <= b < x1), None)
    return left, right


def _clamp(v, interval):
    return v if interval is None else min(max(v, interval[0]), interval[1])


def _path_through(interval, g, corridor):
    """Heights of a vertical path that passes all of ``interval`` and ends at g, read from its
    free end: at most two segments. Without an interval, one segment from the height of
    ``corridor`` nearest to g (the run to the polygon's end is made there)."""
    if interval is None:
        return [_clamp(g, corridor), g]
    lo, hi = interval
    if g >= hi:
        return [lo, g]
    if g <= lo:
        return [hi, g]
    return [hi, lo, g]


def consolidated(cols, a, b, s, m, g, late=False):
    """Lemma 12's route, as points, with the segment counts of its two vertical paths. With
    ``late`` (the control), L is passed at x = m together with R', and the path at x = s only
    joins the first run to g."""
    left, right = _end_intervals(cols, a, b)
    if late:
        right = _hull([left, right])
        left = None
    A = _path_through(left, g, _corridor(cols, a, s))  # from its free end to g
    B = _path_through(right, g, _corridor(cols, m, b))[::-1]  # from g to its free end
    pts = [(a, A[0])] if s > a else []
    pts += [(s, y) for y in A]
    pts += [(m, y) for y in B]
    if m < b:
        pts.append((b, B[-1]))
    return simplify(pts), len(A) - 1, len(B) - 1


def _grid_heights(cols):
    vals = sorted({v for c in cols for v in c[2:]})
    return vals + [(p + q) / 2 for p, q in zip(vals, vals[1:])]


def _vertical_range(route):
    xs = [p[0] for p, q in zip(route, route[1:]) if p[0] == q[0] and p[1] != q[1]]
    return (min(xs), max(xs)) if xs else None


def _segments(route):
    return len(route) - 1


def _vertical_length(route):
    return sum(abs(q[1] - p[1]) for p, q in zip(route, route[1:]) if p[0] == q[0])


def _polygon(i):
    if i % 2:
        return column_polygon(6100 + i, 8)
    return orthowatch.generate(slabs=1 + i % 8, seed=6200 + i).tolist()


def _covering_routes(seed, fewest_segments):
    """(P, ring, cols, R, span) for random covering "axis" routes with a vertical segment; span
    is the x-range of R's vertical segments."""
    rng = random.Random(seed)
    for i in range(N_POLYGONS):
        P = _polygon(i)
        ring = as_fraction_ring(P)
        cols = columns(ring)
        for _ in range(ROUTES_PER_POLYGON):
            R = random_route(rng, ring, cols, rng.randint(fewest_segments, 10))
            R = simplify([(Fr(x), Fr(y)) for x, y in R])
            span = _vertical_range(R)
            if span is not None and covers_by_end_constraints(ring, R, "axis"):
                yield P, ring, cols, R, span


def test_lemma_12_consolidated_routes_cover():
    tally = {"routes": 0, "built": 0, "brute checked": 0, "two-sided paths": 0,
             "control": 0, "control broke": 0, "no run": 0, "no run broke": 0}
    for P, ring, cols, R, span in _covering_routes(12, 1):
        heights = _grid_heights(cols)
        tally["routes"] += 1
        a, b = min(p[0] for p in R), max(p[0] for p in R)
        s, m = span
        left, right = _end_intervals(cols, a, b)
        # (i): every left height is watchable at s, every right one at m
        assert left is None or _in_k(cols, a, s, left), (P, R)
        assert right is None or _in_k(cols, m, b, right), (P, R)
        for s2 in sorted({a, s}):
            for m2 in sorted({m, b}):
                if s2 < m2:
                    k = _corridor(cols, s2, m2)
                    gs = [y for y in heights if k[0] <= y <= k[1]]
                else:
                    section = _column_at(cols, s2)
                    gs = [y for y in heights if section[0] <= y <= section[1]]
                for g in gs:
                    C, na, nb = consolidated(cols, a, b, s2, m2, g)
                    tally["built"] += 1
                    assert inside(cols, C), (P, R, C)
                    assert (min(p[0] for p in C), max(p[0] for p in C)) == (a, b), (P, R, C)
                    assert na <= 2 and nb <= 2, (P, R, C)
                    tally["two-sided paths"] += na == 2 or nb == 2
                    assert _segments(C) <= (s2 > a) + na + (s2 < m2) + nb + (m2 < b) <= 7
                    assert route_length(C) == (b - a) + _vertical_length(C), (P, R, C)
                    assert covers_by_end_constraints(ring, C, "axis"), (P, R, C)
                    if tally["built"] % 7 == 0:  # the independent checker on a sample
                        assert covers(P, C, "axis"), (P, R, C)
                        tally["brute checked"] += 1
                    if left is not None and s2 < m2 and tally["control"] < 3000:
                        D, _, _ = consolidated(cols, a, b, s2, m2, g, late=True)
                        if inside(cols, D):
                            tally["control"] += 1
                            tally["control broke"] += not covers_by_end_constraints(
                                ring, D, "axis")
                    if s2 > a and tally["no run"] < 3000:  # the second control
                        tally["no run"] += 1
                        tally["no run broke"] += not covers_by_end_constraints(
                            ring, C[1:], "axis")
    log.info("Lemma 12 on random covering routes: %s", tally)
    assert tally["routes"] >= (6000 if FULL else 1200), tally
    assert tally["built"] >= 4 * tally["routes"], tally
    assert tally["brute checked"] >= tally["built"] // 8, tally
    assert tally["two-sided paths"] >= tally["built"] // 20, tally
    assert tally["control broke"] >= tally["control"] // 20, tally
    assert tally["no run broke"] >= tally["no run"] // 4, tally


def _watched(cols, a, b, x, y0, y1):
    """(left, right): the hulls of the left and the right heights that a vertical segment at x
    over [y0, y1] watches (Lemma 2), or None. A left height y watches from x iff y is in the
    interval L of the column just left of a and in K(x0, x), x0 that column's left end."""
    out = []
    for col, lo_x, hi_x in ((next((c for c in cols if c[0] < a <= c[1]), None), None, x),
                            (next((c for c in cols if c[0] <= b < c[1]), None), x, None)):
        if col is None:
            out.append(None)
            continue
        k = _corridor(cols, col[0] if lo_x is None else lo_x, col[1] if hi_x is None else hi_x)
        lo, hi = max(y0, col[2], k[0]), min(y1, col[3], k[1])
        out.append((lo, hi) if lo <= hi else None)
    return out


def _hull(intervals):
    intervals = [iv for iv in intervals if iv is not None]
    if not intervals:
        return None
    return min(iv[0] for iv in intervals), max(iv[1] for iv in intervals)


def _top_route(cols, a, b, s, run, top, right_hull):
    """run(run: a -> s), V(s: run -> top), run(top: s -> b), then a vertical path at b from top
    through right_hull (the hook's competitor in the proof of Theorem 6)."""
    pts = [(a, run), (s, run), (s, top), (b, top)]
    if right_hull is not None:
        pts += [(b, y) for y in _path_through(right_hull, top, None)[::-1][1:]]
    return simplify(pts)


def test_domination_competitor_of_the_hook_covers():
    """Theorem 6's hook competitor, on every covering route that meets its premises: the
    vertical work at the route's leftmost vertical line s has hull [q0, q1] with q0 in K(a, s),
    q1 in K(s, b) (or the same with q0 and q1 swapped), and [q0, q1] holds every left height
    that the verticals right of s watch. Then run(q0: a -> s), V(s: q0 -> q1), run(q1: s -> b)
    and a vertical path at b through the right heights those verticals watch covers."""
    tally = {"routes": 0, "premises": 0, "at most 4 segments": 0, "control": 0,
             "control broke": 0}
    for P, ring, cols, R, span in _covering_routes(6, 2):
        a, b = min(p[0] for p in R), max(p[0] for p in R)
        s = span[0]
        if not a < s < b:
            continue
        tally["routes"] += 1
        verticals = [(p[0], min(p[1], q[1]), max(p[1], q[1]))
                     for p, q in zip(R, R[1:]) if p[0] == q[0] and p[1] != q[1]]
        q0 = min(v[1] for v in verticals if v[0] == s)
        q1 = max(v[2] for v in verticals if v[0] == s)
        later = [_watched(cols, a, b, *v) for v in verticals if v[0] > s]
        left_hull = _hull([w[0] for w in later])
        right_hull = _hull([w[1] for w in later])
        holds = left_hull is None or q0 <= left_hull[0] <= left_hull[1] <= q1
        for run, top in ((q0, q1), (q1, q0)):
            if not (_in_k(cols, a, s, [run]) and _in_k(cols, s, b, [top])):
                continue
            C = _top_route(cols, a, b, s, run, top, right_hull)
            assert inside(cols, C), (P, R, C)
            if not holds:  # the control: left heights watched right of s and outside Q
                tally["control"] += 1
                tally["control broke"] += not covers_by_end_constraints(ring, C, "axis")
                continue
            tally["premises"] += 1
            tally["at most 4 segments"] += _segments(C) <= 4
            assert covers_by_end_constraints(ring, C, "axis"), (P, R, C)
            assert covers(P, C, "axis"), (P, R, C)
    log.info("the hook's competitor on random covering routes: %s", tally)
    assert tally["premises"] >= (1000 if FULL else 200), tally
    assert tally["control"] >= 10, tally
    assert tally["control broke"] >= tally["control"] // 4, tally
