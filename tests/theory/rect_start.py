"""Theorem 9 of docs/theory/ ("rect", fixed variant: the optimum from any start), in Python.

Independent of the solver: standard library and tests/theory/end_constraints.py only; it never imports
``orthowatch``.

Lemma 1 says that a connected route R with x-extent [a, b] covers P under "rect" iff the columns
left of a nest and R meets each one's rectangle W_j = [a, X_j] x I_j (X_j the furthest x to the
right at which the section still holds I_j, read from e_j = min(x_{j+1}, a)), and the mirror
image on the right.  Lemma 3 puts some optimal route from the start s on the grid of the
polygon's coordinates and s's.  So per pair of grid x-values a <= s.x <= b, a Dijkstra on
(bends, length) over (grid point, last move, reached x = a, reached x = b, the set of
rectangles met) searches every route from s, in any shape.

``best_rect_route_from`` is that search, plainly (tests/theory/grid_routes.py, shared with Theorem 8's
Python programme): the set of rectangles met is a bit mask with
one bit per column, so it does not use Lemma 14 (a point meets an interval of the rectangles,
which the C++ core uses to store the set as index intervals).  ``met_columns`` is what
tests/solvers/test_optimal_rect_start.py checks Lemma 14 against.
"""

from __future__ import annotations

from fractions import Fraction

from tests.theory.end_constraints import _reach_left, _reach_right
from tests.theory.end_constraints import columns as _columns
from tests.theory.grid_routes import best_from_for_ends

__all__ = ["best_rect_route_from", "witness_rectangles", "met_columns"]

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


def best_rect_route_from(ring, start, one_interval=False):
    """(bends, length, route) of the best covering route under "rect" that starts at ``start``,
    over every route on the grid of Lemma 3 (Theorem 9). With ``one_interval``, only over the
    routes whose every prefix meets one run of consecutive left rectangles and one of right
    ones (Conjecture 5 says that loses nothing)."""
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
            found = _best_for_ends(cols, X, Y, s, ia, ib, ends, best, one_interval)
            if found is not None and (best is None or found[:2] < best[:2]):
                best = found
    return best


def _best_for_ends(cols, X, Y, s, ia, ib, ends, bound, one_interval):
    rectangles = ends[0] + ends[1]
    sides = [(1 << len(ends[0])) - 1, ((1 << len(ends[1])) - 1) << len(ends[0])]

    def met_at(i, v, m):
        for j in met_columns(rectangles, (X[i], Y[v])):
            m |= 1 << j
        if one_interval and any(_runs(m & side) > 1 for side in sides):
            return None
        return m

    return best_from_for_ends(cols, X, Y, s, ia, ib, met_at, (1 << len(rectangles)) - 1, bound)


def _runs(mask):
    """The number of maximal runs of set bits."""
    return bin(mask & ~(mask << 1)).count("1")
