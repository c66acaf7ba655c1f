"""Lemma 13 of docs/theory/ ("axis": two heights per end suffice) and Theorem 7's programme.

- Lemma 13 (``covers_by_extremes`` in tests/theory/extreme_visits.py) against the brute-force checker
  on random connected routes, U-turns and leftward moves included: the verdicts must agree, both
  verdicts must be common, and widening one watch segment's window (the control) must change
  some verdicts.
- Theorem 7's programme in Python (``best_staircase_by_extremes``, Fractions) against the exact
  brute force, and against the staircase programme of tests/theory/staircase_dp.py, which is built on
  Lemma 2 instead and so does not share Lemma 13 with it.
"""

from __future__ import annotations

import random
from fractions import Fraction as Fr

import orthowatch  # only the polygon generator

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum
from tests.support.columns import column_polygon, two_sided_polygon
from tests.support.sweep import FULL
from tests.theory.end_constraints import as_fraction_ring, columns
from tests.theory.extreme_visits import best_staircase_by_extremes, covers_by_extremes
from tests.theory.random_routes import random_route
from tests.theory.staircase_dp import best_staircase_axis

N_POLYGONS = 600 if FULL else 80


def _polygons():
    for i in range(N_POLYGONS):
        yield orthowatch.generate(slabs=1 + i % 8, seed=950000 + i).tolist()
        yield column_polygon(960000 + i, 10)


def test_lemma_13_equals_the_brute_force_checker():
    rng = random.Random(13)
    agree = covering = 0
    changed = [0, 0, 0, 0]
    for P in _polygons():
        ring = as_fraction_ring(P)
        cols = columns(ring)
        for _ in range(20):
            R = [(Fr(x), Fr(y)) for x, y in random_route(rng, ring, cols, rng.randint(0, 12))]
            verdict = covers(P, R, "axis")
            assert covers_by_extremes(ring, R) == verdict, (P, R, verdict)
            agree += 1
            covering += verdict
            for i in range(4):
                changed[i] += covers_by_extremes(ring, R, drop=i) != verdict
    assert agree >= 40 * N_POLYGONS * 0.95, agree
    assert 0.2 * agree <= covering <= 0.8 * agree, (covering, agree)
    assert sum(changed) >= 5 and changed[0] + changed[1] >= 1 and changed[2] + changed[3] >= 1, \
        changed


def test_theorem_7_programme_equals_the_brute_force():
    count = 600 if FULL else 150
    bends_seen = set()
    for i in range(count):
        P = orthowatch.generate(slabs=1 + i % 8, seed=970000 + i).tolist() if i % 2 else \
            two_sided_polygon(970000 + i)
        bends, length, route = best_staircase_by_extremes(P)
        assert covers(P, route, "axis"), (P, route)
        assert (bends, length) == optimum(P, "axis")[:2], (P, route)
        bends_seen.add(bends)
    assert len(bends_seen) >= 4, bends_seen


def test_theorem_7_programme_equals_the_lemma_2_programme():
    count = 120 if FULL else 16
    for i in range(count):
        P = column_polygon(980000 + i, 14) if i % 2 else two_sided_polygon(980000 + i)
        bends, length, route = best_staircase_by_extremes(P)
        assert covers(P, route, "axis"), (P, route)
        assert (bends, length) == best_staircase_axis(P)[:2], (P, route)
