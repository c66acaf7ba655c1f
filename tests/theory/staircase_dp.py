"""Prototype for the optimal solver (docs/theory/): the best x-monotone staircase, "rect", float.

Independent of the solver (standard library only; never imports ``orthowatch``). It searches
only x-monotone staircases -- [V_0] H_1 V_1 ... H_m [V_m] with every H going right -- so it is
optimal among all routes exactly when the normal-form conjecture of docs/theory/ holds;
``tests/theory/test_staircase_dp.py`` compares it with the exact brute force, which searches every
route.

Method: Dijkstra over states (c, v, t, r, last) with cost (bends, length):
- (c, v): the current point (x_c, y_v) on the grid of polygon coordinates (Lemma 3);
- t: the left constraints (Lemma 1) still unmet are those of columns 0..t-1 (the left columns
  of a feasible start nest, so an unmet column implies every narrower one is unmet);
- r: the largest column whose right constraint is active (the route has reached x >= X'_j) and
  unmet, or -1. At the end b = x_c only columns j >= c matter, and they nest, so "r < c" says all
  of them are met;
- last: the last segment ("start", "V" or "H"); segments alternate, so each one after the first
  is one bend.
The first state popped that may end (t == 0, r < c, and every column right of c has X'_j <= c)
is optimal among staircases.
"""

from __future__ import annotations

import heapq
from fractions import Fraction

__all__ = ["best_staircase"]


def _columns(ring):
    xs = sorted({p[0] for p in ring})
    n = len(ring)
    cols = []
    for x0, x1 in zip(xs, xs[1:]):
        xm = (x0 + x1) / 2
        ys = sorted(ring[i][1] for i in range(n)
                    if ring[i][1] == ring[(i + 1) % n][1]
                    and min(ring[i][0], ring[(i + 1) % n][0]) < xm
                    < max(ring[i][0], ring[(i + 1) % n][0]))
        if len(ys) != 2:
            raise ValueError("polygon is not x-monotone")
        cols.append((ys[0], ys[1]))
    return xs, cols


def best_staircase(ring):
    """(bends, length, route) of the best covering x-monotone staircase under "rect"."""
    ring = [(Fraction(x), Fraction(y)) for x, y in ring]
    xs, cols = _columns(ring)
    k = len(cols)
    Y = sorted({v for c in cols for v in c})

    def corridor(s, t):  # K over columns s..t-1 (s < t)
        return max(cols[j][0] for j in range(s, t)), min(cols[j][1] for j in range(s, t))

    def fits(j, s, t):  # I_j inside K(s, t) (the whole line when s == t)
        if s == t:
            return True
        lo, hi = corridor(s, t)
        return lo <= cols[j][0] and cols[j][1] <= hi

    XL = [max(t for t in range(j + 1, k + 1) if fits(j, j + 1, t)) for j in range(k)]
    XR = [min(s for s in range(0, j + 1) if fits(j, s, j)) for j in range(k)]

    def column_at(c):
        ivs = [cols[j] for j in (c - 1, c) if 0 <= j < k]
        return min(i[0] for i in ivs), max(i[1] for i in ivs)

    def left_feasible(a):
        return all(XL[j] >= a for j in range(a))

    def right_feasible(b):
        return all(XR[j] <= b for j in range(b, k))

    def meets(lo, hi, j):
        return lo <= cols[j][1] and hi >= cols[j][0]

    def after_range(t, r, lo, hi):
        t2 = sum(1 for j in range(t) if not meets(lo, hi, j))
        r2 = -1 if r >= 0 and meets(lo, hi, r) else r
        return t2, r2

    heap, seen, tick = [], set(), 0
    for a in range(k + 1):
        if not left_feasible(a):
            continue
        clo, chi = column_at(a)
        for v in range(len(Y)):
            if not clo <= Y[v] <= chi:
                continue
            y = Y[v]
            t = sum(1 for j in range(a) if not meets(y, y, j))
            active = [j for j in range(k) if XR[j] <= a and not meets(y, y, j)]
            r = max(active, default=-1)
            heapq.heappush(heap, (0, Fraction(0), tick, (a, v, t, r, "start"), ((xs[a], y),)))
            tick += 1
    while heap:
        bends, length, _, state, pts = heapq.heappop(heap)
        if state in seen:
            continue
        seen.add(state)
        c, v, t, r, last = state
        if t == 0 and r < c and right_feasible(c):
            return bends, length, list(pts)
        step = 0 if last == "start" else 1
        y = Y[v]
        if last != "V":  # a vertical segment at x_c
            clo, chi = column_at(c)
            for v2 in range(len(Y)):
                y2 = Y[v2]
                if v2 == v or not clo <= y2 <= chi:
                    continue
                t2, r2 = after_range(t, r, min(y, y2), max(y, y2))
                nxt = (c, v2, t2, r2, "V")
                if nxt not in seen:
                    heapq.heappush(heap, (bends + step, length + abs(y2 - y), tick, nxt,
                                          pts + ((xs[c], y2),)))
                    tick += 1
        if last != "H":  # a horizontal segment to the right at height y
            for c2 in range(c + 1, k + 1):
                lo, hi = corridor(c, c2)
                if not lo <= y <= hi:
                    break  # the corridor only shrinks
                t2, r2 = after_range(t, r, y, y)
                if t2 > 0 and XL[t2 - 1] < c2:
                    continue  # a left constraint's deadline passes unmet
                fresh = [j for j in range(k) if c < XR[j] <= c2 and not meets(y, y, j)]
                r2 = max([r2] + fresh)
                nxt = (c2, v, t2, r2, "H")
                if nxt not in seen:
                    heapq.heappush(heap, (bends + step, length + xs[c2] - xs[c], tick, nxt,
                                          pts + ((xs[c2], y),)))
                    tick += 1
    raise AssertionError("no covering staircase")  # the paper's route is one


def _representatives(Y, lo, hi):
    """Heights of [lo, hi] as closed pieces [p, q]: every value of Y in it (p == q) and every
    open gap between consecutive ones (its closure), with one height inside it."""
    vals = [y for y in Y if lo <= y <= hi]
    out = [(y, y, y) for y in vals]
    out += [(p, q, (p + q) / 2) for p, q in zip(vals, vals[1:])]
    return out


def best_staircase_axis(ring, max_bends=None):
    """(bends, length, route) of the best covering x-monotone staircase under "axis"; with
    ``max_bends``, of the shortest one with at most that many bends (None if there is none).

    Lemma 2 for a staircase: every height y of the left columns must be in the y-hull of the
    route's part left of x_{R(y)} (R(y): where the chord at y from the left part ends), and
    every height of the right columns in the hull of the part right of x_{A(y)}. Dijkstra per
    pair of ends (a, b), state (c, v, lo, hi, dn, up, last): the prefix hull [lo, hi] (dropped
    once every left deadline has passed), and the lowest / highest height that activated right
    demands still need the route to reach (None when nothing is pending). ``last`` is "start",
    "H", "V+" or "V-": vertical U-turns are searched (one bend each).
    """
    ring = [(Fraction(x), Fraction(y)) for x, y in ring]
    xs, cols = _columns(ring)
    k = len(cols)
    Y = sorted({v for c in cols for v in c})

    def in_k(y, s, t):
        return all(cols[j][0] <= y <= cols[j][1] for j in range(s, t))

    def column_at(c):
        ivs = [cols[j] for j in (c - 1, c) if 0 <= j < k]
        return min(i[0] for i in ivs), max(i[1] for i in ivs)

    def left_demands(a):
        """[(p, q, deadline)] or None when a is not a feasible left end."""
        out = []
        for j in range(a):
            for p, q, y in _representatives(Y, *cols[j]):
                if not in_k(y, j + 1, a):
                    return None
                out.append((p, q, max(t for t in range(a, k + 1) if in_k(y, j + 1, t))))
        return out

    def right_demands(b):
        out = []
        for j in range(b, k):
            for p, q, y in _representatives(Y, *cols[j]):
                if not in_k(y, b, j):
                    return None
                out.append((p, q, min(s for s in range(0, b + 1) if in_k(y, s, j))))
        return out

    best = None
    for a in range(k + 1):
        left = left_demands(a)
        if left is None:
            continue
        for b in range(a, k + 1):
            right = right_demands(b)
            if right is None:
                continue
            found = _axis_pair(xs, Y, a, b, left, right, column_at, in_k, best, max_bends)
            if found is not None and (best is None
                                      or _order(found, max_bends) < _order(best, max_bends)):
                best = found
    if best is None and max_bends is None:
        raise AssertionError("no covering staircase")
    return best


def _order(cost, max_bends):
    """Fewest bends, then least length; least length first within a bend budget."""
    return (cost[0], cost[1]) if max_bends is None else (cost[1], cost[0])


def _axis_pair(xs, Y, a, b, left, right, column_at, in_k, bound, max_bends=None):
    last_deadline = max((d for _, _, d in left), default=-1)

    def activate(dn, up, v, s, t):
        """Right demands activated on x-indices (s, t] (s = None: <= t) seen from height v."""
        for p, q, act in right:
            if (s is None and act <= t) or (s is not None and s < act <= t):
                if v > p:
                    dn = p if dn is None else min(dn, p)
                if v < q:
                    up = q if up is None else max(up, q)
        return dn, up

    def reach(dn, up, lo, hi):
        if dn is not None and lo <= dn:
            dn = None
        if up is not None and hi >= up:
            up = None
        return dn, up

    def hull_ok(lo, hi, c_from, c_to, final):
        """Left demands whose deadline is in [c_from, c_to) (or >= c_from at the end)."""
        for p, q, d in left:
            if (d >= c_from and (final or d < c_to)) and not (lo <= p and q <= hi):
                return False
        return True

    heap, seen, tick = [], set(), 0

    def push(bends, length, state, pts):
        nonlocal tick
        if max_bends is not None and bends > max_bends:
            return
        if _memo(state, bends, max_bends) not in seen:
            heapq.heappush(heap, (_order((bends, length), max_bends), tick, bends, length, state,
                                  pts))
            tick += 1

    clo, chi = column_at(a)
    for y in Y:
        if clo <= y <= chi:
            dn, up = activate(None, None, y, None, a)
            push(0, Fraction(0), (a, y, y, y, dn, up, "start"), ((xs[a], y),))
    while heap:
        order, _, bends, length, state, pts = heapq.heappop(heap)
        if bound is not None and order >= _order(bound, max_bends):
            return None
        if _memo(state, bends, max_bends) in seen:
            continue
        seen.add(_memo(state, bends, max_bends))
        c, y, lo, hi, dn, up, last = state
        if c == b and dn is None and up is None and hull_ok(lo, hi, c, None, True):
            return bends, length, list(pts)
        step = 0 if last == "start" else 1
        # a vertical segment at x_c; after a vertical one only the reverse, a U-turn (going on
        # in the same direction is one longer segment, pushed from the state before)
        clo, chi = column_at(c)
        for y2 in Y:
            if y2 == y or not clo <= y2 <= chi:
                continue
            if last == "V+" and y2 > y or last == "V-" and y2 < y:
                continue
            lo2, hi2 = min(lo, y2), max(hi, y2)
            dn2, up2 = reach(dn, up, min(y, y2), max(y, y2))
            push(bends + step, length + abs(y2 - y), (c, y2, lo2, hi2, dn2, up2,
                                                      "V+" if y2 > y else "V-"),
                 pts + ((xs[c], y2),))
        if last != "H":
            for c2 in range(c + 1, b + 1):
                if not in_k(y, c, c2):
                    break
                if not hull_ok(lo, hi, c, c2, False):
                    continue
                dn2, up2 = activate(dn, up, y, c, c2)
                lo2, hi2 = (lo, hi) if c2 <= last_deadline else (y, y)  # forget a spent hull
                push(bends + step, length + xs[c2] - xs[c], (c2, y, lo2, hi2, dn2, up2, "H"),
                     pts + ((xs[c2], y),))
    return None


def _memo(state, bends, max_bends):
    """Within a bend budget the same state with fewer bends used is a different state."""
    return state if max_bends is None else (state, bends)


# --------------------------------------------------------------------------------------------
# Fixed variant: x-unimodal routes from the start
# --------------------------------------------------------------------------------------------


def best_unimodal_from(ring, start, visibility):
    """(bends, length, route) of the best covering route that starts at ``start`` (a boundary
    point) and is *x-unimodal*: its horizontal moves go one way, then (at most once) the other.

    Dijkstra on (bends, length) over (c, v, last, flipped, left-met, right-met, cmin, cmax) on
    the grid of polygon coordinates plus the start's (Lemma 3). Lemmas 1 / 2 turn coverage into
    finitely many end constraints per column -- "rect": reach (-inf, X_j] x I_j (as a left
    column) or [X'_j, inf) x I_j (as a right column); "axis": the same per height of I_j, where
    an open gap (p, q) between consecutive grid heights is met only by one vertical segment
    spanning [p, q] -- and the met ones are kept as bit masks for every column; at the end the
    columns left of x_cmin (right of x_cmax) must be met as left (right) columns. U-turns are
    allowed (vertical ones anywhere, the horizontal one at the flip).
    """
    ring = [(Fraction(x), Fraction(y)) for x, y in ring]
    s = (Fraction(start[0]), Fraction(start[1]))
    xs = sorted({p[0] for p in ring} | {s[0]})
    n = len(ring)
    cols = []
    for x0, x1 in zip(xs, xs[1:]):
        xm = (x0 + x1) / 2
        ys = sorted(ring[i][1] for i in range(n)
                    if ring[i][1] == ring[(i + 1) % n][1]
                    and min(ring[i][0], ring[(i + 1) % n][0]) < xm
                    < max(ring[i][0], ring[(i + 1) % n][0]))
        if len(ys) != 2:
            raise ValueError("polygon is not x-monotone")
        cols.append((ys[0], ys[1]))
    k = len(cols)
    Y = sorted({v for c in cols for v in c} | {s[1]})

    def in_k(y, a, b):
        return all(cols[j][0] <= y <= cols[j][1] for j in range(a, b))

    def column_at(c):
        ivs = [cols[j] for j in (c - 1, c) if 0 <= j < k]
        return min(i[0] for i in ivs), max(i[1] for i in ivs)

    # Constraints: (column, side, x-limit index, p, q, kind); kind "box" (meet [p, q]),
    # "height" (meet the height p == q), "gap" (a vertical segment spanning [p, q]).
    cons = []
    for j, (l, u) in enumerate(cols):
        if visibility == "rect":
            X = max(t for t in range(j + 1, k + 1) if all(cols[i][0] <= l and u <= cols[i][1]
                                                          for i in range(j + 1, t)))
            Xr = min(t for t in range(0, j + 1) if all(cols[i][0] <= l and u <= cols[i][1]
                                                       for i in range(t, j)))
            cons.append((j, "L", X, l, u, "box"))
            cons.append((j, "R", Xr, l, u, "box"))
        else:
            for p, q, y in _representatives(Y, l, u):
                kind = "height" if p == q else "gap"
                X = max(t for t in range(j + 1, k + 1) if in_k(y, j + 1, t))
                Xr = min(t for t in range(0, j + 1) if in_k(y, t, j))
                cons.append((j, "L", X, p, q, kind))
                cons.append((j, "R", Xr, p, q, kind))
    bit = {i: 1 << i for i in range(len(cons))}

    def met_by(x0, x1, y0, y1):
        """Mask of constraints met by the segment [x0, x1] x [y0, y1] (grid indices / values)."""
        m = 0
        for i, (j, side, lim, p, q, kind) in enumerate(cons):
            if side == "L" and x0 > lim or side == "R" and x1 < lim:
                continue
            if kind == "box":
                ok = y0 <= q and y1 >= p
            elif kind == "height":
                ok = y0 <= p <= y1
            else:
                ok = x0 == x1 and y0 <= p and q <= y1
            if ok:
                m |= bit[i]
        return m

    def needed(cmin, cmax):
        m = 0
        for i, (j, side, lim, p, q, kind) in enumerate(cons):
            if side == "L" and j < cmin or side == "R" and j >= cmax:
                m |= bit[i]
        return m

    c0 = xs.index(s[0])
    y0 = s[1]
    heap, seen, tick = [], set(), 0
    for d1 in (1, -1):
        m0 = met_by(c0, c0, y0, y0)
        st = (c0, y0, "start", d1, False, m0, c0, c0)
        heapq.heappush(heap, (0, Fraction(0), tick, st, ((xs[c0], y0),)))
        tick += 1
    while heap:
        bends, length, _, state, pts = heapq.heappop(heap)
        if state in seen:
            continue
        seen.add(state)
        c, y, last, d1, flipped, mask, cmin, cmax = state
        if mask & needed(cmin, cmax) == needed(cmin, cmax):
            return bends, length, list(pts)
        step = 0 if last == "start" else 1
        clo, chi = column_at(c)
        for y2 in Y:  # vertical moves (a reversal is a U-turn: one bend)
            if y2 == y or not clo <= y2 <= chi:
                continue
            direction = "V+" if y2 > y else "V-"
            if direction == last:
                continue  # the same segment, longer: reached directly from the previous state
            m2 = mask | met_by(c, c, min(y, y2), max(y, y2))
            nxt = (c, y2, direction, d1, flipped, m2, cmin, cmax)
            if nxt not in seen:
                heapq.heappush(heap, (bends + step, length + abs(y2 - y), tick, nxt,
                                      pts + ((xs[c], y2),)))
                tick += 1
        for d in (d1, -d1):  # horizontal moves: the way d1, or (once) the other way
            if d == d1 and flipped:
                continue
            direction = "H+" if d > 0 else "H-"
            if direction == last:
                continue
            c2 = c + d
            while 0 <= c2 <= k:
                lo_c, hi_c = min(c, c2), max(c, c2)
                if not in_k(y, lo_c, hi_c):
                    break
                m2 = mask | met_by(lo_c, hi_c, y, y)
                nxt = (c2, y, direction, d1, flipped or d == -d1, m2, min(cmin, c2),
                       max(cmax, c2))
                if nxt not in seen:
                    heapq.heappush(heap, (bends + step, length + abs(xs[c2] - xs[c]), tick, nxt,
                                          pts + ((xs[c2], y),)))
                    tick += 1
                c2 += d
    raise AssertionError("no covering route")
