"""The reduced problem of docs/theory/wall-start-staircase.md, Lemma 7, under "axis": the best covering staircase
from a start s on the leftmost wall, as an exact programme with a compact state.

Lemma 7 says some optimal route from s is an x-monotone staircase going right. Nothing lies
left of s and the middle is free (Lemma 0), so for the end b the staircase chooses, coverage is
Lemma 2's right side: every height y of the column right of b (b < x_max) must be visited at
some x with X'(y) <= x <= b. A height becomes *due* at X'(y); the due heights at x are that
column's interval intersected with K(x, b), an interval growing with x.

State: (x, z, lo, hi, last) on the grid of polygon coordinates (Lemma 3), where [lo, hi] is the
hull of z and the due heights not visited since they fell due. Only the two extremes matter:
the rest of the staircase must visit the lowest and the highest pending height, and between
those visits it passes every height in between, all of them already due. A vertical move from z
to z' visits [min(z, z'), max(z, z')]; a step right adds the heights that fall due on the way
(the horizontal passes its own height after it falls due). The staircase may end at x = b once
[lo, hi] = {z}. One Dijkstra on (bends, length) per end b (b >= B, or b = x_max with nothing to
watch); the best over all b is the optimum.

Polynomial (O(k h^3) states per end for k columns and h heights), not near-linear: a prototype
that checks the state, not the shipped algorithm. tests/theory/test_wall_staircase.py compares it with
the exact brute force. Fractions throughout; standard library only.
"""

from __future__ import annotations

import heapq
from fractions import Fraction

from tests.theory.end_constraints import _column_at, _corridor, columns

__all__ = ["best_staircase_from_wall"]


def _nests_to_the_right(cols, b):
    """Do the columns right of b nest (each inside the one to its left)? Lemma 1's condition
    for an end b; the same under "axis" (Lemma 2)."""
    right = [c for c in cols if c[0] >= b]
    return all(r[2] >= l[2] and r[3] <= l[3] for l, r in zip(right, right[1:]))


def _due(cols, Y, x, b):
    """The heights of Y whose chord from the right reaches x: Y ∩ K(x, b), or None."""
    k = _corridor(cols, x, b)
    lo, hi = Y if k is None else (max(Y[0], k[0]), min(Y[1], k[1]))
    return (lo, hi) if lo <= hi else None


def _best_to(cols, xs, ys, s, b):
    """(bends, length, route) of the best covering staircase from s that ends at x = b, or
    None."""
    yi = {y: j for j, y in enumerate(ys)}
    Y = next(((c[2], c[3]) for c in cols if c[0] <= b < c[1]), None)  # None: b = x_max
    due = [None if Y is None else _due(cols, Y, x, b) for x in xs]
    z0 = yi[s[1]]
    lo0, hi0 = z0, z0
    if due[0] is not None:
        lo0, hi0 = min(lo0, yi[due[0][0]]), max(hi0, yi[due[0][1]])
    start = (0, z0, lo0, hi0, "start")
    best = {start: (0, Fraction(0))}
    parent = {start: None}
    heap = [(0, Fraction(0), start)]
    while heap:
        bends, length, state = heapq.heappop(heap)
        if best[state] != (bends, length):
            continue
        i, z, lo, hi, last = state
        if xs[i] == b and lo == z == hi:
            route, key = [], state
            while key is not None:
                route.append((xs[key[0]], ys[key[1]]))
                key = parent[key]
            return bends, length, route[::-1]
        for nxt, step in _moves(cols, xs, ys, yi, due, b, state):
            cost = (bends + (last not in ("start", nxt[4])), length + step)
            if nxt not in best or cost < best[nxt]:
                best[nxt] = cost
                parent[nxt] = state
                heapq.heappush(heap, (cost[0], cost[1], nxt))
    return None


def _moves(cols, xs, ys, yi, due, b, state):
    i, z, lo, hi, _ = state
    section = _column_at(cols, xs[i])
    for z2, y2 in enumerate(ys):  # a vertical move at x_i visits [min(z, z2), max(z, z2)]
        if z2 == z or not section[0] <= y2 <= section[1]:
            continue
        low, high = min(z, z2), max(z, z2)
        new_lo = lo if lo < low else z2
        new_hi = hi if hi > high else z2
        yield (i, z2, new_lo, new_hi, "up" if z2 > z else "down"), abs(y2 - ys[z])
    if xs[i] < b:
        column = next(c for c in cols if c[0] <= xs[i] < c[1])
        if column[2] <= ys[z] <= column[3]:
            new_lo, new_hi = lo, hi
            d0, d1 = due[i], due[i + 1]
            if d1 is not None:  # the heights that fall due in (x_i, x_{i+1}]
                pieces = [d1] if d0 is None else [(d1[0], d0[0]), (d0[1], d1[1])]
                for p, q in pieces:
                    if p < q or d0 is None:
                        if ys[z] < q:
                            new_hi = max(new_hi, yi[q])
                        if p < ys[z]:
                            new_lo = min(new_lo, yi[p])
            yield (i + 1, z, new_lo, new_hi, "right"), xs[i + 1] - xs[i]


def best_staircase_from_wall(ring, start):
    """(bends, length, route) of the best covering staircase under "axis" from ``start``, a
    point of the leftmost wall (Fraction coordinates), over every end b."""
    cols = columns(ring)
    s = (Fraction(start[0]), Fraction(start[1]))
    assert s[0] == cols[0][0], "the start must lie on the leftmost wall"
    xs = sorted({c[0] for c in cols} | {cols[-1][1]})
    ys = sorted({v for c in cols for v in c[2:]} | {s[1]})
    found = []
    for b in xs:
        if b == xs[-1] or _nests_to_the_right(cols, b):
            result = _best_to(cols, xs, ys, s, b)
            if result is not None:
                found.append(result)
    return min(found, key=lambda r: r[:2])
