"""Lemma 10 of docs/theory/ ("axis", float variant): a route with the fewest bends leaves the
follower of Theorem 1 no slack.

A *lean* route covers P under "axis" with the fewest bends k*; by Theorem 5, k* is also the
"rect" minimum, so the C++ "rect" optimum gives it. Take any witnesses w_L in T_L and w_R in T_R
(Theorem 1's target boxes) and traverse the route so that w_L comes first. Lemma 10 says, for a
lean route:

- every vertical segment is ridden by the eager follower on the window between the witnesses,
  so it overlaps that window in more than a point;
- every leftward segment ends on x = a or starts on x = b, and there are at most two.

Checked for every pair of candidate witnesses (the ends of each segment's intersection with the
boxes) on random covering routes with exactly k* bends (U-turns included) and on brute-force
optima. Covering routes with more bends break the same check on most samples, so it can fail.
"""

from __future__ import annotations

import logging
import random
from fractions import Fraction as Fr

import orthowatch  # the polygon generator and the "rect" optimum's bends

from tests.oracles.brute_optimal import optimum, route_bends
from tests.support.columns import column_polygon
from tests.support.sweep import FULL
from tests.theory.end_constraints import as_fraction_ring, columns, covers_by_end_constraints
from tests.theory.normal_form import simplify, targets, witnesses
from tests.theory.random_routes import random_route

N_POLYGONS = 1200 if FULL else 240
ROUTES_PER_POLYGON = 300
log = logging.getLogger(__name__)


def _reversed_time(time, segments):
    """The time (segment index, parameter) of the same point on the reversed route."""
    index, parameter = time
    return segments - 1 - index, 1 - parameter


def _overlaps_window(i, start, end):
    """Does segment i meet the window [start, end] in more than a point?"""
    after_start = i > start[0] or (i == start[0] and start[1] < 1)
    before_end = i < end[0] or (i == end[0] and end[1] > 0)
    return after_start and before_end


def lemma_10_violations(cols, route):
    """(violations, pairs, reversed pairs) of Lemma 10's two consequences over every pair of
    candidate witnesses of a covering route with x-extent [a, b], a < b."""
    a, b = min(p[0] for p in route), max(p[0] for p in route)
    box_left, box_right = targets(cols, a, b)
    segments = len(route) - 1
    violations, pairs, reversed_pairs = [], 0, 0
    for t_left, _ in witnesses(route, box_left):
        for t_right, _ in witnesses(route, box_right):
            pairs += 1
            path, start, end = route, t_left, t_right
            if t_left > t_right:  # traverse the other way, so that w_L comes first
                reversed_pairs += 1
                path = route[::-1]
                start = _reversed_time(t_left, segments)
                end = _reversed_time(t_right, segments)
            leftward = 0
            for i, (p, q) in enumerate(zip(path, path[1:])):
                if p[0] == q[0] and not _overlaps_window(i, start, end):
                    violations.append(("vertical segment outside the window", path, i))
                if p[1] == q[1] and q[0] < p[0]:
                    leftward += 1
                    if q[0] != a and p[0] != b:
                        violations.append(("leftward segment touching neither end", path, i))
            if leftward > 2:
                violations.append(("more than two leftward segments", path, leftward))
    return violations, pairs, reversed_pairs


def _is_staircase(route):
    directions = {(q[0] > p[0]) - (q[0] < p[0]) for p, q in zip(route, route[1:]) if p[1] == q[1]}
    return len(directions) <= 1


def _polygon(i):
    if i % 2:
        return column_polygon(5000 + i, 8)
    return orthowatch.generate(slabs=1 + i % 8, seed=7000 + i).tolist()


def test_lemma_10_on_lean_and_on_longer_routes():
    rng = random.Random(10)
    tally = {"lean": 0, "lean pairs": 0, "lean reversed": 0, "lean non-staircase": 0,
             "longer": 0, "longer broke": 0}
    for i in range(N_POLYGONS):
        P = _polygon(i)
        ring = as_fraction_ring(P)
        cols = columns(ring)
        fewest = orthowatch.solve(P, visibility="rect", algorithm="optimal").bends  # Theorem 5
        for n in range(ROUTES_PER_POLYGON):
            extra = 0 if n % 3 else 3  # mostly short enough to be lean, some longer ones
            R = random_route(rng, ring, cols, rng.randint(1, fewest + 1 + extra))
            R = simplify([(Fr(x), Fr(y)) for x, y in R])
            if min(p[0] for p in R) == max(p[0] for p in R):
                continue  # one vertical line (or a point): a staircase, nothing to check
            if not covers_by_end_constraints(ring, R, "axis"):
                continue
            bends = route_bends(R)
            assert bends >= fewest, (P, R)  # Theorem 5: nothing covers with fewer
            violations, pairs, reversed_pairs = lemma_10_violations(cols, R)
            if bends == fewest:
                assert not violations, (P, violations[:3])
                tally["lean"] += 1
                tally["lean pairs"] += pairs
                tally["lean reversed"] += reversed_pairs > 0
                tally["lean non-staircase"] += not _is_staircase(R)
            elif tally["longer"] < 4000:
                tally["longer"] += 1
                tally["longer broke"] += bool(violations)
    log.info("Lemma 10 on random covering routes: %s", tally)
    assert tally["lean"] >= (7000 if FULL else 1500), tally
    # the traversal against the route's own direction occurs (all horizontals leftward there)
    assert tally["lean reversed"] >= tally["lean"] // 10, tally
    # routes with more bends than the fewest break the check on most samples (by hand: 1,679
    # of 1,710), so it can fail
    assert tally["longer broke"] >= tally["longer"] // 2, tally


def test_lemma_10_on_brute_force_optima():
    checked = 0
    for i in range(N_POLYGONS):
        P = _polygon(i)
        cols = columns(as_fraction_ring(P))
        _, _, route = optimum(P, "axis")
        R = simplify([(Fr(x), Fr(y)) for x, y in route])
        if len(R) < 2 or min(p[0] for p in R) == max(p[0] for p in R):
            continue
        violations, pairs, _ = lemma_10_violations(cols, R)
        assert pairs > 0, (P, R)  # a covering route meets both target boxes
        assert not violations, (P, violations[:3])
        checked += 1
    assert checked >= N_POLYGONS // 2, checked
