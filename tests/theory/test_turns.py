"""Lemma 9 of docs/theory/ ("axis", float variant): the turns of an optimal route, checked.

A *right turn* of a route is a maximal part Q of it on one line x = m (a vertical path, or a
single point for a horizontal U-turn) between a horizontal segment arriving from the left and one
leaving to the left, or at an end of the route with its only horizontal neighbour to the left.
Lemma 9: if Q's heights all lie in the interval of the column just left of m, and x = m is not
the route's only visit to its right end b, then moving Q left by a small eps (and shortening its
horizontal neighbours) keeps the route in P, keeps it covering and keeps its bends, and makes it
shorter. Left turns are the mirror image. So an optimal route turns only at its ends' single
visits or through an *excursion* out of that interval, and an optimal route without excursions
is a staircase.

Checked on random covering "axis" routes (U-turns included): every movable turn is moved and the
result is compared with the original by the independent end-constraint test (Lemma 2) and the
brute-force coverage checker. Moving an excursion the same way breaks the route on some of them,
so the condition matters.
"""

from __future__ import annotations

import logging
import random
from fractions import Fraction as Fr

import orthowatch  # only the polygon generator

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import route_bends, route_length
from tests.support.sweep import FULL
from tests.theory.end_constraints import (
    as_fraction_ring, columns, covers_by_end_constraints, inside)
from tests.theory.normal_form import simplify
from tests.theory.random_routes import random_route

N_POLYGONS = 600 if FULL else 150
log = logging.getLogger(__name__)


def turns(route):
    """(first, last, side) for every turn: route[first..last] is Q, side +1 for a right turn
    (the neighbours lie to the left), -1 for a left turn."""
    n = len(route)
    runs, i = [], 0
    while i < n:  # maximal runs of points on one vertical line joined by vertical segments
        j = i
        while j + 1 < n and route[j + 1][0] == route[i][0]:
            j += 1
        runs.append((i, j))
        i = j + 1
    out = []
    for first, last in runs:
        m = route[first][0]
        sides = {(route[k][0] > m) - (route[k][0] < m) for k in (first - 1, last + 1) if 0 <= k < n}
        if len(sides) == 1 and 0 not in sides:
            out.append((first, last, -sides.pop()))
    return out


def interval_beside(cols, m, side):
    """The interval of the column just left (side +1) or right (side -1) of x = m."""
    for x0, x1, lo, hi in cols:
        if (x0 < m <= x1) if side > 0 else (x0 <= m < x1):
            return lo, hi
    return None


def moved(route, first, last, side, cols):
    """The route with Q moved inwards by eps, and eps; None if the neighbours leave no room."""
    m = route[first][0]
    room = [abs(route[k][0] - m) for k in (first - 1, last + 1) if 0 <= k < len(route)]
    edges = [x for x0, x1, _, _ in cols for x in (x0, x1) if (x < m if side > 0 else x > m)]
    if not edges or not room:
        return None
    eps = min(room + [abs(m - (max(edges) if side > 0 else min(edges)))]) / 2
    new = [(x - side * eps, y) if first <= k <= last else (x, y) for k, (x, y) in enumerate(route)]
    return new, eps


def _routes(seed):
    rng = random.Random(seed)
    for i in range(N_POLYGONS):
        P = orthowatch.generate(slabs=1 + i % 8, seed=9300 + i).tolist()
        ring = as_fraction_ring(P)
        cols = columns(ring)
        for _ in range(20):
            R = random_route(rng, ring, cols, rng.randint(1, 12))
            R = simplify([(Fr(x), Fr(y)) for x, y in R])
            if len(R) >= 2 and covers_by_end_constraints(ring, R, "axis"):
                yield P, ring, cols, R


def test_lemma_9_movable_turns_move_inwards():
    tally = {"moved": 0, "excursion": 0, "single visit": 0, "excursion broke": 0}
    for P, ring, cols, R in _routes(7):
        a, b = min(p[0] for p in R), max(p[0] for p in R)
        for first, last, side in turns(R):
            m = R[first][0]
            far = b if side > 0 else a
            single = m == far and all(p[0] != far for k, p in enumerate(R)
                                            if not first <= k <= last)
            iv = interval_beside(cols, m, side)
            heights = [p[1] for p in R[first:last + 1]]
            inside_iv = iv is not None and all(iv[0] <= y <= iv[1] for y in heights)
            shift = moved(R, first, last, side, cols)
            if shift is None:
                continue
            S, eps = shift
            if single:
                tally["single visit"] += 1
                continue
            if not inside_iv:
                tally["excursion"] += 1
                tally["excursion broke"] += not (inside(cols, S)
                                                 and covers_by_end_constraints(ring, S, "axis"))
                continue
            ends = sum(1 for k in (first - 1, last + 1) if 0 <= k < len(R))
            assert inside(cols, S), (P, R, S)
            assert covers_by_end_constraints(ring, S, "axis"), (P, R, S)
            assert covers(P, S, "axis"), (P, R, S)
            assert route_bends(S) == route_bends(R), (P, R, S)
            assert route_length(S) == route_length(R) - ends * eps, (P, R, S)
            tally["moved"] += 1
    log.info("Lemma 9 on random covering routes: %s", tally)
    assert tally["moved"] >= (8000 if FULL else 2000), tally
    assert tally["single visit"] >= 500, tally
    # moved the same way, an excursion leaves P or stops covering (by hand: 37 of 37)
    assert tally["excursion"] >= 20 and tally["excursion broke"] >= 20, tally
