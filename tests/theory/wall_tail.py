"""Theorem 4 of docs/theory/ ("axis", a start on the leftmost wall) as a plain programme.

Lemma 7 makes the optimum from a start s on the leftmost wall a staircase going right, to some
end b. Theorem 4 says what that staircase looks like: a *chain route* (a free staircase from s
that only has to stay in P) followed by one of three tails, all of them priced by the chain
route's bends and length at one column:

(i)   the chain route arrives at b at height z; at x = b a vertical path visits r0 and r1, the
      ends of R_b = [r0, r1] (the interval of the column right of b): one vertical if z is not
      strictly inside R_b, else a U-turn;
(ii)  the chain route's last change is at a boundary x_j < b with r0 in J(x_j) = K(x_j, b) ∩ R_b,
      upwards from a height w <= r0 to a height z of J(x_j); it runs flat to b, then climbs
      at x = b to r1 (nothing if z = r1);
(iii) (ii) upside down.

For b = x_max nothing is left to watch; for b = x_min the route is a vertical path at x_min.
This module prices every candidate with an exact chain programme over the grid of polygon
heights (O(k h^2), Fractions), not with Theorem 2's entries: it checks the theorem, not the
linear algorithm. tests/theory/test_wall_tail.py compares it with the (x, z, lo, hi) programme of
tests/theory/wall_staircase.py and with the exact brute force. Standard library only.
"""

from __future__ import annotations

from fractions import Fraction

from tests.theory.end_constraints import _corridor, columns

__all__ = ["best_from_wall_by_tails"]

INF = (10**9, Fraction(0))


def _add(cost, bends, length):
    return (cost[0] + bends, cost[1] + length)


def _chain_costs(cols, ys, s_y):
    """f[t][z]: the best (bends, length) of a chain route from (x_min, s_y) that crosses
    column t at height ys[z] (None where ys[z] is not in I_t); the route's horizontal length
    is left out (it is x_t+1 - x_min for every route). A change of height at the left end of
    column t costs 2 bends, 1 at t = 0 (the route then starts with that vertical)."""
    f = []
    prev = {s_y: (0, Fraction(0))}  # the start as a column holding one height
    for t, (_, _, l, u) in enumerate(cols):
        step = 1 if t == 0 else 2
        row = {}
        for z in ys:
            if not l <= z <= u:
                continue
            best = prev.get(z, INF)
            for w, c in prev.items():
                if w != z:
                    best = min(best, _add(c, step, abs(z - w)))
            row[z] = best
        f.append(row)
        prev = row
    return f


def _sweep(z, r0, r1):
    """(bends, length) of the cheapest vertical path at x = b from z visiting r0 and r1, after
    arriving horizontally."""
    if z <= r0:
        return (1, r1 - z)
    if z >= r1:
        return (1, z - r0)
    return (2, (r1 - r0) + min(r1 - z, z - r0))


def _nests_right_of(cols, c):
    return all(cols[i + 1][2] >= cols[i][2] and cols[i + 1][3] <= cols[i][3]
               for i in range(c, len(cols) - 1))


def _leftmost_sweep_boundary(cols, c):
    """j_R: the smallest j such that the rectangle [x_j, x_c] x I_c lies in P (every column
    j..c-1 holds I_c)."""
    _, _, r0, r1 = cols[c]
    j = c
    while j > 0 and cols[j - 1][2] <= r0 and r1 <= cols[j - 1][3]:
        j -= 1
    return j


def _full_sweep_tail(cols, f, c, s_y):
    """Tail (ii): the last change of height is at x_j, j = j_R(c) < c, and passes all of
    R_b = I_c, from w <= r0 up to r1 or from w >= r1 down to r0; then flat to b = x_c."""
    _, _, r0, r1 = cols[c]
    j = _leftmost_sweep_boundary(cols, c)
    if j == c:
        return INF
    sources = {s_y: (0, Fraction(0))} if j == 0 else f[j - 1]
    step = 1 if j == 0 else 2
    best = INF
    for w, cw in sources.items():
        if w <= r0:
            best = min(best, _add(cw, step, r1 - w))
        if w >= r1:
            best = min(best, _add(cw, step, w - r0))
    return best


def best_from_wall_by_tails(ring, start):
    """(bends, length) of the best covering route under "axis" from ``start`` on the leftmost
    wall, by Theorem 4's candidates over every end b."""
    cols = columns(ring)
    s_y = Fraction(start[1])
    x_min, x_max = cols[0][0], cols[-1][1]
    assert Fraction(start[0]) == x_min, "the start must lie on the leftmost wall"
    ys = sorted({v for col in cols for v in col[2:]} | {s_y})
    f = _chain_costs(cols, ys, s_y)
    found = [_add(min(f[-1].values()), 0, x_max - x_min)]  # b = x_max: nothing to watch
    if _nests_right_of(cols, 0):  # b = x_min: a vertical path at x_min through I_0
        _, _, r0, r1 = cols[0]
        if s_y in (r0, r1):
            found.append((0, r1 - r0))
        else:
            found.append((1, (r1 - r0) + min(r1 - s_y, s_y - r0)))
    for c in range(1, len(cols)):
        if not _nests_right_of(cols, c):
            continue
        _, _, r0, r1 = cols[c]
        horizontal = cols[c][0] - x_min
        tail_i = min(_add(cost, *_sweep(z, r0, r1)) for z, cost in f[c - 1].items())
        found.append(_add(min(tail_i, _full_sweep_tail(cols, f, c, s_y)), 0, horizontal))
    return min(found)
