"""Conjecture 4 of docs/theory/ (the float variant under "axis" has Theorem 4's shape on both
ends): tests/theory/float_axis_tails.py against the exact brute force (which searches every route, not
only staircases) and against the staircase programme of tests/theory/staircase_dp.py on larger
polygons. Without its overlap forms the candidate set misses the optimum, so the check can fail.
CI: 500 polygons of 1-8 slabs; the full sweep: 3,000.

Conjecture 4 is false all the same: on the column polygons of tests/support/columns.py a search found
optima where the sweep at one end also finishes the other end's watching (5 in 127,000
polygons). Three of the counterexamples are kept below; their optimum is still a staircase, as
every float "axis" optimum is (Theorem 6). Conjecture 4' adds these *split* forms
(``splits=True``) and is checked on 200 column polygons in CI (3,000 in the full sweep).
"""

from __future__ import annotations

import pytest

import orthowatch  # only the polygon generator

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum, route_bends, route_length
from tests.support.columns import column_polygon
from tests.support.sweep import FULL
from tests.theory.end_constraints import as_fraction_ring
from tests.theory.float_axis_tails import best_float_axis_by_tails
from tests.theory.staircase_dp import best_staircase_axis

# Conjecture 4's counterexamples: (polygon, the optimum's route, the best of the candidates).
SPLIT_WATCHING = [
    # The left end a = 4 has L = [0, 3]. The heights [2, 3] of L stay watched up to x = 15, so
    # the sweep at b = 12 through R = [2, 5] also watches them; the vertical at a only needs
    # [0, 2]. Conjecture 4's heads all pass the whole of L.
    ([(0, 0), (4, 0), (4, 1), (6, 1), (6, 2), (15, 2), (15, 4), (18, 4), (18, 5), (12, 5),
      (12, 4), (11, 4), (11, 3), (9, 3), (9, 4), (7, 4), (7, 3), (6, 3), (6, 4), (4, 4), (4, 3),
      (3, 3), (3, 1), (0, 1)],
     [(4, 0), (4, 2), (12, 2), (12, 5)], (2, 14)),
    # The mirror image of the same form: the vertical at a = 2 passes L = [3, 6] and also the
    # heights [2, 4] of R = [0, 4], which are watched from x = 2 on; the sweep at b = 9 only
    # needs [0, 2].
    ([(0, 5), (1, 5), (1, 3), (2, 3), (2, 1), (5, 1), (5, 2), (9, 2), (9, 0), (16, 0), (16, 1),
      (14, 1), (14, 2), (11, 2), (11, 4), (9, 4), (9, 5), (8, 5), (8, 4), (5, 4), (5, 5), (2, 5),
      (2, 6), (0, 6)],
     [(2, 6), (2, 2), (9, 2), (9, 0)], (2, 14)),
    # The first form again: a = 7 has L = [0, 5], whose heights [4, 5] stay watched up to
    # x = 17; the sweep at b = 14 through R = [4, 8] watches them.
    ([(0, 1), (1, 1), (1, 0), (7, 0), (7, 1), (10, 1), (10, 4), (12, 4), (12, 1), (14, 1),
      (14, 4), (17, 4), (17, 6), (18, 6), (18, 8), (14, 8), (14, 7), (12, 7), (12, 5), (10, 5),
      (10, 6), (7, 6), (7, 5), (4, 5), (4, 3), (1, 3), (1, 2), (0, 2)],
     [(7, 0), (7, 4), (14, 4), (14, 8)], (2, 18)),
]

N_POLYGONS = 3000 if FULL else 500


def test_the_candidates_reach_the_brute_force_optimum():
    bends_seen, without_overlaps = set(), 0
    for i in range(N_POLYGONS):
        P = orthowatch.generate(slabs=1 + i % 8, seed=150000 + i)
        ring = as_fraction_ring(P.tolist())
        got = best_float_axis_by_tails(ring)
        assert got == optimum(P.tolist(), "axis")[:2], P.tolist()
        without_overlaps += best_float_axis_by_tails(ring, overlaps=False) != got
        bends_seen.add(got[0])
    assert len(bends_seen) >= 4, bends_seen
    assert without_overlaps >= 3, without_overlaps  # by hand: 4 of the first 300


def test_the_candidates_equal_the_staircase_programme_on_larger_polygons():
    for i in range(40):
        P0 = orthowatch.generate(slabs=9 + i % 6, seed=160000 + i)
        for P in (P0, P0 * [-1, 1]):
            ring = as_fraction_ring(P.tolist())
            assert best_float_axis_by_tails(ring) == best_staircase_axis(ring)[:2], P.tolist()


@pytest.mark.parametrize("polygon, route, candidates", SPLIT_WATCHING)
def test_conjecture_4_misses_optima_that_split_the_watching(polygon, route, candidates):
    best = optimum(polygon, "axis")
    assert (route_bends(route), route_length(route)) == best[:2]
    assert covers(polygon, route, "axis")
    assert best_float_axis_by_tails(as_fraction_ring(polygon)) == candidates
    assert candidates > best[:2]
    assert best_staircase_axis(as_fraction_ring(polygon))[:2] == best[:2]
    assert best_float_axis_by_tails(as_fraction_ring(polygon), splits=True) == best[:2]


def test_conjecture_4_prime_reaches_the_optimum_on_column_polygons():
    bends_seen = set()
    for i in range(3000 if FULL else 200):
        P = column_polygon(620000 + i, max_columns=12)
        got = best_float_axis_by_tails(as_fraction_ring(P), splits=True)
        assert got == optimum(P, "axis")[:2], P
        bends_seen.add(got[0])
    assert len(bends_seen) >= 5, bends_seen
