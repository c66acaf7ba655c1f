"""Lemma 13 of docs/theory/ ("axis": the extreme heights suffice), and the programme it gives.

Independent of the solver: standard library and tests/theory/end_constraints.py only; it never imports
``orthowatch``.

Lemma 13.  Under "axis", a connected route R inside P with x-extent [a, b] covers P iff
- a = x_min, or the columns left of a nest (each one's interval lies in K(e, a),
  e = min(x_{j+1}, a)) and R meets both horizontal segments [a, X(y)] x {y} for y = l0 and
  y = l1, where L = [l0, l1] is the interval of the column just left of a and
  X(y) = max{x >= a : y in K(a, x)};
- and the mirror image on the right: b = x_max, or the columns right of b nest and R meets
  [X'(y), b] x {y} for y = r0, r1 of the column just right of b, X'(y) = min{x <= b : y in
  K(x, b)}.

So of Lemma 2's infinitely many horizontal segments, four do the work.  ``covers_by_extremes``
evaluates the right-hand side exactly; ``tests/theory/test_extreme_visits.py`` compares it with the
brute-force checker.

``best_staircase_by_extremes`` is the exact float "axis" optimum that Lemma 13 gives together
with Theorem 6 (every optimum is an x-monotone staircase) and Lemma 3 (polygon coordinates
suffice): per pair of ends (a, b), a Dijkstra on (bends, length) over (column boundary c,
height index v, the set of the four segments already met, the last move).  Vertical moves go
one grid height at a time, so each state has at most three successors, and a U-turn is one
bend.  Lemma 13 makes the hull and pending-demand bookkeeping of the (c, v, lo, hi, dn, up, last)
programme in ``tests/theory/staircase_dp.py`` unnecessary; that one stays as a check built on Lemma 2.
The C++ core (``optimal_axis_float.hpp``) searches the same graph with cuts that do not change the
answer; this module searches it plainly.

``best_route_from`` is Theorem 8's programme for the fixed variant (a route from a given start):
the same coverage test, and a search over every route on the grid of Lemma 3, in any shape
(tests/theory/grid_routes.py, shared with Theorem 9's Python programme in tests/theory/rect_start.py).
"""

from __future__ import annotations

import heapq
from fractions import Fraction

from tests.theory.end_constraints import columns as _columns
from tests.theory.grid_routes import best_from_for_ends
from tests.theory.grid_routes import in_corridor as _in_corridor
from tests.theory.grid_routes import section as _section
from tests.theory.grid_routes import simplify as _simplify

__all__ = ["covers_by_extremes", "best_staircase_by_extremes", "best_route_from", "extreme_targets"]


def _left_targets(cols, a):
    """[(y, X(y))] for y = l0, l1 of the column just left of a; [] at x_min; None if the
    columns left of a do not nest (no route with this left end covers)."""
    left = [c for c in cols if c[0] < a]
    if not left:
        return []
    for x0, x1, l, u in left:
        e = min(x1, a)
        if not (_in_corridor(cols, e, a, l) and _in_corridor(cols, e, a, u)):
            return None
    _, _, l0, l1 = left[-1]
    out = []
    for y in (l0, l1):
        reach = max([a] + [c[1] for c in cols if c[1] > a and _in_corridor(cols, a, c[1], y)])
        out.append((y, reach))
    return out


def _mirror_cols(cols):
    return [(-x1, -x0, l, u) for x0, x1, l, u in reversed(cols)]


def extreme_targets(cols, a, b):
    """The segments of Lemma 13 as [(y, x_lo, x_hi)], or None if an end does not nest."""
    left = _left_targets(cols, a)
    right = _left_targets(_mirror_cols(cols), -b)
    if left is None or right is None:
        return None
    return [(y, a, reach) for y, reach in left] + [(y, -reach, b) for y, reach in right]


def _meets(route, y, x_lo, x_hi):
    pts = route if len(route) > 1 else route * 2
    for p, q in zip(pts, pts[1:]):
        if min(p[1], q[1]) <= y <= max(p[1], q[1]) and min(p[0], q[0]) <= x_hi \
                and max(p[0], q[0]) >= x_lo:
            return True
    return False


def covers_by_extremes(ring, route, drop=None):
    """Lemma 13's right-hand side for a connected route inside P (Fraction points).

    ``drop`` (a control): the index 0-3 of one segment (l0, l1, r0, r1) whose window is
    widened to all of [a, b], so that a visit anywhere counts."""
    cols = _columns(ring)
    a = min(p[0] for p in route)
    b = max(p[0] for p in route)
    targets = extreme_targets(cols, a, b)
    if targets is None:
        return False
    for i, (y, x_lo, x_hi) in enumerate(targets):
        if drop is not None and i == drop and len(targets) == 4:
            x_lo, x_hi = a, b
        if not _meets(route, y, x_lo, x_hi):
            return False
    return True


def best_staircase_by_extremes(ring):
    """(bends, length, route) of the best covering route under "axis", float variant."""
    ring = [(Fraction(x), Fraction(y)) for x, y in ring]
    cols = _columns(ring)
    xs = [cols[0][0]] + [c[1] for c in cols]
    Y = sorted({v for c in cols for v in c[2:]})
    best = None
    for a in range(len(xs)):
        for b in range(a, len(xs)):
            targets = extreme_targets(cols, xs[a], xs[b])
            if targets is None:
                continue
            found = _best_for_ends(cols, xs, Y, a, b, targets, best)
            if found is not None and (best is None or found[:2] < best[:2]):
                best = found
    return best


def _best_for_ends(cols, xs, Y, a, b, targets, bound):
    """Dijkstra over (c, v, met, last) for the ends x_a, x_b; None if no better than bound."""
    full = (1 << len(targets)) - 1
    sections = [_section(cols, x) for x in xs]
    runs = [(c[2], c[3]) for c in cols]

    def met_at(c, v, met):
        for i, (y, x_lo, x_hi) in enumerate(targets):
            if Y[v] == y and x_lo <= xs[c] <= x_hi:
                met |= 1 << i
        return met

    heap, done, tick = [], set(), 0

    def push(bends, length, state, parent):
        nonlocal tick
        if state not in done:
            heapq.heappush(heap, (bends, length, tick, state, parent))
            tick += 1

    lo, hi = sections[a]
    for v, y in enumerate(Y):
        if lo <= y <= hi:
            push(0, Fraction(0), (a, v, met_at(a, v, 0), "start"), None)
    parents = {}
    while heap:
        bends, length, _, state, parent = heapq.heappop(heap)
        if bound is not None and (bends, length) >= bound[:2]:
            return None
        if state in done:
            continue
        done.add(state)
        parents[state] = parent
        c, v, met, last = state
        if c == b and met == full:
            return bends, length, _trace(parents, state, xs, Y)
        lo, hi = sections[c]
        for step, move in ((1, "V+"), (-1, "V-")):
            w = v + step
            if 0 <= w < len(Y) and lo <= Y[w] <= hi:
                turn = 0 if last in ("start", move) else 1
                push(bends + turn, length + abs(Y[w] - Y[v]), (c, w, met_at(c, w, met), move),
                     state)
        if c < b and runs[c][0] <= Y[v] <= runs[c][1]:
            turn = 0 if last in ("start", "H") else 1
            push(bends + turn, length + xs[c + 1] - xs[c],
                 (c + 1, v, met_at(c + 1, v, met), "H"), state)
    return None


def _trace(parents, state, xs, Y):
    pts = []
    while state is not None:
        c, v, _, _ = state
        p = (xs[c], Y[v])
        if not pts or pts[-1] != p:
            pts.append(p)
        state = parents[state]
    pts.reverse()
    return _simplify(pts)


# --------------------------------------------------------------------------------------------
# Fixed variant: every route from the start, by Lemma 13 and Lemma 3 alone
# --------------------------------------------------------------------------------------------

def best_route_from(ring, start):
    """(bends, length, route) of the best covering route under "axis" that starts at ``start``.

    Theorem 8 of docs/theory/: by Lemma 3 some optimum has its vertices on the grid of the
    polygon's coordinates and the start's; by Lemma 13 a route with x-extent [a, b] covers iff
    the ends nest and it meets four watch segments. So per pair of grid x-values a <= s.x <= b, a
    Dijkstra on (bends, length) over (grid point, last move, reached x = a, reached x = b,
    segments met) searches every route, with no assumption on its shape."""
    ring = [(Fraction(x), Fraction(y)) for x, y in ring]
    s = (Fraction(start[0]), Fraction(start[1]))
    cols = _columns(ring)
    X = sorted({c[0] for c in cols} | {cols[-1][1], s[0]})
    Y = sorted({v for c in cols for v in c[2:]} | {s[1]})
    best = None
    for ia in range(X.index(s[0]) + 1):
        for ib in range(X.index(s[0]), len(X)):
            targets = extreme_targets(cols, X[ia], X[ib])
            if targets is None:
                continue
            found = _best_from_for_ends(cols, X, Y, s, ia, ib, targets, best)
            if found is not None and (best is None or found[:2] < best[:2]):
                best = found
    return best


def _best_from_for_ends(cols, X, Y, s, ia, ib, targets, bound):
    def met_at(i, v, m):
        for k, (y, x_lo, x_hi) in enumerate(targets):
            if Y[v] == y and x_lo <= X[i] <= x_hi:
                m |= 1 << k
        return m

    return best_from_for_ends(cols, X, Y, s, ia, ib, met_at, (1 << len(targets)) - 1, bound)
