"""Lemma 8 of docs/theory/ ("axis", float variant): switch staircases, checked exactly.

From a covering route R and a vertex R(tau) where the horizontal segment at height y(tau) from
lambda = (smallest x still to come) to phi = (largest x reached so far) lies in P,
tests/theory/normal_form.py builds the switch staircase: the lazy follower of R up to tau, that
segment, the eager follower from tau. Lemma 8 says every switch staircase lies in P, is
x-monotone with R's x-extent, and has no more bends and no more length than R. That is checked
here on random covering "axis" routes (U-turns included).

Lemma 8 would have proved Conjecture 3 (some optimal "axis" route is a staircase; it is now
Theorem 6, proved another way) if some switch staircase of every covering route covered. That
is only measured (at least 99 % of the routes here), and it is false in general: the second
test keeps a route none of whose switch staircases covers, although the polygon's optimum is a
staircase.

The third test measures the strong form of Conjecture 3, which is still open, directly: for
every covering route, the shortest covering staircase with at most as many bends
(tests/theory/staircase_dp.py, with a bend budget) is no longer.
"""

from __future__ import annotations

import random
from fractions import Fraction as Fr

import orthowatch  # only the polygon generator

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum, route_bends, route_length
from tests.support.sweep import FULL
from tests.theory.end_constraints import (
    as_fraction_ring, columns, covers_by_end_constraints, inside)
from tests.theory.normal_form import simplify, switch_staircases
from tests.theory.random_routes import random_route
from tests.theory.staircase_dp import best_staircase_axis

N_POLYGONS = 600 if FULL else 150


def _covering_axis_routes(seed):
    rng = random.Random(seed)
    for i in range(N_POLYGONS):
        P = orthowatch.generate(slabs=1 + i % 8, seed=9100 + i).tolist()
        ring = as_fraction_ring(P)
        cols = columns(ring)
        for _ in range(20):
            R = random_route(rng, ring, cols, rng.randint(0, 12))
            R = simplify([(Fr(x), Fr(y)) for x, y in R])
            if covers_by_end_constraints(ring, R, "axis"):
                yield P, ring, cols, R


def test_lemma_8_switch_staircases_keep_bends_and_length():
    routes = staircases = with_a_cover = 0
    for P, ring, cols, R in _covering_axis_routes(5):
        bends, length = route_bends(R), route_length(R)
        a, b = min(p[0] for p in R), max(p[0] for p in R)
        candidates = switch_staircases(ring, R)
        for S in candidates:
            xs = [p[0] for p in S]
            assert inside(cols, S), (P, R, S)
            assert xs == sorted(xs) and (xs[0], xs[-1]) == (a, b), (P, R, S)
            assert route_bends(S) <= bends and route_length(S) <= length, (P, R, S)
        covering = next((S for S in candidates if covers_by_end_constraints(ring, S, "axis")),
                        None)
        if covering is not None:
            assert covers(P, covering, "axis"), (P, R, covering)  # the independent checker
            with_a_cover += 1
        routes += 1
        staircases += len(candidates)
    assert routes >= (4000 if FULL else 1000), routes
    assert staircases >= 4 * routes, staircases
    assert with_a_cover >= 0.99 * routes, (with_a_cover, routes)


def test_switch_staircases_do_not_always_cover():
    """R watches the rightmost column's low heights [1, 4) from x = 6.5 and x = 8 before it runs
    to the left end, and its high heights (5, 6] from x = 8 after: every switch staircase moves
    one of the two to the wrong end. The optimum is still a staircase: one horizontal segment
    across P at height 4.5 (0 bends, against R's 8)."""
    P = [(-3, 4), (5, 4), (5, 1), (10, 1), (10, 6), (8, 6), (8, 5), (3, 5), (3, 6), (2, 6),
         (2, 5), (0, 5), (0, 6), (-3, 6)]
    R = [(Fr(x), Fr(y)) for x, y in [
        (6.5, 1), (6.5, 2.5), (8, 2.5), (8, 4.5), (-3, 4.5), (-3, 5.5), (-1.5, 5.5), (-1.5, 4.5),
        (8, 4.5), (8, 6)]]
    assert covers(P, R, "axis")
    candidates = switch_staircases(as_fraction_ring(P), R)
    assert len(candidates) >= 4
    assert not any(covers(P, S, "axis") for S in candidates)
    bends, length, best = optimum(P, "axis")
    xs = [p[0] for p in best]
    assert xs == sorted(xs) or xs == sorted(xs, reverse=True)
    assert (bends, route_bends(R)) == (0, 8)


def test_every_covering_route_has_a_staircase_no_worse():
    """By hand: all of 1,120 routes here and 2,533 more on column polygons of up to 8 columns
    (tests/support/columns.py)."""
    routes, cheaper, budget = 0, 0, {}
    for P, ring, cols, R in _covering_axis_routes(5):
        bends, length = route_bends(R), route_length(R)
        key = (tuple(map(tuple, P)), bends)
        if key not in budget:
            budget[key] = best_staircase_axis(ring, max_bends=bends)
        found = budget[key]
        assert found is not None and found[1] <= length, (P, R, found)
        assert found[0] <= bends and covers(P, found[2], "axis"), (P, R, found)
        cheaper += found[:2] < (bends, length)
        routes += 1
        if routes == (1200 if FULL else 250):
            break
    assert cheaper >= routes // 2, (cheaper, routes)
