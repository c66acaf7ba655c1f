"""The float variant under "axis" as Theorem 4's shape on both ends (docs/theory/,
Conjecture 4): a head, a chain route, a tail, or one of three overlap forms.

Checked, not proved. For ends a <= b (the columns left of a nest towards it, those right of b
nest away from it), L = [l0, l1] is the interval of the column left of a and R = [r0, r1] that
of the column right of b (absent at x_min and x_max). The candidates are staircases from a to b:

- *heads*: a vertical path at x = a through L, then the chain (the mirror image of tail (i)); or
  a flat run from a at l1 (l0) to the largest x_j with [a, x_j] x L in P, then a change there
  through all of L (the mirror image of tail (ii)); or, at a = x_min, a free start;
- *tails*: Theorem 4's (i) and (ii) (the latter at every boundary where [x_j, b] x R lies in P);
  at b = x_max, nothing;
- *overlaps*: when [a, b] x L lies in P, a free start and one sweep at b through the hull of L
  and R; when [a, b] x R lies in P, one sweep at a through that hull and a free end; a single
  vertical at some x_j through the hull, with [a, x_j] x L and [x_j, b] x R in P; and a = b,
  one vertical segment;
- with ``splits=True`` (Conjecture 4'; Conjecture 4 is false without them), the *split* forms:
  a vertical path at a and a sweep at b share the watching of L (or of R), when part of it
  stays watched across [a, b].

The chain is priced by a plain programme over every polygon height (Fractions, O(k h^2) per
head). tests/theory/test_float_axis_tails.py compares the result with the exact brute force and with
the staircase programme of tests/theory/staircase_dp.py. Standard library only.
"""

from __future__ import annotations

from fractions import Fraction

from tests.theory.end_constraints import columns

__all__ = ["best_float_axis_by_tails"]

INF = (10**9, Fraction(0))


def _add(cost, bends, length):
    return (cost[0] + bends, cost[1] + length)


def _sweep(z, lo, hi):
    """The cheapest vertical path from z (after or before a horizontal run) visiting lo and hi."""
    if z <= lo:
        return (1, hi - z)
    if z >= hi:
        return (1, z - lo)
    return (2, (hi - lo) + min(hi - z, z - lo))


def _holds(cols, interval, j0, j1):
    """Do columns j0..j1-1 all hold the interval (the rectangle over them lies in P)?"""
    return all(cols[t][2] <= interval[0] and interval[1] <= cols[t][3] for t in range(j0, j1))


def _nests_towards(cols, i):
    """Columns 0..i-1 nest, each inside the next (a = x_i can be a left end)."""
    return all(cols[t + 1][2] <= cols[t][2] and cols[t + 1][3] >= cols[t][3] for t in range(i - 1))


def _nests_away(cols, c):
    return all(cols[t + 1][2] >= cols[t][2] and cols[t + 1][3] <= cols[t][3]
               for t in range(c, len(cols) - 1))


def _chain(cols, ys, init, i, c):
    """The best (bends, vertical length) per height of chain routes over columns i..c-1 that
    start in column i with cost ``init[z]`` at height z; one dict per column."""
    out = []
    for t in range(i, c):
        l, u = cols[t][2], cols[t][3]
        if t == i:
            row = {z: v for z, v in init.items() if l <= z <= u}
        else:
            prev = out[-1]
            row = {}
            for z in ys:
                if l <= z <= u:
                    row[z] = min([prev.get(z, INF)] + [_add(cw, 2, abs(z - w))
                                                      for w, cw in prev.items() if w != z])
        out.append(row)
    return out


def _through(w, lo, hi):
    """A change at one boundary from w that passes all of [lo, hi] (w outside it), or None."""
    if w <= lo:
        return (2, hi - w)
    if w >= hi:
        return (2, w - lo)
    return None


def _heads(cols, ys, i, c, L):
    """(first column, start costs) of every head for the left end a = x_i."""
    if L is None:
        return [(i, {z: (0, Fraction(0)) for z in ys})]
    out = [(i, {z: _sweep(z, *L) for z in ys})]
    j = i
    while j < c and _holds(cols, L, j, j + 1):
        j += 1
    if i < j < c:  # a flat run at l1 or l0 from a to x_j, then a change through L
        start = {}
        for w in ys:
            cost = _through(w, *L)
            if cost is not None:
                start[w] = cost
        out.append((j, start))
    return out


def _tails(cols, f, s0, c, R):
    """The best head-and-chain route (chain costs f over columns s0..c-1) finished by a tail."""
    last = f[-1]
    if R is None:
        return min(last.values(), default=INF)
    best = min((_add(v, *_sweep(z, *R)) for z, v in last.items()), default=INF)
    for j in range(s0 + 1, c):  # tail (ii): the last change passes all of R
        if _holds(cols, R, j, c):
            for w, cw in f[j - 1 - s0].items():
                cost = _through(w, *R)
                if cost is not None:
                    best = min(best, _add(cw, *cost))
    return best


def _overlaps(cols, ys, i, c, L, R):
    """The overlap forms: one sweep through the hull of L and R at b, at a, or in between."""
    lo, hi = min(L[0], R[0]), max(L[1], R[1])
    free = {z: (0, Fraction(0)) for z in ys}
    best = INF
    if _holds(cols, L, i, c):  # L watched from b
        f = _chain(cols, ys, free, i, c)
        best = min([best] + [_add(v, *_sweep(z, lo, hi)) for z, v in f[-1].items()])
    if _holds(cols, R, i, c):  # R watched from a
        f = _chain(cols, ys, {z: _sweep(z, lo, hi) for z in ys}, i, c)
        best = min([best] + list(f[-1].values()))
    for j in range(i + 1, c):  # one vertical at x_j through the hull
        if _holds(cols, L, i, j) and _holds(cols, R, j, c):
            for w, cw in _chain(cols, ys, free, i, j)[-1].items():
                cost = _through(w, lo, hi)
                if cost is not None:
                    best = min(best, _add(cw, *cost))
    return best


def _hull(*intervals):
    present = [iv for iv in intervals if iv is not None]
    return min(iv[0] for iv in present), max(iv[1] for iv in present)


def _splits(cols, ys, i, c, L, R):
    """The split forms: a vertical path at a and one at b share the watching. The part of L
    (R) that stays watched across [a, b] is K(a, b) ∩ L (∩ R); when it holds an end of L (R),
    the sweep at the far end may take that end up to some height m, and the near end's vertical
    passes the rest."""
    K = (max(cols[t][2] for t in range(i, c)), min(cols[t][3] for t in range(i, c)))
    forms = []  # (heights the vertical at a passes, heights the sweep at b passes)
    for near, far, at_b in ((L, R, True), (R, L, False)):
        if near is None:
            continue
        lo, hi = max(near[0], K[0]), min(near[1], K[1])
        if lo > hi:
            continue
        for m in ys:
            if not lo <= m <= hi:
                continue
            shares = []
            if hi == near[1]:  # the top of `near` is watched from the far end as well
                shares.append(((near[0], m), (m, near[1])))
            if lo == near[0]:  # the bottom
                shares.append(((m, near[1]), (near[0], m)))
            for kept, moved in shares:
                forms.append((kept, _hull(far, moved)) if at_b else (_hull(far, moved), kept))
    best = INF
    for head, tail in forms:
        f = _chain(cols, ys, {z: _sweep(z, *head) for z in ys}, i, c)
        best = min([best] + [_add(v, *_sweep(z, *tail)) for z, v in f[-1].items()])
    return best


def best_float_axis_by_tails(ring, overlaps=True, splits=False):
    """(bends, length) of the best candidate over all ends; ``overlaps=False`` leaves the overlap
    forms out (the tests show they are needed); ``splits=True`` adds the split forms
    (Conjecture 4' of docs/theory/)."""
    cols = columns(ring)
    k = len(cols)
    xs = [col[0] for col in cols] + [cols[-1][1]]
    ys = sorted({v for col in cols for v in col[2:]})
    best = INF
    for i in range(k + 1):
        if not _nests_towards(cols, i):
            continue
        L = cols[i - 1][2:] if i >= 1 else None
        for c in range(i, k + 1):
            if c < k and not _nests_away(cols, c):
                continue
            R = cols[c][2:] if c < k else None
            if i == c:  # one vertical segment at x_i through both intervals
                hs = [v for iv in (L, R) if iv for v in iv]
                best = min(best, (0, max(hs) - min(hs)))
                continue
            found = INF
            for s0, start in _heads(cols, ys, i, c, L):
                f = _chain(cols, ys, start, s0, c)
                if f:
                    found = min(found, _tails(cols, f, s0, c, R))
            if overlaps and L is not None and R is not None:
                found = min(found, _overlaps(cols, ys, i, c, L, R))
            if splits:
                found = min(found, _splits(cols, ys, i, c, L, R))
            best = min(best, _add(found, 0, xs[c] - xs[i]))
    return best
