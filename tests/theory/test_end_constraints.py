"""Lemmas 1 and 2 of docs/theory/ against the brute-force coverage checker.

For random x-monotone polygons (orthowatch.generate, up to 8 slabs) and random connected routes
inside them (random walks on the polygon's coordinates and the midpoints between them, biased
towards long horizontal moves so that both verdicts occur often), the end-constraint
characterisation (tests/theory/end_constraints.py) must agree with brute_coverage.covers exactly.  The
counts of covering and non-covering routes are asserted too, so the comparison cannot pass
vacuously.
"""

from __future__ import annotations

import random
from fractions import Fraction as Fr

import pytest

import orthowatch  # only the polygon generator

from tests.oracles.brute_coverage import covers
from tests.support.sweep import FULL
from tests.theory.end_constraints import as_fraction_ring, columns, covers_by_end_constraints
from tests.theory.random_routes import random_short_route as random_route

N_POLYGONS = 1500 if FULL else 150
ROUTES_PER_POLYGON = 12


@pytest.mark.parametrize("visibility", ["rect", "axis"])
def test_end_constraints_match_brute_force(visibility):
    rng = random.Random(20261213)
    verdicts = {True: 0, False: 0}
    for i in range(N_POLYGONS):
        P = orthowatch.generate(slabs=1 + i % 8, seed=7000 + i).tolist()
        ring = as_fraction_ring(P)
        cols = columns(ring)
        for _ in range(ROUTES_PER_POLYGON):
            route = random_route(rng, ring, cols)
            expected = covers(P, route, visibility)
            got = covers_by_end_constraints(ring, route, visibility)
            assert got == expected, (P, route, visibility, got, expected)
            verdicts[expected] += 1
    # both answers occur often enough for the comparison to mean something
    assert verdicts[True] >= N_POLYGONS, verdicts
    assert verdicts[False] >= N_POLYGONS, verdicts


def test_end_constraints_hand_cases():
    # Z polygon: bottom bar [0,2]x[0,1], stem [1,2]x[0,3], top bar [1,3]x[2,3].
    Z = as_fraction_ring([(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)])
    half = Fr(3, 2)
    # rect: {1.5} x [1, 2] covers; {1.5} x [1, 1.9] does not (top-right corner (3, 3)).
    assert covers_by_end_constraints(Z, [(half, Fr(1)), (half, Fr(2))], "rect")
    assert not covers_by_end_constraints(Z, [(half, Fr(1)), (half, Fr(19, 10))], "rect")
    # axis: {1.5} x [0, 3] covers; {1.5} x [0, 2.9] misses the chord y = 2.95 of the top bar.
    assert covers_by_end_constraints(Z, [(half, Fr(0)), (half, Fr(3))], "axis")
    assert not covers_by_end_constraints(Z, [(half, Fr(0)), (half, Fr(29, 10))], "axis")
