"""The compact state of docs/theory/wall-start-staircase.md, Lemma 7 ("axis", a start on the leftmost wall),
checked against the exact brute force.

tests/theory/wall_staircase.py solves the reduced problem of Lemma 7 (the best covering staircase from
the wall) by a programme whose state keeps only the current height and the lowest and highest
heights still to visit. It must equal the brute force (which searches every route, not only
staircases) in bends and length, and its route must start at s and cover. CI: 150 polygons x 2
starts; the full sweep: 600 x 2.
"""

from __future__ import annotations

from fractions import Fraction as Fr

import orthowatch  # only the polygon generator

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum, route_bends, route_length
from tests.support.sweep import FULL
from tests.theory.end_constraints import as_fraction_ring
from tests.theory.wall_staircase import best_staircase_from_wall

N_POLYGONS = 600 if FULL else 150


def test_the_wall_programme_equals_the_brute_force():
    bends_seen, short = set(), 0
    for i in range(N_POLYGONS):
        P = orthowatch.generate(slabs=1 + i % 8, seed=880000 + i)
        x = P[:, 0]
        wall = P[x == x.min(), 1]
        for y in ((wall.min() + wall.max()) / 2, wall.min()):
            s = (float(x.min()), float(y))
            bends, length, route = best_staircase_from_wall(as_fraction_ring(P.tolist()), s)
            expected = optimum(P.tolist(), "axis", start=s)
            assert (bends, length) == expected[:2], (P.tolist(), s, route, expected)
            assert route[0] == (Fr(s[0]), Fr(s[1]))
            assert (route_bends(route), route_length(route)) == (bends, length)
            assert covers(P.tolist(), route, "axis"), (P.tolist(), s, route)
            bends_seen.add(bends)
            short += max(p[0] for p in route) < x.max()
    assert len(bends_seen) >= 3, bends_seen
    assert short >= 20, short  # routes that stop before the far wall and watch its columns
