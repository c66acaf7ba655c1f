"""Theorem 6 of docs/theory/: every optimal route of the float variant under "axis" is an
x-monotone staircase.

The exact brute force (tests/oracles/brute_optimal.py) is run twice per polygon: once over all routes,
and once over the routes that are *not* x-monotone (its ``accept`` predicate), with the
optimum's bends as the budget. Theorem 6 says the second search finds nothing as good: either no
such route covers within the budget, or it is longer. Its visits are canonical (fewest reversals
for their interval), and an optimal route's visits already are, so a non-monotone optimum would
show up as a non-monotone canonical route.

The search over non-monotone routes can find them: with two more bends it returns covering
non-monotone routes, and in the fixed variant it returns the comb's optimum of
route-facts.md (fact 1), which runs left and then right.
"""

from __future__ import annotations

import logging

import orthowatch  # only the polygon generator

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum, route_bends, route_length
from tests.support.columns import column_polygon
from tests.support.sweep import FULL

N_POLYGONS = 1200 if FULL else 200
log = logging.getLogger(__name__)

COMB = [(0, 0), (7, 0), (7, 3), (6, 3), (6, 1), (5, 1), (5, 3), (4, 3), (4, 1), (3, 1), (3, 3),
        (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]


def x_monotone(route):
    directions = {(q[0] > p[0]) - (q[0] < p[0])
                  for p, q in zip(route, route[1:]) if p[1] == q[1] and p[0] != q[0]}
    return len(directions) <= 1


def not_x_monotone(route):
    return not x_monotone(route)


def _polygon(i):
    if i % 2:
        return column_polygon(9000 + i, 4 + i % 11)
    return orthowatch.generate(slabs=1 + i % 10, seed=9300 + i).tolist()


def test_no_optimum_turns_back():
    tally = {"polygons": 0, "none within the bends": 0, "longer": 0, "max bends": 0,
             "control found": 0}
    for i in range(N_POLYGONS):
        P = _polygon(i)
        bends, length, route = optimum(P, "axis")
        assert x_monotone(route), (P, route)
        tally["polygons"] += 1
        tally["max bends"] = max(tally["max bends"], bends)
        try:
            b2, l2, R2 = optimum(P, "axis", max_bends=bends, accept=not_x_monotone)
        except ValueError:
            tally["none within the bends"] += 1
        else:
            assert not x_monotone(R2) and b2 == bends and l2 > length, (P, route, R2)
            tally["longer"] += 1
        if i % 4 == 0:  # the control: with two more bends, non-monotone routes do cover
            b3, l3, R3 = optimum(P, "axis", max_bends=bends + 2, accept=not_x_monotone)
            assert not x_monotone(R3) and covers(P, R3, "axis"), (P, R3)
            assert route_bends(R3) == b3 and route_length(R3) == l3
            assert (b3, l3) > (bends, length), (P, route, R3)
            tally["control found"] += 1
    log.info("Theorem 6 against the brute force: %s", tally)
    assert tally["max bends"] >= 5, tally
    assert tally["control found"] == (N_POLYGONS + 3) // 4, tally


def test_the_restricted_search_finds_a_route_that_turns_back():
    """In the fixed variant the comb's optimum runs left, then right (route-facts.md, fact 1):
    the search over routes that are not x-monotone returns it."""
    full = optimum(COMB, "axis", start=(1, 1))
    turning = optimum(COMB, "axis", start=(1, 1), accept=not_x_monotone)
    assert full[:2] == turning[:2] == (1, 8)
    assert not x_monotone(turning[2]) and covers(COMB, turning[2], "axis")
    assert optimum(COMB, "axis", start=(1, 1), accept=x_monotone)[:2] > (1, 8)
