"""The prototypes of the optimal solver (tests/theory/staircase_dp.py) against the brute force.

The prototypes search restricted route shapes only, using Lemmas 1-3 of docs/theory/: x-monotone
staircases (float variant) and x-unimodal routes from the start (fixed variant). The exact brute
force (tests/oracles/brute_optimal.py) searches every route. Equal bends and equal length on every
polygon is the evidence for the two normal-form conjectures; every prototype route is also
checked with the brute-force coverage checker. CI: 2,000 polygons per model (float) and 200
polygons x 3 starts per model (fixed); the full sweep (ORTHOWATCH_SWEEP=full): 5,000 polygons of
1-10 slabs per model, and 1,000 x 3 starts. The float staircases are also compared on the column
polygons of tests/support/columns.py (wider height ranges, up to 14 columns): 150 ("rect") and 60
("axis") in CI, 1,500 per model in the full sweep.
"""

from __future__ import annotations

import logging
import random
from collections import Counter
from fractions import Fraction as Fr

import pytest

import orthowatch  # only the polygon generator

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum
from tests.support.columns import column_polygon
from tests.support.shapes import PLUS, STAIR, Z_POLY
from tests.support.sweep import FULL
from tests.theory.staircase_dp import best_staircase, best_staircase_axis, best_unimodal_from

log = logging.getLogger(__name__)
SOLVERS = {"rect": best_staircase, "axis": best_staircase_axis}
# slabs [0,1]x[0,2], [1,2]x[0,4], [2,3]x[2.5,4] (the optimal-solver issue's second example)
STEP = [(0, 0), (2, 0), (2, 2.5), (3, 2.5), (3, 4), (1, 4), (1, 2), (0, 2)]


def polygons():
    if FULL:
        return [orthowatch.generate(slabs=1 + i % 10, seed=100000 + i).tolist()
                for i in range(5000)]
    return [orthowatch.generate(slabs=1 + i % 8, seed=200000 + i).tolist() for i in range(2000)]


@pytest.mark.parametrize("visibility", ["rect", "axis"])
def test_staircases_reach_the_optimum(visibility):
    by_bends = Counter()
    for P in polygons():
        bends, length, route = SOLVERS[visibility](P)
        assert covers(P, route, visibility), (P, route)
        best = optimum(P, visibility)
        assert (bends, length) == best[:2], (P, route, best)
        by_bends[bends] += 1
    log.info("staircase == brute-force optimum, %s: optimal bends %s", visibility,
             dict(sorted(by_bends.items())))
    assert len(by_bends) >= 4  # the set is not all trivial


@pytest.mark.parametrize("visibility", ["rect", "axis"])
def test_staircases_reach_the_optimum_on_column_polygons(visibility):
    by_bends = Counter()
    count = 1500 if FULL else {"rect": 150, "axis": 60}[visibility]  # "axis" searches U-turns
    for i in range(count):
        P = column_polygon(610000 + i)
        bends, length, route = SOLVERS[visibility](P)
        assert covers(P, route, visibility), (P, route)
        best = optimum(P, visibility)
        assert (bends, length) == best[:2], (P, route, best)
        by_bends[bends] += 1
    log.info("staircase == brute-force optimum on column polygons, %s: optimal bends %s",
             visibility, dict(sorted(by_bends.items())))
    assert len(by_bends) >= 5


@pytest.mark.parametrize(
    "polygon, visibility, expected",
    [
        # the optimal-solver issue's examples
        (Z_POLY, "axis", (0, Fr(3))),  # a vertical segment at x in [1, 2] from y = 0 to 3
        (Z_POLY, "rect", (0, Fr(1))),  # {x} x [1, 2]
        (STEP, "rect", (0, Fr(1, 2))),  # {x} x [2, 2.5]
        (PLUS, "rect", (0, Fr(0))),  # one point
        (STAIR, "rect", (0, Fr(0))),  # one point
    ],
)
def test_issue_examples(polygon, visibility, expected):
    bends, length, route = SOLVERS[visibility](polygon)
    assert (bends, length) == expected
    assert covers(polygon, route, visibility)


def starts(P, rng):
    """A vertex, the midpoint and a quarter point of a random edge."""
    i = rng.randrange(len(P))
    (ax, ay), (bx, by) = P[i], P[(i + 1) % len(P)]
    return [(ax, ay), ((ax + bx) / 2, (ay + by) / 2), ((3 * ax + bx) / 4, (3 * ay + by) / 4)]


@pytest.mark.parametrize("visibility", ["rect", "axis"])
def test_unimodal_routes_reach_the_fixed_optimum(visibility):
    rng = random.Random(17)
    count = 1000 if FULL else 200
    by_bends = Counter()
    for i in range(count):
        P = orthowatch.generate(slabs=1 + i % 8, seed=300000 + i).tolist()
        for s in starts(P, rng):
            bends, length, route = best_unimodal_from(P, s, visibility)
            assert route[0] == (Fr(s[0]), Fr(s[1]))
            assert covers(P, route, visibility), (P, s, route)
            best = optimum(P, visibility, start=s)
            assert (bends, length) == best[:2], (P, s, route, best)
            by_bends[bends] += 1
    log.info("unimodal == brute-force fixed optimum, %s: optimal bends %s", visibility,
             dict(sorted(by_bends.items())))
    assert len(by_bends) >= 4


def test_comb_of_route_facts():
    # route-facts.md fact 1: from (1, 1) under "axis", (1,1) -> (0,1) -> (7,1): one U-turn.
    from tests.support.shapes import COMB

    bends, length, route = best_unimodal_from(COMB, (1, 1), "axis")
    assert (bends, length) == (1, 8)
    assert route == [(1, 1), (0, 1), (7, 1)]
