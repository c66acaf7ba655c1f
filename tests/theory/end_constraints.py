"""Coverage of x-monotone polygons by end constraints (docs/theory/, Lemmas 1 and 2).

Independent of the solver: standard library only; it never imports ``orthowatch``.  This is the
characterisation the optimal solver (the optimal-solver issue) is to be built on; the tests in
test_end_constraints.py check it against the brute-force checker ``brute_coverage.covers``.

Notation.  P is an x-monotone orthogonal polygon cut into *columns* j = 0..k-1: the x-range
[x_j, x_{j+1}] between consecutive distinct vertex x-values, with vertical interval
I_j = [l_j, u_j] (P's section at any x strictly inside the range).  For s <= t let K(s, t) be the
intersection of the I_j over the columns whose open x-range meets (s, t) (the whole line when
s = t): a horizontal segment at height y from s to t lies in P iff y is in K(s, t), and the
closed rectangle [s, t] x [y1, y2] lies in P iff both y1 and y2 are in K(s, t).

Lemma 1 (rect).  A connected route R with x-extent [a, b] covers P iff for every column j with
x_j < a, R meets the rectangle (-inf, X] x I_j where e = min(x_{j+1}, a) and
X = max{x >= e : I_j is contained in K(e, x)}; and symmetrically for every column with
x_{j+1} > b, R meets [X', inf) x I_j.

Lemma 2 (axis).  R covers P iff for every column j with x_j < a and every y in I_j, R meets the
horizontal segment [e, X(y)] x {y} with X(y) = max{x >= e : y in K(e, x)}, and symmetrically on
the right.

Both say: everything between a and b is seen along vertical chords (x-monotonicity), and what
lies outside is seen iff the route reaches certain rectangles (rect) or horizontal segments
(axis) anchored at the ends.  The functions below evaluate the right-hand sides exactly with
Fractions; for "axis" the uncountably many heights reduce to the finitely many values of the
polygon and the route and one point inside each gap between them (every set involved is
constant on such a gap).
"""

from __future__ import annotations

from fractions import Fraction

__all__ = ["columns", "covers_by_end_constraints", "inside"]


def columns(ring):
    """[(x0, x1, l, u)] for an x-monotone orthogonal ring of Fraction points (ValueError if a
    vertical line meets P in more than one interval)."""
    xs = sorted({p[0] for p in ring})
    n = len(ring)
    out = []
    for x0, x1 in zip(xs, xs[1:]):
        xm = (x0 + x1) / 2
        ys = sorted(ring[i][1] for i in range(n)
                    if ring[i][1] == ring[(i + 1) % n][1]
                    and min(ring[i][0], ring[(i + 1) % n][0]) < xm
                    < max(ring[i][0], ring[(i + 1) % n][0]))
        if len(ys) != 2:
            raise ValueError("polygon is not x-monotone")
        out.append((x0, x1, ys[0], ys[1]))
    return out


def _corridor(cols, s, t):
    """K(s, t) as (lo, hi), or None for the whole line (s == t)."""
    lo = hi = None
    for x0, x1, l, u in cols:
        if x0 < t and x1 > s:  # open range (x0, x1) meets (s, t)
            lo = l if lo is None else max(lo, l)
            hi = u if hi is None else min(hi, u)
    return None if lo is None else (lo, hi)


def _in_k(cols, s, t, ys):
    k = _corridor(cols, s, t)
    return k is None or all(k[0] <= y <= k[1] for y in ys)


def _column_at(cols, x):
    """P's vertical section at x: the union of the intervals of the columns whose closed
    x-range contains x (an interval), or None outside P."""
    ivs = [(l, u) for x0, x1, l, u in cols if x0 <= x <= x1]
    if not ivs:
        return None
    return min(i[0] for i in ivs), max(i[1] for i in ivs)


def inside(cols, route):
    """Is the axis-parallel polyline inside the closed x-monotone polygon?"""
    for p in route:
        c = _column_at(cols, p[0])
        if c is None or not c[0] <= p[1] <= c[1]:
            return False
    for p, q in zip(route, route[1:]):
        if p[0] == q[0]:
            continue  # vertical: the section at x is an interval containing both ends
        if p[1] != q[1]:
            return False
        if not _in_k(cols, min(p[0], q[0]), max(p[0], q[0]), [p[1]]):
            return False
    return True


def _segments(route):
    if len(route) == 1:
        return [(route[0], route[0])]
    return list(zip(route, route[1:]))


def _meets_box(route, x0, x1, y0, y1):
    """Does the polyline meet the closed box [x0, x1] x [y0, y1] (x0 may be -inf: None)?"""
    for p, q in _segments(route):
        sx0, sx1 = min(p[0], q[0]), max(p[0], q[0])
        sy0, sy1 = min(p[1], q[1]), max(p[1], q[1])
        if (x0 is None or sx1 >= x0) and (x1 is None or sx0 <= x1) and sy1 >= y0 and sy0 <= y1:
            return True
    return False


def _reach_right(cols, e, ys):
    """max{x >= e : ys all in K(e, x)} (a column boundary, or e itself)."""
    best = e
    for x0, x1, l, u in cols:
        if x1 > e and _in_k(cols, e, x1, ys):
            best = max(best, x1)
    return best


def _reach_left(cols, e, ys):
    best = e
    for x0, x1, l, u in cols:
        if x0 < e and _in_k(cols, x0, e, ys):
            best = min(best, x0)
    return best


def _heights(cols, route, lo, hi):
    """Finite set of heights in [lo, hi] representing every height: the values of the polygon
    and the route in [lo, hi] and one midpoint of every gap between consecutive ones."""
    vals = {lo, hi}
    vals.update(v for c in cols for v in c[2:] if lo <= v <= hi)
    vals.update(p[1] for p in route if lo <= p[1] <= hi)
    vals = sorted(vals)
    return vals + [(a + b) / 2 for a, b in zip(vals, vals[1:])]


def covers_by_end_constraints(ring, route, visibility):
    """Lemma 1 / Lemma 2 right-hand side for a connected route inside P (Fraction points)."""
    cols = columns(ring)
    a = min(p[0] for p in route)
    b = max(p[0] for p in route)
    for x0, x1, l, u in cols:
        if x0 < a:
            e = min(x1, a)
            if visibility == "rect":
                X = _reach_right(cols, e, [l, u])
                if X < a or not _meets_box(route, None, X, l, u):
                    return False
            else:
                for y in _heights(cols, route, l, u):
                    X = _reach_right(cols, e, [y])
                    if X < a or not _meets_box(route, None, X, y, y):
                        return False
        if x1 > b:
            e = max(x0, b)
            if visibility == "rect":
                X = _reach_left(cols, e, [l, u])
                if X > b or not _meets_box(route, X, None, l, u):
                    return False
            else:
                for y in _heights(cols, route, l, u):
                    X = _reach_left(cols, e, [y])
                    if X > b or not _meets_box(route, X, None, y, y):
                        return False
    return True


def as_fraction_ring(points):
    return [(Fraction(x), Fraction(y)) for x, y in points]
