"""Theorem 9 of docs/optimal.md ("rect", fixed variant: the optimum from any start), in Python.

Independent of the solver: standard library and tests/end_constraints.py only; it never imports
``orthowatch``.

Lemma 1 says that a connected route R with x-extent [a, b] covers P under "rect" iff the columns
left of a nest and R meets each one's rectangle W_j = [a, X_j] x I_j (X_j the furthest x to the
right at which the section still holds I_j, read from e_j = min(x_{j+1}, a)), and the mirror
image on the right.  Lemma 3 puts some optimal route from the start s on the grid of the
polygon's coordinates and s's.  So per pair of grid x-values a <= s.x <= b, a Dijkstra on
(bends, length) over (grid point, last move, reached x = a, reached x = b, the set of
rectangles met) searches every route from s, in any shape.

``best_rect_route_from`` is that search, plainly: the set of rectangles met is a bit mask with
one bit per column, so it does not use Lemma 14 (a point meets an interval of the rectangles,
which the C++ core uses to store the set as index intervals).  ``met_columns`` is what
tests/test_optimal_rect_start.py checks Lemma 14 against.
"""

from __future__ import annotations

import heapq
from fractions import Fraction

from end_constraints import _reach_left, _reach_right
from end_constraints import columns as _columns

__all__ = ["best_rect_route_from", "witness_rectangles", "met_columns"]

_MOVES = ((1, 0), (-1, 0), (0, 1), (0, -1))  # right, left, up, down (indices into the grid)


def witness_rectangles(cols, a, b):
    """Lemma 1's rectangles for the ends a <= b as two lists of (x_lo, x_hi, l, u) in column
    order: one per column partly left of a, one per column partly right of b; None if some
    column cannot be watched (its rectangle misses the extent, so the ends do not nest)."""
    left, right = [], []
    for x0, x1, l, u in cols:
        if x0 < a:
            reach = _reach_right(cols, min(x1, a), [l, u])
            if reach < a:
                return None
            left.append((a, reach, l, u))
        if x1 > b:
            reach = _reach_left(cols, max(x0, b), [l, u])
            if reach > b:
                return None
            right.append((reach, b, l, u))
    return left, right


def met_columns(rectangles, p):
    """The indices of the rectangles that the point p lies in."""
    return [j for j, (x_lo, x_hi, l, u) in enumerate(rectangles)
            if x_lo <= p[0] <= x_hi and l <= p[1] <= u]


def _section(cols, x):
    ivs = [(l, u) for x0, x1, l, u in cols if x0 <= x <= x1]
    return min(i[0] for i in ivs), max(i[1] for i in ivs)


def _in_corridor(cols, s, t, y):
    return all(l <= y <= u for x0, x1, l, u in cols if x0 < t and x1 > s)


def _simplify(pts):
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


def best_rect_route_from(ring, start):
    """(bends, length, route) of the best covering route under "rect" that starts at ``start``,
    over every route on the grid of Lemma 3 (Theorem 9)."""
    ring = [(Fraction(x), Fraction(y)) for x, y in ring]
    s = (Fraction(start[0]), Fraction(start[1]))
    cols = _columns(ring)
    X = sorted({c[0] for c in cols} | {cols[-1][1], s[0]})
    Y = sorted({v for c in cols for v in c[2:]} | {s[1]})
    best = None
    for ia in range(X.index(s[0]) + 1):
        for ib in range(X.index(s[0]), len(X)):
            ends = witness_rectangles(cols, X[ia], X[ib])
            if ends is None:
                continue
            found = _best_for_ends(cols, X, Y, s, ia, ib, ends[0] + ends[1], best)
            if found is not None and (best is None or found[:2] < best[:2]):
                best = found
    return best


def _best_for_ends(cols, X, Y, s, ia, ib, rectangles, bound):
    full = (1 << len(rectangles)) - 1

    def step_ok(i, v, j, w):
        if not (ia <= j <= ib and 0 <= w < len(Y)):
            return False
        lo, hi = _section(cols, X[j])
        if not lo <= Y[w] <= hi:
            return False
        return v != w or _in_corridor(cols, min(X[i], X[j]), max(X[i], X[j]), Y[v])

    def met_at(i, v, m):
        for j in met_columns(rectangles, (X[i], Y[v])):
            m |= 1 << j
        return m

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
            return bends, length, _simplify(pts[::-1])
        for nd, (di, dv) in enumerate(_MOVES):
            j, w = i + di, v + dv
            if not step_ok(i, v, j, w):
                continue
            nxt = (j, w, nd, flags(j, f), met_at(j, w, m))
            if nxt not in done:
                heapq.heappush(heap, (bends + (nd != d), length + abs(X[j] - X[i]) +
                                      abs(Y[w] - Y[v]), tick, nxt, state))
                tick += 1
    return None
