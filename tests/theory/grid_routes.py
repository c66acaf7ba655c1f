"""Every route from a start on the grid of Lemma 3, searched by Dijkstra (docs/theory/,
Theorems 8 and 9), shared by the two Python programmes built on it: ``best_route_from`` in
tests/theory/extreme_visits.py ("axis", Lemma 13's watch segments) and ``best_rect_route_from`` in
tests/theory/rect_start.py ("rect", Lemma 1's rectangles).

Independent of the solver: standard library only; it never imports ``orthowatch``.  Columns are
those of tests/theory/end_constraints.py: (x0, x1, l, u) with Fraction values.
"""

from __future__ import annotations

import heapq
from fractions import Fraction

__all__ = ["best_from_for_ends", "in_corridor", "section", "simplify"]

_MOVES = ((1, 0), (-1, 0), (0, 1), (0, -1))  # right, left, up, down (indices into the grid)


def in_corridor(cols, s, t, y):
    """Is y in K(s, t) (the intersection over the columns whose open x-range meets (s, t))?"""
    return all(l <= y <= u for x0, x1, l, u in cols if x0 < t and x1 > s)


def section(cols, x):
    """P's vertical section at x, as (lo, hi)."""
    ivs = [(l, u) for x0, x1, l, u in cols if x0 <= x <= x1]
    return min(i[0] for i in ivs), max(i[1] for i in ivs)


def simplify(pts):
    """Drop the middle points of straight runs (keep U-turn points)."""
    out = []
    for p in pts:
        if len(out) >= 2:
            o, q = out[-2], out[-1]
            collinear = (o[0] == q[0] == p[0] and (q[1] - o[1]) * (p[1] - q[1]) > 0) or \
                (o[1] == q[1] == p[1] and (q[0] - o[0]) * (p[0] - q[0]) > 0)
            if collinear:
                out[-1] = p
                continue
        out.append(p)
    return out


def best_from_for_ends(cols, X, Y, s, ia, ib, met_at, full, bound):
    """(bends, length, route) of the best route from s on the grid X x Y with x-extent
    [X[ia], X[ib]] that reaches both ends and whose set met is ``full``, if it beats ``bound``
    (a (bends, length, ...) triple or None); else None.  ``met_at(i, v, m)`` is the set m (an
    int bit mask) with what the grid point (X[i], Y[v]) meets added, or None to leave the routes
    through that state out of the search."""

    def step_ok(i, v, j, w):
        if not (ia <= j <= ib and 0 <= w < len(Y)):
            return False
        lo, hi = section(cols, X[j])
        if not lo <= Y[w] <= hi:
            return False
        return v != w or in_corridor(cols, min(X[i], X[j]), max(X[i], X[j]), Y[v])

    def flags(i, f):
        return f | (1 if i == ia else 0) | (2 if i == ib else 0)

    heap, done, parents, tick = [], set(), {}, 0
    i0, v0 = X.index(s[0]), Y.index(s[1])
    for d in range(4):
        heapq.heappush(heap, (0, Fraction(0), tick, (i0, v0, d, flags(i0, 0), met_at(i0, v0, 0)),
                              None))
        tick += 1
    while heap:
        bends, length, _, state, parent = heapq.heappop(heap)
        if bound is not None and (bends, length) >= bound[:2]:
            return None
        if state in done:
            continue
        done.add(state)
        parents[state] = parent
        i, v, d, f, m = state
        if f == 3 and m == full:
            pts = []
            while state is not None:
                p = (X[state[0]], Y[state[1]])
                if not pts or pts[-1] != p:
                    pts.append(p)
                state = parents[state]
            return bends, length, simplify(pts[::-1])
        for nd, (di, dv) in enumerate(_MOVES):
            j, w = i + di, v + dv
            if not step_ok(i, v, j, w):
                continue
            met = met_at(j, w, m)
            nxt = (j, w, nd, flags(j, f), met)
            if met is not None and nxt not in done:
                heapq.heappush(heap, (bends + (nd != d), length + abs(X[j] - X[i]) +
                                      abs(Y[w] - Y[v]), tick, nxt, state))
                tick += 1
    return None
