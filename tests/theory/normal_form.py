"""The staircase normal form of docs/theory/ (Theorem 1, "rect", float variant), as code.

Given any covering route R of an x-monotone polygon P under "rect", ``staircase_from_route``
builds the x-monotone staircase S of the proof: it starts at the universal left witness
(a, h_L), runs along the left ray of a witness w_L of the leftmost column's rectangle, follows R
*eagerly* from w_L to a witness w_R of the rightmost column's rectangle, and ends along the
right ray of w_R at the universal right witness (b, h_R).  The theorem says S covers P, has no
more bends than R and is no longer; test_normal_form.py checks exactly that, with the exact
brute-force checker, on many routes.

Independent of the solver: standard library only (the column arithmetic comes from
end_constraints.py, which is itself checked against the brute force).  All arithmetic is on
Fractions.

Notation as in end_constraints.py: columns (x0, x1, l, u); a route is a list of points.
"""

from __future__ import annotations

from fractions import Fraction

from tests.theory.end_constraints import _column_at, _in_k, _reach_left, _reach_right, columns

__all__ = ["staircase_from_route", "simplify", "targets", "eager_follower", "switch_staircases"]


def _sgn(v) -> int:
    return (v > 0) - (v < 0)


def simplify(pts):
    """Drop repeated points and straight-through middle points (a U-turn stays)."""
    out = []
    for p in pts:
        if out and out[-1] == p:
            continue
        if len(out) >= 2:
            a, b = out[-2], out[-1]
            if (_sgn(b[0] - a[0]), _sgn(b[1] - a[1])) == (_sgn(p[0] - b[0]), _sgn(p[1] - b[1])):
                out[-1] = p
                continue
        out.append(p)
    return out


def targets(cols, a, b):
    """The two target boxes (x0, x1, y0, y1) of the proof for a route with x-extent [a, b].

    T_L: if a column lies left of a, the leftmost column's rectangle [a, X_0] x I_0 (every point
    of it at x = a watches every column left of a); otherwise the section of P at x = a.
    T_R symmetrically with the rightmost column.
    """
    x_min, x_max = cols[0][0], cols[-1][1]
    if a > x_min:
        x0, x1, l, u = cols[0]
        t_left = (a, _reach_right(cols, min(x1, a), [l, u]), l, u)
    else:
        lo, hi = _column_at(cols, a)
        t_left = (a, a, lo, hi)
    if b < x_max:
        x0, x1, l, u = cols[-1]
        t_right = (_reach_left(cols, max(x0, b), [l, u]), b, l, u)
    else:
        lo, hi = _column_at(cols, b)
        t_right = (b, b, lo, hi)
    return t_left, t_right


def _clamp(v, lo, hi):
    return lo if v < lo else hi if v > hi else v


def _box_points(p, q, box):
    """The points of segment pq inside the closed box, as (parameter, point) for the two ends
    of the intersection (parameter in [0, 1] along p -> q), or [] if it misses."""
    x0, x1, y0, y1 = box
    lo, hi = Fraction(0), Fraction(1)
    for c in (0, 1):
        d = q[c] - p[c]
        bmin, bmax = (x0, x1) if c == 0 else (y0, y1)
        if d == 0:
            if not bmin <= p[c] <= bmax:
                return []
            continue
        t1, t2 = (bmin - p[c]) / d, (bmax - p[c]) / d
        if t1 > t2:
            t1, t2 = t2, t1
        lo, hi = max(lo, t1), min(hi, t2)
    if lo > hi:
        return []

    def at(t):
        return (p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t)

    return [(lo, at(lo)), (hi, at(hi))]


def witnesses(route, box):
    """Candidate witnesses in the box: (time, point) with time = (segment index, parameter),
    the ends of the box's intersection with every segment (a point route: its point)."""
    if len(route) == 1:
        x0, x1, y0, y1 = box
        p = route[0]
        return [((0, Fraction(0)), p)] if x0 <= p[0] <= x1 and y0 <= p[1] <= y1 else []
    out = []
    for i, (p, q) in enumerate(zip(route, route[1:])):
        out.extend(((i, t), w) for t, w in _box_points(p, q, box))
    return out


def _window(route, t_start, t_end):
    """The points of the route from time t_start to time t_end (t_start <= t_end)."""
    (i, s), (j, e) = t_start, t_end

    def at(k, t):
        p, q = route[k], route[k + 1]
        return (p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t)

    if len(route) == 1:
        return [route[0]]
    return [at(i, s)] + route[i + 1:j + 1] + [at(j, e)]


def eager_follower(cols, path):
    """The eager follower of a polyline (docs/theory/): its column is the largest x the path
    has reached so far; it rides the path's rightward moves at that record and otherwise copies
    the path's height clamped to P's section at its column."""
    return simplify(_eager_from(cols, path, path[0][0]))


def _eager_from(cols, path, phi):
    """The eager follower of a polyline whose column starts at phi >= path[0].x: the largest x
    reached before the polyline began (phi = path[0].x: eager_follower)."""
    lo, hi = _column_at(cols, phi)
    out = [(phi, _clamp(path[0][1], lo, hi))]
    for p, q in zip(path, path[1:]):
        if p[1] == q[1]:  # horizontal piece: ride it past the record
            if q[0] > phi:
                assert p[0] <= phi  # the path is continuous, so it passes the record column
                assert out[-1] == (phi, p[1]), (out[-1], phi, p)
                out.append((q[0], p[1]))
                phi = q[0]
        else:  # vertical piece at column p.x <= phi: copy it clamped to the section at phi
            lo, hi = _column_at(cols, phi)
            out.append((phi, _clamp(q[1], lo, hi)))
    return out


def _build(cols, route, w_left, w_right, a, b, left_ray=True):
    """S for one pair of witnesses; ``left_ray=False`` omits the left ray (a broken variant
    the tests use to show that their coverage checks can fail)."""
    (t_l, p_l), (t_r, p_r) = w_left, w_right
    follower = eager_follower(cols, simplify(_window(route, t_l, t_r)))
    end = follower[-1]
    assert end[1] == p_r[1] and p_r[0] <= end[0] <= b, (end, p_r)
    head = [(a, p_l[1])] if left_ray else []
    return simplify(head + follower + [(b, p_r[1])])


def staircase_from_route(ring, route):
    """All staircases of the proof for a covering "rect" route (Fraction points), one per
    choice of witnesses w_L, w_R (taken in time order, in the direction that makes it so):
    a list of point lists.  The theorem: the one with the fewest bends covers and beats R."""
    cols = columns(ring)
    route = simplify(route)
    a = min(p[0] for p in route)
    b = max(p[0] for p in route)
    box_l, box_r = targets(cols, a, b)
    results = []
    for r in (route, route[::-1]):
        lefts, rights = witnesses(r, box_l), witnesses(r, box_r)
        for wl in lefts:
            for wr in rights:
                if wl[0] <= wr[0]:
                    results.append(_build(cols, r, wl, wr, a, b))
    return results


# ------------------------------------------------------------------ the reduced problem


def funnel_ends(cols):
    """(A, B) of docs/theory/rect-float-two-windows.md, Corollary 1: A is the largest x such that the columns left of
    it nest (I_0 in I_1 in ... ), B the smallest x such that the columns right of it nest
    towards the right end.  A route's left end a can watch everything left of it iff a <= A."""
    m = 0
    while m + 1 < len(cols) and cols[m + 1][2] <= cols[m][2] and cols[m][3] <= cols[m + 1][3]:
        m += 1
    k = len(cols) - 1
    r = k
    while r - 1 >= 0 and cols[r - 1][2] <= cols[r][2] and cols[r][3] <= cols[r - 1][3]:
        r -= 1
    return cols[m][1], cols[r][0]


def optimal_rect_float(ring):
    """(bends, length, route) of an optimal covering route under "rect", float variant, by
    Corollary 1: an optimal x-monotone staircase from {A} x I_first to {B} x I_last, found by a
    Dijkstra on (bends, length) over the polygon's coordinate grid."""
    import heapq

    cols = columns(ring)
    first, last = cols[0][2:], cols[-1][2:]
    A, B = funnel_ends(cols)
    if A >= B:  # one vertical segment (or a point) at x = B reaches both bands
        lo = max(first[0], last[0])
        hi = min(first[1], last[1])
        if lo <= hi:
            return 0, Fraction(0), [(B, lo)]
        y0, y1 = (first[1], last[0]) if first[1] < last[0] else (first[0], last[1])
        return 0, abs(y1 - y0), [(B, y0), (B, y1)]
    xs = sorted({c[0] for c in cols} | {cols[-1][1]})
    xs = [x for x in xs if A <= x <= B]
    ys = sorted({v for c in cols for v in c[2:]})
    col_of = {}
    for i in range(len(xs) - 1):
        col_of[i] = next(c for c in cols if c[0] <= xs[i] and xs[i + 1] <= c[1])
    sections = [_column_at(cols, x) for x in xs]
    # state: (i, j, d) with d in {0: none yet, 1: horizontal, 2: up, 3: down}
    heap, best, parent = [], {}, {}
    for j, y in enumerate(ys):
        if first[0] <= y <= first[1]:
            heapq.heappush(heap, (0, Fraction(0), 0, j, 0))
            best[(0, j, 0)] = (0, Fraction(0))
            parent[(0, j, 0)] = None
    goal = None
    while heap:
        nb, nl, i, j, d = heapq.heappop(heap)
        if best.get((i, j, d)) != (nb, nl):
            continue
        if i == len(xs) - 1 and last[0] <= ys[j] <= last[1]:
            goal = (i, j, d)
            break
        moves = []
        if i + 1 < len(xs):
            c = col_of[i]
            if c[2] <= ys[j] <= c[3]:
                moves.append((i + 1, j, 1, xs[i + 1] - xs[i]))
        lo, hi = sections[i]
        if j + 1 < len(ys) and ys[j + 1] <= hi and ys[j] >= lo:
            moves.append((i, j + 1, 2, ys[j + 1] - ys[j]))
        if j >= 1 and ys[j - 1] >= lo and ys[j] <= hi:
            moves.append((i, j - 1, 3, ys[j] - ys[j - 1]))
        for i2, j2, d2, step in moves:
            cost = (nb + (d not in (0, d2)), nl + step)
            key = (i2, j2, d2)
            if key not in best or cost < best[key]:
                best[key] = cost
                parent[key] = (i, j, d)
                heapq.heappush(heap, (cost[0], cost[1], i2, j2, d2))
    assert goal is not None
    pts, key = [], goal
    while key is not None:
        pts.append((xs[key[0]], ys[key[1]]))
        key = parent[key]
    b, length = best[goal]
    return b, length, simplify(pts[::-1])


def optimal_rect_fixed_unimodal(ring, start):
    """(bends, length) of the best route from ``start`` that goes one way, then at most once the
    other way, and reaches the universal end points of Lemma 4: a point (a, h) with h in
    I_first at its leftmost column a <= A, and (b, h') with h' in I_last at its rightmost
    column b >= B.

    This is the fixed-variant analogue of Corollary 1, and it is *false*: the start can force a
    left end a where no cheap universal point exists, and the optimum then watches the left
    columns through their rectangles further right (docs/theory/, "The fixed variant";
    test_normal_form.py keeps the counterexample against the brute force)."""
    import heapq

    cols = columns(ring)
    first, last = cols[0][2:], cols[-1][2:]
    A, B = funnel_ends(cols)
    s = (Fraction(start[0]), Fraction(start[1]))
    xs = sorted({c[0] for c in cols} | {cols[-1][1], s[0]})
    ys = sorted({v for c in cols for v in c[2:]} | {s[1]})
    sections = [_column_at(cols, x) for x in xs]

    def horizontal_ok(i, i2, y):
        lo_x, hi_x = min(xs[i], xs[i2]), max(xs[i], xs[i2])
        c = next(c for c in cols if c[0] <= lo_x and hi_x <= c[1])
        return c[2] <= y <= c[3]

    best_total = None
    for first_dir in (-1, 1):  # the direction of the first horizontal phase
        # state: (i, j, d, phase, flag_first_end); d: 0 none, 1 left, 2 right, 3 up, 4 down
        i0, j0 = xs.index(s[0]), ys.index(s[1])

        def end_flag(phase, i, j):
            x, y = xs[i], ys[j]
            if (phase == 0) == (first_dir == -1):  # at the left end
                return x <= A and first[0] <= y <= first[1]
            return x >= B and last[0] <= y <= last[1]

        start_state = (i0, j0, 0, 0, end_flag(0, i0, j0))
        best = {start_state: (0, Fraction(0))}
        heap = [(0, Fraction(0), start_state)]
        while heap:
            nb, nl, st = heapq.heappop(heap)
            if best.get(st) != (nb, nl):
                continue
            i, j, d, phase, flag = st
            if phase == 1 and flag:
                if best_total is None or (nb, nl) < best_total:
                    best_total = (nb, nl)
                break
            succ = []
            if phase == 0 and flag:  # turn: the first end is reached
                succ.append(((i, j, d, 1, end_flag(1, i, j)), 0, Fraction(0)))
            dir_h = first_dir if phase == 0 else -first_dir
            i2 = i + dir_h
            if 0 <= i2 < len(xs) and horizontal_ok(i, i2, ys[j]):
                nd = 1 if dir_h == -1 else 2
                succ.append(((i2, j, nd, phase, end_flag(phase, i2, j)),
                             int(d not in (0, nd)), abs(xs[i2] - xs[i])))
            lo, hi = sections[i]
            for j2, nd in ((j + 1, 3), (j - 1, 4)):
                if 0 <= j2 < len(ys) and lo <= ys[j2] <= hi and lo <= ys[j] <= hi:
                    # a vertical move keeps a reached end (same column)
                    succ.append(((i, j2, nd, phase, flag or end_flag(phase, i, j2)),
                                 int(d not in (0, nd)), abs(ys[j2] - ys[j])))
            for st2, db, dl in succ:
                cost = (nb + db, nl + dl)
                if st2 not in best or cost < best[st2]:
                    best[st2] = cost
                    heapq.heappush(heap, (cost[0], cost[1], st2))
    return best_total


def fixed_through_boxes(ring, start):
    """(bends, length) of the best route from ``start`` that meets both *universal boxes*,
    U_L = [x_min, A] x I_first and U_R = [B, x_max] x I_last (A, B of Corollary 1).

    Every point of U_L lies in every left rectangle of Lemma 1 whatever the route's extent (the
    columns left of A nest, so I_first lies in each of them and X_j >= A), and U_L lies in P;
    likewise U_R. So such a route covers, and this is an upper bound for the fixed optimum. It
    is *not* always the optimum (test_normal_form.py keeps a counterexample): the optimum may
    watch the right columns through different rectangles at different points. Dijkstra on
    (grid point, direction, met U_L, met U_R) over the polygon's coordinates and the start's."""
    import heapq

    cols = columns(ring)
    first, last = cols[0][2:], cols[-1][2:]
    A, B = funnel_ends(cols)
    s = (Fraction(start[0]), Fraction(start[1]))
    xs = sorted({c[0] for c in cols} | {cols[-1][1], s[0]})
    ys = sorted({v for c in cols for v in c[2:]} | {s[1]})
    sections = [_column_at(cols, x) for x in xs]

    def horizontal_ok(i, i2, y):
        c = next(c for c in cols if c[0] <= xs[i] and xs[i2] <= c[1])
        return c[2] <= y <= c[3]

    def met(i, j, left, right):
        x, y = xs[i], ys[j]
        return (left or (x <= A and first[0] <= y <= first[1]),
                right or (x >= B and last[0] <= y <= last[1]))

    i0, j0 = xs.index(s[0]), ys.index(s[1])
    state = (i0, j0, 0) + met(i0, j0, False, False)
    best = {state: (0, Fraction(0))}
    heap = [(0, Fraction(0), state)]
    while heap:
        bends, length, state = heapq.heappop(heap)
        if best[state] != (bends, length):
            continue
        i, j, d, left, right = state
        if left and right:
            return bends, length
        lo, hi = sections[i]
        moves = []  # (i2, j2, direction 1..4 = right, left, up, down, distance)
        if i + 1 < len(xs) and horizontal_ok(i, i + 1, ys[j]):
            moves.append((i + 1, j, 1, xs[i + 1] - xs[i]))
        if i >= 1 and horizontal_ok(i - 1, i, ys[j]):
            moves.append((i - 1, j, 2, xs[i] - xs[i - 1]))
        if j + 1 < len(ys) and lo <= ys[j] and ys[j + 1] <= hi:
            moves.append((i, j + 1, 3, ys[j + 1] - ys[j]))
        if j >= 1 and lo <= ys[j - 1] and ys[j] <= hi:
            moves.append((i, j - 1, 4, ys[j] - ys[j - 1]))
        for i2, j2, d2, step in moves:
            key = (i2, j2, d2) + met(i2, j2, left, right)
            cost = (bends + (d not in (0, d2)), length + step)
            if key not in best or cost < best[key]:
                best[key] = cost
                heapq.heappush(heap, (cost[0], cost[1], key))
    raise AssertionError("the boxes are always reachable inside P")


# ------------------------------------------------------ the fixed variant (checked, not proved)


def _mirror_points(pts):
    return [(-x, y) for x, y in pts]


def _mirror_columns(cols):
    return [(-x1, -x0, l, u) for x0, x1, l, u in reversed(cols)]


def lazy_left_follower(cols, path):
    """The eager follower of the path mirrored in x: its column is the smallest x so far."""
    return _mirror_points(eager_follower(_mirror_columns(cols), _mirror_points(path)))


def _first_time_at(route, x):
    for i, (p, q) in enumerate(zip(route, route[1:])):
        if p[0] == x:
            return (i, Fraction(0))
        if q[0] == x:
            return (i, Fraction(1))
    raise ValueError("the route never reaches x")  # pragma: no cover - x is the route's extreme


def _unimodal_candidates_one_side(cols, route):
    """Candidates that first run to the left end (see unimodal_from_route)."""
    a = min(p[0] for p in route)
    b = max(p[0] for p in route)
    box_l, box_r = targets(cols, a, b)
    alpha = _first_time_at(route, a)
    end = (len(route) - 2, Fraction(1))
    head = lazy_left_follower(cols, simplify(_window(route, (0, Fraction(0)), alpha)))
    out = [simplify(head + eager_follower(cols, simplify(_window(route, alpha, end))))]
    for t_l, p_l in witnesses(route, box_l):
        for t_r, p_r in witnesses(route, box_r):
            if t_l > t_r:
                continue
            tail = eager_follower(cols, simplify(_window(route, t_l, t_r))) + [(b, p_r[1])]
            if t_l < alpha:  # run left along R until w_L, then along its left ray to x = a
                head = lazy_left_follower(cols, simplify(_window(route, (0, Fraction(0)), t_l)))
            out.append(simplify(head + [(a, p_l[1])] + tail))
    return out


def unimodal_from_route(ring, route):
    """x-unimodal routes from the covering route's first point, for the fixed variant.

    Running first to the left end: (1) the lazy left follower of R up to its first visit to
    x = a, then the eager follower of the rest; (2) for witnesses w_L, w_R in time order: the
    left follower up to x = a (or up to w_L and then along w_L's left ray), a vertical at x = a to
    the universal height h_L, w_L's left ray, the eager follower from w_L to w_R, and w_R's right
    ray to the universal point (b, h_R).  The same mirrored for running first to the right.
    Conjecture 2 of docs/theory/: one of them covers and is no worse than R."""
    cols = columns(ring)
    route = simplify(route)
    if len(route) == 1:
        return [route]
    out = _unimodal_candidates_one_side(cols, route)
    mirrored = _unimodal_candidates_one_side(_mirror_columns(cols), _mirror_points(route))
    return out + [_mirror_points(c) for c in mirrored]


# ------------------------------------------ "axis", float variant: switch staircases (Lemma 8)


def _lazy_to(cols, path, lam):
    """The lazy follower of a polyline whose column ends at lam <= path[-1].x (the smallest x
    still to come after it): the eager follower of the reversed path mirrored in x."""
    mirrored = _mirror_points(path[::-1])
    return _mirror_points(_eager_from(_mirror_columns(cols), mirrored, -lam))[::-1]


def switch_staircases(ring, route):
    """The switch staircases of a route (docs/theory/switch-staircases.md, Lemma 8), as point lists.

    For the route R in either direction and a vertex R(tau) such that the horizontal segment at
    height y(tau) from lambda = min{x(t) : t >= tau} to phi = max{x(t) : t <= tau} lies in P:
    the lazy follower of R up to tau, that segment, and the eager follower of R from tau.
    Lemma 8: each lies in P, is x-monotone with R's x-extent, and has no more bends and no more
    length than R. Whether one of them covers under "axis" is what is only measured."""
    cols = columns(ring)
    route = simplify(route)
    out = []
    for r in (route, route[::-1]):
        for k in range(len(r)):
            lam = min(p[0] for p in r[k:])
            phi = max(p[0] for p in r[:k + 1])
            if _in_k(cols, lam, phi, [r[k][1]]):
                head, tail = _lazy_to(cols, r[:k + 1], lam), _eager_from(cols, r[k:], phi)
                out.append(simplify(head + tail))
    return out
